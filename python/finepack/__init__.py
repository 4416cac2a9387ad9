"""finepack from Python: cases, runs, state as numpy arrays, measurements.

The engine is the one `finepack run` uses, stepped by the same loop, so a
case run here ends with the same particles.csv, bit for bit, for any thread
count. SI units throughout. docs/PYTHON.md describes every call.
"""

import json as _json
import numbers as _numbers
import os as _os
import pathlib as _pathlib

import numpy as _np

from ._finepack import Case, CheckpointError, ConfigError, NumericalFailure
from ._finepack import _Simulation
from ._finepack import _build
from ._finepack import analyze as _analyze

# The engine's build: its version, git commit ("+dirty": changed files;
# "unknown": not built from git) and CMake build type, as summary.json's
# "build" records it.
build_info = dict(_build)
# PEP 440: the version, with the commit as its local part.
__version__ = _build["version"] + (
    "" if _build["commit"] == "unknown" else "+g" + _build["commit"].replace("+dirty", ".dirty"))

__all__ = [
    "__version__",
    "build_info",
    "Case",
    "CheckpointError",
    "ConfigError",
    "NumericalFailure",
    "Simulation",
    "analyze",
    "load_case",
]


def _toml(value):
    """A Python value as the TOML text of a config value."""
    if isinstance(value, bool) or isinstance(value, _np.bool_):
        return "true" if value else "false"
    if isinstance(value, _numbers.Integral):
        return str(int(value))
    if isinstance(value, _numbers.Real):
        return repr(float(value))
    if isinstance(value, (str, _os.PathLike)):
        return _json.dumps(str(value))  # a TOML basic string
    if isinstance(value, (list, tuple, _np.ndarray)):
        return "[" + ", ".join(_toml(v) for v in value) + "]"
    if isinstance(value, dict):  # an inline table: a wall of "walls", an oscillation
        return "{" + ", ".join(f"{k} = {_toml(v)}" for k, v in value.items()) + "}"
    raise TypeError(f"a config value must be a bool, number, string, list or dict, got {value!r}")


def _flatten(values, prefix=""):
    """{"particles": {"diameter": d}} -> {"particles.diameter": d}."""
    out = {}
    for key, value in values.items():
        name = f"{prefix}.{key}" if prefix else str(key)
        if isinstance(value, dict):
            out.update(_flatten(value, name))
        else:
            out[name] = value
    return out


def _assignments(values):
    return [(k, _toml(v)) for k, v in _flatten(values or {}).items()]


def load_case(path, set=None):
    """Reads a case file (TOML), with `set` = {"dotted.key": value} on top.

    Raises ConfigError with the CLI's message (file, line, key, suggestion).
    """
    return Case._load(str(path), _assignments(set), "set")


def _default(set=None):
    """The paper's default case (monosized 50 um), with `set` on top."""
    return Case._load("", _assignments(set), "set")


def _from_dict(values):
    """A case from a dict, nested ({"run": {"end_time": 0.05}}) or dotted
    ({"run.end_time": 0.05}); keys it does not name keep their defaults."""
    return Case._load("", _assignments(values), "dict")


def _with_values(self, values):
    """The same case with more keys set (a new Case; this one is unchanged)."""
    return self._with(_assignments(values), "set")


Case.default = staticmethod(_default)
Case.from_dict = staticmethod(_from_dict)
Case.with_values = _with_values

_CSV_COLUMNS = "id,radius,x,y,z,vx,vy,vz,wx,wy,wz"


