#!/usr/bin/env bash
# Two finepack builds side by side on the peers' inputs (the dilute fall
# from the lattice and the settled bed, 20,000 steps of 1e-7 s), vdW off and
# on, 1 and 2 threads: in each round every case runs once on the old build,
# then on the new, so that a drift of the machine's speed meets both alike.
# Prints each case's median particle-steps/s per build and the median of
# the rounds' new/old ratios (above 1: the new build is faster).
#
# Usage: bench/compare_builds.sh OLD_BINARY NEW_BINARY [ROUNDS]   (default 5)
#   PEERS_DIR  the peers' folder (default: ../shared/peers beside the repo)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
[ $# -ge 2 ] || { echo "usage: $0 OLD_BINARY NEW_BINARY [ROUNDS]" >&2; exit 2; }
old=$(realpath "$1")
new=$(realpath "$2")
rounds=${3:-5}
peers=${PEERS_DIR:-"$here/../shared/peers"}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
box=$(/usr/bin/python3 "$here/bench/lammps_data_to_csv.py" "$peers/mono50_settled.data" "$work/settled.csv")
read -r lx ly <<<"$box"
dense_input=(--set insertion.method='"list"' --set insertion.file="\"$work/settled.csv\"" --set "domain.box=[$lx,$ly]")
results="$work/results.txt"

# one BUILD_LABEL BINARY ROUND PHASE THREADS VDW
one() {
  local label=$1 binary=$2 round=$3 phase=$4 threads=$5 vdw=$6 extra=()
  [ "$phase" = dense ] && extra=("${dense_input[@]}")
  # A fresh copy per timing (on some VMs one file of a binary runs slower
  # than a byte-identical copy of itself).
  rm -f "$work/bin" && cp "$binary" "$work/bin"
  "$work/bin" run "$here/bench/peer_physics.toml" --quiet --overwrite --out "$work/run" --threads "$threads" \
    --set forces.vdw="$vdw" "${extra[@]}"
  local rate
  rate=$(/usr/bin/python3 -c "import json;print(json.load(open('$work/run/summary.json'))['particle_steps_per_s'])")
  echo "$round $phase $threads $vdw $label $rate" | tee -a "$results"
}

for round in $(seq "$rounds"); do
  for phase in dilute dense; do
    for t in 1 2; do
      for vdw in false true; do
        one old "$old" "$round" "$phase" "$t" "$vdw"
        one new "$new" "$round" "$phase" "$t" "$vdw"
      done
    done
  done
done

/usr/bin/python3 - "$results" <<'PY'
import statistics, sys
rows = [line.split() for line in open(sys.argv[1])]
rate = {(r[0], r[1], r[2], r[3], r[4]): float(r[5]) for r in rows}
cases = sorted({(r[1], r[2], r[3]) for r in rows})
print("\n| state | threads | vdW | old (particle-steps/s) | new | new / old (median of rounds) |")
print("|---|---|---|---|---|---|")
for phase, t, vdw in cases:
    rounds = sorted({r[0] for r in rows if (r[1], r[2], r[3]) == (phase, t, vdw)})
    o = [rate[(k, phase, t, vdw, "old")] for k in rounds]
    n = [rate[(k, phase, t, vdw, "new")] for k in rounds]
    ratio = statistics.median(b / a for a, b in zip(o, n))
    print(f"| {phase} | {t} | {vdw} | {statistics.median(o):.3g} | {statistics.median(n):.3g} | {ratio:.3f} |")
PY
