# Type stubs of the finepack package, written by scripts/make_stubs.py from
# the built module: run it again after changing the binding or the package
# (tests/python/test_stubs.py checks that this file is current).
import os
from typing import Any, Callable, Dict, List, Optional, Tuple, Union

import numpy as np

__version__: str
build_info: Dict[str, str]
CONTACT_DTYPE: np.dtype

class ConfigError(ValueError): ...
class NumericalFailure(RuntimeError): ...
class CheckpointError(ValueError): ...

class Case:
    """A case: the settings of one run (docs/CONFIG.md lists the keys)."""
    @staticmethod
    def default(set=None) -> Any:
        """The paper's default case (monosized 50 um), with `set` on top."""
    @staticmethod
    def from_dict(values) -> Any:
        """A case from a dict, nested ({"run": {"end_time": 0.05}}) or dotted ({"run.end_time": 0.05}); keys it does not name keep their defaults."""
    def info(self) -> Any:
        """What `finepack info` prints, as a dict (SI units)."""
    @property
    def name(self) -> str:
        """The case's name (its `name` key), as summaries and plots show it."""
    @property
    def source(self) -> str:
        """The file the case was read from ("<default case>" for the built-in one)."""
    def to_dict(self) -> Any:
        """Every key of the resolved case, dotted, with its value."""
    def with_values(self, values) -> Any:
        """The same case with more keys set (a new Case; this one is unchanged)."""

