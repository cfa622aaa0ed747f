r"""Closed-form current profiles ``U(z)`` and the base class every profile derives from.

Conventions (see ``docs/conventions.md``): ``z`` is upward with ``z = 0`` at the
still surface and ``z <= 0`` in the water; ``U(z)`` is the current component
along the wave direction.  In the surface-following frame ``U(0) = 0``;
``U'(z) < 0`` is a *following* shear, ``U'(z) > 0`` an *opposing* shear.

Every profile object exposes ``U(z)``, ``dU(z)`` and ``d2U(z)`` vectorised over
``z`` (any array shape in, the same shape out), and ``z_min``: the depth below
which the profile is uniform (``U' = U'' = 0``).  Analytic profiles have
``z_min = -inf``.

The profiles of this module, with their derivatives in closed form:

.. math::

    U(z) &= S z                              && \text{(linear, uniform shear } S\text{)} \\
    U(z) &= β\,(e^{αz} − 1), \quad U' = αβ e^{αz}, \quad U'' = α²β e^{αz}
                                             && \text{(exponential)} \\
    U(z) &= U_{\text{base}}(z) + c           && \text{(shifted by a constant)}

and ``U = 0`` (uniform, no current).  Units are those of the caller: ``z`` in
metres and ``U`` in m/s for field data, or nondimensional (length g/ωp², time
1/ωp) for the paper's cases.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "Profile",
    "LinearProfile",
    "ExponentialProfile",
    "ShiftedProfile",
    "linear",
    "exponential",
    "uniform",
    "shifted_to_surface",
]


class Profile:
    """Base class of a current profile ``U(z)`` along the wave direction.

    Subclasses implement ``U``, ``dU`` and ``d2U``.  ``z_min`` is the level
    below which ``U`` is constant (``-inf`` when it never is exactly).
    """

    z_min: float = -np.inf

    def U(self, z: ArrayLike) -> NDArray[np.float64]:  # noqa: N802
        raise NotImplementedError

    def dU(self, z: ArrayLike) -> NDArray[np.float64]:  # noqa: N802
        raise NotImplementedError

    def d2U(self, z: ArrayLike) -> NDArray[np.float64]:  # noqa: N802
        raise NotImplementedError

    def derivatives(self, z: ArrayLike) -> tuple[NDArray, NDArray, NDArray]:
        """``(U, U', U'')`` at ``z`` (the same values as the three methods; a profile may
        compute them in one pass)."""
        return self.U(z), self.dU(z), self.d2U(z)

    @property
    def is_linear(self) -> bool:
        """True when ``U'' = 0`` everywhere (no critical-layer singularity)."""
        return False

    @property
    def surface_value(self) -> float:
        """``U(0)``."""
        return float(self.U(np.array(0.0)))


@dataclass(frozen=True)
class LinearProfile(Profile):
    """Uniform shear ``U(z) = shear * z`` (``U(0) = 0``).

    Parameters
    ----------
    shear : float
        ``U'`` in 1/s (or nondimensional ``S/ωp``).  Positive is opposing shear.
    """

    shear: float

    def __post_init__(self) -> None:
        if not np.isfinite(self.shear):
            raise ValueError(f"linear profile: shear must be finite, got {self.shear!r}")

    def U(self, z: ArrayLike) -> NDArray[np.float64]:  # noqa: N802
        return self.shear * np.asarray(z, dtype=float)

    def dU(self, z: ArrayLike) -> NDArray[np.float64]:  # noqa: N802
        return np.full(np.shape(z), float(self.shear))

    def d2U(self, z: ArrayLike) -> NDArray[np.float64]:  # noqa: N802
        return np.zeros(np.shape(z))

    @property
    def is_linear(self) -> bool:
        return True


@dataclass(frozen=True)
class ExponentialProfile(Profile):
    """Exponential profile ``U(z) = beta * (exp(alpha * z) - 1)``.

    ``U(0) = 0``, ``U'(0) = alpha * beta``; the current at depth tends to
    ``-beta``.  ``beta > 0`` is opposing shear (``U' > 0``), ``beta < 0``
    following shear.

    Parameters
    ----------
    alpha : float
        Inverse decay length, 1/m (nondimensional ``α`` scaled by ``ωp²/g``); > 0.
    beta : float
        Velocity scale, m/s.
    """

    alpha: float
    beta: float

    def __post_init__(self) -> None:
        if not (np.isfinite(self.alpha) and self.alpha > 0):
            raise ValueError(f"exponential profile: alpha must be > 0, got {self.alpha!r}")
        if not np.isfinite(self.beta):
            raise ValueError(f"exponential profile: beta must be finite, got {self.beta!r}")

    def U(self, z: ArrayLike) -> NDArray[np.float64]:  # noqa: N802
        z = np.asarray(z, dtype=float)
        return self.beta * np.expm1(self.alpha * z)

    def dU(self, z: ArrayLike) -> NDArray[np.float64]:  # noqa: N802
        z = np.asarray(z, dtype=float)
        return self.alpha * self.beta * np.exp(self.alpha * z)

    def d2U(self, z: ArrayLike) -> NDArray[np.float64]:  # noqa: N802
        z = np.asarray(z, dtype=float)
        return self.alpha**2 * self.beta * np.exp(self.alpha * z)

    @property
    def is_linear(self) -> bool:
        return self.beta == 0.0


@dataclass(frozen=True)
class ShiftedProfile(Profile):
    """A profile with a constant added: ``U(z) = base.U(z) + offset``."""

    base: Profile
    offset: float

    @property
    def z_min(self) -> float:  # type: ignore[override]
        return self.base.z_min

    def U(self, z: ArrayLike) -> NDArray[np.float64]:  # noqa: N802
        return self.base.U(z) + self.offset

    def dU(self, z: ArrayLike) -> NDArray[np.float64]:  # noqa: N802
        return self.base.dU(z)

    def d2U(self, z: ArrayLike) -> NDArray[np.float64]:  # noqa: N802
        return self.base.d2U(z)

    def derivatives(self, z: ArrayLike) -> tuple[NDArray, NDArray, NDArray]:
        u, du, d2u = self.base.derivatives(z)
        return u + self.offset, du, d2u

    @property
    def is_linear(self) -> bool:
        return self.base.is_linear


def linear(shear: float) -> LinearProfile:
    """Uniform shear ``U(z) = shear * z``; see :class:`LinearProfile`.

    Examples
    --------
    >>> import estuarywaves as ew
    >>> p = ew.linear(0.1)
    >>> [float(u) for u in p.U([0.0, -2.0])], float(p.dU(-2.0)), float(p.d2U(-2.0))
    ([0.0, -0.2], 0.1, 0.0)
    """
    return LinearProfile(float(shear))


def exponential(alpha: float, beta: float) -> ExponentialProfile:
    """``U(z) = beta * (exp(alpha * z) - 1)``; see :class:`ExponentialProfile`.

    Examples
    --------
    >>> import estuarywaves as ew
    >>> p = ew.exponential(alpha=2.5, beta=0.3)
    >>> round(float(p.U(-1.0)), 6), round(float(p.dU(0.0)), 6)  # β(e^(−α) − 1), α β
    (-0.275375, 0.75)
    """
    return ExponentialProfile(float(alpha), float(beta))


def uniform() -> LinearProfile:
    """No current (``U = 0``).

    Examples
    --------
    >>> import estuarywaves as ew
    >>> p = ew.uniform()
    >>> abs(float(p.U(-3.0))), abs(float(p.dU(-3.0)))
    (0.0, 0.0)
    >>> round(float(ew.wavenumber(2.0, p)), 6)  # ω²/g
    0.407747
    """
    return LinearProfile(0.0)


def shifted_to_surface(profile: Profile) -> Profile:
    """The scalar ``profile`` shifted by a constant so that ``U(0) = 0``: ``U(z) − U(0)``.

    ``profile`` itself when ``U(0) = 0`` already, else a :class:`ShiftedProfile`
    by ``−U(0)``.  :func:`estuarywaves.physics.profiles.to_surface_frame` also
    takes a vector profile.
    """
    u0 = profile.surface_value
    if u0 == 0.0:
        return profile
    return ShiftedProfile(profile, -u0)
