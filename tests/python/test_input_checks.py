"""The module's checks of what a user passes: each refusal names the
mistake, each with a test that failed before the check existed."""

import math
import pickle

import numpy as np
import pytest

import finepack


def simple_cubic(layers, d=50e-6, n=6, start=0.0):
    """An n x n x layers simple cubic bed of spheres of diameter d, its
    bottom layer `start` above touching the floor."""
    i, j, k = np.meshgrid(range(n), range(n), range(layers), indexing="ij")
    x = np.stack([(i.ravel() + 0.5) * d, (j.ravel() + 0.5) * d,
                  (k.ravel() + 0.5) * d + start], axis=1)
    return x, np.full(len(x), 0.5 * d), (n * d, n * d)


def test_bulk_porosity_needs_a_slab_a_diameter_thick():
    # 6 layers less the margins (3 diameters each side) leave no slab:
    # none, wherever the lattice starts; 10 layers leave four periods.
    for start in (0.0, 1e-9, 3e-7):
        x, r, box = simple_cubic(6, start=start)
        assert finepack.analyze(x, r, box)["porosity_bulk"] is None, start
    x, r, box = simple_cubic(10)
    assert finepack.analyze(x, r, box)["porosity_bulk"] == pytest.approx(1 - math.pi / 6,
                                                                          rel=1e-9)


def test_analyze_refuses_a_sphere_below_the_floor_as_simulation_does():
    x, r, box = simple_cubic(4)
    x[5, 2] = 0.5 * r[5] - 5e-6
    with pytest.raises(ValueError, match="row 5: the sphere reaches below the floor"):
        finepack.analyze(x, r, box)
    assert finepack.analyze(x, r, box, floor=False)["n_particles"] == len(x)


def test_run_and_threads_take_only_whole_numbers_in_range(small_case):
    sim = finepack.Simulation(small_case)
    with pytest.raises(ValueError, match="steps=n"):
        sim.run(steps=-5)
    with pytest.raises(ValueError, match="steps=n"):
        sim.run(steps=2.5)
    with pytest.raises(ValueError, match="every=k"):
        sim.run(steps=5, every=0)
    with pytest.raises(ValueError, match="threads"):
        finepack.Simulation(small_case, threads=-1)
    assert sim.steps == 0


def spheres(case, **extra):
    sim = finepack.Simulation(case)
    state = {"positions": sim.positions.copy(), "radii": sim.radii.copy(),
             "ids": sim.ids.copy()}
    state.update(extra)
    return state


def test_given_spheres_have_whole_ids_and_lie_in_the_box(small_case):
    state = spheres(small_case)
    state["ids"] = state["ids"].astype(float)
    state["ids"][3] = 0.7
    with pytest.raises(ValueError, match="row 3 has 0.7"):
        finepack.Simulation(small_case, particles=state)
    state["ids"][3] = 1000.0  # a whole number as a float is taken
    assert 1000 in finepack.Simulation(small_case, particles=state).ids
    state = spheres(small_case)
    state["positions"][7, 0] = -1e-6
    with pytest.raises(ValueError, match="row 7 .*outside the periodic box"):
        finepack.Simulation(small_case, particles=state)


def test_a_box_given_with_spheres_is_taken_and_a_disagreeing_one_refused(small_case):
    state = spheres(small_case)
    lx, ly = finepack.Simulation(small_case).box
    wider = (lx + 50e-6, ly + 50e-6)
    assert finepack.Simulation(small_case, particles=state, box=wider).box == wider
    # The case's own domain.box is taken where it sets one ...
    boxed = small_case.with_values({"domain.box": list(wider)})
    assert finepack.Simulation(boxed, particles=state).box == wider
    # ... and a box= that disagrees with it is refused.
    with pytest.raises(finepack.ConfigError, match="disagrees with the case's domain.box"):
        finepack.Simulation(boxed, particles=state, box=(lx, ly))
    with pytest.raises(ValueError, match="box=.*goes with particles"):
        finepack.Simulation(small_case, box=wider)


def test_a_case_pickles_to_the_same_case(small_case):
    case = small_case.with_values({"material.friction": 0.4})
    back = pickle.loads(pickle.dumps(case))
    assert back.to_dict() == case.to_dict()
    assert back.source == case.source and back.name == case.name
    # A variant of the unpickled case is the variant of the case.
    assert back.with_values({"run.end_time": 0.01}).to_dict() == \
        case.with_values({"run.end_time": 0.01}).to_dict()


def test_the_version_names_the_build():
    info = finepack.build_info
    assert set(info) == {"version", "commit", "type"}
    assert finepack.__version__.startswith(info["version"])
    if info["commit"] != "unknown":
        assert info["commit"].split("+")[0] in finepack.__version__
