"""Spheres added to, removed from, moved and resized in a running
simulation: the others keep their contact histories, time and step carry
on, a checkpoint continues it to the same bits."""

import numpy as np
import pytest

import finepack


@pytest.fixture
def settled(small_case):
    return finepack.Simulation(small_case).run(until=0.015)


def touching_pairs(sim):
    c = sim.contacts()
    return {(int(a), int(b)) for a, b, t in zip(c["i"], c["j"], c["touching"]) if t and b >= 0}


def test_removing_spheres_keeps_every_other_contact(settled):
    before = touching_pairs(settled)
    top = settled.ids[np.argsort(settled.positions[:, 2])[-5:]]
    steps = settled.steps
    settled.remove(top)
    assert len(settled) == 283 and settled.steps == steps
    assert not set(top) & set(settled.ids)
    after = touching_pairs(settled)
    kept = {p for p in before if p[0] not in top and p[1] not in top}
    assert kept == after  # nothing else lost its contact
    with pytest.raises(ValueError, match="no sphere has id"):
        settled.remove([top[0]])


def test_added_spheres_fall_onto_the_bed_and_resume_to_the_same_bits(settled, tmp_path):
    lx, ly = settled.box
    top = float(np.max(settled.positions[:, 2] + settled.radii))
    r = float(settled.radii[0])
    new = settled.add_particles({"positions": [[0.3 * lx, 0.4 * ly, top + 2 * r],
                                               [0.7 * lx, 0.6 * ly, top + 2 * r]],
                                 "radii": [r, r]})
    assert list(new) == [288, 289] and len(settled) == 290  # after the largest id, 287
    settled.checkpoint(tmp_path / "ck")
    settled.run(until=settled.time + 0.01)
    z = settled.state(order="id")["positions"][-2:, 2]
    assert (z < top + r).all()  # fell onto the bed
    later = finepack.Simulation.resume(tmp_path / "ck")
    later.run(until=settled.time)
    assert (later.state(order="id")["positions"] == settled.state(order="id")["positions"]).all()


def test_bad_additions_are_refused_and_nothing_is_added(settled):
    lx, ly = settled.box
    r = float(settled.radii[0])
    x = settled.positions[0]
    with pytest.raises(ValueError, match="row 1: it overlaps sphere"):
        settled.add_particles({"positions": [[0.5 * lx, 0.5 * ly, 1e-3], x], "radii": [r, r]})
    with pytest.raises(ValueError, match="row 0: radius .* outside the case's sizes"):
        settled.add_particles({"positions": [[0.5 * lx, 0.5 * ly, 1e-3]], "radii": [3 * r]})
    with pytest.raises(ValueError, match="outside the periodic box"):
        settled.add_particles({"positions": [[1.5 * lx, 0.5 * ly, 1e-3]], "radii": [r]})
    with pytest.raises(ValueError, match="id 5 is taken"):
        settled.add_particles({"positions": [[0.5 * lx, 0.5 * ly, 1e-3]], "radii": [r],
                               "ids": [5]})
    assert len(settled) == 288


def test_moving_and_resizing_spheres(small_case):
    case = small_case.with_values({"particles": {"distribution": "bimodal", "d1": 50e-6,
                                                 "d2": 60e-6, "ratio": [1, 1]},
                                   "insertion.cells": [6, 6, 4]})
    sim = finepack.Simulation(case).run(until=0.005)
    lx, ly = sim.box
    small = int(sim.ids[np.argmin(sim.radii)])
    sim.set_positions([small], [[0.5 * lx, 0.5 * ly, 2e-3]])
    row = list(sim.ids).index(small)
    assert sim.positions[row].tolist() == [0.5 * lx, 0.5 * ly, 2e-3]
    before = sim.energy()["kinetic_translational"]
    sim.set_radii([small], [30e-6])  # a small sphere made a large one
    row = list(sim.ids).index(small)
    assert sim.radii[row] == 30e-6
    # Its mass grew by (30/25)^3: its weight (the force on it, alone up
    # there) with it.
    assert sim.forces[row][2] == pytest.approx(-4 / 3 * np.pi * 30e-6 ** 3 * 2500 * 9.81,
                                               rel=1e-12)
    assert sim.energy()["kinetic_translational"] > before  # the same speed, more mass
    with pytest.raises(ValueError, match="outside the case's sizes"):
        sim.set_radii([small], [20e-6])
    sim.run(steps=100)


def test_spheres_added_after_a_removal_and_a_resume_step_as_without_it(settled, tmp_path):
    # Spheres leave, the state is saved, and one joins: resumed or not, the
    # same run.
    settled.remove(settled.ids[np.argsort(settled.ids)[-3:]])
    settled.checkpoint(tmp_path / "ck")
    lx, ly = settled.box
    top = float(np.max(settled.positions[:, 2] + settled.radii))
    r = float(settled.radii[0])
    more = {"positions": [[0.5 * lx, 0.5 * ly, top + 2 * r]], "radii": [r]}
    later = finepack.Simulation.resume(tmp_path / "ck")
    for sim in (settled, later):
        sim.add_particles(more)
        sim.run(until=sim.time + 0.003)
    assert (later.positions == settled.positions).all()
