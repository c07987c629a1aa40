#!/usr/bin/env bash
# Submits a rhap job array and its merge job:
#   tools/slurm/submit.sh sweep   OUT_DIR SPEC.yaml              [-- SBATCH_OPTIONS…]
#   tools/slurm/submit.sh sim     OUT_DIR N "SIM ARGS"           [-- SBATCH_OPTIONS…]
#   tools/slurm/submit.sh predict OUT_DIR N "PREDICT EVAL ARGS"  [-- SBATCH_OPTIONS…]
# A sweep has as many tasks as `rhap sweep SPEC.yaml` lists; sim and predict are split into N
# shards. Results land in OUT_DIR (which every node must see): part-<task>.json, cost-<task>.txt,
# then merged.json / merged.txt (/ merged.png, merged.html). Prints "<array job id> <merge job id>".
# RHAP names the binary (default: rhap on PATH); extra sbatch options (partition, account, time
# limit) go after --.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
mode=${1:?mode: sweep, sim or predict}; out=${2:?results folder}; shift 2
rhap=${RHAP:-$(command -v rhap || true)}
[ -x "$rhap" ] || { echo "submit.sh: set RHAP to the rhap binary" >&2; exit 2; }
rhap=$(cd "$(dirname "$rhap")" && pwd)/$(basename "$rhap")
mkdir -p "$out"; out=$(cd "$out" && pwd)
spec="" args="" html=0
case "$mode" in
  sweep)
    spec=$(cd "$(dirname "${1:?SPEC.yaml}")" && pwd)/$(basename "$1"); shift
    n=$("$rhap" sweep "$spec" --json | sed -n 's/^  "tasks": \([0-9]*\),*$/\1/p')
    ;;
  sim | predict)
    n=${1:?number of shards}; args=${2:?the command\'s arguments}; shift 2
    case " $args " in *" --html "*) html=1 ;; esac
    ;;
  *) echo "submit.sh: mode must be sweep, sim or predict" >&2; exit 2 ;;
esac
[ "${1:-}" = "--" ] && shift
[[ "$n" =~ ^[1-9][0-9]*$ ]] || { echo "submit.sh: bad task count '$n'" >&2; exit 2; }
export RHAP=$rhap RHAP_MODE=$mode RHAP_SPEC=$spec RHAP_ARGS=$args RHAP_OUT=$out RHAP_HTML=$html
array=$(sbatch --parsable --chdir="$out" --array=0-$((n - 1)) --export=ALL "$@" \
  "$here/rhap-task.sbatch")
array=${array%%;*}
merge=$(sbatch --parsable --chdir="$out" --dependency=afterok:"$array" --export=ALL "$@" \
  "$here/rhap-merge.sbatch")
echo "${array} ${merge%%;*}"
