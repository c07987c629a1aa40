#!/usr/bin/env bash
# rhap robot spherize: fits spheres to the HSR-like URDF's collision geometry (boxes, cylinders, a
# sphere, an STL mesh), each link covered >= 95 % with no sphere protruding past the tolerance;
# the fitted spheres plan the HSR table reach collision-free, and the same spheres rewritten in
# cuRobo's collision_spheres format plan it identically. Bad input exits 2 naming the problem.
# Skips (77) when the example files or /usr/bin/python3 are absent.
set -uo pipefail
rhap=$1
src=$2
. "$src/tests/integration/lib.bash"
scene=$src/examples/scenes/hsr_table_reach.yaml
urdf=$src/examples/robots/hsr_like.urdf
like=$src/examples/robots/hsr_like_spheres.yaml
py=/usr/bin/python3
for f in "$scene" "$urdf" "$like" "$py"; do
  if [ ! -e "$f" ]; then echo "SKIP: $f is absent"; exit 77; fi
done
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
fail=0

if ! "$rhap" robot spherize "$urdf" --out "$dir/spheres.yaml" --like "$like" --tolerance 0.02 \
    --png "$dir/spheres.png" --json > "$dir/fit.json"; then
  echo "FAIL: rhap robot spherize exited non-zero"; exit 1
fi
check '[ -s "$dir/spheres.png" ]' "spherize --png wrote a picture"
if ! "$rhap" plan --scene "$scene" --robot "$urdf" --spheres "$dir/spheres.yaml" --json \
    > "$dir/plan.json"; then
  echo "FAIL: rhap plan with the fitted spheres exited non-zero"; fail=1
fi
# The same spheres in cuRobo's format.
$py - "$dir/spheres.yaml" "$dir/curobo.yml" <<'PY'
import re, sys
lines = open(sys.argv[1]).read().splitlines()
head = [l for l in lines if re.match(r"^(name|base|joints):", l)]
links = {}
for l in lines:
    m = re.match(r"\s*- \{link: (\S+), centre: \[(.*)\], radius: (\S+)\}", l)
    if m:
        links.setdefault(m.group(1), []).append((m.group(2), m.group(3)))
with open(sys.argv[2], "w") as f:
    f.write("\n".join(head) + "\ncollision_spheres:\n")
    for link, spheres in links.items():
        f.write(f"  {link}:\n")
        for c, r in spheres:
            f.write(f"    - center: [{c}]\n      radius: {r}\n")
PY
if ! "$rhap" plan --scene "$scene" --robot "$urdf" --spheres "$dir/curobo.yml" --json \
    > "$dir/plan_curobo.json"; then
  echo "FAIL: rhap plan with the cuRobo-format spheres exited non-zero"; fail=1
fi
$py - "$dir/fit.json" "$dir/plan.json" "$dir/plan_curobo.json" <<'PY' || fail=1
import json, sys
fit, plan, cur = (json.load(open(p)) for p in sys.argv[1:4])
ok = True
def need(cond, what):
    global ok
    print(("ok: " if cond else "FAIL: ") + what)
    ok &= bool(cond)
links = {l["link"]: l for l in fit["links"]}
need(set(links) == {"base_link", "torso_link", "arm_flex_link", "arm_roll_link", "wrist_roll_link"},
     f"every link with collision geometry is fitted ({sorted(links)})")
for name, l in links.items():
    need(l["spheres"] >= 1 and l["coverage"] >= 0.95,
         f"{name}: {l['spheres']} spheres cover {100 * l['coverage']:.1f} % (>= 95 %)")
    need(l["max_protrusion_m"] <= fit["tolerance_m"] + 1e-9,
         f"{name}: largest protrusion {1000 * l['max_protrusion_m']:.2f} mm <= tolerance")
need(plan["collision_free"] is True and plan["status"] == "collision_free",
     f"the fitted spheres ({fit['total_spheres']}) plan the table reach collision-free "
     f"({plan['message']})")
need(cur["collision_free"] is True and cur["iterations"] == plan["iterations"]
     and cur["final_cost"] == plan["final_cost"],
     f"the cuRobo-format file plans identically ({cur['iterations']} iterations, "
     f"cost {cur['final_cost']} vs {plan['final_cost']})")
sys.exit(0 if ok else 1)
PY

# Bad input: exit 2 with a message naming the problem.
expect 2 "\-\-tolerance: must be > 0" -- "$rhap" robot spherize "$urdf" --out "$dir/x.yaml" \
  --tolerance -0.01
expect 2 "no link has <collision> geometry" -- "$rhap" robot spherize \
  "$src/examples/robots/planar_3link.urdf" --out "$dir/x.yaml"
sed 's|meshes/hsr_like_fingers.stl|meshes/hsr_like_fingers.dae|' "$urdf" > "$dir/dae.urdf"
expect 2 "link 'wrist_roll_link'.*unsupported mesh format '.dae'" -- "$rhap" robot spherize \
  "$dir/dae.urdf" --out "$dir/x.yaml"
expect 2 "cannot open URDF file" -- "$rhap" robot spherize "$dir/none.urdf" --out "$dir/x.yaml"
expect 2 "out" -- "$rhap" robot spherize "$urdf"
printf 'collision_spheres:\n  base_link:\n    - {center: [0, 0], radius: 0.1}\n' > "$dir/bad.yml"
expect 2 "bad.yml: collision_spheres.base_link\[0\].center" -- "$rhap" plan --scene "$scene" \
  --robot "$urdf" --spheres "$dir/bad.yml"
exit $fail
