"""Vector currents: projections along a direction, rotations, per-component continuation.

Expected values: a projection along an axis is that component exactly (so the
engine's numbers agree to round-off); a combination of exponentials of one
decay rate is an exponential (closed form); on ``U = (S cos a, S sin a) z``
the component along θ is the linear shear ``S cos(θ − a)``, whose deep-water
dispersion relation is ``ω² + S cos(θ − a) ω − gk = 0``; the least-squares
polynomial is linear in the data, so continuing then projecting equals
projecting then continuing.
"""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest

import estuarywaves.io as eio
from estuarywaves.campaign import config
from estuarywaves.campaign import inputs as campaign_inputs
from estuarywaves.fielddata import extrapolation as ex
from estuarywaves.fielddata import pairing, tidal
from estuarywaves.physics import dispersion, second_order
from estuarywaves.physics import profiles as P
from estuarywaves.physics.water_column import deepest_sample, uniform_level, water_column

SAMPLE = Path(__file__).resolve().parents[2] / "sample_data"
G1 = 1.0
Z_S = -np.linspace(0.1, 6.0, 30)
OMEGA = np.array([0.8, 1.0, 1.3, 1.7])
ZZ = np.linspace(-12.0, 0.0, 241)


def _sampled_x() -> P.Profile:
    # a curved measured-like profile (nondimensional), continued to the surface frame
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", P.ProfileFitWarning)
        return P.sampled(Z_S, 0.25 * np.exp(0.8 * Z_S) + 0.03 * np.sin(2.0 * Z_S),
                         surface_frame=True)


def _pair() -> P.VectorProfile:
    return P.vector(_sampled_x(), P.exponential(1.5, -0.12))


def _assert_same_profile(a: P.Profile, b: P.Profile, rtol: float = 0.0) -> None:
    for name in ("U", "dU", "d2U"):
        np.testing.assert_allclose(getattr(a, name)(ZZ), getattr(b, name)(ZZ), rtol=rtol,
                                   atol=0.0, err_msg=name)


# --- projections ---------------------------------------------------------------------------


def test_along_the_axes_is_each_component_with_the_same_levels() -> None:
    v = _pair()
    for theta, comp in ((0.0, v.u_x), (np.pi / 2, v.u_y), (2 * np.pi, v.u_x)):
        p = v.along(theta)
        assert isinstance(p, P.Profile) and len(p.parts) == 1 and p.weights == (1.0,)
        _assert_same_profile(p, comp)
        np.testing.assert_array_equal(P.breakpoints(p), P.breakpoints(comp))
        assert p.z_min == comp.z_min and p.is_linear == comp.is_linear
        assert dispersion.profile_length_scale(p) == dispersion.profile_length_scale(comp)
        np.testing.assert_array_equal(dispersion.sample_nodes(p, 4),
                                      dispersion.sample_nodes(comp, 4))
        assert uniform_level(p) == uniform_level(comp)


@pytest.mark.parametrize("depth", [None, 8.0])
def test_along_the_axes_gives_the_components_wavenumbers_and_kernels(depth) -> None:
    v = _pair()
    for theta, comp in ((0.0, v.u_x), (np.pi / 2, v.u_y)):
        k_v = dispersion.wavenumber(OMEGA, v.along(theta), G1, depth)
        k_c = dispersion.wavenumber(OMEGA, comp, G1, depth)
        np.testing.assert_allclose(k_v, k_c, rtol=1e-14)
        ap_v, am_v = second_order.kernels(OMEGA, v.along(theta), g=G1, depth=depth)
        ap_c, am_c = second_order.kernels(OMEGA, comp, g=G1, depth=depth)
        np.testing.assert_allclose(ap_v, ap_c, rtol=1e-13, atol=1e-15)
        np.testing.assert_allclose(am_v, am_c, rtol=1e-13, atol=1e-15)


