#!/usr/bin/env bash
# rhap edt against scipy.ndimage.distance_transform_edt (Debian python3-scipy, /usr/bin/python3):
# exact equality of unsigned distances in voxels on seeded random 2-D and 3-D grids, and the
# signed field in metres. Skips (77) when scipy is not installed.
set -euo pipefail
rhap=$1
py=/usr/bin/python3
if ! $py -c "import numpy, scipy.ndimage" 2>/dev/null; then
  echo "SKIP: /usr/bin/python3 lacks numpy/scipy (apt install python3-scipy)"; exit 77
fi
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
$py - "$rhap" "$dir" <<'PY'
import subprocess, sys
import numpy as np
from scipy.ndimage import distance_transform_edt as edt
rhap, d = sys.argv[1], sys.argv[2]
rng = np.random.default_rng(2024)
cases = [((64, 80), 0.05, np.uint8), ((300, 7), 0.2, np.bool_), ((1, 50), 0.5, np.int32),
         ((23, 17, 31), 0.05, np.uint8), ((40, 40, 40), 0.2, np.float32), ((5, 64, 3), 0.01, np.float64),
         ((48, 32, 16), 0.5, np.uint8)]
for i, (shape, frac, dtype) in enumerate(cases):
    occ = (rng.random(shape) < frac).astype(dtype)
    src, out = f"{d}/in{i}.npy", f"{d}/out{i}.npy"
    np.save(src, occ)
    subprocess.run([rhap, "edt", src, out], check=True)
    got, want = np.load(out), edt(occ == 0)
    assert got.shape == want.shape and got.dtype == np.float64, (got.shape, got.dtype)
    if not np.array_equal(got, want):
        bad = np.argwhere(got != want)[:5]
        sys.exit(f"unsigned mismatch {shape} frac {frac}: at {bad.tolist()} got {got[tuple(bad[0])]} want {want[tuple(bad[0])]}")
    # Signed, in metres: EDT(free) - EDT(occupied), times the voxel size.
    subprocess.run([rhap, "edt", src, out, "--signed", "--voxel-size", "0.05"], check=True)
    want_s = (edt(occ == 0) - edt(occ != 0)) * 0.05
    got_s = np.load(out)
    err = np.max(np.abs(got_s - want_s))
    if not err < 1e-5:
        sys.exit(f"signed mismatch {shape}: max error {err}")
    print(f"ok {shape} {np.dtype(dtype).name} occupancy {frac}: exact unsigned, signed max error {err:.2e} m")
PY
