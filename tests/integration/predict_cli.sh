#!/usr/bin/env bash
# The prediction CLI end to end on generated Oxford-IHM-like data: dataset generate, goals
# discover (only true goals), predict eval --json (rows with method/horizon/ade/fde and
# kade/kfde/nll; rhap beats CVM from 3.2 s, with the paper's preset and with the defaults, with
# goals from the file and discovered), --shard + predict merge = the unsharded table, --plot,
# --diagnose / --plot-worst, and bad input (exit 2, the file and line named).
set -uo pipefail
rhap=$1
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
py=/usr/bin/python3; [ -x "$py" ] || py=python3
fail=0
source "$(dirname "$0")/lib.bash"

"$rhap" dataset generate --minutes 4 --seed 3 "$dir/w.csv" --png "$dir/w.png" >/dev/null 2>&1
check '[ -s "$dir/w.csv" ] && [ -s "$dir/w.goals.txt" ] && [ -s "$dir/w.map.yaml" ] && [ -s "$dir/w.png" ]' \
  "generate writes CSV, goals, map and picture"
"$rhap" goals discover --dataset "$dir/w.csv" --true-goals "$dir/w.goals.txt" --json \
  --png "$dir/g.png" >"$dir/g.json" 2>"$dir/g.err"
check 'grep -q "drawing the map .*w.map.yaml under the visits" "$dir/g.err" && [ -s "$dir/g.png" ]' \
  "goals discover --png draws the map written beside the tracks under the visits"
