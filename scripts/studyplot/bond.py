"""Porosity and coordination number of every case against the granular Bond
number, all families on one plot: do they fall on one curve?

The Bond number of a case is the van der Waals force between two of its
spheres of the mean diameter d at contact (separation h_min, the force law
of eq. 10 near contact: A R* / (6 h_min^2) with R* = d / 4) over the weight
of one (rho g pi d^3 / 6). Bo = A / (4 pi rho g h_min^2 d^2): the same value
`finepack info` gives for a pair of equal spheres. The mean diameter is the
number mean of the size distribution (bimodal: n1 d1 + n2 d2 over n1 + n2;
Gaussian: its mean; monosized: d)."""

import math

import matplotlib.pyplot as plt

from . import study
from .figure_io import save

_MARKERS = {"monosized": "o", "bimodal": "s", "gaussian": "^"}


def mean_diameter(case):
    c = case.config
    if case.distribution == "monosized":
        return c["particles.diameter"]
    if case.distribution == "bimodal":
        n1, n2 = c["particles.ratio"]
        return (n1 * c["particles.d1"] + n2 * c["particles.d2"]) / (n1 + n2)
    if case.distribution == "gaussian":
        return c["particles.mean"]
    return float("nan")


def bond_number(case):
    """vdW at contact over weight for two spheres of the mean diameter
    (infinite without gravity, NaN without vdW)."""
    c = case.config
    if not c.get("forces.vdw", True):
        return float("nan")
    g = c.get("domain.gravity", 9.81) if c.get("forces.gravity", True) else 0.0
    d = mean_diameter(case)
    h = c["material.min_separation"]
    if g <= 0.0:
        return math.inf
    return c["material.hamaker"] / (4.0 * math.pi * c["material.density"] * g * h * h * d * d)


def _series(points):
    """The points split into series: one per source folder (when there are
    several) and family, the monosized family also per diameter when a
    diameter has several Bond numbers (a sweep of the Hamaker constant),
    so that sizes at equal Bo can be told apart."""
    bond_numbers = {}
    for bo, c in points:
        if c.distribution == "monosized":
            bond_numbers.setdefault((c.source, c.config["particles.diameter"]), set()).add(round(bo, 6))
    sources = {c.source for _, c in points}
    series = {}
    for bo, c in points:
        family = c.distribution if c.distribution in _MARKERS else "other"
        label = family
        if family == "monosized" and len(bond_numbers[(c.source, c.config["particles.diameter"])]) > 1:
            label = f"monosized {c.config['particles.diameter'] * 1e6:g} \u00b5m"
        if len(sources) > 1:
            label = f"{c.source}: {label}"
        series.setdefault((family, label), []).append((bo, c))
    return series


def plot_bond(cases, out_dir, formats, written):
    points = [(bond_number(c), c) for c in cases]
    points = [(bo, c) for bo, c in points if math.isfinite(bo)]
    if len(points) < 2:
        return
    fig, (ax_e, ax_z) = plt.subplots(1, 2, figsize=(10, 4))
    for k, ((family, label), members) in enumerate(_series(points).items()):
        # A case's seeds: one point, mean +- standard error.
        groups = {}
        for bo, c in members:
            groups.setdefault((c.source, c.group), []).append((bo, c))
        bo = [g[0][0] for g in groups.values()]
        for ax, key in ((ax_e, "porosity"), (ax_z, "coordination_number")):
            stats = [study.mean_and_error([c.summary.get(key, float("nan")) for _, c in g])
                     for g in groups.values()]
            ax.errorbar(bo, [m for m, _ in stats], yerr=[e for _, e in stats],
                        fmt=_MARKERS.get(family, "x"), color=f"C{k % 10}", capsize=3, ls="none",
                        label=label)
    for ax, label in ((ax_e, "porosity (box)"), (ax_z, "coordination number")):
        ax.set_xscale("log")
        ax.set_xlabel("Bond number Bo (vdW at contact / weight, mean d)")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)
    fig.suptitle("Every case against the Bond number: one curve would mean cohesion over "
                 "weight sets the packing\n(mean +- standard error over the seeds)", fontsize=10)
    fig.tight_layout()
    save(fig, out_dir, "fig13_bond_number", formats, written)
