#!/usr/bin/env bash
# The bad-input table of docs/reliability.md, one row per case: each command exits 2 and says
# what was wrong and where (the fragment checked). RHAP_TABLE=FILE also writes the rows as the
# table's Markdown (`bash tests/integration/bad_inputs.sh build/bin/rhap . ` regenerates it).
set -uo pipefail
rhap=$1
src=${2:-.}
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
fail=0
source "$(dirname "$0")/lib.bash"
cd "$dir" || exit 1
scenes="$src/examples/scenes"
robots="$src/examples/robots"

# row 'what the input is' 'fragment of the message' -- command...
row() {
  local what=$1 pattern=$2; shift 3
  expect 2 "$pattern" -- "$@"
  if [ -n "${RHAP_TABLE:-}" ]; then
    local msg; msg=$("$@" 2>&1 >/dev/null | grep -m1 'error' | sed 's/^rhap: error: //; s/|/\\|/g')
    local cmd; cmd=$(printf '%s ' "${@:2}" | sed "s|$src/||g; s|$dir/||g; s/ *$//")
    printf '| %s | `rhap %s` | %s |\n' "$what" "$cmd" "$msg" >>"$RHAP_TABLE"
  fi
}

# Inputs.
printf 't_s,id,x_m,y_m\n' >line.csv
for i in $(seq 0 30); do printf '%s,1,%s,0.5\n' "$(awk "BEGIN{print 0.4*$i}")" "$(awk "BEGIN{print 0.3*$i}")" >>line.csv; done
(head -5 line.csv; echo "1.6,1,7,7"; tail -n +6 line.csv) >dup.csv
(head -1 line.csv; sed -n 3p line.csv; sed -n 2p line.csv; tail -n +4 line.csv) >order.csv
printf 't_s,id,x_m,y_m\n0,1,1,1\n' >one.csv
(cat line.csv; echo "12.4,1,nan,0.5") >nan.csv
(cat line.csv; echo "12.4,1,1,inf") >inf.csv
printf 't_s,id,x_m\n0,1,1\n' >columns.csv
: >empty_goals.txt
printf '0 0 0\n0 0 0\n0 0 1\n' >singular_H.txt
printf 'P2\n4 4\n255\n' >map.pgm; for i in $(seq 16); do printf '255 ' >>map.pgm; done
printf '0 0 0\n' >bad_obstacles.txt
printf '{"track": {"f": 0, "p": 1, "x": 1e999, "y": 0}}\n' >overflow.ndjson
printf 'P5\n40000 40000\n255\n0123456789' >big.pgm
printf 'image: big.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n' >big.yaml
printf 'image: map.pgm\nresolution: 1e-300\norigin: [0, 0, 0]\n' >tiny.yaml
printf 'resolution: 0.05\norigin: [0, 0, 0]\n' >noimage.yaml
printf 'not a numpy file' >bad.npy
/usr/bin/python3 -c "
h = b\"{'descr': '|u1', 'fortran_order': False, 'shape': (2, 2), }\"
h = h + b' ' * (118 - 10 - len(h) - 1) + b'\\n'
open('grid.npy', 'wb').write(b'\\x93NUMPY\\x01\\x00' + len(h).to_bytes(2, 'little') + h + b'\\x00\\x01\\x00\\x00')"
printf 'name: x\ndimensions: 2\nsize: [4294967296, 4294967296]\nvoxel_size_m: 0.1\norigin_m: [0, 0]\n' >huge.yaml
printf 'name: x\ndimensions: 2\nsize: [80000, 80000]\nvoxel_size_m: 0.1\norigin_m: [0, 0]\n' >wide.yaml
printf 'name: x\nname: y\ndimensions: 2\nsize: [10, 10]\nvoxel_size_m: 0.1\norigin_m: [0, 0]\n' >twice.yaml
printf '? [a, b]\n: 1\nname: x\n' >complex.yaml
/usr/bin/python3 - "$src" <<'PY'
import sys
src = sys.argv[1]
urdf = open(src + '/examples/robots/planar_3link.urdf').read()
open('loop.urdf', 'w').write(urdf.replace('</robot>', '  <joint name="loop" type="fixed">\n'
    '    <parent link="tool"/>\n    <child link="link1"/>\n  </joint>\n</robot>'))
