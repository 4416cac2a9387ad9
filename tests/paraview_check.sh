#!/usr/bin/env bash
# Opens a finepack run in real ParaView (pvbatch, headless) and checks that
# the .pvd series and its point arrays load as a user would see them, with
# the snapshots as text, as raw appended binary, and in pieces written by two
# processes (mpirun) named by a .pvtu; and the walls' series (.vtp).
# Usage: paraview_check.sh FINEPACK_BIN SOURCE_DIR
set -euo pipefail
bin=$1; src=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

# check_format NAME VTU_FORMAT [LAUNCHER...]
check_format() {
  local run="$dir/$1" format=$2
  shift 2
  "$@" "$bin" run --quiet --out "$run" --set 'insertion.cells=[4,4,3]' --set run.end_time=0.002 \
    --set output.vtu_interval=0.001 --set "output.vtu_format=\"$format\""
  # Under load (ctest -j2) the virtual X server sometimes refuses pvbatch's
  # connection ("bad X server connection"); that says nothing about our
  # files, so only that failure is retried, up to five times, a little
  # later each time.
  local out attempt
  for attempt in 1 2 3 4 5; do
    if out=$(xvfb-run -a pvbatch "$src/scripts/paraview_render.py" "$run" "$run/p.png" 2>&1); then
      break
    fi
    sleep "$attempt"
    if [[ $attempt == 5 ]] || ! grep -q 'bad X server connection' <<<"$out"; then
      echo "$out"
      echo "pvbatch failed ($format)"
      exit 1
    fi
    echo "X server refused the connection (attempt $attempt); retrying"
  done
  echo "$out"
  grep -q '^points 48$' <<<"$out"
  grep -q '^arrays coordination diameter id material omega radius velocity$' <<<"$out"
  grep -q '^timesteps 3$' <<<"$out"
  test -s "$run/p.png"
  grep '^range ' <<<"$out" >"$run/ranges.txt"
  echo "ParaView opens the $format snapshots $*"
}

check_format text ascii
check_format binary binary
grep -q 'format="appended"' "$dir/binary/particles_0001.vtu"
# The same values in both: ParaView's ranges of the arrays agree to the bit.
diff "$dir/text/ranges.txt" "$dir/binary/ranges.txt"
# Two processes write each snapshot in two pieces and a .pvtu: the same
# points and values.
if command -v mpirun >/dev/null; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  check_format pieces binary mpirun --oversubscribe -np 2
  grep -q 'particles_0001.pvtu' "$dir/pieces/particles.pvd"
  test -s "$dir/pieces/particles_0001_1.vtu"
  diff "$dir/binary/ranges.txt" "$dir/pieces/ranges.txt"
fi
# The walls' series (examples/piston.toml: the floor and a piston coming
# down): walls.pvd opens, a square of each at each snapshot, the piston
# lower at the last.
"$bin" run "$src/examples/piston.toml" --quiet --out "$dir/walls" --set run.end_time=0.002 \
  --set output.vtu_interval=0.001
cat >"$dir/walls.py" <<'PY'
import sys
from paraview.simple import OpenDataFile, UpdatePipeline
from paraview import servermanager
reader = OpenDataFile(sys.argv[1])
times = reader.TimestepValues
print("timesteps", len(times))
for t in (times[0], times[-1]):
    UpdatePipeline(time=t, proxy=reader)
    data = servermanager.Fetch(reader)
    print("cells", data.GetNumberOfCells(), "top", data.GetBounds()[5])
PY
out=$(xvfb-run -a pvbatch "$dir/walls.py" "$dir/walls/walls.pvd" 2>&1) || { echo "$out"; exit 1; }
echo "$out"
grep -q '^timesteps 3$' <<<"$out"
[[ $(grep -c '^cells 2 ' <<<"$out") == 2 ]]
tops=($(grep '^cells' <<<"$out" | awk '{print $4}'))
"$(command -p -v python3)" -c "import sys; a, b = map(float, sys.argv[1:]); sys.exit(not (abs(a - 6e-4) < 1e-12 and abs(b - (6e-4 - 5e-3 * 0.002)) < 1e-12))" "${tops[@]}"
echo "ParaView opens the walls' series"
# A mesh wall (examples/hopper.toml's 256 triangles, beside the floor's
# square): its triangles at each snapshot, its top at 1.9 mm.
"$bin" run "$src/examples/hopper.toml" --quiet --out "$dir/mesh" --set run.end_time=0.001 \
  --set output.vtu_interval=0.0005 --set "insertion.cells=[16, 16, 2]"
out=$(xvfb-run -a pvbatch "$dir/walls.py" "$dir/mesh/walls.pvd" 2>&1) || { echo "$out"; exit 1; }
echo "$out"
[[ $(grep -c '^cells 257 top 0.0019' <<<"$out") == 2 ]]
echo "ParaView opens a mesh wall's series"
echo "ParaView check passed"
