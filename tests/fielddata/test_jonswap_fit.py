"""JONSWAP fits: recovery from noisy synthetic spectra, flags, and fits to real spectra."""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest

import estuarywaves.io as eio
from estuarywaves.fielddata.jonswap_fit import (
    FIT_FLAGS,
    PARAMETERS,
    fit_jonswap,
    fit_jonswap_1d,
    flag_legend,
    jonswap_f,
    jonswap_f_jacobian,
)
from estuarywaves.seas import spectra

SAMPLE = Path(__file__).resolve().parents[2] / "sample_data"
F = np.arange(0.025, 0.5801, 0.005)
TRUE = {"hs": 1.8, "fp": 0.09, "gamma": 3.3, "sigma_a": 0.07, "sigma_b": 0.09}


def test_jonswap_f_matches_engine_spectrum():
    e = jonswap_f(F, **TRUE)
    s = spectra.jonswap(2 * np.pi * F, TRUE["hs"], 2 * np.pi * TRUE["fp"])
    np.testing.assert_allclose(e, 2 * np.pi * s)
    m0 = np.sum(0.5 * (e[1:] + e[:-1]) * np.diff(F))
    assert 4 * np.sqrt(m0) == pytest.approx(TRUE["hs"], rel=1e-12)
    assert F[np.argmax(e)] == pytest.approx(TRUE["fp"])


@pytest.mark.parametrize("params", [(2.1, 0.1, 3.3, 0.07, 0.09), (0.6, 0.23, 1.4, 0.11, 0.05),
                                    (4.0, 0.071, 7.0, 0.05, 0.13)])
def test_jonswap_f_jacobian_matches_central_differences(params):
    """Every column of the closed-form Jacobian against a central difference of
    ``jonswap_f`` (relative step 1e-6: truncation about 1e-12, round-off about 1e-10)."""
    f = np.linspace(0.04, 0.45, 64)
    jac = jonswap_f_jacobian(f, *params)
    assert jac.shape == (f.size, 5)
    scale = np.max(np.abs(jonswap_f(f, *params)))
    for j in range(5):
        h = 1e-6 * params[j]
        up, down = list(params), list(params)
        up[j] += h
        down[j] -= h
        fd = (jonswap_f(f, *up) - jonswap_f(f, *down)) / (2 * h)
        np.testing.assert_allclose(jac[:, j] * params[j], fd * params[j], rtol=0,
                                   atol=1e-7 * scale, err_msg=f"parameter {j}")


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


def test_fits_at_a_shape_bound_are_not_ok():
    # a peak far narrower than gamma = 20 allows: gamma ends on its bound
    narrow = jonswap_f(F, 1.5, 0.1, 40.0)
    r = fit_jonswap_1d(F, narrow)
    assert r.params["gamma"] == pytest.approx(20.0)
    assert "shape_at_bound" in r.flag_names() and "at_bound" in r.flag_names()
    assert not r.ok


def test_real_fit_at_gamma_bound_with_large_m0_error_is_flagged():
    # CDIP 036, 2020-02-12 05:00: r2 = 0.91, but gamma ends on 20 and the fit misses
    # 23 % of the band's m0 (such fits used to be reported ok)
    ds = eio.read_spectra(SAMPLE / "cdip.036.c1.20200210.180000_first10days.nc")
    f, e = ds.freq.values, ds.efth.values[70]
    r = fit_jonswap_1d(f, e, band=(0.04, 0.45))
    # "on its bound" as the fit decides it: within 1e-4 of the bounds' span (1 to 20)
    assert r.r2 > 0.9 and r.params["gamma"] == pytest.approx(20.0, abs=1e-4 * 19.0)
    assert r.m0_rel_error == pytest.approx(-0.23, abs=0.01)
    assert {"shape_at_bound", "m0_mismatch"} <= set(r.flag_names())
    assert not r.ok
    assert any("m0 error -23.0%" in m for m in r.messages)
    r = fit_jonswap_1d(f, e, band=(0.04, 0.45), max_m0_error=0.3)
    assert "m0_mismatch" not in r.flag_names()


def test_flag_legend_lists_every_bit():
    legend = flag_legend().splitlines()
    assert len(legend) == len(FIT_FLAGS)
    for (name, bit), line in zip(FIT_FLAGS.items(), legend, strict=True):
        assert line.split()[:2] == [str(bit), f"{name}:"]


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
    # a mixed swell / wind-sea site in winter: many single 30-min spectra are bimodal or
    # noisy, and many fits that follow the peak miss the band's energy by > 20 %
    assert 0.3 < ok.mean() < 0.7
    flags = fit["flag"].values
    fatal = sum(v for k, v in FIT_FLAGS.items() if k != "at_bound")
    assert np.array_equal(ok, (flags & fatal) == 0)
    assert fit.attrs["n_m0_mismatch"] > 0
    assert np.all(np.abs(fit["m0_rel_error"].values[ok]) <= 0.2)
    assert np.all(fit["gamma"].values[ok] < 20.0)
    # a sigma on its bound alone (flag 8) leaves a fit usable
    assert np.any(ok & (flags == FIT_FLAGS["at_bound"]))
    assert float(fit["r2"].where(fit.ok).median()) > 0.85
    assert fit.attrs["n_ok"] == int(ok.sum())
    # an accepted fit carries most of the band's energy near the measured peak
    hm0 = eio.hm0(ds).values
    assert np.all(np.abs(fit["hs"].values[ok] / hm0[ok] - 1) < 0.3)
    peak = ds.freq.values[np.nanargmax(ds.efth.values, axis=1)]
    assert np.median(np.abs(fit["fp"].values[ok] / peak[ok] - 1)) < 0.1
    assert np.isnan(fit["efth_fit"].sel(freq=0.5).values).all()  # outside the band

    from estuarywaves.plotting.fits import plot_fit_summary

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
