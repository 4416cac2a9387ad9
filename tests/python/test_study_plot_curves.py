"""The figures' helpers (scripts/studyplot): the mean curve and its
standard error over a case's seeds, read on the first seed's bins; the
Bond-number figure's series."""

import sys

import numpy as np
import pytest

from conftest import ROOT

sys.path.insert(0, str(ROOT / "scripts"))
from studyplot import bond, study  # noqa: E402


def test_mean_and_error_on_shared_bins():
    curves = {"a": ([0.0, 1.0, 2.0], [1.0, 2.0, 3.0]), "b": ([0.0, 1.0, 2.0], [3.0, 4.0, 5.0])}
    x, mean, error, n = study.seed_mean_curve(["a", "b"], curves.get)
    assert n == 2
    np.testing.assert_allclose(x, [0.0, 1.0, 2.0])
    np.testing.assert_allclose(mean, [2.0, 3.0, 4.0])
    # Sample deviation of {1, 3} is sqrt(2); over sqrt(2) seeds: 1.
    np.testing.assert_allclose(error, [1.0, 1.0, 1.0])


def test_moved_bins_are_read_on_the_first_seeds_and_missing_seeds_skipped():
    curves = {"a": ([0.0, 1.0, 2.0], [0.0, 2.0, 4.0]),
              "b": ([0.5, 1.5], [2.0, 6.0]),  # y = 4 x - 0 on a shifted grid
              "c": None}
    x, mean, error, n = study.seed_mean_curve(["a", "b", "c"], curves.get)
    assert n == 2
    # b read at 0 (outside its range: 0), 1 (4.0) and 2 (outside: 0).
    np.testing.assert_allclose(mean, [0.0, 3.0, 2.0])
    assert error[1] == pytest.approx(1.0)


def test_one_seed_has_no_error_and_no_seed_no_curve():
    x, mean, error, n = study.seed_mean_curve(["a"], {"a": ([1.0], [5.0])}.get)
    assert (n, mean[0], error[0]) == (1, 5.0, 0.0)
    assert study.seed_mean_curve(["a"], {"a": None}.get) is None


def _case(source, name, diameter, hamaker):
    c = study.Case(name, f"/runs/{source}/{name}",
                   {"config": {"particles.distribution": "monosized", "particles.diameter": diameter,
                               "material.hamaker": hamaker, "material.min_separation": 2e-9,
                               "material.density": 2500.0}})
    return bond.bond_number(c), c


def test_bond_series_split_a_hamaker_sweep_by_size_and_the_folders_apart():
    sweep = [_case("bond", f"d{d}_A{a}", d, a) for d in (50e-6, 100e-6) for a in (2e-20, 6.5e-20)]
    labels = sorted(label for _, label in bond._series(sweep))
    assert labels == ["monosized 100 \u00b5m", "monosized 50 \u00b5m"]
    paper = [_case("paper", f"mono{d}", d * 1e-6, 6.5e-20) for d in (50, 100)]
    labels = sorted(label for _, label in bond._series(sweep + paper))
    assert labels == ["bond: monosized 100 \u00b5m", "bond: monosized 50 \u00b5m", "paper: monosized"]
