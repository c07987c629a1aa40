#!/usr/bin/env bash
# Simulated runs depend only on their seeds: the per-run JSON rows of `rhap sim` are identical
# with --jobs 1 on an idle machine and with --jobs 2 beside a CPU-burning process (re-plans are
# charged to the budget by a cost model, not by the wall clock).
set -uo pipefail
rhap=$1
dir=$(mktemp -d); trap 'rm -rf "$dir"; kill ${burner:-} ${burner2:-} 2>/dev/null' EXIT
py=/usr/bin/python3; [ -x "$py" ] || py=python3
fail=0
source "$(dirname "$0")/lib.bash"

args=(sim --scenario change_of_places --scenario narrow_passage --method rhap --seeds 2 --json)
"$rhap" "${args[@]}" --jobs 1 >"$dir/idle.json" 2>/dev/null
( while :; do :; done ) & burner=$!
( while :; do :; done ) & burner2=$!
"$rhap" "${args[@]}" --jobs 2 >"$dir/loaded.json" 2>/dev/null
kill $burner $burner2 2>/dev/null; burner=""; burner2=""
check '$py -c "
import json
a=json.load(open(\"$dir/idle.json\"))[\"runs\"]; b=json.load(open(\"$dir/loaded.json\"))[\"runs\"]
assert len(a)==4 and a==b, (a, b)"' "the same runs, idle --jobs 1 and loaded --jobs 2"
exit $fail
