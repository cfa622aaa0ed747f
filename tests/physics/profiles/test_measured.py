"""Fits of sampled current profiles: accuracy, tapered tail, bounded shape, bad input and
departure warnings."""

from __future__ import annotations

import numpy as np
import pytest

from estuarywaves.physics import profiles as P
from estuarywaves.physics.profiles import measured
from support.profile_samples import Z_SAMPLES


@pytest.mark.parametrize("beta", [-0.3, 0.3])
def test_sampled_spline_reproduces_analytic_profile(beta: float) -> None:
    p = P.exponential(2.5, beta)
    s = P.sampled(Z_SAMPLES, p.U(Z_SAMPLES))
    z = np.linspace(-7.9, 0.0, 333)  # mostly between samples
    scale = abs(beta) * 2.5
    assert np.max(np.abs(s.U(z) - p.U(z))) < 1e-7 * abs(beta)
    assert np.max(np.abs(s.dU(z) - p.dU(z))) < 5e-6 * scale
    assert np.max(np.abs(s.d2U(z) - p.d2U(z))) < 1e-4 * scale * 2.5


def test_sampled_below_deepest_sample_tapers_the_shear() -> None:
    # below the deepest sample z_b the shear decays over `taper` to a uniform current:
    # U, U' (and U'') continuous at z_b, U, U', U'' mutually consistent in the taper
    # (a wide tolerance, so that the requested taper length is kept)
    z = np.linspace(-5.0, 0.0, 26)
    s = P.sampled(z, 0.1 * z + 0.02 * z**2, taper=0.7, overshoot=5.0)
    assert s.taper == 0.7
    zb, eps = -5.0, 1e-9
    for f, exact in ((s.U, 0.1 * zb + 0.02 * zb**2), (s.dU, 0.1 + 0.04 * zb), (s.d2U, 0.04)):
        assert np.isclose(float(f(zb - eps)), exact, rtol=1e-6, atol=1e-9)
        assert np.isclose(float(f(zb + eps)), exact, rtol=1e-6, atol=1e-9)
    zt = np.linspace(zb - 6.0, zb - 0.01, 200)
    h = 1e-6
    np.testing.assert_allclose((s.U(zt + h) - s.U(zt - h)) / (2 * h), s.dU(zt), atol=1e-8)
    np.testing.assert_allclose((s.dU(zt + h) - s.dU(zt - h)) / (2 * h), s.d2U(zt), atol=1e-7)
    # uniform current at depth
    assert s.z_min <= zb - 20 * 0.7
    far = np.array([s.z_min, s.z_min - 100.0, -1e6])
    du_b = abs(0.1 + 0.04 * zb)
    assert np.all(np.abs(s.dU(far)) < 1e-12 * du_b)
    assert np.all(np.abs(s.d2U(far)) < 1e-12 * du_b)
    assert np.ptp(s.U(far)) < 1e-12
    # the shear has decayed to 1 % within ten taper lengths
    assert abs(float(s.dU(zb - 10 * 0.7))) < 0.01 * du_b
    # the taper length sets how far the tail reaches
    short = P.sampled(z, 0.1 * z + 0.02 * z**2, taper=0.2, overshoot=5.0)
    assert abs(float(short.dU(zb - 1.0))) < abs(float(s.dU(zb - 1.0)))


def test_sampled_accepts_decreasing_or_increasing_z() -> None:
    u = 0.3 * np.expm1(2.5 * Z_SAMPLES)
    a = P.sampled(Z_SAMPLES, u)
    b = P.sampled(Z_SAMPLES[::-1], u[::-1])
    z = np.linspace(-8.0, 0.0, 41)
    np.testing.assert_allclose(a.dU(z), b.dU(z), rtol=1e-12, atol=1e-14)


def test_sampled_polynomial_fits_polynomial_data_exactly() -> None:
    z = np.linspace(-6.0, -0.5, 30)
    u = 0.2 * z + 0.03 * z**2 - 0.002 * z**3
    s = P.sampled(z, u, method="polynomial", degree=7)
    zz = np.linspace(-6.0, 0.0, 25)
    np.testing.assert_allclose(s.d2U(zz), 0.06 - 0.012 * zz, rtol=1e-7, atol=1e-9)
    # the fit continues to the surface above the shallowest sample
    assert abs(float(s.U(0.0))) < 1e-10


