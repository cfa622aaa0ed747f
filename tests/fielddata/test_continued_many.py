"""The continuations of many noisy copies of one profile at once against one at a time."""

from __future__ import annotations

import numpy as np
import pytest

from estuarywaves.fielddata import extrapolation
from estuarywaves.physics.profiles import measured


def _copies(rows: int, seed: int):
    z = np.linspace(-24.0, -5.0, 20)
    u = -0.4 * np.exp(z / 8.0) + 0.05
    rng = np.random.default_rng(seed)
    return z, u + 0.02 * rng.standard_normal((rows, z.size))


@pytest.mark.parametrize(("method", "smoothing"), [("zero_shear", 20 * 0.01**2),
                                                   ("zero_shear", 0.0), ("shifted", 0.002)])
def test_continued_many_is_continued_row_by_row(method: str, smoothing: float,
                                                monkeypatch) -> None:
    """Every row's profile, its slope and curvature (above and below the bins, and across the
    taper layer) and its tail length are those of :func:`continued` to round-off, on noisy
    copies where the shape-preserving limiter works on most rows."""
    z, us = _copies(40, 3)
    limited = []
    real = measured._shape_preserving

    def counting(*args):
        fit, n = real(*args)
        limited.append(n)
        return fit, n

    monkeypatch.setattr(measured, "_shape_preserving", counting)
    one = [extrapolation.continued(z, row, method, smoothing=smoothing) for row in us]
    many = extrapolation.continued_many(z, us, method, smoothing=smoothing)
    assert sum(n > 0 for n in limited) >= 20
    zs = np.linspace(-30.0, 0.0, 301) if method == "zero_shear" else np.linspace(-12, 0, 301)
    for a, b in zip(one, many, strict=True):
        inner_a = a.base if method == "zero_shear" else a
        inner_b = b.base if method == "zero_shear" else b
        assert inner_a.taper == inner_b.taper
        for f in ("U", "dU", "d2U"):
            np.testing.assert_allclose(getattr(b, f)(zs), getattr(a, f)(zs), rtol=0,
                                       atol=1e-12)


def test_continued_many_of_a_polynomial_is_row_by_row() -> None:
    z, us = _copies(3, 4)
    one = [extrapolation.continued(z, row, "polynomial", degree=5) for row in us]
    many = extrapolation.continued_many(z, us, "polynomial", degree=5)
    zs = np.linspace(-30.0, 0.0, 50)
    for a, b in zip(one, many, strict=True):
        np.testing.assert_array_equal(a.U(zs), b.U(zs))
