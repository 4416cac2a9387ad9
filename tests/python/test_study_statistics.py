"""scripts/study_report.py's statistics on made-up studies, many at a time:
without a trend a one-sided test at 5 % must call a trend "holds" in 5 %
of the studies (here within 3-7 % over 1,000), at the designs the project
runs (cases x seeds: 5 x 5, 5 x 3, 3 x 3), with noise of its own per run
and with an offset that a seed gives every case; a known trend must be
found; and the RDF's peak estimator must find a shoulder where there is
one and no peak on a smooth curve. The generators' seeds are fixed, so the
rates are the same on every run."""

import importlib.util
import math

import numpy as np
import pytest

from conftest import ROOT

spec = importlib.util.spec_from_file_location("study_report", ROOT / "scripts" / "study_report.py")
report = importlib.util.module_from_spec(spec)
spec.loader.exec_module(report)

TRIALS = 1000
DESIGNS = [(5, 5), (5, 3), (3, 3)]
# A seed's offset, shared by every case, twice the runs' own noise: the
# block design must take it out, as the paired seeds of a study do.
SEED_OFFSET_SD = 2.0


def studies(rng, cases, seeds, change=0.0, offset_sd=0.0):
    """TRIALS studies y[trial, case, seed], unit noise per run; the case
    means rise by `change` (in noise sd) over x = 0 ... 1."""
    x = np.linspace(0.0, 1.0, cases)
    y = change * x[None, :, None] + rng.normal(size=(TRIALS, cases, seeds))
    return x, y + offset_sd * rng.normal(size=(TRIALS, 1, seeds))


def verdicts(x, y, sign):
    test = report.trend_test(x, y, sign)
    return report.verdict_of(test["p_side"], test["p_other"])


@pytest.mark.parametrize("offset_sd", [0.0, SEED_OFFSET_SD])
@pytest.mark.parametrize("cases,seeds", DESIGNS)
def test_without_a_trend_holds_and_opposite_come_at_the_nominal_rate(cases, seeds, offset_sd):
    rng = np.random.default_rng([cases, seeds, int(10 * offset_sd)])
    x, y = studies(rng, cases, seeds, offset_sd=offset_sd)
    v = verdicts(x, y, -1)
    assert 0.03 <= np.mean(v == "holds") <= 0.07
    assert 0.03 <= np.mean(v == "opposite") <= 0.07


def test_the_report_gives_the_verdicts_that_were_calibrated():
    """ordering(), which writes the report's rows, says what trend_test and
    verdict_of say for the same runs (with "weak" on a far from monotone
    order)."""
    rng = np.random.default_rng(11)
    x, y = studies(rng, 5, 5, change=1.5, offset_sd=SEED_OFFSET_SD)
    v = verdicts(x, y, +1)
    for k in range(100):
        verdict, _ = report.ordering(list(x), y[k].tolist(), +1)
        assert verdict.removeprefix("weak (").rstrip(")") == v[k]


def test_runs_that_are_not_paired_keep_the_nominal_rate():
    """A case that lost a run: the seeds no longer pair every case, and the
    runs are taken as independent (pooled_fit)."""
    rng = np.random.default_rng(12)
    x, y = studies(rng, 5, 5)
    holds = 0
    for k in range(TRIALS):
        samples = y[k].tolist()
        samples[2] = samples[2][:-1]
        holds += report.ordering(list(x), samples, -1)[0].startswith(("holds", "weak (holds"))
    assert 0.03 <= holds / TRIALS <= 0.07


def test_a_change_of_two_noise_sd_over_the_range_is_found_at_five_cases_and_seeds():
    """A change of 1 noise sd over the range is found in about half of the
    5 x 5 studies (scripts/study_stats_power.py): no test can do better, the
    slope's own error being 0.57 sd. Two sd is found in more than 80 %."""
    rng = np.random.default_rng(13)
    x, y = studies(rng, 5, 5, change=-2.0, offset_sd=SEED_OFFSET_SD)
    assert np.mean(verdicts(x, y, -1) == "holds") > 0.80


def test_a_trend_that_is_flat_but_for_its_end_is_found():
    """The test fits the case means whole, so a trend that is not a line
    (a step at the last case) keeps its error and is still found."""
    rng = np.random.default_rng(14)
    x, y = studies(rng, 5, 5)
    y[:, -1, :] += 2.0
    assert np.mean(verdicts(x, y, +1) == "holds") > 0.80


