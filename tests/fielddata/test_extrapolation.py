"""Surface extrapolation of measured profiles: known profiles, closed forms, real ADCP data."""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest

import estuarywaves.io as eio
from estuarywaves.fielddata import extrapolate, extrapolation
from estuarywaves.fielddata import extrapolation as ex
from estuarywaves.fielddata.pairing import along_wave_profile
from estuarywaves.physics import profiles
from estuarywaves.physics.profiles import measured

SAMPLE = Path(__file__).resolve().parents[2] / "sample_data"
G = 9.81
Z = -np.arange(1.35, 25.01, 0.5)  # ADCP-like bins below 1.35 m, as in the paper
COEF = [0.9, 0.11, 0.012, 6e-4, 1.5e-5, 2e-7, 1.2e-9, 3e-12]  # a degree-7 polynomial in z


def poly(z):
    return np.polynomial.polynomial.polyval(z, COEF)


def test_polynomial_recovers_polynomial_profile():
    r = ex.polynomial(Z, poly(Z))
    assert r.method == "polynomial" and r.degree == 7
    zz = np.linspace(Z.min(), 0.0, 201)
    np.testing.assert_allclose(r.profile.U(zz), poly(zz) - poly(0.0), atol=1e-9)
    np.testing.assert_allclose(
        r.profile.dU(zz),
        np.polynomial.polynomial.polyval(zz, np.polynomial.polynomial.polyder(COEF)),
        atol=1e-9,
    )
    assert r.surface_current == pytest.approx(poly(0.0), abs=1e-9)
    assert r.profile.U(np.array(0.0)) == pytest.approx(0.0, abs=1e-12)
    assert r.z_top == pytest.approx(-1.35)


def test_linear_profile_closed_forms():
    shear = 0.03
    omega = np.array([2.0, 3.0, 4.0])  # deep enough that e^{2k z_bottom} is negligible
    k = omega**2 / G
    for method in ex.METHODS:
        r = ex.extrapolate(Z, shear * Z + 0.4, method, omega=omega)
        np.testing.assert_allclose(r.profile.U(np.array(0.0)), 0.0, atol=1e-12)
        if method == "zero_shear":
            continue
        # δ(k) = sqrt(k/g) ∫ S e^{2kz} dz = S / (2 sqrt(g k)); F = 1 - exp(2 k z_top)
        np.testing.assert_allclose(r.delta_k, shear / (2 * np.sqrt(G * k)), rtol=1e-6)
        np.testing.assert_allclose(r.delta_omega, 2 * r.delta_k, rtol=1e-12)
    p = ex.polynomial(Z, shear * Z, omega=omega)
    np.testing.assert_allclose(p.shear_fraction_above, 1 - np.exp(2 * k * -1.35), rtol=1e-6)
    s = ex.shifted(Z, shear * Z, omega=omega)
    np.testing.assert_allclose(s.shear_fraction_above, 1 - np.exp(2 * k * -1.35), rtol=1e-6)
    # zero shear: nothing above the shallowest bin (exact kink), so δ drops by exp(2 k z_top)
    z0 = ex.zero_shear(Z, shear * Z, taper=0.0, omega=omega)
    np.testing.assert_allclose(z0.shear_fraction_above, 0.0, atol=1e-12)
    np.testing.assert_allclose(z0.delta_k, p.delta_k * np.exp(2 * k * -1.35), rtol=1e-5)


def test_shifted_profile_moves_samples_to_the_surface():
    u = poly(Z)
    r = ex.shifted(Z, u)
    # U_new(z) = u(z + z_top) - u(z_top)
    np.testing.assert_allclose(r.profile.U(Z - Z[0]), u - u[0], atol=1e-12)
    assert r.surface_current == pytest.approx(u[0])


