#!/usr/bin/env python3
"""Summarise bench/scaling.csv: medians per size and thread count, and the
growth of the cost per particle-step from the smallest bed to the largest
(the target: at most 1.5x), as the median of the rounds' own ratios.

Usage: scaling_table.py scaling.csv
Lines starting with # are notes. A file may call the round "run"; one
with neither column counts as one round.
"""
import csv
import statistics
import sys
from collections import defaultdict

rows = list(csv.DictReader(line for line in open(sys.argv[1]) if not line.startswith("#")))
if not rows:
    sys.exit("no rows in " + sys.argv[1])
rate = defaultdict(dict)  # (particles, threads) -> {round: particle-steps/s}
memory = defaultdict(list)  # (particles, threads) -> bytes per particle, whole run
for r in rows:
    key = (int(r["particles"]), int(r["threads"]))
    rate[key][r.get("round") or r.get("run") or "1"] = float(r["particle_steps_per_s"])
    memory[key].append(float(r["bytes_per_particle"]))

rounds = sorted({k for per_round in rate.values() for k in per_round}, key=int)
print(f"{len(rounds)} round(s); rates in particle-steps/s, memory in B per particle (peak RSS, whole run)")
print(f"{'particles':>10} {'threads':>7} {'median rate':>12} {'min':>10} {'max':>10} {'memory max':>10}")
for (n, t) in sorted(rate):
    values = list(rate[(n, t)].values())
    print(f"{n:>10} {t:>7} {statistics.median(values):>12.4g} {min(values):>10.4g} {max(values):>10.4g} "
          f"{max(memory[(n, t)]):>10.1f}")

sizes = sorted({n for n, _ in rate})
if len(sizes) > 1:
    small, large = sizes[0], sizes[-1]
    print(f"\ncost growth per particle-step, {small} -> {large} spheres (target: at most 1.5x):")
    for t in sorted({t for _, t in rate}):
        per_round = [rate[(small, t)][k] / rate[(large, t)][k] for k in rounds
                     if k in rate[(small, t)] and k in rate[(large, t)]]
        if per_round:
            print(f"  {t} thread(s): median {statistics.median(per_round):.3f} over {len(per_round)} round(s)"
                  f" (rounds {', '.join(f'{g:.3f}' for g in per_round)})")
