#!/usr/bin/env bash
# Throughput and memory against particle count and threads on the settled
# bed: the peers' settled 50 um bed (shared/peers/mono50_settled.data, 4500
# spheres) tiled T x T in x and y (T = 1 2 4 8 15: 4500 to 1,012,500 spheres,
# the same bed, wider), the peers' physics (bench/peer_physics.toml), 1 and 2
# threads. Writes bench/scaling.csv and, with Debian's python3-matplotlib,
# docs/performance/scaling.png, then prints the medians and the cost growth
# (bench/scaling_table.py).
#
# Usage: bench/scaling.sh [TILES...]        (default: 1 2 4 8 15)
#   PEERS_DIR  the peers' folder (default: ../shared/peers beside the repo)
#   FINEPACK_BIN  the finepack binary to time (default: build/finepack)
#   ROUNDS     how many times to run every case (default 1). Each round runs
#              every size and thread count once, so a round's sizes are timed
#              minutes apart, not a whole study apart: on a VM whose speed
#              drifts, the growth is then the median of the rounds' own.
# Columns of scaling.csv: particles, threads, steps, particle_steps_per_s
# (particle-steps/s), s_per_particle_step (s), max_rss_bytes (B),
# bytes_per_particle (B, whole run with its outputs), stepping_rss_bytes and
# stepping_bytes_per_particle (B, peak at the end of the stepping loop),
# round (1, 2, ...).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
peers=${PEERS_DIR:-"$here/../shared/peers"}
source "$here/bench/finepack_binary.sh"
tiles=("$@")
[ ${#tiles[@]} -gt 0 ] || tiles=(1 2 4 8 15)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
bin="$work/finepack"  # a fresh copy for each run, as in peer_bench.sh (docs/PERFORMANCE.md)
py=/usr/bin/python3
read -r lx ly <<<"$($py "$here/bench/lammps_data_to_csv.py" "$peers/mono50_settled.data" "$work/bed1.csv")"
out="$here/bench/scaling.csv"
echo "particles,threads,steps,particle_steps_per_s,s_per_particle_step,max_rss_bytes,bytes_per_particle,stepping_rss_bytes,stepping_bytes_per_particle,round" > "$out"
for t in "${tiles[@]}"; do  # each size's bed once, for every round
  $py "$here/bench/tile_bed.py" "$work/bed1.csv" "$lx" "$ly" "$t" "$work/bed_$t.csv" > "$work/box_$t"
done
for round in $(seq "${ROUNDS:-1}"); do
  for t in "${tiles[@]}"; do
    read -r bx by < "$work/box_$t"
    n=$(( $(wc -l < "$work/bed_$t.csv") - 1 ))
    steps=$(( 40000000 / n )); [ "$steps" -ge 100 ] || steps=100
    for threads in 1 2; do
      rm -f "$bin" && cp "$built" "$bin"
      /usr/bin/time -f "%M" -o "$work/rss" "$bin" run "$here/bench/peer_physics.toml" --quiet --overwrite \
        --out "$work/run" --threads "$threads" --set insertion.method='"list"' \
        --set insertion.file="\"$work/bed_$t.csv\"" --set "domain.box=[$bx,$by]" \
        --set "run.end_time=$(awk "BEGIN{print $steps*1e-7}")" --set output.vtu_interval=0
      read -r rate srss <<<"$($py -c "import json;d=json.load(open('$work/run/summary.json'));print(d['particle_steps_per_s'],d['peak_memory_stepping_bytes'])")"
      rss=$(( $(cat "$work/rss") * 1024 ))
      line=$($py -c "print(f'$n,$threads,$steps,{$rate:.4g},{1/$rate:.4g},$rss,{$rss/$n:.1f},$srss,{$srss/$n:.1f},$round')")
      echo "$line" | tee -a "$out"
    done
  done
done
$py "$here/bench/plot_scaling.py" "$out" "$here/docs/performance/scaling.png" || echo "(no plot: needs python3-matplotlib)"
$py "$here/bench/scaling_table.py" "$out"
