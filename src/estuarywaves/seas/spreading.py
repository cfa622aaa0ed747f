"""Directional distributions ``D(θ; f)`` from the first four Fourier moments.

A directional wave spectrum is written ``E(f, θ) = E(f) D(θ; f)`` with
``∫₀^{2π} D dθ = 1`` (θ in radians).  A buoy measures only the first four
Fourier moments of ``D`` at each frequency::

    a1 = ∫ D cos θ dθ,   b1 = ∫ D sin θ dθ,   a2 = ∫ D cos 2θ dθ,   b2 = ∫ D sin 2θ dθ,

equivalently the complex moments ``c_n = a_n + i b_n = ∫ D e^{inθ} dθ``, the
mean direction ``θ₁ = atan2(b1, a1)`` and ``r1 = |c1|``, ``r2 = |c2|``.  The
functions here reconstruct ``D`` from them in two documented ways:

* **cos-2s** (Longuet-Higgins, Cartwright & Smith 1963):
  ``D = C(s) cos^{2s}((θ − θ₁)/2)`` with ``C(s) = Γ(s+1) / (2√π Γ(s+½))``,
  whose moments are ``r_n = Γ(s+1)² / (Γ(s+1−n) Γ(s+1+n))``, i.e.
  ``r1 = s/(s+1)`` and ``r2 = s(s−1)/((s+1)(s+2))``.  The spreading parameter is
  taken from ``r1`` by default (``s = r1/(1 − r1)``): ``r1`` is monotonic in
  ``s`` over all ``s ≥ 0``, so the inverse is unique, and the first-order
  moment is the better-estimated one (buoy noise and the cos-2s shape's misfit
  show more in ``r2``).  ``s_from="r2"`` inverts the second identity on its
  monotonic branch ``s ≥ 1`` (``r2 ≥ 0``), using the second moment about the
  mean direction.
* **Maximum entropy** (Lygre & Krogstad 1986): the distribution of largest
  entropy ``−∫ D ln D dθ`` whose first four moments equal the data, in closed
  form::

      φ₁ = (c₁ − c₂ c₁*) / (1 − |c₁|²),   φ₂ = c₂ − c₁ φ₁,
      D(θ) = (1/2π) (1 − φ₁ c₁* − φ₂ c₂*) / |1 − φ₁ e^{−iθ} − φ₂ e^{−2iθ}|².

  It exists (and is non-negative) only when the moments are those of some
  distribution: ``|c₁| < 1`` and a positive-definite Toeplitz matrix of
  ``(1, c₁, c₂)``, i.e. a positive numerator.  Where that fails, where a moment
  is missing, or where the distribution is too narrow to be integrated on the
  given θ grid, :func:`mem` falls back to cos-2s for that frequency and warns
  with the number of frequencies concerned (:class:`SpreadingWarning`).

The angle may be any angle measured in one sense from one origin: these
formulas are the same in the engine convention (``θ`` towards,
counter-clockwise from east) and in the file convention (``α`` coming from,
clockwise from north), since the two differ by a reflection and a rotation
(see :mod:`estuarywaves.seas.directions`).  Arrays ``a1 … b2`` of shape (nf,) give
``D`` of shape (nf, nθ).

This module also builds a wavespectra-style two-dimensional spectrum
``efth(time, freq, dir)`` from the frequency spectrum and moments
(:func:`to_2d`); the way there is
:func:`estuarywaves.records.directional_moments.from_2d`.
"""

from __future__ import annotations

import warnings

import numpy as np
import xarray as xr
from numpy.typing import ArrayLike, NDArray
from scipy.special import gammaln

from estuarywaves.runtime.errors import EstuaryWavesWarning

__all__ = [
    "SpreadingWarning",
    "cos2s",
    "cos2s_moments",
    "cos2s_parameters",
    "mem",
    "mem_valid",
    "from_moments",
    "moments",
    "circular_widths",
    "to_2d",
]

_TWO_PI = 2.0 * np.pi
#: r1 beyond this is treated as this (s = r1/(1 − r1) ≈ 1e6): a physical spread is never zero.
R1_MAX = 1.0 - 1e-6
#: A reconstructed distribution whose integral on the θ grid misses 1 by more than this
#: is "too narrow for the grid".
GRID_TOLERANCE = 1e-3


class SpreadingWarning(EstuaryWavesWarning):
    """A reconstruction fell back to another method; the message says for how many frequencies."""


