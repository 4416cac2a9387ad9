"""Walls from Python: read where they are, drive them in a callback. A
servo in ten lines holds a piston's load as the engine's servo does."""

import numpy as np
import pytest

import finepack
from conftest import ROOT

PISTON = ROOT / "examples" / "piston.toml"
# The piston of examples/piston.toml without its servo: driven from Python.
PLAIN = [{"name": "piston", "type": "plane", "point": [0.0, 0.0, 6e-4],
          "normal": [0.0, 0.0, -1.0]}]


def test_a_servo_in_ten_lines_of_python_holds_the_load(tmp_path):
    case = finepack.load_case(PISTON, set={"walls": PLAIN})
    sim = finepack.Simulation(case)
    # A proportional-integral servo: the integral takes out the offset a
    # proportional one leaves while the bed creeps (creep speed / gain).
    target, top_speed, gain, t_i = 5e-6, 5e-3, 1000.0, 1e-3  # N, m/s, m/s per N, s
    loads, integral = [], [0.0]

    def servo(s):  # every 20 steps
        load = [w for w in s.wall_loads() if w["name"] == "piston"][0]["force"][2]
        if load > 0.0:  # once it touches the bed
            integral[0] += (target - load) * 20 * s.dt
        speed = float(np.clip(gain * (target - load + integral[0] / t_i), -top_speed, top_speed))
        s.drive_wall("piston", [0.0, 0.0, -speed])
        if s.time > 0.06:
            loads.append(load)

    sim.run(until=0.065, callback=servo, every=20)
    # Held within 1 % over the last 5 ms (the engine's servo: 0.4 %).
    assert np.mean(loads) == pytest.approx(target, rel=0.01)
    assert max(abs(np.array(loads) - target)) < 0.05 * target
    piston = sim.walls[0]
    assert piston["name"] == "piston" and piston["type"] == "plane"
    assert piston["point"][2] < 4e-4  # came down from 0.6 mm onto the bed
    # A checkpoint keeps the drive: resumed, the same bits.
    sim.checkpoint(tmp_path / "ck")
    sim.run(until=0.066)
    later = finepack.Simulation.resume(tmp_path / "ck")
    later.run(until=0.066)
    assert (later.positions == sim.positions).all()
    assert later.walls[0]["point"] == sim.walls[0]["point"]


def test_driving_an_unknown_wall_is_refused(small_case):
    sim = finepack.Simulation(finepack.load_case(PISTON))
    with pytest.raises(ValueError, match="no wall named 'lid'"):
        sim.drive_wall("lid", [0, 0, 1e-3])
    with pytest.raises(ValueError, match="velocity"):
        sim.drive_wall("piston", [0, 1e-3])
