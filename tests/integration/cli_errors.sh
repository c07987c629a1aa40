#!/usr/bin/env bash
# Bad input to the CLI: a clear message naming the file and exit code 2, never a crash.
set -uo pipefail
rhap=$1
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
fail=0
source "$(dirname "$0")/lib.bash"
printf 'not a numpy file' > "$dir/bad.npy"
# A 1-D uint8 array (valid .npy, wrong rank for edt).
printf '\x93NUMPY\x01\x00\x76\x00{'"'"'descr'"'"': '"'"'|u1'"'"', '"'"'fortran_order'"'"': False, '"'"'shape'"'"': (4,), }' > "$dir/rank1.npy"
python3 - "$dir/rank1.npy" <<'PY'
import sys
p = sys.argv[1]
h = b"{'descr': '|u1', 'fortran_order': False, 'shape': (4,), }"
h = h + b" " * (118 - 10 - len(h) - 1) + b"\n"
open(p, "wb").write(b"\x93NUMPY\x01\x00" + len(h).to_bytes(2, "little") + h + b"\x00\x01\x00\x01")
h2 = b"{'descr': '|u1', 'fortran_order': False, 'shape': (2, 2), }"
h2 = h2 + b" " * (118 - 10 - len(h2) - 1) + b"\n"
open(p.replace("rank1", "ok2d"), "wb").write(b"\x93NUMPY\x01\x00" + len(h2).to_bytes(2, "little") + h2 + b"\x00\x01\x00\x00")
open(p.replace("rank1", "truncated"), "wb").write(b"\x93NUMPY\x01\x00" + len(h2).to_bytes(2, "little") + h2 + b"\x00")
PY
printf 'resolution: 0.05\norigin: [0, 0, 0]\n' > "$dir/noimage.yaml"
printf 'image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n' > "$dir/badpgm.yaml"
printf 'P5\n0 4\n255\n' > "$dir/m.pgm"

expect 2 "missing.npy" -- "$rhap" edt "$dir/missing.npy" "$dir/o.npy"
expect 2 "bad.npy" -- "$rhap" edt "$dir/bad.npy" "$dir/o.npy"
expect 2 "rank 1" -- "$rhap" edt "$dir/rank1.npy" "$dir/o.npy"
expect 2 "truncated" -- "$rhap" edt "$dir/truncated.npy" "$dir/o.npy"
expect 2 "voxel" -- "$rhap" edt "$dir/ok2d.npy" "$dir/o.npy" --voxel-size 0
expect 2 "voxel" -- "$rhap" edt "$dir/ok2d.npy" "$dir/o.npy" --voxel-size nan
expect 2 "no/such/dir" -- "$rhap" edt "$dir/ok2d.npy" "$dir/no/such/dir/o.npy"
expect 2 "image" -- "$rhap" field "$dir/noimage.yaml" --png "$dir/x.png"
expect 2 "m.pgm" -- "$rhap" field "$dir/badpgm.yaml" --png "$dir/x.png"
expect 2 "" -- "$rhap" edt
expect 2 "" -- "$rhap" nosuchcommand
# And the good path works, including --help on every command.
"$rhap" edt "$dir/ok2d.npy" "$dir/o.npy" || { echo "FAIL: good edt"; fail=1; }
# rhap plan: a given --states / --time is used or refused, never replaced by a default.
scene="${2:-.}/examples/scenes/point2d_boxes.yaml"
for bad in "--states 0" "--states -5"; do
  expect 2 "states" -- "$rhap" plan --scene "$scene" $bad
done
for bad in "--time 0" "--time -5" "--time nan"; do
  expect 2 "time" -- "$rhap" plan --scene "$scene" $bad
done
# A PNG map whose header promises 100000 × 100000 pixels (beyond the 2^30 read) is bad input.
/usr/bin/python3 - "$dir" <<'PY'
import struct, sys, zlib
def chunk(t, d): return struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d) & 0xffffffff)
ihdr = struct.pack('>IIBBBBB', 100000, 100000, 8, 0, 0, 0, 0)
png = b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', ihdr) + chunk(b'IDAT', zlib.compress(b'\0' * 10)) + chunk(b'IEND', b'')
open(sys.argv[1] + '/huge.png', 'wb').write(png)
open(sys.argv[1] + '/huge_map.yaml', 'w').write('image: huge.png\nresolution: 0.1\norigin: [0, 0, 0]\n')
PY
expect 2 "huge.png: cannot decode the PNG: the PNG header promises 100000 x 100000 pixels" -- "$rhap" field "$dir/huge_map.yaml" --png "$dir/h.png"
# A one-sample track file has no prediction problem: the error names the dataset.
printf 't_s,id,x_m,y_m\n0,1,1,1\n' >"$dir/one.csv"
expect 2 "one: no prediction problem" -- "$rhap" predict eval --dataset "$dir/one.csv"
# A collision-free plan that is too fast for the robot is not called collision_free.
"$rhap" plan --scene "${2:-.}/examples/scenes/hsr_table_reach.yaml" --time 2 --json >"$dir/fast.json" 2>/dev/null
check 'grep -q "\"status\": \"over_velocity_limit\"" "$dir/fast.json" && grep -q "\"collision_free\": false" "$dir/fast.json"' \
  "rhap plan: a table reach in 2 s is over_velocity_limit, not collision_free"
check 'grep -q "needs at least 18.82" "$dir/fast.json"' "… and says the move needs at least 18.8 s at the limits"
# A scene whose voxel count wraps in 64 bits is refused (it used to crash in mark_box).
printf 'dimensions: 2\nsize: [4294967296, 4294967296]\nvoxel_size_m: 0.1\norigin_m: [0, 0]\nboxes:\n  - {min: [0, 0], max: [1, 1]}\n' > "$dir/huge.yaml"
expect 2 "voxels" -- "$rhap" plan --scene "$dir/huge.yaml" --robot point --start "0.5, 0.5" --goal "0.6, 0.6" --time 5
for c in edt field demo "bench distance"; do
  $rhap $c --help > /dev/null || { echo "FAIL: rhap $c --help"; fail=1; }
done
exit $fail
