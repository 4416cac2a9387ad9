#!/usr/bin/python3
"""Checks a paper study against the trends of docs/PHYSICS.md section 9 and writes
the verdicts, with the numbers behind them, as markdown.

Usage: study_report.py STUDY_DIR [OUT.md]

Reads STUDY_DIR/study.csv (finepack study) and each case's rdf.csv and
forces.csv. A trend "holds" when the ordering the paper reports is seen in
the data; the numbers are printed so a reader can judge margins against the
seed-to-seed spread (given when STUDY_DIR/seeds.csv exists: case, seed,
porosity, porosity_bulk, coordination_number).
"""
import csv
import math
import os
import sys


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def spearman(xs, ys):
    def ranks(v):
        order = sorted(range(len(v)), key=lambda i: v[i])
        r = [0.0] * len(v)
        for k, i in enumerate(order):
            r[i] = k
        return r
    rx, ry = ranks(xs), ranks(ys)
    n = len(xs)
    mx, my = sum(rx) / n, sum(ry) / n
    cov = sum((a - mx) * (b - my) for a, b in zip(rx, ry))
    vx = math.sqrt(sum((a - mx) ** 2 for a in rx))
    vy = math.sqrt(sum((b - my) ** 2 for b in ry))
    return cov / (vx * vy) if vx > 0 and vy > 0 else 0.0


def rdf_of(study, case):
    rows = read_csv(os.path.join(study, case, "rdf.csv"))
    return [float(r["r_over_unit"]) for r in rows], [float(r["g"]) for r in rows]


def g_near(r, g, at, half_width=0.06):
    vals = [gv for rv, gv in zip(r, g) if abs(rv - at) <= half_width and not math.isnan(gv)]
    return max(vals) if vals else float("nan")


def is_peak(r, g, at, half_width=0.06, flank=0.2):
    """g near `at` stands above the mean of its flanks (a local maximum)."""
    top = g_near(r, g, at, half_width)
    flanks = [gv for rv, gv in zip(r, g)
              if half_width < abs(rv - at) <= flank and not math.isnan(gv)]
    return top, (sum(flanks) / len(flanks) if flanks else float("nan"))


def quantile_from_density(rows, series, basis, q):
    pts = [(float(r["z"]), float(r["density"])) for r in rows
           if r["series"] == series and r["basis"] == basis]
    if len(pts) < 2:
        return float("nan")
    width = pts[1][0] - pts[0][0]
    acc = 0.0
    for z, d in pts:
        acc += d * width
        if acc >= q:
            return z + 0.5 * width
    return pts[-1][0] + 0.5 * width


def fmt(v, d=3):
    return "n/a" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.{d}f}"


