"""The Columbia River reconstruction (``examples/columbia_river_reconstruction.py``), quick mode."""

from __future__ import annotations

import json

import pandas as pd
import pytest

from estuarywaves.io.tables import read_table, strip_units
from support.example_loader import load_example


@pytest.fixture(scope="module")
def columbia(tmp_path_factory):
    out = tmp_path_factory.mktemp("columbia")
    mod = load_example("columbia_river_reconstruction")
    assert mod.main(["--quick", "--output", str(out), "--workers", "2"]) == 0
    rows = {r["profile"]: r for r in read_table(out / "results.csv").to_dict("records")}
    return mod, out, rows


def test_columbia_outputs_exist_and_are_labelled(columbia):
    mod, out, _ = columbia
    for name in ("fig_profiles.png", "fig_delta.png", "fig_skewness.png",
                 "fig_crest_exceedance.png"):
        assert (out / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "RECONSTRUCTION" in (out / "summary.md").read_text(encoding="utf-8")
    prov = json.loads((out / "provenance.json").read_text(encoding="utf-8"))
    assert "RECONSTRUCTION" in prov["label"]
    assert prov["seed"] == 2017 and prov["version"]
    assert not list(out.glob(".*.tmp"))
    header = pd.read_csv(out / "results.csv").columns
    assert strip_units(header) == mod.RESULT_COLUMNS
    assert {"profile", "a_plus_mm [1/m]", "mc_skewness [-]", "seconds [s]"} <= set(header)


def test_columbia_reconstruction_matches_stated_inputs(columbia):
    _, out, rows = columbia
    prov = json.loads((out / "provenance.json").read_text(encoding="utf-8"))
    # the paper's stated inputs (§5.5: ν = 0.6618; §4.3: δ peak ≈ 0.095, U_max/c up to 0.2),
    # to which the script fits its cut-off and ebb profile
    assert abs(prov["parameters"]["nu"] - 0.6618) < 1e-4
    ebb = rows["ebb_polynomial"]
    assert float(ebb["delta_peak"]) < 0  # following shear
    assert abs(abs(float(ebb["delta_peak"])) - 0.095) < 1e-4
    assert abs(float(ebb["umax_over_c"]) - 0.2) < 1e-3
    assert float(rows["flood_polynomial"]["delta_peak"]) > 0  # opposing shear
    assert float(rows["flood_polynomial"]["umax_over_c"]) <= 0.2


def test_columbia_shear_signs(columbia):
    _, _, rows = columbia
    numeric = ("nb_skewness", "mc_skewness", "nb_rogue", "mc_rogue", "delta_peak",
               "umax_over_c", "mc_skewness_se")
    f = {k: {c: float(v) for c, v in r.items() if c in numeric} for k, r in rows.items()}
    free, ebb, flood = f["no_shear"], f["ebb_polynomial"], f["flood_polynomial"]
    assert ebb["nb_skewness"] < free["nb_skewness"] < flood["nb_skewness"]
    assert ebb["mc_skewness"] < free["mc_skewness"] < flood["mc_skewness"]
    assert ebb["nb_rogue"] < free["nb_rogue"] < flood["nb_rogue"]
    # the three continuations agree on the sign of the shear effect
    for tide, sign in (("ebb", -1), ("flood", 1)):
        for m in ("polynomial", "shifted", "zero_shear"):
            assert sign * (f[f"{tide}_{m}"]["nb_skewness"] - free["nb_skewness"]) > 0


def test_columbia_spectrum_function(columbia):
    mod, _, _ = columbia
    # with the model-current cut-off 2.6 ω_p the bandwidth is that of the model-current study,
    # ν = 0.5394 (examples/model_currents.py; tests/test_spectra.py), not the paper's 0.6618
    assert abs(mod.spectrum_nu(2.6) - 0.5394) < 1e-3
    assert 0.5 * mod.K0 * mod.HS == pytest.approx(0.14)  # ε = k₀ Hs / 2, the paper's value


def test_columbia_moored_buoy_needs_the_doppler_step(columbia):
    """The same intrinsic sea seen by a moored buoy: mapped back with the Doppler step the
    flood is the truth again (narrow band, exact mapping both ways); skipping the step errs
    by more than the paper's shear effect, in the direction of the Doppler shift."""
    _, out, _ = columbia
    df = read_table(out / "moored.csv")
    row = {(r["tide"], r["analysis"].removeprefix("moored, ").split(" (")[0]): r
           for r in df.to_dict("records")}
    flood_with = row[("flood", "with the Doppler step")]
    assert abs(flood_with["error_nb"]) < 1e-6
    assert flood_with["doppler_peak"] > 0.05
    assert row[("ebb", "with the Doppler step")]["doppler_peak"] < -0.1
    assert row[("ebb", "Doppler step skipped")]["error_nb"] < -0.24
    assert row[("flood", "Doppler step skipped")]["error_nb"] > 0.13
    # on the ebb part of the intrinsic sea is swept downstream: the buoy cannot see it
    assert row[("ebb", "truth")]["blocked_share"] > 0
