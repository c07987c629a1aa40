#!/usr/bin/env bash
# One task of a rhap job array: a sweep task, or one shard of a simulation or of a prediction
# evaluation. Submitted by submit.sh (which sets the variables below); each array task writes
# $RHAP_OUT/part-<task>.json and $RHAP_OUT/cost-<task>.txt (wall seconds and peak memory).
#   RHAP       the rhap binary (on a path every node sees)
#   RHAP_MODE  sweep | sim | predict
#   RHAP_SPEC  sweep: the spec file
#   RHAP_ARGS  sim / predict: the arguments of `rhap sim` / `rhap predict eval` (no --shard/--out)
#   RHAP_OUT   a shared results folder
#SBATCH --job-name=rhap-task
#SBATCH --cpus-per-task=1
#SBATCH --output=rhap-task-%A_%a.log
set -euo pipefail
: "${RHAP:?} ${RHAP_MODE:?} ${RHAP_OUT:?} ${SLURM_ARRAY_TASK_ID:?}"
id=$SLURM_ARRAY_TASK_ID
count=${SLURM_ARRAY_TASK_COUNT:-$((SLURM_ARRAY_TASK_MAX + 1))}
jobs=${SLURM_CPUS_PER_TASK:-1}
part="$RHAP_OUT/part-$id.json"
read -r -a args <<<"${RHAP_ARGS:-}"
case "$RHAP_MODE" in
  sweep) cmd=("$RHAP" sweep run "${RHAP_SPEC:?}" --task "$id" --out "$part" --jobs "$jobs") ;;
  sim) cmd=("$RHAP" sim "${args[@]}" --shard "$id/$count" --out "$part" --jobs "$jobs") ;;
  predict) cmd=("$RHAP" predict eval "${args[@]}" --shard "$id/$count" --out "$part") ;;
  *) echo "rhap-task: RHAP_MODE must be sweep, sim or predict, not '$RHAP_MODE'" >&2; exit 2 ;;
esac
# GNU time: wall, user and system seconds and the peak resident KiB are the task's cost.
if [ -x /usr/bin/time ]; then
  /usr/bin/time -f "wall_s %e user_s %U sys_s %S max_rss_kib %M" -o "$RHAP_OUT/cost-$id.txt" "${cmd[@]}"
else
  "${cmd[@]}"
fi
