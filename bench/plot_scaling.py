#!/usr/bin/env python3
"""Plot bench/scaling.csv: throughput and bytes per particle against N
(with several rounds, each point is the median of its rounds)."""
import csv
import statistics
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

runs = list(csv.DictReader(line for line in open(sys.argv[1]) if not line.startswith("#")))
grouped = defaultdict(list)
for r in runs:
    grouped[(int(r["particles"]), r["threads"])].append(r)
columns = ["particle_steps_per_s", "bytes_per_particle", "stepping_bytes_per_particle"]
rows = []
for (n, threads), group in sorted(grouped.items()):
    row = {"particles": str(n), "threads": threads}
    for c in columns:
        if c in group[0]:
            row[c] = str(statistics.median(float(g[c]) for g in group))
    rows.append(row)
fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
for threads in sorted({r["threads"] for r in rows}):
    sel = [r for r in rows if r["threads"] == threads]
    n = [int(r["particles"]) for r in sel]
    ax1.plot(n, [float(r["particle_steps_per_s"]) for r in sel], "o-", label=f"{threads} thread(s)")
    if threads == "1":
        ax2.plot(n, [float(r["bytes_per_particle"]) for r in sel], "o-", label="whole run, outputs included")
        if "stepping_bytes_per_particle" in sel[0]:
            ax2.plot(n, [float(r["stepping_bytes_per_particle"]) for r in sel], "s-",
                     label="end of the stepping loop")
ax2.axhline(400, color="k", ls="--", lw=0.8, label="target: 400 B")
for ax in (ax1, ax2):
    ax.set_xscale("log")
    ax.set_xlabel("particles")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
ax1.set_ylabel("particle-steps per second")
ax1.set_ylim(bottom=0)
ax1.set_title("Settled 50 um bed, peers' physics")
ax2.set_ylabel("peak resident memory per particle (B)")
ax2.set_ylim(bottom=0)
ax2.set_title("Peak resident memory, 1 thread")
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=120)
print("wrote", sys.argv[2])
