r"""The levels the Rayleigh equation is integrated on, from a starting level up to the surface.

For a wavenumber ``k`` the integration starts at

.. math::

    z_b = \max(z_u,\ −L/k,\ −h), \qquad L = 20 \ (\texttt{DEPTH\_FACTOR}),

with ``z_u`` the level below which the profile is uniform and ``h`` the depth
(the bed solution is exact below ``max(z_u, −h)``; ``e^{−2L}`` is the weight
truncated in deep water).  The grid is geometric,

.. math::

    z(t) = z_b\, \frac{e^{γt} − 1}{e^{γ} − 1}, \qquad γ = \ln(1 + |z_b|/ℓ),
    \quad t \in [0, 1] \text{ uniform},

so that the spacing is ``≈ γ(|z| + ℓ)/n`` with ``ℓ = min(1/k,
profile_length_scale)``: waves and profile are resolved near the surface where
they matter.  A measured profile can bend at any sampled depth, so the levels
of :func:`sample_nodes` are merged into every grid.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from estuarywaves.physics.profiles import (
    ExponentialProfile,
    LinearProfile,
    Profile,
    SampledProfile,
    breakpoints,
    profile_chain,
    profile_parts,
)
from estuarywaves.physics.water_column import WaterColumn

__all__ = ["DEPTH_FACTOR", "DEFAULT_STEPS", "profile_length_scale", "sample_nodes"]

#: Deep-water truncation: a wave ``k`` is integrated from no deeper than ``z = −DEPTH_FACTOR/k``
#: (the weight ``e^{−2·DEPTH_FACTOR}`` of the water below is left out).
DEPTH_FACTOR = 20.0
#: RK4 steps of the finer of the two grids of every frequency.
DEFAULT_STEPS = 400


def _base(profile: Profile) -> Profile:
    return profile_chain(profile)[-1]


def profile_length_scale(profile: Profile) -> float:
    """Length over which the profile's curvature changes (``inf`` for linear).

    A combination of profiles (:func:`~estuarywaves.physics.profiles.profile_parts`)
    takes the smallest length of its parts.
    """
    parts = profile_parts(profile)
    if parts:
        return min(profile_length_scale(p) for p in parts)
    base = _base(profile)
    if isinstance(base, ExponentialProfile):
        return 1.0 / base.alpha
    if isinstance(base, LinearProfile):
        return np.inf
    if isinstance(base, SampledProfile):
        return min(float(np.median(np.diff(base.z))) * 2.0, base.taper)
    return 1.0


def sample_nodes(profile: Profile, per_spacing: int) -> NDArray:
    """Levels that resolve a sampled profile wherever it was sampled.

    A measured profile can bend at any sampled depth, not only near the
    surface, so the geometric grids are merged with these levels: every
    sample depth, ``per_spacing`` equal sub-steps between consecutive samples
    and between the shallowest sample and the surface, steps of
    ``ℓ / per_spacing`` over the 10 taper lengths ``ℓ`` below the deepest
    sample, and the joins of a continued profile (the bottom and top of a
    zero-shear taper layer).  Empty for analytic profiles; for a combination
    of profiles, the union over its parts.
    """
    parts = profile_parts(profile)
    if parts:
        return np.unique(np.concatenate([sample_nodes(p, per_spacing) for p in parts]))
    base = _base(profile)
    if not isinstance(base, SampledProfile):
        return np.empty(0)
    zs = np.asarray(base.z, dtype=float)
    if zs[-1] < 0:
        zs = np.append(zs, 0.0)
    t = np.arange(per_spacing)[None, :] / per_spacing
    inner = (zs[:-1, None] + t * np.diff(zs)[:, None]).ravel()
    ell = base.taper
    tail = base.z_bottom - ell * np.arange(10 * per_spacing, 0, -1) / per_spacing
    nodes = np.concatenate([tail, inner, breakpoints(profile)])
    return np.unique(nodes[nodes < 0])


def _grid(z_b: NDArray, ell: NDArray, n: int, extra: NDArray | None = None) -> NDArray:
    """Geometric grids from ``z_b`` (row 0) up to 0 (last row), one column per ``z_b``.

    Shape (n + 1 + len(extra), m): ``extra`` levels (clipped to ``z_b``; a
    clipped level makes a zero-length step) are merged into every column.
    """
    gamma = np.log1p(np.abs(z_b) / ell)
    t = np.linspace(1.0, 0.0, n + 1)[:, None]
    with np.errstate(invalid="ignore"):
        z = z_b * np.expm1(gamma * t) / np.expm1(gamma)
    z[0] = z_b
    z[-1] = 0.0
    if extra is not None and extra.size:
        more = np.maximum(extra[:, None], z_b[None, :])
        z = np.sort(np.concatenate([z, more], axis=0), axis=0)
    return z


def _nodes_above(nodes: NDArray, column: WaterColumn) -> NDArray:
    """The levels of ``nodes`` inside the column (above the bed)."""
    return nodes[nodes > column.bed]


def _bottom(k: NDArray, column: WaterColumn) -> NDArray:
    return column.start_level(-DEPTH_FACTOR / k)
