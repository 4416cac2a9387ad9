"""Reading a study folder: the cases in study order, their summaries and CSVs,
and how they group into the paper's families and series."""

import json
import os

import numpy as np

# Keys that describe how a case was computed rather than what was simulated;
# they never split cases into series. The insertion seed is one: a case's
# seeds are repeats of one experiment.
_NUMERICAL_PREFIXES = ("name", "output.", "run.", "neighbor.", "insertion.seed")

# Keys whose values are lengths in m, shown in micrometres.
_SIZE_KEYS = {"particles.diameter", "particles.d1", "particles.d2", "particles.mean",
              "particles.deviation", "particles.d_min", "particles.d_max", "particles.median"}


class Case:
    def __init__(self, name, folder, summary, group=None):
        self.name = name
        self.group = group or name  # the case it repeats with another seed
        self.folder = folder
        self.source = os.path.basename(os.path.dirname(os.path.normpath(folder)))  # the study folder
        self.summary = summary
        self.config = summary.get("config", {})

    @property
    def distribution(self):
        return self.config.get("particles.distribution", "?")

    def csv(self, file_name):
        """A result CSV as a numpy structured array (None when absent or empty)."""
        path = os.path.join(self.folder, file_name)
        if not os.path.exists(path):
            return None
        data = np.genfromtxt(path, delimiter=",", names=True, dtype=None, encoding="utf-8",
                             comments="#")
        return data if data.size else None


def load_study(study_dir):
    """The finished cases of a study folder, in the order of study.json
    (written by `finepack study`), else every sub-folder with a summary."""
    manifest = os.path.join(study_dir, "study.json")
    groups = {}
    if os.path.exists(manifest):
        with open(manifest, encoding="utf-8") as f:
            listed = json.load(f)["cases"]
        names = [c["name"] for c in listed]
        groups = {c["name"]: c.get("group") for c in listed}
    else:
        names = sorted(d for d in os.listdir(study_dir)
                       if os.path.exists(os.path.join(study_dir, d, "summary.json")))
    cases, missing = [], []
    for name in names:
        summary = os.path.join(study_dir, name, "summary.json")
        if not os.path.exists(summary):
            missing.append(name)
            continue
        with open(summary, encoding="utf-8") as f:
            cases.append(Case(name, os.path.join(study_dir, name), json.load(f), groups.get(name)))
    return cases, missing


def _hashable(value):
    return tuple(value) if isinstance(value, list) else value


def varying_keys(cases):
    """Physical config keys whose values differ between the cases."""
    keys = set()
    for case in cases:
        keys.update(k for k in case.config if not k.startswith(_NUMERICAL_PREFIXES))
    return sorted(k for k in keys
                  if len({_hashable(c.config.get(k)) for c in cases}) > 1)


def format_value(key, value):
    short = key.split(".")[-1]
    if key in _SIZE_KEYS and isinstance(value, (int, float)):
        return f"{short} {value * 1e6:g} \u00b5m"
    if isinstance(value, list):
        return f"{short} " + ":".join(f"{v:g}" for v in value)
    if isinstance(value, float):
        return f"{short} {value:g}"
    return f"{short} {value}"


# Size keys that _describe() already puts into a series label.
_DESCRIBED = {"bimodal": {"particles.d1", "particles.d2"},
              "gaussian": {"particles.mean", "particles.d_min", "particles.d_max"}}


def _describe(case):
    """The sizes that name a bimodal or Gaussian series: "50:100 um"."""
    c = case.config

    def um(key):
        return f"{c[key] * 1e6:g}"

    if case.distribution == "bimodal":
        return f"{um('particles.d1')}:{um('particles.d2')} \u00b5m"
    if case.distribution == "gaussian":
        return f"mean {um('particles.mean')} \u00b5m in [{um('particles.d_min')}, {um('particles.d_max')}]"
    return ""


def series(cases, x_key):
    """Cases split into series: one per combination of the varying keys other
    than x_key (for the paper: one monosized series, one bimodal series per
    d2, one Gaussian series per mean). Returns [(label, [cases sorted by x])]."""
    others = [k for k in varying_keys(cases) if k != x_key]
    groups = {}
    for case in cases:
        key = tuple(_hashable(case.config.get(k)) for k in others)
        groups.setdefault(key, []).append(case)
    out = []
    for key, members in groups.items():
        described = _DESCRIBED.get(members[0].distribution, set())
        parts = [_describe(members[0])] + [format_value(k, v) for k, v in zip(others, key)
                                          if k not in described]
        label = ", ".join(p for p in parts if p) or "all cases"
        members.sort(key=lambda c: x_value(c, x_key))
        out.append((label, members))
    return out


def by_x(members, x_key):
    """A series' cases grouped by x (a case's seeds share its x):
    [(x, [cases])] in increasing x."""
    groups = {}
    for case in members:
        groups.setdefault(x_value(case, x_key), []).append(case)
    return sorted(groups.items(), key=lambda item: item[0])


def seed_mean_curve(seeds, curve):
    """The mean curve over a case's seeds and its standard error, pointwise.
    curve(case) gives (x, y) or None. The seeds' curves are read on the first
    one's x (linear interpolation, 0 outside a curve's range), since a bin's
    position can move with the seed (the Gaussian RDF's unit, the smallest
    radius present). Returns (x, mean, error, n) or None."""
    curves = [c for c in (curve(case) for case in seeds) if c is not None]
    if not curves:
        return None
    x = np.asarray(curves[0][0], dtype=float)
    ys = np.array([np.interp(x, np.asarray(cx, dtype=float), np.asarray(cy, dtype=float),
                             left=0.0, right=0.0) for cx, cy in curves])
    error = (ys.std(axis=0, ddof=1) / np.sqrt(len(ys)) if len(ys) > 1 else np.zeros_like(x))
    return x, ys.mean(axis=0), error, len(ys)


def seeds_phrase(n):
    """A figure title's note on how many seeds its curves average."""
    return f"; mean over {n} seeds, band +- standard error" if n > 1 else ""


def mean_and_error(values):
    """Mean and standard error (sample standard deviation over sqrt(n)) of
    the values that are not NaN; the error is 0 below two values."""
    v = np.array([x for x in values if x == x], dtype=float)
    if v.size == 0:
        return float("nan"), 0.0
    error = v.std(ddof=1) / np.sqrt(v.size) if v.size > 1 else 0.0
    return float(v.mean()), float(error)


def x_value(case, x_key):
    """The x coordinate of a case in the trend figures."""
    value = case.config.get(x_key)
    if x_key == "particles.ratio":  # number fraction of the small spheres
        return value[0] / (value[0] + value[1])
    if x_key in _SIZE_KEYS:
        return value * 1e6
    return value


def families(cases):
    """{'monosized': [...], 'bimodal': [...], 'gaussian': [...]} (others dropped)."""
    out = {}
    for case in cases:
        out.setdefault(case.distribution, []).append(case)
    return out


# The x axis of each family's trend figure (docs/PHYSICS.md section 9).
X_KEYS = {
    "monosized": ("particles.diameter", "diameter d (\u00b5m)"),
    "bimodal": ("particles.ratio", "number fraction of small spheres n1 / (n1 + n2)"),
    "gaussian": ("particles.deviation", "standard deviation S (\u00b5m)"),
}