sph = open(src + '/examples/robots/planar_3link_spheres.yaml').read()
open('nolink.yaml', 'w').write(sph.replace('{link: link1,', '{link: nolink,', 1))
sc = open(src + '/examples/scenarios/half_wall.yaml').read().replace('../scenes/', src + '/examples/scenes/')
open('inside.yaml', 'w').write(sc.replace('  - start: [3.0, 1.2]', '  - start: [3.0, -1.1]'))
open('forever.yaml', 'w').write(sc.replace('timeout_s: 120', 'timeout_s: 1e12'))
head, people = sc.split('people:\n')
person = '  - {start: [3.0, 1.2], route: [[-3.0, 1.2]]}\n'
open('crowd.yaml', 'w').write(head + 'people:\n' + person * 2000)
open('goals.yaml', 'w').write(sc.replace('person_goals: [[-3.0, 1.2], [3.0, 1.2]]',
    'person_goals: [&g [-3.0, 1.2], ' + ', '.join(['*g'] * 299999) + ']'))
open('wide3.yaml', 'w').write('name: wide3\ndimensions: 3\nsize: [40000, 40000, 4]\n'
                              'voxel_size_m: 0.05\norigin_m: [-3.975, -2.375, 0.025]\n')
open('widesc.yaml', 'w').write(sc.replace(src + '/examples/scenes/ihm_hall.yaml', 'wide3.yaml'))
bomb = 'a: &a ["x","x","x","x","x","x","x","x","x"]\n'
for i in range(1, 10):
    p, n = chr(96 + i), chr(97 + i)
    bomb += n + ': &' + n + ' [' + ','.join(['*' + p] * 9) + ']\n'
open('bomb.yaml', 'w').write('planner:\n  qc: 1\n' + bomb)
PY
printf 'planner:\n  lm:\n    max_iteration: 1\n' >typo.yaml

# Tracks and datasets.
row 'a person at one time with two positions' 'appears again with a different position' -- \
  "$rhap" predict eval --dataset dup.csv
row 'out-of-order timestamps' 'goes back in time' -- "$rhap" predict eval --dataset order.csv
row 'a track of one sample' 'no prediction problem' -- "$rhap" predict eval --dataset one.csv
row 'a NaN position' "field 'x_m' is not finite" -- "$rhap" predict eval --dataset nan.csv
row 'an infinite position' "field 'y_m' is not finite" -- "$rhap" predict eval --dataset inf.csv
row 'a CSV without a y column' 'y_m' -- "$rhap" predict eval --dataset columns.csv
row 'a number beyond double in ATLAS ndjson' 'number overflow' -- \
  "$rhap" predict eval --dataset overflow.ndjson
row 'an empty goal file' 'no goal lies near the tracks' -- \
  "$rhap" predict eval --dataset line.csv --goals empty_goals.txt
row 'a singular homography' 'singular' -- \
  "$rhap" predict eval --dataset line.csv --map map.pgm --homography singular_H.txt
row 'a point obstacle of radius 0' 'radius' -- \
  "$rhap" predict eval --dataset line.csv --obstacles bad_obstacles.txt
row 'a missing track file' 'not found' -- "$rhap" predict eval --dataset nosuch.csv
row '--shard 3/2' 'must be k/N with 0 <= k < N' -- \
  "$rhap" predict eval --dataset line.csv --shard 3/2
# Maps, fields and arrays.
row 'a PGM promising 40000 × 40000 pixels with 10 bytes' 'truncated PGM pixel block' -- \
  "$rhap" field big.yaml --png out.png
row 'a map resolution of 1e-300 m' "it must lie in \[0.0001, 100\]" -- "$rhap" field tiny.yaml --png out.png
row 'a map YAML without an image' 'image' -- "$rhap" field noimage.yaml --png out.png
row 'a file that is not .npy' 'bad magic' -- "$rhap" edt bad.npy out.npy
row 'a voxel size of 0' 'voxel' -- "$rhap" edt grid.npy out.npy --voxel-size 0
row 'an output in a folder that does not exist' 'no/such/dir' -- \
  "$rhap" plan --scene "$scenes/point2d_boxes.yaml" --robot point --csv no/such/dir/t.csv
