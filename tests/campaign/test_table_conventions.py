"""Conventions of a campaign's tables, on cases where every reported column is finite.

The per-phase statistics are checked against sums written out by hand on
three sea states with rogue crests both with and without shear (a campaign
where the shear-free count is zero leaves the ratio NaN and tests nothing);
the Markdown tables against numbers whose rounding and sign are known; the
CSV units against the thresholds and the qualifiers of their names.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from estuarywaves.campaign import summary
from estuarywaves.campaign.report import change_text, effects_table_markdown, risk_table_markdown
from estuarywaves.io.tables import read_table, unit_of, unit_system, with_units, write_csv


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


# --------------------------------------------------------------------------- Markdown


def test_change_text_percent_offset_and_rounding():
    row = {"r": 1.25, "r_lo": 1.1, "r_hi": 1.4, "c": -0.0449, "c_lo": -0.0551, "c_hi": 0.0}
    assert change_text(row, "r", offset=1.0) == "+25.0% [+10.0, +40.0]"
    assert change_text(row, "c") == "-4.5% [-5.5, +0.0]"
    assert change_text(row, "c", digits=2) == "-4.49% [-5.51, +0.00]"
    assert change_text({"x": 0.5}, "x") == "+50.0%"  # no interval without both bounds
    assert change_text({"x": 0.5, "x_lo": 0.4}, "x") == "+50.0%"
    assert change_text({"x": np.nan}, "x") == "n/a"
    assert change_text({}, "x") == "n/a"


def _per_phase() -> pd.DataFrame:
    return pd.DataFrame([{
        "phase": "flood", "sea_states": 3, "ensembles": 2, "hs_mean_m": 1.234,
        "exact_skewness_change": 0.3, "exact_skewness_change_lo": 0.1,
        "exact_skewness_change_hi": 0.5,
        "nb_skewness_change": 0.25, "mc_skewness_change": 0.15,
        "exact_rogue_no_shear": 0.002, "exact_rogue_no_shear_lo": 0.001,
        "exact_rogue_no_shear_hi": 0.003,
        "exact_rogue_shear": 0.003, "exact_rogue_ratio": 1.5, "exact_rogue_ratio_lo": 1.2,
        "exact_rogue_ratio_hi": 1.8,
        "mc_rogue_z_no_shear": -0.74, "mc_rogue_z_shear": 1.26,
        "current_mc_skewness_change": 0.4, "current_nb_skewness_change": 0.35,
        "current_exact_skewness_change": 0.45, "surface_current_along_mean_m_s": -0.456,
        "doppler_peak_mean": 0.0123, "blocked_share_max": 0.0125, "frame": "earth",
    }])


def test_risk_table_row():
    text = risk_table_markdown(_per_phase())
    row = text.splitlines()[2]
    cells = [c.strip() for c in row.strip("|").split("|")]
    assert cells[:3] == ["flood", "3 (2)", "1.23"]
    assert cells[3] == "+30.0% [+10.0, +50.0]"
    assert cells[4] == "+25.0%" and cells[5] == "+15.0%"
    assert cells[6] == "2.00e-03 [1.0e-03, 3.0e-03]"
    assert cells[7] == "3.00e-03"
    # the shear effect on the rogue probability: the ratio less one, in percent
    assert cells[8] == "+50.0% [+20.0, +80.0]"
    # z-scores without shear, then with shear
    assert cells[9] == "-0.7 / +1.3"


def test_effects_table_row():
    text = effects_table_markdown(_per_phase())
    cells = [c.strip() for c in text.splitlines()[2].strip("|").split("|")]
    assert cells[:5] == ["flood", "long-crested", "earth", "-0.46", "+0.012"]
    assert cells[5:8] == ["+45.0%", "+35.0%", "+40.0%"]
    assert cells[8:11] == ["+30.0% [+10.0, +50.0]", "+25.0%", "+15.0%"]
    assert cells[11] == "+50.0% [+20.0, +80.0]"
    assert cells[12] == "1.2%"


# --------------------------------------------------------------------------- CSV units


def test_unit_system_threshold():
    assert unit_system(9.81) == ("m", "s")
    assert unit_system(9.7801) == ("m", "s")  # 0.0299 m/s² from 9.81: still metres
    assert unit_system(9.85) == ("m", "s")
    assert unit_system(9.75) == ("L", "T")
    assert unit_system(9.87) == ("L", "T")
    assert unit_system(1.0) == ("L", "T")


@pytest.mark.parametrize(
    ("name", "unit"),
    [
        ("hs_m", "{L}"),
        ("hs_m_lo", "{L}"),
        ("deep_hs_mean_m", "{L}"),
        ("sc_mc_rogue_ratio_hi", "-"),
        ("current_exact_rogue_ratio_input_lo", "-"),
        ("surface_current_along_mean_m_s", "{L}/{T}"),
        ("deep_surface_shear_mean_1_s_lo", "1/{T}"),
        ("tp_s_std", "{T}"),
        ("omega_p", "rad/{T}"),
        ("no_such_column", None),
        ("_lo", None),
    ],
)
def test_unit_of_qualified_names(name, unit):
    assert unit_of(name) == unit


def test_header_units_and_exact_read_back(tmp_path):
    df = pd.DataFrame({
        "time": pd.to_datetime(["2020-06-02T00:15:00"]),
        "hs_m": [0.1 + 0.2],
        "surface_current_m_s": [1 / 3],
        "omega_p": [np.pi],
        "phase": ["flood"],
        "valid": [np.nan],
    })
    header = list(with_units(df, length="L", time="T").columns)
    assert header == ["time [UTC]", "hs_m [L]", "surface_current_m_s [L/T]", "omega_p [rad/T]",
                      "phase", "valid"]
    path = write_csv(tmp_path / "t.csv", df)
    assert path.read_text().splitlines()[0] == (
        "time [UTC],hs_m [m],surface_current_m_s [m/s],omega_p [rad/s],phase,valid")
    back = read_table(path)
    assert back["hs_m"].iloc[0] == 0.1 + 0.2
    assert back["surface_current_m_s"].iloc[0] == 1 / 3
    assert back["omega_p"].iloc[0] == np.pi
    assert back["time"].iloc[0] == pd.Timestamp("2020-06-02T00:15:00")
    rounded = write_csv(tmp_path / "r.csv", df, float_format="%.6g")
    assert rounded.read_text().splitlines()[1].split(",")[1:4] == ["0.3", "0.333333", "3.14159"]