def main(study, out_path):
    cases = {r["case"]: r for r in read_csv(os.path.join(study, "study.csv"))}
    num = lambda c, k: float(cases[c][k]) if cases.get(c) and cases[c][k] not in ("", "null") else float("nan")
    lines = ["| trend (docs/PHYSICS.md section 9) | verdict | numbers |", "|---|---|---|"]

    def add(trend, ok, numbers):
        lines.append(f"| {trend} | {'holds' if ok else 'does not hold'} | {numbers} |")

    mono = [c for c in (f"mono{d}" for d in range(50, 101, 10)) if c in cases]
    if len(mono) >= 3:
        d = [int(c[4:]) for c in mono]
        por = [num(c, "porosity") for c in mono]
        bulk = [num(c, "porosity_bulk") for c in mono]
        z = [num(c, "coordination_number") for c in mono]
        rp, rz, rb = spearman(d, por), spearman(d, z), spearman(d, bulk)
        add("monosized: porosity rises as d falls from 100 to 50 um", rp < -0.7,
            "porosity " + ", ".join(f"{x}:{fmt(p)}" for x, p in zip(d, por)) + f" (Spearman vs d {rp:+.2f}); bulk "
            + ", ".join(fmt(b) for b in bulk) + f" ({rb:+.2f})")
        add("monosized: coordination falls as d falls", rz > 0.7,
            "Z " + ", ".join(f"{x}:{fmt(v, 2)}" for x, v in zip(d, z)) + f" (Spearman vs d {rz:+.2f})")
        peaks2, peaks3 = [], []
        for c in mono:
            r, g = rdf_of(study, c)
            peaks2.append(is_peak(r, g, 2.0))
            peaks3.append(is_peak(r, g, math.sqrt(3)))
        add("monosized RDF: a peak at r = 2d for every size", all(t > f for t, f in peaks2),
            ", ".join(f"{c}: g(2)={fmt(t, 2)} vs flanks {fmt(f, 2)}" for c, (t, f) in zip(mono, peaks2)))
        only100 = [t > f * 1.05 for t, f in peaks3]
        add("monosized RDF: a peak at r = sqrt(3) d only for 100 um", only100[-1] and not any(only100[:-1]),
            ", ".join(f"{c}: g(1.73)={fmt(t, 2)} vs flanks {fmt(f, 2)}" for c, (t, f) in zip(mono, peaks3)))

    ratios = ["2-8", "4-6", "5-5", "6-4", "8-2"]
    small_fraction = [0.2, 0.4, 0.5, 0.6, 0.8]
    for d2, label in (("60", "1:1.2"), ("80", "1:1.6"), ("100", "1:2")):
        names = [f"bi50-{d2}_{r}" for r in ratios]
        if not all(n in cases for n in names):
            continue
        por = [num(n, "porosity") for n in names]
        bulk = [num(n, "porosity_bulk") for n in names]
        z = [num(n, "coordination_number") for n in names]
        rp, rb, rz = spearman(small_fraction, por), spearman(small_fraction, bulk), spearman(small_fraction, z)
        span_p, span_b, span_z = max(por) - min(por), max(bulk) - min(bulk), max(z) - min(z)
        p_numbers = "porosity " + ", ".join(fmt(p) for p in por) + f" (Spearman vs small fraction {rp:+.2f}, span {span_p:.3f})"
        b_numbers = "bulk porosity " + ", ".join(fmt(p) for p in bulk) + f" ({rb:+.2f}, span {span_b:.3f})"
        z_numbers = "Z " + ", ".join(fmt(v, 2) for v in z) + f" ({rz:+.2f}, span {span_z:.2f})"
        if d2 == "60":
            add(f"bimodal {label}: neither changes much with the ratio", span_p < 0.03 and span_z < 0.4,
                f"{p_numbers}; {b_numbers}; {z_numbers}")
        else:
            add(f"bimodal {label}: more small spheres, lower porosity (box, the paper's measure)", rp < -0.7, p_numbers)
            add(f"bimodal {label}: more small spheres, lower porosity (bulk slab)", rb < -0.7, b_numbers)
            add(f"bimodal {label}: more small spheres, higher coordination", rz > 0.7, z_numbers)

    names = [f"bi50-100_{r}" for r in ratios]
    if all(n in cases for n in names):
        g2, g4 = [], []
        for n in names:
            r, g = rdf_of(study, n)
            g2.append(g_near(r, g, 2.0))
            g4.append(g_near(r, g, 4.0))
        add("bimodal 50:100 RDF: the peak at 2 small radii grows with the small fraction",
            spearman(small_fraction, g2) > 0.7, "g(2) " + ", ".join(fmt(v, 2) for v in g2))
        add("bimodal 50:100 RDF: the peak at 4 small radii falls with the small fraction",
            spearman(small_fraction, g4) < -0.7, "g(4) " + ", ".join(fmt(v, 2) for v in g4))

    means = ["55", "65", "75"]
    devs = ["1", "2", "3", "4", "5"]
    if all(f"gauss{m}_S{s}" in cases for m in means for s in devs):
        by_mean = [sum(num(f"gauss{m}_S{s}", "porosity") for s in devs) / 5 for m in means]
        by_dev = [sum(num(f"gauss{m}_S{s}", "porosity") for m in means) / 3 for s in devs]
        add("Gaussian: a larger mean packs denser", spearman([55, 65, 75], by_mean) < -0.7,
            "porosity averaged over S: " + ", ".join(f"{m} um {fmt(p)}" for m, p in zip(means, by_mean)))
        add("Gaussian: a larger deviation packs looser", spearman([1, 2, 3, 4, 5], by_dev) > 0.7,
            "porosity averaged over means: " + ", ".join(f"S={s} {fmt(p)}" for s, p in zip(devs, by_dev)))
        tops, where = [], []
        for s in devs:
            r, g = rdf_of(study, f"gauss75_S{s}")
            valid = [(gv, rv) for rv, gv in zip(r, g) if not math.isnan(gv)]
            gv, rv = max(valid)
            tops.append(gv)
            where.append(rv)
        add("Gaussian RDF (50-100 um): the peak is highest at S = 1 um", tops[0] == max(tops),
            "peak g " + ", ".join(f"S={s} {fmt(t, 2)}" for s, t in zip(devs, tops)))
        add("Gaussian RDF: the peak moves outward as S grows", spearman([1, 2, 3, 4, 5], where) > 0.7,
            "peak at r/r_min " + ", ".join(f"{fmt(w, 2)}" for w in where))

    if "mono50" in cases and "mono100" in cases:
        zv = {}
        zc = {}
        for c in ("mono50", "mono100"):
            rows = read_csv(os.path.join(study, c, "forces.csv"))
            zv[c] = quantile_from_density(rows, "z_v", "particle", 0.95)
            zc[c] = quantile_from_density(rows, "z_c", "contact", 0.95)
        add("forces: the z_v range shrinks as particles grow (0-20 at 50 um, 0-5 at 100 um)",
            zv["mono100"] < zv["mono50"],
            f"95th percentile of per-particle z_v: 50 um {fmt(zv['mono50'], 1)}, 100 um {fmt(zv['mono100'], 1)}")
        add("forces: P(z_c) mostly within z_c = 0-100", zc["mono50"] < 100 and zc["mono100"] < 100,
            f"95th percentile of per-contact z_c: 50 um {fmt(zc['mono50'], 1)}, 100 um {fmt(zc['mono100'], 1)}")

    seeds = os.path.join(study, "seeds.csv")
    if os.path.exists(seeds):
        rows = read_csv(seeds)
        lines.append("")
        lines.append("Seed-to-seed spread (same case, different insertion seeds):")
        lines.append("")
        lines.append("| case | seeds | porosity mean +- sd | bulk mean +- sd | Z mean +- sd |")
        lines.append("|---|---|---|---|---|")
        for case in sorted({r["case"] for r in rows}):
            rs = [r for r in rows if r["case"] == case]
            def ms(k):
                v = [float(r[k]) for r in rs]
                m = sum(v) / len(v)
                sd = math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1)) if len(v) > 1 else 0.0
                return f"{m:.3f} +- {sd:.3f}"
            lines.append(f"| {case} | {len(rs)} | {ms('porosity')} | {ms('porosity_bulk')} | {ms('coordination_number')} |")
    text = "\n".join(lines) + "\n"
    if out_path:
        open(out_path, "w").write(text)
    print(text)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2] if len(sys.argv) > 2 else None)
