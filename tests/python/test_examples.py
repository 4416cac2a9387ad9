"""The examples in examples/python, each run on the small bed."""

import csv
import json
import re
import subprocess
import sys

import numpy as np
import pytest

import finepack
from conftest import ROOT, SMALL

EXAMPLES = ROOT / "examples" / "python"


def run_example(name, *args):
    done = subprocess.run([sys.executable, str(EXAMPLES / name), *map(str, args)],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return done.stdout


@pytest.fixture(scope="module")
def small_at_rest():
    return finepack.Simulation(finepack.load_case(SMALL)).run(settle=True)


def test_hamaker_sweep_writes_the_runs_measurements(tmp_path, small_at_rest):
    run_example("hamaker_sweep.py", "--case", SMALL, "--hamaker", 1e-21, 6.5e-20,
                "--out", tmp_path)
    rows = list(csv.DictReader(open(tmp_path / "hamaker_sweep.csv")))
    assert [float(r["hamaker_J"]) for r in rows] == [1e-21, 6.5e-20]
    # 6.5e-20 J is the small case's own constant: the same run, the same bits.
    assert float(rows[1]["porosity"]) == small_at_rest.measure()["porosity"]
    # Weaker cohesion packs denser.
    assert float(rows[0]["porosity"]) < float(rows[1]["porosity"])
    assert (tmp_path / "hamaker_sweep.png").stat().st_size > 10000


def test_pour_sphere_lands_on_the_bed(tmp_path):
    out = run_example("pour_sphere.py", "--case", SMALL, "--out", tmp_path)
    m = re.search(r"centre at ([\d.]+) um \(([-\d.]+) um of it below.*touching (\d+) spheres", out)
    assert m, out
    centre, below, touching = float(m[1]), float(m[2]), int(m[3])
    assert 0.0 < below < 100.0 and touching >= 1 and centre > 50.0
    assert len((tmp_path / "particles.csv").read_text().splitlines()) == 1 + 289


def test_measure_during_run_records_every_k_steps(tmp_path, small_at_rest):
    run_example("measure_during_run.py", "--case", SMALL, "--every", 4000, "--out", tmp_path)
    rows = list(csv.DictReader(open(tmp_path / "measurements.csv")))
    assert len(rows) == small_at_rest.steps // 4000
    assert float(rows[-1]["kinetic_energy_J"]) < float(rows[0]["kinetic_energy_J"])
    assert (tmp_path / "measurements.png").exists()


def test_analyze_lammps_reads_a_data_file(tmp_path, small_at_rest):
    sim = small_at_rest
    lx, ly = sim.box
    lines = ["written by the test", "", f"{len(sim)} atoms", "1 atom types", "",
             f"0 {lx!r} xlo xhi", f"0 {ly!r} ylo yhi", "0 1e-3 zlo zhi", "", "Atoms # sphere", ""]
    for k in np.argsort(sim.ids):
        x = sim.positions[k]
        lines.append(f"{sim.ids[k] + 1} 1 {2.0 * sim.radii[k]!r} 2500 {x[0]!r} {x[1]!r} {x[2]!r}")
    (tmp_path / "bed.data").write_text("\n".join(lines) + "\n")
    result = json.loads(run_example("analyze_lammps.py", tmp_path / "bed.data"))
    measured = sim.measure()
    assert result["n_particles"] == len(sim)
    for key in ("porosity", "coordination_number", "porosity_below_surface"):
        assert result[key] == pytest.approx(measured[key], rel=1e-12), key


def test_gravity_switch_shears_the_bed_and_keeps_the_live_edit_calm(tmp_path):
    out = run_example("gravity_switch.py", "--case", SMALL, "--out", tmp_path)
    m = re.search(r"2 ms later: (\S+) J after a live edit, (\S+) J after the rebuild", out)
    assert m, out
    live, rebuilt = float(m[1]), float(m[2])
    assert live < rebuilt, out  # the lost histories set the rebuilt bed moving
    rows = list(csv.DictReader(open(tmp_path / "stages.csv")))
    sheared = [float(r["mean_vx_m_per_s"]) for r in rows if r["stage"] == "sheared"]
    assert all(v > 0.0 for v in sheared[-5:]), out  # the bed creeps along the push, +x


def test_stress_tensor_of_the_pressed_bed_balances_the_piston(tmp_path):
    out = run_example("stress_tensor.py", "--until", 0.06, "--out", tmp_path)
    m = re.search(r"sigma_zz V / \(h F \+ sum m g z\) = ([\d.]+)", out)
    assert m, out
    # At rest between floor and piston the identity is exact; the pressed
    # bed creeps, its residual accelerations a part in 1e4 at most.
    assert float(m[1]) == pytest.approx(1.0, abs=1e-4), out
    rows = list(csv.DictReader(open(tmp_path / "stress.csv")))
    assert float(rows[-1]["piston_load_N"]) > 4e-6  # the piston is pressing
    assert float(rows[-1]["sigma_zz_Pa"]) > float(rows[-1]["piston_pressure_Pa"])  # + weight


def test_add_remove_scrapes_and_refills_the_bed(tmp_path):
    out = run_example("add_remove.py", "--case", SMALL, "--out", tmp_path)
    m = re.search(r"contacts below the scraped layer: (\d+) of (\d+) still touching", out)
    assert m and int(m[1]) == int(m[2]) > 100, out
    rows = list(csv.DictReader(open(tmp_path / "stages.csv")))
    counts = [int(r["n_particles"]) for r in rows]
    assert counts[0] == 288 and counts[1] < 288 and counts[2] == counts[1] + 25, out
