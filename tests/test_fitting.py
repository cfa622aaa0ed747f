"""JONSWAP fits: recovery from noisy synthetic spectra, flags, and fits to real spectra."""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest

import estuarywaves.io as eio
from estuarywaves import spectra
from estuarywaves.fitting import FIT_FLAGS, PARAMETERS, fit_jonswap, fit_jonswap_1d, jonswap_f

SAMPLE = Path(__file__).resolve().parents[1] / "sample_data"
F = np.arange(0.025, 0.5801, 0.005)
TRUE = {"hs": 1.8, "fp": 0.09, "gamma": 3.3, "sigma_a": 0.07, "sigma_b": 0.09}


def test_jonswap_f_matches_engine_spectrum():
    e = jonswap_f(F, **TRUE)
    s = spectra.jonswap(2 * np.pi * F, TRUE["hs"], 2 * np.pi * TRUE["fp"])
    np.testing.assert_allclose(e, 2 * np.pi * s)
    m0 = np.sum(0.5 * (e[1:] + e[:-1]) * np.diff(F))
    assert 4 * np.sqrt(m0) == pytest.approx(TRUE["hs"], rel=1e-12)
    assert F[np.argmax(e)] == pytest.approx(TRUE["fp"])


def test_recovers_parameters_within_reported_uncertainty():
    clean = jonswap_f(F, **TRUE)
    rng = np.random.default_rng(20240501)
    n = 40
    inside = dict.fromkeys(PARAMETERS, 0)
    for _ in range(n):
        obs = clean + rng.normal(0.0, 0.03 * clean.max(), F.size)
        r = fit_jonswap_1d(F, obs)
        assert r.ok and r.r2 > 0.95
        for p in PARAMETERS:
            assert np.isfinite(r.std[p]) and r.std[p] > 0
            inside[p] += abs(r.params[p] - TRUE[p]) <= 2.0 * r.std[p]
    # a 2-sigma interval should cover the truth ~95 % of the time
    for p in PARAMETERS:
        assert inside[p] >= 0.85 * n, (p, inside[p])
    # and the uncertainty is small enough to mean something
    assert r.std["hs"] < 0.05 * TRUE["hs"]
    assert r.std["fp"] < 0.02 * TRUE["fp"]


def test_reported_uncertainty_matches_scatter():
    clean = jonswap_f(F, **TRUE)
    rng = np.random.default_rng(7)
    est, std = [], []
    for _ in range(30):
        r = fit_jonswap_1d(F, clean + rng.normal(0.0, 0.03 * clean.max(), F.size))
        est.append(r.params["gamma"])
        std.append(r.std["gamma"])
    ratio = np.std(est) / np.median(std)
    assert 0.6 < ratio < 1.6


def test_nan_bins_and_band():
    obs = jonswap_f(F, **TRUE)
    obs[[3, 20, 30, 31]] = np.nan
    r = fit_jonswap_1d(F, obs, band=(0.04, 0.4))
    assert r.ok
    for p in PARAMETERS:
        assert r.params[p] == pytest.approx(TRUE[p], rel=2e-3 if p != "hs" else 0.05)
    assert r.n_bins == int(np.sum((F >= 0.04) & (F <= 0.4))) - 4


def test_flags_spectra_no_jonswap_fits():
    two = jonswap_f(F, 1.0, 0.06, 7.0) + jonswap_f(F, 1.0, 0.2, 7.0)  # swell + wind sea
    r = fit_jonswap_1d(F, two)
    assert not r.ok and "poor_fit" in r.flag_names()
    few = np.full(F.size, np.nan)
    few[10:14] = 1.0
    r = fit_jonswap_1d(F, few)
    assert r.flag == FIT_FLAGS["too_few_bins"] and np.isnan(r.params["hs"])
    r = fit_jonswap_1d(F, np.zeros(F.size))
    assert r.flag == FIT_FLAGS["no_energy"]
    flat = np.ones(F.size) + np.random.default_rng(0).normal(0, 0.05, F.size)
    assert not fit_jonswap_1d(F, flat).ok


def test_bad_arguments():
    with pytest.raises(ValueError, match="strictly increasing"):
        fit_jonswap_1d(F[::-1], jonswap_f(F, **TRUE))
    with pytest.raises(ValueError, match="band"):
        fit_jonswap_1d(F, jonswap_f(F, **TRUE), band=(0.9, 1.0))


def test_fits_real_cdip_spectra(tmp_path):
    ds = eio.read_spectra(SAMPLE / "cdip.036.c1.20200210.180000_first10days.nc")
    ds = ds.isel(time=slice(0, None, 20))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        fit = fit_jonswap(ds, band=(0.03, 0.35))
    assert fit.sizes == {"time": 24, "freq": 64}
    assert set(PARAMETERS) <= set(fit.data_vars)
    ok = fit["ok"].values
    # a mixed swell / wind-sea site in winter: many single 30-min spectra are bimodal or noisy
    assert ok.mean() > 0.6
    assert fit.attrs["n_poor_fit"] == int((~ok).sum())
    assert float(fit["r2"].where(fit.ok).median()) > 0.85
    assert fit.attrs["n_ok"] == int(ok.sum())
    # an accepted fit carries most of the band's energy near the measured peak
    hm0 = eio.hm0(ds).values
    assert np.all(np.abs(fit["hs"].values[ok] / hm0[ok] - 1) < 0.3)
    peak = ds.freq.values[np.nanargmax(ds.efth.values, axis=1)]
    assert np.median(np.abs(fit["fp"].values[ok] / peak[ok] - 1)) < 0.1
    assert np.isnan(fit["efth_fit"].sel(freq=0.5).values).all()  # outside the band

    from estuarywaves.fit_plots import plot_fit_summary

    png = tmp_path / "fit.png"
    fig = plot_fit_summary(ds, fit, png)
    assert png.stat().st_size > 10_000 and len(fig.axes) == 4


def test_fits_real_ndbc_spectra():
    ds = eio.read_spectra(SAMPLE / "ndbc_swden_data.txt").isel(time=slice(0, None, 31))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        fit = fit_jonswap(ds, band=(0.03, 0.4))
    assert fit["ok"].mean() > 0.7
    assert float(fit["r2"].median()) > 0.85
