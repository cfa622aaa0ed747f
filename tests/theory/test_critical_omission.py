"""Effect of critical-layer omissions: kernel skewness against exact averages, and recovery."""

from __future__ import annotations

import itertools
import warnings

import numpy as np
import pytest

from estuarywaves.physics import profiles, second_order
from estuarywaves.physics.dispersion import CriticalLayerWarning
from estuarywaves.seas import random_sea, spectra
from estuarywaves.theory import critical_omission as co


def _phase_average_m3(a, ap, am, m=8):
    """E over uniform phases of ζ₁² ζ₂ (t = 0), exact on an m-point grid per phase."""
    n = a.size
    grid = 2 * np.pi * np.arange(m) / m
    total = 0.0
    for psi in itertools.product(grid, repeat=n):
        psi = np.asarray(psi)
        z1 = np.sum(a * np.cos(psi))
        s = psi[:, None] + psi[None, :]
        d = psi[:, None] - psi[None, :]
        am0 = am.copy()
        np.fill_diagonal(am0, 0.0)
        z2 = np.sum(np.outer(a, a) * (ap * np.cos(s) + am0 * np.cos(d)))
        total += z1**2 * z2
    return total / m**n


def _random_symmetric(rng, n):
    x = rng.normal(size=(n, n))
    return 0.5 * (x + x.T)


def test_kernel_skewness_matches_exact_phase_average() -> None:
    rng = np.random.default_rng(5)
    a = np.array([0.3, 0.7, 0.5])
    ap, am = _random_symmetric(rng, 3), _random_symmetric(rng, 3)
    sigma = np.sqrt(0.5 * np.sum(a**2))
    exact = 3.0 * _phase_average_m3(a, ap, am) / sigma**3
    got = co.kernel_skewness(ap, am, a, random_amplitudes=False)
    assert got == pytest.approx(exact, rel=1e-12)


def test_kernel_skewness_with_rayleigh_amplitudes() -> None:
    # a_i² ~ exponential(mean ā_i²): average the phase average over a 3-point Gauss-Laguerre
    # rule in each a_i² (exact: ζ₁²ζ₂ is quadratic in each a_i²)
    rng = np.random.default_rng(8)
    rms = np.array([0.4, 0.9])
    ap, am = _random_symmetric(rng, 2), _random_symmetric(rng, 2)
    x, w = np.polynomial.laguerre.laggauss(3)
    m3 = 0.0
    for (x1, w1), (x2, w2) in itertools.product(zip(x, w, strict=True), repeat=2):
        a = np.sqrt(np.array([x1, x2]) * rms**2)
        m3 += w1 * w2 * _phase_average_m3(a, ap, am)
    sigma = np.sqrt(0.5 * np.sum(rms**2))
    got = co.kernel_skewness(ap, am, rms, random_amplitudes=True)
    assert got == pytest.approx(3.0 * m3 / sigma**3, rel=1e-12)


def test_kernel_skewness_narrow_band_limit() -> None:
    # equal wavenumbers, Stokes kernels: λ₃ = 3kσ = 6σA⁺ exactly for Rayleigh amplitudes
    k, n = 0.7, 40
    ap = np.full((n, n), k / 2)
    am = np.zeros((n, n))
    rms = np.full(n, 0.05)
    sigma = np.sqrt(0.5 * np.sum(rms**2))
    assert co.kernel_skewness(ap, am, rms) == pytest.approx(3 * k * sigma, rel=1e-13)


def _components(n=48):
    w = spectra.omega_grid(1.0, 8001)
    s = spectra.jonswap(w, 0.28, 1.0)
    wi, e, _ = random_sea.equal_energy_components(w, s, n)
    return wi, np.sqrt(2 * e)


def _band(n, lo):
    i, j = np.indices((n, n))
    return (np.abs(i - j) <= 2) & (np.minimum(i, j) >= lo) & (i != j)


class _Info:
    def __init__(self, k, crit_p, crit_m):
        self.k, self.critical_plus, self.critical_minus = k, crit_p, crit_m


