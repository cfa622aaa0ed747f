"""Wave frequency spectra: JONSWAP, spectral moments, bandwidths and steepness.

All densities here are one-sided *angular-frequency* densities ``S(ω)`` in
m²·s (``∫ S dω = m₀`` = variance of the elevation, m²), with ``ω`` in rad/s.
Buoy spectra are usually given per Hz; :func:`density_omega_from_f` and
:func:`density_f_from_omega` convert.  Any consistent units work (for the
paper's nondimensional cases ``ω_p = 1`` and ``g = 1``).

Integrals over a sampled spectrum use the trapezoidal rule on the given grid,
so :func:`jonswap`'s scaling and :func:`moments` agree exactly.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from estuarywaves.physics.still_water import steepness

__all__ = [
    "TRUNCATION",
    "SpectralParameters",
    "check_density",
    "omega_grid",
    "jonswap",
    "moments",
    "spectral_parameters",
    "bulk_steepness",
    "density_omega_from_f",
    "density_f_from_omega",
]

#: Default truncation of the spectrum, in units of the peak frequency (the paper's §4.1).
TRUNCATION: tuple[float, float] = (0.01, 2.6)


def _trapz(y: NDArray[np.float64], x: NDArray[np.float64]) -> float:
    return float(np.sum(0.5 * (y[1:] + y[:-1]) * np.diff(x)))


def check_density(
    omega: ArrayLike, density: ArrayLike, name: str = "S"
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Validate a sampled spectrum and return it as float arrays.

    Parameters
    ----------
    omega : array_like, shape (n,)
        Angular frequencies, rad/s; finite, > 0 and strictly increasing.
    density : array_like, shape (n,)
        Spectral density at ``omega``; finite and >= 0, not all zero.
    name : str
        Name used in error messages.

    Returns
    -------
    omega, density : ndarray, shape (n,)

    Raises
    ------
    ValueError
        Mismatched shapes, fewer than 2 points, NaN/inf or negative values,
        non-increasing frequencies, or zero total energy.
    """
    omega = np.asarray(omega, dtype=float)
    density = np.asarray(density, dtype=float)
    if omega.ndim != 1 or density.shape != omega.shape:
        raise ValueError(
            f"{name}: omega and density must be 1-D of equal length, got shapes "
            f"{omega.shape} and {density.shape}"
        )
    if omega.size < 2:
        raise ValueError(f"{name}: need at least 2 frequencies, got {omega.size}")
    for label, arr in (("omega", omega), (name, density)):
        bad = ~np.isfinite(arr)
        if bad.any():
            idx = np.flatnonzero(bad)[:5].tolist()
            raise ValueError(f"{name}: {label} has {bad.sum()} NaN/inf value(s) at index {idx}")
    if np.any(omega <= 0):
        raise ValueError(f"{name}: omega must be > 0 (rad/s), min is {omega.min():g}")
    if np.any(np.diff(omega) <= 0):
        i = int(np.flatnonzero(np.diff(omega) <= 0)[0])
        raise ValueError(f"{name}: omega must be strictly increasing; fails at index {i + 1}")
    neg = density < 0
    if neg.any():
        idx = np.flatnonzero(neg)[:5].tolist()
        raise ValueError(
            f"{name}: spectral density must be >= 0; {neg.sum()} negative value(s) at index "
            f"{idx} (min {density.min():g})"
        )
    if not np.any(density > 0):
        raise ValueError(f"{name}: spectral density is zero everywhere")
    return omega, density


def omega_grid(
    omega_p: float, n: int = 4001, truncation: tuple[float, float] = TRUNCATION
) -> NDArray[np.float64]:
    """Uniform angular-frequency grid ``[lo·ω_p, hi·ω_p]`` with ``n`` points.

    Parameters
    ----------
    omega_p : float
        Peak angular frequency, rad/s.
    n : int
        Number of grid points (>= 2).
    truncation : (float, float)
        Lower and upper limit in units of ``omega_p``; default the paper's (0.01, 2.6).

    Returns
    -------
    ndarray, shape (n,)
    """
    lo, hi = truncation
    if not (0 < lo < hi) or not omega_p > 0:
        raise ValueError(
            f"omega_grid: need omega_p > 0 and 0 < lo < hi, got {omega_p}, {truncation}"
        )
    if n < 2:
        raise ValueError(f"omega_grid: n must be >= 2, got {n}")
    return np.linspace(lo * omega_p, hi * omega_p, int(n))