# Recall depends on the recording (a goal whose pauses straddle a cell border can fall under
# half the peak; the unit test WalkerDataset.GoalDiscovery… measures it over six recordings):
# here every discovered goal must be a true one, and the JSON must say how far each true goal is.
check '$py -c "
import json,math; j=json.load(open(\"$dir/g.json\"))
true=[tuple(map(float,l.replace(\",\",\" \").split()[:2])) for l in open(\"$dir/w.goals.txt\") if l.strip() and not l.startswith(\"#\")]
assert 1<=len(j[\"goals\"])<=4, j[\"goals\"]
assert all(min(math.hypot(g[\"x_m\"]-x,g[\"y_m\"]-y) for x,y in true)<0.5 for g in j[\"goals\"]), j[\"goals\"]
assert len(j[\"true_goals\"])==4 and all(\"nearest_found_m\" in t for t in j[\"true_goals\"])"' \
  "every discovered goal lies within 0.5 m of a true goal; --json gives each true goal's distance"

base=(--dataset "$dir/w.csv" --map "$dir/w.map.yaml" --preset oxford-ihm)
eval_args=("${base[@]}" --goals "$dir/w.goals.txt" --methods cvm,lvm,rhap,rhap-no-intent)
"$rhap" predict eval "${eval_args[@]}" --json --plot "$dir/p.png" >"$dir/all.json" 2>"$dir/err.txt"
check '[ -s "$dir/p.png" ] && grep -q "problems" "$dir/err.txt"' "plot written, progress on stderr"
check '$py -c "
import json; j=json.load(open(\"$dir/all.json\"))
rows={(r[\"method\"],r[\"horizon_s\"]):r for r in j[\"rows\"]}
assert len(rows)==16
for h in (3.2,4.8,8.0):
  assert rows[(\"rhap\",h)][\"ade\"] < rows[(\"cvm\",h)][\"ade\"], h
  assert rows[(\"rhap\",h)][\"fde\"] < rows[(\"cvm\",h)][\"fde\"], h
  assert \"ade_std\" in rows[(\"rhap\",h)] and \"fde_std\" in rows[(\"rhap\",h)]"' \
  "--json rows; rhap beats CVM at 3.2, 4.8, 8.0 s"
"$rhap" predict eval --dataset "$dir/w.csv" --map "$dir/w.map.yaml" --goals "$dir/w.goals.txt" \
  --methods cvm,rhap --json --diagnose-horizon 3.2 --plot-worst 4 "$dir/worst.png" \
  >"$dir/def.json" 2>/dev/null
"$rhap" predict eval --dataset "$dir/w.csv" --map "$dir/w.map.yaml" --methods cvm,rhap --json \
  --protocol atlas-causal >"$dir/disc.json" 2>/dev/null
check '[ -s "$dir/worst.png" ] && $py -c "
import json
for f in (\"$dir/def.json\", \"$dir/disc.json\"):
  rows={(r[\"method\"],r[\"horizon_s\"]):r for r in json.load(open(f))[\"rows\"]}
  for h in (3.2,4.8,8.0):
    assert rows[(\"rhap\",h)][\"ade\"] < rows[(\"cvm\",h)][\"ade\"], (f, h)
    assert rows[(\"rhap\",h)][\"kade\"] <= rows[(\"rhap\",h)][\"ade\"] + 1e-9, (f, h)
    assert rows[(\"cvm\",h)][\"kade\"] == rows[(\"cvm\",h)][\"ade\"] and \"nll\" in rows[(\"cvm\",h)]"' \
  "defaults and discovered goals beat CVM; kADE <= ADE; --plot-worst writes a PNG"
"$rhap" predict eval "${base[@]}" --goals "$dir/w.goals.txt" --methods cvm --diagnose \
  >"$dir/diag.txt" 2>/dev/null
check 'grep -q "| cause | people" "$dir/diag.txt"' "--diagnose prints the cause table"
"$rhap" predict eval "${eval_args[@]}" --shard 0/2 --out "$dir/s0.json" >/dev/null 2>&1
"$rhap" predict eval "${eval_args[@]}" --shard 1/2 --json >"$dir/s1.json" 2>/dev/null
"$rhap" predict merge "$dir/s0.json" "$dir/s1.json" --json >"$dir/merged.json" 2>/dev/null
check '$py -c "
import json; a=json.load(open(\"$dir/all.json\"))[\"rows\"]; b=json.load(open(\"$dir/merged.json\"))[\"rows\"]
assert len(a)==len(b)
for x,y in zip(a,b):
  assert x[\"method\"]==y[\"method\"] and x[\"problems\"]==y[\"problems\"]
  assert abs(x[\"ade\"]-y[\"ade\"])<1e-9 and abs(x[\"fde_std\"]-y[\"fde_std\"])<1e-9"' \
  "two shards merge to the unsharded table"

printf 't_s,id,x_m,y_m\n0.0,1,0.5,0.5\n0.1,1,0.6\n' > "$dir/short.csv"
printf 't_s,id,x_m,y_m\n0.0,1,0.5,abc\n' > "$dir/nan.csv"
printf 't,id,x,y\n0.0,1,0.5,0.5\n' > "$dir/header.csv"
expect 2 "short.csv:3" -- "$rhap" predict eval --dataset "$dir/short.csv"
expect 2 "nan.csv:2" -- "$rhap" predict eval --dataset "$dir/nan.csv"
expect 2 "header" -- "$rhap" predict eval --dataset "$dir/header.csv"
expect 2 "missing.txt" -- "$rhap" predict eval "${base[@]}" --goals "$dir/missing.txt"
expect 2 "unknown method" -- "$rhap" predict eval "${base[@]}" --methods cvm,oracle
expect 2 "horizon" -- "$rhap" predict eval "${eval_args[@]}" --horizons 1.7
expect 2 "shard" -- "$rhap" predict eval "${eval_args[@]}" --shard 2/2
expect 2 "plot-worst" -- "$rhap" predict eval "${eval_args[@]}" --plot-worst 0 "$dir/x.png"
expect 2 "homography" -- "$rhap" predict eval --dataset "$dir/w.csv" --map "$dir/p.png"
expect 2 "expected 2 shards" -- "$rhap" predict merge "$dir/s0.json"
expect 2 "minutes" -- "$rhap" dataset generate --minutes 0 "$dir/x.csv"
exit $fail
