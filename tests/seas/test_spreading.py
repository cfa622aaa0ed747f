"""Directional spreading: cos-2s and its moments, the maximum-entropy distribution from moments,
and 2-D spectra from and to moments."""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from scipy import integrate

from estuarywaves.records.directional_moments import from_2d
from estuarywaves.seas import spreading as sp
from support.circular_distributions import TH, wrapped_cauchy
from support.sample_paths import SAMPLE
from support.two_d_spectra import cos2s_spectrum_2d


@pytest.mark.parametrize("s", [0.0, 0.5, 1.0, 4.0, 20.0, 200.0])
def test_cos2s_normalised_with_closed_form_moments(s):
    theta1 = 1.1
    d = sp.cos2s(TH, [theta1], [s])
    assert d.shape == (1, TH.size) and np.all(d >= 0)
    a1, b1, a2, b2 = (m[0] for m in sp.moments(TH, d))
    r1, r2 = sp.cos2s_moments(s)
    # periodic quadrature: spectrally accurate for integer s; a non-integer s has a
    # kink opposite the mean (|cos|^{2s}), which limits it to about 1e-8 on this grid
    tol = 1e-10 if float(s).is_integer() else 1e-7
    assert float(np.sum(d) * (2 * np.pi / TH.size)) == pytest.approx(1.0, abs=tol)
    assert np.hypot(a1, b1) == pytest.approx(s / (s + 1), abs=tol)
    m2 = a2 * np.cos(2 * theta1) + b2 * np.sin(2 * theta1)  # signed: < 0 for s < 1
    assert m2 == pytest.approx(s * (s - 1) / ((s + 1) * (s + 2)), abs=tol)
    assert np.hypot(a2, b2) == pytest.approx(abs(m2), abs=1e-12)
    assert float(r1) == pytest.approx(s / (s + 1)) and float(r2) == pytest.approx(
        s * (s - 1) / ((s + 1) * (s + 2))
    )
    if s > 0:
        assert np.arctan2(b1, a1) == pytest.approx(theta1, abs=1e-10)
    if s > 1:
        assert np.arctan2(b2, a2) == pytest.approx(2 * theta1, abs=1e-10)


def test_cos2s_normalisation_against_scipy_quad():
    # independent integral of C(s) cos^{2s}(x/2) over one period
    for s in (0.3, 2.5, 37.0):
        val, _ = integrate.quad(lambda x, s=s: sp.cos2s(np.array([x, 0.0, 1.0]), [0.0], [s])[0, 0],
                                -np.pi, np.pi, points=[0.0])
        assert val == pytest.approx(1.0, abs=1e-9)


@pytest.mark.parametrize("s", [1.5, 4.0, 12.0, 80.0])
def test_cos2s_fit_recovers_s_from_r1_and_r2(s):
    theta1 = -2.0
    d = sp.cos2s(TH, [theta1], [s])
    a1, b1, a2, b2 = sp.moments(TH, d)
    t_r1, s_r1 = sp.cos2s_parameters(a1, b1, a2, b2, s_from="r1")
    t_r2, s_r2 = sp.cos2s_parameters(a1, b1, a2, b2, s_from="r2")
    assert s_r1[0] == pytest.approx(s, rel=1e-8)
    assert s_r2[0] == pytest.approx(s, rel=1e-7)
    assert t_r1[0] == pytest.approx(theta1, abs=1e-10) and t_r2[0] == t_r1[0]


def test_cos2s_r2_branch_and_errors():
    # r2 <= 0 (s <= 1 is ambiguous) maps to s = 1, the start of the monotonic branch
    _, s = sp.cos2s_parameters([0.3], [0.0], [-0.05], [0.0], s_from="r2")
    assert s[0] == pytest.approx(1.0)
    # the second moment is taken about the mean direction: a2 < 0 for a mean along
    # +y (2θ₁ = π) is a positive m2
    _, s = sp.cos2s_parameters([0.0], [0.8], [-0.4], [0.0], s_from="r2")
    assert s[0] == pytest.approx(4.0)
    with pytest.raises(ValueError, match="a2 and b2"):
        sp.cos2s_parameters([0.3], [0.0], s_from="r2")
    with pytest.raises(ValueError, match="s_from"):
        sp.cos2s_parameters([0.3], [0.0], s_from="r3")
    with pytest.raises(ValueError, match="s must be >= 0"):
        sp.cos2s(TH, [0.0], [-1.0])


def _mixture_moments(rng, n):
    """Moments of random mixtures of two cos-2s distributions (always realisable)."""
    out = []
    for _ in range(n):
        w = rng.uniform(0.1, 0.9)
        d = w * sp.cos2s(TH, [rng.uniform(-np.pi, np.pi)], [rng.uniform(0.5, 30)]) + (
            1 - w
        ) * sp.cos2s(TH, [rng.uniform(-np.pi, np.pi)], [rng.uniform(0.5, 30)])
        out.append([m[0] for m in sp.moments(TH, d)])
    return np.array(out).T


def test_mem_reproduces_moments_nonnegative_normalised():
    a1, b1, a2, b2 = _mixture_moments(np.random.default_rng(3), 40)
    assert sp.mem_valid(a1, b1, a2, b2).all()
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no fallback for realisable moments
        d = sp.mem(TH, a1, b1, a2, b2)
    assert d.shape == (40, TH.size)
    assert np.all(d >= 0)
    assert np.sum(d, axis=1) * (2 * np.pi / TH.size) == pytest.approx(np.ones(40), abs=1e-6)
    got = np.array(sp.moments(TH, d))
    assert np.max(np.abs(got - np.array([a1, b1, a2, b2]))) < 1e-6