def test_smoothing_spline_smooths_noisy_data() -> None:
    rng = np.random.default_rng(3)
    z = np.linspace(-10.0, -1.0, 40)
    clean = 0.3 * np.expm1(0.5 * z)
    noisy = clean + rng.normal(0.0, 0.005, z.size)
    s = P.sampled(z, noisy, smoothing=z.size * 0.005**2)
    assert np.sqrt(np.mean((s.U(z) - clean) ** 2)) < 0.004
    # a smoothing fit has a much smaller curvature than an interpolant of noise
    interp = P.sampled(z, noisy)
    zz = np.linspace(-10.0, -1.0, 400)
    assert np.max(np.abs(s.d2U(zz))) < 0.2 * np.max(np.abs(interp.d2U(zz)))


def test_sampled_rejects_non_monotonic_z() -> None:
    z = np.array([0.0, -1.0, -0.5, -2.0, -3.0, -4.0, -5.0])
    with pytest.raises(ValueError, match="monotonic"):
        P.sampled(z, z * 0.1)


def test_sampled_rejects_repeated_z() -> None:
    z = np.array([0.0, -1.0, -1.0, -2.0, -3.0, -4.0, -5.0])
    with pytest.raises(ValueError, match="monotonic"):
        P.sampled(z, z * 0.1)


def test_sampled_rejects_nan_and_names_the_variable() -> None:
    z = -np.arange(10.0)
    u = 0.1 * z
    u[4] = np.nan
    with pytest.raises(ValueError, match=r"u_east.*NaN.*\[4\]"):
        P.sampled(z, u, name="u_east")
    zb = z.copy()
    zb[2] = np.nan
    with pytest.raises(ValueError, match=r"z has 1 NaN"):
        P.sampled(zb, 0.1 * z)


def test_sampled_rejects_too_few_points() -> None:
    z = -np.arange(5.0)
    with pytest.raises(ValueError, match="needs at least 9 samples, got 5"):
        P.sampled(z, 0.1 * z, method="polynomial", degree=7)
    with pytest.raises(ValueError, match="needs at least 6 samples, got 5"):
        P.sampled(z, 0.1 * z, method="spline")
    with pytest.raises(ValueError, match="needs at least 2 samples, got 1"):
        P.sampled(z[:1], 0.1 * z[:1])


def test_sampled_rejects_positive_z_and_length_mismatch() -> None:
    with pytest.raises(ValueError, match="z must be <= 0"):
        P.sampled(np.linspace(1.0, -5.0, 10), np.zeros(10))
    with pytest.raises(ValueError, match="must match"):
        P.sampled(-np.arange(10.0), np.zeros(9))


def test_sampled_rejects_unknown_method() -> None:
    with pytest.raises(ValueError, match="method must be"):
        P.sampled(-np.arange(10.0), np.zeros(10), method="cubic")


SPARSE_Z = np.array([0.0, -0.5, -1.0, -4.0, -8.0, -8.5])


SPARSE_U = np.array([0.0, 0.0, 0.0, -0.3, -0.3, -0.3])


def _check_bounded(s, z, u, tol) -> None:
    # between every pair of samples: within their range (+ tol); tail: within the data range
    for a, b, ua, ub in zip(z[:-1], z[1:], u[:-1], u[1:], strict=True):
        zz = np.linspace(a, b, 401)
        v = s.U(zz)
        assert v.max() <= max(ua, ub) + tol + 1e-12
        assert v.min() >= min(ua, ub) - tol - 1e-12
    tail = s.U(np.linspace(z[0] - 60.0 * s.taper, z[0], 2001))
    assert tail.max() <= u.max() + tol + 1e-12 and tail.min() >= u.min() - tol - 1e-12