def _as_1d(name: str, x: ArrayLike) -> NDArray[np.float64]:
    arr = np.atleast_1d(np.asarray(x, dtype=float))
    if arr.ndim != 1:
        raise ValueError(f"{name}: expected a 1-D array (one value per frequency), got {arr.shape}")
    return arr


def _theta_grid(theta: ArrayLike) -> NDArray[np.float64]:
    th = np.asarray(theta, dtype=float)
    if th.ndim != 1 or th.size < 3:
        raise ValueError(f"theta: expected a 1-D grid of at least 3 directions, got {th.shape}")
    if not np.all(np.isfinite(th)):
        raise ValueError("theta: directions must be finite")
    return th


def circular_widths(theta: ArrayLike) -> NDArray[np.float64]:
    """Quadrature weights (rad) of directions ``theta`` on the circle, shape (nθ,).

    The midpoint rule around the circle: ``w_j = ((θ_{j+1} − θ_{j−1}) mod 2π) / 2``
    with neighbours in angular order, so ``Σ w = 2π``.  On a uniform grid every
    weight is ``2π/nθ`` and the rule is the periodic trapezoidal rule (exact for
    trigonometric polynomials of degree < nθ).

    Raises
    ------
    ValueError
        Repeated directions (modulo 2π).
    """
    th = np.mod(_theta_grid(theta), _TWO_PI)
    order = np.argsort(th)
    s = th[order]
    gaps = np.diff(np.concatenate([s, [s[0] + _TWO_PI]]))
    if np.any(gaps <= 1e-12):
        raise ValueError("theta: repeated directions (modulo 2π)")
    w_sorted = 0.5 * (gaps + np.roll(gaps, 1))
    out = np.empty_like(w_sorted)
    out[order] = w_sorted
    return out


