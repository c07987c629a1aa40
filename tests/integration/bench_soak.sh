#!/usr/bin/env bash
# rhap bench soak, short: the whole closed loop (rendered frames, perception, prediction,
# composites, re-planning) for 0.2 simulated minutes with six people; the report carries resident
# memory at start / middle / end and per-minute cycle times, and counts no NaN and no exception.
set -uo pipefail
rhap=$1
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
py=/usr/bin/python3; [ -x "$py" ] || py=python3
fail=0
source "$(dirname "$0")/lib.bash"

"$rhap" bench soak --minutes 0.2 --json >"$dir/soak.json" 2>"$dir/err.txt"
check "[ $? = 0 ]" "bench soak --minutes 0.2 exits 0"
check '$py -c "
import json; j=json.load(open(\"$dir/soak.json\"))
for k in (\"rss_start_bytes\",\"rss_middle_bytes\",\"rss_end_bytes\",\"rss_growth_after_first_minute\",
          \"cycle_p99_slope_ms_per_minute\",\"cycles\",\"camera_frames\",\"nan\",\"exceptions\",\"stops\",
          \"per_minute\",\"simulated_s\",\"wall_s\",\"people\"): assert k in j, k
assert j[\"people\"]==6 and j[\"sensing\"]==\"rgbd\"
assert j[\"rss_start_bytes\"]>0 and j[\"rss_end_bytes\"]>0 and j[\"rss_middle_bytes\"]>0
assert abs(j[\"simulated_s\"]-12.0) < 0.1, j[\"simulated_s\"]
assert j[\"cycles\"]>=100 and j[\"camera_frames\"]>=100, (j[\"cycles\"], j[\"camera_frames\"])
assert j[\"nan\"]==0 and j[\"exceptions\"]==0, (j[\"nan\"], j[\"exceptions\"])
m=j[\"per_minute\"]; assert len(m)==1
for k in (\"cycle_median_ms\",\"cycle_p99_ms\",\"cycle_max_ms\",\"rss_bytes\",\"cycles\"): assert k in m[0], k
assert 0 < m[0][\"cycle_median_ms\"] <= m[0][\"cycle_p99_ms\"] <= m[0][\"cycle_max_ms\"]"' \
  "the report: memory at start/middle/end, cycle median <= p99 <= max, no NaN, no exception"
check 'grep -q "minute 1" "$dir/err.txt"' "progress per simulated minute on stderr"
expect 2 "must lie in (0, 1440\]" -- "$rhap" bench soak --minutes 0
expect 2 "it must lie in .0, 8. (one start goal each)" -- "$rhap" bench soak --people 9
exit $fail