def _with_particles(case, particles, box=None):
    """The case with its insertion replaced by the given spheres (a dict of
    arrays: positions (n, 3) m, radii (n,) m; optional velocities and
    angular_velocities (n, 3) and ids (n,), whole numbers), in the periodic
    box `box` = (lx, ly) m: the case's domain.box where it sets one (a
    different `box` is a ConfigError), else the case's own (its lattice's)."""
    x = _np.asarray(particles["positions"], dtype=float)
    r = _np.asarray(particles["radii"], dtype=float)
    if x.ndim != 2 or x.shape[1] != 3 or r.shape != (x.shape[0],):
        raise ValueError("particles: positions must have shape (n, 3) and radii (n,)")
    n = x.shape[0]
    v = _np.asarray(particles.get("velocities", _np.zeros((n, 3))), dtype=float)
    w = _np.asarray(particles.get("angular_velocities", _np.zeros((n, 3))), dtype=float)
    ids = _np.asarray(particles.get("ids", _np.arange(1, n + 1)))
    if v.shape != (n, 3) or w.shape != (n, 3) or ids.shape != (n,):
        raise ValueError("particles: velocities and angular_velocities must have shape (n, 3), "
                         "ids (n,)")
    if ids.dtype.kind not in "iu":
        # Floats that are whole numbers are taken; no other kind is.
        whole = _np.isfinite(ids) & (ids == _np.round(ids)) if ids.dtype.kind == "f" else \
            _np.zeros(n, dtype=bool)
        if not whole.all():
            k = int(_np.argmin(whole))
            raise ValueError(f"particles: ids must be whole numbers; row {k} has {ids[k]!r}")
        ids = ids.astype(_np.int64)
    given = case.to_dict()["domain.box"]
    if box is None:
        box = given if given else case.info()["box_m"]
    elif given and [float(b) for b in box] != [float(b) for b in given]:
        raise ConfigError(f"box={tuple(box)!r} disagrees with the case's domain.box = {given!r} "
                          "(m); give one of them")
    lx, ly = (float(b) for b in box)
    outside = (x[:, 0] < 0.0) | (x[:, 0] >= lx) | (x[:, 1] < 0.0) | (x[:, 1] >= ly)
    if outside.any():
        k = int(_np.argmax(outside))
        raise ValueError(f"particles: row {k} (id {int(ids[k])}) lies outside the periodic box "
                         f"[0, {lx!r}) x [0, {ly!r}) m at x = {x[k, 0]!r}, y = {x[k, 1]!r}")
    rows = [_CSV_COLUMNS]
    for k in range(n):
        values = [r[k], *x[k], *v[k], *w[k]]
        rows.append(f"{int(ids[k])}," + ",".join(repr(float(a)) for a in values))
    return case.with_values({"insertion.method": "list", "insertion.inline_csv": "\n".join(rows),
                             "insertion.file": "", "domain.box": [lx, ly]})


def _check_threads(threads):
    if not isinstance(threads, _numbers.Integral) or threads < 0:
        raise ValueError(f"threads must be a whole number >= 0 (0: the case's run.threads), "
                         f"got {threads!r}")


