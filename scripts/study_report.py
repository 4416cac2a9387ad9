#!/usr/bin/python3
"""Judges a paper study against the trends of docs/PHYSICS.md section 9 and
writes the verdicts, with the statistic and the numbers behind each, as
markdown.

Usage: study_report.py STUDY_DIR [OUT.md]

Reads STUDY_DIR/study.csv (finepack study: a row per run, with its case
group and seed) and each run's rdf.csv and forces.csv. A study over several
seeds (`finepack study paper --seeds 5`) gives every case several runs, and
each verdict comes from a statistic across them:

* an ordering (a measure rising or falling with the family's size
  parameter x): the slope of the case means against x, the seeds as
  blocks (the k-th run of every case shares its insertion seed, so what a
  seed does to every case alike drops out), tested by Student's t with
  (cases - 1)(seeds - 1) degrees of freedom: "holds" when the one-sided
  test in the paper's direction rejects "no trend" at 5 %, "opposite"
  when the one-sided test in the other direction does, "unresolved"
  otherwise (the change is within the seed spread). A resolved ordering
  whose case means are far from monotone (Spearman's |rho| < 0.7) is
  "weak". The numbers also give the change between the ends with its
  standard error. tests/python/test_study_statistics.py measures the
  false-positive rate on studies without a trend.
* a peak of g(r): the mean excess of g over a quadratic baseline fitted
  to the bins on its flanks (the cusp's own bins left out), per run; it
  "is there" when a one-sided t test at 5 % puts the mean excess above 0,
  "not there" when one puts it below PEAK_MIN (0.01), else "unresolved".
  The windows are whole bins, chosen by index. A peak's position is the
  vertex of the parabola through the highest bin and its neighbours.
* "neither changes much" (bimodal 1:1.2): the paper gives no scale, so the
  range of the case means must stay below half of what the monosized
  family changes from 50 to 100 um (EQUIVALENCE_BOUND: 0.019 in porosity,
  0.28 in Z). "holds" when every pair of cases is shown closer than that
  by two one-sided t tests at 5 % (TOST); "does not hold" when a pair is
  shown farther apart (Bonferroni over the pairs); else "unresolved". A
  resolved but smaller trend is said so.

No verdict draws random numbers, so none depends on which others ran.

After the verdicts, a table of the bimodal beds' neighbours by kind (a
small sphere's small and large neighbours, a large sphere's), from each
run's summary.json.

The bimodal trends are judged for the paper's beds (cases bi50-...) and,
under their own name, for the control at equal bed depth (eq50-...,
examples/study_equal_depth.toml).

With one seed per case there is no error: the verdict then follows rho
alone (beyond +-0.7) and says "one seed".
"""
import csv
import json
import math
import os
import sys

import numpy as np
import scipy.stats


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def spearman(xs, ys):
    def ranks(v):
        order = sorted(range(len(v)), key=lambda i: v[i])
        r = [0.0] * len(v)
        k = 0
        while k < len(order):  # ties share their mean rank
            j = k
            while j + 1 < len(order) and v[order[j + 1]] == v[order[k]]:
                j += 1
            for m in range(k, j + 1):
                r[order[m]] = 0.5 * (k + j)
            k = j + 1
        return r
    rx, ry = ranks(xs), ranks(ys)
    n = len(xs)
    mx, my = sum(rx) / n, sum(ry) / n
    cov = sum((a - mx) * (b - my) for a, b in zip(rx, ry))
    vx = math.sqrt(sum((a - mx) ** 2 for a in rx))
    vy = math.sqrt(sum((b - my) ** 2 for b in ry))
    return cov / (vx * vy) if vx > 0 and vy > 0 else 0.0


def mean(v):
    return sum(v) / len(v) if v else float("nan")


def stderr(v):
    if len(v) < 2:
        return float("nan")
    m = mean(v)
    return math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1) / len(v))


def fmt(v, d=3):
    return "n/a" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.{d}f}"


def fmt_me(v, d=3):
    """mean +- standard error of a list of runs' values."""
    e = stderr(v)
    return fmt(mean(v), d) + ("" if math.isnan(e) else f" +- {fmt(e, d)}")