class Simulation:
    """A run of a case: Simulation(case, threads=0, out=None, overwrite=False, progress=False, particles=None, box=None)."""
    def __init__(self, case, threads=0, out=None, overwrite=False, progress=False, particles=None, box=None) -> Any: ...
    def __len__(self) -> int:
        """The number of spheres."""
    def add_particles(self, particles) -> Any:
        """Adds spheres to the running simulation: a dict of positions (n, 3) m, radii (n,) m and optional velocities (n, 3) m/s, angular_velocities (n, 3) rad/s, ids (n,) (default: after the largest id) and materials (n,) names (a case of several; default: the first). Each must lie inside the box and above the floor, overlap no sphere beyond the case's insertion.overlap_tolerance, and have a radius within the case's sizes (the time step and cut-off were set for them); a row that does not is refused, named, and nothing is added. Time, step and every contact's history carry on; the new spheres have none. Views taken before (sim.positions, ...) must be taken again: the arrays are made anew. Returns their ids."""
    @property
    def angular_velocities(self) -> np.ndarray:
        """Angular velocities, (n, 3) rad/s, a read-only view in the rows' order."""
    @property
    def box(self) -> tuple:
        """The periodic box (lx, ly) (m)."""
    def checkpoint(self, path: os.PathLike) -> None:
        """Writes a checkpoint of the current state into the folder `path`."""
    def contacts(self) -> Any:
        """The interacting pairs (and sphere-wall pairs: j = -1 the floor, -2, -3 ... the [[walls]] in order) as a numpy structured array: i, j (ids), overlap (m, negative: a gap), normal_force, tangential_force, vdw_force (N, on i), touching."""
    def coordination(self) -> np.ndarray:
        """Each sphere's coordination number, (n,) in the rows' order, by the paper's rule: the spheres whose centres lie within 1.01 (d_i + d_j) / 2 (measure()'s coordination_number is their mean). It counts near neighbours by distance, so it is not contacts()'s count of touching pairs: a gap below 1 % of the mean diameter counts, a JKR contact held in tension beyond it does not."""
    def drive_wall(self, name, velocity) -> Any:
        """Wall `name` (a [[walls]] entry) moves at `velocity` ((3,) m/s) besides its case's motions, from where it is now until the next drive_wall: in a callback, a servo or any motion of your own. Checkpoints keep it. sim.walls shows where each wall is."""
    @property
    def dt(self) -> float:
        """The time step (s)."""
    def energy(self) -> Dict[str, Any]:
        """The energies of the current state: kinetic_translational, kinetic_rotational (J), potential_gravity (J, sum of m g z) and max_speed (m/s)."""
    @property
    def external_forces(self) -> Any:
        """The external forces set by set_external_force, (n, 3) N in the rows' order (a copy), or None."""
    @property
    def external_torques(self) -> Any:
        """The external torques set by set_external_force, (n, 3) N m in the rows' order (a copy), or None."""
    def fabric(self) -> np.ndarray:
        """The fabric tensor of the touching sphere pairs, a (3, 3) array: the mean of n n over them, n the unit branch vector (trace 1; 1/3 on the diagonal when isotropic). Wall contacts are not in it."""
    @property
    def forces(self) -> np.ndarray:
        """Total force on each sphere at the last evaluation, (n, 3) N, a read-only view in the rows' order."""
    @property
    def ids(self) -> np.ndarray:
        """Each row's sphere id, (n,) int64: the rows re-order at neighbour rebuilds, the ids stay with their spheres."""
    def measure(self) -> Any:
        """What summary.json reports of the current state (porosity, coordination, ...), as a dict; docs/OUTPUTS.md gives each key's unit."""
    @property
    def positions(self) -> np.ndarray:
        """Sphere centres, (n, 3) m, a read-only view in the rows' order (x, y wrapped into the box); see ids."""
    @property
    def radii(self) -> np.ndarray:
        """Radii, (n,) m, a read-only view in the rows' order."""
    def rdf(self, r_max: Optional[float] = None, bin: Optional[float] = None) -> Dict[str, Any]:
        """The radial distribution function g(r) of the current state, with the slab correction of rdf.csv (docs/PHYSICS.md section 8): a dict of r (m, the bins' centres), g, and length_unit (m: the diameter of a monosized bed, the smallest radius otherwise). r_max, bin: m (default: the case's output.rdf_max and rdf_bin, in length units)."""
    @property
    def rebuilds(self) -> int:
        """Neighbour-list rebuilds so far (int); the rows re-order at each."""
    def remove(self, ids) -> Any:
        """Removes the spheres `ids` from the running simulation; every other pair keeps its contact history. (Not outflow: outflow.csv lists the outlet's.) Views taken before must be taken again."""
    @classmethod
    def resume(cls, path, threads=0, out=None, progress=False) -> Any:
        """The run saved in the checkpoint folder `path`, ready to continue."""
    def run(self, until=None, steps=None, settle=False, callback=None, every=1) -> Any:
        """Steps to time `until` (s), by `steps` steps, or with settle=True to rest or the case's end_time (as `finepack run`). callback(sim) is called after every `every` steps. Returns the simulation."""
    def set(self, values) -> Any:
        """Changes keys of the running case, keeping time, step and every contact's history: set({"forces.gravity": False, "material.friction": 0.5}) (nested dicts or dotted keys, as Case.with_values). Each key is checked as in a case file (ConfigError); a key that cannot change mid-run (sizes, insertion, box, walls, time step, outputs, density, the normal law) is refused with the reason, the run left as it was. The forces of the current state are evaluated again under the new settings; a checkpoint keeps them, so a resumed run continues alike. An [[events]] entry of the case file makes the same edit at a time."""
    def set_angular_velocities(self, angular_velocities: np.ndarray) -> None:
        """Replaces every sphere's angular velocity: an (n, 3) array in rad/s, in the rows' order."""
    def set_external_force(self, forces, torques=None) -> Any:
        """A force (N) and torque (N m) on each sphere at every step from now on, besides the contacts and gravity: (n, 3) arrays in the rows' order (as sim.positions; the engine keeps each with its sphere when the rows re-order). torques=None: none. forces=None takes every external load off. The forces of the current state are evaluated again with them; checkpoints keep them. sim.external_forces and sim.external_torques read them back (copies; None when off)."""
    def set_positions(self, ids, positions) -> Any:
        """Moves the spheres `ids` to `positions` ((n, 3) m, wrapped into the box); the neighbour list is rebuilt, pairs still in range keeping their histories, and the forces evaluated again."""
    def set_radii(self, ids, radii) -> Any:
        """Gives the spheres `ids` new radii ((n,) m, within the case's sizes), their masses and moments of inertia from their densities."""
    def set_velocities(self, velocities: np.ndarray) -> None:
        """Replaces every sphere's velocity: an (n, 3) array in m/s, in the rows' order."""
    @property
    def settled(self) -> bool:
        """Whether the last run() ended at rest (the case's rest criterion)."""
    def state(self, order="rows", unwrapped=False) -> Any:
        """The state as a dict of copies: ids (n,), positions (n, 3) m, velocities (n, 3) m/s, angular_velocities (n, 3) rad/s, radii (n,) m, forces (n, 3) N, and images (n, 2): how many times each sphere has crossed the periodic faces along x and y since the start (+1 toward +x). order="rows": the rows' order (which changes at neighbour rebuilds); order="id": sorted by id, the same from call to call. unwrapped=True: positions + images x (lx, ly), continuous in time (a mean square displacement needs them). A run continued from a checkpoint written under mpirun counts from where it continued."""
    @property
    def steps(self) -> int:
        """Steps taken since the start (int)."""
    def stress(self, volume: Optional[float] = None) -> np.ndarray:
        """The bed's stress tensor from its interactions (Love-Weber), a (3, 3) array in Pa, compression positive: sigma_ab = -(1/V) sum over spheres and their interactions (contacts, friction, Hamaker; walls at their nearest point) of (x_c - x_p)_a f_b. volume: V in m^3 (default: the paper's box, lx ly times the top of the highest sphere). At rest on the floor sigma_zz V = sum of m g z."""
    @property
    def time(self) -> float:
        """Simulated time, steps x dt (s)."""
    @property
    def velocities(self) -> np.ndarray:
        """Velocities, (n, 3) m/s, a read-only view in the rows' order."""
    def wall_loads(self) -> List[Any]:
        """Per wall (the floor first, where there is one), a dict: name, force (N, the spheres' on it), torque (N m, about point), point (m, where the wall is now)."""
    @property
    def wall_time(self) -> float:
        """Wall-clock time spent stepping, earlier runs of a resumed one included (s)."""
    @property
    def walls(self) -> List[Any]:
        """The [[walls]] (the floor not among them) as they are now, a list of dicts: name, type, point (m, its reference point now), velocity (m/s, its translation now, every motion included) and driven_velocity (m/s, what drive_wall set)."""
    def write(self, dir=None, overwrite=False) -> Any:
        """Writes the CLI's final files (particles.csv, summary.json, the analysis files, a snapshot) into `dir` (None: the out= folder); returns the summary. A folder other than out= that holds a run is refused unless overwrite=True."""

def load_case(path, set=None) -> Any:
    """Reads a case file (TOML), with `set` = {"dotted.key": value} on top."""
def analyze(positions, radii, box, floor=True, case=None) -> Any:
    """Measures any packing (positions (n, 3) m, radii (n,) m, box (lx, ly) m periodic, a floor at z = 0): what `finepack analyze` reports, as a dict. `case` gives the analysis settings (the default case's if None)."""
