"""Spectra between the Earth frame and the surface-current frame: closed forms and limits."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import optimize
from scipy.integrate import trapezoid

from estuarywaves.fielddata import frames
from estuarywaves.physics import dispersion
from estuarywaves.physics import profiles as P

G = 9.81


def _moving(profile, u0):
    """The Earth-frame current ``U₀ + profile`` (profile in the surface frame)."""
    return P.ShiftedProfile(profile, u0)


def _k_uniform(wa, u0, depth, theta=0.0, theta_u=0.0):
    """Root of ``ω_a = sqrt(gk tanh kh) + k U₀ cos(θ − θ_U)`` on the first branch."""
    c = u0 * np.cos(theta - theta_u)

    def f(k):
        t = 1.0 if depth is None else np.tanh(k * depth)
        return np.sqrt(G * k * t) + k * c - wa

    kd = wa**2 / G
    hi = kd
    while f(hi) < 0:
        hi *= 2
    if c < 0:  # bracket below the blocking wavenumber
        kb = optimize.minimize_scalar(lambda k: -f(k), bounds=(1e-9, 50 * kd),
                                      method="bounded", options={"xatol": 1e-14}).x
        hi = min(hi, kb)
    return optimize.brentq(f, 1e-12, hi, xtol=1e-15, rtol=1e-15)


@pytest.mark.parametrize("depth", [None, 8.0])
@pytest.mark.parametrize("u0", [-1.5, -0.5, 0.7, 2.0])
def test_uniform_current_closed_form(u0, depth):
    wa = 2 * np.pi * np.linspace(0.06, 0.3, 25)
    fs = frames.intrinsic_spectrum(wa, np.ones_like(wa), _moving(P.uniform(), u0), g=G,
                                   depth=depth)
    ok = ~fs.blocked
    assert ok.sum() >= 10
    ref = np.array([_k_uniform(w, u0, depth) for w in wa[ok]])
    np.testing.assert_allclose(fs.k[ok], ref, rtol=1e-10)
    np.testing.assert_allclose(fs.omega[ok] + fs.doppler[ok], wa[ok], rtol=1e-12)
    np.testing.assert_allclose(fs.doppler[ok], ref * u0, rtol=1e-10)
    assert np.all(fs.surface_current == u0)


def test_vector_current_at_an_angle_to_the_waves():
    """``ω_a = √(gk tanh kh) + k |U₀| cos(θ − θ_U)`` on a uniform current towards θ_U."""
    speed, theta_u, depth = 1.2, 0.4, 12.0
    cur = P.vector(_moving(P.uniform(), speed * np.cos(theta_u)),
                   _moving(P.uniform(), speed * np.sin(theta_u)))
    wa = 2 * np.pi * np.tile(np.linspace(0.07, 0.25, 7), 3)
    theta = np.repeat([0.0, 1.3, 3.0], 7)
    fs = frames.intrinsic_spectrum(wa, np.ones_like(wa), cur, theta=theta, g=G, depth=depth)
    assert not fs.blocked.any()
    ref = [_k_uniform(w, speed, depth, t, theta_u) for w, t in zip(wa, theta, strict=True)]
    np.testing.assert_allclose(fs.k, ref, rtol=1e-10)
    np.testing.assert_allclose(fs.surface_current, speed * np.cos(theta - theta_u), rtol=1e-14)


@pytest.mark.parametrize("depth", [None, 6.0])
@pytest.mark.parametrize("shear", [-0.08, 0.1])
def test_linear_shear_on_a_moving_surface(shear, depth):
    """``U = U₀ + S z``: ``ω = ω_a − kU₀`` with ``ω² + Sω tanh kh = gk tanh kh``."""
    u0 = -0.6
    wa = 2 * np.pi * np.linspace(0.08, 0.22, 12)
    fs = frames.intrinsic_spectrum(wa, np.ones_like(wa), _moving(P.linear(shear), u0), g=G,
                                   depth=depth)
    assert not fs.blocked.any()
    k, w = fs.k, fs.omega
    t = 1.0 if depth is None else np.tanh(k * depth)
    np.testing.assert_allclose(w**2 + shear * w * t, G * k * t, rtol=1e-10)
    np.testing.assert_allclose(w, wa - k * u0, rtol=1e-12)


@pytest.mark.parametrize("u0", [-0.5, -2.0])
def test_blocking_frequency_deep_uniform_closed_form(u0):
    wa_max, w_star, k_star = frames.blocking_frequency(u0, P.uniform(), G)
    assert wa_max == pytest.approx(G / (4 * abs(u0)), rel=1e-10)
    assert w_star == pytest.approx(G / (2 * abs(u0)), rel=1e-6)
    assert k_star == pytest.approx(G / (4 * u0**2), rel=1e-6)
    assert frames.blocking_frequency(0.3, P.uniform(), G)[0] == np.inf


@pytest.mark.parametrize(("profile", "depth"), [
    (P.uniform(), 4.0),                     # finite depth
    (P.exponential(0.4, 0.3), None),        # sheared, opposing below the surface
    (P.linear(0.05), 10.0),                 # sheared, finite depth
])
def test_blocking_frequency_against_a_brute_force_scan(profile, depth):
    """The largest ``ω_a = ω + u₀ k(ω)`` found by scanning ``k`` densely."""
    u0 = -1.0
    wa_max, w_star, k_star = frames.blocking_frequency(u0, profile, G, depth)
    om = np.linspace(0.5 * w_star, 1.5 * w_star, 20001)
    k = dispersion.wavenumber(om, profile, G, depth)
    scan = om + u0 * k
    assert wa_max == pytest.approx(scan.max(), rel=1e-8)
    assert wa_max >= scan.max() * (1 - 1e-12)
    assert w_star == pytest.approx(om[np.argmax(scan)], abs=2 * (om[1] - om[0]))
    # above it, a spectrum's components are blocked; just below, they are not
    fs = frames.intrinsic_spectrum(np.array([0.999 * wa_max, 1.001 * wa_max]), np.ones(2),
                                   _moving(profile, u0), g=G, depth=depth)
    assert fs.blocked.tolist() == [False, True] and fs.reason.tolist() == ["", "blocked"]


def _jonswap_f(f, fp=0.1, hs=2.0):
    from estuarywaves.seas import spectra

    return spectra.jonswap(2 * np.pi * f, hs, 2 * np.pi * fp)


@pytest.mark.parametrize("u0", [-1.0, 1.5])
def test_variance_is_conserved_to_quadrature_accuracy(u0):
    """``∫ S dω = ∫ S_a dω_a`` over the mapped grid: the difference falls as the grid's
    spacing squared (trapezoid), i.e. the Jacobian is right."""
    errors = []
    for n in (50, 100, 200):
        f = np.linspace(0.05, 0.16, n)   # below the 1 m/s blocking frequency (0.39 Hz)
        wa, sa = 2 * np.pi * f, _jonswap_f(f)
        fs = frames.intrinsic_spectrum(wa, sa, _moving(P.exponential(0.3, 0.2), u0), g=G,
                                       depth=20.0)
        assert not fs.blocked.any()
        order = np.argsort(fs.omega)
        m0 = trapezoid(fs.density[order], fs.omega[order])
        errors.append(abs(m0 / trapezoid(sa, wa) - 1))
    assert errors[-1] < 2e-5
    rates = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert np.all(rates > 1.7), (errors, rates)


@pytest.mark.parametrize("u0", [-0.8, 1.0])
def test_round_trip_earth_surface_earth(u0):
    cur = _moving(P.exponential(0.5, -0.2), u0)
    wa = 2 * np.pi * np.linspace(0.05, 0.25, 30)
    sa = _jonswap_f(wa / (2 * np.pi))
    there = frames.intrinsic_spectrum(wa, sa, cur, g=G, depth=15.0)
    ok = ~there.blocked
    back = frames.absolute_spectrum(there.omega[ok], there.density[ok], cur, g=G, depth=15.0)
    assert not back.blocked.any()
    np.testing.assert_allclose(back.omega_abs, wa[ok], rtol=1e-11)
    np.testing.assert_allclose(back.density_abs, sa[ok], rtol=1e-8, atol=1e-12 * sa.max())
    np.testing.assert_allclose(back.k, there.k[ok], rtol=1e-12)


def test_blocked_energy_is_omitted_and_its_share_reported():
    """8 s swell on a 2 m/s ebb: no wave above g/(4|U|) = 1.23 rad/s (0.195 Hz)."""
    f = np.linspace(0.05, 0.3, 251)
    wa, sa = 2 * np.pi * f, _jonswap_f(f, fp=0.125)
    fs = frames.intrinsic_spectrum(wa, sa, _moving(P.uniform(), -2.0), g=G)
    above = wa >= G / 8.0
    assert np.array_equal(fs.blocked, above)
    assert np.all(fs.density[above] == 0) and np.all(np.isnan(fs.omega[above]))
    w = np.gradient(f)
    share = np.sum((sa * w)[above]) / np.sum(sa * w)
    assert fs.blocked_fraction == pytest.approx(share, rel=0.02)
    assert fs.flagged == (share > frames.BLOCKED_LIMIT)
    k8 = frames.intrinsic_spectrum(np.array([2 * np.pi / 8]), np.ones(1),
                                   _moving(P.uniform(), -2.0), g=G).k[0]
    assert k8 == pytest.approx(0.098, abs=5e-4)  # 1.56 times ω_a²/g


def test_a_moving_frame_cannot_change_the_physics():
    """A random sea built in the surface frame and recorded at a point fixed in the Earth
    frame (``x = −U₀ t``) has the variance and the zero up-crossing rate of the Earth-frame
    spectrum that :func:`absolute_spectrum` predicts (Monte Carlo, within 4 standard
    errors); the uncorrected spectrum's rate is many standard errors away."""
    rng = np.random.default_rng(7)
    u0, depth = -0.9, 12.0
    cur = _moving(P.linear(0.04), u0)
    om = 2 * np.pi * np.linspace(0.06, 0.2, 400)
    dens = _jonswap_f(om / (2 * np.pi), fp=0.1, hs=1.5) / (2 * np.pi)
    mapped = frames.absolute_spectrum(om, dens, cur, g=G, depth=depth)
    assert not mapped.blocked.any()
    order = np.argsort(mapped.omega_abs)
    wa, sa = mapped.omega_abs[order], mapped.density_abs[order]
    m0, m2 = trapezoid(sa, wa), trapezoid(sa * wa**2, wa)
    rate = np.sqrt(m2 / m0) / (2 * np.pi)
    w_i = np.linspace(om[0], om[-1], 257)
    e_i = np.interp(w_i, om, dens) * (w_i[1] - w_i[0])
    k_i = dispersion.wavenumber(w_i, P.linear(0.04), G, depth)
    t = np.arange(0, 3600.0, 0.5)
    variances, rates = [], []
    for _ in range(40):
        a = rng.rayleigh(np.sqrt(e_i))
        ph = rng.uniform(0, 2 * np.pi, w_i.size)
        z = (a[None, :] * np.cos(k_i[None, :] * (-u0 * t[:, None]) - w_i[None, :] * t[:, None]
                                 + ph[None, :])).sum(axis=1)
        variances.append(z.var())
        rates.append(np.sum((z[:-1] < 0) & (z[1:] >= 0)) / t[-1])
    se_v = np.std(variances, ddof=1) / np.sqrt(len(variances))
    se_r = np.std(rates, ddof=1) / np.sqrt(len(rates))
    assert abs(np.mean(variances) - m0) < 4 * se_v
    assert abs(np.mean(rates) - rate) < 4 * se_r
    naive = np.sqrt(trapezoid(dens * om**2, om) / trapezoid(dens, om)) / (2 * np.pi)
    assert abs(np.mean(rates) - naive) > 10 * se_r


