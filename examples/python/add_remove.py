#!/usr/bin/python3
"""Spheres removed from and added to a running simulation: a bed settles,
its top layer (the spheres whose tops lie within one diameter of the bed's
surface) is scraped off, a fresh layer is rained onto it from a lattice of
places above, and the bed settles again. The contacts under the scraped
layer keep their histories through both edits (no restart). Prints the
porosity and coordination after each stage and how many of the first bed's
contacts are still there; writes stages.csv (stage, t_s, n_particles,
porosity, coordination_number).

    /usr/bin/python3 examples/python/add_remove.py --case examples/small.toml --out /tmp/ar
"""
import argparse
import csv
import pathlib

import numpy as np

import finepack


def touching(sim):
    c = sim.contacts()
    return {(int(a), int(b)) for a, b, t in zip(c["i"], c["j"], c["touching"]) if t and b >= 0}


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--case", help="the bed's case file (default: the paper's default case)")
    parser.add_argument("--per-side", type=int, default=5,
                        help="the new layer: this many spheres along x and along y")
    parser.add_argument("--threads", type=int, default=0, help="OpenMP threads (0: the case's)")
    parser.add_argument("--out", default="runs/add_remove", help="folder for stages.csv")
    args = parser.parse_args()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    case = finepack.load_case(args.case) if args.case else finepack.Case.default()
    sim = finepack.Simulation(case, threads=args.threads).run(settle=True)
    rows = []

    def stage(name):
        m = sim.measure()
        rows.append({"stage": name, "t_s": sim.time, "n_particles": len(sim),
                     "porosity": m["porosity"], "coordination_number": m["coordination_number"]})
        print(f"{name}: t = {sim.time:.4g} s, {len(sim)} spheres, porosity {m['porosity']:.4f}, "
              f"coordination {m['coordination_number']:.3f}")

    stage("settled")
    first = touching(sim)
    d = 2.0 * float(np.max(sim.radii))
    tops = sim.positions[:, 2] + sim.radii
    scraped = sim.ids[tops > tops.max() - d]
    sim.remove(scraped)
    stage(f"top layer removed ({len(scraped)} spheres)")
    below = {p for p in first if p[0] not in scraped and p[1] not in scraped}
    kept = below & touching(sim)
    print(f"contacts below the scraped layer: {len(kept)} of {len(below)} still touching, their "
          "histories kept")

    lx, ly = sim.box
    top = float(np.max(sim.positions[:, 2] + sim.radii))
    k = np.arange(args.per_side) + 0.5
    gx, gy = np.meshgrid(k * lx / args.per_side, k * ly / args.per_side)
    radius = float(np.min(sim.radii))
    places = np.column_stack([gx.ravel(), gy.ravel(), np.full(gx.size, top + 2.0 * d)])
    new = sim.add_particles({"positions": places, "radii": np.full(len(places), radius),
                             "velocities": np.tile([0.0, 0.0, -0.05], (len(places), 1))})
    stage(f"{len(new)} spheres added")
    sim.run(until=sim.time + 0.02)
    stage("settled again")
    with open(out / "stages.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)


if __name__ == "__main__":
    main()
