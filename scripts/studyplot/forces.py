"""Figs. 10-12 of the paper: probability densities of the contact force and
of the van der Waals force over each particle's weight (z_c, z_v). The
paper does not say whether these are per contact or per particle, so each
family gets both: *_contact (each pair counted from both sides) and
*_particle (the resultant on each particle). One curve per case: the mean
over its seeds, with a band of +- its standard error."""

import matplotlib.pyplot as plt
import numpy as np

from . import study
from .figure_io import save

_STEMS = {"monosized": "fig10_forces_monosized", "bimodal": "fig11_forces_bimodal",
          "gaussian": "fig12_forces_gaussian"}
_SERIES = [("z_c", "z_c = |F_contact| / m g", True), ("z_v", "z_v = |F_vdW| / m g", False)]


def _curve(series, basis):
    def curve(case):
        forces = case.csv("forces.csv")
        if forces is None:
            return None
        rows = forces[(forces["series"] == series) & (forces["basis"] == basis)]
        return rows["z"], rows["density"]
    return curve


def plot_forces(family, cases, out_dir, formats, written):
    x_key, _ = study.X_KEYS[family]
    groups = study.series(cases, x_key)
    for basis in ("contact", "particle"):
        fig, axes = plt.subplots(2, len(groups), figsize=(5 * len(groups), 7), squeeze=False)
        seeds = 1
        for col, (label, members) in enumerate(groups):
            points = study.by_x(members, x_key)
            colors = plt.cm.viridis(np.linspace(0.0, 0.9, len(points)))
            for row, (series, axis_label, log_y) in enumerate(_SERIES):
                ax = axes[row][col]
                for color, (_, group) in zip(colors, points):
                    mean_curve = study.seed_mean_curve(group, _curve(series, basis))
                    if mean_curve is None:
                        continue
                    z, density, error, n = mean_curve
                    seeds = max(seeds, n)
                    keep = density > 0 if log_y else np.ones_like(density, dtype=bool)
                    ax.plot(z[keep], density[keep], "-", color=color, lw=1.2, label=group[0].group)
                    low = np.maximum(density - error, density * 1e-3) if log_y else density - error
                    ax.fill_between(z[keep], low[keep], (density + error)[keep], color=color,
                                    alpha=0.3, lw=0)
                if log_y:
                    ax.set_yscale("log")  # the paper: an exponential tail
                ax.set_xlabel(axis_label)
                ax.set_ylabel("probability density")
                ax.set_title(label, fontsize=10)
                ax.grid(alpha=0.3)
                ax.legend(fontsize=7)
        fig.suptitle(f"Force distributions ({family}), per {basis}\n"
                     f"{study.seeds_phrase(seeds).lstrip('; ')}", fontsize=10)
        fig.tight_layout()
        save(fig, out_dir, f"{_STEMS[family]}_{basis}", formats, written)