@pytest.mark.parametrize("cases,seeds", DESIGNS)
def test_equivalence_at_the_bound_is_claimed_in_at_most_five_percent(cases, seeds):
    """Two cases exactly the bound apart, the others between: the claim
    "every pair within the bound" must fail in at least 95 % of studies."""
    rng = np.random.default_rng([cases, seeds, 7])
    bound = 1.0
    true = np.linspace(0.0, bound, cases)
    y = true[None, :, None] + 0.5 * rng.normal(size=(TRIALS, cases, seeds))
    y += SEED_OFFSET_SD * rng.normal(size=(TRIALS, 1, seeds))
    means, s2, df = report.block_fit(y)
    claim, _ = report.range_equivalence(means, s2, df, np.full(cases, float(seeds)), bound)
    assert np.mean(claim == "holds") <= 0.07


def test_equivalence_is_found_when_nothing_changes():
    rng = np.random.default_rng(15)
    y = 0.1 * rng.normal(size=(TRIALS, 5, 5)) + SEED_OFFSET_SD * rng.normal(size=(TRIALS, 1, 5))
    means, s2, df = report.block_fit(y)
    claim, _ = report.range_equivalence(means, s2, df, np.full(5, 5.0), 1.0)
    assert np.mean(claim == "holds") > 0.95


# The RDF: monosized bins of 0.02 d (output.rdf_bin's default), seeds as
# runs with noise of their own in every bin.
R = 0.01 + 0.02 * np.arange(300)
ROOT3 = math.sqrt(3)


def rdf_runs(curve, seeds=5, noise=0.005, seed=0):
    rng = np.random.default_rng(seed)
    return [curve + noise * rng.normal(size=R.size) for _ in range(seeds)]


def state(curve, at=ROOT3):
    return report.peak_state([report.shoulder_excess(R, g, at) for g in rdf_runs(curve)])


# Smooth stretches of g that are concave over the whole window (1.59d-1.87d):
# a half sine 0.9 d long, and a Gaussian hump 0.3 d wide.
CONCAVE = {"half sine": 1.0 + 0.3 * np.sin((R - 1.3) * math.pi / 0.9),
           "hump": 1.2 + 0.6 * np.exp(-((R - 1.75) / 0.3) ** 2)}


@pytest.mark.parametrize("name", sorted(CONCAVE))
def test_a_shoulder_on_a_smooth_curve_is_there_and_the_curve_alone_is_not(name):
    base = CONCAVE[name]
    shoulder = 0.05 * np.exp(-((R - ROOT3) / 0.03) ** 2)
    assert state(base + shoulder) == "there"
    assert state(base) == "not there"


def test_a_rising_flat_curve_has_no_peak():
    assert state(0.8 + 0.5 * (R - 1.5)) == "not there"


@pytest.mark.parametrize("shift", [0.0, 0.003, 0.009, 0.0099, 0.01, 0.017])
def test_the_windows_are_whole_bins_wherever_the_peak_falls_in_its_bin(shift):
    """The same number of bins on each side, wherever `at` lies in its bin:
    a float comparison of centres against at +- width would take or drop an
    edge bin."""
    at = 1.72 + shift
    cusp, flank = report.shoulder_bins(R, at)
    assert len(cusp) == 2 * round(report.CUSP_HALF / 0.02) + 1
    assert len(flank) == 2 * (round(report.FLANK_REACH / 0.02) - round(report.CUSP_HALF / 0.02))
    assert R[cusp[len(cusp) // 2] - 1] < at <= R[cusp[len(cusp) // 2] + 1]
    assert report.bin_holding(R, 2.0) == 100  # on an edge: the bin above, [2.00, 2.02)


@pytest.mark.parametrize("peak_at", [2.0, 2.004, 2.013, 2.019])
def test_a_peaks_position_is_finer_than_its_bin(peak_at):
    """The parabola through the highest bin and its neighbours puts a peak
    2.5 bins wide within a quarter bin of where it is; the highest bin's
    centre alone can be half a bin off."""
    g = 1.0 + 3.0 * np.exp(-((R - peak_at) / 0.05) ** 2)
    position, height = report.peak_fit(R, g)
    assert abs(position - peak_at) < 0.005
    assert abs(height - 4.0) < 0.05
    positions = [report.peak_near(R, run, 2.0)[0] for run in rdf_runs(g, noise=0.01, seed=1)]
    assert abs(np.mean(positions) - peak_at) < 0.005