def test_zero_shear_is_constant_above_the_top_bin():
    u = poly(Z)
    r = ex.zero_shear(Z, u, taper=0.0)
    zz = np.linspace(-1.35, 0.0, 50)
    np.testing.assert_allclose(r.profile.U(zz), 0.0, atol=1e-12)
    np.testing.assert_allclose(r.profile.dU(zz[1:]), 0.0)
    assert r.surface_current == pytest.approx(u[0])
    # the measured part is kept exactly at the bins
    np.testing.assert_allclose(r.profile.U(Z), u - u[0], atol=1e-12)
    # with the default taper the shear is continuous and vanishes at the surface
    t = ex.zero_shear(Z, u)
    assert t.profile.dU(np.array(-1.35)) == pytest.approx(
        float(np.polyval(np.polynomial.polynomial.polyder(COEF)[::-1], -1.35)), rel=1e-6
    )
    assert t.profile.dU(np.array(0.0)) == 0.0
    ztap = np.linspace(-1.35, -1.1, 30)
    assert np.all(np.abs(np.diff(t.profile.dU(ztap))) < 0.01)


@pytest.mark.parametrize(("slope", "curvature"), [(0.037, -0.013), (-0.21, 0.4), (0.0, 0.05)])
def test_zero_shear_taper_is_the_hermite_blend(slope, curvature):
    """The taper layer's ``U, U', U''`` against the class docstring's polynomials, and
    ``U' = U'' = 0`` exactly from the layer's top up (the surface included)."""
    base = profiles.exponential(0.3, 0.0)
    taper, z_top = 0.7, -1.35
    prof = ex.ZeroSurfaceShearProfile(base, z_top, taper)
    object.__setattr__(prof, "_top_cache", (slope, curvature, 0.25))
    z = np.linspace(z_top, 0.0, 401)[1:]  # above the top bin (the base's own below)
    xi = np.clip((z - z_top) / taper, 0.0, 1.0)
    s, qt = slope, curvature * taper
    du = s * (1 - 3 * xi**2 + 2 * xi**3) + qt * (xi - 2 * xi**2 + xi**3)
    d2u = (s * (6 * xi**2 - 6 * xi) + qt * (1 - 4 * xi + 3 * xi**2)) / taper
    u = 0.25 + taper * (s * (xi - xi**3 + xi**4 / 2) + qt * (xi**2 / 2 - 2 * xi**3 / 3
                                                             + xi**4 / 4))
    got = prof.derivatives(z)
    for value, expected in zip(got, (u, du, d2u), strict=True):
        np.testing.assert_allclose(value, expected, rtol=0, atol=1e-14)
    above = z >= z_top + taper
    assert above.sum() > 100
    assert np.all(got[1][above] == 0.0) and np.all(got[2][above] == 0.0)
    assert np.all(got[0][above] == got[0][-1])


def test_methods_differ_as_expected():
    # opposing shear strongest near the top: U' grows towards the surface
    u = 0.8 * np.exp(Z / 4.0)
    res = ex.compare_methods(Z, u, omega=np.array([0.6, 1.0, 1.5]))
    d = {m: r.delta_k for m, r in res.items()}
    # zero shear drops the strong near-surface shear: smallest δ; shifting up puts the
    # shallowest measured shear at the surface; the polynomial continues the growth: largest δ
    assert np.all(d["zero_shear"] < d["shifted"])
    assert np.all(d["shifted"] < d["polynomial"])
    assert np.all(res["polynomial"].shear_fraction_above > res["zero_shear"].shear_fraction_above)
    # the polynomial follows the exponential above the top bin (smooth continuation)
    zz = np.linspace(-1.35, 0.0, 20)
    exact = 0.8 * np.exp(zz / 4.0) - 0.8
    assert np.max(np.abs(res["polynomial"].profile.U(zz) - exact)) < 3e-3
    assert np.max(np.abs(res["zero_shear"].profile.U(zz) - exact)) > 0.05


