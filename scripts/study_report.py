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
  parameter x): Spearman's rank correlation rho between x and the per-x
  means, with a 95 % bootstrap interval (each x's seeds resampled with
  replacement, 2000 times). "holds": the interval lies on the paper's side
  of 0; "opposite": on the other side; "unresolved": it holds 0 (the
  difference is within the seed spread). The numbers also give the change
  between the ends with its standard error.
* a peak: the excess of g(r) at the peak over the straight line between its
  flanks, per run, as mean +- standard error; a peak "is there" when the
  mean excess exceeds twice its error.

* "neither changes much" (bimodal 1:1.2): the paper gives no scale, so the
  range of the per-case means must stay below half of what the monosized
  family changes from 50 to 100 um (0.019 in porosity, 0.28 in Z); a
  resolved but smaller trend is said so.

After the verdicts, a table of the bimodal beds' neighbours by kind (a
small sphere's small and large neighbours, a large sphere's), from each
run's summary.json.

The bimodal trends are judged for the paper's beds (cases bi50-...) and,
under their own name, for the control at equal bed depth (eq50-...,
examples/study_equal_depth.toml).

With one seed per case there is no interval: the verdict then follows rho
alone (beyond +-0.7) and says "one seed".
"""
import csv
import json
import math
import os
import random
import sys

BOOTSTRAP = 2000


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


def ordering(xs, samples, sign, rng):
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
    # cases all start from the same one): resample seeds, not runs, so that
    # what a seed does to every case moves together.
    paired = all(len(s) == n for s in samples)
    boot = []
    for _ in range(BOOTSTRAP):
        if paired:
            pick = rng.choices(range(n), k=n)
            boot.append(spearman(xs, [mean([s[i] for i in pick]) for s in samples]))
        else:
            boot.append(spearman(xs, [mean(rng.choices(s, k=len(s))) for s in samples]))
    boot.sort()
    lo, hi = boot[int(0.025 * BOOTSTRAP)], boot[int(0.975 * BOOTSTRAP) - 1]
    if paired:  # the ends' difference seed by seed
        ends = [b - a for a, b in zip(samples[0], samples[-1])]
    else:
        ends = None
    end_text = (f"ends {mean(ends):+.4f} +- {stderr(ends):.4f} (paired by seed)" if ends else
                f"ends {means[-1] - means[0]:+.4f} +- "
                f"{math.sqrt(stderr(samples[0]) ** 2 + stderr(samples[-1]) ** 2):.4f}")
    # The interval on the paper's side of 0, on the other, or across it; a
    # resolved ordering that is far from monotone (|rho| < 0.7) is weak.
    lo_s, hi_s = sorted((sign * lo, sign * hi))
    verdict = "holds" if lo_s > 0 else "opposite" if hi_s < 0 else "unresolved"
    if verdict != "unresolved" and abs(rho) < 0.7:
        verdict = f"weak ({verdict})"
    return verdict, f"rho {rho:+.2f} [{lo:+.2f}, {hi:+.2f}]; {end_text}"


def rdf_of(run):
    rows = read_csv(os.path.join(run, "rdf.csv"))
    return ([float(r["r_over_unit"]) for r in rows], [float(r["g"]) for r in rows],
            [float(r["r_m"]) for r in rows])


def g_near(r, g, at, half_width=0.06):
    vals = [gv for rv, gv in zip(r, g) if abs(rv - at) <= half_width and not math.isnan(gv)]
    return max(vals) if vals else float("nan")


def g_mean_near(r, g, at, half_width=0.03):
    vals = [gv for rv, gv in zip(r, g) if abs(rv - at) <= half_width and not math.isnan(gv)]
    return mean(vals)


def excess_over_line(r, g, at, left, right):
    """g near `at` above the straight line between g near `left` and near
    `right` (each the mean over +-0.03 units: a maximum would favour the
    noise of whichever has more bins)."""
    gl, gr = g_mean_near(r, g, left), g_mean_near(r, g, right)
    line = gl + (gr - gl) * (at - left) / (right - left)
    return g_mean_near(r, g, at) - line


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


def main(folder, out_path):
    s = Study(folder)
    rng = random.Random(1)
    lines = [f"Verdicts over {s.seeds} seed(s) per case (mean +- standard error; rho: Spearman "
             "with its 95 % bootstrap interval).", "",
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
                add(trend, label, ordering(xs, samples, signs[key], rng), series(groups, key, digits))

    mono_d = [d for d in range(50, 101, 10) if s.has(f"mono{d}")]
    mono = [f"mono{d}" for d in mono_d]
    if len(mono) >= 3:
        judge("monosized: porosity rises as d falls from 100 to 50 um", mono_d, mono,
              {"porosity": -1, "porosity_bulk": -1, "porosity_below_surface": -1})
        judge("monosized: coordination falls as d falls", mono_d, mono, {"coordination_number": +1})
        # The contact's second shell at r = 2d, and the shoulder at sqrt(3) d.
        def resolved(v):
            """A peak: its mean excess beyond twice its error (one run, with no
            error to judge by: beyond 0.05, 5 % of g = 1)."""
            return bool(v) and mean(v) > (2 * stderr(v) if len(v) > 1 else 0.05)
        one_seed = " (one seed)" if s.seeds < 2 else ""
        two = [s.per_run(c, lambda run: excess_over_line(*rdf_of(run)[:2], 2.0, 1.90, 2.20)) for c in mono]
        there = all(resolved(v) for v in two)
        add("monosized RDF: a peak at r = 2d for every size", "g(2d) over the line 1.90d-2.20d",
            (("holds" if there else "does not hold") + one_seed,
             "excess > 2 SE at every size" if there else "not at every size"),
            ", ".join(f"{d}: {fmt_me(v, 2)}" for d, v in zip(mono_d, two)))
        root3 = [s.per_run(c, lambda run: excess_over_line(*rdf_of(run)[:2], math.sqrt(3), 1.62, 1.90))
                 for c in mono]
        found = [resolved(v) for v in root3]
        only_largest = found[-1] and not any(found[:-1])
        verdict, stat = ordering(mono_d, root3, +1, rng)
        add("monosized RDF: a peak at r = sqrt(3) d only for 100 um",
            "g(1.73d) over the line 1.62d-1.90d",
            ("holds" + one_seed if only_largest
             else f"does not hold; the shoulder grows with d: {verdict}", stat),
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
                # "Neither changes much": the paper gives no scale, so "much" is
                # taken as half of what the monosized family changes from 50 to
                # 100 um (0.038 in porosity, 0.56 in Z, five seeds): the range
                # over the ratios must stay below 0.019 and 0.28.
                for key, text, digits in MEASURES:
                    if key == "porosity_below_surface":
                        continue
                    samples = [s.values(n, key) for n in names]
                    verdict, stat = ordering(fractions, samples, +1, rng)
                    means = [mean(v) for v in samples]
                    span = max(means) - min(means)
                    small = span < (0.28 if key == "coordination_number" else 0.019)
                    note = " (a resolved trend, but small)" if small and not verdict.startswith(
                        "unresolved") else ""
                    add(f"{family} {label}: neither changes much with the ratio", text,
                        (("holds" + note) if small else "does not hold", f"range {span:.4f}; {stat}"),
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
                            "paper's measure)", text, ordering(fractions, samples, +1, rng),
                            series(names, key, 2))
            if all(s.values(n, "bed_depth_small_diameters") for n in names):
                lines.append(f"| {family} {label}: for reading | bed depth (small diameters) | - | - | "
                             f"{series(names, 'bed_depth_small_diameters', 2)} |")

    names = [f"bi50-100_{r}" for r in ratios]
    if s.has(*names):
        g2 = [s.per_run(n, lambda run: g_near(*rdf_of(run)[:2], 2.0)) for n in names]
        g4 = [s.per_run(n, lambda run: g_near(*rdf_of(run)[:2], 4.0)) for n in names]
        add("bimodal 50:100 RDF: the peak at 2 small radii grows with the small fraction", "g(2 r_small)",
            ordering(fractions, g2, +1, rng), ", ".join(fmt_me(v, 2) for v in g2))
        add("bimodal 50:100 RDF: the peak at 4 small radii falls with the small fraction", "g(4 r_small)",
            ordering(fractions, g4, -1, rng), ", ".join(fmt_me(v, 2) for v in g4))

    means, devs = [55, 65, 75], [1, 2, 3, 4, 5]
    if s.has(*(f"gauss{m}_S{d}" for m in means for d in devs)):
        def pooled(groups, key):
            return [v for g in groups for v in s.values(g, key)]
        for key, text, digits in MEASURES:
            by_mean = [pooled([f"gauss{m}_S{d}" for d in devs], key) for m in means]
            sign = {"coordination_number": +1}.get(key, -1)
            add("Gaussian: a larger mean packs denser (pooled over S)", text,
                ordering(means, by_mean, sign, rng), ", ".join(f"{m} um {fmt_me(v, digits)}" for m, v in zip(means, by_mean)))
        for m in means:
            groups = [f"gauss{m}_S{d}" for d in devs]
            judge(f"Gaussian mean {m} um: a larger deviation packs looser", devs, groups,
                  {"porosity": +1, "porosity_bulk": +1, "coordination_number": -1})

        def peak(run):
            r, g, r_m = rdf_of(run)
            return max((gv, rm) for gv, rm in zip(g, r_m) if not math.isnan(gv))
        tops = [s.per_run(f"gauss75_S{d}", lambda run: peak(run)[0]) for d in devs]
        where = [s.per_run(f"gauss75_S{d}", lambda run: 1e6 * peak(run)[1]) for d in devs]
        add("Gaussian RDF (50-100 um): the peak is highest at S = 1 um", "peak g",
            ordering(devs, tops, -1, rng), ", ".join(f"S={d} {fmt_me(v, 2)}" for d, v in zip(devs, tops)))
        add("Gaussian RDF: the peak moves outward as S grows", "peak position (um, not r / r_min)",
            ordering(devs, where, +1, rng), ", ".join(f"S={d} {fmt_me(v, 2)}" for d, v in zip(devs, where)))

    if s.has("mono50", "mono100"):
        def zv95(run):
            return quantile_from_density(read_csv(os.path.join(run, "forces.csv")), "z_v", "particle", 0.95)

        def zc95(run):
            return quantile_from_density(read_csv(os.path.join(run, "forces.csv")), "z_c", "contact", 0.95)
        zv = [s.per_run(c, zv95) for c in ("mono50", "mono100")]
        zc = [s.per_run(c, zc95) for c in ("mono50", "mono100")]
        add("forces: the z_v range shrinks as particles grow (0-20 at 50 um, 0-5 at 100 um)",
            "95th percentile of per-particle z_v", ordering([50, 100], zv, -1, rng),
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
