#!/usr/bin/env bash
# The default case on three floors side by side: the built-in floor, a
# plane wall at z = 0 in its place, and a mesh of 10,082 triangles (a grid
# of 71 x 71 squares over the 0.825 mm box) in its place. In each round
# every floor runs once; prints each one's median particle-steps/s and the
# median of the rounds' ratios to the plane wall's. The mesh and the plane
# give the same particles.csv, bit for bit (checked).
#
# Usage: bench/mesh_floor.sh [FINEPACK_BINARY] [ROUNDS]   (default build/finepack, 3)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bin=$(realpath "${1:-$here/build/finepack}")
rounds=${2:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
/usr/bin/python3 - "$work/floor.stl" <<'PY'
import sys
L, n = 0.000825, 71  # the default case's box (15 cells of 1.1 x 50 um)
out = ["solid floor"]
def v(i, j):
    return (L * i / n, L * j / n, 0.0)
for j in range(n):
    for i in range(n):
        for t in ((v(i, j), v(i + 1, j), v(i + 1, j + 1)), (v(i, j), v(i + 1, j + 1), v(i, j + 1))):
            out.append("facet normal 0 0 1\nouter loop")
            out += ["vertex %.17g %.17g %.17g" % p for p in t]
            out.append("endloop\nendfacet")
out.append("endsolid floor")
open(sys.argv[1], "w").write("\n".join(out) + "\n")
PY
printf 'name = "plane_floor"\n[domain]\nfloor = false\n[[walls]]\nname = "plane"\ntype = "plane"\nnormal = [0, 0, 1]\n' >"$work/plane.toml"
printf 'name = "mesh_floor"\n[domain]\nfloor = false\n[[walls]]\nname = "mesh"\ntype = "mesh"\nfile = "floor.stl"\n' >"$work/mesh.toml"
results="$work/results.txt"
for round in $(seq "$rounds"); do
  for floor in builtin plane mesh; do
    case_file=()
    [ "$floor" = builtin ] || case_file=("$work/$floor.toml")
    "$bin" run "${case_file[@]}" --quiet --overwrite --out "$work/$floor"
    rate=$(/usr/bin/python3 -c "import json;print(json.load(open('$work/$floor/summary.json'))['particle_steps_per_s'])")
    echo "$round $floor $rate" | tee -a "$results"
  done
  cmp -s "$work/plane/particles.csv" "$work/mesh/particles.csv" ||
    { echo "FAIL: the mesh floor's particles differ from the plane's" >&2; exit 1; }
done
/usr/bin/python3 - "$results" <<'PY'
import statistics, sys
rows = [line.split() for line in open(sys.argv[1])]
rate = {(r, f): float(v) for r, f, v in rows}
rounds = sorted({r for r, _, _ in rows})
print("\n| floor | particle-steps/s (median) | / plane wall (median of rounds) |\n|---|---|---|")
for f in ("builtin", "plane", "mesh"):
    med = statistics.median(rate[(r, f)] for r in rounds)
    ratio = statistics.median(rate[(r, f)] / rate[(r, "plane")] for r in rounds)
    print(f"| {f} | {med:.3g} | {ratio:.3f} |")
PY
