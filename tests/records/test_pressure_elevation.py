"""Elevation from pressure: a linear sea turned into pressure with the exact K_p and back."""

from __future__ import annotations

import numpy as np
import pytest

from estuarywaves.physics.pressure_transfer import (
    doppler_wavenumber,
    pressure_cutoff,
    pressure_response,
)
from estuarywaves.records.pressure_elevation import pressure_to_elevation

RHO, G = 1025.0, 9.81


def _linear_sea(depth, sensor_height, *, current=0.0, fs=2.0, duration=3600.0, seed=1,
                f_hi=0.2, hs=1.2, tide=0.0):
    """A linear sea (Gaussian spectrum at 0.12 Hz) and the pressure it gives, exactly."""
    rng = np.random.default_rng(seed)
    t = np.arange(int(duration * fs)) / fs
    f = np.linspace(0.05, f_hi, 160)
    s = np.exp(-0.5 * ((f - 0.12) / 0.03) ** 2)
    a = np.sqrt(2 * s * (f[1] - f[0]))
    a *= (hs / 4) / np.sqrt(np.sum(a**2) / 2)
    w = 2 * np.pi * f
    phase = rng.uniform(0, 2 * np.pi, f.size)
    c = np.cos(w[:, None] * t[None, :] + phase[:, None])
    eta = (a[:, None] * c).sum(0)
    level = tide * np.sin(2 * np.pi * t / 44712.0)
    if tide:  # the transfer function of the instantaneous depth, every 60 s
        kp = np.empty((f.size, t.size))
        for i0 in range(0, t.size, int(60 * fs)):
            sl = slice(i0, i0 + int(60 * fs))
            hh = depth + float(level[sl].mean())
            kk = doppler_wavenumber(w, hh, current=current)
            kp[:, sl] = pressure_response(kk, sensor_height - hh, hh)[:, None]
    else:
        k = doppler_wavenumber(w, depth, current=current)
        kp = pressure_response(k, sensor_height - depth, depth)[:, None]
    p = RHO * G * ((depth - sensor_height) + level + (kp * a[:, None] * c).sum(0))
    return t, eta, p, fs


def _block_residual(res, err):
    """The error of each block with its own least-squares line removed (the detrend)."""
    out = []
    for s, e in zip(res.block_start, res.block_stop, strict=True):
        d = err[s:e]
        ok = np.isfinite(d)
        x = np.arange(d.size)
        out.append(d[ok] - np.polyval(np.polyfit(x[ok], d[ok], 1), x[ok]))
    return np.concatenate(out)


@pytest.mark.parametrize("current", [0.0, 0.7, -0.4])
def test_linear_sea_recovered_below_the_cutoff(current):
    h, zb = 12.0, 0.5
    t, eta, p, fs = _linear_sea(h, zb, current=current)
    res = pressure_to_elevation(p, fs, sensor_height=zb, current=current)
    assert res.block_depth == pytest.approx(h, abs=2e-3)  # the mean head plus the height
    sigma = eta.std()
    d = _block_residual(res, res.eta - eta)
    assert np.sqrt(np.mean(d**2)) < 5e-4 * sigma
    assert np.max(np.abs(d)) < 5e-3 * sigma
    # ignoring the current would be visible
    if current != 0.0:
        wrong = pressure_to_elevation(p, fs, sensor_height=zb, current=0.0)
        dw = _block_residual(wrong, wrong.eta - eta)
        assert np.sqrt(np.mean(dw**2)) > 10 * np.sqrt(np.mean(d**2))


def test_tide_is_removed_and_depth_follows_it():
    h, zb = 9.0, 0.3
    t, eta, p, fs = _linear_sea(h, zb, tide=1.5, duration=7200.0)
    res = pressure_to_elevation(p, fs, sensor_height=zb)
    # block depth = mean head + sensor height, which follows the tide
    for s, e, d in zip(res.block_start, res.block_stop, res.block_depth, strict=True):
        expect = h + 1.5 * np.mean(np.sin(2 * np.pi * t[s:e] / 44712.0))
        assert d == pytest.approx(expect, abs=3e-3)
    # the conversion holds each block's depth: what is left is the depth's change within a
    # block (up to 0.13 m in 10 min here, 0.5 % of K_p) and the tide's curvature
    ok = np.isfinite(res.eta)
    err = np.sqrt(np.mean((res.eta[ok] - eta[ok]) ** 2))
    assert err < 0.01 * eta.std()
    # holding the mean depth instead misses the tide's effect on K_p (about 10 % at 1.5 m)
    fixed = pressure_to_elevation(p, fs, sensor_height=zb, depth=h)
    assert np.sqrt(np.mean((fixed.eta[ok] - eta[ok]) ** 2)) > 3 * err


def test_nothing_above_the_cutoff():
    h, zb = 12.0, 0.5
    # a sea reaching past the cut-off
    t, eta, p, fs = _linear_sea(h, zb, f_hi=0.4)
    res = pressure_to_elevation(p, fs, sensor_height=zb, max_gain=5.0)
    wc, _ = pressure_cutoff(zb - float(res.block_depth[1]), float(res.block_depth[1]), 5.0)
    assert res.block_cutoff_hz[1] == pytest.approx(wc / (2 * np.pi), rel=1e-12)
    s, e = res.block_start[1], res.block_stop[1]
    spec = np.abs(np.fft.rfft(res.eta[s:e])) ** 2
    f = np.fft.rfftfreq(e - s, 1 / fs)
    above = f > res.block_cutoff_hz[1] * 1.05  # leakage of the block's own edges aside
    assert spec[above].sum() < 1e-3 * spec.sum()
    # a higher gain reaches higher frequencies
    res20 = pressure_to_elevation(p, fs, sensor_height=zb, max_gain=20.0)
    assert np.all(res20.block_cutoff_hz > res.block_cutoff_hz)


def test_gaps_split_runs_and_ends_are_counted():
    h, zb = 12.0, 0.5
    t, eta, p, fs = _linear_sea(h, zb, duration=1800.0)
    p = p.copy()
    p[1000:1010] = np.nan  # a 5-s gap
    p[-50:] = np.nan
    res = pressure_to_elevation(p, fs, sensor_height=zb, edge_s=60.0)
    assert np.all(np.isnan(res.eta[1000:1010]))
    assert res.n_edge == 4 * 120  # two runs, 60 s at each end, 2 Hz
    assert np.isnan(res.eta[:120]).all() and np.isfinite(res.eta[120:880]).all()


@pytest.mark.parametrize("kwargs, match", [
    ({"sensor_height": -1.0}, "sensor_height"),
    ({"sensor_height": 0.5, "depth": 0.2}, "depth"),
    ({"sensor_height": 0.5, "block_s": 0.0}, "block_s"),
    ({"sensor_height": 0.5, "max_gain": 1.0}, "max_gain"),
])
def test_bad_parameters_are_named(kwargs, match):
    with pytest.raises(ValueError, match=match):
        pressure_to_elevation(np.full(4000, 1e5), 2.0, **kwargs)


def test_sensor_out_of_the_water_is_an_error():
    with pytest.raises(ValueError, match="above the surface"):
        pressure_to_elevation(np.zeros(4000), 2.0, sensor_height=0.5)
