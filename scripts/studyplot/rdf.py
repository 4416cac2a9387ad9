"""Figs. 7-9 of the paper: radial distribution functions, one panel per
series (the paper: per size ratio or mean), one curve per case: the mean
over the case's seeds, with a band of +- its standard error."""

import matplotlib.pyplot as plt
import numpy as np

from . import study
from .figure_io import save

_STEMS = {"monosized": "fig07_rdf_monosized", "bimodal": "fig08_rdf_bimodal",
          "gaussian": "fig09_rdf_gaussian"}
# A fixed unit in each family: d for monosized beds, the small radius (the
# paper's unit, the same in every bimodal case), and micrometres for the
# Gaussian beds, whose smallest radius present (the paper's unit there) is
# set by one sphere and moves with the seed and the deviation.
_UNITS = {"monosized": "r / d", "bimodal": "r / small radius", "gaussian": "r (\u00b5m)"}
# Where the paper discusses peaks (docs/PHYSICS.md section 9), in those units.
_MARKS = {"monosized": [np.sqrt(3.0), 2.0], "bimodal": [2.0, 3.0, 4.0], "gaussian": []}


def _curve(family):
    def curve(case):
        rdf = case.csv("rdf.csv")
        if rdf is None:
            return None
        r = rdf["r_m"] * 1e6 if family == "gaussian" else rdf["r_over_unit"]
        return r, rdf["g"]
    return curve


def plot_rdf(family, cases, out_dir, formats, written):
    x_key, _ = study.X_KEYS[family]
    groups = study.series(cases, x_key)
    fig, axes = plt.subplots(1, len(groups), figsize=(5 * len(groups), 4), squeeze=False)
    seeds = 1
    for ax, (label, members) in zip(axes[0], groups):
        points = study.by_x(members, x_key)
        colors = plt.cm.viridis(np.linspace(0.0, 0.9, len(points)))
        beyond_contact = 0.0
        for color, (_, group) in zip(colors, points):
            mean_curve = study.seed_mean_curve(group, _curve(family))
            if mean_curve is None:
                continue
            r, g, error, n = mean_curve
            seeds = max(seeds, n)
            text = group[0].group
            if family == "monosized":
                # The contact peak at r = d dwarfs the structure the paper
                # discusses: clip it and give its height in the legend.
                text += f" (contact peak {g[(r > 0.9) & (r < 1.1)].max(initial=0.0):.3g})"
                beyond_contact = max(beyond_contact, g[r > 1.15].max(initial=0.0))
            ax.plot(r, g, color=color, lw=1.2, label=text)
            ax.fill_between(r, g - error, g + error, color=color, alpha=0.3, lw=0)
        for m in _MARKS[family]:
            ax.axvline(m, color="0.6", ls=":", lw=1)
        if beyond_contact > 0.0:
            ax.set_ylim(0.0, 1.3 * beyond_contact)
        ax.set_xlabel(_UNITS[family])
        ax.set_ylabel("g(r)")
        ax.set_title(label, fontsize=10)
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
    fig.suptitle(f"Radial distribution functions ({family})\ndotted: the peaks the paper "
                 f"discusses{study.seeds_phrase(seeds)}", fontsize=10)
    fig.tight_layout()
    save(fig, out_dir, _STEMS[family], formats, written)
