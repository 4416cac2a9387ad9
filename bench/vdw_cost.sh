#!/usr/bin/env bash
# What the van der Waals law costs over the paper's default case end to end
# (4,500 spheres of 50 um poured from the lattice until they are at rest or
# 0.1 s have passed: `finepack run` with no config), against the same case
# with vdW off (the target: at most 1.3x). The peer benchmark
# (bench/peer_bench.sh) measures the same on the first 2 ms of the fall and
# on a settled bed; this measures it over a whole run, where the two runs
# also take different numbers of steps to come to rest.
#
# The two runs alternate within each round, so that a drift of the
# machine's speed meets both alike; the ratio is the median of the rounds'
# own ratios of particle-steps per second (vdW off / vdW on: above 1 when
# vdW costs more per particle-step).
#
# Prints a line per run: round, vdw (false/true), particle_steps_per_s
# (particles x steps over the stepping loop's time, 1/s), steps, wall_time_s
# (the stepping loop's time, s) and porosity (dimensionless), from the run's
# summary.json (docs/OUTPUTS.md); then the two medians.
#
# Usage: bench/vdw_cost.sh [ROUNDS] [THREADS]   (default 3 rounds, 2 threads)
#   FINEPACK_BIN  the finepack binary to time (default: build/finepack)
# Takes about 1.5 min a round on 2 threads on the project's 2-core machine.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
rounds=${1:-3}
threads=${2:-2}
[[ "$rounds" =~ ^[1-9][0-9]*$ ]] || { echo "vdw_cost.sh: ROUNDS must be a positive integer, not '$rounds'" >&2; exit 2; }
[[ "$threads" =~ ^[1-9][0-9]*$ ]] || { echo "vdw_cost.sh: THREADS must be a positive integer, not '$threads'" >&2; exit 2; }
source "$here/bench/finepack_binary.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# One run's summary as "particle_steps_per_s steps wall_time_s porosity".
run_case() {
  local vdw=$1 out="$work/run_$1"
  "$built" run --out "$out" --overwrite --quiet --threads "$threads" --set forces.vdw="$vdw" >/dev/null
  /usr/bin/python3 -c "import json, sys
s = json.load(open(sys.argv[1]))
print(s['particle_steps_per_s'], s['steps'], s['wall_time_s'], s['porosity'])" "$out/summary.json"
}

echo "round vdw particle_steps_per_s steps wall_time_s porosity"
lines=()
for round in $(seq "$rounds"); do
  for vdw in false true; do
    line="$round $vdw $(run_case "$vdw")"
    echo "$line"
    lines+=("$line")
  done
done
printf '%s\n' "${lines[@]}" | /usr/bin/python3 -c "
import statistics, sys
rows = [line.split() for line in sys.stdin]
rate = {(r[0], r[1]): float(r[2]) for r in rows}
wall = {(r[0], r[1]): float(r[4]) for r in rows}
rounds = sorted({r[0] for r in rows}, key=int)
per_step = [rate[(k, 'false')] / rate[(k, 'true')] for k in rounds]
whole = [wall[(k, 'true')] / wall[(k, 'false')] for k in rounds]
print(f'vdW cost per particle-step (vdW off / vdW on rate), {len(rounds)} round(s) on $threads thread(s): '
      f'median {statistics.median(per_step):.3f} (rounds {\", \".join(f\"{x:.3f}\" for x in per_step)})')
print(f'whole run (stepping loop) time, vdW on / vdW off: median {statistics.median(whole):.3f}')
"
