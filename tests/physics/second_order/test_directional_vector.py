"""Directional kernels on vector currents: rotations, veering profiles and the independent
three-dimensional collocation (``directional_reference.collocation_directional_kernels``)."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from estuarywaves.physics import profiles, second_order
from estuarywaves.physics.dispersion import CriticalLayerWarning
from references.directional import collocation_directional_kernels

VEER = (profiles.exponential(2.5, 0.25), profiles.exponential(1.2, 0.15))
OM = np.array([0.8, 1.1, 1.45, 1.9])
TH = np.array([0.0, 0.5, -0.3, 0.9])


def _rel(a, b, scale):
    return float(np.abs(a - b).max() / scale)


def _kernels(*args, **kwargs):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CriticalLayerWarning)
        return second_order.directional_kernels(*args, return_info=True, **kwargs)


@pytest.mark.parametrize("depth", [3.0, 8.0])
def test_veering_current_against_three_dimensional_collocation(depth):
    # the collocation forms (V·∇)V directly in complex form, with its own wavenumbers
    ref_p, ref_m = collocation_directional_kernels(OM, TH, *VEER, depth, 1.0, n=64)
    a_p, a_m, info = _kernels(OM, TH, profiles.vector(*VEER), 1.0, depth, n_steps=512)
    assert info.n_critical == 0 and info.n_resonant == 0
    scale = np.abs(ref_p).max()
    assert _rel(a_p, ref_p, scale) < 1e-9
    assert _rel(a_m, ref_m, scale) < 1e-9


def test_two_discretisations_agree_on_a_curved_veering_profile_on_finite_depth():
    om = np.repeat(np.linspace(0.6, 2.4, 8), 3)
    th = np.tile([-0.6, 0.1, 0.8], 8)
    prof = profiles.vector(*VEER)
    a = _kernels(om, th, prof, 1.0, 3.0, n_steps=256)
    b = _kernels(om, th, prof, 1.0, 3.0, n_steps=1024, estimate_error=False)
    scale = np.abs(b[0]).max()
    keep = ~a[2].omitted_minus
    assert _rel(a[0], b[0], scale) < 1e-6
    assert np.abs(a[1] - b[1])[keep].max() / scale < 1e-6
    # and the Richardson estimate bounds the difference
    assert np.all(np.abs(a[0] - b[0]) <= a[2].error_plus + 1e-14 * scale)


@pytest.mark.parametrize("angle", [0.4, -2.3])
def test_common_rotation_of_waves_and_current(angle):
    prof = profiles.vector(*VEER)
    a = _kernels(OM, TH, prof, 1.0, 3.0)
    b = _kernels(OM, TH + angle, prof.rotated(angle), 1.0, 3.0)
    scale = np.abs(a[0]).max()
    assert _rel(b[0], a[0], scale) < 1e-12
    assert _rel(b[1], a[1], scale) < 1e-12
    assert np.array_equal(a[2].critical_minus, b[2].critical_minus)


def test_reflection_about_the_direction_of_a_current_that_does_not_turn():
    # current along a fixed direction φ: waves at φ + δ and φ − δ are mirror images
    phi = 0.7
    base = profiles.exponential(2.5, 0.3)
    prof = profiles.vector(profiles.exponential(2.5, 0.3 * np.cos(phi)),
                           profiles.exponential(2.5, 0.3 * np.sin(phi)))
    delta = np.array([-0.9, 0.2, 0.6, 1.4])
    om = np.array([0.8, 1.0, 1.3, 1.7])
    a = _kernels(om, phi + delta, prof, 1.0, 2.5)
    b = _kernels(om, phi - delta, prof, 1.0, 2.5)
    c = _kernels(om, delta, base, 1.0, 2.5)
    scale = np.abs(a[0]).max()
    for x, y in ((a, b), (a, c)):
        assert _rel(x[0], y[0], scale) < 1e-10
        assert _rel(x[1], y[1], scale) < 1e-10


def test_vector_profile_along_x_equals_the_scalar_profile():
    base = profiles.exponential(2.5, 0.3)
    om = np.repeat(np.linspace(0.7, 2.0, 4), 3)
    th = np.tile([-1.0, 0.2, 0.9], 4)
    a = _kernels(om, th, base, 1.0, 4.0)
    b = _kernels(om, th, profiles.vector(base, profiles.uniform()), 1.0, 4.0)
    scale = np.abs(a[0]).max()
    assert _rel(a[0], b[0], scale) < 1e-13 and _rel(a[1], b[1], scale) < 1e-13


def test_all_directions_equal_on_a_veering_current_is_the_projected_long_crested_case():
    theta = 0.35
    prof = profiles.vector(*VEER)
    om = np.linspace(0.6, 2.2, 10)
    a_p, a_m, info = _kernels(om, np.full(om.size, theta), prof, 1.0, 3.0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CriticalLayerWarning)
        r_p, r_m, r_info = second_order.kernels(om, prof.along(theta), 1.0, 3.0,
                                                return_info=True)
    tiny = 1e-13 * np.abs(r_p).max()
    assert np.all(np.abs(a_p - r_p) <= info.error_plus + r_info.error_plus + tiny)
    assert np.all(np.abs(a_m - r_m) <= info.error_minus + r_info.error_minus + tiny)


def test_batched_dispersion_towards_many_directions_equals_one_direction_at_a_time():
    from estuarywaves.physics import dispersion

    prof = profiles.vector(*VEER)
    rng = np.random.default_rng(2)
    om = rng.uniform(0.6, 2.2, 12)
    th = rng.uniform(-np.pi, np.pi, 12)
    th[:3] = [0.0, 0.5 * np.pi, np.pi]          # along the axes: one component only
    k = dispersion.wavenumber_towards(om, th, prof, 1.0, 3.0)
    one = np.array([dispersion.wavenumber(np.array([w]), prof.along(t), 1.0, 3.0)[0]
                    for w, t in zip(om, th, strict=True)])
    assert np.max(np.abs(k / one - 1.0)) < 1e-12
    z = np.linspace(-3.0, 0.0, 201)
    batched = dispersion.linear_modes_towards(om, th, k, prof, z, 3.0)
    for j in (0, 4, 11):
        single = dispersion.linear_modes(om[j:j + 1], k[j:j + 1], prof.along(th[j]), z, 3.0)
        assert np.allclose(batched.phi[:, j], single.phi[:, 0], rtol=1e-12, atol=1e-14)
        assert np.allclose(batched.dU[:, j], single.dU[:, 0], rtol=1e-13, atol=1e-15)


def test_compiled_and_vectorised_solvers_agree():
    om = np.repeat(np.linspace(0.6, 2.4, 6), 4)
    th = np.tile([-1.0, -0.2, 0.6, 2.0], 6)
    prof = profiles.vector(*VEER)
    a = _kernels(om, th, prof, 1.0, 3.0, compiled=True)
    b = _kernels(om, th, prof, 1.0, 3.0, compiled=False)
    scale = np.abs(b[0]).max()
    assert _rel(a[0], b[0], scale) < 1e-13 and _rel(a[1], b[1], scale) < 1e-13
    assert np.array_equal(a[2].critical_plus, b[2].critical_plus)
    assert np.array_equal(a[2].critical_minus, b[2].critical_minus)
    assert np.allclose(a[2].z_critical_minus, b[2].z_critical_minus, equal_nan=True)
    assert np.allclose(a[2].error_plus, b[2].error_plus, rtol=1e-6, atol=1e-15 * scale)


def test_process_pools_still_work_after_the_compiled_solver_ran():
    # the compiled loops must not leave a threading runtime that a fork cannot survive
    from estuarywaves.seas import ensemble, random_sea, spectra

    om = np.repeat(np.linspace(0.7, 2.0, 4), 2)
    th = np.tile([0.0, 0.6], 4)
    _kernels(om, th, profiles.vector(*VEER), 1.0, 3.0, compiled=True, workers=2)
    w = spectra.omega_grid(1.0, 2001)
    sea = random_sea.sea_state(w, spectra.jonswap(w, 0.1, 1.0), profiles.uniform(), 32, g=1.0)
    res = ensemble.run_ensemble(sea, 4, 200.0, 0.25, seed=1, workers=2)
    assert res.n_realisations == 4