def test_sparse_samples_do_not_invent_currents() -> None:
    z, u = SPARSE_Z[::-1], SPARSE_U[::-1]
    tol = P.DEFAULT_OVERSHOOT * np.ptp(u)
    with pytest.warns(P.ProfileFitWarning, match=r"leaves the range of its neighbouring samples "
                      r"by 0\.15"):
        spline = P.sampled(z, u, method="spline")
    # the quintic spline dips far below the two -0.3 samples at -4 and -8
    assert float(spline.U(-6.0)) < -0.4
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error", P.ProfileFitWarning)
        s = P.sampled(z, u)
    _check_bounded(s, z, u, tol)
    assert s.report.between_excess <= tol and s.report.tail_excess <= tol
    assert s.report.limited_nodes > 0
    assert s.taper < s.report.taper_requested  # the tail was shortened to stay bounded
    # still C²: U', U'' are the derivatives of U, U'' continuous across samples
    zz = np.linspace(-8.4, -0.1, 300)
    h = 1e-6
    np.testing.assert_allclose((s.U(zz + h) - s.U(zz - h)) / (2 * h), s.dU(zz), atol=1e-7)
    np.testing.assert_allclose((s.dU(zz + h) - s.dU(zz - h)) / (2 * h), s.d2U(zz), atol=1e-5)
    for zs in z[1:-1]:
        assert abs(float(s.d2U(zs - 1e-9)) - float(s.d2U(zs + 1e-9))) < 1e-6


def test_monotone_fit_is_the_spline_on_smooth_data() -> None:
    # nothing to limit: the Hermite form reproduces the quintic spline (error O(h⁶))
    p = P.exponential(2.5, 0.3)
    s = P.sampled(Z_SAMPLES, p.U(Z_SAMPLES))
    spl = P.sampled(Z_SAMPLES, p.U(Z_SAMPLES), method="spline")
    assert s.report.limited_nodes == 0
    z = np.linspace(-7.9, 0.0, 333)
    for f, g in ((s.U, spl.U), (s.dU, spl.dU), (s.d2U, spl.d2U)):
        np.testing.assert_allclose(f(z), g(z), rtol=1e-9, atol=1e-12)


def test_monotone_fit_convergence_rate() -> None:
    # smooth monotone data: the error falls at least like h⁵ on halving the spacing
    p = P.exponential(0.5, -0.4)
    errs = []
    for n in (9, 17, 33):
        z = np.linspace(-8.0, 0.0, n)
        s = P.sampled(z, p.U(z))
        zz = np.linspace(-8.0, 0.0, 1001)
        errs.append(np.max(np.abs(s.U(zz) - p.U(zz))))
    assert errs[0] / errs[1] > 2**5 and errs[1] / errs[2] > 2**5


@pytest.mark.parametrize("seed", [0, 1, 2, 3])
def test_noisy_and_monotone_samples_stay_in_range(seed: int) -> None:
    rng = np.random.default_rng(seed)
    z = -np.sort(rng.uniform(1.0, 12.0, 9))[::-1]
    clean = 0.5 * np.expm1(0.3 * z)
    u = np.sort(clean + rng.normal(0.0, 0.01, z.size))  # monotone increasing upward
    s = P.sampled(z, u)
    order = np.argsort(z)
    _check_bounded(s, z[order], u[order], P.DEFAULT_OVERSHOOT * np.ptp(u))
    # monotone samples, monotone fit (to the tolerance)
    zz = np.linspace(z.min(), z.max(), 2001)
    assert np.min(np.diff(s.U(zz))) > -P.DEFAULT_OVERSHOOT * np.ptp(u)
    # noisy: the penalised (smoothing) fit stays close to the truth and to its own samples
    noisy = clean + rng.normal(0.0, 0.01, z.size)
    sm = P.sampled(z, noisy, smoothing=z.size * 0.01**2)
    assert np.sqrt(np.mean((sm.U(z) - clean) ** 2)) < 0.02
    assert sm.report.between_excess <= sm.report.tolerance


def test_tail_range_closed_form() -> None:
    # the exact tail extremes match a dense evaluation
    z = np.linspace(-5.0, 0.0, 11)
    for u in (0.1 * z + 0.02 * z**2, -0.2 * np.expm1(0.6 * z), 0.05 * np.sin(z)):
        s = P.sampled(z, u, overshoot=50.0, taper=1.3)
        tail = s.U(np.linspace(-5.0 - 80 * 1.3, -5.0, 200001))
        lo, hi = measured._tail_range(*s._tail_constants(), s.taper)
        assert abs(lo - tail.min()) < 1e-9 and abs(hi - tail.max()) < 1e-9


