#!/usr/bin/env bash
# finepack against LAMMPS and LIGGGHTS on the peers' mono50 benchmark, side by
# side in one invocation, on this machine: the dilute fall from the lattice
# and the settled bed (shared/peers/mono50_settled.data), 20,000 steps of
# 1e-7 s, 1 and 2 threads/ranks, REPEATS timings each (median reported).
# Throughput = particles x steps / stepping-loop time (each code's own timer).
#
# Usage: bench/peer_bench.sh [REPEATS] [--no-peers]
#   PEERS_DIR  the peers' folder (default: ../shared/peers beside the repo)
# Also runs finepack's full model (vdW on) on both states for target 3, the
# same with a Hamaker constant too weak to change the trajectory (the law's
# own cost), and finepack with the peers' fixed skin (a numerical setting,
# not physics).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
repeats=${1:-3}
peers=${PEERS_DIR:-"$here/../shared/peers"}
built="$here/build/finepack"
[ -x "$built" ] || "$here/scripts/setup.sh" "$here/build"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Each timing runs its own fresh copy of the binary: on this VM one file of
# the binary can run, reproducibly, 17% slower than a byte-identical copy of
# itself (docs/PERFORMANCE.md), so the median of the repeats is taken over
# several copies.
bin="$work/finepack"
box=$(/usr/bin/python3 "$here/bench/lammps_data_to_csv.py" "$peers/mono50_settled.data" "$work/settled.csv")
read -r lx ly <<<"$box"
results="$here/bench/results.txt"
: > "$results"

median() { sort -g | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }

# finepack_case NAME PHASE THREADS [--set ...]
finepack_case() {
  local name=$1 phase=$2 threads=$3
  shift 3
  local extra=()
  if [ "$phase" = dense ]; then
    extra=(--set insertion.method='"list"' --set insertion.file="\"$work/settled.csv\""
           --set "domain.box=[$lx,$ly]")
  fi
  local rates=()
  for _ in $(seq "$repeats"); do
    rm -f "$bin" && cp "$built" "$bin"
    "$bin" run "$here/bench/peer_physics.toml" --quiet --overwrite --out "$work/run" --threads "$threads" \
      "${extra[@]}" "$@"
    rates+=("$(/usr/bin/python3 -c "import json;print(json.load(open('$work/run/summary.json'))['particle_steps_per_s'])")")
  done
  local m
  m=$(printf '%s\n' "${rates[@]}" | median)
  echo "PEER=$name PHASE=$phase NP=$threads particle_steps_per_s=$m runs=${rates[*]}" | tee -a "$results"
}

for phase in dilute dense; do
  for t in 1 2; do
    finepack_case finepack "$phase" "$t"
    finepack_case finepack-vdw "$phase" "$t" --set forces.vdw=true
    # The Hamaker law's own cost on the trajectory without cohesion: vdW on
    # at the paper's cut-off (the last run's), its constant 1e-10 of the
    # paper's 6.5e-20 J, so that no pair sticks (with cohesion the fall is
    # another trajectory, with far more contacts).
    cutoff=$(/usr/bin/python3 -c "import json;print(json.load(open('$work/run/summary.json'))['vdw_cutoff_m'])")
    finepack_case finepack-vdw-weak "$phase" "$t" --set forces.vdw=true --set material.hamaker=6.5e-30 \
      --set material.vdw_cutoff="$cutoff"
    # The peers' own numerical setting: a fixed skin of 0.2 d (finepack's
    # default chooses its skin at each rebuild, at most 0.2 d; same forces).
    finepack_case finepack-skin0.2 "$phase" "$t" --set neighbor.auto_skin=false
  done
done

if [ "${2:-}" != "--no-peers" ]; then
  for code in liggghts lammps; do
    for phase in dilute dense; do
      for np in 1 2; do
        "$peers/run.sh" "$code" "$phase" "$np" "$repeats" | tail -1 | tee -a "$results"
      done
    done
  done
fi
/usr/bin/python3 "$here/bench/bench_table.py" "$results"