def test_opposite_direction_is_minus_the_component() -> None:
    v = _pair()
    for theta in (0.0, 0.4, 2.0, -1.1):
        a, b = v.along(theta), v.along(theta + np.pi)
        for name in ("U", "dU", "d2U"):
            fa, fb = getattr(a, name)(ZZ), getattr(b, name)(ZZ)
            np.testing.assert_allclose(fb, -fa, rtol=0, atol=1e-15 * np.max(np.abs(fa)))


def test_projection_is_the_cosine_sine_combination() -> None:
    v = _pair()
    th = 0.7
    p = v.along(th)
    for name in ("U", "dU", "d2U"):
        expected = (np.cos(th) * getattr(v.u_x, name)(ZZ)
                    + np.sin(th) * getattr(v.u_y, name)(ZZ))
        np.testing.assert_allclose(getattr(p, name)(ZZ), expected, rtol=1e-15, atol=1e-17)
    # the levels a solver reads are those of both components
    np.testing.assert_array_equal(P.breakpoints(p), P.breakpoints(v.u_x))
    assert dispersion.profile_length_scale(p) == min(
        dispersion.profile_length_scale(v.u_x), 1.0 / 1.5)


def test_current_along_x_gives_identical_kernels() -> None:
    u = _sampled_x()
    for v in (P.vector(u, P.uniform()), P.as_vector(u)):
        p = v.along(0.0)
        ap, am = second_order.kernels(OMEGA, p, g=G1)
        ap0, am0 = second_order.kernels(OMEGA, u, g=G1)
        np.testing.assert_array_equal(ap, ap0)
        np.testing.assert_array_equal(am, am0)


@pytest.mark.parametrize("a, theta", [(0.3, 0.3), (0.3, 1.2), (-2.0, 0.5), (1.0, 1.0 + np.pi)])
def test_linear_shear_vector_has_the_closed_form_dispersion(a, theta) -> None:
    s = 0.35
    v = P.vector(P.linear(s * np.cos(a)), P.linear(s * np.sin(a)))
    p = v.along(theta)
    assert p.is_linear
    s_th = s * np.cos(theta - a)
    omega = np.array([0.7, 1.0, 1.6])
    # deep water: ω² + S_θ ω − g k = 0
    k = dispersion.wavenumber(omega, p, G1)
    np.testing.assert_allclose(k, (omega**2 + s_th * omega) / G1, rtol=1e-12)
    # depth h: ω² + S_θ ω tanh kh − g k tanh kh = 0
    h = 2.0
    kh = dispersion.wavenumber(omega, p, G1, depth=h)
    t = np.tanh(kh * h)
    np.testing.assert_allclose(omega**2 + s_th * omega * t - G1 * kh * t, 0.0, atol=1e-12)
    # same kernels as the scalar linear shear S cos(θ − a)
    ap, am = second_order.kernels(omega, p, g=G1, depth=h)
    ap0, am0 = second_order.kernels(omega, P.linear(s_th), g=G1, depth=h)
    np.testing.assert_allclose(ap, ap0, rtol=1e-12)
    np.testing.assert_allclose(am, am0, rtol=1e-12, atol=1e-14)


def test_exponentials_of_one_rate_combine_to_the_closed_form_exponential() -> None:
    # cos θ β₁(e^{αz} − 1) + sin θ β₂(e^{αz} − 1) = β_θ (e^{αz} − 1)
    alpha, b1, b2, th = 2.0, 0.2, -0.15, 0.9
    p = P.vector(P.exponential(alpha, b1), P.exponential(alpha, b2)).along(th)
    ref = P.exponential(alpha, np.cos(th) * b1 + np.sin(th) * b2)
    _assert_same_profile(p, ref, rtol=1e-14)
    assert uniform_level(p) == uniform_level(ref)
    np.testing.assert_allclose(dispersion.wavenumber(OMEGA, p, G1),
                               dispersion.wavenumber(OMEGA, ref, G1), rtol=1e-13)
    ap, am = second_order.kernels(OMEGA, p, g=G1)
    ap0, am0 = second_order.kernels(OMEGA, ref, g=G1)
    np.testing.assert_allclose(ap, ap0, rtol=1e-11)
    np.testing.assert_allclose(am, am0, rtol=1e-11, atol=1e-14)


