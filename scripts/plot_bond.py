#!/usr/bin/python3
"""The Bond-number figure (fig13_bond_number) over the cases of several
study folders at once: do the paper's cases, a sweep of the Hamaker
constant and beds of other sizes fall on one curve?

    /usr/bin/python3 scripts/plot_bond.py STUDY_DIR [STUDY_DIR ...] --out DIR [--formats png svg]

Each folder's cases form series of their own (labelled with the folder's
name), one point per case: the mean over its seeds with its standard
error. Cases without vdW (Bo = 0) are left out of the log axis.
"""

import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display needed

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from studyplot import bond, study  # noqa: E402


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("study_dirs", nargs="+")
    parser.add_argument("--out", required=True)
    parser.add_argument("--formats", nargs="+", default=["png", "svg"])
    args = parser.parse_args(argv)
    cases = []
    for folder in args.study_dirs:
        found, _ = study.load_study(folder)
        if not found:
            print(f"plot_bond: no finished case in {folder}", file=sys.stderr)
            return 2
        cases += found
    written = []
    bond.plot_bond(cases, args.out, args.formats, written)
    for path in written:
        print(path)
    return 0 if written else 2


if __name__ == "__main__":
    sys.exit(main())