def test_bad_input_names_the_variable():
    with pytest.raises(ValueError, match="omega must be finite and > 0"):
        frames.intrinsic_spectrum(np.array([0.0, 1.0]), np.ones(2), P.uniform())
    with pytest.raises(ValueError, match="equal length"):
        frames.intrinsic_spectrum(np.ones(3), np.ones(2), P.uniform())
    with pytest.raises(ValueError, match="density must be finite"):
        frames.absolute_spectrum(np.ones(2), np.array([1.0, -1.0]), P.uniform())
    with pytest.raises(TypeError, match="needs theta"):
        frames.intrinsic_spectrum(np.ones(2), np.ones(2), P.vector(P.uniform(), P.uniform()))


def _sampled_current(u_surface, depth):
    """A smooth measured-like Earth-frame profile: ``U₀ (0.3 + 0.7 e^{z/6})`` in 0.5 m bins."""
    z = -np.arange(1.35, min(depth or 25.0, 25.0), 0.5)[::-1]
    u = u_surface * (0.3 + 0.7 * np.exp(z / 6.0))
    return P.sampled(z, u, smoothing=z.size * 0.01**2, warn=False)


def _both_paths(monkeypatch, wa, sa, cur, depth):
    """``(fast, bracketed, calls of the bracketed iteration by the fast path)``."""
    calls = []
    bracketed = frames._solve_bracketed

    def counted(*args):
        calls.append(args[1])
        return bracketed(*args)

    monkeypatch.setattr(frames, "_solve_bracketed", counted)
    fast = frames.intrinsic_spectrum(wa, sa, cur, g=G, depth=depth)
    n_calls = len(calls)
    monkeypatch.setattr(frames, "_BRACKETED_ONLY", True)
    ref = frames.intrinsic_spectrum(wa, sa, cur, g=G, depth=depth)
    return fast, ref, n_calls