def test_critical_layers_are_found_on_a_projection() -> None:
    # along π the opposing exponential (β = 0.3) becomes the following one of
    # test_dispersion, with a critical level for ω = 5 (deep current 0.3 > ω/k)
    p = P.vector(P.exponential(2.5, 0.3), P.uniform()).along(np.pi)
    ref = P.exponential(2.5, -0.3)
    res, res0 = dispersion.solve([1.0, 5.0], p, g=G1), dispersion.solve([1.0, 5.0], ref, g=G1)
    assert res.critical.tolist() == [False, True] == res0.critical.tolist()
    np.testing.assert_allclose(res.z_critical[1], res0.z_critical[1], rtol=1e-12)
    with pytest.raises(dispersion.CriticalLayerError):
        dispersion.wavenumber([5.0], p, g=G1)


# --- the vector itself ---------------------------------------------------------------------


def test_vector_values_shapes_and_direction() -> None:
    v = _pair()
    z = ZZ[:15].reshape(3, 5)
    for name in ("U", "dU", "d2U"):
        out = getattr(v, name)(z)
        assert out.shape == z.shape + (2,)
        np.testing.assert_array_equal(out[..., 0], getattr(v.u_x, name)(z))
        np.testing.assert_array_equal(out[..., 1], getattr(v.u_y, name)(z))
    assert v.U(np.array(-1.0)).shape == (2,)
    assert v.components == (v.u_x, v.u_y)
    w = P.vector(P.linear(-1.0), P.linear(1.0))  # at z = −1: (1, −1), direction −π/4
    assert w.direction(np.array(-1.0)) == pytest.approx(-np.pi / 4, abs=1e-15)
    assert w.is_linear and not v.is_linear
    assert v.z_min == min(v.u_x.z_min, v.u_y.z_min)


def test_rotation_turns_the_vector_and_commutes_with_projection() -> None:
    v = _pair()
    a = 0.8
    r = v.rotated(a)
    rot = np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
    np.testing.assert_allclose(r.U(ZZ), v.U(ZZ) @ rot.T, rtol=0, atol=1e-16)
    for th in (0.0, 1.0, -2.5):
        p, q = r.along(th + a), v.along(th)
        # flattened onto the original components
        assert {id(x) for x in p.parts} <= {id(v.u_x), id(v.u_y)}
        for name in ("U", "dU", "d2U"):
            fq = getattr(q, name)(ZZ)
            np.testing.assert_allclose(getattr(p, name)(ZZ), fq, rtol=0,
                                       atol=4e-15 * np.max(np.abs(fq)))
    # turned and turned back: the identity
    back = v.rotated(a).rotated(-a).u_x
    np.testing.assert_allclose(back.U(ZZ), v.u_x.U(ZZ), rtol=0, atol=1e-16)


def test_surface_frame_of_a_vector() -> None:
    v = P.vector(P.exponential(1.0, 0.2), P.exponential(0.5, -0.1))
    shifted = P.vector(P.ShiftedProfile(v.u_x, 0.4), P.ShiftedProfile(v.u_y, -0.3))
    with pytest.raises(ValueError, match="surface frame"):
        P.require_surface_frame(shifted)
    np.testing.assert_allclose(shifted.surface_value, [0.4, -0.3], rtol=1e-15)
    for back in (shifted.to_surface_frame(), P.to_surface_frame(shifted)):
        assert isinstance(back, P.VectorProfile)
        np.testing.assert_array_equal(back.surface_value, [0.0, 0.0])
        P.require_surface_frame(back)
        np.testing.assert_allclose(back.U(ZZ), v.U(ZZ), atol=1e-15)
        np.testing.assert_array_equal(back.dU(ZZ), v.dU(ZZ))


