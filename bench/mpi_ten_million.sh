#!/usr/bin/env bash
# The 10^7-sphere run over 2 processes: the peers' settled 50 um bed
# (shared/peers/mono50_settled.data) tiled 47 x 47 (9,940,500 spheres,
# 38.8 mm square, a 1.7 GB particle list), STEPS steps of 1e-7 s with the
# peers' physics, then the throughput, the cost per particle-step and each
# process's particles, copies, exchange and wait time and memory, from
# summary.json. About 5 minutes and 8 GB on the root here (most of it the
# set-up and the end-of-run files, not the stepping).
#
# Usage: bench/mpi_ten_million.sh [STEPS] [PROCESSES]   (default 200 2)
#   PEERS_DIR     the peers' folder (default: ../shared/peers beside the repo)
#   FINEPACK_BIN  the finepack binary to time (default: build/finepack)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
steps=${1:-200}
np=${2:-2}
source "$here/bench/peer_bed.sh"
read -r lx ly <<<"$(settled_bed "$work/bed_1.csv")"
read -r bx by <<<"$($py "$here/bench/tile_bed.py" "$work/bed_1.csv" "$lx" "$ly" 47 "$work/bed.csv")"
rm "$work/bed_1.csv"
mpirun --oversubscribe -np "$np" "$built" run "$here/bench/peer_physics.toml" --quiet --overwrite \
  --out "$work/run" --threads 1 --set insertion.method='"list"' --set insertion.file="\"$work/bed.csv\"" \
  --set "domain.box=[$bx,$by]" --set "run.end_time=$(awk "BEGIN{print $steps*1e-7}")" \
  --set output.vtu_interval=0
$py - "$work/run/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
rate = s["particle_steps_per_s"]
print(f"{s['n_particles']} spheres, {s['steps']} steps on {s['processes']['count']} processes "
      f"(layout {s['processes']['layout']}): {rate:.4g} particle-steps/s, "
      f"{1e9 / rate:.1f} ns a particle-step, imbalance {s['processes']['imbalance']:.3f}")
for r, p in enumerate(s["processes"]["per_process"]):
    held = p["particles"] + p["copies"]
    print(f"process {r}: {p['particles']} particles, {p['copies']} copies, exchange {p['exchange_s']:.2f} s, "
          f"wait {p['wait_s']:.2f} s, resident {p['resident_bytes'] / held:.0f} B and peak "
          f"{p['peak_memory_bytes'] / held:.0f} B a sphere held")
PY
