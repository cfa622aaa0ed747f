"""The vertical integrator: its compiled and array paths give the same numbers."""

from __future__ import annotations

import numpy as np

from estuarywaves.physics import vertical


def _problem(m: int, seed: int = 1, n: int = 400):
    rng = np.random.default_rng(seed)
    return (rng.uniform(0.01, 2.0, (n + 1, m)), rng.uniform(0.01, 2.0, (n, m)),
            rng.uniform(0.01, 0.1, n), rng.uniform(0.1, 1.0, m), rng.uniform(0.1, 1.0, m),
            rng.uniform(0.5, 2.0, m))


def test_compiled_homogeneous_equals_the_array_path_to_the_last_bit():
    """Many columns go to the compiled loop; per-column and shared steps, and a column that
    overflows (NaN in both), give identical bits."""
    c0, cm, h, y0, v0, sc = _problem(60)
    c0[:, 3] = cm[:, 3] = 1e300
    with np.errstate(all="ignore"):
        ref = vertical._homogeneous_arrays(c0, cm, h, y0, v0, sc, False)
    out = vertical.homogeneous(c0, cm, h, y0, v0, sc)
    for a, b in zip(ref, out, strict=True):
        np.testing.assert_array_equal(a, b)
    assert np.isnan(out[0][3])
    h2 = np.random.default_rng(2).uniform(0.01, 0.1, (400, 60))
    ref = vertical._homogeneous_arrays(c0[:, 4:], cm[:, 4:], h2[:, 4:], y0[4:], v0[4:],
                                       sc[4:], False)
    out = vertical.homogeneous(c0[:, 4:], cm[:, 4:], h2[:, 4:], y0[4:], v0[4:], sc[4:])
    for a, b in zip(ref, out, strict=True):
        np.testing.assert_array_equal(a, b)


def test_homogeneous_solves_the_constant_coefficient_problem():
    """``Y'' = κ² Y`` from ``(1, κ)`` at the bottom: ``Y ∝ e^{κz}``, so the top state has
    ``V/Y = κ`` to RK4 accuracy (an independent closed form)."""
    m, n = 30, 200
    kappa = np.linspace(0.2, 3.0, m)
    c = np.tile(kappa**2, (n + 1, 1))
    y, v = vertical.homogeneous(c, c[:-1], np.full(n, 0.01), np.ones(m), kappa, kappa)
    np.testing.assert_allclose(v / y, kappa, rtol=1e-12)