def test_scalar_profile_is_a_current_along_x() -> None:
    u = P.exponential(2.0, 0.1)
    v = P.as_vector(u)
    assert P.as_vector(v) is v and v.u_x is u
    np.testing.assert_array_equal(v.U(ZZ)[:, 1], 0.0)
    np.testing.assert_allclose(v.along(1.0).U(ZZ), np.cos(1.0) * u.U(ZZ), rtol=1e-15)


def test_vector_rejects_what_is_not_a_scalar_profile() -> None:
    with pytest.raises(TypeError, match="u_x must be a scalar Profile"):
        P.vector(0.3, P.uniform())  # type: ignore[arg-type]
    with pytest.raises(TypeError, match="u_y must be a scalar Profile"):
        P.vector(P.uniform(), _pair())  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="theta must be finite"):
        _pair().along(np.nan)


def test_depth_is_checked_against_the_deepest_sample_of_either_component() -> None:
    deep = -np.linspace(0.2, 9.0, 20)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", P.ProfileFitWarning)
        uy = P.sampled(deep, 0.05 * deep, surface_frame=True)
    v = P.vector(_sampled_x(), uy)
    p = v.along(0.3)
    assert deepest_sample(p) == pytest.approx(-9.0)
    with pytest.raises(ValueError, match="shallower than the deepest profile sample"):
        water_column(p, 7.0)
    water_column(p, 9.5)


# --- per-component continuation ------------------------------------------------------------

ZB = -np.arange(1.5, 20.01, 0.75)  # ADCP-like bins


def _smooth_currents() -> tuple[np.ndarray, np.ndarray]:
    ue = 0.6 * np.exp(ZB / 8.0) - 0.1
    un = -0.3 * np.exp(ZB / 5.0) + 0.05 * ZB / 20.0
    return ue, un


@pytest.mark.filterwarnings("ignore::estuarywaves.physics.profiles.ProfileFitWarning")
def test_polynomial_continuation_commutes_with_projection() -> None:
    ue, un = _smooth_currents()
    vx = ex.extrapolate_vector(ZB, ue, un, "polynomial", degree=5)
    assert isinstance(vx.profile, P.VectorProfile)
    np.testing.assert_array_equal(vx.profile.surface_value, [0.0, 0.0])
    zz = np.linspace(ZB.min(), 0.0, 300)
    for th in (0.0, 0.6, 2.2):
        c, s = np.cos(th), np.sin(th)
        scalar = ex.extrapolate(ZB, c * ue + s * un, "polynomial", degree=5)
        proj = vx.along(th)
        for name in ("U", "dU", "d2U"):
            np.testing.assert_allclose(getattr(proj.profile, name)(zz),
                                       getattr(scalar.profile, name)(zz), rtol=0, atol=1e-12)
        assert proj.surface_current == pytest.approx(scalar.surface_current, abs=1e-12)
        # the wave-weighted shear above the deepest bin agrees; below it each fit has its own
        # bounded tail, whose length depends on the data (so δ of long waves differs slightly)
        k = ex.DEFAULT_OMEGA**2 / 9.81
        np.testing.assert_allclose(P.weighted_shear(k, proj.profile, lower=ZB.min()),
                                   P.weighted_shear(k, scalar.profile, lower=ZB.min()),
                                   rtol=1e-10, atol=1e-15)
        np.testing.assert_allclose(proj.delta_k, scalar.delta_k, rtol=1e-2)  # 0.4 % at 25 s
        np.testing.assert_allclose(proj.delta_k[-5:], scalar.delta_k[-5:], rtol=1e-6)


