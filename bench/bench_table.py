#!/usr/bin/python3
"""Table of the ROUND=... PEER=... lines of bench/peer_bench.sh: each case's
median over the rounds, and finepack's ratios (to LIGGGHTS and LAMMPS, vdW
off to on, two threads to one), each the median of the rounds' own ratios,
so that a drift of the machine's speed between rounds does not enter them.
Lines without ROUND= (older result files) count as one round each."""
import re
import statistics
import sys

# runs[(code, phase, procs)] = {round: particle-steps/s}
runs = {}
for number, line in enumerate(open(sys.argv[1])):
    m = re.search(r"(?:ROUND=(\d+) )?PEER=(\S+) PHASE=(\S+) NP=(\d+) particle_steps_per_s=(\S+)", line)
    if m:
        round_id = int(m[1]) if m[1] else -number
        runs.setdefault((m[2], m[3], int(m[4])), {})[round_id] = float(m[5])

cols = [("dilute", 1), ("dilute", 2), ("dense", 1), ("dense", 2)]


def median_rate(key):
    return statistics.median(runs[key].values()) if key in runs else None


def median_ratio(top, bottom):
    """Median over the rounds that timed both of top / bottom."""
    if top not in runs or bottom not in runs:
        return None
    shared = sorted(set(runs[top]) & set(runs[bottom]))
    if not shared:  # no rounds in common: the ratio of the medians
        return median_rate(top) / median_rate(bottom)
    return statistics.median(runs[top][r] / runs[bottom][r] for r in shared)


def row(label, cells):
    print(f"| {label} | " + " | ".join(cells) + " |")


codes = sorted({k[0] for k in runs}, key=lambda c: (not c.startswith("finepack"), c))
rounds = max(len(v) for v in runs.values()) if runs else 0
print("| code | dilute, 1 | dilute, 2 | dense, 1 | dense, 2 |")
print("|---|---|---|---|---|")
for c in codes:
    row(c, [f"{median_rate((c, p, n)):.3g}" if (c, p, n) in runs else "-" for p, n in cols])
for ours in ("finepack", "finepack-skin0.2"):
    for peer in ("liggghts", "lammps"):
        ratios = [median_ratio((ours, p, n), (peer, p, n)) for p, n in cols]
        if any(r is not None for r in ratios):
            row(f"{ours} / {peer}", [f"{r:.2f}x" if r is not None else "-" for r in ratios])
for label, on in (("vdW cost (finepack / finepack-vdw)", "finepack-vdw"),
                  ("vdW cost, same trajectory (finepack / finepack-vdw-weak)", "finepack-vdw-weak")):
    ratios = [median_ratio(("finepack", p, n), (on, p, n)) for p, n in cols]
    if all(r is not None for r in ratios):
        row(label, [f"{r:.2f}" for r in ratios])
two_over_one = {c: median_ratio((c, "dense", 2), (c, "dense", 1)) for c in ("finepack", "finepack-vdw")}
if all(r is not None for r in two_over_one.values()):
    print("\n4. two threads / one thread (settled bed): "
          f"finepack {two_over_one['finepack']:.2f}x, vdW on {two_over_one['finepack-vdw']:.2f}x")
side_by_side = median_ratio(("finepack", "dense", 2), ("finepack-side-by-side", "dense", 1))
if side_by_side is not None:
    print("   two threads / the mean of two one-thread runs side by side, one on each core: "
          f"{side_by_side:.2f}x")
print(f"\nparticle-steps per second, median of {rounds} rounds; ratios: median of the rounds' ratios;")
print("columns: phase, threads or MPI ranks;")
print("finepack: its default automatic skin (at most the peers' 0.2 d); finepack-skin0.2: the peers' fixed skin;")
print("finepack-vdw: the full model (vdW on); finepack-vdw-weak: vdW on at the same cut-off with 1e-10 of the")
print("Hamaker constant, which leaves the trajectory of the run without vdW")
print("(the law's own cost); finepack-side-by-side: the mean of two one-thread runs of the settled bed at once,")
print("one pinned to each core (the reference for two threads that meets the same neighbours on a shared VM)")
