#!/usr/bin/python3
"""The shape of a study's force distributions, case by case: the 5 %,
50 % and 95 % quantiles of P(z_c) and P(z_v), per contact and per particle,
and the share of the samples in the largest bin (a spike puts nearly all
of them in one), each as mean +- standard error over the case's seeds.

Usage: force_quantiles.py STUDY_DIR [--only NAME ...] [--out OUT.md]

Reads each run's forces.csv (finepack run: the binned densities, columns
series, basis, z, density, samples); the quantiles are read off the
cumulative density at the upper edge of the bin where it crosses.

    finepack study examples/study_zv_jkr.toml --only mono --seeds 3 --out runs/zv_jkr
    scripts/force_quantiles.py runs/zv_jkr --only mono50 mono70 mono100
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from study_report import (Study, density_points, fmt_me, quantile_from_density,  # noqa: E402
                          read_csv)


def largest_bin_share(rows, series, basis):
    """The largest bin's share of the samples (density x width)."""
    pts = density_points(rows, series, basis)
    if len(pts) < 2:
        return float("nan")
    width = pts[1][0] - pts[0][0]
    return max(d for _, d in pts) * width


def main(folder, only, out_path):
    s = Study(folder)
    groups = [g for g in s.runs if not only or any(o in g for o in only)]
    if not groups:
        sys.exit(f"no case of {folder} matches {' '.join(only)}")
    lines = ["Force distributions, mean +- standard error over each case's seeds: quantiles "
             "of z = |F| / m g, and the largest bin's share of the samples.", "",
             "| case | seeds | series | basis | 5 % | median | 95 % | largest bin |",
             "|---|---:|---|---|---:|---:|---:|---:|"]
    for g in groups:
        runs = [os.path.join(folder, r["case"]) for r in s.runs[g]]
        runs = [r for r in runs if os.path.exists(os.path.join(r, "forces.csv"))]
        rows_of = [read_csv(os.path.join(r, "forces.csv")) for r in runs]
        for series in ("z_c", "z_v"):
            for basis in ("contact", "particle"):
                q = [[quantile_from_density(rows, series, basis, p) for rows in rows_of]
                     for p in (0.05, 0.5, 0.95)]
                peak = [100 * largest_bin_share(rows, series, basis) for rows in rows_of]
                lines.append(f"| {g} | {len(rows_of)} | {series} | {basis} | " +
                             " | ".join(fmt_me(v, 1) for v in q) + f" | {fmt_me(peak, 0)} % |")
    text = "\n".join(lines) + "\n"
    if out_path:
        with open(out_path, "w") as f:
            f.write(text)
    print(text)


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("study_dir")
    parser.add_argument("--only", nargs="+", default=[])
    parser.add_argument("--out")
    args = parser.parse_args()
    main(args.study_dir, args.only, args.out)
