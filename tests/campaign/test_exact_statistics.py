"""The exact columns of one prediction against the theory they come from."""

from __future__ import annotations

import numpy as np
import pytest

import estuarywaves as ew
from estuarywaves.campaign import exact_statistics
from estuarywaves.theory import (
    leading_order_skewness,
    line_sampling,
    sea_quadratic_form,
    second_order_tails,
)


def _sea():
    w = np.linspace(0.3, 2.5, 800)
    return ew.sea_state(w, ew.jonswap(w, 2.0, 2 * np.pi / 9), ew.exponential(0.3, 0.2),
                        n_components=48, depth=25.0)


def test_tail_columns_are_the_theory_of_the_same_sea():
    sea = _sea()
    cols = exact_statistics.tail_columns(sea, largest_n=(100,))
    tails = second_order_tails(sea, exact_statistics.EXACT_LEVELS, hs=sea.hs)
    assert cols["exact_rogue"] == pytest.approx(tails.at(1.25), rel=1e-12)
    assert np.allclose(cols["exact_crest"], tails.crest, rtol=1e-12)
    assert cols["exact_skewness"] == pytest.approx(
        leading_order_skewness(sea.energy, sea.a_plus, sea.a_minus), rel=1e-12)
    assert cols["exact_components"] == 48
    assert cols["exact_cutoff_hz"] == pytest.approx(sea.edges[-1] / (2 * np.pi))
    # the largest crest among 1000 waves lies above the Rayleigh-Poisson one, and among
    # 100 waves (σ units) below it
    rayleigh_1000 = np.sqrt(np.log(1000) / 8)
    assert cols["exact_largest_crest_1000"] > rayleigh_1000
    assert cols["exact_largest_crest"][0] < 4 * cols["exact_largest_crest_1000"]
    # the exact probability against its unbiased reference
    ls = line_sampling([sea_quadratic_form(sea)], [1.25], samples=20_000, seed=3)
    assert abs(cols["exact_rogue"] / ls.crest[0, 0] - 1) < 4 * ls.crest_se(0, 0) / ls.crest[0, 0]


def test_count_z_score():
    assert exact_statistics.count_z_score(110, 10_000, 0.01) == pytest.approx(
        10 / np.sqrt(10_000 * 0.01 * 0.99))
    assert np.isnan(exact_statistics.count_z_score(0, 0, 0.01))
    assert np.isnan(exact_statistics.count_z_score(3, 10, np.nan))


def test_a_prediction_with_its_reference_and_sensitivity():
    from estuarywaves.campaign import shear_effect

    w = np.linspace(0.3, 3.5, 1000)  # beyond 4 f_p
    s = ew.jonswap(w, 2.0, 2 * np.pi / 9)
    settings = shear_effect.SimulationSettings(realisations=0, exact_components=32,
                                               reference_samples=20_000, seed=5,
                                               exact_sensitivity=True)
    r = shear_effect.analyse_profile(w, s, ew.exponential(0.3, 0.2), "exp", settings, depth=25.0)
    assert r.exact_components == 32 and np.isfinite(r.exact_rogue)
    assert abs(r.exact_rogue / r.exact_rogue_reference - 1) < 4 * (
        r.exact_rogue_reference_se / r.exact_rogue_reference)
    # the tail above 3 f_p adds bound waves: cutting it lowers the probability; 2N moves it little
    assert r.exact_rogue_cut3 < r.exact_rogue_cut4 < r.exact_rogue * 1.001
    assert abs(r.exact_rogue_double_n / r.exact_rogue - 1) < 0.03
    off = shear_effect.analyse_profile(w, s, ew.uniform(), "u", shear_effect.SimulationSettings(
        realisations=0, exact_tails=False))
    assert np.isnan(off.exact_rogue) and off.exact_components == 0


def test_a_prediction_without_its_narrow_band_references_keeps_its_exact_statistics():
    """``narrowband=False`` leaves the exact statistics as they are, to the last bit, and the
    narrow-band references NaN with a note that says why."""
    from estuarywaves.campaign import shear_effect

    w = np.linspace(0.3, 2.0, 400)
    s = ew.jonswap(w, 2.0, 0.7)
    prof = ew.exponential(0.3, 0.2)
    full = shear_effect.analyse_profile(w, s, prof, "exp", shear_effect.SimulationSettings(
        realisations=0), depth=25.0)
    lean = shear_effect.analyse_profile(w, s, prof, "exp", shear_effect.SimulationSettings(
        realisations=0, narrowband=False), depth=25.0)
    assert np.isfinite(full.nb_rogue) and np.isfinite(full.a_plus_mm)
    assert np.isnan(lean.nb_rogue) and np.isnan(lean.a_plus_mm) and not lean.valid
    assert "narrow-band references not computed" in lean.validity_note
    for key in ("exact_rogue", "exact_skewness", "exact_largest_crest_1000", "steepness"):
        assert getattr(lean, key) == getattr(full, key), key


def _kinked_continuation():
    """A zero-shear continuation like a measured ebb profile's: a noisy top bin, so the
    taper above it carries |U''| of about 2 /s over half a metre."""
    from estuarywaves.fielddata import extrapolation

    z = np.arange(-28.5, -6.0, 1.0)
    u = -0.1 - 0.1 * (z + 28.5) / 22.0
    u[-1] += 0.2
    return extrapolation.zero_shear(z, u).profile


@pytest.mark.parametrize(("case", "rtol"), [("exponential", 1e-6), ("zero_shear", 1e-4)])
def test_the_exact_statistics_kernels_are_converged_in_their_steps(case, rtol, monkeypatch):
    """The exact rogue probability and skewness on ``EXACT_PAIR_STEPS`` against four times
    the steps.  On the smooth profile RK4 converges as h⁴ (32 steps would miss by 6e-6);
    the continuation's taper is a kink in U''', where the error is a few 1e-5."""
    from estuarywaves.campaign import shear_effect

    w = np.linspace(0.25, 2.8, 2000)
    s = ew.jonswap(w, 2.3, 2 * np.pi / 12.5) if case == "zero_shear" else ew.jonswap(
        w, 2.0, 2 * np.pi / 8)
    prof, depth = ((_kinked_continuation(), 29.7) if case == "zero_shear"
                   else (ew.exponential(0.4, 0.6), None))
    steps = exact_statistics.EXACT_PAIR_STEPS
    found = {}
    for n in (steps, 4 * steps):
        sea, _ = shear_effect.prediction_sea(w, s, prof, 32, 9.81, depth, n_steps=n)
        found[n] = (second_order_tails(sea, [1.25], hs=sea.hs).crest[0],
                    leading_order_skewness(sea.energy, sea.a_plus, sea.a_minus))
    for got, ref in zip(found[steps], found[4 * steps], strict=True):
        assert got == pytest.approx(ref, rel=rtol)
    # the prediction's exact statistics take their steps from EXACT_PAIR_STEPS
    settings = shear_effect.SimulationSettings(realisations=0, exact_components=32)
    r = shear_effect.analyse_profile(w, s, prof, case, settings, depth=depth)
    monkeypatch.setattr(exact_statistics, "EXACT_PAIR_STEPS", 4 * steps)
    fine = shear_effect.analyse_profile(w, s, prof, case, settings, depth=depth)
    assert fine.exact_rogue != r.exact_rogue
    assert fine.exact_rogue == pytest.approx(r.exact_rogue, rel=rtol)
