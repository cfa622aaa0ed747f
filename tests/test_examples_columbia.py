"""The Columbia River reconstruction and the campaign walkthrough, run in their quick modes."""

from __future__ import annotations

import csv
import importlib.util
import json
import pathlib
import sys

import numpy as np
import pytest

EXAMPLES = pathlib.Path(__file__).resolve().parent.parent / "examples"


def _load(name: str):
    spec = importlib.util.spec_from_file_location(f"_example_{name}", EXAMPLES / f"{name}.py")
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = mod
    spec.loader.exec_module(mod)
    return mod


@pytest.fixture(scope="module")
def columbia(tmp_path_factory):
    out = tmp_path_factory.mktemp("columbia")
    mod = _load("columbia_river_reconstruction")
    assert mod.main(["--quick", "--output", str(out), "--workers", "2"]) == 0
    with open(out / "results.csv", encoding="utf-8") as fh:
        rows = {r["profile"]: r for r in csv.DictReader(fh)}
    return mod, out, rows


def test_columbia_outputs_exist_and_are_labelled(columbia):
    _, out, _ = columbia
    for name in ("fig_profiles.png", "fig_delta.png", "fig_skewness.png",
                 "fig_crest_exceedance.png"):
        assert (out / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "RECONSTRUCTION" in (out / "summary.md").read_text(encoding="utf-8")
    prov = json.loads((out / "provenance.json").read_text(encoding="utf-8"))
    assert "RECONSTRUCTION" in prov["label"]
    assert prov["seed"] == 2017 and prov["version"]
    assert not list(out.glob(".*.tmp"))


def test_columbia_reconstruction_matches_stated_inputs(columbia):
    _, out, rows = columbia
    prov = json.loads((out / "provenance.json").read_text(encoding="utf-8"))
    assert abs(prov["parameters"]["nu"] - 0.66) < 0.01
    ebb = rows["ebb_polynomial"]
    assert float(ebb["delta_peak"]) < 0  # following shear
    assert abs(abs(float(ebb["delta_peak"])) - 0.095) < 0.05 * 0.095
    assert abs(float(ebb["umax_over_c"]) - 0.2) < 0.01
    assert float(rows["flood_polynomial"]["delta_peak"]) > 0  # opposing shear
    assert float(rows["flood_polynomial"]["umax_over_c"]) <= 0.2


def test_columbia_shear_signs(columbia):
    _, _, rows = columbia
    f = {k: {c: float(v) for c, v in r.items()
             if c not in ("profile", "tide", "method", "omission_flag")}
         for k, r in rows.items()}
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
    assert abs(mod.spectrum_nu(2.6) - 0.54) < 0.01  # the model-current cut-off is too narrow
    assert 0.5 * mod.K0 * mod.HS == pytest.approx(0.14)


def test_walkthrough_runs_and_is_consistent(tmp_path):
    mod = _load("campaign_walkthrough")
    res = mod.main(["--output", str(tmp_path), "--realisations", "4", "--duration", "100"])
    assert (tmp_path / "walkthrough_profiles.png").read_bytes()[:4] == b"\x89PNG"
    assert res["fit_r2"] > 0.9
    results = res["results"]
    assert results[0].profile == "no_shear" and results[0].kp_shift == 0.0
    free = results[0]
    for r in results[1:]:
        assert np.isfinite(r.mc_skewness)
        # shorter peak wave (opposing shear) <-> larger narrow-band skewness, and vice versa
        if abs(r.kp_shift) > 5e-3:
            assert np.sign(r.nb_skewness - free.nb_skewness) == np.sign(r.kp_shift)
    for ex in res["continuations"].values():
        assert float(ex.profile.U(np.array(0.0))) == pytest.approx(0.0, abs=1e-12)
