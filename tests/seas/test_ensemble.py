"""Ensemble statistics at paper scale: the skewness change of an opposing shear against the
exact value from the kernels."""

from __future__ import annotations

import numpy as np
import pytest

from estuarywaves.physics import profiles
from estuarywaves.seas import random_sea, spectra
from estuarywaves.seas.ensemble import run_ensemble
from estuarywaves.theory import narrow_band


@pytest.mark.slow
def test_opposing_shear_skewness_increase_matches_exact_value() -> None:
    """β = 0.3 raises the second-order skewness by the exact value from the kernels (ε = 0.14).

    The independent value is :func:`narrow_band.second_order_skewness` (the exact
    skewness of the simulated second-order sea, from the kernels and the
    component variances) of each profile: +82.1 %.  The paper quotes +86 % for
    the same case from its own simulation (with |A±| instead of signed kernels).
    The leading-order value (+110.8 %) is rejected: the check resolves the
    higher orders.
    """
    om = spectra.omega_grid(1.0)
    dens = spectra.jonswap(om, 0.28, 1.0)
    out, exact, lo = {}, {}, {}
    for name, prof in (("free", profiles.uniform()), ("opp", profiles.exponential(2.5, 0.3))):
        sea = random_sea.sea_state(om, dens, prof, 128, g=1.0)
        res = run_ensemble(sea, 200, 5638.0, 0.1, seed=11)
        out[name] = res
        exact[name] = narrow_band.second_order_skewness(sea.energy, sea.a_plus, sea.a_minus)
        lo[name] = narrow_band.leading_order_skewness(sea.energy, sea.a_plus, sea.a_minus)
        m = res.nonlinear.moments
        assert abs(m["skewness"] - exact[name]) < 3 * m["skewness_se"], name
    f, o = (out[k].paired_skewness for k in ("free", "opp"))
    change = o["difference"] / f["difference"] - 1.0
    ratio = o["difference"] / f["difference"]
    # SE of the ratio as if the two estimates were independent; they share random
    # numbers and are positively correlated, so this overstates it
    se = ratio * np.hypot(o["se"] / o["difference"], f["se"] / f["difference"])
    expected = exact["opp"] / exact["free"] - 1.0
    assert abs(change - expected) < 3 * se, (change, expected, se)
    assert abs(change - (lo["opp"] / lo["free"] - 1.0)) > 10 * se