# Scenes, robots and parameter files.
row 'a scene of 2^32 × 2^32 cells' 'more voxels than can be counted' -- \
  "$rhap" plan --scene huge.yaml --robot point --start 0.5,0.5 --goal 0.6,0.6 --time 5
row 'a scene of 80000 × 80000 cells (each grid fits the memory limit, all of them do not)' \
  'more than the memory limit' -- \
  "$rhap" plan --scene wide.yaml --robot point --start 0.5,0.5 --goal 0.6,0.6 --time 5
row 'a key given twice' 'name: appears twice' -- "$rhap" plan --scene twice.yaml --robot point
row "a complex YAML key ('? [a, b]')" 'complex key' -- "$rhap" plan --scene complex.yaml --robot point
row 'a YAML alias bomb' "unknown section 'a'" -- \
  "$rhap" plan --scene "$scenes/point2d_boxes.yaml" --robot point --config bomb.yaml
row 'a misspelt parameter' "unknown key 'max_iteration'" -- \
  "$rhap" plan --scene "$scenes/point2d_boxes.yaml" --robot point --config typo.yaml
row 'a URDF whose joints close a loop' 'kinematic loop' -- \
  "$rhap" plan --scene "$scenes/point2d_boxes.yaml" --robot loop.urdf --spheres "$robots/planar_3link_spheres.yaml"
row 'a sphere on a link the URDF does not have' "unknown link 'nolink'" -- \
  "$rhap" plan --scene "$scenes/point2d_boxes.yaml" --robot "$robots/planar_3link.urdf" --spheres nolink.yaml
row '--states 0' 'must be >= 2' -- "$rhap" plan --scene "$scenes/point2d_boxes.yaml" --robot point --states 0
row '--time nan' 'must be a finite number of seconds > 0' -- \
  "$rhap" plan --scene "$scenes/point2d_boxes.yaml" --robot point --time nan
row '--check-inter -1' 'check_inter = -1 must be >= 0' -- \
  "$rhap" plan --scene "$scenes/point2d_boxes.yaml" --robot point --check-inter -1
# Simulation.
row 'a scenario person starting inside an obstacle' 'starts inside an obstacle' -- \
  "$rhap" sim --scenario inside.yaml --method rhap --seeds 1
row 'a scenario timeout of 1e12 s' 'allowed: > 0 and <= 3600 s' -- \
  "$rhap" sim --scenario forever.yaml --method rhap --seeds 1
row 'a scenario with 2000 people' 'people: 2000 people; allowed at most 64' -- \
  "$rhap" sim --scenario crowd.yaml --method rhap --seeds 1
row 'a scenario with 300000 (aliased) goals' 'person_goals: 300000 goals; allowed at most 256' -- \
  "$rhap" sim --scenario goals.yaml --method rhap --seeds 1
row 'a scenario on a scene of 40000 × 40000 × 4 voxels (each grid fits, all do not)' \
  'more than the memory limit' -- "$rhap" sim --scenario widesc.yaml --method rhap --seeds 1 --jobs 1
row '--max-memory-gib 0' 'it must lie in (0, 1048576\] GiB' -- \
  "$rhap" --max-memory-gib 0 plan --scene "$scenes/point2d_boxes.yaml" --robot point
row '--jobs -4' 'must be >= 0' -- "$rhap" sim --scenario half_wall --jobs -4 --seeds 1
row '--detect-every 0 (before any run)' 'must be >= 1' -- \
  "$rhap" sim --scenario half_wall --sensing rgbd --detect-every 0 --seeds 1
row '--camera-hz 0 (before any run)' 'must be > 0' -- \
  "$rhap" sim --scenario half_wall --sensing rgbd --camera-hz 0 --seeds 1
row 'an HTML replay into a folder that does not exist (before any run)' 'does not exist' -- \
  "$rhap" sim --scenario half_wall --html /no/dir/x.html --seeds 1
row 'an unknown scenario name' 'nosuch' -- "$rhap" sim --scenario nosuch --seeds 1
row 'dataset generate of 1e9 minutes' 'must lie in (0, 86400\] (a day' -- "$rhap" dataset generate --minutes 1e9 gen
exit $fail
