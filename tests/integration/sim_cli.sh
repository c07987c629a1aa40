#!/usr/bin/env bash
# rhap sim end to end: --json rows (scenario, method, collisions), the table, bad input (exit 2),
# and the one-file HTML replay opened in headless Chromium: renders without console errors and
# moving the time slider changes the frame (the page's #selftest). Chromium absent: that part
# is skipped with a message (Debian package `chromium`; .ci/run installs it).
set -uo pipefail
rhap=$1
src=$2
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
py=/usr/bin/python3; [ -x "$py" ] || py=python3
fail=0
source "$(dirname "$0")/lib.bash"

"$rhap" sim --scenario change_of_places --method all --seeds 1 --json \
  --html "$dir/replay.html" >"$dir/sim.json" 2>"$dir/err.txt"
check '$py -c "
import json; j=json.load(open(\"$dir/sim.json\"))
rows=j[\"rows\"]; assert len(rows)==4
assert {r[\"method\"] for r in rows}=={\"none\",\"cvm\",\"rhap\",\"true-future\"}
assert j[\"people\"]==\"yield-late\"
for r in rows:
  assert r[\"scenario\"]==\"change_of_places\" and isinstance(r[\"collisions\"], int)
  for k in (\"forced_yields\",\"robot_into_person\",\"person_into_robot\",\"intimate_share\",
            \"personal_share\",\"social_share\",\"mean_person_distance_m\",\"evasions\",
            \"path_irregularity_rad_per_m\",\"jerk_mean_mps3\",\"time_to_goal_median_s\"): assert k in r, k
assert len(j[\"runs\"])==4 and \"cycle_median_ms\" not in j[\"runs\"][0]"' \
  "--json rows carry scenario, method, collisions, forced yields and the social metrics; four methods"
check 'grep -q "runs" "$dir/err.txt"' "progress on stderr"
check '[ -s "$dir/replay.html" ] && ! grep -q "https\?://" "$dir/replay.html"' \
  "replay written, self-contained (no network references)"
check 'grep -q "id=\"colour-scale\"" "$dir/replay.html" && grep -q "drawFrameOfReference" "$dir/replay.html" && grep -q "\"side\":\[\[" "$dir/replay.html"' \
  "replay has the colour scale in metres, the scale bar and axes, and side-view spheres per frame"
"$rhap" sim --scenario "$src/examples/scenarios/multi_goal.yaml" --method rhap --seeds 1 \
  >"$dir/table.txt" 2>/dev/null
check 'grep -q "multi_goal" "$dir/table.txt" && grep -q "rhap" "$dir/table.txt"' \
  "a scenario given by file; the table"

expect 2 "no_such" -- "$rhap" sim --scenario no_such
expect 2 "unknown" -- "$rhap" sim --scenario change_of_places --method oracle
expect 2 "seeds" -- "$rhap" sim --scenario change_of_places --seeds 0
expect 2 "polite" -- "$rhap" sim --scenario change_of_places --people polite
expect 2 "candidates" -- "$rhap" sim --scenario change_of_places --candidates 0
expect 2 "speed-prior" -- "$rhap" sim --scenario change_of_places --speed-prior -1
# Refused before any run starts (--all --seeds 20 would take minutes).
expect 2 "jobs" -- "$rhap" sim --all --seeds 20 --jobs -4
expect 2 "detect-every" -- "$rhap" sim --all --seeds 20 --sensing rgbd --detect-every 0
expect 2 "camera-hz" -- "$rhap" sim --all --seeds 20 --sensing rgbd --camera-hz 0
expect 2 "does not exist" -- "$rhap" sim --all --seeds 20 --html /no/such/folder/replay.html
expect 2 "plot" -- "$rhap" sim --all --seeds 20 --plot /no/such/folder/outcome.png
"$rhap" sim --scenario change_of_places --method rhap --seeds 1 --people give-way \
  --plot "$dir/outcome.png" >"$dir/gw.txt" 2>/dev/null
check 'grep -q "people: give-way" "$dir/gw.txt" && [ -s "$dir/outcome.png" ]' \
  "--people give-way in the table header; --plot writes a PNG"
printf 'scene: %s/examples/scenes/ihm_hall.yaml\nstart: [0,0,0,0,0,0,0,0]\ngoal: [1,0,0,0,0,0,0,0]\nwings: 2\n' "$src" > "$dir/bad.yaml"
expect 2 "wings" -- "$rhap" sim --scenario "$dir/bad.yaml"
# 1e12 s of simulated time used to overflow to 0 steps (a run with no goal and no collision).
sed "s|^timeout_s: .*|timeout_s: 1e12|" "$src/examples/scenarios/change_of_places.yaml" |
  sed "s|^scene: ../|scene: $(cd "$src" && pwd)/examples/|" > "$dir/long.yaml"
expect 2 "timeout_s" -- "$rhap" sim --scenario "$dir/long.yaml"

chrome=""
for c in chromium chromium-browser google-chrome; do command -v "$c" >/dev/null && chrome=$c && break; done
if [ -z "$chrome" ]; then
  echo "skip: no chromium on PATH; the replay's browser check did not run"
  [ $fail = 0 ] && exit 77 || exit 1
fi
out=$(timeout 120 "$chrome" --headless --no-sandbox --disable-gpu --virtual-time-budget=5000 \
      --dump-dom "file://$dir/replay.html#selftest" 2>/dev/null | grep -o '<pre id="selftest"[^>]*>[^<]*' | sed 's/.*>//')
check '[[ "$out" == "SELFTEST PASS"* ]]' "replay renders in Chromium without errors; the slider moves the frame ($out)"
exit $fail
