r"""The water column: a current profile between the still surface and the bed.

Every solver of the package (linear dispersion, second-order kernels) works on
a column ``−h ≤ z ≤ 0`` with a current ``U(z)`` in the surface frame.  The
column owns everything that depends on the depth, so that no solver keeps its
own copy of the bed:

* the bed level ``z = −h`` (``−∞`` in deep water, ``depth=None``);
* the level below which the profile is uniform (``U'' = 0``), where the
  Rayleigh equation reduces to ``ŵ'' = k² ŵ`` and is solved exactly;
* the exact solution there that satisfies the bed condition ``ŵ(−h) = 0``:
  ``ŵ ∝ sinh k(z + h)`` (``e^{kz}`` in deep water).

Written as the state ``(ŵ, ŵ')`` at a level ``z`` and up to a positive
factor, that solution is

.. math::

    (ŵ, ŵ') \propto (\tanh k(z + h),\ k),

which tends to ``(1, k)`` as ``h → ∞``: the deep-water state is the limit,
not a separate branch.  For a profile without curvature anywhere (uniform or
linear current) this is the exact solution in the whole column, and its
surface value ``ŵ'(0)/ŵ(0) = k coth kh`` is the admittance of the free-wave
surface condition.

A sampled (measured) profile is continued from its deepest sample to the bed
by the profile's own continuation (:class:`~estuarywaves.physics.profiles.SampledProfile`:
the shear decays over the taper length to a uniform current); the bed simply
cuts it at ``z = −h``.  A bed above the deepest sample is refused.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from estuarywaves.physics.profiles import (
    ExponentialProfile,
    LinearProfile,
    Profile,
    profile_chain,
    profile_parts,
    profile_tree,
)

__all__ = [
    "WaterColumn",
    "water_column",
    "check_depth",
    "deepest_sample",
    "uniform_level",
]

_UNIFORM_TOL = 1e-17


def check_depth(depth: float | None, name: str = "depth") -> float | None:
    """Validate a water depth: ``None`` (deep water) or a finite number > 0.

    Returns the depth as a float (or ``None``).
    """
    if depth is None:
        return None
    if isinstance(depth, str | bytes) or not np.isscalar(depth):
        raise ValueError(f"{name} must be a number > 0 (m) or None for deep water, got {depth!r}")
    h = float(depth)
    if not (np.isfinite(h) and h > 0):
        raise ValueError(f"{name} must be finite and > 0 (m) or None for deep water, got {depth!r}")
    return h


def deepest_sample(profile: Profile) -> float:
    """Deepest sample level of the sampled profiles in the chain and its parts (``nan`` if none)."""
    levels = [
        float(np.min(p.z))
        for p in profile_tree(profile)
        if isinstance(getattr(p, "z", None), np.ndarray) and np.size(p.z)
    ]
    return min(levels) if levels else np.nan


def uniform_level(profile: Profile) -> float:
    """Level ``z_u`` below which ``U'' = 0`` to round-off (``-inf`` if never).

    Exponential: ``ln(1e-17)/α``; sampled: its ``z_min``; linear: ``-inf``
    (no curvature anywhere, so the solution is exact at any depth).  Other
    profiles: the deepest level of a logarithmic scan down to 10⁴ below which
    ``|U''|`` stays under 1e-17 of its maximum.  A combination of profiles
    (:func:`~estuarywaves.physics.profiles.profile_parts`): the deepest uniform level
    of its curved parts.
    """
    parts = profile_parts(profile)
    if parts:
        return min((uniform_level(p) for p in parts if not p.is_linear), default=-np.inf)
    base = profile_chain(profile)[-1]
    if isinstance(base, ExponentialProfile):
        return float(np.log(_UNIFORM_TOL) / base.alpha)
    if isinstance(base, LinearProfile):
        return -np.inf
    if np.isfinite(profile.z_min):
        return float(profile.z_min)
    zz = -np.logspace(-4, 4, 801)
    d2 = np.abs(profile.d2U(zz))
    big = d2 > _UNIFORM_TOL * max(float(d2.max()), 1e-300)
    if not big.any():
        return -np.inf
    return float(zz[np.flatnonzero(big).max()])


@dataclass(frozen=True)
class WaterColumn:
    """A current profile on a column of depth ``depth`` (``None``: deep water).

    Build it with :func:`water_column`, which validates the depth against the
    profile.

    Attributes
    ----------
    profile : Profile
        Current along the wave direction, surface frame (``U(0) = 0``).
    depth : float or None
        Still-water depth ``h`` (same length unit as the profile), or ``None``.
    """

    profile: Profile
    depth: float | None = None

    @property
    def is_deep(self) -> bool:
        """True in deep water (``depth is None``)."""
        return self.depth is None

    @property
    def bed(self) -> float:
        """Bed level ``−h`` (``−inf`` in deep water)."""
        return -np.inf if self.depth is None else -float(self.depth)

    @property
    def uniform_level(self) -> float:
        """Level below which the integration needs no grid: ``max(z_u, −h)``."""
        return max(uniform_level(self.profile), self.bed)

    def start_level(self, deep_level: ArrayLike) -> NDArray[np.float64]:
        """Lowest level of an integration: ``max(z_u, deep_level, −h)``.

        ``deep_level`` is the level below which the solver neglects the
        column in deep water (e.g. ``−20/k``); the bed and the uniform level
        bound it from below.
        """
        z = np.maximum(np.asarray(deep_level, dtype=float), uniform_level(self.profile))
        return np.maximum(z, self.bed)

    def bed_state(self, k: ArrayLike, z: ArrayLike) -> tuple[NDArray, NDArray]:
        """``(ŵ, ŵ')`` of ``ŵ'' = k²ŵ`` with ``ŵ(−h) = 0``, at level ``z``, up to a factor.

        Returns ``(tanh k(z + h), k)``; ``(1, k)`` in deep water.  ``k > 0``.
        """
        k = np.asarray(k, dtype=float)
        if self.depth is None:
            return np.ones(np.broadcast_shapes(k.shape, np.shape(z))), k + 0.0 * np.asarray(z)
        arg = k * (np.asarray(z, dtype=float) + self.depth)
        return np.tanh(np.maximum(arg, 0.0)), k + 0.0 * arg

    def admittance(self, k: ArrayLike) -> NDArray[np.float64]:
        """``ŵ'(0)/ŵ(0)`` of the bed solution: ``k coth kh`` (``k`` in deep water).

        Finite as ``k → 0`` on finite depth (``→ 1/h``).
        """
        k = np.asarray(k, dtype=float)
        if self.depth is None:
            return k.copy()
        x = k * self.depth
        with np.errstate(divide="ignore", invalid="ignore"):
            series = (1.0 + x**2 / 3.0) / self.depth
            return np.where(x > 1e-6, k / np.tanh(np.maximum(x, 1e-300)), series)

    def flat_modes(self, k: ArrayLike, z: ArrayLike) -> tuple[NDArray, NDArray]:
        """``φ = ŵ/ŵ(0)`` and ``φ'`` of the bed solution on levels ``z ≥ −h``.

        ``φ = sinh k(z+h)/sinh kh``, written with exponentials so that it does
        not overflow: ``e^{kz}(1 − e^{−2k(z+h)})/(1 − e^{−2kh})``; in deep
        water ``φ = e^{kz}``.  Exact where the profile has no curvature.
        ``z`` broadcasts against ``k``.
        """
        k = np.asarray(k, dtype=float)
        z = np.asarray(z, dtype=float)
        ez = np.exp(k * z)
        if self.depth is None:
            return ez, k * ez
        h = self.depth
        num_m = -np.expm1(-2.0 * k * (z + h))
        num_p = 1.0 + np.exp(-2.0 * k * (z + h))
        den = -np.expm1(-2.0 * k * h)
        return ez * num_m / den, k * ez * num_p / den


def water_column(profile: Profile, depth: float | None = None) -> WaterColumn:
    """Validate ``depth`` against ``profile`` and return the :class:`WaterColumn`.

    Parameters
    ----------
    profile : Profile
        Current profile in the surface frame.
    depth : float or None
        Still-water depth ``h > 0`` (m, or nondimensional), ``None`` for deep
        water.

    Raises
    ------
    ValueError
        ``depth`` not finite and positive, or the bed ``z = −h`` above the
        deepest sample of a measured profile (the samples would lie below
        the bed).
    """
    h = check_depth(depth)
    if h is not None:
        zs = deepest_sample(profile)
        if np.isfinite(zs) and zs < -h * (1.0 + 1e-12):
            raise ValueError(
                f"depth = {h:g} is shallower than the deepest profile sample at z = {zs:g}; "
                "the bed must lie at or below every sample (give the water depth, or drop "
                "the samples below the bed)"
            )
    return WaterColumn(profile, h)