class Simulation(_Simulation):
    """A run of a case: Simulation(case, threads=0, out=None, overwrite=False,
    progress=False, particles=None, box=None).

    threads: OpenMP threads (0: the case's run.threads). out: a folder for
    the CLI's logs, snapshots and checkpoints while running (None: no files
    until write()). progress: True prints the CLI's progress line, a callable
    receives each line. particles: spheres to start from instead of the
    case's insertion, a dict of arrays: positions (n, 3) m, radii (n,) m,
    optional velocities (n, 3) m/s, angular_velocities (n, 3) rad/s, ids (n,)
    whole numbers; every centre inside the box. box: (lx, ly) m, the periodic
    box of those spheres (default: the case's domain.box, else its own; a
    box that disagrees with the case's domain.box is a ConfigError).
    SI units throughout; docs/PYTHON.md.
    """

    def __init__(self, case, threads=0, out=None, overwrite=False, progress=False,
                 particles=None, box=None):
        _check_threads(threads)
        if particles is not None:
            case = _with_particles(case, particles, box)
        elif box is not None:
            raise ValueError("box=(lx, ly) goes with particles=...; a case's own box is "
                             "domain.box")
        super().__init__(case, threads, None if out is None else _pathlib.Path(out), overwrite,
                         progress)

    @classmethod
    def resume(cls, path, threads=0, out=None, progress=False):
        """The run saved in the checkpoint folder `path`, ready to continue."""
        _check_threads(threads)
        sim = cls.__new__(cls)
        _Simulation.__init__(sim, _pathlib.Path(path), threads,
                             None if out is None else _pathlib.Path(out), progress)
        return sim

    def run(self, until=None, steps=None, settle=False, callback=None, every=1):
        """Steps to time `until` (s), by `steps` steps, or with settle=True to
        rest or the case's end_time (as `finepack run`). callback(sim) is
        called after every `every` steps. Returns the simulation."""
        # The checks cost a one-step call little: a plain int passes the
        # first test (numpy's integers the second).
        if steps is not None and not (type(steps) is int and steps >= 0):
            if not isinstance(steps, _numbers.Integral) or steps < 0:
                raise ValueError(f"run(steps=n) needs a whole number n >= 0, got {steps!r}")
            steps = int(steps)
        if not (type(every) is int and every >= 1):
            if not isinstance(every, _numbers.Integral) or every < 1:
                raise ValueError(f"run(every=k) needs a whole number k >= 1, got {every!r}")
            every = int(every)
        return self._run(until, steps, settle, callback, every)

    def set(self, values):
        """Changes keys of the running case, keeping time, step and every
        contact's history: set({"forces.gravity": False, "material.friction":
        0.5}) (nested dicts or dotted keys, as Case.with_values). Each key is
        checked as in a case file (ConfigError); a key that cannot change
        mid-run (sizes, insertion, box, walls, time step, outputs, density,
        the normal law) is refused with the reason, the run left as it was.
        The forces of the current state are evaluated again under the new
        settings; a checkpoint keeps them, so a resumed run continues alike.
        An [[events]] entry of the case file makes the same edit at a time."""
        self._set(_assignments(values))
        return self

    def _rows(self, ids, what):
        """The rows of the spheres `ids` (each present, once)."""
        ids = _np.asarray(ids).reshape(-1)
        if ids.dtype.kind not in "iu":
            raise ValueError(f"{what}: ids must be whole numbers")
        row_of = {int(i): k for k, i in enumerate(self.ids)}
        rows = []
        for i in ids:
            if int(i) not in row_of:
                raise ValueError(f"{what}: no sphere has id {int(i)}")
            rows.append(row_of[int(i)])
        if len(set(rows)) != len(rows):
            raise ValueError(f"{what}: an id is given twice")
        return rows

    def add_particles(self, particles):
        """Adds spheres to the running simulation: a dict of positions (n, 3)
        m, radii (n,) m and optional velocities (n, 3) m/s,
        angular_velocities (n, 3) rad/s, ids (n,) (default: after the
        largest id) and materials (n,) names (a case of several; default:
        the first). Each must lie inside the box and above the floor, overlap
        no sphere beyond the case's insertion.overlap_tolerance, and have a
        radius within the case's sizes (the time step and cut-off were set
        for them); a row that does not is refused, named, and nothing is
        added. Time, step and every contact's history carry on; the new
        spheres have none. Views taken before (sim.positions, ...) must be
        taken again: the arrays are made anew. Returns their ids."""
        x = _np.asarray(particles["positions"], dtype=float).reshape(-1, 3)
        r = _np.asarray(particles["radii"], dtype=float).reshape(-1)
        n = len(r)
        if x.shape != (n, 3):
            raise ValueError("add_particles: positions must have shape (n, 3) and radii (n,)")
        v = _np.asarray(particles.get("velocities", _np.zeros((n, 3))), dtype=float)
        w = _np.asarray(particles.get("angular_velocities", _np.zeros((n, 3))), dtype=float)
        first = int(self.ids.max()) + 1 if len(self) else 1
        ids = _np.asarray(particles.get("ids", _np.arange(first, first + n)))
        if ids.shape != (n,) or ids.dtype.kind not in "iu":
            raise ValueError("add_particles: ids must be (n,) whole numbers")
        materials = [str(m) for m in particles.get("materials", [])]
        if materials and len(materials) != n:
            raise ValueError("add_particles: one material per sphere")
        self._add(x, r, v, w, ids.astype(_np.int64), materials)
        return ids

    def remove(self, ids):
        """Removes the spheres `ids` from the running simulation; every other
        pair keeps its contact history. (Not outflow: outflow.csv lists the
        outlet's.) Views taken before must be taken again."""
        self._remove(self._rows(ids, "remove"))
        return self

    def set_positions(self, ids, positions):
        """Moves the spheres `ids` to `positions` ((n, 3) m, wrapped into the
        box); the neighbour list is rebuilt, pairs still in range keeping
        their histories, and the forces evaluated again."""
        self._move(self._rows(ids, "set_positions"), _np.asarray(positions, dtype=float))
        return self

    def set_radii(self, ids, radii):
        """Gives the spheres `ids` new radii ((n,) m, within the case's sizes),
        their masses and moments of inertia from their densities."""
        radii = [float(r) for r in _np.asarray(radii, dtype=float).reshape(-1)]
        rows = self._rows(ids, "set_radii")
        if len(radii) != len(rows):
            raise ValueError("set_radii: one radius per id")
        self._resize(rows, radii)
        return self

    def drive_wall(self, name, velocity):
        """Wall `name` (a [[walls]] entry) moves at `velocity` ((3,) m/s)
        besides its case's motions, from where it is now until the next
        drive_wall: in a callback, a servo or any motion of your own.
        Checkpoints keep it. sim.walls shows where each wall is."""
        names = [w["name"] for w in self.walls]
        if name not in names:
            raise ValueError(f"drive_wall: no wall named {name!r}; the case's: {names}")
        v = _np.asarray(velocity, dtype=float).reshape(-1)
        if v.shape != (3,):
            raise ValueError("drive_wall: velocity is (vx, vy, vz), m/s")
        self._drive_wall(names.index(name), v.tolist())
        return self

    def set_external_force(self, forces, torques=None):
        """A force (N) and torque (N m) on each sphere at every step from
        now on, besides the contacts and gravity: (n, 3) arrays in the rows'
        order (as sim.positions; the engine keeps each with its sphere when
        the rows re-order). torques=None: none. forces=None takes every
        external load off. The forces of the current state are evaluated
        again with them; checkpoints keep them. sim.external_forces and
        sim.external_torques read them back (copies; None when off)."""
        self._set_external(forces, torques)
        return self

    def state(self, order="rows", unwrapped=False):
        """The state as a dict of copies: ids (n,), positions (n, 3) m,
        velocities (n, 3) m/s, angular_velocities (n, 3) rad/s, radii (n,) m,
        forces (n, 3) N, and images (n, 2): how many times each sphere has
        crossed the periodic faces along x and y since the start (+1 toward
        +x). order="rows": the rows' order (which changes at neighbour
        rebuilds); order="id": sorted by id, the same from call to call.
        unwrapped=True: positions + images x (lx, ly), continuous in time (a
        mean square displacement needs them). A run continued from a
        checkpoint written under mpirun counts from where it continued."""
        if order not in ("rows", "id"):
            raise ValueError(f'state(order=...) is "rows" or "id", got {order!r}')
        images = self._image_counts()
        if images is None:
            raise RuntimeError("periodic crossings are counted by a run on one process")
        out = {"ids": self.ids.copy(), "positions": self.positions.copy(),
               "velocities": self.velocities.copy(),
               "angular_velocities": self.angular_velocities.copy(),
               "radii": self.radii.copy(), "forces": self.forces.copy(), "images": images}
        if unwrapped:
            lx, ly = self.box
            out["positions"][:, 0] += images[:, 0] * lx
            out["positions"][:, 1] += images[:, 1] * ly
        if order == "id":
            by_id = _np.argsort(out["ids"], kind="stable")
            out = {k: v[by_id] for k, v in out.items()}
        return out

    def contacts(self):
        """The interacting pairs (and sphere-wall pairs: j = -1 the floor, -2,
        -3 ... the [[walls]] in order) as a numpy
        structured array: i, j (ids), overlap (m, negative: a gap),
        normal_force, tangential_force, vdw_force (N, on i), touching."""
        cols = self._contacts()
        out = _np.empty(len(cols["i"]), dtype=CONTACT_DTYPE)
        for name in CONTACT_DTYPE.names:
            out[name] = cols[name]
        return out

    def write(self, dir=None, overwrite=False):
        """Writes the CLI's final files (particles.csv, summary.json, the
        analysis files, a snapshot) into `dir` (None: the out= folder);
        returns the summary. A folder other than out= that holds a run is
        refused unless overwrite=True."""
        return self._write(None if dir is None else _pathlib.Path(dir), overwrite)


CONTACT_DTYPE = _np.dtype([("i", "i8"), ("j", "i8"), ("overlap", "f8"),
                           ("normal_force", "f8", (3,)), ("tangential_force", "f8", (3,)),
                           ("vdw_force", "f8", (3,)), ("touching", "?")])


def analyze(positions, radii, box, floor=True, case=None):
    """Measures any packing (positions (n, 3) m, radii (n,) m, box (lx, ly)
    m periodic, a floor at z = 0): what `finepack analyze` reports, as a
    dict. `case` gives the analysis settings (the default case's if None)."""
    return _analyze(positions, radii, list(box), floor, case)
