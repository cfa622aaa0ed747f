"""The Markdown tables of a campaign's report, on numbers whose rounding and sign are known."""

from __future__ import annotations

import numpy as np
import pandas as pd

from estuarywaves.campaign.report import change_text, effects_table_markdown, risk_table_markdown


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
