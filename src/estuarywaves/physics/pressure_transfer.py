r"""The linear pressure transfer function of waves on a uniform current, and its cut-off.

A linear wave ``η = a cos(kx − ω_a t)`` travelling along +x on a uniform
current ``U`` along +x (``U < 0`` opposing), in water of mean depth ``h``, has
the dynamic pressure

.. math:: p(z, t) = ρ g \, K_p \, η(t), \qquad
          K_p(k) = \frac{\cosh k(h + z)}{\cosh kh}

at a point ``z`` (upward, ``z = 0`` the mean surface, ``−h ≤ z ≤ 0``) fixed
in the Earth frame, ``K_p = e^{kz}`` in deep water.  On a uniform current the
flow seen from a frame moving with the water is the still-water wave of
intrinsic frequency ``σ = ω_a − kU``, and the pressure is the same in both
frames, so the current enters only through the wavenumber: ``k`` solves the
Doppler-shifted dispersion relation

.. math:: (ω_a − kU)^2 = g k \tanh kh, \qquad ω_a − kU > 0,

for the absolute (Earth-frame) frequency ``ω_a`` a fixed sensor records.  On a
following current (``U ≥ 0``) every ``ω_a > 0`` has one root.  On an opposing
current ``ω_a(k) = σ(k) + kU`` rises to a maximum where the group velocity
equals ``|U|`` (wave blocking) and falls after it; the root is taken on the
rising branch (energy travelling along +x) and frequencies above the maximum
are blocked (``NaN``).  A sheared current is not modelled here: the uniform
``U`` is the depth-mean current along the waves, which is what a
bottom-mounted sensor's transfer function is first sensitive to.

The conversion back, ``η̂ = p̂ / (ρ g K_p)``, amplifies noise by ``1/K_p``,
which grows like ``e^{k |z|}``: above a cut-off it is useless.  The cut-off
used here is where ``1/K_p`` reaches a stated maximum gain ``G``:
``K_p(k_c) = 1/G``, ``ω_c = σ(k_c) + k_c U`` (the blocking frequency if that
is lower).  For a sensor on the bed (``z = −h``) this has the closed form
``k_c h = arccosh G``.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from estuarywaves.physics.still_water import no_current_wavenumber

__all__ = ["pressure_response", "doppler_wavenumber", "pressure_cutoff"]

_BISECTIONS = 200


def _check_geometry(z: float, depth: float | None) -> tuple[float, float | None]:
    zf = float(z)
    if not np.isfinite(zf) or zf > 0:
        raise ValueError(f"sensor elevation z must be finite and <= 0 m (below the mean "
                         f"surface), got {z}")
    if depth is None:
        return zf, None
    h = float(depth)
    if not np.isfinite(h) or h <= 0:
        raise ValueError(f"depth must be a positive number of m or None (deep water), got "
                         f"{depth}")
    if zf < -h * (1 + 1e-12):
        raise ValueError(f"sensor elevation z = {zf:g} m lies below the bed (depth {h:g} m)")
    return max(zf, -h), h


def pressure_response(k: ArrayLike, z: float, depth: float | None) -> NDArray[np.float64]:
    """``K_p = cosh(k(h + z))/cosh(kh)`` (``e^{kz}`` in deep water), dimensionless.

    Parameters
    ----------
    k : array_like
        Wavenumbers, 1/m (≥ 0).
    z : float
        Sensor elevation, m, ``−h ≤ z ≤ 0`` (upward from the mean surface).
    depth : float or None
        Mean water depth ``h``, m; ``None`` for deep water.

    Returns
    -------
    ndarray
        ``K_p``, in (0, 1], same shape as ``k``.  Evaluated as
        ``e^{kz} (1 + e^{−2k(h+z)})/(1 + e^{−2kh})``, free of overflow at any ``kh``.
    """
    zf, h = _check_geometry(z, depth)
    kk = np.asarray(k, dtype=float)
    if kk.size and np.any(kk < 0):
        raise ValueError("pressure_response: k must be >= 0")
    if h is None:
        return np.exp(kk * zf)
    return np.exp(kk * zf) * (1.0 + np.exp(-2.0 * kk * (h + zf))) / (1.0 + np.exp(-2.0 * kk * h))


def _intrinsic(k: NDArray, g: float, h: float | None) -> NDArray:
    return np.sqrt(g * k * (np.tanh(k * h) if h is not None else 1.0))


def _group_velocity(k: NDArray, g: float, h: float | None) -> NDArray:
    s = _intrinsic(k, g, h)
    if h is None:
        return 0.5 * s / k
    kh = k * h
    with np.errstate(over="ignore"):
        ratio = np.where(2 * kh < 700, 2 * kh / np.sinh(np.minimum(2 * kh, 700.0)), 0.0)
    return 0.5 * (s / k) * (1.0 + ratio)


def _blocking_wavenumber(u: float, g: float, h: float | None) -> float:
    """The ``k`` where the group velocity equals ``|U|`` (opposing current), or 0 if none."""
    speed = -u
    if h is not None and speed >= np.sqrt(g * h):
        return 0.0  # the current is faster than the fastest wave: everything is blocked
    lo, hi = 1e-12, 1.0
    while _group_velocity(np.array([hi]), g, h)[0] > speed:
        hi *= 2.0
    for _ in range(_BISECTIONS):
        mid = 0.5 * (lo + hi)
        if _group_velocity(np.array([mid]), g, h)[0] > speed:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def doppler_wavenumber(
    omega_abs: ArrayLike, depth: float | None, *, current: float = 0.0, g: float = 9.81
) -> NDArray[np.float64]:
    """``k`` of ``(ω_a − kU)² = g k tanh kh`` on the branch of waves along +x (module docstring).

    Parameters
    ----------
    omega_abs : array_like
        Absolute angular frequencies ``ω_a`` recorded by a fixed sensor, rad/s (> 0).
    depth : float or None
        Mean water depth, m; ``None`` for deep water.
    current : float
        Uniform current along the waves, m/s (negative: opposing).
    g : float
        Gravitational acceleration, m/s².

    Returns
    -------
    ndarray
        ``k``, 1/m; ``NaN`` where the frequency is blocked by an opposing current.
        Without current, :func:`~estuarywaves.physics.still_water.no_current_wavenumber`.
    """
    w = np.asarray(omega_abs, dtype=float)
    if w.size and not np.all(np.isfinite(w) & (w > 0)):
        raise ValueError("doppler_wavenumber: omega_abs must be finite and > 0")
    h = None if depth is None else float(depth)
    u = float(current)
    if u == 0.0:
        return no_current_wavenumber(w, g=g, depth=h)
    # bracket: ω_a(k) = σ(k) + kU is increasing on (0, k_hi]
    if u > 0:
        k_hi = no_current_wavenumber(w, g=g, depth=h)  # ω_a(k_hi) = ω_a + k_hi U ≥ ω_a
        k_lo = np.zeros_like(w)
        out = np.full(w.shape, np.nan)
        ok = np.ones(w.shape, dtype=bool)
    else:
        kb = _blocking_wavenumber(u, g, h)
        w_max = float(_intrinsic(np.array([kb]), g, h)[0] + kb * u) if kb > 0 else 0.0
        ok = w < w_max
        k_lo = np.zeros_like(w)
        k_hi = np.full(w.shape, kb)
        out = np.full(w.shape, np.nan)
    lo, hi = k_lo[ok], k_hi[ok]
    target = w[ok]
    for _ in range(_BISECTIONS):
        mid = 0.5 * (lo + hi)
        above = _intrinsic(mid, g, h) + mid * u > target
        hi = np.where(above, mid, hi)
        lo = np.where(above, lo, mid)
        if np.all(hi - lo <= 1e-15 * hi):
            break
    out[ok] = 0.5 * (lo + hi)
    return out


def pressure_cutoff(
    z: float, depth: float | None, max_gain: float = 10.0, *, current: float = 0.0,
    g: float = 9.81,
) -> tuple[float, float]:
    """The cut-off where the gain ``1/K_p`` of the conversion reaches ``max_gain``.

    Parameters
    ----------
    z : float
        Sensor elevation, m (≤ 0).
    depth : float or None
        Mean depth, m; ``None`` for deep water.
    max_gain : float
        Largest acceptable ``1/K_p`` (> 1).
    current : float
        Uniform current along the waves, m/s.
    g : float
        m/s².

    Returns
    -------
    omega_c : float
        Absolute angular frequency of the cut-off, rad/s: ``σ(k_c) + k_c U`` with
        ``K_p(k_c) = 1/max_gain``, or the blocking frequency of an opposing current
        when that is lower; ``inf`` for a sensor at the surface (``z = 0``).
    k_c : float
        Its wavenumber, 1/m.
    """
    zf, h = _check_geometry(z, depth)
    gain = float(max_gain)
    if not np.isfinite(gain) or gain <= 1.0:
        raise ValueError(f"max_gain must be a number > 1, got {max_gain}")
    if zf == 0.0:
        return float("inf"), float("inf")
    if h is None:
        k_c = np.log(gain) / (-zf)
    else:
        target = 1.0 / gain
        lo, hi = 0.0, 1.0
        while pressure_response(np.array([hi]), zf, h)[0] > target:
            hi *= 2.0
        for _ in range(_BISECTIONS):
            mid = 0.5 * (lo + hi)
            if pressure_response(np.array([mid]), zf, h)[0] > target:
                lo = mid
            else:
                hi = mid
        k_c = 0.5 * (lo + hi)
    u = float(current)
    if u < 0:
        kb = _blocking_wavenumber(u, g, h)
        if kb < k_c:
            k_c = kb
    omega_c = float(_intrinsic(np.array([k_c]), g, h)[0] + k_c * u)
    return omega_c, float(k_c)
