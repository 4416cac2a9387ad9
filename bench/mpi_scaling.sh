#!/usr/bin/env bash
# finepack over processes (mpirun) against one process, side by side in one
# run on this machine, with LIGGGHTS on 1 and 2 ranks beside it: the peers'
# settled 50 um bed (shared/peers/mono50_settled.data, 4500 spheres, 20,000
# steps) and the same bed tiled 15 x 15 (1,012,500 spheres, 400 steps), the
# peers' physics (bench/peer_physics.toml). finepack runs as 1 process x 1
# thread, 2 processes x 1 thread (mpirun -np 2) and 1 process x 2 threads.
#
# The timings come in ROUNDS (each round times every case once, one after
# the other); the table gives each case's median and each ratio as the
# median of the rounds' own ratios. Throughput = particles x steps /
# stepping-loop time (each code's own timer). Also prints each run's
# processes block (copies, exchange and wait time) from summary.json.
#
# Usage: bench/mpi_scaling.sh [ROUNDS] [--no-peers]   (default 3 rounds)
#   PEERS_DIR     the peers' folder (default: ../shared/peers beside the repo)
#   FINEPACK_BIN  the finepack binary to time (default: build/finepack)
# Writes bench/mpi_scaling.csv: bed, code, processes, threads, round,
# particle_steps_per_s (1/s).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
rounds=${1:-3}
with_peers=true
[ "${2:-}" = "--no-peers" ] && with_peers=false
source "$here/bench/peer_bed.sh"
read -r lx ly <<<"$(settled_bed "$work/bed_1.csv")"
$py "$here/bench/tile_bed.py" "$work/bed_1.csv" "$lx" "$ly" 15 "$work/bed_15.csv" >"$work/box_15"
echo "$lx $ly" >"$work/box_1"
out="$here/bench/mpi_scaling.csv"
echo "bed,code,processes,threads,round,particle_steps_per_s" >"$out"

# finepack_run TILES STEPS PROCESSES THREADS ROUND
finepack_run() {
  local t=$1 steps=$2 np=$3 threads=$4 round=$5 bx by launch=()
  read -r bx by <"$work/box_$t"
  [ "$np" -gt 1 ] && launch=(mpirun -np "$np")
  "${launch[@]}" "$built" run "$here/bench/peer_physics.toml" --quiet --overwrite --out "$work/run" \
    --threads "$threads" --set insertion.method='"list"' \
    --set insertion.file="\"$work/bed_$t.csv\"" --set "domain.box=[$bx,$by]" \
    --set "run.end_time=$(awk "BEGIN{print $steps*1e-7}")" --set output.vtu_interval=0
  $py - "$work/run/summary.json" "$t" "$np" "$threads" "$round" >>"$out" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
bed = "settled_4500" if sys.argv[2] == "1" else "tiled_1012500"
print(f"{bed},finepack,{sys.argv[3]},{sys.argv[4]},{sys.argv[5]},{s['particle_steps_per_s']:.5g}")
if "processes" in s:
    for r, p in enumerate(s["processes"]["per_process"]):
        print(f"  {bed} process {r}: {p['particles']} particles, {p['copies']} copies, "
              f"exchange {p['exchange_s']:.3f} s, wait {p['wait_s']:.3f} s, "
              f"{p['copy_bytes_per_step']} B/step", file=sys.stderr)
PY
}

for round in $(seq "$rounds"); do
  for layout in "1 1" "2 1" "1 2"; do
    read -r np threads <<<"$layout"
    finepack_run 1 20000 "$np" "$threads" "$round"
    finepack_run 15 400 "$np" "$threads" "$round"
  done
  if $with_peers; then
    for np in 1 2; do
      rate=$(NSTEPS=20000 "$peers/run.sh" liggghts dense "$np" 2>/dev/null | tail -1 |
             sed -n 's/.*particle_steps_per_s=\([0-9.e+]*\).*/\1/p')
      echo "settled_4500,liggghts,$np,1,$round,$rate" >>"$out"
    done
  fi
  tail -n +2 "$out" | grep ",$round," || true
done

$py - "$out" <<'PY'
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))
rate = {}
for r in rows:
    rate.setdefault((r["bed"], r["code"], r["processes"], r["threads"]), {})[r["round"]] = float(r["particle_steps_per_s"])
print("\n| bed | code | processes x threads | particle-steps/s (median) | vs finepack 1 x 1 (median of rounds) |")
print("|---|---|---|---|---|")
for key, by_round in sorted(rate.items()):
    bed = key[0]
    base = rate.get((bed, "finepack", "1", "1"), {})
    ratios = [v / base[k] for k, v in by_round.items() if k in base]
    print(f"| {bed} | {key[1]} | {key[2]} x {key[3]} | {statistics.median(by_round.values()):.3g} | "
          f"{statistics.median(ratios):.2f} |")
PY