def test_few_bins_lower_the_degree():
    z = -np.arange(1.5, 7.0, 1.0)  # 6 bins
    with pytest.warns(RuntimeWarning, match="degree lowered from 7 to 2"):
        r = ex.polynomial(z, 0.1 * z + 0.01 * z**2)
    assert r.degree == 2
    zz = np.linspace(z.min(), 0, 30)
    np.testing.assert_allclose(r.profile.U(zz), 0.1 * zz + 0.01 * zz**2, atol=1e-12)


def test_bad_profiles():
    with pytest.raises(ValueError, match="all NaN"):
        ex.polynomial(Z, np.full(Z.size, np.nan))
    with pytest.raises(ValueError, match="below the surface"):
        ex.shifted(-Z, Z)
    with pytest.raises(ValueError, match="at least 4"):
        ex.zero_shear(Z[:3], Z[:3])
    u = poly(Z)
    u[[2, 5]] = np.nan
    with pytest.warns(RuntimeWarning, match="2 of 48 bins are NaN"):
        ex.polynomial(Z, u)
    with pytest.raises(ValueError, match="method must be one of"):
        ex.extrapolate(Z, poly(Z), "cubic")


def test_real_cmar_profile():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ds = eio.read_adcp(
            SAMPLE / "2019-01-17_Long_Beach.txt",
            instrument_height=0.5,
            first_bin_range=1.0,
            bin_size=1.0,
        )
    z, u = along_wave_profile(ds, 500, wave_dir_from=225.0)
    assert 20 <= z.size <= 26 and np.all(np.diff(z) > 0)
    res = ex.compare_methods(z, u, omega=2 * np.pi * np.array([0.08, 0.12]))
    for m, r in res.items():
        assert r.z_top == pytest.approx(z[-1])
        assert r.profile.U(np.array(0.0)) == pytest.approx(0.0, abs=1e-12), m
        assert np.all(np.isfinite(r.delta_k)) and np.all(np.abs(r.delta_k) < 0.2)
        assert isinstance(r.profile, profiles.Profile)
    assert res["polynomial"].degree == 7
    exact = ex.zero_shear(z, u, taper=0.0, omega=[0.5])
    assert exact.shear_fraction_above[0] == pytest.approx(0.0, abs=1e-12)


@pytest.mark.parametrize("method", ["polynomial", "shifted", "zero_shear"])
def test_continued_is_the_extrapolation_without_diagnostics(method) -> None:
    rng = np.random.default_rng(1)
    z = np.linspace(-20.0, -4.0, 17)
    u = 0.4 * np.exp(z / 8.0) + 0.02 * rng.standard_normal(z.size)
    kw = {"degree": 5} if method == "polynomial" else {"smoothing": z.size * 1e-4}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        full = ex.extrapolate(z, u, method, **kw)
    raw = ex.continued(z, u, method, **kw)
    zz = np.linspace(-30.0, 0.0, 301)
    np.testing.assert_array_equal(np.asarray(raw.U(zz)) - full.surface_current,
                                  full.profile.U(zz))
    np.testing.assert_array_equal(raw.d2U(zz), full.profile.d2U(zz))


@pytest.mark.parametrize("method", ["polynomial", "shifted", "zero_shear"])
def test_combined_continuations_are_the_combination_of_their_values(method) -> None:
    """Σ w_b U_b of continuations of noisy copies of one profile (different smoothing knots and
    tail lengths) is one continuation whose U, U', U'' are the combination, to round-off."""
    rng = np.random.default_rng(2)
    z = np.linspace(-20.0, -4.0, 17)
    u0 = 0.4 * np.exp(z / 8.0)
    kw = {"degree": 5} if method == "polynomial" else {"smoothing": z.size * 1e-4}
    parts = [ex.continued(z, u0 + 0.03 * rng.standard_normal(z.size), method, **kw)
             for _ in range(12)]
    w = rng.standard_normal(12)
    comb = ex.combine_continued(parts, w)
    zz = np.linspace(-40.0, 0.0, 801)
    for name in ("U", "dU", "d2U"):
        want = sum(wi * np.asarray(getattr(p, name)(zz)) for wi, p in zip(w, parts, strict=True))
        np.testing.assert_allclose(getattr(comb, name)(zz), want, rtol=1e-10,
                                   atol=1e-12 * np.abs(want).max())


