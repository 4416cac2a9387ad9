"""Live edits from Python: Simulation.set keeps time, step and contact
history, and is the same edit as an [[events]] entry of the case file."""

import pathlib

import pytest


def test_set_at_a_step_gives_the_bytes_of_the_same_event_in_the_case(small_case, cli, tmp_path):
    import finepack
    short = {"run.end_time": 0.004, "run.settle": False, "output.vtu_interval": 0.0}
    case = small_case.with_values(short)
    sim = finepack.Simulation(case, out=tmp_path / "py")
    sim.run(until=0.002)
    steps, time = sim.steps, sim.time
    sim.set({"forces": {"gravity": False}, "material.friction": 0.5})
    assert (sim.steps, sim.time) == (steps, time)  # time and step carry on
    sim.run(until=0.004)
    sim.write()

    text = pathlib.Path(case.source).read_text()
    event = ('\n[[events]]\ntime = 0.002\nset = { "forces.gravity" = false, '
             '"material.friction" = 0.5 }\n')
    file = tmp_path / "with_event.toml"
    file.write_text(text + event)
    cli("run", file, "--out", tmp_path / "cli", "--quiet", "--set", "run.end_time=0.004",
        "--set", "run.settle=false", "--set", "output.vtu_interval=0")
    assert (tmp_path / "py" / "particles.csv").read_bytes() == \
        (tmp_path / "cli" / "particles.csv").read_bytes()


def test_a_key_that_cannot_change_is_refused_and_the_run_goes_on(small_case):
    import finepack
    sim = finepack.Simulation(small_case)
    sim.run(steps=100)
    before = sim.positions.copy()
    with pytest.raises(finepack.ConfigError, match="'insertion.cells' cannot change"):
        sim.set({"insertion.cells": [4, 4, 4]})
    with pytest.raises(finepack.ConfigError, match="did you mean 'material.friction'"):
        sim.set({"material.frictin": 0.4})
    with pytest.raises(finepack.ConfigError, match="material.friction"):
        sim.set({"material.friction": -1.0})
    assert (sim.positions == before).all()
    assert sim.steps == 100
    sim.run(steps=10)
    assert sim.steps == 110


def test_external_forces_ride_with_their_spheres_and_resume_to_the_same_bits(small_case, tmp_path):
    import numpy as np
    import finepack
    sim = finepack.Simulation(small_case)
    sim.run(steps=2000)
    assert sim.external_forces is None
    weight = 4 / 3 * np.pi * sim.radii ** 3 * 2500.0 * 9.81
    pushed = np.zeros((len(sim), 3))
    pushed[:, 0] = np.where(sim.ids % 2 == 0, weight, 0.0)  # the even ids pushed along x
    by_id = dict(zip(sim.ids, pushed[:, 0]))
    sim.set_external_force(pushed)
    sim.checkpoint(tmp_path / "ck")
    sim.run(steps=3000)
    assert sim.rebuilds > 1
    # Each load stayed with its sphere through the re-orders.
    assert [by_id[i] for i in sim.ids] == list(sim.external_forces[:, 0])
    assert (sim.external_torques == 0.0).all()
    later = finepack.Simulation.resume(tmp_path / "ck")
    later.run(steps=3000)
    assert (later.positions == sim.positions).all()
    assert (later.external_forces == sim.external_forces).all()
    with pytest.raises(ValueError, match="shape"):
        sim.set_external_force(np.zeros((3, 3)))
    sim.set_external_force(None)
    assert sim.external_forces is None
