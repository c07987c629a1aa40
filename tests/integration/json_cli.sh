#!/usr/bin/env bash
# --json on the commands that print results without a table: edt, dataset generate, demo and
# perceive frame each print one JSON object on stdout (nothing else there) whose fields agree with
# the files they wrote.
set -uo pipefail
rhap=$1
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
py=/usr/bin/python3; [ -x "$py" ] || py=python3
fail=0
source "$(dirname "$0")/lib.bash"
if ! $py -c "import numpy" 2>/dev/null; then
  echo "SKIP: $py lacks numpy (apt install python3-numpy)"; exit 77
fi

# edt: a 2-D array with one occupied cell; the distance range and the shape in the JSON.
$py -c "import numpy as np; a=np.zeros((5,7),np.uint8); a[2,3]=1; np.save('$dir/in.npy', a)"
"$rhap" edt "$dir/in.npy" "$dir/out.npy" --voxel-size 0.5 --json >"$dir/edt.json" 2>"$dir/edt.err"
check '$py -c "
import json, numpy as np; j=json.load(open(\"$dir/edt.json\")); d=np.load(\"$dir/out.npy\")
assert j[\"shape\"]==[5,7] and j[\"occupied\"]==1 and j[\"signed\"] is False, j
assert j[\"min\"]==d.min()==0 and abs(j[\"max\"]-d.max())<1e-12 and j[\"out\"].endswith(\"out.npy\"), j
assert j[\"voxel_size_m\"]==0.5 and j[\"ms\"]>=0"' "edt --json: shape, occupied voxels, range of the written field"
check '[ ! -s "$dir/edt.err" ]' "edt --json: no summary line on stderr"

# dataset generate: files, samples and arrivals per goal.
"$rhap" dataset generate --minutes 1 --seed 2 "$dir/w.csv" --json >"$dir/gen.json" 2>/dev/null
check '$py -c "
import json; j=json.load(open(\"$dir/gen.json\"))
rows=[l for l in open(\"$dir/w.csv\") if l.strip() and not l.startswith((\"#\",\"t_s\"))]
assert j[\"samples\"]==len(rows)>0 and j[\"tracks\"]==j[\"walkers\"]==2, (j, len(rows))
assert len(j[\"goals\"])==4 and all({\"x_m\",\"y_m\",\"arrivals\"}<=set(g) for g in j[\"goals\"]), j
assert j[\"goals_file\"].endswith(\"w.goals.txt\") and j[\"map\"].endswith(\"w.map.yaml\")"' \
  "dataset generate --json: samples match the CSV, four goals with arrivals, file names"

# demo: timings and the exactness check, both pictures written.
"$rhap" demo --out "$dir/demo" --json >"$dir/demo.json" 2>/dev/null
check '$py -c "
import json, os; j=json.load(open(\"$dir/demo.json\"))
assert j[\"static_map\"][\"size\"]==[150,92,40] and j[\"static_map\"][\"occupied\"]>0, j
assert j[\"max_abs_diff_m\"]<1e-4 and j[\"compared_voxels\"]>0 and j[\"steps\"]==20, j
assert all(j[k]>0 for k in (\"edt_ms\",\"materialised_ms\",\"recompute_ms\")), j
assert all(os.path.getsize(p)>0 for p in j[\"pictures\"]), j"' \
  "demo --json: arena, exact composites, timings, pictures"

# perceive frame: the frame size, depth returns and the people in view.
"$rhap" perceive frame --scenario side_by_side --time 4 --out "$dir/f.png" --json >"$dir/f.json" \
  2>/dev/null
check '$py -c "
import json; j=json.load(open(\"$dir/f.json\"))
assert j[\"width\"]==640 and j[\"height\"]==480 and j[\"depth_range_m\"]==[0.5,8.0], j
assert 0<j[\"valid_depth_pixels\"]<=640*480 and len(j[\"people\"])==2, j
assert any(p[\"pixels\"]>0 for p in j[\"people\"]) and j[\"scenario\"]==\"side_by_side\", j"' \
  "perceive frame --json: size, depth returns, two people, at least one in view"
check '[ -s "$dir/f.png" ]' "perceive frame --json still writes the PNG"
check '$py -c "
import struct; w,h=struct.unpack(\">II\", open(\"$dir/f.png\",\"rb\").read()[16:24])
assert w==1280 and h>480, (w,h)"' "perceive frame PNG: RGB | depth with the depth colour scale below"

exit $fail