@pytest.mark.parametrize("polish", [False, True], ids=["interpolant", "polished"])
@pytest.mark.parametrize("depth", [None, 25.0])
@pytest.mark.parametrize("u_surface", [-0.6, 0.5])
def test_interpolated_roots_match_the_bracketed_iteration(monkeypatch, u_surface, depth,
                                                          polish):
    """On a sheared measured profile the roots of the interpolant (converged: its
    coefficients below ``_INTERPOLANT_RTOL``, no further solve) and the roots polished on
    the dispersion solve (forced by ``_INTERPOLANT_RTOL = 0``) are those of the bracketed
    iteration of full solves: ω to 1e-12, k to 1e-11, the residual ω + u₀k − ω_a to 1e-13
    of ω_a, the density (the Jacobian) to the central difference's round-off; the bracketed
    iteration is not needed."""
    f = np.linspace(0.06, 0.3, 47)
    wa, sa = 2 * np.pi * f, _jonswap_f(f)
    cur = _sampled_current(u_surface, depth)
    polished = []
    slopes = frames._slopes

    def counted(*args):
        polished.append(1)
        return slopes(*args)

    monkeypatch.setattr(frames, "_slopes", counted)
    if polish:
        monkeypatch.setattr(frames, "_INTERPOLANT_RTOL", 0.0)
    fast, ref, calls = _both_paths(monkeypatch, wa, sa, cur, depth)
    assert calls == 0
    assert bool(polished) == polish
    assert not fast.blocked.any() and not ref.blocked.any()
    np.testing.assert_allclose(fast.omega, ref.omega, rtol=1e-12)
    np.testing.assert_allclose(fast.k, ref.k, rtol=1e-11)
    np.testing.assert_allclose(fast.omega + fast.doppler, wa, rtol=1e-13)
    np.testing.assert_allclose(fast.density, ref.density, rtol=1e-8, atol=1e-12 * sa.max())


