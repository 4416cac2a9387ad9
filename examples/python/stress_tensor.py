#!/usr/bin/python3
"""The stress tensor of a bed pressed by a servo piston (examples/piston.toml):
every millisecond, the bed's Love-Weber stress from its interactions
(sim.stress(), in the volume under the piston), the piston's load over its
area, and the fabric tensor's vertical share. For a bed at rest between
the floor and a piston at height h pushing with F, the tensor's zz part
times the volume V = A h is h F + sum m g z exactly (each sphere's forces
balance); the script prints how close the pressed bed comes to that.
Writes stress.csv (t_s, piston_z_m, piston_load_N, piston_pressure_Pa,
sigma_xx_Pa, sigma_yy_Pa, sigma_zz_Pa, fabric_zz).

    /usr/bin/python3 examples/python/stress_tensor.py --out /tmp/stress
"""
import argparse
import csv
import pathlib

import numpy as np

import finepack

ROOT = pathlib.Path(__file__).resolve().parents[2]


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--case", default=str(ROOT / "examples" / "piston.toml"),
                        help="a case with a servo piston, its first wall (default: piston.toml)")
    parser.add_argument("--until", type=float, default=0.07, help="simulated time (s)")
    parser.add_argument("--threads", type=int, default=0, help="OpenMP threads (0: the case's)")
    parser.add_argument("--out", default="runs/stress_tensor", help="folder for stress.csv")
    args = parser.parse_args()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    sim = finepack.Simulation(finepack.load_case(args.case), threads=args.threads)
    lx, ly = sim.box
    area = lx * ly
    rows = []

    def look(s):
        piston = [w for w in s.wall_loads() if w["name"] != "floor"][0]
        h, load = float(piston["point"][2]), float(piston["force"][2])
        sigma = s.stress(volume=area * h)
        rows.append({"t_s": s.time, "piston_z_m": h, "piston_load_N": load,
                     "piston_pressure_Pa": load / area, "sigma_xx_Pa": sigma[0, 0],
                     "sigma_yy_Pa": sigma[1, 1], "sigma_zz_Pa": sigma[2, 2],
                     "fabric_zz": s.fabric()[2, 2],
                     "balance": sigma[2, 2] * area * h / (h * load + s.energy()["potential_gravity"])})

    sim.run(until=args.until, callback=look, every=int(round(1e-3 / sim.dt)))
    with open(out / "stress.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=[k for k in rows[0] if k != "balance"],
                                extrasaction="ignore")
        writer.writeheader()
        writer.writerows(rows)
    last = rows[-1]
    print(f"t = {last['t_s']:.4g} s: piston at {last['piston_z_m'] * 1e6:.1f} um pressing "
          f"{last['piston_load_N']:.3g} N ({last['piston_pressure_Pa']:.4g} Pa); bed stress "
          f"sigma_zz {last['sigma_zz_Pa']:.4g} Pa, sigma_xx {last['sigma_xx_Pa']:.4g} Pa, "
          f"sigma_yy {last['sigma_yy_Pa']:.4g} Pa (K = sigma_xx / sigma_zz "
          f"{last['sigma_xx_Pa'] / last['sigma_zz_Pa']:.3f}); fabric_zz {last['fabric_zz']:.3f}")
    print(f"sigma_zz V / (h F + sum m g z) = {last['balance']:.6f} (1 at rest); "
          f"rows in {out / 'stress.csv'}")


if __name__ == "__main__":
    main()
