#!/usr/bin/env bash
# Opens a finepack run in real ParaView (pvbatch, headless) and checks that
# the .pvd series and its point arrays load as a user would see them.
# Usage: paraview_check.sh FINEPACK_BIN SOURCE_DIR
set -euo pipefail
bin=$1; src=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$bin" run --quiet --out "$dir/run" --set 'insertion.cells=[4,4,3]' --set run.end_time=0.002 \
  --set output.vtu_interval=0.001
# Under load (ctest -j2) the virtual X server sometimes refuses pvbatch's
# connection ("bad X server connection"); that says nothing about our files,
# so only that failure is retried, twice.
for attempt in 1 2 3; do
  if out=$(xvfb-run -a pvbatch "$src/scripts/paraview_render.py" "$dir/run" "$dir/p.png" 2>&1); then
    break
  fi
  if [[ $attempt == 3 ]] || ! grep -q 'bad X server connection' <<<"$out"; then
    echo "$out"
    echo "pvbatch failed"
    exit 1
  fi
  echo "X server refused the connection (attempt $attempt); retrying"
done
echo "$out"
grep -q '^points 48$' <<<"$out"
grep -q '^arrays coordination diameter id omega radius velocity$' <<<"$out"
grep -q '^timesteps 3$' <<<"$out"
test -s "$dir/p.png"
echo "ParaView check passed"
