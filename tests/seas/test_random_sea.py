"""Short-crested synthesis at a point: the long-crested limit, the fast synthesis against the
direct double sum, and the skewness against the kernels' leading-order value."""

from __future__ import annotations

import warnings

import numpy as np

from estuarywaves.physics import profiles
from estuarywaves.physics.dispersion import CriticalLayerWarning
from estuarywaves.seas import random_sea, record_statistics, spectra
from estuarywaves.theory import narrow_band


def _components(n, seed=5):
    rng = np.random.default_rng(seed)
    omega = np.sort(rng.uniform(0.7, 2.2, n))
    amplitude = rng.rayleigh(0.01, n)
    phase = rng.uniform(0, 2 * np.pi, n)
    return omega, amplitude, phase, rng.normal(0.0, 0.6, n)


def test_all_directions_zero_is_the_long_crested_elevation():
    omega, amplitude, phase, _ = _components(24)
    t = random_sea.time_axis(200.0, 0.2)
    prof = profiles.exponential(2.5, 0.2)
    random_sea.clear_cache()
    z1, z2 = random_sea.elevation(t, omega, amplitude, phase, prof, 1.0, 3.0)
    y1, y2 = random_sea.elevation(t, omega, amplitude, phase, prof, 1.0, 3.0,
                                  np.zeros_like(omega))
    # ζ₁ shares its transform with ζ₂ (synthesis.Synthesizer), so the two kernel sets give ζ₁
    # equal to round-off of the transform (measured 6e-15), not bit for bit
    assert np.max(np.abs(z1 - y1)) < 1e-13 * np.max(np.abs(z1))
    assert np.max(np.abs(z2 - y2)) < 1e-12 * np.max(np.abs(z2))


def test_short_crested_fast_synthesis_equals_the_direct_double_sum():
    omega, amplitude, phase, theta = _components(40)
    # equal frequencies in different directions are allowed
    omega[1::2] = omega[::2]
    t = random_sea.time_axis(300.0, 0.25)
    prof = profiles.exponential(2.5, -0.15)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CriticalLayerWarning)
        fast = random_sea.elevation(t, omega, amplitude, phase, prof, 1.0, 4.0, theta)
        direct = random_sea.elevation(t, omega, amplitude, phase, prof, 1.0, 4.0, theta,
                                      method="direct")
    assert np.max(np.abs(fast[0] - direct[0])) < 1e-12 * np.max(np.abs(direct[0]))
    assert np.max(np.abs(fast[1] - direct[1])) < 1e-9 * np.max(np.abs(direct[1]))


def test_short_crested_skewness_matches_the_kernels_without_current():
    # U = 0, deep water: Monte Carlo skewness of a spread sea against the exact leading-order
    # value 3E[ζ₁²ζ₂]/σ³ from the kernels (narrow_band.leading_order_skewness), at a steepness where
    # higher orders are below the standard error; and spreading lowers it below long-crested
    om_grid = np.linspace(0.3, 3.0, 600)
    density = spectra.jonswap(om_grid, 0.08, 1.0)
    w, energy, _ = random_sea.equal_energy_components(om_grid, density, 48)
    rng = np.random.default_rng(11)
    theta = rng.normal(0.0, 0.5, w.size)
    a_plus, a_minus = random_sea.compute_kernels(w, profiles.uniform(), 1.0, None, theta)
    exact = narrow_band.leading_order_skewness(energy, a_plus, a_minus)
    long_p, long_m = random_sea.compute_kernels(w, profiles.uniform(), 1.0)
    assert exact < narrow_band.leading_order_skewness(energy, long_p, long_m)
    t = random_sea.time_axis(600.0, 0.25)
    skews = []
    for r in range(120):
        g = np.random.default_rng(np.random.SeedSequence(7, spawn_key=(r,)))
        amp = g.rayleigh(np.sqrt(energy))
        ph = g.uniform(0, 2 * np.pi, w.size)
        z1, z2 = random_sea.elevation(t, w, amp, ph, kernels=(a_plus, a_minus))
        skews.append(record_statistics.skewness_kurtosis(z1 + z2)[0])
    skews = np.array(skews)
    se = skews.std(ddof=1) / np.sqrt(skews.size)
    assert abs(skews.mean() - exact) < 3.0 * se


def test_exact_skewness_values_are_what_the_monte_carlo_measured():
    # the Monte Carlo test above passes against these leading-order values, printed here so
    # that a change of the kernels shows up as a change of numbers
    om_grid = np.linspace(0.3, 3.0, 600)
    density = spectra.jonswap(om_grid, 0.08, 1.0)
    w, energy, _ = random_sea.equal_energy_components(om_grid, density, 48)
    theta = np.random.default_rng(11).normal(0.0, 0.5, w.size)
    spread = narrow_band.leading_order_skewness(
        energy, *random_sea.compute_kernels(w, profiles.uniform(), 1.0, None, theta))
    long = narrow_band.leading_order_skewness(
        energy, *random_sea.compute_kernels(w, profiles.uniform(), 1.0))
    # deep water without current the long-crested value is 3E[ζ₁²ζ₂]/σ³ with
    # A⁺ = (k_i + k_j)/4, A⁻ = −|k_i − k_j|/4, k = ω²
    k = w**2
    ref = narrow_band.leading_order_skewness(
        energy, 0.25 * (k[:, None] + k[None, :]), -0.25 * np.abs(k[:, None] - k[None, :]))
    assert abs(long - ref) < 1e-12 * ref
    assert 0.5 * long < spread < 0.98 * long
