"""Wavenumbers and kernels of a curved profile on finite depth against a Chebyshev
collocation of the rotational problem with its own wavenumbers."""

from __future__ import annotations

import numpy as np
import pytest

from estuarywaves.physics import dispersion as D
from estuarywaves.physics import profiles as P
from estuarywaves.physics import second_order as S
from references.finite_depth import (
    collocation_kernels,
    collocation_wavenumber,
)
from support.finite_depth_dispersion import G1, rel


@pytest.mark.parametrize("beta", [0.3, -0.3])
def test_kernels_curved_against_collocation(beta):
    h = 1.0
    prof = P.exponential(2.5, beta)
    om = np.linspace(0.7, 1.9, 8)
    k_ref = collocation_wavenumber(om, prof, h, G1, n=64)
    assert np.max(rel(D.wavenumber(om, prof, G1, h), k_ref)) < 1e-10
    ap, am = S.kernels(om, prof, G1, h)
    rp, rm = collocation_kernels(om, prof, h, G1, n=64, k=k_ref)
    scale = np.max(np.abs(rp))
    assert np.max(np.abs(ap - rp)) < 1e-8 * scale
    assert np.max(np.abs(am - rm)) < 1e-8 * scale