def test_blocking_within_the_spectrum_keeps_the_bracketed_detection(monkeypatch):
    """Where the opposing current blocks part of the spectrum the roots are bracketed below
    the blocking frequency: the same components are blocked, for the same reason."""
    f = np.linspace(0.05, 0.35, 61)
    wa, sa = 2 * np.pi * f, _jonswap_f(f, fp=0.12)
    cur = _sampled_current(-1.2, 20.0)
    fast, ref, calls = _both_paths(monkeypatch, wa, sa, cur, 20.0)
    assert calls == 1
    assert fast.blocked.any() and np.array_equal(fast.blocked, ref.blocked)
    assert fast.reason.tolist() == ref.reason.tolist()
    assert fast.blocked_fraction == ref.blocked_fraction
    ok = ~fast.blocked
    np.testing.assert_allclose(fast.omega[ok], ref.omega[ok], rtol=1e-12)


@pytest.mark.parametrize("depth", [None, 3.0, 40.0])
def test_uniform_current_slope_in_closed_form(depth):
    """``dk/dω = (c/c_g) k/ω`` of the still-water relation equals the central difference of
    the Rayleigh solve on ``U = 0`` (whose round-off is about 1e-10)."""
    w = np.linspace(0.3, 3.0, 40)
    exact = frames._dk_domega(w, P.uniform(), G, depth)
    h = frames._DERIVATIVE_STEP * w
    k = [dispersion.solve(x, P.linear(1e-300), G, depth=depth).k for x in (w + h, w - h)]
    np.testing.assert_allclose(exact, (k[0] - k[1]) / (2 * h), rtol=1e-8)


