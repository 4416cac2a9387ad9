#!/usr/bin/python3
"""Sets a control study beside the study it controls, case by case: the
measures of each case in both folders as mean +- standard error over its
seeds, and their difference with its standard error (the two errors added
in quadrature: the two studies' runs are independent). A difference is
marked "*" when it exceeds twice its error.

Usage: control_report.py STUDY_DIR CONTROL_DIR [--out OUT.md] [--only NAME ...]

Reads study.csv of both folders (finepack study); cases are matched by
their group (the case name without its seed suffix); --only keeps the
cases whose names contain one of the NAMEs. For the paper's cases without
van der Waals attraction:

    finepack study examples/study_no_vdw.toml --jobs 2 --out runs/no_vdw
    scripts/control_report.py runs/paper-full-5seeds runs/no_vdw
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from study_report import Study, fmt, mean, stderr  # noqa: E402

MEASURES = [("porosity", "box porosity", 4), ("porosity_bulk", "bulk porosity", 4),
            ("porosity_below_surface", "below surface", 4), ("coordination_number", "Z", 3)]


def difference(a, b):
    """b - a with its standard error, from two independent sets of runs."""
    if len(a) < 2 or len(b) < 2:
        return mean(b) - mean(a), float("nan")
    return mean(b) - mean(a), math.hypot(stderr(a), stderr(b))


def main(study_dir, control_dir, out_path, only):
    study, control = Study(study_dir), Study(control_dir)
    cases = [g for g in study.runs
             if g in control.runs and (not only or any(o in g for o in only))]
    if not cases:
        sys.exit(f"{study_dir} and {control_dir} share no case")
    lines = [f"Control {os.path.basename(os.path.normpath(control_dir))} against "
             f"{os.path.basename(os.path.normpath(study_dir))}: mean +- standard error over each "
             "case's seeds; the difference is control minus study (* beyond twice its error).", ""]
    header = "| case | seeds | " + " | ".join(
        f"{name} | {name}, control | difference" for _, name, _ in MEASURES) + " |"
    lines += [header, "|---|---:|" + "---:|---:|---:|" * len(MEASURES)]
    for g in cases:
        cells = [g, f"{len(study.runs[g])}, {len(control.runs[g])}"]
        for key, _, d in MEASURES:
            a, b = study.values(g, key), control.values(g, key)
            diff, err = difference(a, b)
            me = lambda v: fmt(mean(v), d) + ("" if len(v) < 2 else f" +- {fmt(stderr(v), d)}")
            mark = "*" if not math.isnan(err) and abs(diff) > 2 * err else ""
            cells += [me(a), me(b),
                      f"{diff:+.{d}f}" + ("" if math.isnan(err) else f" +- {err:.{d}f}") + mark]
        lines.append("| " + " | ".join(cells) + " |")
    text = "\n".join(lines) + "\n"
    if out_path:
        with open(out_path, "w") as f:
            f.write(text)
    sys.stdout.write(text)


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description="a control study beside the study it controls")
    parser.add_argument("study_dir")
    parser.add_argument("control_dir")
    parser.add_argument("--out", help="also write the table to this markdown file")
    parser.add_argument("--only", nargs="+", default=[], help="cases whose names contain one")
    a = parser.parse_args()
    main(a.study_dir, a.control_dir, a.out, a.only)
