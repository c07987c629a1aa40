#!/usr/bin/env bash
# A real Slurm: a one-node cluster on localhost (munged, slurmctld, slurmd with two CPUs, from a
# generated slurm.conf in a temporary folder) runs tools/slurm/'s job arrays for a small sweep and
# a sharded simulation (4 tasks each) with their dependent merge jobs; the merged results must
# equal the single-process ones. Stops the daemons it started. Skips (77) only where Debian's
# slurm-wlm / munge are not installed or the daemons cannot start, saying why.
set -uo pipefail
rhap=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
root=$(cd "$(dirname "$0")/../.." && pwd)
py=/usr/bin/python3; [ -x "$py" ] || py=python3
fail=0
source "$(dirname "$0")/lib.bash"
for tool in munged slurmctld slurmd sbatch squeue scontrol sinfo; do
  command -v "$tool" >/dev/null || { echo "SKIP: $tool not installed (apt-get install slurm-wlm munge)"; exit 77; }
done
dir=$(mktemp -d)
trap '"$root/tools/slurm/local-cluster.sh" stop "$dir/cluster"; rm -rf "$dir"' EXIT
"$root/tools/slurm/local-cluster.sh" start "$dir/cluster" 2 >"$dir/start.txt" 2>&1
rc=$?
[ $rc = 0 ] || { echo "SKIP: the one-node cluster did not start:"; cat "$dir/start.txt"; exit 77; }
export SLURM_CONF=$dir/cluster/slurm.conf
echo "ok: one-node cluster up (munged, slurmctld, slurmd; 2 CPUs)"

# wait_for JOB: until the job has left the queue (at most 4 minutes).
wait_for() {
  for _ in $(seq 240); do
    # Gone only when squeue answered so (a slow or failed query is not an empty queue); a job
    # purged from the controller's memory is "Invalid job id".
    out=$(timeout 10 squeue -h -j "$1" -o %T 2>&1); rc=$?
    [ $rc = 0 ] && [ -z "$out" ] && return 0
    grep -q "Invalid job id" <<<"$out" && return 0
    sleep 1
  done
  return 1
}

cd "$dir"
export RHAP=$rhap
# A sweep: radius growth 0 and 0.1 on half_wall, 2 shards per point: 4 tasks.
cat >"$dir/sweep.yaml" <<SPEC
scenarios: [half_wall]
methods: [rhap]
seeds: 2
shards_per_point: 2
grid:
  episode.radius_growth_mps: [0, 0.1]
SPEC
read -r sweep_array sweep_merge < <("$root/tools/slurm/submit.sh" sweep "$dir/sweep" "$dir/sweep.yaml")
sim_args="--scenario change_of_places --scenario half_wall --method none,rhap --seeds 2"
read -r sim_array sim_merge < <("$root/tools/slurm/submit.sh" sim "$dir/sim" 4 "$sim_args")
check '[ -n "$sweep_merge" ] && [ -n "$sim_merge" ]' "submitted two job arrays and their merge jobs"
check 'wait_for "$sweep_merge" && wait_for "$sim_merge"' "both merge jobs finished within 4 minutes"
check '[ "$(ls "$dir"/sweep/part-*.json | wc -l)" = 4 ] && [ "$(ls "$dir"/sim/part-*.json | wc -l)" = 4 ]' \
  "each array ran 4 tasks"
check '[ -s "$dir/sweep/merged.json" ] && [ -s "$dir/sim/merged.json" ] && [ -s "$dir/sweep/merged.png" ]' \
  "the merge jobs ran after the arrays (merged.json, merged.png)"
cat "$dir"/sweep/cost-*.txt "$dir"/sim/cost-*.txt 2>/dev/null | sed 's/^/  task cost: /'

# The same numbers from one process.
"$rhap" sim $sim_args --json >"$dir/sim_single.json" 2>/dev/null
for g in 0 0.1; do
  "$rhap" sim --scenario half_wall --method rhap --seeds 2 --radius-growth $g --json \
    >"$dir/sweep_single_$g.json" 2>/dev/null
done
check '$py - "$dir" <<PY
import json, re, sys
d = sys.argv[1]
def plain(x):  # timing (wall clock) is the one thing that differs between processes
    if isinstance(x, dict): return {k: plain(v) for k, v in x.items() if not re.search("_ms$", k)}
    if isinstance(x, list): return [plain(v) for v in x]
    return x
a = json.load(open(d + "/sim_single.json")); b = json.load(open(d + "/sim/merged.json"))
assert a["runs"] == b["runs"] and len(a["runs"]) == 8, "runs differ"
assert plain(a["rows"]) == plain(b["rows"]), "rows differ"
s = json.load(open(d + "/sweep/merged.json"))["rows"]
assert len(s) == 2
for row, g in zip(s, ["0", "0.1"]):
    assert row["values"]["episode.radius_growth_mps"] == g
    single = plain(json.load(open(d + "/sweep_single_" + g + ".json"))["rows"][0])
    assert {k: v for k, v in row.items() if k in single} == single, (g, row, single)
PY' "merged sim and sweep results equal the single-process ones"
exit $fail
