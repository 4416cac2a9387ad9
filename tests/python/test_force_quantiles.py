"""scripts/force_quantiles.py on made-up force distributions: a spike puts
its samples in one bin, a flat density spreads its quantiles evenly."""

import csv
import importlib.util

import pytest

from conftest import ROOT

spec = importlib.util.spec_from_file_location("force_quantiles", ROOT / "scripts" / "force_quantiles.py")
quantiles = importlib.util.module_from_spec(spec)
spec.loader.exec_module(quantiles)


def make_run(folder, case, density_of):
    run = folder / case
    run.mkdir()
    with open(run / "forces.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["series", "basis", "z", "density", "samples"])
        for series in ("z_c", "z_v"):
            for basis in ("contact", "particle"):
                for b in range(10):
                    w.writerow([series, basis, b + 0.5, density_of(series, basis, b), 100])


def test_a_spike_fills_one_bin_and_a_flat_density_none(tmp_path, capsys):
    make_run(tmp_path, "mono50", lambda s, b, k: (1.0 if k == 4 else 0.0) if s == "z_v" and b == "contact"
             else 0.1)
    with open(tmp_path / "study.csv", "w") as f:
        f.write("case,group,seed\nmono50,mono50,0\n")
    quantiles.main(str(tmp_path), [], None)
    rows = {tuple(r.split(" | ")[2:4]): r.split(" | ")[4:] for r in capsys.readouterr().out.splitlines()
            if r.startswith("| mono50")}
    spike = rows[("z_v", "contact")]
    assert spike[0] == spike[1] == spike[2] == "5.0"  # every quantile in the bin [4, 5)
    assert spike[3] == "100 % |"
    flat = rows[("z_c", "particle")]
    assert [float(v) for v in flat[:3]] == pytest.approx([1.0, 5.0, 10.0])
    assert flat[3] == "10 % |"
