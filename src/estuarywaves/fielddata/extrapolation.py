"""Continue a measured current profile from its shallowest valid bin to the surface.

An ADCP sees the current only below some depth ``z_top < 0`` (side-lobe
contamination and the blanking distance hide the top 1-7 m), but the wave
engine needs ``U(z)`` up to ``z = 0``.  Three continuations are offered (Zheng,
Li & Ellingsen 2023, §4.3 and appendix C):

``polynomial``
    A least-squares polynomial in ``z`` through the valid bins, evaluated up to
    the surface (the paper fits degree 7).  To guard against over-fitting a
    short profile the degree is lowered to ``min(degree, n // 2 − 1)`` for
    ``n`` bins, i.e. at least two samples per coefficient; this is reported
    in ``degree`` and warned about.
``shifted``
    The measured profile moved up by ``|z_top|`` so that the shallowest bin
    sits at ``z = 0`` (the shape-preserving quintic fit of
    :func:`estuarywaves.physics.profiles.sampled`, ``method="monotone"``).
``zero_shear``
    The measured profile (shape-preserving quintic fit) below ``z_top`` and a constant above it:
    zero surface shear.  The shear is tapered to zero over a layer of thickness
    ``taper`` just above ``z_top`` by the cubic Hermite blend
    ``U'(z) = U'(z_top)·(1 − 3ξ² + 2ξ³) + U''(z_top)·taper·(ξ − 2ξ² + ξ³)``,
    ``ξ = (z − z_top)/taper``, so that ``U`` stays C² (a
    kink would put a delta function in ``U''`` that the Rayleigh equation feels
    but a pointwise ``U''`` misses).  ``taper = 0`` gives the exact kink.

Every method returns the profile in the surface frame (``U(0) = 0``; the
surface current removed) as an :mod:`estuarywaves.physics.profiles` object, with the
diagnostics of :class:`Extrapolation`:

* ``δ(k) = sqrt(k/g) ∫ U' e^{2kz} dz`` at ``k = ω²/g`` and ``δ_ω(ω) = 2 δ(ω²/g)``
  on the given ω (as :func:`estuarywaves.physics.profiles.weak_shear_delta`, integrated
  piecewise across the joins of the continued profile);
* the fraction of the wave-weighted shear above the shallowest bin,
  ``F(k) = ∫_{z_top}^0 U' e^{2kz} dz / ∫_{−∞}^0 U' e^{2kz} dz`` at ``k = ω²/g``
  (how much of what the waves feel is extrapolated rather than measured).

Inputs are the along-wave component ``u`` (m/s) at heights ``z`` (m, < 0,
upward); see :func:`estuarywaves.fielddata.pairing.along_wave_profile` to get them
from an ADCP Dataset.

:func:`extrapolate_vector` continues the east and north components of one
ADCP record separately, by the same method on the same bins, and returns a
:class:`~estuarywaves.physics.profiles.VectorProfile` (:class:`VectorExtrapolation`).
The least-squares polynomial is linear in the data, so continuing the
components and then projecting on a direction gives the same profile above
the deepest bin as projecting first (to round-off).  The shifted and
zero-shear continuations are linear too when they interpolate
(``smoothing = 0``) and the shape-preserving limiter of
:func:`estuarywaves.physics.profiles.sampled` is idle; a smoothing spline, the
limiter and the length of the bounded tail below the deepest bin depend on the
data, so there the two orders differ slightly.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from estuarywaves.physics import profiles
from estuarywaves.physics.profiles import Profile, VectorProfile
from estuarywaves.physics.profiles.measured_batch import sampled_many

__all__ = [
    "METHODS",
    "Extrapolation",
    "ZeroSurfaceShearProfile",
    "polynomial",
    "shifted",
    "zero_shear",
    "extrapolate",
    "continued",
    "continued_many",
    "combine_continued",
    "compare_methods",
    "surface_shear_fraction",
    "VectorExtrapolation",
    "extrapolate_vector",
]

#: Names of the continuation methods.
METHODS: tuple[str, ...] = ("polynomial", "shifted", "zero_shear")

#: Default angular frequencies for the diagnostics, rad/s (periods 2.5-25 s).
DEFAULT_OMEGA = 2 * np.pi * np.linspace(0.04, 0.4, 19)


@dataclass(frozen=True)
class Extrapolation:
    """A continued profile and its diagnostics.

    Attributes
    ----------
    profile : Profile
        Surface-frame profile (``U(0) = 0``), along the wave direction.
    method : str
        One of :data:`METHODS`.
    z_top : float
        Height of the shallowest valid bin, m (< 0).
    surface_current : float
        ``U(0)`` of the continued profile before the surface frame was taken, m/s.
    degree : int
        Polynomial degree used (``polynomial``) or spline order.
    omega : ndarray, shape (m,)
        Angular frequencies of the diagnostics, rad/s.
    delta_k : ndarray, shape (m,)
        ``δ(k)`` at ``k = ω²/g``.
    delta_omega : ndarray, shape (m,)
        ``δ_ω(ω)``.
    shear_fraction_above : ndarray, shape (m,)
        ``F(k)`` at ``k = ω²/g`` (NaN where the total weighted shear is zero).
    """

    profile: Profile
    method: str
    z_top: float
    surface_current: float
    degree: int
    omega: NDArray[np.float64]
    delta_k: NDArray[np.float64]
    delta_omega: NDArray[np.float64]
    shear_fraction_above: NDArray[np.float64]


@dataclass(frozen=True, eq=False)
class ZeroSurfaceShearProfile(Profile):
    """``base`` below ``z_top``; above, the shear tapers to 0 over ``taper`` m, then U is constant.

    With ``s = U'_base(z_top)``, ``q = U''_base(z_top)``, ``τ = taper`` and
    ``ξ = (z − z_top)/τ`` in [0, 1] (a cubic Hermite blend of ``U'``, so that
    ``U``, ``U'`` and ``U''`` are continuous at both ends of the layer)::

        U'(z)  = s (1 − 3ξ² + 2ξ³) + q τ (ξ − 2ξ² + ξ³)
        U''(z) = [s (6ξ² − 6ξ) + q τ (1 − 4ξ + 3ξ²)] / τ
        U(z)   = U_base(z_top) + τ [s (ξ − ξ³ + ξ⁴/2) + q τ (ξ²/2 − 2ξ³/3 + ξ⁴/4)]

    and ``U`` is constant above the layer (``ξ = 1``).  ``τ = 0`` is the exact
    kink: ``U`` constant from ``z_top`` up.
    """

    base: Profile
    z_top: float
    taper: float

    @property
    def z_min(self) -> float:  # type: ignore[override]
        return self.base.z_min

    def _top(self) -> tuple[float, float, float]:
        """``(s, q, U_base(z_top))`` of the class docstring, computed once."""
        cached = self.__dict__.get("_top_cache")
        if cached is None:
            zt = np.array(self.z_top)
            cached = (float(self.base.dU(zt)),
                      float(self.base.d2U(zt)) if self.taper > 0 else 0.0,
                      float(self.base.U(zt)))
            object.__setattr__(self, "_top_cache", cached)
        return cached

    def _parts(self, z: ArrayLike):
        z = np.asarray(z, dtype=float)
        if self.taper > 0:
            xi = np.clip((z - self.z_top) / self.taper, 0.0, 1.0)
        else:
            xi = np.where(z > self.z_top, 1.0, 0.0)
        s, q, u0 = self._top()
        return z, xi, s, q, u0

    def _above(self, xi: NDArray, s: float, q: float, u0: float, nu: int) -> NDArray:
        """Derivative ``nu`` of ``U`` in and above the taper layer (class docstring)."""
        tau = self.taper
        qt = q * tau
        if nu == 0:  # the polynomials of the class docstring in Horner form
            return u0 + tau * xi * (s + xi * (0.5 * qt + xi * (-s - (2.0 / 3.0) * qt
                                                               + xi * (0.5 * s + 0.25 * qt))))
        if tau <= 0:
            return np.zeros_like(xi)
        rest = 1.0 - xi  # factored, so that U' and U'' are exactly 0 from the layer's top up
        if nu == 1:
            return rest * rest * (s * (1.0 + 2.0 * xi) + qt * xi)
        return rest * (qt * (1.0 - 3.0 * xi) - 6.0 * s * xi) / tau

    def _join(self, z: NDArray, xi: NDArray, below: NDArray, nu: int) -> NDArray:
        """``below`` (the base's derivative ``nu``) up to ``z_top``, the layer's above it."""
        out = np.array(below, dtype=float, copy=True)
        up = z > self.z_top
        if np.any(up):
            s, q, u0 = self._top()
            out[up] = self._above(xi[up], s, q, u0, nu)
        return out

    def _value(self, z: ArrayLike, nu: int) -> NDArray[np.float64]:
        z, xi, _, _, _ = self._parts(z)
        below = (self.base.U, self.base.dU, self.base.d2U)[nu](np.minimum(z, self.z_top))
        return self._join(z, xi, below, nu)

    def U(self, z: ArrayLike) -> NDArray[np.float64]:  # noqa: N802
        return self._value(z, 0)

    def dU(self, z: ArrayLike) -> NDArray[np.float64]:  # noqa: N802
        return self._value(z, 1)

    def d2U(self, z: ArrayLike) -> NDArray[np.float64]:  # noqa: N802
        return self._value(z, 2)

    def derivatives(self, z: ArrayLike) -> tuple[NDArray, NDArray, NDArray]:
        """``(U, U', U'')`` with the base profile's in one pass (the values of the three
        methods)."""
        z, xi, _, _, _ = self._parts(z)
        below = self.base.derivatives(np.minimum(z, self.z_top))
        u, du, d2u = (self._join(z, xi, b, nu) for nu, b in enumerate(below))
        return u, du, d2u


def _clean(z: ArrayLike, u: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    z = np.asarray(z, dtype=float).ravel()
    u = np.asarray(u, dtype=float).ravel()
    if z.shape != u.shape:
        raise ValueError(f"extrapolation: z has {z.size} values but u has {u.size}")
    ok = np.isfinite(z) & np.isfinite(u)
    if not ok.any():
        raise ValueError("extrapolation: the profile has no valid (finite) bin; all NaN")
    if (~ok).any():
        warnings.warn(
            f"extrapolation: {int((~ok).sum())} of {z.size} bins are NaN and were left out",
            RuntimeWarning,
            stacklevel=3,
        )
    z, u = z[ok], u[ok]
    if np.any(z >= 0):
        raise ValueError(
            f"extrapolation: bins must lie below the surface (z < 0); max z = {z.max():g} m"
        )
    order = np.argsort(z)
    z, u = z[order], u[order]
    if np.any(np.diff(z) <= 0):
        raise ValueError("extrapolation: repeated bin heights")
    return z, u


def surface_shear_fraction(profile: Profile, k: ArrayLike, z_top: float) -> NDArray[np.float64]:
    """``F(k) = ∫_{z_top}^0 U' e^{2kz} dz / ∫_{−∞}^0 U' e^{2kz} dz``.

    Parameters
    ----------
    profile : Profile
        Any profile.
    k : array_like
        Wavenumbers, 1/m (> 0).
    z_top : float
        Height of the shallowest measured bin, m (< 0).

    Returns
    -------
    ndarray
        Same shape as ``k``; NaN where the denominator vanishes.  Values
        outside [0, 1] mean the shear changes sign over the column.
    """
    k = np.asarray(k, dtype=float)
    top = profiles.weighted_shear(k, profile, lower=z_top)
    tot = profiles.weighted_shear(k, profile)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(np.abs(tot) > 1e-14 * np.maximum(np.abs(top), 1e-300), top / tot, np.nan)


def _diagnose(
    profile: Profile,
    method: str,
    z_top: float,
    u0: float,
    degree: int,
    omega: ArrayLike | None,
    g: float,
) -> Extrapolation:
    om = DEFAULT_OMEGA if omega is None else np.asarray(omega, dtype=float)
    k = om**2 / g
    return Extrapolation(
        profile=profile,
        method=method,
        z_top=float(z_top),
        surface_current=float(u0),
        degree=int(degree),
        omega=om,
        delta_k=(dk := profiles.weak_shear_delta(k, profile, g)),
        delta_omega=2.0 * dk,
        shear_fraction_above=surface_shear_fraction(profile, k, z_top),
    )


def polynomial(
    z: ArrayLike,
    u: ArrayLike,
    *,
    degree: int = 7,
    omega: ArrayLike | None = None,
    g: float = 9.81,
) -> Extrapolation:
    """Polynomial continuation: least-squares degree-``degree`` fit, evaluated up to ``z = 0``.

    Parameters
    ----------
    z : array_like, shape (n,)
        Bin heights, m (< 0, upward); NaN bins are dropped with a warning.
    u : array_like, shape (n,)
        Along-wave current at ``z``, m/s.
    degree : int
        Requested degree (paper: 7).  Lowered to ``min(degree, n // 2 − 1)``
        (at least two bins per coefficient) with a warning.
    omega : array_like, optional
        Angular frequencies (rad/s) for the diagnostics.
    g : float
        Gravitational acceleration, m/s².

    Returns
    -------
    Extrapolation
    """
    z, u = _clean(z, u)
    deg = min(int(degree), z.size // 2 - 1)
    if deg < 1:
        raise ValueError(
            f"extrapolation: a polynomial continuation needs at least 4 valid bins, got {z.size}"
        )
    if deg < degree:
        warnings.warn(
            f"extrapolation: polynomial degree lowered from {degree} to {deg} for "
            f"{z.size} bins (at least two bins per coefficient)",
            RuntimeWarning,
            stacklevel=2,
        )
    raw = profiles.sampled(z, u, method="polynomial", degree=deg)
    u0 = raw.surface_value
    prof = profiles.to_surface_frame(raw)
    return _diagnose(prof, "polynomial", z[-1], u0, deg, omega, g)


def shifted(
    z: ArrayLike,
    u: ArrayLike,
    *,
    omega: ArrayLike | None = None,
    g: float = 9.81,
    smoothing: float = 0.0,
) -> Extrapolation:
    """Shifted profile: move the samples up by ``|z_top|`` so the shallowest bin is at ``z = 0``.

    ``U_new(z) = U_meas(z + z_top)``; represented by the shape-preserving
    quintic fit of :func:`estuarywaves.physics.profiles.sampled` (``method="monotone"``,
    ``smoothing`` as there; built on a cubic when there are fewer than 6 bins).

    Parameters
    ----------
    z, u : array_like, shape (n,)
        Bin heights (m, < 0) and along-wave current (m/s).
    omega : array_like, optional
        Angular frequencies (rad/s) for the diagnostics.
    g : float
        Gravitational acceleration, m/s².
    smoothing : float
        Spline smoothing factor (m²/s² summed); 0 interpolates.

    Returns
    -------
    Extrapolation
        ``z_top`` is the original height of the shallowest bin.
    """
    z, u = _clean(z, u)
    z_top = float(z[-1])
    zs = z - z_top
    zs[-1] = 0.0
    k = 5 if z.size >= 6 else 3
    if z.size < 4:
        raise ValueError(
            f"extrapolation: the shifted profile needs at least 4 valid bins, got {z.size}"
        )
    raw = profiles.sampled(zs, u, method="monotone", degree=k, smoothing=smoothing)
    u0 = raw.surface_value
    return _diagnose(profiles.to_surface_frame(raw), "shifted", z_top, u0, k, omega, g)


def zero_shear(
    z: ArrayLike,
    u: ArrayLike,
    *,
    taper: float | None = None,
    omega: ArrayLike | None = None,
    g: float = 9.81,
    smoothing: float = 0.0,
) -> Extrapolation:
    """Zero surface shear: the measured profile below ``z_top``, constant above.

    Parameters
    ----------
    z, u : array_like, shape (n,)
        Bin heights (m, < 0) and along-wave current (m/s).
    taper : float, optional
        Thickness (m) of the layer above ``z_top`` over which the shear goes
        smoothly to zero (see the module docstring).  Default: half the bin
        spacing, at most ``|z_top|``; 0 for an exact kink.
    omega : array_like, optional
        Angular frequencies (rad/s) for the diagnostics.
    g : float
        Gravitational acceleration, m/s².
    smoothing : float
        Spline smoothing of the measured part; 0 interpolates.

    Returns
    -------
    Extrapolation
    """
    z, u = _clean(z, u)
    if z.size < 4:
        raise ValueError(
            f"extrapolation: the zero-shear profile needs at least 4 valid bins, got {z.size}"
        )
    z_top = float(z[-1])
    if taper is None:
        taper = 0.5 * float(np.median(np.diff(z))) if z.size > 1 else 0.0
    taper = float(min(max(taper, 0.0), abs(z_top)))
    k = 5 if z.size >= 6 else 3
    # the fit above z_top is replaced by the constant: check it only up to z_top
    base = profiles.sampled(z, u, method="monotone", degree=k, smoothing=smoothing, warn=False)
    profiles.warn_departures(base, above=False, stacklevel=2)
    raw = ZeroSurfaceShearProfile(base, z_top, taper)
    u0 = raw.surface_value
    return _diagnose(profiles.to_surface_frame(raw), "zero_shear", z_top, u0, k, omega, g)


def extrapolate(
    z: ArrayLike, u: ArrayLike, method: str = "polynomial", **kwargs: object
) -> Extrapolation:
    """Dispatch to :func:`polynomial`, :func:`shifted` or :func:`zero_shear` by name.

    Examples
    --------
    >>> import numpy as np
    >>> import estuarywaves as ew
    >>> z = np.array([-2.0, -3.0, -4.0, -5.0, -6.0, -8.0, -10.0])  # ADCP bins, m
    >>> u = 0.5 + 0.05 * z  # along the waves, m/s
    >>> ext = ew.extrapolate(z, u, method="zero_shear")
    >>> ext.method, round(float(ext.surface_current), 4)  # the top bin's value, plus the taper
    ('zero_shear', 0.4125)
    >>> round(float(ext.profile.U(0.0)), 6), round(float(ext.profile.dU(0.0)), 6)  # surface frame
    (0.0, 0.0)
    """
    funcs = {"polynomial": polynomial, "shifted": shifted, "zero_shear": zero_shear}
    if method not in funcs:
        raise ValueError(
            f"extrapolation: method must be one of {', '.join(METHODS)}, got {method!r}"
        )
    return funcs[method](z, u, **kwargs)  # type: ignore[operator]


def continued(
    z: ArrayLike,
    u: ArrayLike,
    method: str = "polynomial",
    *,
    degree: int = 7,
    smoothing: float = 0.0,
    taper: float | None = None,
) -> Profile:
    """The continued profile of :func:`extrapolate` alone, in the frame of the bins.

    The same profile as ``extrapolate(z, u, method, ...).profile`` before its
    shift to the surface frame (``U(0)`` is the continuation's
    ``surface_current``), without the diagnostics, the fit's departure report
    or any warning: for many continuations of noisy copies of one profile.

    Parameters
    ----------
    z, u : array_like, shape (n,)
        Bin heights (m, < 0) and along-wave current (m/s), all finite.
    method : {"polynomial", "shifted", "zero_shear"}
    degree : int
        Requested polynomial degree (lowered as :func:`polynomial` does).
    smoothing, taper : float
        As :func:`shifted` and :func:`zero_shear`.

    Returns
    -------
    Profile
        A :class:`~estuarywaves.physics.profiles.SampledProfile` (polynomial,
        shifted) or a :class:`ZeroSurfaceShearProfile` over one.
    """
    z, u = _clean(z, u)
    if method == "polynomial":
        deg = min(int(degree), z.size // 2 - 1)
        if deg < 1:
            raise ValueError(f"extrapolation: a polynomial continuation needs at least 4 valid "
                             f"bins, got {z.size}")
        return profiles.sampled(z, u, method="polynomial", degree=deg, warn=False, report=False)
    if z.size < 4:
        raise ValueError(f"extrapolation: the {method} profile needs at least 4 valid bins, "
                         f"got {z.size}")
    k = 5 if z.size >= 6 else 3
    z_top = float(z[-1])
    if method == "shifted":
        zs = z - z_top
        zs[-1] = 0.0
        return profiles.sampled(zs, u, method="monotone", degree=k, smoothing=smoothing,
                                warn=False, report=False)
    if method != "zero_shear":
        raise ValueError(
            f"extrapolation: method must be one of {', '.join(METHODS)}, got {method!r}"
        )
    if taper is None:
        taper = 0.5 * float(np.median(np.diff(z))) if z.size > 1 else 0.0
    taper = float(min(max(taper, 0.0), abs(z_top)))
    base = profiles.sampled(z, u, method="monotone", degree=k, smoothing=smoothing, warn=False,
                            report=False)
    return ZeroSurfaceShearProfile(base, z_top, taper)


def continued_many(
    z: ArrayLike,
    u: ArrayLike,
    method: str = "polynomial",
    *,
    degree: int = 7,
    smoothing: float = 0.0,
    taper: float | None = None,
) -> list[Profile]:
    """:func:`continued` of every row of ``u`` on the same bins ``z``.

    The shifted and zero-shear continuations fit every row at once
    (:func:`~estuarywaves.physics.profiles.measured_batch.sampled_many`: the
    same fits to round-off); the polynomial, linear in the bins, row by row.

    Parameters
    ----------
    z : array_like, shape (n,)
        Bin heights (m, < 0), all finite.
    u : array_like, shape (rows, n)
        Along-wave currents of the copies (m/s), all finite.
    method, degree, smoothing, taper
        As :func:`continued`.

    Returns
    -------
    list of Profile
        ``[continued(z, u_b, method, ...) for u_b in u]``.
    """
    uu = np.atleast_2d(np.asarray(u, dtype=float))
    zz = np.asarray(z, dtype=float).ravel()
    order = np.argsort(zz)
    zz, uu = zz[order], uu[:, order]
    if method == "polynomial" or zz.size < 4 or method not in METHODS:
        return [continued(zz, row, method, degree=degree, smoothing=smoothing, taper=taper)
                for row in uu]
    if np.any(zz >= 0) or np.any(np.diff(zz) <= 0) or not np.all(np.isfinite(uu)):
        raise ValueError("extrapolation: continued_many needs distinct bins below the surface "
                         "and finite currents")
    k = 5 if zz.size >= 6 else 3
    z_top = float(zz[-1])
    if method == "shifted":
        zs = zz - z_top
        zs[-1] = 0.0
        return list(sampled_many(zs, uu, degree=k, smoothing=smoothing))
    if taper is None:
        taper = 0.5 * float(np.median(np.diff(zz))) if zz.size > 1 else 0.0
    taper = float(min(max(taper, 0.0), abs(z_top)))
    return [ZeroSurfaceShearProfile(b, z_top, taper)
            for b in sampled_many(zz, uu, degree=k, smoothing=smoothing)]


def combine_continued(parts: list[Profile], weights: ArrayLike) -> Profile:
    r"""``U(z) = Σ_b w_b U_b(z)`` of continuations of the same bins by the same method, exactly.

    Every continuation is linear in its fit: a polynomial or shifted profile
    is a :class:`~estuarywaves.physics.profiles.SampledProfile`, combined by
    :func:`~estuarywaves.physics.profiles.combine_sampled`; a zero-shear
    profile's taper layer is linear in its base's ``(U'(z_top), U''(z_top),
    U(z_top))`` (:class:`ZeroSurfaceShearProfile`), and every part shares
    ``z_top`` and the taper (they depend on the bins alone), so the
    combination is the zero-shear profile of the combined bases.  ``U``,
    ``U'`` and ``U''`` are the combinations of the parts' to round-off, and
    the result is C² where the parts are.

    Parameters
    ----------
    parts : list of Profile, length B
        Outputs of :func:`continued` on the same bins and method.
    weights : array_like, shape (B,)

    Returns
    -------
    Profile
    """
    if all(isinstance(p, ZeroSurfaceShearProfile) for p in parts):
        first = parts[0]
        if any(p.z_top != first.z_top or p.taper != first.taper for p in parts):
            raise ValueError("extrapolation: zero-shear parts must share z_top and the taper")
        return ZeroSurfaceShearProfile(
            profiles.combine_sampled([p.base for p in parts], weights), first.z_top,
            first.taper)
    return profiles.combine_sampled(parts, weights)  # type: ignore[arg-type]


def compare_methods(z: ArrayLike, u: ArrayLike, **kwargs: object) -> dict[str, Extrapolation]:
    """All three continuations of one profile, keyed by method name."""
    return {m: extrapolate(z, u, m, **kwargs) for m in METHODS}


@dataclass(frozen=True)
class VectorExtrapolation:
    """A continued current vector (east and north) and the diagnostics of each component.

    Attributes
    ----------
    profile : VectorProfile
        Surface-frame vector profile (``U(0) = (0, 0)``): ``u_x`` the east,
        ``u_y`` the north component, m/s.
    method : str
        One of :data:`METHODS`.
    east, north : Extrapolation
        The continuation of each component, with its diagnostics (``δ``,
        ``F``) and ``surface_current``.
    z : ndarray, shape (n,)
        The bins used (m, < 0, ascending): those where ``z``, ``u_east`` and
        ``u_north`` are all finite.
    dropped : int
        Bins left out because one of the three was NaN.
    g : float
        Gravitational acceleration of the diagnostics, m/s².
    """

    profile: VectorProfile
    method: str
    east: Extrapolation
    north: Extrapolation
    z: NDArray[np.float64]
    dropped: int
    g: float

    @property
    def z_top(self) -> float:
        """Height of the shallowest bin used, m (< 0)."""
        return self.east.z_top

    @property
    def surface_current(self) -> NDArray[np.float64]:
        """``(u_east, u_north)`` at ``z = 0`` of the continuation before the surface frame, m/s."""
        return np.array([self.east.surface_current, self.north.surface_current])

    def along(self, theta: float, omega: ArrayLike | None = None) -> Extrapolation:
        """The continuation's component along ``theta``, with its own diagnostics.

        Parameters
        ----------
        theta : float
            Direction, radians counter-clockwise from east (e.g. the waves'
            propagation direction ``π/2 − radians(dir_from + 180°)``).
        omega : array_like, optional
            Angular frequencies of the diagnostics (rad/s); default those of
            the components.

        Returns
        -------
        Extrapolation
            ``profile = self.profile.along(theta)``; ``surface_current`` is
            ``cos θ u_E(0) + sin θ u_N(0)``.
        """
        om = self.east.omega if omega is None else omega
        c, s = np.cos(float(theta)), np.sin(float(theta))
        u0 = c * self.east.surface_current + s * self.north.surface_current
        return _diagnose(
            self.profile.along(theta), self.method, self.z_top, u0, self.east.degree, om, self.g
        )


def extrapolate_vector(
    z: ArrayLike,
    u_east: ArrayLike,
    u_north: ArrayLike,
    method: str = "polynomial",
    **kwargs: object,
) -> VectorExtrapolation:
    """Continue both horizontal components of one ADCP record to the surface.

    The bins where ``z``, ``u_east`` or ``u_north`` is not finite are left out
    (with a warning saying how many), so that both components are continued
    from the same bins; then :func:`extrapolate` runs on each component with
    the same ``method`` and keywords.  Warnings of a component's fit are
    re-issued naming the component.

    Parameters
    ----------
    z : array_like, shape (n,)
        Bin heights, m (< 0, upward).
    u_east, u_north : array_like, shape (n,)
        East and north current (m/s, the direction the water goes to).
    method : {"polynomial", "shifted", "zero_shear"}
        The continuation (module docstring).
    **kwargs
        Passed to the method (``degree``; ``smoothing``, ``taper``; ``omega``,
        ``g``).

    Returns
    -------
    VectorExtrapolation
        ``profile`` is ``vector(east.profile, north.profile)``, in the surface
        frame.

    Raises
    ------
    ValueError
        Mismatched lengths, no bin with all three finite, or an error of the
        method (too few bins, ...).

    Examples
    --------
    >>> import numpy as np
    >>> import estuarywaves as ew
    >>> z = np.array([-2.0, -3.0, -4.0, -5.0, -6.0, -8.0, -10.0])
    >>> ext = ew.extrapolate_vector(z, 0.5 + 0.05 * z, np.full(z.size, 0.2), method="zero_shear")
    >>> round(float(ext.east.surface_current), 4), round(float(ext.north.surface_current), 4)
    (0.4125, 0.2)
    >>> round(float(ext.profile.along(0.0).U(-4.0)), 4)  # east component, surface frame
    -0.1125
    """
    z = np.asarray(z, dtype=float).ravel()
    ue = np.asarray(u_east, dtype=float).ravel()
    un = np.asarray(u_north, dtype=float).ravel()
    if not (z.shape == ue.shape == un.shape):
        raise ValueError(
            f"extrapolation: z, u_east and u_north must have the same length, got "
            f"{z.size}, {ue.size} and {un.size}"
        )
    ok = np.isfinite(z) & np.isfinite(ue) & np.isfinite(un)
    if not ok.any():
        raise ValueError(
            "extrapolation: no bin has finite z, u_east and u_north; the profile is all NaN"
        )
    dropped = int((~ok).sum())
    if dropped:
        warnings.warn(
            f"extrapolation: {dropped} of {z.size} bins have NaN u_east or u_north (or z) "
            "and were left out of both components",
            RuntimeWarning,
            stacklevel=2,
        )
    z, ue, un = z[ok], ue[ok], un[ok]
    results = {}
    for name, u in (("u_east", ue), ("u_north", un)):
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            results[name] = extrapolate(z, u, method, **kwargs)
        for w in caught:
            warnings.warn(f"{name}: {w.message}", w.category, stacklevel=2)
    east, north = results["u_east"], results["u_north"]
    g = float(kwargs.get("g", 9.81))  # type: ignore[arg-type]
    order = np.argsort(z)
    return VectorExtrapolation(
        profile=profiles.vector(east.profile, north.profile),
        method=method,
        east=east,
        north=north,
        z=z[order],
        dropped=dropped,
        g=g,
    )
