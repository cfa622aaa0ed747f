r"""Horizontal current vectors and their components along a direction.

A current whose direction may change with depth is the vector
``(u_x(z), u_y(z))`` of two scalar profiles (:class:`VectorProfile`,
:func:`vector`; ``+x`` east, ``+y`` north, directions θ in radians
counter-clockwise from ``+x``, see ``docs/vector_currents.md``).  Waves
travelling towards θ feel its component along θ,

.. math::

    U_θ(z) = \cos θ\, u_x(z) + \sin θ\, u_y(z),

a linear combination ``U = Σ_i w_i U_i`` of scalar profiles
(:class:`ProjectedProfile`) whose derivatives are the same combination of the
parts' derivatives.  A turn by the angle ``a`` is
``(u_x, u_y) → (cos a u_x − sin a u_y, sin a u_x + cos a u_y)``; a scalar
profile ``U`` is the vector ``(U, 0)`` along ``+x`` (:func:`as_vector`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from estuarywaves.physics.profiles.analytic import LinearProfile, Profile, shifted_to_surface

__all__ = ["ProjectedProfile", "VectorProfile", "vector", "as_vector", "ZERO_WEIGHT"]


#: Weights of a projection smaller than this fraction of the largest are exactly zero
#: (``cos(π/2)`` evaluates to 6e-17), so that a direction along an axis gives that component.
ZERO_WEIGHT = 4.0 * np.finfo(float).eps


@dataclass(frozen=True, eq=False)
class ProjectedProfile(Profile):
    """A linear combination of scalar profiles: ``U(z) = Σ_i w_i U_i(z)``.

    The component of a :class:`VectorProfile` along a direction θ is
    ``cos θ · u_x + sin θ · u_y`` (:meth:`VectorProfile.along`).  Derivatives are
    the same combination of the parts' derivatives, so they are exact.  Build it
    with :meth:`VectorProfile.along`; nested combinations are flattened into
    weights on the distinct parts.

    The levels that solvers read from a profile are those of its parts:
    :func:`breakpoints` and the deepest sample are the union over the parts,
    ``z_min`` is the deepest of the parts' ``z_min`` (``-inf`` if any part is
    never uniform), ``is_linear`` holds when every part is linear, and the
    length scale, sample nodes and uniform level of
    :mod:`estuarywaves.physics.dispersion` and :mod:`estuarywaves.physics.water_column` are
    the smallest length, the union of the nodes and the deepest uniform level
    of the curved parts.

    Attributes
    ----------
    parts : tuple of Profile
        The scalar profiles, at least one.
    weights : tuple of float
        Their weights ``w_i`` (nondimensional).
    """

    parts: tuple[Profile, ...]
    weights: tuple[float, ...]

    def __post_init__(self) -> None:
        if len(self.parts) == 0 or len(self.parts) != len(self.weights):
            raise ValueError(
                f"projected profile: need one weight per part and at least one part, got "
                f"{len(self.parts)} parts and {len(self.weights)} weights"
            )

    @property
    def z_min(self) -> float:  # type: ignore[override]
        return float(min(p.z_min for p in self.parts))

    def _combine(self, name: str, z: ArrayLike) -> NDArray[np.float64]:
        z = np.asarray(z, dtype=float)
        out = self.weights[0] * getattr(self.parts[0], name)(z)
        for w, p in zip(self.weights[1:], self.parts[1:], strict=True):
            out = out + w * getattr(p, name)(z)
        return np.asarray(out, dtype=float)

    def U(self, z: ArrayLike) -> NDArray[np.float64]:  # noqa: N802
        return self._combine("U", z)

    def dU(self, z: ArrayLike) -> NDArray[np.float64]:  # noqa: N802
        return self._combine("dU", z)

    def d2U(self, z: ArrayLike) -> NDArray[np.float64]:  # noqa: N802
        return self._combine("d2U", z)

    @property
    def is_linear(self) -> bool:
        return all(p.is_linear for p in self.parts)


def _projection(parts: tuple[Profile, ...], weights: tuple[float, ...]) -> ProjectedProfile:
    """``Σ w_i parts_i`` with nested projections flattened, equal parts merged, zeros dropped."""
    flat: list[Profile] = []
    flat_w: list[float] = []
    for p, w in zip(parts, weights, strict=True):
        if type(p) is ProjectedProfile:
            sub = list(zip(p.parts, [w * v for v in p.weights], strict=True))
        else:
            sub = [(p, float(w))]
        for q, v in sub:
            for i, r in enumerate(flat):
                if r is q:
                    flat_w[i] += v
                    break
            else:
                flat.append(q)
                flat_w.append(v)
    big = max(abs(v) for v in flat_w)
    keep = [i for i, v in enumerate(flat_w) if abs(v) > ZERO_WEIGHT * big]
    if not keep:
        return ProjectedProfile((LinearProfile(0.0),), (1.0,))
    return ProjectedProfile(tuple(flat[i] for i in keep), tuple(flat_w[i] for i in keep))


def _check_scalar(p: object, name: str) -> Profile:
    if isinstance(p, VectorProfile) or not isinstance(p, Profile):
        raise TypeError(
            f"vector profile: {name} must be a scalar Profile (linear, exponential, sampled, "
            f"...), got {type(p).__name__}"
        )
    return p


@dataclass(frozen=True, eq=False)
class VectorProfile:
    r"""A horizontal current vector ``U(z) = (u_x(z), u_y(z))`` from two scalar profiles.

    Conventions (``docs/vector_currents.md``): ``+x`` east, ``+y`` north,
    directions θ in radians counter-clockwise from ``+x``; for an ADCP,
    ``u_x = u_east`` and ``u_y = u_north`` (the direction the water goes to).
    Build it with :func:`vector`.

    The component along the direction θ,

    .. math::

        U_θ(z) = \cos θ\, u_x(z) + \sin θ\, u_y(z),

    is the scalar profile the long-crested engine uses for waves travelling
    towards θ (:meth:`along`).

    Attributes
    ----------
    u_x, u_y : Profile
        The x (east) and y (north) components.
    """

    u_x: Profile
    u_y: Profile

    def __post_init__(self) -> None:
        _check_scalar(self.u_x, "u_x")
        _check_scalar(self.u_y, "u_y")

    @property
    def components(self) -> tuple[Profile, Profile]:
        """``(u_x, u_y)``."""
        return self.u_x, self.u_y

    def _stack(self, name: str, z: ArrayLike) -> NDArray[np.float64]:
        z = np.asarray(z, dtype=float)
        return np.stack(
            [np.broadcast_to(getattr(p, name)(z), z.shape) for p in self.components], axis=-1
        )

    def U(self, z: ArrayLike) -> NDArray[np.float64]:  # noqa: N802
        """Current vector at ``z``: shape ``z.shape + (2,)``, last axis (x, y)."""
        return self._stack("U", z)

    def dU(self, z: ArrayLike) -> NDArray[np.float64]:  # noqa: N802
        """Shear vector ``dU/dz``: shape ``z.shape + (2,)``."""
        return self._stack("dU", z)

    def d2U(self, z: ArrayLike) -> NDArray[np.float64]:  # noqa: N802
        """Curvature vector ``d²U/dz²``: shape ``z.shape + (2,)``."""
        return self._stack("d2U", z)

    def direction(self, z: ArrayLike) -> NDArray[np.float64]:
        """Direction of the current at ``z``, ``atan2(u_y, u_x)`` in (−π, π] (radians)."""
        u = self.U(z)
        return np.arctan2(u[..., 1], u[..., 0])

    @property
    def z_min(self) -> float:
        """Level below which both components are uniform (``-inf`` if never)."""
        return float(min(self.u_x.z_min, self.u_y.z_min))

    @property
    def is_linear(self) -> bool:
        """True when both components are linear (no curvature)."""
        return bool(self.u_x.is_linear and self.u_y.is_linear)

    @property
    def surface_value(self) -> NDArray[np.float64]:
        """``U(0)``, shape (2,)."""
        return self.U(np.array(0.0))

    def along(self, theta: float) -> ProjectedProfile:
        """Scalar profile of the component along direction ``theta``.

        Parameters
        ----------
        theta : float
            Direction, radians counter-clockwise from ``+x``.

        Returns
        -------
        ProjectedProfile
            ``U_θ = cos θ u_x + sin θ u_y`` with ``U_θ' = cos θ u_x' + sin θ u_y'``
            and ``U_θ'' = cos θ u_x'' + sin θ u_y''``.  A weight below
            ``4·2⁻⁵²`` of the larger one is exactly zero, so ``along(0)`` is
            ``u_x`` and ``along(π/2)`` is ``u_y`` (same values, same levels);
            ``along(θ + π)`` is ``−along(θ)``.  In the surface frame when both
            components are.
        """
        th = float(theta)
        if not np.isfinite(th):
            raise ValueError(f"vector profile: theta must be finite, got {theta!r}")
        return _projection(self.components, (np.cos(th), np.sin(th)))

    def rotated(self, angle: float) -> VectorProfile:
        """The current turned by ``angle`` (radians, counter-clockwise).

        ``u_x' = cos a u_x − sin a u_y``, ``u_y' = sin a u_x + cos a u_y``, so
        that ``rotated(a).along(θ + a)`` equals ``along(θ)``.
        """
        a = float(angle)
        c, s = np.cos(a), np.sin(a)
        return VectorProfile(
            _projection(self.components, (c, -s)), _projection(self.components, (s, c))
        )

    def to_surface_frame(self) -> VectorProfile:
        """Both components shifted by a constant so that ``U(0) = (0, 0)``."""
        return VectorProfile(shifted_to_surface(self.u_x), shifted_to_surface(self.u_y))


def vector(u_x: Profile, u_y: Profile) -> VectorProfile:
    """Horizontal current vector from its x (east) and y (north) components.

    Parameters
    ----------
    u_x, u_y : Profile
        Scalar profiles (any: linear, exponential, sampled, shifted,
        continued ...), same units.

    Returns
    -------
    VectorProfile

    Raises
    ------
    TypeError
        A component is not a scalar :class:`Profile`.

    Examples
    --------
    >>> import numpy as np
    >>> import estuarywaves as ew
    >>> current = ew.vector(ew.linear(0.1), ew.linear(0.3))  # u_x, u_y
    >>> round(float(current.along(0.0).U(-1.0)), 6)
    -0.1
    >>> round(float(current.along(np.pi / 4).U(-1.0)), 6)  # (u_x + u_y)/√2
    -0.282843
    """
    return VectorProfile(u_x, u_y)


def as_vector(profile: Profile | VectorProfile) -> VectorProfile:
    """A vector profile as is; a scalar profile ``U`` as the current ``(U, 0)`` along ``+x``.

    Where a vector is expected, a scalar profile is the long-crested
    convention: the current along the waves, which travel along ``+x``.
    """
    if isinstance(profile, VectorProfile):
        return profile
    return VectorProfile(_check_scalar(profile, "profile"), LinearProfile(0.0))
