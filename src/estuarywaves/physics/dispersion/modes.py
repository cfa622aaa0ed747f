r"""Linear eigenfunctions of a wave on a current, normalised to a unit surface elevation.

Given ω and its ``k``, the Rayleigh equation is integrated on a given grid
from the bed solution (:mod:`.rayleigh`) and normalised, ``φ(z) = ŵ(z)/ŵ(0)``
(real).  For a wave ``ζ₁ = Re[ζ̂ e^{iψ}]`` with ``ζ̂ = 1`` the fields are
``Re[f̂(z) e^{iψ}]`` with

.. math::

    \hat w &= −iωφ, \qquad \hat u = ωφ'/k \ \text{(continuity)}, \qquad
    φ'' = \Bigl(k^2 + \frac{kU''}{kU − ω}\Bigr) φ, \\
    \hat p &= \frac{ω}{k^2}\,(Ωφ' + kU'φ), \qquad \hat p' = Ωωφ, \qquad Ω = ω − kU,

``p̂`` the dynamic pressure ``p/ρ + gz``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from estuarywaves.physics.dispersion.rayleigh import propagate, rayleigh_coefficient, sample_column
from estuarywaves.physics.profiles import Profile
from estuarywaves.physics.water_column import water_column

__all__ = ["LinearModes", "linear_modes"]


@dataclass(frozen=True)
class LinearModes:
    r"""Linear eigenfunctions on a grid, normalised to a unit surface elevation.

    For a wave ``ζ₁ = Re[ζ̂ e^{iψ}]`` with ``ζ̂ = 1`` the fields are
    ``Re[f̂(z) e^{iψ}]`` with

    * ``w_hat = −iω φ`` (vertical velocity), ``dw_hat = −iω φ'``
    * ``u_hat = ω φ'/k`` (horizontal velocity, from continuity),
      ``du_hat = ω φ''/k`` with ``φ'' = (k² + kU''/(kU − ω)) φ``
    * ``p_hat = (ω/k²)(Ωφ' + kU'φ)`` (dynamic pressure ``p/ρ + gz``),
      ``dp_hat = Ω ω φ``, with ``Ω = ω − kU``

    where ``φ(z) = ŵ(z)/ŵ(0)`` is real.  Arrays have shape (len(z), m).
    """

    z: NDArray[np.float64]
    omega: NDArray[np.float64]
    k: NDArray[np.float64]
    phi: NDArray[np.float64]
    dphi: NDArray[np.float64]
    d2phi: NDArray[np.float64]
    U: NDArray[np.float64]
    dU: NDArray[np.float64]
    d2U: NDArray[np.float64]

    @property
    def intrinsic(self) -> NDArray[np.float64]:
        """``Ω = ω − kU(z)``."""
        return self.omega - self.k * self.U

    @property
    def w_hat(self) -> NDArray[np.complex128]:
        return -1j * self.omega * self.phi

    @property
    def dw_hat(self) -> NDArray[np.complex128]:
        return -1j * self.omega * self.dphi

    @property
    def u_hat(self) -> NDArray[np.float64]:
        return self.omega * self.dphi / self.k

    @property
    def du_hat(self) -> NDArray[np.float64]:
        return self.omega * self.d2phi / self.k

    @property
    def p_hat(self) -> NDArray[np.float64]:
        return self.omega / self.k**2 * (self.intrinsic * self.dphi + self.k * self.dU * self.phi)

    @property
    def dp_hat(self) -> NDArray[np.float64]:
        return self.intrinsic * self.omega * self.phi



def linear_modes(
    omega: ArrayLike,
    k: ArrayLike,
    profile: Profile,
    z: ArrayLike,
    depth: float | None = None,
) -> LinearModes:
    """Integrate the Rayleigh equation on a given grid and normalise to ``ζ̂ = 1``.

    Parameters
    ----------
    omega, k : array_like, shape (m,)
        Frequencies and their wavenumbers (from :func:`wavenumber`).
    profile : Profile
        The current profile used to compute ``k``.
    z : array_like, shape (nz,) or (nz, m)
        Strictly increasing levels ending at ``z = 0``, inside the column
        (``z[0] ≥ −h``); the integration starts at ``z[0]`` from the bed
        solution ``ŵ ∝ sinh k(z + h)`` (``e^{kz}`` in deep water), so ``z[0]``
        must be at the bed, at the profile's uniform level, or deep enough
        (``e^{2k z[0]}`` negligible).  The RK4 step is the grid spacing: the
        grid must resolve ``1/k``.  Uncurved profiles are solved exactly.
    depth : float or None
        Still-water depth ``h``; ``None`` for deep water.

    Returns
    -------
    LinearModes
    """
    om = np.atleast_1d(np.asarray(omega, dtype=float))
    kk = np.atleast_1d(np.asarray(k, dtype=float))
    zz = np.asarray(z, dtype=float)
    if zz.ndim == 1:
        zz = np.repeat(zz[:, None], om.size, axis=1)
    if zz.shape[1] != om.size or kk.shape != om.shape:
        raise ValueError("linear_modes: omega, k and the columns of z must match")
    if np.any(np.diff(zz, axis=0) <= 0) or np.any(zz[-1] != 0):
        raise ValueError("linear_modes: z must increase strictly and end at 0")
    column = water_column(profile, depth)
    if np.any(zz[0] < column.bed * (1.0 + 1e-12)):
        raise ValueError(
            f"linear_modes: z[0] = {zz[0].min():g} lies below the bed at {column.bed:g}"
        )
    col = sample_column(profile, zz)
    W, D = propagate(kk, om, column, col, keep=True)
    phi = W / W[-1]
    dphi = D / W[-1]
    U = col.U0
    d2U = col.d2U0
    coef = rayleigh_coefficient(kk, om, U, d2U)
    return LinearModes(
        z=zz,
        omega=om,
        k=kk,
        phi=phi,
        dphi=dphi,
        d2phi=coef * phi,
        U=U,
        dU=profile.dU(zz),
        d2U=d2U,
    )
