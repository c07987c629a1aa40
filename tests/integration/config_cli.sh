#!/usr/bin/env bash
# Parameters from files: `rhap config defaults` prints every section as YAML that --config reads
# back; a file changes only what it lists (rhap plan's LM iteration limit); unknown sections,
# keys and bad values exit 2 naming the file and the key.
set -uo pipefail
rhap=$1
src=$2
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
fail=0
source "$(dirname "$0")/lib.bash"
scene="$src/examples/scenes/point2d_boxes.yaml"

"$rhap" config defaults >"$dir/all.yaml" 2>/dev/null
check '[ $? -eq 0 ] && grep -q "^planner:" "$dir/all.yaml" && grep -q "^predictor:" "$dir/all.yaml" && grep -q "  # λ₀" "$dir/all.yaml"' \
  "config defaults prints the planner and predictor sections with comments"
"$rhap" config defaults planner >"$dir/planner.yaml" 2>/dev/null
check '! grep -q "^predictor:" "$dir/planner.yaml"' "config defaults SECTION prints that section only"
"$rhap" plan --scene "$scene" --robot point --preset point2d --config "$dir/all.yaml" --json \
  >"$dir/p0.json" 2>/dev/null
check '[ $? -eq 0 ]' "the printed defaults read back as a config"
printf 'planner:\n  lm:\n    max_iterations: 1\n' >"$dir/one.yaml"
"$rhap" plan --scene "$scene" --robot point --preset point2d --config "$dir/one.yaml" --json \
  >"$dir/p1.json" 2>/dev/null
check 'grep -q "\"iterations\": 1," "$dir/p1.json" && grep -q "\"solver\": \"max_iterations\"" "$dir/p1.json"' \
  "a config with lm.max_iterations 1 stops the solver after one iteration"
printf 'planner:\n  lm:\n    max_iteration: 1\n' >"$dir/typo.yaml"
expect 2 "typo.yaml: planner.lm: unknown key 'max_iteration'" -- \
  "$rhap" plan --scene "$scene" --robot point --config "$dir/typo.yaml"
printf 'planer:\n  qc: 1\n' >"$dir/section.yaml"
expect 2 "unknown section 'planer'" -- "$rhap" plan --scene "$scene" --robot point --config "$dir/section.yaml"
printf 't_s,id,x_m,y_m\n' >"$dir/walk.csv"
awk 'BEGIN { for (i = 0; i <= 40; i++) printf "%.1f,1,%.2f,%.2f\n", 0.4 * i, 0.5 * i, 0.1 * i }' >>"$dir/walk.csv"
printf 'predictor:\n  qc: -1\n' >"$dir/neg.yaml"
expect 2 "qc = -1 must be" -- "$rhap" predict eval --dataset "$dir/walk.csv" --methods rhap --config "$dir/neg.yaml"
expect 2 "no such file" -- "$rhap" plan --scene "$scene" --robot point --config "$dir/missing.yaml"
expect 2 "unknown section 'x'" -- "$rhap" config defaults x
"$rhap" config defaults receding_horizon >"$dir/rh.yaml" 2>/dev/null
check 'grep -q "^receding_horizon:" "$dir/rh.yaml" && grep -q "^  evasion:" "$dir/rh.yaml"' \
  "config defaults receding_horizon prints the planner, its solves and its evasion"
printf 'receding_horizon:\n  evasion: {enable: false}\n' >"$dir/rh_typo.yaml"
expect 2 "rh_typo.yaml: receding_horizon.evasion: unknown key 'enable'" -- \
  "$rhap" sim --scenario half_wall --method rhap --seeds 1 --config "$dir/rh_typo.yaml"
printf 'receding_horizon:\n  budget_clock: sundial\n' >"$dir/clock.yaml"
expect 2 "budget clock 'sundial' is unknown" -- \
  "$rhap" sim --scenario half_wall --method rhap --seeds 1 --config "$dir/clock.yaml"
printf 'walkers:\n  radius_m: -0.3\n' >"$dir/walkers.yaml"
expect 2 "walkers.yaml: walkers" -- \
  "$rhap" sim --scenario half_wall --method rhap --seeds 1 --config "$dir/walkers.yaml"
printf 'static_map:\n  geometry: {}\n' >"$dir/geometry.yaml"
expect 2 "static_map: unknown key 'geometry'" -- \
  "$rhap" sim --scenario half_wall --method rhap --seeds 1 --config "$dir/geometry.yaml"
printf 'perception:\n  tracker: {confirm_hits: 0}\n' >"$dir/perception.yaml"
expect 2 "perception.yaml: perception" -- \
  "$rhap" sim --scenario half_wall --method rhap --seeds 1 --config "$dir/perception.yaml"
# A section that changes the run: slower walkers (preferred speed 0.5 m/s) reach their goals later.
"$rhap" sim --scenario change_of_places --method none --seeds 1 --json >"$dir/fast.json" 2>/dev/null
printf 'walkers:\n  speed_min_mps: 0.5\n  speed_max_mps: 0.5\n' >"$dir/slow.yaml"
"$rhap" sim --scenario change_of_places --method none --seeds 1 --config "$dir/slow.yaml" \
  --json >"$dir/slow.json" 2>/dev/null
check '[ -s "$dir/slow.json" ] && ! cmp -s "$dir/fast.json" "$dir/slow.json"' \
  "a walkers section changes the simulated people"
"$rhap" plan --scene "$scene" --robot point --preset point2d --check-inter 0 --json \
  >"$dir/ci0.json" 2>/dev/null
check '[ $? -eq 0 ] && grep -q "\"collision_free\"" "$dir/ci0.json"' "--check-inter 0 plans the point robot"
expect 2 "check_inter = -1 must be >= 0" -- "$rhap" plan --scene "$scene" --robot point --check-inter -1
exit $fail
