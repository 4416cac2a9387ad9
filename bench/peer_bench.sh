#!/usr/bin/env bash
# finepack against LAMMPS and LIGGGHTS on the peers' mono50 benchmark, side by
# side in one invocation, on this machine: the dilute fall from the lattice
# and the settled bed (shared/peers/mono50_settled.data), 20,000 steps of
# 1e-7 s, 1 and 2 threads/ranks. Throughput = particles x steps /
# stepping-loop time (each code's own timer).
#
# The timings come in ROUNDS: each round times every case once, finepack's
# and the peers' one after the other for each state and thread count, so
# that a drift of the machine's speed (on one of these VMs the same run went
# from 4.5e7 to 6.8e7 particle-steps/s within minutes) meets every code
# alike. The table gives each case's median over the rounds, and each ratio
# as the median of the rounds' own ratios.
#
# Usage: bench/peer_bench.sh [ROUNDS] [--no-peers]   (default 5 rounds)
#   PEERS_DIR  the peers' folder (default: ../shared/peers beside the repo)
#   FINEPACK_BIN  the finepack binary to time (default: build/finepack)
# Also runs finepack's full model (vdW on) on both states (its cost against vdW off), the
# same with a Hamaker constant too weak to change the trajectory (the law's
# own cost), and finepack with the peers' fixed skin (a numerical setting,
# not physics).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
rounds=${1:-5}
with_peers=true
[ "${2:-}" = "--no-peers" ] && with_peers=false
source "$here/bench/peer_bed.sh"
# Each timing runs its own fresh copy of the binary: on this VM one file of
# the binary can run, reproducibly, 17% slower than a byte-identical copy of
# itself (docs/PERFORMANCE.md), so the median is taken over several copies.
bin="$work/finepack"
box=$(settled_bed "$work/settled.csv")
read -r lx ly <<<"$box"
results="$here/bench/results.txt"
: > "$results"
# finepack's input of the peers' settled bed
dense_input=(--set insertion.method='"list"' --set insertion.file="\"$work/settled.csv\"" --set "domain.box=[$lx,$ly]")

# finepack_run ROUND NAME PHASE THREADS [--set ...]: one timing
finepack_run() {
  local round=$1 name=$2 phase=$3 threads=$4
  shift 4
  local extra=()
  if [ "$phase" = dense ]; then extra=("${dense_input[@]}"); fi
  rm -f "$bin" && cp "$built" "$bin"
  "$bin" run "$here/bench/peer_physics.toml" --quiet --overwrite --out "$work/run" --threads "$threads" \
    "${extra[@]}" "$@"
  local rate
  rate=$(/usr/bin/python3 -c "import json;print(json.load(open('$work/run/summary.json'))['particle_steps_per_s'])")
  echo "ROUND=$round PEER=$name PHASE=$phase NP=$threads particle_steps_per_s=$rate" | tee -a "$results"
}

# side_by_side_run ROUND: two one-thread runs of the settled bed at once, one
# pinned to each core, recorded as their mean (PEER=finepack-side-by-side).
# On a VM whose cores are slowed from outside (other guests, presumably), by
# up to a fifth and each at its own times, two threads against one thread
# timed before or after measures the neighbours as much as finepack; two
# threads against these two runs, which meet the same neighbours, measures
# what the second thread adds.
side_by_side_run() {
  local round=$1 c
  for c in 0 1; do
    rm -f "$bin.$c" && cp "$built" "$bin.$c"
  done
  for c in 0 1; do
    taskset -c "$c" "$bin.$c" run "$here/bench/peer_physics.toml" --quiet --overwrite --out "$work/run.$c" \
      --threads 1 "${dense_input[@]}" &
  done
  wait
  local rate
  rate=$(/usr/bin/python3 -c "import json
print(sum(json.load(open(f'$work/run.{c}/summary.json'))['particle_steps_per_s'] for c in (0, 1)) / 2)")
  echo "ROUND=$round PEER=finepack-side-by-side PHASE=dense NP=1 particle_steps_per_s=$rate" | tee -a "$results"
}

# peer_run ROUND CODE PHASE PROCS: one timing through the peers' runner
peer_run() {
  local line
  line=$("$peers/run.sh" "$2" "$3" "$4" 1 | tail -1)
  echo "ROUND=$1 $line" | tee -a "$results"
}

# The paper's vdW cut-off for these spheres (the weak-Hamaker case keeps it).
"$built" run "$here/bench/peer_physics.toml" --quiet --overwrite --out "$work/probe" --set forces.vdw=true \
  --set run.end_time=1e-6
cutoff=$(/usr/bin/python3 -c "import json;print(json.load(open('$work/probe/summary.json'))['vdw_cutoff_m'])")

for round in $(seq "$rounds"); do
  for phase in dilute dense; do
    for t in 1 2; do
      finepack_run "$round" finepack "$phase" "$t"
      finepack_run "$round" finepack-vdw "$phase" "$t" --set forces.vdw=true
      # The Hamaker law's own cost on the trajectory without cohesion: vdW on
      # at the paper's cut-off, its constant 1e-10 of the paper's 6.5e-20 J,
      # so that no pair sticks (with cohesion the fall is another
      # trajectory, with far more contacts).
      finepack_run "$round" finepack-vdw-weak "$phase" "$t" --set forces.vdw=true --set material.hamaker=6.5e-30 \
        --set material.vdw_cutoff="$cutoff"
      # The peers' own numerical setting: a fixed skin of 0.2 d (finepack's
      # default chooses its skin at each rebuild, at most 0.2 d; same forces).
      finepack_run "$round" finepack-skin0.2 "$phase" "$t" --set neighbor.auto_skin=false
      if [ "$phase" = dense ] && [ "$t" = 2 ] && command -v taskset > /dev/null; then side_by_side_run "$round"; fi
      if $with_peers; then
        peer_run "$round" liggghts "$phase" "$t"
        peer_run "$round" lammps "$phase" "$t"
      fi
    done
  done
done

/usr/bin/python3 "$here/bench/bench_table.py" "$results"