def test_estimate_is_exact_for_shear_free_kernels() -> None:
    # without current the ratio is 1 everywhere: the neighbours recover the omitted entries
    w, amp = _components()
    k = w**2
    ap = 0.25 * (k[:, None] + k[None, :])
    am = -0.25 * np.abs(k[:, None] - k[None, :])
    crit = _band(w.size, 30)
    true = co.kernel_skewness(ap, am, amp) - co.kernel_skewness(ap, np.where(crit, 0, am), amp)
    eff = co.omission_effect(ap, np.where(crit, 0, am), _Info(k, np.zeros_like(crit), crit), amp)
    assert eff.n_pairs == int(np.triu(crit).sum())
    for v in (eff.skewness_effect, eff.skewness_effect_lo, eff.skewness_effect_hi):
        assert v == pytest.approx(true, rel=1e-10)
    assert eff.exceedance_effect > 0 if true > 0 else eff.exceedance_effect < 0


@pytest.mark.parametrize("beta", [0.3, -0.15])
def test_estimate_brackets_omitted_entries_on_sheared_kernels(beta: float) -> None:
    # regular kernels of the paper's profiles; pretend a band of close high-frequency
    # difference pairs and a block of sum pairs were omitted: the bracket holds the truth
    w, amp = _components()
    ap, am, info = second_order.kernels(w, profiles.exponential(2.5, beta), 1.0, return_info=True)
    assert info.n_critical == 0
    crit_m = _band(w.size, 30)
    crit_p = np.zeros_like(crit_m)
    crit_p[40:44, 40:44] = True
    zp, zm = np.where(crit_p, 0, ap), np.where(crit_m, 0, am)
    true = co.kernel_skewness(ap, am, amp) - co.kernel_skewness(zp, zm, amp)
    eff = co.omission_effect(zp, zm, _Info(info.k, crit_p, crit_m), amp)
    assert eff.skewness_effect_lo <= true <= eff.skewness_effect_hi
    assert eff.skewness_effect == pytest.approx(true, rel=0.1)
    assert eff.unresolved == 0


def test_real_critical_layers_give_a_finite_effect() -> None:
    # following exponential profile, deep current 0.3 (g = 1): close high-frequency
    # difference pairs are critical (docs/second_order.md §7)
    w = np.linspace(2.0, 4.1, 24)
    amp = np.full(w.size, 0.01)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CriticalLayerWarning)
        ap, am, info = second_order.kernels(w, profiles.exponential(2.5, -0.3), 1.0,
                                            return_info=True)
    assert info.n_critical > 0
    eff = co.omission_effect(ap, am, info, amp)
    assert eff.n_pairs == info.n_critical
    vals = [eff.skewness_effect, eff.skewness_effect_lo, eff.skewness_effect_hi,
            eff.exceedance_effect]
    assert np.all(np.isfinite(vals))
    assert eff.skewness_effect_lo <= eff.skewness_effect <= eff.skewness_effect_hi
    # set-down (A⁻ < 0) is what was left out: removing it raised λ₃, restoring lowers it
    assert eff.skewness_effect < 0
    assert eff.skewness_bound >= abs(eff.skewness_effect)


def test_sea_state_results_carry_the_omission_effect() -> None:
    from estuarywaves.campaign import shear_effect

    w = spectra.omega_grid(1.0, 4001)
    s = spectra.jonswap(w, 0.28, 1.0)
    settings = shear_effect.SimulationSettings(n_components=64, realisations=3,
                                               duration_peak_periods=60, seed=4)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        res = shear_effect.analyse_sea_state(w, s, {"following": profiles.exponential(2.5, -0.3)},
                                             settings, g=1.0)
    free, fol = res
    assert free.critical_pairs == 0 and free.omission_skewness == 0.0 and not free.omission_flag
    assert fol.critical_pairs > 0
    assert fol.omission_skewness_lo <= fol.omission_skewness <= fol.omission_skewness_hi
    bound = max(abs(fol.omission_skewness_lo), abs(fol.omission_skewness_hi))
    rogue_bound = max(abs(fol.omission_rogue_lo), abs(fol.omission_rogue_hi))
    expected = bound > fol.mc_skewness_se or rogue_bound > 0.5 * (fol.mc_rogue_hi - fol.mc_rogue_lo)
    assert fol.omission_flag == expected
    row = fol.as_row()
    assert {"omission_skewness", "omission_rogue", "omission_flag"} <= set(row)