@pytest.mark.parametrize("depth", [None, 12.0])
@pytest.mark.parametrize("u0_east", [-0.6, -1.5])
def test_components_on_their_own_directions_share_their_solves(monkeypatch, depth, u0_east):
    """A short-crested sea maps every component on its own direction: solved together
    (secant on the vectorised dispersion solve) they give the roots of the bracketed
    solve of each direction, to 1e-12 in ω and k, and the same blocked components for the
    same reasons (on -1.5 m/s many are blocked)."""
    rng = np.random.default_rng(0)
    n = 30
    wa, th = rng.uniform(0.3, 2.8, n), rng.uniform(0, 2 * np.pi, n)
    cur = P.vector(P.ShiftedProfile(P.exponential(0.5, 0.25), u0_east),
                   P.ShiftedProfile(P.exponential(0.3, 0.2), 0.4))
    new = frames.intrinsic_spectrum(wa, np.ones(n), cur, theta=th, g=G, depth=depth)
    monkeypatch.setattr(frames, "_BRACKETED_ONLY", True)
    old = frames.intrinsic_spectrum(wa, np.ones(n), cur, theta=th, g=G, depth=depth)
    np.testing.assert_array_equal(new.blocked, old.blocked)
    np.testing.assert_array_equal(new.reason, old.reason)
    assert old.blocked.any() == (u0_east < -1)
    ok = ~old.blocked
    np.testing.assert_allclose(new.omega[ok], old.omega[ok], rtol=1e-12)
    np.testing.assert_allclose(new.k[ok], old.k[ok], rtol=1e-12)
    np.testing.assert_allclose(new.density[ok], old.density[ok], rtol=1e-8)
    assert new.blocked_fraction == pytest.approx(old.blocked_fraction, rel=1e-12)


@pytest.mark.parametrize("depth", [None, 15.0])
@pytest.mark.parametrize("u0", [0.8, -0.5, -1.2])
def test_uniform_current_roots_by_newton_match_the_bracketed_iteration(monkeypatch, u0, depth):
    """On a depth-uniform current the roots come from Newton's method on the still-water
    relation where all are on the first branch: the ω, k and density of the bracketed
    iteration (to 1e-12, 1e-11 and 1e-8: the bracketed roots are converged to 1e-13 of ω_a
    and its Jacobian is a central difference), the residual ω + u₀k − ω_a to 1e-13; where
    the opposing current blocks part of the spectrum (-1.2 m/s) the bracketed iteration
    decides, with the same blocked components."""
    f = np.linspace(0.05, 0.35, 61)
    wa, sa = 2 * np.pi * f, _jonswap_f(f, fp=0.12)
    cur = P.ShiftedProfile(P.uniform(), u0)
    calls = []
    newton = frames._uniform_intrinsic

    def counted(*args):
        out = newton(*args)
        calls.append(out is not None)
        return out

    monkeypatch.setattr(frames, "_uniform_intrinsic", counted)
    fast, ref, _ = _both_paths(monkeypatch, wa, sa, cur, depth)
    assert calls == [not ref.blocked.any()]
    np.testing.assert_array_equal(fast.blocked, ref.blocked)
    ok = ~ref.blocked
    np.testing.assert_allclose(fast.omega[ok], ref.omega[ok], rtol=1e-12)
    np.testing.assert_allclose(fast.k[ok], ref.k[ok], rtol=1e-11)
    np.testing.assert_allclose(fast.omega[ok] + fast.doppler[ok], wa[ok], rtol=1e-13)
    np.testing.assert_allclose(fast.density[ok], ref.density[ok], rtol=1e-8)
    assert fast.blocked_fraction == ref.blocked_fraction