@pytest.mark.parametrize("method", ["shifted", "zero_shear"])
def test_interpolating_continuations_commute_while_the_limiter_is_idle(method) -> None:
    ue, un = _smooth_currents()
    th = 1.1
    vx = ex.extrapolate_vector(ZB, ue, un, method)
    scalar = ex.extrapolate(ZB, np.cos(th) * ue + np.sin(th) * un, method)
    fits = [P.profile_chain(p)[-1] for p in (*vx.profile.components, scalar.profile)]
    assert all(f.report.limited_nodes == 0 for f in fits)  # linear in the data
    zz = np.linspace(ZB.min() - (ZB.max() if method == "shifted" else 0.0), 0.0, 300)
    for name in ("U", "dU"):
        np.testing.assert_allclose(getattr(vx.along(th).profile, name)(zz),
                                   getattr(scalar.profile, name)(zz), rtol=0, atol=1e-12)
    assert vx.z_top == pytest.approx(ZB.max())


def test_vector_continuation_drops_a_bin_from_both_components() -> None:
    ue, un = _smooth_currents()
    un = un.copy()
    un[4] = np.nan
    with pytest.warns(RuntimeWarning, match="1 of 25 bins have NaN"):
        vx = ex.extrapolate_vector(ZB, ue, un, "zero_shear")
    assert vx.dropped == 1 and vx.z.size == 24
    for comp in vx.profile.components:
        assert P.profile_chain(comp)[-1].z.size == 24
    with pytest.raises(ValueError, match="same length"):
        ex.extrapolate_vector(ZB, ue, un[:-1])
    with pytest.raises(ValueError, match="method must be one of"):
        ex.extrapolate_vector(ZB, ue, np.nan_to_num(un), "cubic")


def _cmar():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ds = eio.read_adcp(SAMPLE / "2019-01-17_Long_Beach.txt", timezone="UTC-04:00",
                           instrument_height=0.5, first_bin_range=1.0, bin_size=1.0)
        phase = tidal.tidal_phase(ds)
    return ds, phase


def test_real_adcp_vector_continuation_matches_the_campaign() -> None:
    """Long Beach ADCP, demo settings: the campaign projects then continues, this continues then
    projects.  Polynomial: equal to round-off above the deepest bin.  Smoothing splines (shifted,
    zero shear; s = n σ², σ = 0.01 m/s) are not linear in the data: over every 25th ensemble the
    Earth-frame currents differ by at most 0.039 m/s (median 0.0035) over the measured bins."""
    cfg = config.load_config(SAMPLE / "demo_campaign.toml")
    ds, phase = _cmar()
    axis = phase.attrs["flood_axis_direction_deg"]  # principal axis, degrees going to
    wave_from = (axis + 180.0) % 360.0  # waves travelling along the flood axis
    theta = np.pi / 2 - np.deg2rad(axis)  # the same direction, radians from east
    tp = 10.0
    for ens in (500, 800):
        zs, us = pairing.along_wave_profile(ds, ens, wave_from)
        zs, us = zs[: -cfg.drop_top_bins], us[: -cfg.drop_top_bins]
        e = ds.isel(time=ens)
        good = e["good"].values.astype(bool)
        order = np.argsort(e["z"].values[good])
        z = e["z"].values[good][order][: -cfg.drop_top_bins]
        ue = e["u_east"].values[good][order][: -cfg.drop_top_bins]
        un = e["u_north"].values[good][order][: -cfg.drop_top_bins]
        np.testing.assert_array_equal(z, zs)
        state = campaign_inputs.SeaStateInput(
            index=0, time=e["time"].values, phase="", omega=np.array([1.0]),
            density=np.array([1.0]), hs=1.0, tp=tp, fit={}, wave_dir_from=wave_from, z=zs, u=us,
            adcp_file=0, ensemble=ens, dt_pair=0.0)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            today = campaign_inputs.continuations(cfg, state)
        smoothing = z.size * cfg.noise_m_s**2
        wp = 2 * np.pi / tp
        for method, old in today.items():
            kw = ({"degree": cfg.polynomial_degree} if method == "polynomial"
                  else {"smoothing": smoothing})
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                vx = ex.extrapolate_vector(z, ue, un, method, omega=[wp], g=campaign_inputs.G, **kw)
            new = vx.along(theta)
            off = -old.z_top if method == "shifted" else 0.0
            zz = np.linspace(z[0] + off, z[-1] + off, 200)
            earth_new = new.profile.U(zz) + new.surface_current
            earth_old = old.profile.U(zz) + old.surface_current
            if method == "polynomial":
                np.testing.assert_allclose(earth_new, earth_old, rtol=0, atol=1e-12)
                np.testing.assert_allclose(new.profile.dU(zz), old.profile.dU(zz), atol=1e-12)
                kp = np.array([wp**2 / campaign_inputs.G])
                assert P.weighted_shear(kp, new.profile, lower=z[0]) == pytest.approx(
                    P.weighted_shear(kp, old.profile, lower=z[0]), rel=1e-10)
            else:
                assert np.max(np.abs(earth_new - earth_old)) < 4 * cfg.noise_m_s
            # both describe the same measured bins to within the fit's own misfit
            resid = np.max(np.abs(old.profile.U(zs + off) + old.surface_current - us))
            assert np.max(np.abs(new.profile.U(zs + off) + new.surface_current - us)) < (
                resid + 4 * cfg.noise_m_s)


