#!/usr/bin/env bash
# rhap plan with a robot from URDF + sphere YAML: the HSR-like URDF on hsr_table_reach must plan
# collision-free (JSON collision_free: true, exit 0), and, being the same kinematics and spheres
# as the built-in hsr preset, reach the same iterations and final cost (1e-6 relative); the hsr
# --png holds a side view below the top view (taller than wide). Skips (77) when the example files
# or /usr/bin/python3 are absent.
set -euo pipefail
rhap=$1
src=$2
scene=$src/examples/scenes/hsr_table_reach.yaml
urdf=$src/examples/robots/hsr_like.urdf
spheres=$src/examples/robots/hsr_like_spheres.yaml
py=/usr/bin/python3
for f in "$scene" "$urdf" "$spheres" "$py"; do
  if [ ! -e "$f" ]; then echo "SKIP: $f is absent"; exit 77; fi
done
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
"$rhap" plan --scene "$scene" --robot "$urdf" --spheres "$spheres" --json > "$dir/urdf.json"
"$rhap" plan --scene "$scene" --robot hsr --json --png "$dir/hsr.png" > "$dir/hsr.json"
$py - "$dir/urdf.json" "$dir/hsr.json" "$dir/hsr.png" <<'PY'
import json, struct, sys
u, h = (json.load(open(p)) for p in sys.argv[1:3])
ok = True
def need(cond, what):
    global ok
    print(("ok: " if cond else "FAIL: ") + what)
    ok &= cond
# PNG IHDR: width and height; the side view below the top view makes the picture taller than wide.
width, height = struct.unpack(">II", open(sys.argv[3], "rb").read()[16:24])
need(height > width * 1.2, f"plan --png holds a side view below the top view ({width} x {height} px)")
need(u["collision_free"] is True and u["status"] == "collision_free",
     f"URDF robot '{u['robot']}' plans collision-free ({u['message']})")
need(u["iterations"] == h["iterations"],
     f"same iterations as the hsr preset ({u['iterations']} vs {h['iterations']})")
rel = abs(u["final_cost"] - h["final_cost"]) / abs(h["final_cost"])
need(rel < 1e-6, f"same final cost as the hsr preset ({u['final_cost']} vs {h['final_cost']}, rel {rel:.1e})")
sys.exit(0 if ok else 1)
PY