class Study:
    """The runs of a study folder grouped by case (a case's seeds)."""

    def __init__(self, folder):
        self.folder = folder
        self.runs = {}  # group -> [row of study.csv]
        for row in read_csv(os.path.join(folder, "study.csv")):
            self.runs.setdefault(row.get("group") or row["case"], []).append(row)
        self.seeds = max((len(v) for v in self.runs.values()), default=0)

    def has(self, *groups):
        return all(g in self.runs for g in groups)

    def values(self, group, key):
        """The runs' values of a study.csv column (absent or empty left out)."""
        return [float(r[key]) for r in self.runs.get(group, []) if r.get(key) not in (None, "", "null")]

    def per_run(self, group, f):
        """f(run folder) for each run of the case (NaN results left out)."""
        out = [f(os.path.join(self.folder, r["case"])) for r in self.runs.get(group, [])]
        return [v for v in out if not math.isnan(v)]


ALPHA = 0.05  # the level of each one-sided test (the paper's direction and the other, apart)

# "Neither changes much" (bimodal 1:1.2): the paper gives no scale, so
# "much" is half of what the monosized family changes from 50 to 100 um
# (0.038 in porosity, 0.56 in Z, five seeds): constants, not taken from
# the 1:1.2 beds' data.
EQUIVALENCE_BOUND = {"porosity": 0.019, "porosity_bulk": 0.019, "coordination_number": 0.28}


def block_fit(y):
    """Case means and the error variance of one run from runs paired by
    seed: y[..., k, j] is case k's value at seed j. Cases by seeds as a
    two-way layout: a seed's offset, shared by every case, drops out, and
    the error is the case-by-seed residual, with (K - 1)(J - 1) degrees of
    freedom. Leading axes are independent studies (the null-study test's
    trials). Returns (means[..., K], s2[...], df)."""
    y = np.asarray(y, dtype=float)
    K, J = y.shape[-2:]
    means = y.mean(axis=-1)
    resid = (y - means[..., :, None] - y.mean(axis=-2)[..., None, :]
             + y.mean(axis=(-2, -1))[..., None, None])
    df = (K - 1) * (J - 1)
    return means, (resid ** 2).sum(axis=(-2, -1)) / df, df


def pooled_fit(samples):
    """Case means and the error variance of one run from runs that are not
    paired (a case lost a run): the within-case variance, N - K degrees of
    freedom. A seed's offset then counts as noise and widens the error:
    the test is conservative. Returns (means[K], s2, df, runs per case[K])."""
    counts = np.array([len(s) for s in samples], dtype=float)
    means = np.array([mean(s) for s in samples])
    df = int(counts.sum()) - len(samples)
    ss = sum(sum((v - m) ** 2 for v in s) for s, m in zip(samples, means))
    return means, (ss / df if df > 0 else float("nan")), df, counts


def slope_t(xs, means, s2, df, counts, sign):
    """The slope of the case means against x and its one-sided t tests: in
    `sign`'s direction (+1 rising) and in the other. Under no trend t has
    Student's law with df degrees of freedom whatever the seeds' offsets
    (block_fit), and a curved but monotone trend leaves s2 as it is (the
    case means are fitted whole). Works over leading axes of means and s2.
    Returns a dict: change (the slope times the x range) and its error, t,
    df, p_side and p_other (the two one-sided p values)."""
    x = np.asarray(xs, dtype=float)
    w = (x - x.mean()) / ((x - x.mean()) ** 2).sum()  # slope = sum w_k mean_k
    means = np.asarray(means, dtype=float)
    centred = means - means.mean(axis=-1, keepdims=True)  # equal cases give a slope of exactly 0
    slope = (centred * w).sum(axis=-1)
    se = np.sqrt(np.asarray(s2) * (w ** 2 / counts).sum())
    # Below rounding (runs that agree to the last bits) there is no spread:
    # a change is then certain, and no change is no trend.
    tiny = 1e-12 * (np.abs(means).max(axis=-1) + 1e-300) * np.sqrt((w ** 2).sum())
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(se > tiny, slope / np.where(se > tiny, se, 1.0),
                     np.where(np.abs(slope) > tiny, np.sign(slope) * np.inf, np.nan))
    span = x.max() - x.min()
    return {"change": slope * span, "error": se * span, "t": t, "df": df,
            "p_side": scipy.stats.t.sf(sign * t, df), "p_other": scipy.stats.t.cdf(sign * t, df)}