class _LinearPlusExponential(P.Profile):
    """``a S z + b β (e^{αz} − 1)`` written out, so that the solvers use their generic defaults."""

    def __init__(self, a: float, s: float, b: float, alpha: float, beta: float) -> None:
        self.a, self.s, self.b, self.alpha, self.beta = a, s, b, alpha, beta

    def U(self, z):  # noqa: N802
        z = np.asarray(z, dtype=float)
        return self.a * self.s * z + self.b * self.beta * np.expm1(self.alpha * z)

    def dU(self, z):  # noqa: N802
        z = np.asarray(z, dtype=float)
        return self.a * self.s + self.b * self.alpha * self.beta * np.exp(self.alpha * z)

    def d2U(self, z):  # noqa: N802
        z = np.asarray(z, dtype=float)
        return self.b * self.alpha**2 * self.beta * np.exp(self.alpha * z)


@pytest.mark.parametrize("depth", [None, 3.0])
def test_mixed_linear_and_curved_components_against_an_independent_profile(depth) -> None:
    # the projection's grids come from its parts (uniform level of the curved part only, its
    # length scale); the written-out profile gets the solvers' generic grids, so the two
    # agree to the discretisation error
    s, alpha, beta, th = 0.2, 2.0, 0.15, 0.6
    p = P.vector(P.linear(s), P.exponential(alpha, beta)).along(th)
    ref = _LinearPlusExponential(np.cos(th), s, np.sin(th), alpha, beta)
    _assert_same_profile(p, ref, rtol=1e-14)
    assert not p.is_linear
    assert uniform_level(p) == uniform_level(P.exponential(alpha, beta))
    assert dispersion.profile_length_scale(p) == 1.0 / alpha
    k_p = dispersion.wavenumber(OMEGA, p, G1, depth)
    k_r = dispersion.wavenumber(OMEGA, ref, G1, depth)
    # measured: 4e-11 (deep) and 3e-12 (h = 3), within the solvers' own error estimates
    np.testing.assert_allclose(k_p, k_r, rtol=3e-10)
    ap, am = second_order.kernels(OMEGA, p, g=G1, depth=depth)
    ap0, am0 = second_order.kernels(OMEGA, ref, g=G1, depth=depth)
    np.testing.assert_allclose(ap, ap0, rtol=1e-9)
    np.testing.assert_allclose(am, am0, rtol=1e-9, atol=1e-10)