def jonswap(
    omega: ArrayLike,
    hs: float,
    omega_p: float,
    gamma: float = 3.3,
    sigma_a: float = 0.07,
    sigma_b: float = 0.09,
) -> NDArray[np.float64]:
    """JONSWAP angular-frequency spectrum scaled to a significant wave height.

    Implements (paper eq. 4.1, Hasselmann et al. 1973)::

        S(ω) = α ω⁻⁵ exp[−(5/4)(ω_p/ω)⁴] γ^{b(ω)},
        b(ω) = exp[−(ω − ω_p)² / (2 σ_J² ω_p²)],  σ_J = σ_a (ω ≤ ω_p), σ_b (ω > ω_p),

    with ``α`` chosen so that ``4 sqrt(m₀) = hs``, ``m₀`` the trapezoidal
    integral of ``S`` over the given ``omega`` (the spectrum is truncated to
    the given grid; use :func:`omega_grid` for the paper's 0.01–2.6 ω_p).

    Parameters
    ----------
    omega : array_like, shape (n,)
        Angular frequencies, rad/s, > 0 and strictly increasing.
    hs : float
        Significant wave height ``4 sqrt(m₀)``, m (> 0).
    omega_p : float
        Peak angular frequency, rad/s (> 0).
    gamma : float
        Peak enhancement factor (>= 1).
    sigma_a, sigma_b : float
        Peak widths below and above ``omega_p`` (> 0).

    Returns
    -------
    ndarray, shape (n,)
        ``S(ω)`` in m²·s.

    Examples
    --------
    >>> import numpy as np
    >>> import estuarywaves as ew
    >>> omega = np.linspace(0.3, 3.0, 400)
    >>> s = ew.jonswap(omega, hs=2.0, omega_p=0.8)
    >>> m0 = np.sum(0.5 * (s[1:] + s[:-1]) * np.diff(omega))  # trapezoidal ∫ S dω
    >>> round(4 * float(np.sqrt(m0)), 6), round(float(omega[np.argmax(s)]), 2)
    (2.0, 0.8)
    """
    omega = np.asarray(omega, dtype=float)
    if not (np.isfinite(hs) and hs > 0):
        raise ValueError(f"jonswap: hs must be > 0, got {hs!r}")
    if not (np.isfinite(omega_p) and omega_p > 0):
        raise ValueError(f"jonswap: omega_p must be > 0, got {omega_p!r}")
    if not gamma >= 1:
        raise ValueError(f"jonswap: gamma must be >= 1, got {gamma!r}")
    if not (sigma_a > 0 and sigma_b > 0):
        raise ValueError(f"jonswap: sigma_a, sigma_b must be > 0, got {sigma_a}, {sigma_b}")
    check_density(omega, np.ones_like(omega), "jonswap")
    r = omega_p / omega
    sig = np.where(omega <= omega_p, sigma_a, sigma_b)
    b = np.exp(-((omega - omega_p) ** 2) / (2.0 * sig**2 * omega_p**2))
    shape = omega**-5 * np.exp(-1.25 * r**4) * gamma**b
    m0 = _trapz(shape, omega)
    if not m0 > 0:
        raise ValueError("jonswap: the spectrum has no energy on the given grid")
    return shape * (hs / 4.0) ** 2 / m0


def moments(
    omega: ArrayLike, density: ArrayLike, orders: tuple[int, ...] = (0, 1, 2, 4)
) -> dict[int, float]:
    """Spectral moments ``m_j = ∫ ω^j S(ω) dω`` (trapezoidal rule).

    Parameters
    ----------
    omega : array_like, shape (n,)
        Angular frequencies, rad/s.
    density : array_like, shape (n,)
        ``S(ω)``, m²·s.
    orders : tuple of int
        The ``j`` to compute.

    Returns
    -------
    dict
        ``{j: m_j}`` in m²·(rad/s)^j.
    """
    omega, density = check_density(omega, density)
    return {int(j): _trapz(omega**j * density, omega) for j in orders}


