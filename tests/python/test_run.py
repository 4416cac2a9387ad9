"""Running from Python: the same bits as the CLI, callbacks, progress,
Ctrl-C, checkpoints and resume."""

import os
import signal
import threading
import time

import numpy as np
import pytest

import finepack
from conftest import SMALL


def summary_numbers(summary):
    """summary.json without what depends on the machine or the invocation
    (a simulation without an out= folder takes no snapshots on the way)."""
    return {k: v for k, v in summary.items()
            if k not in ("wall_time_s", "particle_steps_per_s", "threads",
                         "peak_memory_stepping_bytes", "config", "vtu_snapshots")}


@pytest.mark.parametrize("threads", [1, 2])
def test_a_settled_run_writes_the_clis_particles_csv(small_case, cli, tmp_path, threads):
    cli("run", SMALL, "--out", tmp_path / "cli", "--threads", 1, "--quiet")
    sim = finepack.Simulation(small_case, threads=threads).run(settle=True)
    assert sim.settled
    summary = sim.write(tmp_path / "py")
    for name in ("particles.csv", "contacts.csv", "rdf.csv", "coordination.csv", "forces.csv"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name
    import json
    cli_summary = json.loads((tmp_path / "cli" / "summary.json").read_text())
    assert summary_numbers(summary) == summary_numbers(cli_summary)


def test_a_run_with_an_out_folder_writes_the_clis_logs(small_case, cli, tmp_path):
    case = small_case.with_values({"run.end_time": 0.004})
    cli("run", SMALL, "--set", "run.end_time=0.004", "--out", tmp_path / "cli", "--quiet")
    sim = finepack.Simulation(case, out=tmp_path / "py").run(settle=True)
    sim.write()
    for name in ("energy.csv", "particles.csv", "particles.pvd", "particles_0001.vtu"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name
    # A folder that holds a run is refused, as by the CLI.
    with pytest.raises(finepack.ConfigError, match="already holds a run"):
        finepack.Simulation(case, out=tmp_path / "py")


def test_runs_in_pieces_end_where_one_run_does(small_case):
    whole = finepack.Simulation(small_case).run(steps=3000)
    pieces = finepack.Simulation(small_case)
    pieces.run(steps=1000).run(steps=1234).run(until=3000 * pieces.dt)
    assert pieces.steps == whole.steps == 3000
    order_w, order_p = np.argsort(whole.ids), np.argsort(pieces.ids)
    assert np.array_equal(whole.positions[order_w], pieces.positions[order_p])
    assert np.array_equal(whole.angular_velocities[order_w], pieces.angular_velocities[order_p])


def test_the_callback_is_called_every_k_steps(small_case):
    seen = []
    sim = finepack.Simulation(small_case)
    sim.run(steps=1050, callback=lambda s: seen.append((s.steps, s.energy()["kinetic_translational"])),
            every=100)
    assert [step for step, _ in seen] == list(range(100, 1001, 100))
    assert all(ke > 0.0 for _, ke in seen)


def test_an_exception_in_the_callback_stops_the_run(small_case):
    def fail(sim):
        raise RuntimeError("stop here")
    sim = finepack.Simulation(small_case)
    with pytest.raises(RuntimeError, match="stop here"):
        sim.run(steps=1000, callback=fail, every=300)
    assert sim.steps == 300


class Enough(Exception):
    pass


def test_the_progress_line_reaches_a_callable(small_case):
    # Lines come twice a second: the run goes on for 1.2 s of wall time.
    lines = []
    start = time.monotonic()

    def stop_after_a_while(sim):
        if time.monotonic() - start > 1.2:
            raise Enough
    sim = finepack.Simulation(small_case.with_values({"run.end_time": 1.0}), progress=lines.append)
    with pytest.raises(Enough):
        sim.run(settle=True, callback=stop_after_a_while, every=1000)
    assert lines and all("ETA" in line and "steps/s" in line for line in lines)


def test_run_needs_exactly_one_target(small_case):
    sim = finepack.Simulation(small_case)
    with pytest.raises(ValueError, match="exactly one"):
        sim.run()
    with pytest.raises(ValueError, match="exactly one"):
        sim.run(steps=10, settle=True)
    with pytest.raises(ValueError, match="every"):
        sim.run(steps=10, callback=print, every=0)


def test_ctrl_c_stops_cleanly_with_a_checkpoint_and_resumes_to_the_same_bits(small_case, tmp_path):
    case = small_case.with_values({"run.end_time": 0.02, "run.settle": False})
    sim = finepack.Simulation(case, out=tmp_path / "run")
    timer = threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        sim.run(settle=True)
    timer.join()
    stopped_at = sim.steps
    assert 0 < stopped_at < 200000
    assert (tmp_path / "run" / "checkpoint.bin").exists()
    resumed = finepack.Simulation.resume(tmp_path / "run")
    assert resumed.steps == stopped_at
    resumed.run(settle=True).write(tmp_path / "resumed")
    finepack.Simulation(case).run(settle=True).write(tmp_path / "whole")
    assert ((tmp_path / "resumed" / "particles.csv").read_bytes() ==
            (tmp_path / "whole" / "particles.csv").read_bytes())


def test_a_checkpoint_written_from_python_resumes_to_the_uninterrupted_run(small_case, tmp_path):
    sim = finepack.Simulation(small_case, threads=2).run(steps=25000)
    sim.checkpoint(tmp_path / "ck")
    resumed = finepack.Simulation.resume(tmp_path / "ck", threads=1).run(settle=True)
    whole = finepack.Simulation(small_case).run(settle=True)
    assert resumed.steps == whole.steps
    resumed.write(tmp_path / "a")
    whole.write(tmp_path / "b")
    assert (tmp_path / "a" / "particles.csv").read_bytes() == (tmp_path / "b" / "particles.csv").read_bytes()
    with pytest.raises(finepack.CheckpointError):
        finepack.Simulation.resume(tmp_path / "nothing-here")


def test_write_needs_a_folder(small_case):
    with pytest.raises(ValueError, match="needs a folder"):
        finepack.Simulation(small_case).write()


def test_an_automatic_thread_count_is_not_another_runs(small_case, tmp_path):
    finepack.Simulation(small_case, threads=1).run(steps=10)
    default = finepack.Case.default().with_values({"run.end_time": 1e-6})
    summary = finepack.Simulation(default).run(settle=True).write(tmp_path)
    assert summary["threads"] == os.cpu_count()


def test_run_from_a_callback_is_refused(small_case):
    sim = finepack.Simulation(small_case)
    with pytest.raises(RuntimeError, match="already running"):
        sim.run(steps=200, callback=lambda s: s.run(steps=1), every=100)
    # Reading the state from a callback is fine, and changes nothing.
    seen = []
    sim.run(steps=200, callback=lambda s: seen.append(len(s.contacts())), every=100)
    assert len(seen) == 2


def test_contacts_from_a_callback_leave_the_trajectory_as_it_was(small_case):
    a = finepack.Simulation(small_case).run(steps=3000, callback=lambda s: s.contacts(), every=7)
    b = finepack.Simulation(small_case).run(steps=3000)
    assert np.array_equal(a.positions[np.argsort(a.ids)], b.positions[np.argsort(b.ids)])


def test_resume_and_write_keep_other_runs_folders(small_case, cli, tmp_path):
    cli("run", SMALL, "--set", "run.end_time=0.001", "--out", tmp_path / "cli", "--quiet")
    with pytest.raises(ValueError, match="out must be path or None"):
        finepack.Simulation.resume(tmp_path / "cli", out=tmp_path / "elsewhere")
    sim = finepack.Simulation(small_case).run(steps=10)
    with pytest.raises(finepack.ConfigError, match="already holds a run"):
        sim.write(tmp_path / "cli")
    sim.write(tmp_path / "cli", overwrite=True)
    # A case that cannot be built leaves no folder behind.
    with pytest.raises(finepack.ConfigError):
        finepack.Simulation(small_case.with_values({"run.dt": 1e-3}), out=tmp_path / "bad")
    assert not (tmp_path / "bad").exists()


def test_more_threads_than_cores_warns(small_case):
    cores = os.sysconf("SC_NPROCESSORS_ONLN")
    with pytest.warns(RuntimeWarning, match="oversubscribed"):
        finepack.Simulation(small_case, threads=cores + 1)
    import warnings
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        finepack.Simulation(small_case, threads=1)


def test_a_finished_run_is_not_reopened_and_keeps_its_outputs(small_case, cli, tmp_path):
    # The command line's rule, through the same opening: nothing to resume.
    case = small_case.with_values({"run.end_time": 1e-3, "run.settle": False})
    sim = finepack.Simulation(case, out=tmp_path / "done").run(settle=True)
    sim.write()
    summary = (tmp_path / "done" / "summary.json").read_bytes()
    with pytest.raises(ValueError, match="finished at step"):
        finepack.Simulation.resume(tmp_path / "done", out=tmp_path / "done")
    assert (tmp_path / "done" / "summary.json").read_bytes() == summary
    done = cli("run", "--resume", tmp_path / "done")
    assert "nothing to resume" in done.stderr


def test_walls_from_a_dict_run_as_the_case_files(cli, tmp_path):
    """[[walls]] as a list of dicts (examples/tap.toml's plate): the CLI's
    bits, walls.csv included."""
    import pathlib
    tap = pathlib.Path(SMALL).parent / "tap.toml"
    cli("run", tap, "--set", "run.end_time=0.002", "--out", tmp_path / "cli", "--quiet")
    plate = {"name": "plate", "type": "plane", "point": [0.0, 0.0, 0.0], "normal": [0.0, 0.0, 1.0],
             "oscillation": {"direction": [0.0, 0.0, 1.0], "amplitude": 12.4e-6,
                             "frequency": 200.0, "tap_interval": 0.01}}
    case = finepack.load_case(SMALL, set={"name": "tap", "domain.floor": False, "run.settle": False,
                                          "run.end_time": 0.002, "walls": [plate]})
    sim = finepack.Simulation(case, out=tmp_path / "py").run(settle=True)
    sim.write()
    for name in ("particles.csv", "energy.csv", "walls.csv"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name
    # The plate's load now is walls.csv's last row.
    (load,) = sim.wall_loads()
    last = (tmp_path / "cli" / "walls.csv").read_text().splitlines()[-1].split(",")
    assert load["name"] == last[1] == "plate"
    assert list(load["force"]) == [float(v) for v in last[2:5]]
    assert list(load["point"]) == [float(v) for v in last[8:11]]