def trend_test(xs, y, sign):
    """slope_t of runs paired by seed, y[..., k, j] (block_fit)."""
    means, s2, df = block_fit(y)
    return slope_t(xs, means, s2, df, np.full(len(xs), np.shape(y)[-1], dtype=float), sign)


def verdict_of(p_side, p_other):
    """"holds" when the one-sided test in the paper's direction rejects no
    trend at ALPHA, "opposite" when the test in the other direction does,
    else "unresolved" (a NaN p value too)."""
    p_side, p_other = np.asarray(p_side), np.asarray(p_other)
    return np.where(p_side < ALPHA, "holds", np.where(p_other < ALPHA, "opposite", "unresolved"))


def range_equivalence(means, s2, df, counts, bound):
    """"Every case within `bound` of every other": each pair's difference
    by two one-sided t tests at ALPHA (TOST); the claim needs every pair,
    so no correction for their number (an intersection-union test). The
    opposite claim, some pair farther apart than `bound`, needs only one
    and takes a Bonferroni correction over the pairs. Works over leading
    axes of means and s2. Returns ("holds" | "does not hold" |
    "unresolved", the largest |difference| + t x error)."""
    means = np.asarray(means, dtype=float)
    K = means.shape[-1]
    i, j = np.triu_indices(K, 1)
    d = np.abs(means[..., i] - means[..., j])
    se = np.sqrt(np.asarray(s2)[..., None] * (1 / counts[i] + 1 / counts[j]))
    upper = d + scipy.stats.t.ppf(1 - ALPHA, df) * se
    lower = d - scipy.stats.t.ppf(1 - ALPHA / len(i), df) * se
    within = (upper < bound).all(axis=-1)
    beyond = (lower > bound).any(axis=-1)
    return (np.where(within, "holds", np.where(beyond, "does not hold", "unresolved")),
            upper.max(axis=-1))


def ordering(xs, samples, sign):
    """The verdict on "the measure moves with x in the direction `sign`"
    (+1 rising, -1 falling) from samples[k], the runs' values at xs[k]."""
    means = [mean(s) for s in samples]
    if any(math.isnan(m) for m in means):
        return "n/a", "missing values"
    rho = spearman(xs, means)
    n = min(len(s) for s in samples)
    if n < 2:
        verdict = ("holds" if sign * rho > 0.7 else "opposite" if sign * rho < -0.7
                   else "unresolved") + " (one seed)"
        return verdict, f"rho {rho:+.2f}; ends {means[-1] - means[0]:+.4f}"
    # The k-th run of every case shares its insertion seed (the paper's
    # cases all start from the same one): the seeds are blocks, so that
    # what a seed does to every case drops out.
    paired = all(len(s) == n for s in samples)
    if paired:
        test = trend_test(xs, samples, sign)
        ends = [b - a for a, b in zip(samples[0], samples[-1])]
        end_text = f"ends {mean(ends):+.4f} +- {stderr(ends):.4f} (paired by seed)"
    else:
        test = slope_t(xs, *pooled_fit(samples), sign)
        end_text = (f"ends {means[-1] - means[0]:+.4f} +- "
                    f"{math.sqrt(stderr(samples[0]) ** 2 + stderr(samples[-1]) ** 2):.4f}")
    verdict = str(verdict_of(test["p_side"], test["p_other"]))
    if verdict != "unresolved" and abs(rho) < 0.7:
        verdict = f"weak ({verdict})"
    p = float(test["p_side"])
    p_text = ("p n/a" if math.isnan(p) else "p < 0.001" if p < 0.001 else "p > 0.999" if p > 0.999
              else f"p {p:.3f}")
    return verdict, (f"t {float(test['t']):+.2f} ({test['df']} df), {p_text}; rho {rho:+.2f}; "
                     f"{end_text}")


# A peak lower than this over its baseline is no peak worth the name (1 %
# of g = 1, the RDF far away); a constant, not taken from a study.
PEAK_MIN = 0.01


def peak_state(v):
    """A peak's excesses over the runs: "not there" when a one-sided t test
    at ALPHA puts their mean below PEAK_MIN, "there" when one puts it above
    0, else "unresolved". One run, with no error to judge by: there beyond
    0.05 (5 % of g = 1), else not there."""
    v = [x for x in v if not math.isnan(x)]
    if not v:
        return "n/a"
    if len(v) < 2:
        return "there" if v[0] > 0.05 else "not there"
    m, e = mean(v), stderr(v)
    reach = scipy.stats.t.ppf(1 - ALPHA, len(v) - 1) * e
    if m + reach < PEAK_MIN:
        return "not there"
    return "there" if m - reach > 0 else "unresolved"


