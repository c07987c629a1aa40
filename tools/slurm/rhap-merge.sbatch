#!/usr/bin/env bash
# The merge job of a rhap job array (submit.sh makes it depend on every task): merges
# $RHAP_OUT/part-*.json into $RHAP_OUT/merged.json (JSON), merged.txt (the table) and, for
# sweeps, merged.png; for simulations also merged.html when RHAP_HTML=1 (tasks ran with --html).
#SBATCH --job-name=rhap-merge
#SBATCH --cpus-per-task=1
#SBATCH --output=rhap-merge-%j.log
set -euo pipefail
: "${RHAP:?} ${RHAP_MODE:?} ${RHAP_OUT:?}"
shopt -s nullglob
parts=("$RHAP_OUT"/part-*.json)
[ ${#parts[@]} -gt 0 ] || { echo "rhap-merge: no parts in $RHAP_OUT" >&2; exit 2; }
case "$RHAP_MODE" in
  sweep) merge=("$RHAP" sweep merge "${parts[@]}"); extra=(--png "$RHAP_OUT/merged.png") ;;
  sim)
    merge=("$RHAP" sim merge "${parts[@]}"); extra=()
    [ "${RHAP_HTML:-0}" = 1 ] && extra=(--html "$RHAP_OUT/merged.html")
    ;;
  predict) merge=("$RHAP" predict merge "${parts[@]}"); extra=() ;;
  *) echo "rhap-merge: RHAP_MODE must be sweep, sim or predict" >&2; exit 2 ;;
esac
"${merge[@]}" --json >"$RHAP_OUT/merged.json.tmp" && mv "$RHAP_OUT/merged.json.tmp" "$RHAP_OUT/merged.json"
"${merge[@]}" "${extra[@]}" >"$RHAP_OUT/merged.txt"
