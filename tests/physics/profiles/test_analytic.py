"""Closed-form current profiles: derivatives, vectorisation, shear sign and bad parameters."""

from __future__ import annotations

import numpy as np
import pytest

from estuarywaves.physics import profiles as P
from support.profile_samples import Z_SAMPLES


@pytest.mark.parametrize("beta", [-0.3, 0.3])
def test_exponential_derivatives_match_finite_differences(beta: float) -> None:
    p = P.exponential(2.5, beta)
    z = np.linspace(-3.0, -0.01, 50)
    h = 1e-5
    fd1 = (p.U(z + h) - p.U(z - h)) / (2 * h)
    fd2 = (p.dU(z + h) - p.dU(z - h)) / (2 * h)
    np.testing.assert_allclose(p.dU(z), fd1, rtol=1e-8)
    np.testing.assert_allclose(p.d2U(z), fd2, rtol=1e-8)
    assert p.U(0.0) == 0.0
    assert np.isclose(float(p.dU(0.0)), 2.5 * beta)


def test_profiles_are_vectorised_over_any_shape() -> None:
    z = -np.linspace(0.0, 2.0, 12).reshape(3, 4)
    for p in (P.linear(0.2), P.exponential(2.5, 0.3), P.sampled(Z_SAMPLES, 0.1 * Z_SAMPLES)):
        for f in (p.U, p.dU, p.d2U):
            assert np.shape(f(z)) == (3, 4)


def test_sign_convention_of_shear() -> None:
    z = np.linspace(-2.0, 0.0, 11)
    assert np.all(P.exponential(2.5, 0.3).dU(z) > 0)  # opposing
    assert np.all(P.exponential(2.5, -0.3).dU(z) < 0)  # following
    assert P.linear(0.4).is_linear and not P.exponential(2.5, 0.3).is_linear


def test_analytic_profiles_reject_bad_parameters() -> None:
    with pytest.raises(ValueError, match="alpha must be > 0"):
        P.exponential(-1.0, 0.3)
    with pytest.raises(ValueError, match="beta must be finite"):
        P.exponential(2.5, np.nan)
    with pytest.raises(ValueError, match="shear must be finite"):
        P.linear(np.inf)