def rdf_of(run):
    rows = read_csv(os.path.join(run, "rdf.csv"))
    return ([float(r["r_over_unit"]) for r in rows], [float(r["g"]) for r in rows],
            [float(r["r_m"]) for r in rows])


# RDF windows, in the RDF's length unit. Each is turned into a whole number
# of bins once (bins_for), so no bin is taken or dropped by a rounding of
# its centre.
CUSP_HALF = 0.04      # a peak's own bins: the one holding it and this far each side
FLANK_REACH = 0.14    # its baseline's bins: beyond the cusp's, out to this far each side
PEAK_HALF = 0.06      # where a contact peak's maximum is looked for
BASELINE_DEGREE = 2   # follows the flanks' curvature: a concave stretch is no peak


def bins_for(r, length):
    """A length as a whole number of bins (at least one)."""
    return max(1, int(round(length / (r[1] - r[0]))))


def bin_holding(r, at):
    """The index of the bin that holds r = `at` (r: the bins' centres, of
    equal width); on an edge, the bin above, where pairs at contact fall."""
    w = r[1] - r[0]
    return int(math.floor((at - (r[0] - 0.5 * w)) / w + 1e-9))


def shoulder_bins(r, at, half=CUSP_HALF, reach=FLANK_REACH):
    """The indices of a peak's own bins (the one holding `at` and
    bins_for(half) each side) and of its flanks' (the next ones out to
    bins_for(reach) each side); None when they leave the RDF."""
    i0, h, reach_bins = bin_holding(r, at), bins_for(r, half), bins_for(r, reach)
    if reach_bins <= h or i0 - reach_bins < 0 or i0 + reach_bins >= len(r):
        return None
    offset = np.arange(-reach_bins, reach_bins + 1)
    return i0 + offset[np.abs(offset) <= h], i0 + offset[np.abs(offset) > h]


def shoulder_excess(r, g, at, half=CUSP_HALF, reach=FLANK_REACH, degree=BASELINE_DEGREE):
    """The mean of g over the bins within `half` of `at` above a polynomial
    of `degree` fitted to the bins beyond them, out to `reach` each side;
    NaN when the window leaves the RDF or the flanks have too few bins."""
    r, g = np.asarray(r, dtype=float), np.asarray(g, dtype=float)
    window = shoulder_bins(r, at, half, reach)
    if window is None:
        return float("nan")
    cusp, flank = window
    flank = flank[np.isfinite(g[flank])]
    cusp = cusp[np.isfinite(g[cusp])]
    if len(flank) < degree + 2 or not len(cusp):
        return float("nan")
    coef = np.polyfit(r[flank] - at, g[flank], degree)
    return float(np.mean(g[cusp] - np.polyval(coef, r[cusp] - at)))


def shoulder_label(at):
    return (f"g({at:.2f}d), +-{CUSP_HALF:.2f}d, over a quadratic fitted from "
            f"{at - FLANK_REACH:.2f}d to {at + FLANK_REACH:.2f}d without it")


def peak_fit(r, g, lo=0, hi=None):
    """(position, height) of the highest bin among r[lo:hi], refined by
    the parabola through it and its two neighbours; the vertex is kept
    within that bin (a maximum on the window's edge moves no farther)."""
    r, g = np.asarray(r, dtype=float), np.asarray(g, dtype=float)
    hi = len(r) if hi is None else hi
    window = g[lo:hi]
    if not np.isfinite(window).any():
        return float("nan"), float("nan")
    i = lo + int(np.nanargmax(window))
    if i == 0 or i == len(r) - 1 or not np.isfinite(g[i - 1:i + 2]).all():
        return float(r[i]), float(g[i])
    a, b, c = g[i - 1], g[i], g[i + 1]
    curve = a - 2 * b + c
    shift = 0.0 if curve >= 0 else min(0.5, max(-0.5, 0.5 * (a - c) / curve))
    return float(r[i] + shift * (r[1] - r[0])), float(b - 0.25 * (a - c) * shift)