@dataclass(frozen=True)
class SpectralParameters:
    """Integral parameters of a spectrum.

    Attributes
    ----------
    m0, m1, m2, m4 : float
        Spectral moments ``m_j = ∫ ω^j S dω``.
    hs : float
        ``4 sqrt(m₀)``.
    sigma : float
        ``sqrt(m₀)``, standard deviation of the linear elevation.
    omega_m : float
        Spectral mean frequency ``m₁/m₀``.
    nu : float
        Bandwidth ``ν = sqrt(1 − m₂²/(m₀m₄))`` (Cartwright & Longuet-Higgins).
    nu_l : float
        Bandwidth ``ν_L = sqrt(m₀m₂/m₁² − 1)`` (Longuet-Higgins 1975).
    omega_peak : float
        Frequency of the largest sampled density.
    """

    m0: float
    m1: float
    m2: float
    m4: float
    hs: float
    sigma: float
    omega_m: float
    nu: float
    nu_l: float
    omega_peak: float


def spectral_parameters(omega: ArrayLike, density: ArrayLike) -> SpectralParameters:
    """Moments, ``Hs``, ``ω_m``, ``ν`` and ``ν_L`` of a sampled spectrum.

    See :class:`SpectralParameters` for the definitions.

    Examples
    --------
    >>> import numpy as np
    >>> import estuarywaves as ew
    >>> omega = np.linspace(0.3, 3.0, 400)
    >>> params = ew.spectral_parameters(omega, ew.jonswap(omega, hs=2.0, omega_p=0.8))
    >>> round(float(params.hs), 6), round(params.m0, 6), round(params.omega_m, 4)
    (2.0, 0.25, 0.9462)
    >>> round(params.nu, 4), round(params.nu_l, 4)
    (0.6435, 0.3228)
    """
    omega, density = check_density(omega, density)
    m = moments(omega, density, (0, 1, 2, 4))
    m0, m1, m2, m4 = m[0], m[1], m[2], m[4]
    return SpectralParameters(
        m0=m0,
        m1=m1,
        m2=m2,
        m4=m4,
        hs=4.0 * np.sqrt(m0),
        sigma=float(np.sqrt(m0)),
        omega_m=m1 / m0,
        nu=float(np.sqrt(max(1.0 - m2**2 / (m0 * m4), 0.0))),
        nu_l=float(np.sqrt(max(m0 * m2 / m1**2 - 1.0, 0.0))),
        omega_peak=float(omega[int(np.argmax(density))]),
    )


def bulk_steepness(
    hs: float,
    omega_p: float,
    profile: object | None = None,
    g: float = 9.81,
    k_p: float | None = None,
) -> float:
    """Bulk steepness ``ε = k_p Hs / 2``.

    Parameters
    ----------
    hs : float
        Significant wave height, m.
    omega_p : float
        Peak angular frequency, rad/s.
    profile : Profile, optional
        Current profile; ``k_p = k(ω_p)`` from
        :func:`estuarywaves.physics.dispersion.wavenumber`.  Without a profile (and
        without ``k_p``) the deep-water ``k_p = ω_p²/g`` is used.
    g : float
        Gravitational acceleration.
    k_p : float, optional
        Peak wavenumber, 1/m, when already known (overrides ``profile``).

    Returns
    -------
    float
    """
    if k_p is None:
        if profile is None:
            k_p = omega_p**2 / g
        else:
            from estuarywaves.physics.dispersion import wavenumber

            k_p = float(np.asarray(wavenumber(np.array([omega_p]), profile, g=g))[0])
    return steepness(float(k_p), float(hs))


def density_omega_from_f(
    f: ArrayLike, density_f: ArrayLike
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Convert ``S(f)`` in m²/Hz (``f`` in Hz) to ``S(ω)`` in m²·s.

    ``ω = 2π f`` and ``S(ω) = S(f) / (2π)``, so that ``∫ S(ω) dω = ∫ S(f) df``.

    Returns
    -------
    omega, density_omega : ndarray
    """
    f = np.asarray(f, dtype=float)
    return 2.0 * np.pi * f, np.asarray(density_f, dtype=float) / (2.0 * np.pi)


def density_f_from_omega(
    omega: ArrayLike, density_omega: ArrayLike
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Convert ``S(ω)`` in m²·s to ``S(f)`` in m²/Hz: ``f = ω/2π``, ``S(f) = 2π S(ω)``.

    Returns
    -------
    f, density_f : ndarray
    """
    omega = np.asarray(omega, dtype=float)
    return omega / (2.0 * np.pi), 2.0 * np.pi * np.asarray(density_omega, dtype=float)
