"""scripts/study_report.py on made-up studies whose answers are known: an
ordering beyond the seed spread holds (or is opposite), one within it is
unresolved; a shoulder that only the largest size has is found there."""

import csv
import json
import importlib.util
import math
import random

import pytest

from conftest import ROOT

spec = importlib.util.spec_from_file_location("study_report", ROOT / "scripts" / "study_report.py")
report = importlib.util.module_from_spec(spec)
spec.loader.exec_module(report)

DIAMETERS = [50, 60, 70, 80, 90, 100]


def write_rows(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


def make_study(folder, porosity, shoulder, seeds=5):
    """Monosized cases: porosity(d, k) for seed k, and an RDF with a bump
    of height shoulder(d) at sqrt(3) d on a flat g = 1."""
    rng = random.Random(3)
    folder.mkdir(exist_ok=True)
    rows = []
    for d in DIAMETERS:
        for k in range(seeds):
            name = f"mono{d}" + (f".s{k + 1}" if k else "")
            run = folder / name
            run.mkdir()
            p = porosity(d, k)
            rows.append({"case": name, "group": f"mono{d}", "seed": k, "porosity": p,
                         "porosity_bulk": p - 0.03, "porosity_below_surface": p - 0.02,
                         "coordination_number": 10 - 10 * p})
            rdf = []
            for b in range(300):
                r = 0.01 + 0.02 * b
                g = 1.0 + shoulder(d) * math.exp(-((r - math.sqrt(3)) / 0.02) ** 2)
                g += 2.0 * math.exp(-((r - 2.0) / 0.03) ** 2) + rng.gauss(0, 0.002)
                rdf.append({"r_m": r * d * 1e-6, "r_over_unit": r, "g": g, "pairs": 1})
            write_rows(run / "rdf.csv", rdf)
            write_rows(run / "forces.csv", [
                {"series": s, "basis": b, "z": z, "density": 0.1}
                for s, b in (("z_v", "particle"), ("z_c", "contact")) for z in range(5, 100, 10)])
    write_rows(folder / "study.csv", rows)


def verdicts(folder, capsys):
    report.main(str(folder), None)
    out = capsys.readouterr().out
    rows = [line.split(" | ") for line in out.splitlines() if line.startswith("| monosized")]
    return {(r[0].lstrip("| "), r[1]): r[2] for r in rows}


def test_an_ordering_beyond_the_seeds_holds_and_its_reverse_is_opposite(tmp_path, capsys):
    rng = random.Random(1)
    make_study(tmp_path / "a", lambda d, k: 0.6 - 0.001 * d + rng.gauss(0, 0.002),
               lambda d: 0.5 if d == 100 else 0.0)
    v = verdicts(tmp_path / "a", capsys)
    assert v[("monosized: porosity rises as d falls from 100 to 50 um", "box porosity")] == "holds"
    assert v[("monosized: coordination falls as d falls", "Z")] == "holds"
    assert v[("monosized RDF: a peak at r = sqrt(3) d only for 100 um",
              report.shoulder_label(math.sqrt(3)))] == "holds"
    assert v[("monosized RDF: a peak at r = 2d for every size", report.shoulder_label(2.0))] == "holds"
    make_study(tmp_path / "b", lambda d, k: 0.4 + 0.001 * d + rng.gauss(0, 0.002),
               lambda d: 0.01 * (d - 40))
    v = verdicts(tmp_path / "b", capsys)
    assert v[("monosized: porosity rises as d falls from 100 to 50 um", "box porosity")] == "opposite"
    assert v[("monosized RDF: a peak at r = sqrt(3) d only for 100 um",
              report.shoulder_label(math.sqrt(3)))].startswith("does not hold; the shoulder grows with d: holds")


def test_a_difference_within_the_seed_spread_is_unresolved(tmp_path, capsys):
    rng = random.Random(2)
    make_study(tmp_path, lambda d, k: 0.5 - 0.00005 * d + rng.gauss(0, 0.01), lambda d: 0.0)
    v = verdicts(tmp_path, capsys)
    assert v[("monosized: porosity rises as d falls from 100 to 50 um", "box porosity")] == "unresolved"


def test_one_seed_says_so(tmp_path, capsys):
    make_study(tmp_path, lambda d, k: 0.6 - 0.001 * d, lambda d: 0.0, seeds=1)
    v = verdicts(tmp_path, capsys)
    assert v[("monosized: porosity rises as d falls from 100 to 50 um", "box porosity")] == "holds (one seed)"


def test_spearman_ties_share_their_rank():
    assert report.spearman([1, 2, 3], [5, 5, 6]) == pytest.approx(math.sqrt(3) / 2)


def test_a_resolved_but_broken_ordering_is_weak(tmp_path, capsys):
    rng = random.Random(4)
    values = {50: 0.40, 60: 0.50, 70: 0.49, 80: 0.48, 90: 0.47, 100: 0.46}
    make_study(tmp_path, lambda d, k: values[d] + rng.gauss(0, 0.001), lambda d: 0.0)
    v = verdicts(tmp_path, capsys)
    # Five of six sizes fall with d, but 50 um's low value tilts the fitted
    # slope the other way: resolved, and far from monotone (rho -0.14).
    assert v[("monosized: porosity rises as d falls from 100 to 50 um", "box porosity")] == "weak (opposite)"


def test_one_seed_finds_the_shoulder_and_says_so(tmp_path, capsys):
    make_study(tmp_path, lambda d, k: 0.6 - 0.001 * d, lambda d: 0.5 if d == 100 else 0.0, seeds=1)
    v = verdicts(tmp_path, capsys)
    assert v[("monosized RDF: a peak at r = sqrt(3) d only for 100 um",
              report.shoulder_label(math.sqrt(3)))] == "holds (one seed)"


def test_the_equal_depth_control_is_judged_as_its_own_family(tmp_path, capsys):
    """eq50-... cases (examples/study_equal_depth.toml) get the bimodal
    verdicts under their own name, beside the paper's bi50-... ones."""
    rng = random.Random(5)
    rows = []
    for prefix, slope in (("bi", +0.02), ("eq", -0.02)):  # box porosity against the fines
        for f, ratio in zip([0.2, 0.4, 0.5, 0.6, 0.8], ["2-8", "4-6", "5-5", "6-4", "8-2"]):
            for k in range(3):
                group = f"{prefix}50-80_{ratio}"
                p = 0.45 + slope * f + rng.gauss(0, 0.001)
                rows.append({"case": group + (f".s{k + 1}" if k else ""), "group": group, "seed": k,
                             "porosity": p, "porosity_bulk": p, "porosity_below_surface": p,
                             "coordination_number": 5.0})
    write_rows(tmp_path / "study.csv", rows)
    report.main(str(tmp_path), None)
    out = capsys.readouterr().out
    verdict = {tuple(r.split(" | ")[:2]): r.split(" | ")[2] for r in out.splitlines()
               if r.startswith("| bimodal")}
    trend = "1:1.6: more small spheres, lower porosity"
    assert verdict[(f"| bimodal {trend}", "box porosity")] == "opposite"
    assert verdict[(f"| bimodal at equal depth {trend}", "box porosity")] == "holds"


def test_neighbours_by_kind_average_the_seeds_summaries(tmp_path):
    rows = []
    for k, small_small in enumerate([2.0, 3.0]):
        case = "bi50-100_8-2" + (".s2" if k else "")
        (tmp_path / case).mkdir()
        species = {"small": {"small_neighbours": small_small, "large_neighbours": 1.0},
                   "large": {"small_neighbours": 5.0, "large_neighbours": 2.5}}
        (tmp_path / case / "summary.json").write_text(json.dumps({"coordination_by_species": species}))
        rows.append({"case": case, "group": "bi50-100_8-2", "seed": k, "porosity": 0.5})
    write_rows(tmp_path / "study.csv", rows)
    table = report.neighbour_kinds(report.Study(str(tmp_path)))
    assert table[-1] == "| bi50-100_8-2 | 2 | 2.50 +- 0.50 | 1.00 +- 0.00 | 5.00 +- 0.00 | 2.50 +- 0.00 |"