def peak_near(r, g, at, half=PEAK_HALF):
    """peak_fit over the bin holding `at` and `half` (whole bins) each side."""
    i0, h = bin_holding(r, at), bins_for(r, half)
    return peak_fit(r, g, max(0, i0 - h), i0 + h + 1)


def density_points(rows, series, basis):
    """forces.csv's (z, density) bins of one series and basis."""
    return [(float(r["z"]), float(r["density"])) for r in rows
            if r["series"] == series and r["basis"] == basis]


def quantile_from_density(rows, series, basis, q):
    pts = density_points(rows, series, basis)
    if len(pts) < 2:
        return float("nan")
    width = pts[1][0] - pts[0][0]
    acc = 0.0
    for z, d in pts:
        acc += d * width
        if acc >= q:
            return z + 0.5 * width
    return pts[-1][0] + 0.5 * width


MEASURES = [("porosity", "box porosity", 3), ("porosity_bulk", "bulk porosity", 3),
            ("porosity_below_surface", "porosity below the surface", 3),
            ("coordination_number", "Z", 2)]


def neighbour_kinds(s):
    """A table of each bimodal case's neighbours by kind: a small sphere's
    small and large neighbours, a large sphere's (summary.json's
    coordination_by_species), mean +- standard error over the seeds."""
    kinds = [("small", "small"), ("small", "large"), ("large", "small"), ("large", "large")]
    rows = []
    for group in s.runs:
        by_kind = [[] for _ in kinds]
        for r in s.runs[group]:
            path = os.path.join(s.folder, r["case"], "summary.json")
            if not os.path.exists(path):
                continue
            with open(path) as f:
                species = json.load(f).get("coordination_by_species")
            if not species:
                continue
            for values, (sphere, neighbour) in zip(by_kind, kinds):
                values.append(species[sphere][f"{neighbour}_neighbours"])
        if by_kind[0]:
            rows.append(f"| {group} | {len(by_kind[0])} | " +
                        " | ".join(fmt_me(v, 2) for v in by_kind) + " |")
    if not rows:
        return []
    return ["", "Neighbours by kind (bimodal beds; mean +- standard error over the seeds):", "",
            "| case | seeds | small's small | small's large | large's small | large's large |",
            "|---|---:|---:|---:|---:|---:|"] + rows


def unchanged(xs, samples, bound):
    """The verdict on "the measure does not change with x by `bound` or
    more" (range_equivalence), and the trend test beside it."""
    means = [mean(v) for v in samples]
    if not all(samples) or any(math.isnan(m) for m in means):
        return "n/a", "missing values"
    span = max(means) - min(means)
    verdict, stat = ordering(xs, samples, +1)
    n = min(len(v) for v in samples)
    if n < 2:
        return ("holds" if span < bound else "does not hold") + " (one seed)", f"range {span:.4f}; {stat}"
    if all(len(v) == n for v in samples):
        m, s2, df = block_fit(samples)
        counts = np.full(len(samples), float(n))
    else:
        m, s2, df, counts = pooled_fit(samples)
    claim, upper = range_equivalence(m, s2, df, counts, bound)
    claim = str(claim)
    if claim == "holds" and not verdict.startswith("unresolved"):
        claim += " (a resolved trend, but small)"
    return claim, f"range {span:.4f}, TOST bound {bound}: largest pair's upper limit {float(upper):.4f}; {stat}"


