#!/usr/bin/python3
"""Live edits of a settled bed: gravity switched off, the bed sheared by a
force on each sphere that grows with its height, gravity switched back on.
Each edit keeps time, step and every contact's history. First it shows
what that is worth: the settled bed's kinetic energy 2 ms after an edit
that changes nothing, against the same bed rebuilt from its state
(Simulation(particles=...): time back to 0, every contact's history lost).
Writes stages.csv (t_s, stage, kinetic energy in J, mean x speed in m/s).

    /usr/bin/python3 examples/python/gravity_switch.py --case examples/small.toml --out /tmp/gs
"""
import argparse
import csv
import pathlib

import numpy as np

import finepack


def kinetic(sim):
    e = sim.energy()
    return e["kinetic_translational"] + e["kinetic_rotational"]


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--case", help="the bed's case file (default: the paper's default case)")
    parser.add_argument("--shear", type=float, default=0.2,
                        help="the top sphere's push, as a fraction of its weight")
    parser.add_argument("--threads", type=int, default=0, help="OpenMP threads (0: the case's)")
    parser.add_argument("--out", default="runs/gravity_switch", help="folder for stages.csv")
    args = parser.parse_args()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    case = finepack.load_case(args.case) if args.case else finepack.Case.default()
    bed = finepack.Simulation(case, threads=args.threads).run(settle=True)
    settled = kinetic(bed)
    print(f"{len(bed)} spheres at rest at t = {bed.time:.4g} s, kinetic energy {settled:.3g} J")

    # The rebuild route: the same state as a new simulation.
    state = {"positions": bed.positions, "radii": bed.radii, "velocities": bed.velocities,
             "angular_velocities": bed.angular_velocities, "ids": bed.ids}
    rebuilt = finepack.Simulation(case, threads=args.threads, particles=state)
    rebuilt.run(until=0.002)
    # The live route: an edit that changes nothing, then the same 2 ms.
    bed.set({"material.friction": case.to_dict()["material.friction"]})
    start = bed.time
    bed.run(until=start + 0.002)
    print(f"2 ms later: {kinetic(bed):.3g} J after a live edit, {kinetic(rebuilt):.3g} J after "
          "the rebuild route (its contacts' histories lost)")

    rows = []

    def record(stage):
        rows.append({"t_s": bed.time, "stage": stage, "kinetic_energy_J": kinetic(bed),
                     "mean_vx_m_per_s": float(np.mean(bed.velocities[:, 0]))})

    record("settled")
    bed.set({"forces.gravity": False})
    bed.run(until=bed.time + 0.002)
    record("gravity off")
    # A push along x growing linearly with height: the top sphere's is
    # `shear` of its weight, the bottom's none.
    z = bed.positions[:, 2]
    weight = 4.0 / 3.0 * np.pi * bed.radii ** 3 * case.to_dict()["material.density"] * 9.81
    push = np.zeros((len(bed), 3))
    push[:, 0] = args.shear * weight * (z - z.min()) / (z.max() - z.min())
    bed.set_external_force(push)
    bed.run(until=bed.time + 0.002, callback=lambda s: record("sheared"), every=2000)
    bed.set_external_force(None)
    bed.set({"forces.gravity": True})
    bed.run(until=bed.time + 0.004, callback=lambda s: record("gravity on"), every=4000)
    with open(out / "stages.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    sheared = [r for r in rows if r["stage"] == "sheared"]
    print(f"sheared: mean x speed {sheared[-1]['mean_vx_m_per_s']:.3g} m/s after "
          f"{sheared[-1]['t_s'] - sheared[0]['t_s'] + 2000 * bed.dt:.3g} s; gravity back on, "
          f"kinetic energy {rows[-1]['kinetic_energy_J']:.3g} J at t = {bed.time:.4g} s; "
          f"stages in {out / 'stages.csv'}")


if __name__ == "__main__":
    main()