def test_departures_are_warned_with_numbers() -> None:
    z = np.linspace(-10.0, -2.0, 12)
    u = 0.2 * np.expm1(0.2 * z)
    with pytest.warns(P.ProfileFitWarning, match=r"above the shallowest sample the continuation "
                      r"leaves the samples' range by [0-9.e-]+ at z = 0"):
        P.sampled(z, u, method="polynomial", degree=7)
    z = np.linspace(-10.0, 0.0, 21)
    u = 0.2 * np.expm1(0.2 * z)
    bad = u.copy()
    bad[10] += 0.1  # an outlier the smoothing fit (noise 0.02) does not follow
    with pytest.warns(P.ProfileFitWarning, match=r"misses a sample by 0\.08.* at z = -5"):
        P.sampled(z, bad, smoothing=z.size * 0.02**2)


def test_departures_are_found_through_wrapping_profiles() -> None:
    z = np.linspace(-10.0, -2.0, 12)
    u = 0.2 * np.expm1(0.2 * z)
    with pytest.warns(P.ProfileFitWarning):
        poly = P.sampled(z, u, method="polynomial", degree=7, surface_frame=True)
    found = P.departures(poly)
    assert found and "above the shallowest sample" in found[0]
    assert P.departures(poly, above=False) == []
    assert P.departures(P.exponential(2.5, 0.3)) == []


def test_hermite_quintic_reproduces_a_quintic() -> None:
    # values, slopes and curvatures of a quintic at the nodes give back the quintic
    z = np.linspace(-5.0, 0.0, 7)
    p = np.polynomial.Polynomial([0.1, -0.2, 0.03, 0.01, -0.002, 0.0003])
    f = measured._hermite_quintic(z, p(z), p.deriv()(z), p.deriv(2)(z))
    zz = np.linspace(-5.0, 0.0, 101)
    for nu in (0, 1, 2):
        np.testing.assert_allclose(f(zz, nu), p.deriv(nu)(zz) if nu else p(zz), atol=1e-13)


@pytest.mark.parametrize("method", ["monotone", "spline", "polynomial"])
def test_derivatives_in_one_pass_are_the_three_methods(method) -> None:
    """``derivatives(z)`` of a sampled profile (and of one shifted to the surface frame)
    gives the bits of ``U``, ``dU`` and ``d2U``: between, at and beyond the samples, in the
    exponential tail, on a grid of columns and at NaN."""
    rng = np.random.default_rng(3)
    z = -np.arange(1.35, 25.0, 0.5)[::-1]
    u = 0.6 * (0.3 + 0.7 * np.exp(z / 6.0)) + 0.005 * rng.standard_normal(z.size)
    smoothing = {} if method == "polynomial" else {"smoothing": z.size * 0.01**2}
    base = P.sampled(z, u, method=method, warn=False, **smoothing)
    grid = np.sort(rng.uniform(-60.0, 1.0, (300, 7)), axis=0)
    points = np.concatenate([grid.ravel(), z, [0.0, z[0], np.nan]])
    for prof in (base, P.to_surface_frame(base)):
        for zz in (grid, points, np.array(-3.3)):
            got = prof.derivatives(zz)
            for value, ref in zip(got, (prof.U(zz), prof.dU(zz), prof.d2U(zz)), strict=True):
                assert value.shape == np.shape(zz)
                np.testing.assert_array_equal(value, ref)


@pytest.mark.parametrize("degree", [1, 2, 3, 5])
def test_a_polynomial_fit_has_the_values_of_numpy_polynomial(degree) -> None:
    """The compiled evaluation of a polynomial fit gives the bits of
    ``numpy.polynomial.Polynomial.__call__`` (domain map and Horner's rule) for the
    fit and its two derivatives, at and above the deepest sample."""
    rng = np.random.default_rng(degree)
    z = -np.arange(1.5, 20.0, 1.0)[::-1]
    u = 0.4 * np.exp(z / 5.0) + 0.01 * rng.standard_normal(z.size)
    prof = P.sampled(z, u, method="polynomial", degree=degree, warn=False)
    fit = np.polynomial.Polynomial.fit(z, u, degree)
    zz = np.concatenate([np.sort(rng.uniform(z[0], 0.0, 500)), z, [0.0]])
    for nu, got in enumerate(prof.derivatives(zz)):
        np.testing.assert_array_equal(got, fit.deriv(nu)(zz) if nu else fit(zz))
    assert prof.U(np.array(-3.3)).shape == ()