@pytest.mark.parametrize("depth", [None, 25.0])
def test_the_mapping_interpolant_is_the_dispersion_relation(depth):
    """A long-crested mapping on a sheared current carries the interpolant it found its
    roots on: within its range it gives the dispersion solve's k to 1e-11 (the solve's own
    accuracy is about 1e-11), it says what it covers, it pickles (for the workers); a
    uniform current and a spread sea carry none."""
    import pickle

    f = np.linspace(0.06, 0.3, 47)
    wa, sa = 2 * np.pi * f, _jonswap_f(f)
    cur = _sampled_current(-0.6, depth)
    fs = frames.intrinsic_spectrum(wa, sa, cur, g=G, depth=depth)
    interp = fs.dispersion
    assert interp is not None
    w = np.linspace(interp.omega_lo, interp.omega_hi, 31)
    assert interp.covers(w) and not interp.covers([interp.omega_hi * 1.01])
    engine = P.to_surface_frame(cur)
    np.testing.assert_allclose(interp(w), dispersion.solve(w, engine, G, depth=depth).k,
                               rtol=1e-11)
    np.testing.assert_allclose(interp(fs.omega), fs.k, rtol=1e-14)
    np.testing.assert_array_equal(pickle.loads(pickle.dumps(interp))(w), interp(w))
    assert frames.intrinsic_spectrum(wa, sa, P.ShiftedProfile(P.uniform(), -0.6), g=G,
                                     depth=depth).dispersion is None
    vec = P.vector(cur, P.ShiftedProfile(P.uniform(), 0.0))
    assert frames.intrinsic_spectrum(wa, sa, vec, theta=np.zeros(wa.size), g=G,
                                     depth=depth).dispersion is None


def test_a_following_jet_widens_the_interpolant_below_its_estimate(monkeypatch):
    """A following surface jet (8 m/s at the surface, e-folding over 2 m) carries the long
    waves far less than the uniform current of its surface value, so their roots lie
    above that estimate and the first nodes do not reach the lowest ω_a: the nodes are
    widened once, and the roots are those of the bracketed iteration."""
    z = -np.arange(1.35, 29.0, 0.5)[::-1]
    cur = P.sampled(z, 8.0 * np.exp(z / 2.0), smoothing=z.size * 0.01**2, warn=False)
    f = np.linspace(0.045, 0.45, 47)
    wa, sa = 2 * np.pi * f, _jonswap_f(f)
    node_solves = []
    nodes = frames._interpolant_nodes

    def counted(*args):
        node_solves.append(1)
        return nodes(*args)

    monkeypatch.setattr(frames, "_interpolant_nodes", counted)
    fast, ref, calls = _both_paths(monkeypatch, wa, sa, cur, 30.0)
    assert calls == 0 and len(node_solves) == 2
    assert not fast.blocked.any() and not ref.blocked.any()
    np.testing.assert_allclose(fast.omega, ref.omega, rtol=1e-11)
    np.testing.assert_allclose(fast.k, ref.k, rtol=1e-10)
    np.testing.assert_allclose(fast.omega + fast.doppler, wa, rtol=1e-13)
    np.testing.assert_allclose(fast.density, ref.density, rtol=1e-8, atol=1e-9 * sa.max())
