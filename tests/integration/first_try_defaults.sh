#!/usr/bin/env bash
# The defaults a first try meets are the small ones, and each run says up front on stderr what it
# will run and about how long it takes: perceive eval = truth back-end, 8 s (121 frames) per
# sequence; perceive predict = the static camera for 1 min with truth; bench distance --quick =
# small grids at 100 ms per case. The runs here shorten only what the check does not look at
# (one sequence, a quarter minute, one group), so the whole script takes about 15 s.
set -uo pipefail
rhap=$1
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
py=/usr/bin/python3; [ -x "$py" ] || py=python3
fail=0
source "$(dirname "$0")/lib.bash"

# perceive eval: the defaults in --help, and a default run on one sequence.
"$rhap" perceive eval --help >"$dir/eh.txt"
check 'grep -q -- "--backend TEXT=truth" "$dir/eh.txt" && grep -q -- "--duration FLOAT=8 " "$dir/eh.txt"' \
  "perceive eval --help: back-end truth, 8 s per sequence by default"
"$rhap" perceive eval --scenario back_and_forth --json >"$dir/e.json" 2>"$dir/e.err"
check '$py -c "
import json; j=json.load(open(\"$dir/e.json\"))
assert len(j) == 1, j
r = j[0]
assert (r[\"sequence\"], r[\"backend\"], r[\"camera\"], r[\"frames\"]) == (\"back_and_forth\", \"truth\", \"robot\", 121), r"' \
  "perceive eval default: truth back-end, robot camera, 121 frames"
check 'head -1 "$dir/e.err" | grep -q "1 sequence(s) x 121 frames, back-end truth, robot camera: about [0-9]* s here; --duration 20"' \
  "perceive eval says up front what it renders and about how long it takes"
check 'grep -q "back_and_forth frame 121 / 121" "$dir/e.err"' "perceive eval shows its progress"

# perceive predict: the defaults in --help, and a short run that keeps the default camera and
# back-end.
"$rhap" perceive predict --help >"$dir/ph.txt"
check 'grep -q -- "--camera TEXT=static" "$dir/ph.txt" && grep -q -- "--minutes FLOAT=1 " "$dir/ph.txt" &&
       grep -q -- "--backend TEXT=truth" "$dir/ph.txt"' \
  "perceive predict --help: static camera, 1 min, back-end truth by default"
"$rhap" perceive predict --minutes 0.25 --json >"$dir/p.json" 2>"$dir/p.err"
check '$py -c "
import json; j=json.load(open(\"$dir/p.json\"))
assert [r[\"source\"] for r in j] == [\"motion capture\", \"static RGB-D (truth)\"], j
assert all(r[\"backend\"] == \"truth\" and r[\"minutes\"] == 0.25 for r in j)"' \
  "perceive predict default: the static camera only, truth back-end"
check 'head -1 "$dir/p.err" | grep -q "static camera, 0.25 min (151 frames), back-end truth: about [0-9]* s here; --camera both"' \
  "perceive predict says up front what it renders and about how long it takes"
check 'grep -q "static camera frame 151 / 151" "$dir/p.err"' "perceive predict shows its progress"

# bench distance --quick: 100 ms per case on the small grids, said up front.
"$rhap" bench distance --quick --only edt2d --json >"$dir/b.json" 2>"$dir/b.err"
check '$py -c "
import json; j=json.load(open(\"$dir/b.json\"))
assert j[\"quick\"] is True and j[\"budget_ms\"] == 100, (j[\"quick\"], j[\"budget_ms\"])
assert {r[\"scene\"].split()[-1] for r in j[\"rows\"]} == {\"256x256\"}
assert {r[\"method\"] for r in j[\"rows\"]} == {\"opencv\", \"baseline\", \"rhap\"}"' \
  "bench distance --quick: 100 ms per case, 256x256, the rhap / baseline / OpenCV rows"
check 'head -1 "$dir/b.err" | grep -q "bench distance --quick: .* about 10 s"' \
  "bench distance --quick says its cost up front"
"$rhap" bench distance --quick --only edt2d --budget-ms 50 --json >"$dir/b2.json" 2>/dev/null
check 'grep -q "\"budget_ms\": 50" "$dir/b2.json"' "--budget-ms still overrides the quick budget"
exit $fail
