#!/usr/bin/env bash
# Outputs are complete or absent: a command that fails after part of its work — a later output
# that cannot be written, a bad output found late — leaves none of its outputs and no temporary
# file; a command that reads and writes the same file either works or refuses clearly.
set -uo pipefail
rhap=$1
src=${2:-.}
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
fail=0
source "$(dirname "$0")/lib.bash"
cd "$dir" || exit 1
scene="$src/examples/scenes/point2d_boxes.yaml"
# nothing_left FOLDER 'what': the folder holds no file but the listed ones (and no temporary).
only() {
  local folder=$1 want=$2 what=$3 got
  got=$(cd "$folder" && ls -A | sort | tr '\n' ' ')
  check "[ \"$got\" = \"$want\" ]" "$what (left: '$got')"
}

# dataset generate writes four files; the map's YAML (the third) cannot be written: none stays.
mkdir gen1 && mkdir gen1/d.map.yaml
expect 2 "d.map.yaml" -- "$rhap" dataset generate --minutes 0.2 gen1/d.csv
only gen1 "d.map.yaml " "dataset generate, YAML unwritable: no .csv, .goals.txt, .pgm or temporary"
# ... the map's image (written after the YAML was begun) cannot be written: none stays.
mkdir gen2 && mkdir gen2/d.map.pgm
expect 2 "d.map.pgm" -- "$rhap" dataset generate --minutes 0.2 gen2/d.csv
only gen2 "d.map.pgm " "dataset generate, PGM unwritable: no .csv, .goals.txt, .yaml or temporary"
# ... a --png into a missing folder is refused before the walkers are simulated.
mkdir gen3
expect 2 "does not exist" -- "$rhap" dataset generate --minutes 0.2 gen3/d.csv --png gen3/no/x.png
only gen3 "" "dataset generate, --png into a missing folder: nothing written"
# All four written; then regenerated in place from its own map and goals (read before written).
mkdir gen4
"$rhap" dataset generate --minutes 0.2 gen4/d.csv >/dev/null 2>&1
only gen4 "d.csv d.goals.txt d.map.pgm d.map.yaml " "dataset generate: the four files, no temporary"
"$rhap" dataset generate --minutes 0.2 --seed 2 --map gen4/d.map.yaml --goals gen4/d.goals.txt \
  gen4/d.csv >/dev/null 2>gen4.err
check "[ \$? = 0 ] && [ \$(wc -l <gen4/d.csv) -gt 10 ] && grep -q '^image:' gen4/d.map.yaml" \
  "dataset generate with --map/--goals the files it writes: works (read fully before writing)"
only gen4 "d.csv d.goals.txt d.map.pgm d.map.yaml " "... and leaves no temporary"

# plan --csv ok.csv --png into a missing folder: refused before planning, no ok.csv.
mkdir plan1
expect 2 "no/dir" -- "$rhap" plan --scene "$scene" --robot point --csv plan1/ok.csv --png plan1/no/dir/x.png
only plan1 "" "plan, --png into a missing folder: no CSV"
# --png names a folder: refused, no CSV.
mkdir -p plan2/x.png
expect 2 "is a folder" -- "$rhap" plan --scene "$scene" --robot point --csv plan2/ok.csv --png plan2/x.png
only plan2 "x.png " "plan, --png a folder: no CSV"
# --csv is the scene itself: refused, the scene untouched.
cp "$scene" s.yaml
expect 2 "is also the input --scene" -- "$rhap" plan --scene s.yaml --robot point --csv s.yaml
check "cmp -s s.yaml '$scene'" "plan --csv = --scene: the scene is left as it was"
expect 2 "is also the output of --csv" -- "$rhap" plan --scene "$scene" --robot point --csv t.csv --png t.csv
# Both outputs written: both there, no temporary.
mkdir plan3
"$rhap" plan --scene "$scene" --robot point --csv plan3/t.csv --png plan3/t.png >/dev/null 2>&1
only plan3 "t.csv t.png " "plan --csv --png: both files, no temporary"

# edt IN IN: the array is read fully, then replaced by its distance transform.
/usr/bin/python3 -c "
h = b\"{'descr': '|u1', 'fortran_order': False, 'shape': (3, 3), }\"
h = h + b' ' * (118 - 10 - len(h) - 1) + b'\\n'
open('g.npy', 'wb').write(b'\\x93NUMPY\\x01\\x00' + len(h).to_bytes(2, 'little') + h + bytes([1,0,0, 0,0,0, 0,0,0]))"
"$rhap" edt g.npy g.npy 2>/dev/null
check "/usr/bin/python3 -c \"
import struct; b=open('g.npy','rb').read(); n=int.from_bytes(b[8:10],'little'); d=b[10+n:]
v=struct.unpack('<9d', d); assert b'<f8' in b[:10+n] and v[0]==0 and abs(v[8]-8**0.5)<1e-12, v\"" \
  "edt IN IN: works, the file now holds the float64 distances"
check "[ \$(ls -A | grep -c '\.tmp-') = 0 ]" "edt IN IN: no temporary"

# sim: the plot and the replay go together; two outputs with one name are refused up front.
expect 2 "is also the output of --html" -- "$rhap" sim --scenario half_wall --seeds 1 --html r.html --plot r.html
# ... after the runs, the second run's MCAP file cannot be written (its name is a folder): the
# plot, the replay and the first MCAP file, all written by then, are removed again.
mkdir -p sim1/m-change_of_places-cvm-0.mcap
cd sim1 || exit 1
expect 2 "m-change_of_places-cvm-0.mcap: cannot open for writing" -- "$rhap" sim \
  --scenario change_of_places --method rhap,cvm --seeds 1 --plot p.png --html r.html --mcap m.mcap
cd ..
only sim1 "m-change_of_places-cvm-0.mcap " "sim, a late output unwritable: no plot, replay, MCAP or temporary"
# goals discover --png into a missing folder: refused before the work.
"$rhap" dataset generate --minutes 0.2 gd.csv >/dev/null 2>&1
expect 2 "does not exist" -- "$rhap" goals discover --dataset gd.csv --png no/dir/h.png
expect 2 "is also the input --dataset" -- "$rhap" predict eval --dataset gd.csv --plot gd.csv
check "[ \$(ls -A | grep -c '\.tmp-') = 0 ]" "no temporary left in the working folder"
exit $fail
