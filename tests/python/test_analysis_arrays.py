"""The analysis as arrays: the state by id and unwrapped, per-sphere
coordination, the RDF, and the stress and fabric tensors of a bed."""

import numpy as np
import pytest

import finepack


@pytest.fixture(scope="module")
def bed():
    from conftest import SMALL
    return finepack.Simulation(finepack.load_case(SMALL)).run(settle=True)


def test_stress_at_rest_is_the_beds_weight_and_the_fabric_has_trace_one(bed):
    sigma = bed.stress()
    lx, ly = bed.box
    top = float(np.max(bed.positions[:, 2] + bed.radii))
    volume = lx * ly * top
    # sigma_zz V = sum m g z for a bed at rest on the floor.
    assert sigma[2, 2] * volume == pytest.approx(bed.energy()["potential_gravity"], rel=1e-5)
    assert sigma[2, 2] > 0.0  # compression positive
    assert bed.stress(volume=2 * volume)[2, 2] == pytest.approx(0.5 * sigma[2, 2], rel=1e-12)
    fabric = bed.fabric()
    assert np.trace(fabric) == pytest.approx(1.0, rel=1e-12)
    assert np.allclose(fabric, fabric.T)


def test_coordination_and_rdf_agree_with_the_measurements(bed):
    z = bed.coordination()
    assert z.shape == (len(bed),)
    assert z.mean() == pytest.approx(bed.measure()["coordination_number"], rel=1e-12)
    rdf = bed.rdf()
    d = 2 * bed.radii[0]
    assert rdf["length_unit"] == pytest.approx(d)
    peak = rdf["r"][np.nanargmax(rdf["g"])]
    assert peak == pytest.approx(d, rel=0.05)  # the contact peak at one diameter
    with pytest.raises(ValueError, match="r_max"):
        bed.rdf(r_max=10.0)


def test_state_by_id_and_unwrapped_follows_a_sphere_across_the_box(small_case, tmp_path):
    sim = finepack.Simulation(small_case.with_values({"forces.gravity": False}))
    lx, _ = sim.box
    first = sim.state(order="id")
    assert list(first["ids"]) == sorted(first["ids"])
    assert (first["images"] == 0).all()
    # Every sphere pushed along +x to cover 1.2 box lengths in 20 ms (at
    # 4 cm/s at the end, within the health check's speed).
    mass = 4 / 3 * np.pi * sim.radii ** 3 * 2500.0
    push = np.zeros((len(sim), 3))
    push[:, 0] = mass * 2.4 * lx / 0.02 ** 2
    sim.set_external_force(push)
    xs = []
    for k in range(10):
        if k == 5:
            sim.checkpoint(tmp_path / "ck")
        sim.run(until=sim.time + 0.002)
        xs.append(sim.state(order="id", unwrapped=True)["positions"][:, 0])
    xs = np.array(xs)
    # Continuous: no jump of a box length between two looks 2 ms apart.
    assert np.abs(np.diff(xs, axis=0)).max() < 0.5 * lx
    travelled = xs[-1] - first["positions"][:, 0]
    last = sim.state(order="id")
    free = travelled > lx  # the spheres that went round the box (the others bunch up)
    assert free.sum() > 20
    assert (last["images"][free, 0] >= 1).all()
    assert np.allclose(last["positions"][:, 0] + last["images"][:, 0] * lx, xs[-1], rtol=0,
                       atol=1e-12)
    # A checkpoint keeps the counts: resumed, the same unwrapped positions.
    later = finepack.Simulation.resume(tmp_path / "ck")
    later.run(until=sim.time)
    assert (later.state(order="id", unwrapped=True)["positions"][:, 0] == xs[-1]).all()
    with pytest.raises(ValueError, match="order"):
        sim.state(order="tag")