def main(folder, out_path):
    s = Study(folder)
    lines = [f"Verdicts over {s.seeds} seed(s) per case (mean +- standard error; t: the slope of "
             "the case means against the size parameter over its error, the seeds as blocks; p: "
             "one-sided, in the paper's direction, opposite below 0.05 the other way, i.e. above "
             "0.95; rho: Spearman's, of the case means).", "",
             "| trend (docs/PHYSICS.md section 9) | measure | verdict | statistic | numbers |",
             "|---|---|---|---|---|"]
    tally = {}

    def add(trend, measure, verdict_stat, numbers):
        verdict, stat = verdict_stat
        kind = verdict.split(";")[0].split(" (")[0]
        tally[kind] = tally.get(kind, 0) + 1
        lines.append(f"| {trend} | {measure} | {verdict} | {stat} | {numbers} |")

    def series(groups, key, digits):
        return ", ".join(fmt_me(s.values(g, key), digits) for g in groups)

    def judge(trend, xs, groups, signs):
        """One row per measure the paper names; signs[key]: +1 rises, -1 falls with x."""
        for key, label, digits in MEASURES:
            if key in signs:
                samples = [s.values(g, key) for g in groups]
                add(trend, label, ordering(xs, samples, signs[key]), series(groups, key, digits))

    mono_d = [d for d in range(50, 101, 10) if s.has(f"mono{d}")]
    mono = [f"mono{d}" for d in mono_d]
    if len(mono) >= 3:
        judge("monosized: porosity rises as d falls from 100 to 50 um", mono_d, mono,
              {"porosity": -1, "porosity_bulk": -1, "porosity_below_surface": -1})
        judge("monosized: coordination falls as d falls", mono_d, mono, {"coordination_number": +1})
        # The contact's second shell at r = 2d, and the shoulder at sqrt(3) d.
        one_seed = " (one seed)" if s.seeds < 2 else ""
        two = [s.per_run(c, lambda run: shoulder_excess(*rdf_of(run)[:2], 2.0)) for c in mono]
        states = [peak_state(v) for v in two]
        verdict = ("holds" if all(x == "there" for x in states) else
                   "does not hold" if "not there" in states else "unresolved")
        add("monosized RDF: a peak at r = 2d for every size", shoulder_label(2.0),
            (verdict + one_seed, "; ".join(f"{d}: {x}" for d, x in zip(mono_d, states))),
            ", ".join(f"{d}: {fmt_me(v, 2)}" for d, v in zip(mono_d, two)))
        root3 = [s.per_run(c, lambda run: shoulder_excess(*rdf_of(run)[:2], math.sqrt(3)))
                 for c in mono]
        found = [peak_state(v) for v in root3]
        verdict, stat = ordering(mono_d, root3, +1)
        if found[-1] == "there" and all(x == "not there" for x in found[:-1]):
            verdict = "holds" + one_seed
        elif found[-1] == "not there" or "there" in found[:-1]:
            verdict = f"does not hold; the shoulder grows with d: {verdict}"
        else:
            verdict = "unresolved"
        add("monosized RDF: a peak at r = sqrt(3) d only for 100 um",
            shoulder_label(math.sqrt(3)),
            (verdict, "; ".join(f"{d}: {x}" for d, x in zip(mono_d, found)) + f"; {stat}"),
            ", ".join(f"{d}: {fmt_me(v, 3)}" for d, v in zip(mono_d, root3)))

    fractions = [0.2, 0.4, 0.5, 0.6, 0.8]
    ratios = ["2-8", "4-6", "5-5", "6-4", "8-2"]
    # The paper's beds (bi...), and the control at equal bed depth (eq...,
    # examples/study_equal_depth.toml), judged alike.
    for prefix, family in (("bi", "bimodal"), ("eq", "bimodal at equal depth")):
        for d2, label in (("60", "1:1.2"), ("80", "1:1.6"), ("100", "1:2")):
            names = [f"{prefix}50-{d2}_{r}" for r in ratios]
            if not s.has(*names):
                continue
            if d2 == "60":
                for key, text, digits in MEASURES:
                    if key not in EQUIVALENCE_BOUND:
                        continue
                    add(f"{family} {label}: neither changes much with the ratio", text,
                        unchanged(fractions, [s.values(n, key) for n in names], EQUIVALENCE_BOUND[key]),
                        series(names, key, digits))
            else:
                judge(f"{family} {label}: more small spheres, lower porosity", fractions, names,
                      {"porosity": -1, "porosity_bulk": -1, "porosity_below_surface": -1})
                judge(f"{family} {label}: more small spheres, higher coordination", fractions, names,
                      {"coordination_number": +1})
            # Beyond the paper's measures: Z per species and by volume (the
            # number mean mixes the species' shares with their coordination),
            # and the bed depth that sets how much the rough top weighs.
            if d2 != "60":
                for key, text in (("coordination_small", "Z of a small sphere"),
                                  ("coordination_large", "Z of a large sphere"),
                                  ("coordination_volume_weighted", "Z by volume")):
                    samples = [s.values(n, key) for n in names]
                    if all(samples):
                        add(f"{family} {label}: more small spheres, higher coordination (beyond the "
                            "paper's measure)", text, ordering(fractions, samples, +1),
                            series(names, key, 2))
            if all(s.values(n, "bed_depth_small_diameters") for n in names):
                lines.append(f"| {family} {label}: for reading | bed depth (small diameters) | - | - | "
                             f"{series(names, 'bed_depth_small_diameters', 2)} |")

    names = [f"bi50-100_{r}" for r in ratios]
    if s.has(*names):
        g2 = [s.per_run(n, lambda run: peak_near(*rdf_of(run)[:2], 2.0)[1]) for n in names]
        g4 = [s.per_run(n, lambda run: peak_near(*rdf_of(run)[:2], 4.0)[1]) for n in names]
        add("bimodal 50:100 RDF: the peak at 2 small radii grows with the small fraction", "g(2 r_small)",
            ordering(fractions, g2, +1), ", ".join(fmt_me(v, 2) for v in g2))
        add("bimodal 50:100 RDF: the peak at 4 small radii falls with the small fraction", "g(4 r_small)",
            ordering(fractions, g4, -1), ", ".join(fmt_me(v, 2) for v in g4))

    means, devs = [55, 65, 75], [1, 2, 3, 4, 5]
    if s.has(*(f"gauss{m}_S{d}" for m in means for d in devs)):
        def pooled(groups, key):
            return [v for g in groups for v in s.values(g, key)]
        for key, text, digits in MEASURES:
            by_mean = [pooled([f"gauss{m}_S{d}" for d in devs], key) for m in means]
            sign = {"coordination_number": +1}.get(key, -1)
            add("Gaussian: a larger mean packs denser (pooled over S)", text,
                ordering(means, by_mean, sign), ", ".join(f"{m} um {fmt_me(v, digits)}" for m, v in zip(means, by_mean)))
        for m in means:
            groups = [f"gauss{m}_S{d}" for d in devs]
            judge(f"Gaussian mean {m} um: a larger deviation packs looser", devs, groups,
                  {"porosity": +1, "porosity_bulk": +1, "coordination_number": -1})

        def peak(run):
            """(height, position in m) of the RDF's highest bin, refined by a parabola."""
            _, g, r_m = rdf_of(run)
            position, height = peak_fit(r_m, g)
            return height, position
        tops = [s.per_run(f"gauss75_S{d}", lambda run: peak(run)[0]) for d in devs]
        where = [s.per_run(f"gauss75_S{d}", lambda run: 1e6 * peak(run)[1]) for d in devs]
        add("Gaussian RDF (50-100 um): the peak is highest at S = 1 um", "peak g",
            ordering(devs, tops, -1), ", ".join(f"S={d} {fmt_me(v, 2)}" for d, v in zip(devs, tops)))
        add("Gaussian RDF: the peak moves outward as S grows", "peak position (um, not r / r_min)",
            ordering(devs, where, +1), ", ".join(f"S={d} {fmt_me(v, 2)}" for d, v in zip(devs, where)))

    if s.has("mono50", "mono100"):
        def zv95(run):
            return quantile_from_density(read_csv(os.path.join(run, "forces.csv")), "z_v", "particle", 0.95)

        def zc95(run):
            return quantile_from_density(read_csv(os.path.join(run, "forces.csv")), "z_c", "contact", 0.95)
        zv = [s.per_run(c, zv95) for c in ("mono50", "mono100")]
        zc = [s.per_run(c, zc95) for c in ("mono50", "mono100")]
        add("forces: the z_v range shrinks as particles grow (0-20 at 50 um, 0-5 at 100 um)",
            "95th percentile of per-particle z_v", ordering([50, 100], zv, -1),
            f"50 um {fmt_me(zv[0], 1)}, 100 um {fmt_me(zv[1], 1)}")
        within = all(mean(v) < 100 for v in zc)
        add("forces: P(z_c) mostly within z_c = 0-100", "95th percentile of per-contact z_c",
            ("holds" if within else "does not hold", "mean below 100 at both sizes"),
            f"50 um {fmt_me(zc[0], 1)}, 100 um {fmt_me(zc[1], 1)}")

    lines.append("")
    lines.append("Rows: " + ", ".join(f"{n} {v}" for v, n in sorted(tally.items())) + ".")
    lines += neighbour_kinds(s)
    text = "\n".join(lines) + "\n"
    if out_path:
        open(out_path, "w").write(text)
    print(text)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2] if len(sys.argv) > 2 else None)
