#!/usr/bin/env bash
# The pipeline without the simulator: `rhap sim --sensing rgbd --record-frames` writes a camera
# log (frames.csv + PNGs, with the robot's configuration per frame), and rhap_driver replays it
# through segmentation, tracking, the static map, prediction and the receding-horizon planner;
# broken logs and bad options exit 2 naming the problem.
set -uo pipefail
rhap=$1
src=$2
driver="$(dirname "$rhap")/rhap_driver"
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
py=/usr/bin/python3; [ -x "$py" ] || py=python3
fail=0
source "$(dirname "$0")/lib.bash"
scenario="$src/examples/scenarios/change_of_places.yaml"

"$rhap" sim --scenario change_of_places --method rhap --seeds 1 --sensing rgbd --camera-hz 2 \
  --record-frames "$dir/log" >/dev/null 2>&1
check '[ -s "$dir/log/frames.csv" ] && [ -s "$dir/log/000000_rgb.png" ] && [ -s "$dir/log/000000_depth.png" ]' \
  "sim --record-frames writes frames.csv and the PNGs"
frames=$(($(wc -l < "$dir/log/frames.csv") - 1))
check '[ "$frames" -gt 20 ]' "the log holds the run's camera frames ($frames at 2 Hz)"

"$driver" --scenario "$scenario" --frames "$dir/log" --json >"$dir/d.json" 2>"$dir/d.err"
check '[ $? -eq 0 ]' "rhap_driver replays the log"
check '$py -c "
import json; j=json.load(open(\"$dir/d.json\"))
assert j[\"frames\"]==$frames and len(j[\"cycles\"])==$frames, j[\"frames\"]
assert j[\"replans\"]>=1, j
assert any(c[\"tracks\"]>0 for c in j[\"cycles\"]), \"no person was ever tracked\"
assert any(c[\"predicted_people\"]>0 for c in j[\"cycles\"])"' \
  "every frame gives a cycle; people are tracked and predicted; the planner re-plans"

"$driver" --scenario "$scenario" --frames "$dir/nothing" >/dev/null 2>"$dir/e1"
check '[ $? -eq 2 ] && grep -q "frames.csv" "$dir/e1"' "a missing log exits 2 naming frames.csv"
cp -r "$dir/log" "$dir/broken"
rm "$dir/broken/000003_depth.png"
"$driver" --scenario "$scenario" --frames "$dir/broken" >/dev/null 2>"$dir/e2"
check '[ $? -eq 2 ] && grep -q "000003_depth.png: no such file" "$dir/e2"' \
  "a missing depth image exits 2 naming it"
"$driver" --scenario "$scenario" --frames "$dir/log" --method true-future >/dev/null 2>"$dir/e3"
check '[ $? -eq 2 ] && grep -q "needs a simulator" "$dir/e3"' "true-future is refused (exit 2)"
"$rhap" sim --all --method rhap --seeds 1 --sensing rgbd --record-frames "$dir/x" >/dev/null 2>"$dir/e4"
check '[ $? -eq 2 ] && grep -q "exactly one scenario" "$dir/e4"' \
  "--record-frames refuses more than one run (exit 2)"
exit $fail
