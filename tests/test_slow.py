"""Longer checks (``make slow``): production-size kernels and a paper-scale ensemble."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from estuarywaves import profiles, second_order, simulate, spectra
from estuarywaves.dispersion import CriticalLayerWarning
from estuarywaves.ensemble import run_ensemble

pytestmark = pytest.mark.slow


@pytest.mark.parametrize("beta", [0.3, -0.3])
def test_production_kernels_accurate_to_1e_6(beta: float) -> None:
    om = spectra.omega_grid(1.0)
    dens = spectra.jonswap(om, 0.28, 1.0)
    w, _, _ = simulate.equal_energy_components(om, dens, 128)
    prof = profiles.exponential(2.5, beta)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CriticalLayerWarning)
        ap, am = second_order.kernels(w, prof, 1.0)
        rp, rm = second_order.kernels(w, prof, 1.0, n_steps=1024)
    scale = np.abs(rp).max()
    assert np.abs(ap - rp).max() < 1e-6 * scale
    assert np.abs(am - rm).max() < 1e-6 * scale


def test_opposing_shear_skewness_increase_matches_paper_scale() -> None:
    """β = 0.3 raises the second-order skewness by roughly the paper's +86% (ε = 0.14)."""
    om = spectra.omega_grid(1.0)
    dens = spectra.jonswap(om, 0.28, 1.0)
    out = {}
    for name, prof in (("free", profiles.uniform()), ("opp", profiles.exponential(2.5, 0.3))):
        sea = simulate.sea_state(om, dens, prof, 128, g=1.0)
        res = run_ensemble(sea, 200, 5638.0, 0.1, seed=11)
        out[name] = res.nonlinear.moments
    change = out["opp"]["skewness"] / out["free"]["skewness"] - 1.0
    se = np.hypot(out["opp"]["skewness_se"] / out["free"]["skewness"],
                  out["free"]["skewness_se"] * out["opp"]["skewness"] / out["free"]["skewness"]**2)
    assert 0.6 < change < 1.1, (change, se)