def moments(
    theta: ArrayLike, distribution: ArrayLike
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """First four Fourier moments of ``D`` on a direction grid, by quadrature.

    ``a_n = Σ_j w_j D_j cos nθ_j``, ``b_n = Σ_j w_j D_j sin nθ_j`` with the
    weights of :func:`circular_widths`.

    Parameters
    ----------
    theta : array_like, shape (nθ,)
        Directions, radians.
    distribution : array_like, shape (..., nθ)
        ``D`` in 1/rad.

    Returns
    -------
    a1, b1, a2, b2 : ndarray, shape (...)
        Dimensionless.  They are not divided by ``∫ D``; divide by
        ``Σ w D`` for an unnormalised ``D``.
    """
    th = _theta_grid(theta)
    d = np.asarray(distribution, dtype=float)
    if d.shape[-1] != th.size:
        raise ValueError(
            f"distribution: last axis has {d.shape[-1]} directions, theta has {th.size}"
        )
    w = circular_widths(th)
    return tuple(  # type: ignore[return-value]
        np.sum(d * (w * f(n * th)), axis=-1) for n in (1, 2) for f in (np.cos, np.sin)
    )


def cos2s_moments(s: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """``(r1, r2)`` of the cos-2s distribution: ``s/(s+1)`` and ``s(s−1)/((s+1)(s+2))``."""
    s = np.asarray(s, dtype=float)
    if np.any(s < 0):
        raise ValueError("cos2s_moments: s must be >= 0")
    return s / (s + 1.0), s * (s - 1.0) / ((s + 1.0) * (s + 2.0))


def cos2s_parameters(
    a1: ArrayLike,
    b1: ArrayLike,
    a2: ArrayLike | None = None,
    b2: ArrayLike | None = None,
    *,
    s_from: str = "r1",
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Mean direction and spreading parameter of the cos-2s fit to the moments.

    Parameters
    ----------
    a1, b1 : array_like, shape (nf,)
        First-order moments.  ``θ₁ = atan2(b1, a1)``.
    a2, b2 : array_like, shape (nf,), optional
        Second-order moments; needed for ``s_from="r2"``.
    s_from : {"r1", "r2"}
        ``"r1"``: ``s = r1/(1 − r1)`` (``r1`` capped at ``1 − 1e-6``).
        ``"r2"``: the root ``s ≥ 1`` of ``(1 − m2) s² − (1 + 3 m2) s − 2 m2 = 0``
        with ``m2 = a2 cos 2θ₁ + b2 sin 2θ₁`` the second moment about the mean
        direction (``= r2`` for a cos-2s with ``s ≥ 1``; ``m2 < 0`` is taken as
        0, i.e. ``s = 1``, since ``s ≤ 1`` is not identifiable from it).

    Returns
    -------
    theta1 : ndarray, shape (nf,)
        Mean direction, radians in ``(−π, π]``, in the angle of the moments.
    s : ndarray, shape (nf,)
        Spreading parameter, ``>= 0``; NaN where a needed moment is NaN.
    """
    a1, b1 = _as_1d("a1", a1), _as_1d("b1", b1)
    theta1 = np.arctan2(b1, a1)
    if s_from == "r1":
        r1 = np.clip(np.hypot(a1, b1), 0.0, R1_MAX)
        s = r1 / (1.0 - r1)
    elif s_from == "r2":
        if a2 is None or b2 is None:
            raise ValueError("cos2s_parameters: s_from='r2' needs a2 and b2")
        # the second moment about the mean direction (Kuik et al. 1988's m2): signed,
        # negative for a cos-2s with s < 1
        m2 = _as_1d("a2", a2) * np.cos(2 * theta1) + _as_1d("b2", b2) * np.sin(2 * theta1)
        r2 = np.clip(m2, 0.0, R1_MAX)
        s = ((1 + 3 * r2) + np.sqrt((1 + 3 * r2) ** 2 + 8 * r2 * (1 - r2))) / (2 * (1 - r2))
    else:
        raise ValueError(f"cos2s_parameters: s_from must be 'r1' or 'r2', got {s_from!r}")
    return theta1, s


def cos2s(theta: ArrayLike, theta1: ArrayLike, s: ArrayLike) -> NDArray[np.float64]:
    """The cos-2s distribution ``C(s) cos^{2s}((θ − θ₁)/2)`` (1/rad), shape (nf, nθ).

    ``C(s) = Γ(s+1)/(2√π Γ(s+½))`` makes ``∫₀^{2π} D dθ = 1`` exactly; on a
    grid the quadrature sum is 1 to the grid's resolution of the peak (width
    about ``2/√s`` rad).  NaN ``θ₁`` or ``s`` give a NaN row.

    Parameters
    ----------
    theta : array_like, shape (nθ,)
        Directions, radians.
    theta1, s : array_like, shape (nf,)
        Mean direction (radians, same angle as ``theta``) and spreading parameter (>= 0).
    """
    th = _theta_grid(theta)
    theta1, s = _as_1d("theta1", theta1), _as_1d("s", s)
    theta1, s = np.broadcast_arrays(theta1, s)
    if np.any(s < 0):
        raise ValueError("cos2s: s must be >= 0")
    log_c = gammaln(s + 1.0) - gammaln(s + 0.5) - np.log(2.0 * np.sqrt(np.pi))
    half = np.abs(np.cos(0.5 * (th[None, :] - theta1[:, None])))
    with np.errstate(divide="ignore", invalid="ignore"):
        log_d = log_c[:, None] + 2.0 * s[:, None] * np.log(half)
    log_d = np.where((s[:, None] == 0) & np.isfinite(log_c[:, None]), log_c[:, None], log_d)
    return np.exp(log_d)


def _complex_moments(a1, b1, a2, b2):  # noqa: ANN001, ANN202
    a1, b1, a2, b2 = (_as_1d(n, x) for n, x in zip(("a1", "b1", "a2", "b2"), (a1, b1, a2, b2),
                                                       strict=True))
    a1, b1, a2, b2 = np.broadcast_arrays(a1, b1, a2, b2)
    return a1 + 1j * b1, a2 + 1j * b2


def _mem_coefficients(c1, c2):  # noqa: ANN001, ANN202
    with np.errstate(divide="ignore", invalid="ignore"):
        phi1 = (c1 - c2 * np.conj(c1)) / (1.0 - np.abs(c1) ** 2)
        phi2 = c2 - c1 * phi1
        var = np.real(1.0 - phi1 * np.conj(c1) - phi2 * np.conj(c2))
    return phi1, phi2, var


def mem_valid(
    a1: ArrayLike, b1: ArrayLike, a2: ArrayLike, b2: ArrayLike
) -> NDArray[np.bool_]:
    """True where the maximum-entropy distribution of these moments exists, shape (nf,).

    That is where all four moments are finite, ``r1 < 1`` and the prediction
    error ``1 − φ₁ c₁* − φ₂ c₂*`` (the ratio of the determinants of the 3×3 and
    2×2 Toeplitz matrices of ``(1, c₁, c₂)``) is positive: the moments are
    those of a non-negative distribution.
    """
    c1, c2 = _complex_moments(a1, b1, a2, b2)
    _, _, var = _mem_coefficients(c1, c2)
    ok = np.isfinite(c1) & np.isfinite(c2) & (np.abs(c1) < 1.0)
    return ok & np.isfinite(var) & (var > 1e-12)


def mem(
    theta: ArrayLike,
    a1: ArrayLike,
    b1: ArrayLike,
    a2: ArrayLike,
    b2: ArrayLike,
    *,
    fallback: bool = True,
    return_fallback: bool = False,
) -> NDArray[np.float64] | tuple[NDArray[np.float64], NDArray[np.bool_]]:
    """Maximum-entropy directional distribution (Lygre & Krogstad 1986), shape (nf, nθ).

    Implements ``D(θ) = (1/2π)(1 − φ₁c₁* − φ₂c₂*) / |1 − φ₁e^{−iθ} − φ₂e^{−2iθ}|²``
    with ``φ₁ = (c₁ − c₂c₁*)/(1 − |c₁|²)``, ``φ₂ = c₂ − c₁φ₁``,
    ``c_n = a_n + i b_n``; ``∫ D dθ = 1`` and its first four moments equal the
    input exactly (continuous integrals).

    Parameters
    ----------
    theta : array_like, shape (nθ,)
        Directions, radians, in the same angle as the moments.
    a1, b1, a2, b2 : array_like, shape (nf,)
        Moments of the normalised distribution.
    fallback : bool
        Where the maximum-entropy distribution does not exist (:func:`mem_valid`
        is False but ``a1``, ``b1`` are finite) or its integral on this θ grid
        misses 1 by more than ``1e-3`` (a peak narrower than the grid), use
        :func:`cos2s` with ``s`` from ``r1`` instead, and warn with the count.
        If False those rows are NaN (and still counted in the warning).
    return_fallback : bool
        Also return the boolean mask (nf,) of the frequencies that fell back.

    Returns
    -------
    D : ndarray, shape (nf, nθ)
        1/rad.  Rows with non-finite ``a1`` or ``b1`` are NaN.
    fell_back : ndarray of bool, shape (nf,)
        Only with ``return_fallback``.

    Warns
    -----
    SpreadingWarning
        Some frequencies fell back (or are NaN with ``fallback=False``).
    """
    th = _theta_grid(theta)
    c1, c2 = _complex_moments(a1, b1, a2, b2)
    phi1, phi2, var = _mem_coefficients(c1, c2)
    valid = mem_valid(np.real(c1), np.imag(c1), np.real(c2), np.imag(c2))
    z = np.exp(-1j * th)[None, :]
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        denom = np.abs(1.0 - phi1[:, None] * z - phi2[:, None] * z**2) ** 2
        d = var[:, None] / (_TWO_PI * denom)
    d = np.where(valid[:, None], d, np.nan)
    w = circular_widths(th)
    with np.errstate(invalid="ignore"):
        integral = np.sum(d * w, axis=-1)
    too_narrow = valid & ~(np.abs(integral - 1.0) <= GRID_TOLERANCE)
    first_ok = np.isfinite(c1)
    fell = first_ok & (~valid | too_narrow)
    if fell.any():
        theta1, s = cos2s_parameters(np.real(c1[fell]), np.imag(c1[fell]))
        d[fell] = cos2s(th, theta1, s) if fallback else np.nan
        n_bad, n_narrow = int((fell & ~valid).sum()), int(too_narrow.sum())
        what = "used cos-2s (s from r1)" if fallback else "set to NaN"
        warnings.warn(
            f"mem: {int(fell.sum())} of {fell.size} frequencies {what}: {n_bad} with moments "
            f"of no non-negative distribution (r1 >= 1 or a non-positive-definite Toeplitz "
            f"matrix, or a missing a2/b2), {n_narrow} with a peak narrower than the "
            f"{th.size}-direction grid",
            SpreadingWarning,
            stacklevel=2,
        )
    d[~first_ok] = np.nan
    if return_fallback:
        return d, fell
    return d


def from_moments(
    theta: ArrayLike,
    a1: ArrayLike,
    b1: ArrayLike,
    a2: ArrayLike | None = None,
    b2: ArrayLike | None = None,
    *,
    method: str = "mem",
    s_from: str = "r1",
) -> NDArray[np.float64]:
    """``D(θ; f)`` (1/rad, shape (nf, nθ)) from the moments by ``method``.

    ``method="mem"``: :func:`mem` (falls back to cos-2s with a warning where it
    must); ``method="cos2s"``: :func:`cos2s` with :func:`cos2s_parameters`
    (``s_from``).
    """
    if method == "mem":
        if a2 is None or b2 is None:
            raise ValueError("from_moments: method='mem' needs a2 and b2")
        return mem(theta, a1, b1, a2, b2)  # type: ignore[return-value]
    if method == "cos2s":
        theta1, s = cos2s_parameters(a1, b1, a2, b2, s_from=s_from)
        return cos2s(theta, theta1, s)
    raise ValueError(f"from_moments: method must be 'mem' or 'cos2s', got {method!r}")


_MOMENT_ATTRS = {
    "a1": "first Fourier moment a1 = integral of D(alpha) cos(alpha)",
    "b1": "first Fourier moment b1 = integral of D(alpha) sin(alpha)",
    "a2": "second Fourier moment a2 = integral of D(alpha) cos(2 alpha)",
    "b2": "second Fourier moment b2 = integral of D(alpha) sin(2 alpha)",
}
_ALPHA = ("alpha: direction the waves come from, clockwise from true north "
          "(nautical convention); D normalised to unit integral")


def moment_attrs(name: str) -> dict[str, str]:
    """CF-style attributes of a moment variable in the file (nautical, coming-from) convention."""
    return {
        "units": "1",
        "long_name": _MOMENT_ATTRS[name],
        "comment": _ALPHA,
        "direction_convention": "nautical_coming_from",
    }


def to_2d(
    ds: xr.Dataset,
    dirs: ArrayLike | None = None,
    *,
    method: str = "mem",
    s_from: str = "r1",
) -> xr.Dataset:
    """Wavespectra-style ``efth(..., freq, dir)`` (m²/Hz/degree) from ``efth`` and ``a1 … b2``.

    ``efth(f, α) = efth(f) D(α; f) π/180`` with ``D`` from :func:`from_moments`
    (in 1/rad, renormalised on the direction grid so that
    ``Σ_j efth(f, α_j) Δα_j = efth(f)`` exactly).

    Parameters
    ----------
    ds : xarray.Dataset
        ``efth(..., freq)`` (m²/Hz) and ``a1, b1, a2, b2`` of the same dims, in the
        file convention (coming from, clockwise from north), as the readers give them.
    dirs : array_like, optional
        Directions, degrees, coming from; default every 10° from 0.
    method, s_from : str
        See :func:`from_moments`.

    Returns
    -------
    xarray.Dataset
        ``efth(..., freq, dir)`` in m²/Hz/degree; coordinate ``dir`` in degrees.
    """
    missing = [v for v in ("efth", "a1", "b1", "a2", "b2") if v not in ds]
    if missing:
        raise ValueError(f"to_2d: the Dataset has no {', '.join(missing)}")
    d_deg = np.arange(0.0, 360.0, 10.0) if dirs is None else np.asarray(dirs, dtype=float)
    alpha = np.deg2rad(d_deg)
    e = ds["efth"]
    stacked = [np.asarray(ds[v].transpose(*e.dims).values, dtype=float).reshape(-1)
               for v in ("a1", "b1", "a2", "b2")]
    dist = from_moments(alpha, *stacked, method=method, s_from=s_from)
    w = circular_widths(alpha)
    with np.errstate(invalid="ignore", divide="ignore"):
        dist = dist / np.sum(dist * w, axis=-1, keepdims=True)
    dist = dist.reshape(*e.shape, d_deg.size) * (np.pi / 180.0)
    values = np.asarray(e.values, dtype=float)[..., None] * dist
    coords = {c: e.coords[c] for c in e.coords}
    out = xr.Dataset(
        {"efth": ((*e.dims, "dir"), values)},
        coords={**coords, "dir": ("dir", d_deg)},
    )
    out["efth"].attrs = {
        "units": "m2 Hz-1 degree-1",
        "standard_name": "sea_surface_wave_directional_variance_spectral_density",
        "long_name": f"directional variance density ({method} from a1, b1, a2, b2)",
    }
    out["dir"].attrs = {
        "units": "degree",
        "standard_name": "sea_surface_wave_from_direction",
        "long_name": "direction the waves come from, clockwise from true north",
    }
    out.attrs = dict(ds.attrs)
    return out
