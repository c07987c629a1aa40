#!/usr/bin/env bash
# rhap sim --shard k/N --out PART + rhap sim merge give the single run's JSON, table and replay
# (timing fields aside); rhap sweep lists, runs and merges a small study; bad parts and options
# exit 2 with a message naming the file or option.
set -uo pipefail
rhap=$1
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
py=/usr/bin/python3; [ -x "$py" ] || py=python3
fail=0
source "$(dirname "$0")/lib.bash"

args=(sim --scenario half_wall --scenario change_of_places --method none,cvm --seeds 2 --jobs 2)
"$rhap" "${args[@]}" --json --html "$dir/single.html" >"$dir/single.json" 2>/dev/null
for k in 0 1 2; do
  "$rhap" "${args[@]}" --html "$dir/x.html" --shard $k/3 --out "$dir/p$k.json" 2>/dev/null
done
"$rhap" sim merge "$dir/p2.json" "$dir/p0.json" "$dir/p1.json" --json --html "$dir/merged.html" \
  >"$dir/merged.json" 2>/dev/null
check '$py - "$dir" <<PY
import json, re, sys
d = sys.argv[1]
def plain(x):
    if isinstance(x, dict): return {k: plain(v) for k, v in x.items() if not re.search("_ms$", k)}
    if isinstance(x, list): return [plain(v) for v in x]
    return x
def replay(p):
    s = open(p).read(); i = s.index("{\"composite_dt\"")
    return json.JSONDecoder().raw_decode(s[i:].replace("<\\\\/", "</"))[0]
a = json.load(open(d + "/single.json")); b = json.load(open(d + "/merged.json"))
assert len(a["runs"]) == 8 and a["runs"] == b["runs"], "runs"
assert plain(a) == plain(b), "rows"
ra, rb = replay(d + "/single.html"), replay(d + "/merged.html")
assert len(ra["runs"]) == 4 and plain(ra) == plain(rb), "replay"
PY' "3 shards merged (any order) = the single run: runs, rows and replay"

expect 2 "needs --out" -- "$rhap" "${args[@]}" --shard 1/2
expect 2 "must be k/N with 0 <= k < N" -- "$rhap" "${args[@]}" --shard 2/2 --out "$dir/q.json"
expect 2 "must be k/N" -- "$rhap" "${args[@]}" --shard 1.5/2 --out "$dir/q.json"
expect 2 "shards missing of 3: 1" -- "$rhap" sim merge "$dir/p0.json" "$dir/p2.json"
expect 2 "also given as" -- "$rhap" sim merge "$dir/p0.json" "$dir/p0.json" "$dir/p1.json"
echo '{"table": 1}' >"$dir/other.json"
expect 2 "other.json: is not a shard" -- "$rhap" sim merge "$dir/other.json"
echo '{' >"$dir/broken.json"
expect 2 "broken.json: not JSON" -- "$rhap" sim merge "$dir/broken.json"
"$rhap" "${args[@]}" --first-seed 1 --shard 1/3 --out "$dir/three.json" 2>/dev/null
expect 2 "different experiment" -- "$rhap" sim merge "$dir/p0.json" "$dir/three.json" "$dir/p2.json"

cat >"$dir/sweep.yaml" <<SPEC
scenarios: [half_wall]
methods: [none]
seeds: 1
grid:
  episode.yield_distance_m: [0.5, 1.0]
SPEC
check '"$rhap" sweep "$dir/sweep.yaml" | grep -q "2 points × 1 shards = 2 tasks"' "sweep lists its tasks"
for t in 0 1; do "$rhap" sweep run "$dir/sweep.yaml" --task $t --out "$dir/s$t.json" 2>/dev/null; done
"$rhap" sweep merge "$dir/s1.json" "$dir/s0.json" --json --png "$dir/sweep.png" >"$dir/sweep.json" 2>/dev/null
check '$py -c "
import json; r = json.load(open(\"$dir/sweep.json\"))[\"rows\"]
assert [x[\"values\"][\"episode.yield_distance_m\"] for x in r] == [\"0.5\", \"1.0\"], r" && [ -s "$dir/sweep.png" ]' \
  "sweep merge: one row per point, and its PNG"
expect 2 "outside 0 … 1" -- "$rhap" sweep run "$dir/sweep.yaml" --task 2 --out "$dir/s2.json"
expect 2 "is not a part of" -- "$rhap" sweep merge "$dir/p0.json"
expect 2 "no parts for point" -- "$rhap" sweep merge "$dir/s0.json"
printf 'scenarios: [half_wall]\ngrid: {episode.candidatez: [1]}\n' >"$dir/typo.yaml"
expect 2 "candidatez" -- "$rhap" sweep "$dir/typo.yaml"
exit $fail
