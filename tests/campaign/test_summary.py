"""The per-phase statistics of a campaign against sums written out by hand; every column finite."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from estuarywaves.campaign import summary


def _rows(shear: bool) -> pd.DataFrame:
    """Three sea states; the third has no ensemble (Monte Carlo columns do not count)."""
    if shear:
        counts, crests, exact = [4, 7, 50], [1000, 2000, 10], [0.0025, 0.003, 0.5]
        nb, mc = [0.10, 0.20, 0.60], [0.12, 0.18, 9.0]
        ratio, crest_change = [1.2, 1.5, 1.8], [0.01, 0.03, 0.05]
    else:
        counts, crests, exact = [1, 3, 40], [1000, 1000, 10], [0.002, 0.0025, 0.4]
        nb, mc = [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]
        ratio, crest_change = [1.0, 1.0, 1.0], [0.0, 0.0, 0.0]
    return pd.DataFrame({
        "ensemble": [True, True, False],
        "nb_skewness_change": nb,
        "mc_skewness_change": mc,
        "mc_rogue_count": counts,
        "mc_crests": crests,
        "mc_rogue_exact": exact,
        "nb_skewness": [0.2, 0.3, 0.4] if shear else [0.15, 0.25, 0.35],
        "nb_rogue": [1e-4, 2e-4, 3e-4] if shear else [1e-5, 2e-5, 3e-5],
        "mc_skewness": [0.21, 0.31, 5.0] if shear else [0.16, 0.26, 7.0],
        "forristall_rogue": [5e-5, 6e-5, 7e-5],
        "exact_skewness_change": nb,
        "exact_rogue": [0.002, 0.003, 0.004] if shear else [0.001, 0.002, 0.003],
        "exact_rogue_ratio": ratio,
        "exact_largest_crest_1000_change": crest_change,
        "exact_skewness": [0.2, 0.3, 0.4],
        "exact_largest_crest_1000": [1.5, 1.6, 1.7] if shear else [1.4, 1.5, 1.6],
        "exact_components": [64, 96, 128],
    })


@pytest.fixture(scope="module")
def phase():
    return summary._phase_statistics(_rows(True), _rows(False))


def test_pooled_rogue_probabilities_and_their_ratio_are_finite(phase):
    # pooled over the ensembles' crests: Σk / Σn, not the mean of k/n
    assert phase["mc_rogue_shear"] == pytest.approx(11 / 3000)
    assert phase["mc_rogue_no_shear"] == pytest.approx(4 / 2000)
    assert phase["mc_rogue_ratio"] == pytest.approx((11 / 3000) / (4 / 2000))
    assert phase["mc_crests"] == 3000
    from statsmodels.stats.proportion import proportion_confint

    lo, hi = proportion_confint(11, 3000, alpha=0.05, method="wilson")
    assert (phase["mc_rogue_shear_lo"], phase["mc_rogue_shear_hi"]) == pytest.approx((lo, hi))
    lo, hi = proportion_confint(4, 2000, alpha=0.05, method="wilson")
    assert (phase["mc_rogue_no_shear_lo"], phase["mc_rogue_no_shear_hi"]) == pytest.approx(
        (lo, hi))


def test_skewness_changes_over_sea_states_and_over_ensembles(phase):
    from scipy import stats

    nb = np.array([0.10, 0.20, 0.60])
    half = stats.t.ppf(0.975, 2) * nb.std(ddof=1) / np.sqrt(3)
    assert phase["nb_skewness_change"] == pytest.approx(nb.mean())
    assert (phase["nb_skewness_change_lo"], phase["nb_skewness_change_hi"]) == pytest.approx(
        (nb.mean() - half, nb.mean() + half))
    mc = np.array([0.12, 0.18])  # the sea state without an ensemble does not count
    half = stats.t.ppf(0.975, 1) * mc.std(ddof=1) / np.sqrt(2)
    assert phase["mc_skewness_change"] == pytest.approx(0.15)
    assert phase["mc_skewness_change_hi"] == pytest.approx(0.15 + half)
    assert phase["mc_skewness_no_shear"] == pytest.approx(0.21)
    assert phase["nb_skewness_no_shear"] == pytest.approx(0.25)
    assert phase["nb_rogue_shear"] == pytest.approx(2e-4)
    assert phase["nb_rogue_no_shear"] == pytest.approx(2e-5)
    assert phase["forristall_rogue_no_shear"] == pytest.approx(6e-5)


def test_exact_columns_are_means_of_the_per_sea_state_values(phase):
    assert phase["exact_rogue_ratio"] == pytest.approx(1.5)
    assert phase["exact_rogue_ratio_lo"] < 1.5 < phase["exact_rogue_ratio_hi"]
    assert phase["exact_rogue_shear"] == pytest.approx(0.003)
    assert phase["exact_rogue_no_shear"] == pytest.approx(0.002)
    assert phase["exact_largest_crest_change"] == pytest.approx(0.03)
    assert phase["exact_largest_crest_shear"] == pytest.approx(1.6)
    assert phase["exact_largest_crest_no_shear"] == pytest.approx(1.5)
    assert phase["exact_skewness_change"] == pytest.approx(0.3)
    assert phase["exact_components"] == 128
    for key, value in phase.items():
        assert np.isfinite(value), key


def test_pooled_z_scores_of_the_monte_carlo_counts(phase):
    k, n, p = np.array([4, 7]), np.array([1000, 2000]), np.array([0.0025, 0.003])
    z = (k - n * p).sum() / np.sqrt((n * p * (1 - p)).sum())
    assert phase["mc_rogue_z_shear"] == pytest.approx(z)
    k, n, p = np.array([1, 3]), np.array([1000, 1000]), np.array([0.002, 0.0025])
    z = (k - n * p).sum() / np.sqrt((n * p * (1 - p)).sum())
    assert phase["mc_rogue_z_no_shear"] == pytest.approx(z)
    assert phase["mc_rogue_z_no_shear"] < 0 < phase["mc_rogue_z_shear"]


def test_prefix_and_current_tag_pick_their_columns():
    sel = _rows(True)
    for col in ("nb_skewness", "mc_skewness", "exact_skewness", "exact_largest_crest_1000"):
        sel[f"{col}_current_change"] = sel[f"{col}_change"] + 1.0
    sel["exact_rogue_current_ratio"] = sel["exact_rogue_ratio"] + 1.0
    out = summary._phase_statistics(sel, _rows(False), "current_", "_current")
    assert set(out) == {"current_" + k for k in summary._phase_statistics(sel, _rows(False))}
    assert out["current_nb_skewness_change"] == pytest.approx(0.3 + 1.0)
    assert out["current_mc_skewness_change"] == pytest.approx(0.15 + 1.0)
    assert out["current_exact_rogue_ratio"] == pytest.approx(2.5)
