#!/usr/bin/env bash
# MCAP files that Foxglove opens: `rhap plan --mcap` (the HSR over a table, the 2-D point robot)
# and simulated runs (sim::write_sim_mcap through rhap_mcap_sample, and `rhap sim --mcap` once
# the CLI has it) are read back completely by @mcap/core in node (check_mcap.js: every record,
# the indexes, every message, CRCs) and name only Foxglove schemas whose fields match
# @foxglove/schemas. A damaged file is refused. Without node or tests/mcap/node_modules (the
# build's rhap_mcap_npm target runs npm ci there) the read-back is skipped with a message.
# Usage: foxglove_mcap.sh RHAP RHAP_MCAP_SAMPLE SOURCE_DIR
set -uo pipefail
rhap=$1
sample=$2
src=$3
here=$src/tests/mcap
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
fail=0
source "$src/tests/integration/lib.bash"

# Written here whatever node can do: the CLI side of the test.
"$rhap" plan --scene "$src/examples/scenes/hsr_table_reach.yaml" --mcap "$dir/hsr.mcap" \
  --json >"$dir/hsr.json" 2>"$dir/err.txt"
check '[ -s "$dir/hsr.mcap" ] && grep -q collision_free "$dir/hsr.json"' "rhap plan --mcap (hsr) writes a file"
"$rhap" plan --scene "$src/examples/scenes/point2d_boxes.yaml" --mcap "$dir/point2d.mcap" \
  >/dev/null 2>&1
check '[ -s "$dir/point2d.mcap" ]' "rhap plan --mcap (point2d) writes a file"
expect 2 "does not exist" -- "$rhap" plan --scene "$src/examples/scenes/point2d_boxes.yaml" \
  --mcap /no/such/folder/plan.mcap
"$sample" "$dir" "$src/examples/scenarios/change_of_places.yaml" >"$dir/sample.txt" 2>&1
check '[ "$(wc -l <"$dir/sample.txt")" = 3 ] && [ -s "$dir/sim.mcap" ] &&
       [ -s "$dir/multi-change_of_places-cvm-0.mcap" ] && [ -s "$dir/multi-change_of_places-none-0.mcap" ]' \
  "write_sim_mcap: one file for one run, one per run for several ($(tr '\n' ' ' <"$dir/sample.txt"))"
sim_cli=0
if "$rhap" sim --help 2>/dev/null | grep -q -- "--mcap"; then
  sim_cli=1
  "$rhap" sim --scenario change_of_places --method rhap --seeds 1 --mcap "$dir/cli_sim.mcap" \
    >/dev/null 2>"$dir/sim_err.txt"
  check '[ -s "$dir/cli_sim.mcap" ]' "rhap sim --mcap writes a file"
fi

if ! command -v node >/dev/null 2>&1; then
  echo "skip: node is not on PATH (Debian package nodejs): the MCAP files were not read back"
  [ $fail = 0 ] && exit 77 || exit 1
fi
for p in @mcap/core @foxglove/schemas @foxglove/wasm-zstd @foxglove/crc; do
  if [ ! -f "$here/node_modules/$p/package.json" ]; then
    echo "skip: $here/node_modules/$p is missing (build the target rhap_mcap_npm, or run npm ci" \
         "in tests/mcap): the MCAP files were not read back"
    [ $fail = 0 ] && exit 77 || exit 1
  fi
done

check_mcap() { node "$here/check_mcap.js" "$@"; }
plan_topics=/scene,/map,/plan,/plan/spheres,/robot,/log
check 'check_mcap --topics $plan_topics,/tf "$dir/hsr.mcap"' "hsr plan read back by @mcap/core; Foxglove schemas"
check 'check_mcap --topics $plan_topics "$dir/point2d.mcap"' "point2d plan read back by @mcap/core"
sim_topics=/scene,/map,/field,/tf,/robot,/people,/predictions,/plan,/events,/metrics
check 'check_mcap --topics $sim_topics,/camera/rgb,/camera/depth --min-messages 500 "$dir/sim.mcap"' \
  "a simulated run (zstd, several chunks, camera images) read back by @mcap/core"
check 'check_mcap --topics $sim_topics "$dir"/multi-*.mcap' \
  "one file per run (uncompressed chunks) read back by @mcap/core"
if [ $sim_cli = 1 ]; then
  check 'check_mcap --topics $sim_topics --min-messages 500 "$dir/cli_sim.mcap"' \
    "rhap sim --mcap read back by @mcap/core"
else
  echo "note: rhap sim has no --mcap yet; its file was not checked"
fi
# The checker itself refuses a damaged file (a flipped bit in a chunk, in the summary).
python3 -c "
import sys
b = bytearray(open(sys.argv[1], 'rb').read()); b[len(b) // 3] ^= 0x10; open(sys.argv[2], 'wb').write(b)
b = bytearray(open(sys.argv[1], 'rb').read()); b[-30] ^= 0x01; open(sys.argv[3], 'wb').write(b)" \
  "$dir/point2d.mcap" "$dir/bad_chunk.mcap" "$dir/bad_summary.mcap"
check '! check_mcap "$dir/bad_chunk.mcap" >/dev/null && ! check_mcap "$dir/bad_summary.mcap" >/dev/null' \
  "a damaged file is refused"
exit $fail
