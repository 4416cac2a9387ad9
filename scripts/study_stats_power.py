#!/usr/bin/python3
"""The power of scripts/study_report.py's trend test: how often it says
"holds" for a trend that is there, against the change over the size
parameter's range, at the designs the project runs (cases x seeds), on
made-up studies with unit noise per run and an offset per seed twice as
large, shared by every case (the block design takes it out). A change of
0 gives the false-positive rate. Prints a markdown table.

Usage: study_stats_power.py [--trials N] [--seed S]
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from study_report import trend_test, verdict_of  # noqa: E402

DESIGNS = [(5, 5), (5, 3), (3, 3)]
CHANGES = [0.0, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0]  # over the range, in noise sd
SEED_OFFSET_SD = 2.0


def detection(cases, seeds, change, trials, rng):
    """The share of studies whose trend (falling by `change`) holds."""
    x = np.linspace(0.0, 1.0, cases)
    y = -change * x[None, :, None] + rng.normal(size=(trials, cases, seeds))
    y += SEED_OFFSET_SD * rng.normal(size=(trials, 1, seeds))
    test = trend_test(x, y, -1)
    return float(np.mean(verdict_of(test["p_side"], test["p_other"]) == "holds"))


def main(trials, seed):
    rng = np.random.default_rng(seed)
    lines = [f"Share of {trials} studies whose falling trend \"holds\" (one-sided t at 5 %), "
             "against its change over the range in units of the runs' noise sd:", "",
             "| change / noise sd | " + " | ".join(f"{c} cases x {s} seeds" for c, s in DESIGNS) + " |",
             "|---:|" + "---:|" * len(DESIGNS)]
    for change in CHANGES:
        rates = [detection(c, s, change, trials, rng) for c, s in DESIGNS]
        lines.append(f"| {change:g} | " + " | ".join(f"{100 * r:.1f} %" for r in rates) + " |")
    print("\n".join(lines))


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description="the power of study_report.py's trend test")
    parser.add_argument("--trials", type=int, default=10000)
    parser.add_argument("--seed", type=int, default=1)
    a = parser.parse_args()
    main(a.trials, a.seed)
