#!/usr/bin/env bash
# rhap bench perceive end to end on the truth back-end (no models needed): the --json keys of
# every stage (render, segmentation, map incremental vs full, the box-scene map suite, the cycle
# per N with MOTA, the target), progress on stderr, and bad input (exit 2 with the message).
# --mota-seconds 1 keeps the MOTA part short (the default scores 20 s of two sequences per N).
set -uo pipefail
rhap=$1
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
py=/usr/bin/python3; [ -x "$py" ] || py=python3
fail=0
source "$(dirname "$0")/lib.bash"

"$rhap" bench perceive --frames 3 --backends truth --json --mota-seconds 1 \
  >"$dir/p.json" 2>"$dir/err.txt"
check '$py -c "
import json; j=json.load(open(\"$dir/p.json\"))
for k in (\"threads\",\"width\",\"height\",\"frames\",\"render\",\"segmentation\",\"map\",\"map_suite\",\"cycle\",\"target\"):
  assert k in j, k
assert (j[\"width\"], j[\"height\"], j[\"frames\"]) == (640, 480, 3)
assert set(j[\"render\"]) >= {\"median_ms\", \"p90_ms\"}
s = j[\"segmentation\"]; assert [r[\"backend\"] for r in s] == [\"truth\"] and s[0][\"available\"]
for k in (\"segment\",\"localize\",\"remove\",\"track\"): assert s[0][k][\"median_ms\"] >= 0, k
assert s[0][\"segment_vs_truth\"] == 1.0
assert {r[\"method\"] for r in j[\"map\"][\"rows\"]} == {\"incremental\",\"full\"}
for r in j[\"map\"][\"rows\"]: assert {\"sdf_ms\",\"floor_ms\",\"total_ms\"} <= set(r)
assert j[\"map\"][\"incremental_speedup\"] > 0 and j[\"map_suite\"][\"rows\"]
c = j[\"cycle\"]; assert c[\"backend\"] == \"truth\"
assert [r[\"detect_every\"] for r in c[\"rows\"]] == [1, 2, 3]
for r in c[\"rows\"]:
  assert r[\"hz\"] > 0 and 0 <= r[\"mota\"] <= 1 and r[\"motp_m\"] >= 0
  assert set(r[\"mota_by_sequence\"]) == {\"back_and_forth\",\"group\"}
assert j[\"target\"][\"backend\"] == \"truth\" and j[\"target\"][\"met\"] is False"' \
  "--json carries render, segmentation, map (incremental vs full), map suite, cycle per N with MOTA, target"
check 'grep -q "bench: segment truth" "$dir/err.txt" && grep -q "bench: cycle" "$dir/err.txt"' \
  "progress on stderr"

expect 2 "unknown back-end 'nope'.*truth, hog, dnn" -- "$rhap" bench perceive --backends truth,nope
expect 2 "given twice" -- "$rhap" bench perceive --backends truth,truth
expect 2 "frames" -- "$rhap" bench perceive --frames 0
expect 2 "detect-every" -- "$rhap" bench perceive --detect-every 0
exit $fail
