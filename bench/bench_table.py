#!/usr/bin/python3
"""Table of the PEER=... lines of bench/peer_bench.sh, with finepack's ratios
to LIGGGHTS and LAMMPS for each phase and thread count."""
import re
import sys

rows = {}
for line in open(sys.argv[1]):
    m = re.search(r"PEER=(\S+) PHASE=(\S+) NP=(\d+) particle_steps_per_s=(\S+)", line)
    if m:
        rows[(m[1], m[2], int(m[3]))] = float(m[4])

codes = sorted({k[0] for k in rows}, key=lambda c: (not c.startswith("finepack"), c))
print("| code | dilute, 1 | dilute, 2 | dense, 1 | dense, 2 |")
print("|---|---|---|---|---|")
cols = [("dilute", 1), ("dilute", 2), ("dense", 1), ("dense", 2)]
for c in codes:
    print("| " + c + " | " + " | ".join(
        f"{rows[(c, p, n)]:.3g}" if (c, p, n) in rows else "-" for p, n in cols) + " |")
for ours in ("finepack", "finepack-skin0.2"):
    for peer in ("liggghts", "lammps"):
        if any((peer, p, n) in rows for p, n in cols) and any((ours, p, n) in rows for p, n in cols):
            print(f"| {ours} / {peer} | " + " | ".join(
                f"{rows[(ours, p, n)] / rows[(peer, p, n)]:.2f}x"
                if (ours, p, n) in rows and (peer, p, n) in rows else "-" for p, n in cols) + " |")
if all(("finepack-vdw", p, n) in rows for p, n in cols):
    print("| vdW cost (finepack / finepack-vdw) | " + " | ".join(
        f"{rows[('finepack', p, n)] / rows[('finepack-vdw', p, n)]:.2f}" for p, n in cols) + " |")
if all(("finepack-vdw-weak", p, n) in rows for p, n in cols):
    print("| vdW cost, same trajectory (finepack / finepack-vdw-weak) | " + " | ".join(
        f"{rows[('finepack', p, n)] / rows[('finepack-vdw-weak', p, n)]:.2f}" for p, n in cols) + " |")
if all((c, p, n) in rows for c in ("finepack", "finepack-vdw") for p, n in cols):
    print("\n4. two threads / one thread (settled bed): "
          f"finepack {rows[('finepack', 'dense', 2)] / rows[('finepack', 'dense', 1)]:.2f}x, "
          f"vdW on {rows[('finepack-vdw', 'dense', 2)] / rows[('finepack-vdw', 'dense', 1)]:.2f}x")
print("\nparticle-steps per second (median of the repeats); columns: phase, threads or MPI ranks;")
print("finepack: its default automatic skin (at most the peers' 0.2 d); finepack-skin0.2: the peers' fixed skin;")
print("finepack-vdw: the full model (vdW on); finepack-vdw-weak: vdW on at the same cut-off with 1e-10 of the")
print("Hamaker constant, which leaves the trajectory of the run without vdW (the law's own cost)")