def test_continuations_differ_where_they_should():
    # a linear profile measured from −10 m to −2 m: U = 0.3 + 0.05 z
    z = np.linspace(-10.0, -2.0, 9)
    u = 0.3 + 0.05 * z
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        poly = extrapolate(z, u, "polynomial", degree=1)
        shift = extrapolate(z, u, "shifted")
        flat = extrapolate(z, u, "zero_shear", taper=0.0)
    for e in (poly, shift, flat):
        assert e.z_top == -2.0
        assert e.profile.U(0.0) == pytest.approx(0.0, abs=1e-12)
    # polynomial: the line continued to the surface
    assert poly.surface_current == pytest.approx(0.3, abs=1e-9)
    assert poly.profile.dU(0.0) == pytest.approx(0.05, rel=1e-6)
    # shifted: the top bin's value moved to z = 0, the shear kept
    assert shift.surface_current == pytest.approx(0.2, abs=1e-9)
    assert shift.profile.dU(0.0) == pytest.approx(0.05, rel=1e-6)
    assert shift.profile.U(-3.0) == pytest.approx(-0.15, abs=1e-9)
    # zero shear: the top bin's value held constant above it
    assert flat.surface_current == pytest.approx(0.2, abs=1e-9)
    assert flat.profile.dU(0.0) == pytest.approx(0.0, abs=1e-12)
    assert flat.profile.U(-1.0) == pytest.approx(0.0, abs=1e-9)
    assert flat.profile.U(-4.0) == pytest.approx(-0.1, abs=1e-9)


def _copies(rows: int, seed: int):
    z = np.linspace(-24.0, -5.0, 20)
    u = -0.4 * np.exp(z / 8.0) + 0.05
    rng = np.random.default_rng(seed)
    return z, u + 0.02 * rng.standard_normal((rows, z.size))


@pytest.mark.parametrize(("method", "smoothing"), [("zero_shear", 20 * 0.01**2),
                                                   ("zero_shear", 0.0), ("shifted", 0.002)])
def test_continued_many_is_continued_row_by_row(method: str, smoothing: float,
                                                monkeypatch) -> None:
    """Every row's profile, its slope and curvature (above and below the bins, and across the
    taper layer) and its tail length are those of :func:`continued` to round-off, on noisy
    copies where the shape-preserving limiter works on most rows."""
    z, us = _copies(40, 3)
    limited = []
    real = measured._shape_preserving

    def counting(*args):
        fit, n = real(*args)
        limited.append(n)
        return fit, n

    monkeypatch.setattr(measured, "_shape_preserving", counting)
    one = [extrapolation.continued(z, row, method, smoothing=smoothing) for row in us]
    many = extrapolation.continued_many(z, us, method, smoothing=smoothing)
    assert sum(n > 0 for n in limited) >= 20
    zs = np.linspace(-30.0, 0.0, 301) if method == "zero_shear" else np.linspace(-12, 0, 301)
    for a, b in zip(one, many, strict=True):
        inner_a = a.base if method == "zero_shear" else a
        inner_b = b.base if method == "zero_shear" else b
        assert inner_a.taper == inner_b.taper
        for f in ("U", "dU", "d2U"):
            np.testing.assert_allclose(getattr(b, f)(zs), getattr(a, f)(zs), rtol=0,
                                       atol=1e-12)


def test_continued_many_of_a_polynomial_is_row_by_row() -> None:
    z, us = _copies(3, 4)
    one = [extrapolation.continued(z, row, "polynomial", degree=5) for row in us]
    many = extrapolation.continued_many(z, us, "polynomial", degree=5)
    zs = np.linspace(-30.0, 0.0, 50)
    for a, b in zip(one, many, strict=True):
        np.testing.assert_array_equal(a.U(zs), b.U(zs))