def test_mem_of_geometric_moments_is_wrapped_cauchy():
    # c2 = c1² makes φ2 = 0 and the MEM the wrapped Cauchy distribution (closed form)
    rho, mu = np.array([0.2, 0.6, 0.9]), np.array([0.3, -2.0, 2.9])
    d = sp.mem(TH, rho * np.cos(mu), rho * np.sin(mu), rho**2 * np.cos(2 * mu),
               rho**2 * np.sin(2 * mu))
    expect = wrapped_cauchy(TH[None, :], rho[:, None], mu[:, None])
    assert np.max(np.abs(d - expect) / expect.max(axis=1, keepdims=True)) < 1e-12
    # zero moments: the uniform distribution
    assert sp.mem(TH, [0.0], [0.0], [0.0], [0.0]) == pytest.approx(
        np.full((1, TH.size), 1 / (2 * np.pi)), rel=1e-12
    )


def test_mem_falls_back_with_a_counted_warning():
    # row 0 realisable; row 1 r1 > 1; row 2 |c1| < 1 but no distribution has these
    # moments (a1 = 0.9 needs a2 near +0.8, not −0.9); row 3 a2 missing; row 4 a1 missing
    a1 = np.array([0.5, 1.2, 0.9, 0.5, np.nan])
    b1 = np.array([0.1, 0.0, 0.0, 0.1, 0.0])
    a2 = np.array([0.3, 0.0, -0.9, np.nan, 0.0])
    b2 = np.array([0.0, 0.0, 0.0, 0.0, 0.0])
    assert sp.mem_valid(a1, b1, a2, b2).tolist() == [True, False, False, False, False]
    with pytest.warns(sp.SpreadingWarning, match="3 of 5 frequencies used cos-2s"):
        d, fell = sp.mem(TH, a1, b1, a2, b2, return_fallback=True)
    assert fell.tolist() == [False, True, True, True, False]
    t1, s = sp.cos2s_parameters(a1[1:4], b1[1:4])
    assert d[1:4] == pytest.approx(sp.cos2s(TH, t1, s), rel=1e-12)
    assert np.isnan(d[4]).all() and np.all(np.isfinite(d[:4]))
    with pytest.warns(sp.SpreadingWarning, match="set to NaN"):
        d = sp.mem(TH, a1, b1, a2, b2, fallback=False)
    assert np.isnan(d[1:]).all() and np.isfinite(d[0]).all()


def test_mem_too_narrow_for_the_grid_falls_back():
    rho = 0.995  # wrapped Cauchy of half-width ~0.3°: far narrower than a 10° grid
    coarse = np.deg2rad(np.arange(0, 360, 10.0))
    with pytest.warns(sp.SpreadingWarning, match="1 with a peak narrower than the 36-direction"):
        sp.mem(coarse, [rho], [0.0], [rho**2], [0.0])


@pytest.mark.parametrize(
    "name, max_fraction",
    [
        # fractions measured on these files (0.1° grid): 5 of 5419, 9 of 4653,
        # 70 of 5696 and 0 of 576 finite (time, frequency) moment sets fell back
        ("41010.data_spec", 0.002),
        ("41010w2019part.txt.gz", 0.003),
        ("42098w9999.nc", 0.015),
        ("067.20201225_1200.20201225_1600.nc", 0.0),
    ],
)
def test_mem_stability_on_sample_files(name, max_fraction):
    import estuarywaves.io as eio

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ds = eio.read_spectra(SAMPLE / name)
    m = [ds[v].values.ravel() for v in ("a1", "b1", "a2", "b2")]
    fin = np.all(np.isfinite(m), axis=0)
    m = [x[fin] for x in m]
    invalid = int((~sp.mem_valid(*m)).sum())
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        d, fell = sp.mem(TH, *m, return_fallback=True)
    n = int(fell.sum())
    assert n >= invalid and n / fell.size <= max_fraction
    if n:
        assert any(f"{n} of {fell.size} frequencies" in str(w.message) for w in caught)
    assert np.all(d >= 0) and np.all(np.isfinite(d))
    ok = ~fell
    got = np.array(sp.moments(TH, d[ok]))
    # the few narrowest measured distributions are resolved to about 3e-5 on this grid
    # (measured); the others to 1e-6
    err = np.max(np.abs(got - np.array(m)[:, ok]), axis=0)
    assert err.max() < 1e-4 and np.mean(err < 1e-6) > 0.99


def test_from_moments_dispatch():
    a1, b1, a2, b2 = [0.5], [0.2], [0.1], [0.2]
    assert sp.from_moments(TH, a1, b1, a2, b2) == pytest.approx(sp.mem(TH, a1, b1, a2, b2))
    t, s = sp.cos2s_parameters(a1, b1)
    assert sp.from_moments(TH, a1, b1, method="cos2s") == pytest.approx(sp.cos2s(TH, t, s))
    with pytest.raises(ValueError, match="method"):
        sp.from_moments(TH, a1, b1, a2, b2, method="mlm")


def test_to_2d_round_trip_mem():
    two, _ = cos2s_spectrum_2d(s=3.0)
    one = from_2d(two)
    back = from_2d(sp.to_2d(one, np.arange(0.0, 360.0, 1.0)))
    assert back["efth"].values == pytest.approx(one["efth"].values, rel=1e-12)
    for v in ("a1", "b1", "a2", "b2"):  # quadrature of the MEM on a 1° grid
        assert np.max(np.abs(back[v].values - one[v].values)) < 1e-4
    with pytest.raises(ValueError, match="no b2"):
        sp.to_2d(one.drop_vars("b2"))
    with pytest.raises(ValueError, match="expected degrees"):
        from_2d(two.assign_coords(dir=("dir", two.dir.values, {"units": "rad"})))
