#!/usr/bin/env python3
"""Discharge of examples/hopper.toml's conical hopper over orifice sizes and
seeds, and Beverloo's law fitted to it.

For each orifice radius and seed: the hopper's STL (examples/meshes/
make_hopper.py, the cone 30 degrees off the vertical), the example's case
with that file and seed, run for `--end` seconds with every sphere's place
traced each `--trace` seconds (trace.csv). The count of spheres whose
centre is below the orifice's plane (z = 0.4 mm) against time gives the
mass flow W (kg/s): the slope of a line through the count between 10 % and
60 % of the spheres, times a sphere's mass. A run whose count stays below
60 % has stopped (an arch): its W is left out of the fit and the count
that passed is reported.

Beverloo: W = C rho_b sqrt(g) (D - k d)^(5/2), D the orifice diameter, d
the sphere diameter, rho_b the bulk density in the hopper, taken as 0.6 of
the solid density (a loose random packing; the hopper's own is not
measured). W^(2/5) is linear in D: the line through the mean W^(2/5) per
orifice gives k (its root, over d) and C (its slope to the 5/2 over
rho_b sqrt(g)).

Writes OUT/discharge.csv (orifice_radius_m, seed, flow_kg_per_s, passed,
stopped) and OUT/beverloo.json; prints both.

Usage: scripts/hopper_discharge.py [--finepack BIN] [--out DIR] [--seeds N]
       [--orifices R1,R2,...] [--jobs J] [--end S] [--vdw]
"""
import argparse
import concurrent.futures
import csv
import json
import math
import os
import pathlib
import statistics
import subprocess
import sys

HERE = pathlib.Path(__file__).resolve().parent.parent
D_SPHERE = 50e-6  # m, the example's spheres
RHO_SOLID = 2500.0  # kg/m^3, the paper's material
SOLID_FRACTION = 0.6  # in the hopper, assumed (see the docstring)
G = 9.81
Z_ORIFICE = 0.4e-3  # m


def case_text(stl: pathlib.Path, seed: int, end: float, trace_every: int, vdw: bool) -> str:
    text = (HERE / "examples" / "hopper.toml").read_text()
    text = text.replace('file = "meshes/hopper.stl"', f'file = "{stl}"')
    text = text.replace("seed = 12345", f"seed = {seed}")
    text = text.replace("end_time = 0.06 ", f"end_time = {end} ")
    text = text.replace("vtu_interval = 0.005", "vtu_interval = 0.0")
    text = text.replace("[output]", f"[output]\ntrace_every = {trace_every}")
    if vdw:
        text = text.replace("vdw = false\nvdw_floor = false", "vdw = true\nvdw_floor = true")
    return text


def one(args, radius: float, seed: int) -> dict:
    run = pathlib.Path(args.out) / f"r{radius * 1e6:.0f}um_s{seed}"
    run.mkdir(parents=True, exist_ok=True)
    stl = run / "hopper.stl"
    subprocess.run([sys.executable, str(HERE / "examples" / "meshes" / "make_hopper.py"), "64",
                    repr(radius), str(stl)], check=True, capture_output=True)
    (run / "case.toml").write_text(case_text(stl, seed, args.end, args.trace_every, args.vdw))
    if not (run / "out" / "summary.json").exists():
        subprocess.run(["nice", "-n", "19", args.finepack, "run", str(run / "case.toml"), "--out",
                        str(run / "out"), "--quiet", "--overwrite", "--threads", "1"], check=True)
    below: dict[float, int] = {}
    total = set()
    with open(run / "out" / "trace.csv") as f:
        for row in csv.DictReader(f):
            t = float(row["t_s"])
            total.add(row["id"])
            below[t] = below.get(t, 0) + (float(row["z_m"]) < Z_ORIFICE)
    n = len(total)
    times = sorted(below)
    window = [(t, below[t]) for t in times if 0.1 * n <= below[t] <= 0.6 * n]
    passed = below[times[-1]]
    stopped = passed < 0.6 * n or len(window) < 3
    flow = math.nan
    if not stopped:
        ts, ns = zip(*window)
        mt, mn = statistics.fmean(ts), statistics.fmean(ns)
        slope = sum((t - mt) * (c - mn) for t, c in window) / sum((t - mt) ** 2 for t in ts)
        flow = slope * RHO_SOLID * math.pi / 6.0 * D_SPHERE**3
    return {"orifice_radius_m": radius, "seed": seed, "flow_kg_per_s": flow, "passed": passed,
            "spheres": n, "stopped": stopped}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--finepack", default=str(HERE / "build" / "finepack"))
    ap.add_argument("--out", default="runs/hopper_discharge")
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--orifices", default="0.15e-3,0.2e-3,0.25e-3,0.3e-3", help="radii, m")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--end", type=float, default=0.08, help="s simulated per run")
    ap.add_argument("--trace-every", type=int, default=5000, help="steps between traced states")
    ap.add_argument("--vdw", action="store_true", help="with the paper's van der Waals attraction")
    args = ap.parse_args()
    radii = [float(r) for r in args.orifices.split(",")]
    jobs = [(r, 12345 + s) for r in radii for s in range(args.seeds)]
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        rows = list(pool.map(lambda j: one(args, *j), jobs))
    out = pathlib.Path(args.out)
    with open(out / "discharge.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    print("| orifice D (m) | D/d | W (kg/s), mean +- sd over seeds | stopped | passed |")
    print("|---|---|---|---|---|")
    points = []
    for r in radii:
        mine = [x for x in rows if x["orifice_radius_m"] == r]
        flows = [x["flow_kg_per_s"] for x in mine if not x["stopped"]]
        stopped = sum(x["stopped"] for x in mine)
        mean = statistics.fmean(flows) if flows else math.nan
        sd = statistics.stdev(flows) if len(flows) > 1 else math.nan
        print(f"| {2 * r:.3g} | {2 * r / D_SPHERE:.1f} | {mean:.4g} +- {sd:.2g} | {stopped} of "
              f"{len(mine)} | {[x['passed'] for x in mine]} |")
        if flows and stopped == 0:
            points.append((2 * r, statistics.fmean(f**0.4 for f in flows)))
    fit = {"orifices_fitted": len(points), "rho_b_kg_m3": SOLID_FRACTION * RHO_SOLID}
    if len(points) >= 2:
        xs, ys = zip(*points)
        mx, my = statistics.fmean(xs), statistics.fmean(ys)
        slope = sum((x - mx) * (y - my) for x, y in points) / sum((x - mx) ** 2 for x in xs)
        root = mx - my / slope  # where W^(2/5) = 0: D = k d
        fit["k"] = root / D_SPHERE
        fit["C"] = slope**2.5 / (fit["rho_b_kg_m3"] * math.sqrt(G))
        print(f"Beverloo: C = {fit['C']:.3f} (published 0.55-0.65), k = {fit['k']:.2f} "
              f"(published 1.3-2.9), rho_b = {fit['rho_b_kg_m3']:.0f} kg/m^3 assumed")
    (out / "beverloo.json").write_text(json.dumps(fit, indent=1) + "\n")


if __name__ == "__main__":
    main()
