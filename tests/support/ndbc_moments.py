"""Directional moments of NDBC's documented spreading function D(α), by quadrature."""

from __future__ import annotations

import numpy as np

from estuarywaves.seas import spreading as sp

MOMENTS = ("a1", "b1", "a2", "b2")


def ndbc_quadrature_moments(alpha1, r1, alpha2, r2):
    """Moments of NDBC's D(α) = (1/π)[1/2 + r1 cos(α−α1) + r2 cos 2(α−α2)], by quadrature."""
    a = np.linspace(0, 2 * np.pi, 720, endpoint=False)
    d = (0.5 + r1[..., None] * np.cos(a - np.deg2rad(alpha1)[..., None])
         + r2[..., None] * np.cos(2 * (a - np.deg2rad(alpha2)[..., None]))) / np.pi
    return np.array(sp.moments(a, d))
