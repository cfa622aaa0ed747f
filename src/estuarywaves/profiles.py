"""Current profiles U(z) for waves travelling along +x.

Conventions (see ``docs/conventions.md``): ``z`` is upward with ``z = 0`` at the
still surface and ``z <= 0`` in the water; ``U(z)`` is the current component
along the wave direction.  In the surface-following frame ``U(0) = 0``;
``U'(z) < 0`` is a *following* shear, ``U'(z) > 0`` an *opposing* shear.

Every profile object exposes ``U(z)``, ``dU(z)`` and ``d2U(z)`` vectorised over
``z`` (any array shape in, the same shape out), and ``z_min``: the depth below
which the profile is uniform (``U' = U'' = 0``).  Analytic profiles have
``z_min = -inf``.

Units are those of the caller: ``z`` in metres and ``U`` in m/s for field data,
or nondimensional (length g/ωp², time 1/ωp) for the paper's cases.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import interpolate

__all__ = [
    "Profile",
    "LinearProfile",
    "ExponentialProfile",
    "SampledProfile",
    "ShiftedProfile",
    "linear",
    "exponential",
    "sampled",
    "uniform",
    "to_surface_frame",
    "require_surface_frame",
    "weak_shear_delta",
    "weak_shear_delta_omega",
    "weighted_shear",
    "breakpoints",
    "profile_chain",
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

    @property
    def is_linear(self) -> bool:
        return self.base.is_linear


@dataclass(frozen=True, eq=False)
class SampledProfile(Profile):
    """A measured profile represented by a smooth fit of its samples.

    Build it with :func:`sampled`.  Between the deepest sample ``z_b`` and the
    surface ``U`` is the fit.  Below ``z_b`` the shear decays exponentially over
    the length ``ℓ = taper`` so that ``U``, ``U'`` and ``U''`` stay continuous
    and the current becomes uniform at depth; with ``s = z_b − z ≥ 0`` and
    ``c = U''(z_b) − U'(z_b)/ℓ``::

        U'(z)  = (U'(z_b) − c s) e^{−s/ℓ}
        U''(z) = (c + (U'(z_b) − c s)/ℓ) e^{−s/ℓ}
        U(z)   = U(z_b) − U'(z_b) ℓ (1 − e^{−s/ℓ}) + c (ℓ² − ℓ (s + ℓ) e^{−s/ℓ})

    ``z_min`` is the level ``z_b − 40 ℓ`` below which the profile is uniform
    to round-off.
    """

    z: NDArray[np.float64]
    u: NDArray[np.float64]
    method: str
    degree: int
    smoothing: float
    _fit: object = field(repr=False, compare=False)
    taper: float = 1.0

    @property
    def z_bottom(self) -> float:
        """Deepest sample ``z_b``."""
        return float(self.z[0])

    @property
    def z_min(self) -> float:  # type: ignore[override]
        return self.z_bottom - 40.0 * self.taper

    def _fitted(self, z: NDArray, nu: int) -> NDArray[np.float64]:
        if self.method == "polynomial":
            poly = self._fit if nu == 0 else self._fit.deriv(nu)  # type: ignore[attr-defined]
            return np.asarray(poly(z), dtype=float)
        return np.asarray(self._fit(z, nu=nu), dtype=float)  # type: ignore[operator]

    def _eval(self, z: ArrayLike, nu: int) -> NDArray[np.float64]:
        z = np.asarray(z, dtype=float)
        zb = self.z_bottom
        out = self._fitted(np.maximum(z, zb), nu)
        below = z < zb
        if np.any(below):
            ell = self.taper
            zb_arr = np.array(zb)
            u_b = float(self._fitted(zb_arr, 0))
            du_b = float(self._fitted(zb_arr, 1))
            c = float(self._fitted(zb_arr, 2)) - du_b / ell
            sd = zb - z[below]
            decay = np.exp(-sd / ell)
            if nu == 0:
                tail = u_b - du_b * ell * (1.0 - decay) + c * (ell**2 - ell * (sd + ell) * decay)
            elif nu == 1:
                tail = (du_b - c * sd) * decay
            else:
                tail = (c + (du_b - c * sd) / ell) * decay
            out = np.array(out, dtype=float, copy=True)
            out[below] = tail
        return out

    def U(self, z: ArrayLike) -> NDArray[np.float64]:  # noqa: N802
        return self._eval(z, 0)

    def dU(self, z: ArrayLike) -> NDArray[np.float64]:  # noqa: N802
        return self._eval(z, 1)

    def d2U(self, z: ArrayLike) -> NDArray[np.float64]:  # noqa: N802
        return self._eval(z, 2)

    @property
    def is_linear(self) -> bool:
        zz = np.linspace(self.z_min, 0.0, 201)
        scale = max(np.max(np.abs(self.dU(zz))), 1e-300) / max(abs(self.z_min), 1e-300)
        return bool(np.max(np.abs(self.d2U(zz))) <= 1e-12 * scale)


def linear(shear: float) -> LinearProfile:
    """Uniform shear ``U(z) = shear * z``; see :class:`LinearProfile`."""
    return LinearProfile(float(shear))


def exponential(alpha: float, beta: float) -> ExponentialProfile:
    """``U(z) = beta * (exp(alpha * z) - 1)``; see :class:`ExponentialProfile`."""
    return ExponentialProfile(float(alpha), float(beta))


def uniform() -> LinearProfile:
    """No current (``U = 0``)."""
    return LinearProfile(0.0)


def sampled(
    z: ArrayLike,
    u: ArrayLike,
    *,
    method: str = "spline",
    degree: int | None = None,
    smoothing: float = 0.0,
    taper: float | None = None,
    surface_frame: bool = False,
    name: str = "u",
) -> SampledProfile:
    """A profile from samples ``u(z)``, with smooth first and second derivatives.

    Parameters
    ----------
    z : array_like, shape (n,)
        Sample depths, ``z <= 0`` (upward coordinate, still surface at 0),
        strictly monotonic (increasing or decreasing).
    u : array_like, shape (n,)
        Current along the wave direction at ``z`` (m/s or nondimensional).
    method : {"spline", "polynomial"}
        ``"spline"`` (default): a quintic spline, interpolating when
        ``smoothing == 0`` (``scipy.interpolate.make_interp_spline``, C⁴, error
        O(h⁶) on smooth data) or smoothing (``scipy.interpolate.UnivariateSpline``
        with ``s = smoothing``) for noisy data.  ``"polynomial"``: a least-squares
        polynomial of ``degree`` (default 7, as the paper) in ``z``; it needs at
        least ``degree + 2`` samples so that the fit is overdetermined.
    degree : int, optional
        Spline order (default 5) or polynomial degree (default 7).
    smoothing : float
        Smoothing factor ``s`` of the smoothing spline (sum of squared residuals
        allowed, in units of ``u²``); 0 interpolates.
    taper : float, optional
        Length over which the shear decays below the deepest sample (same
        units as ``z``); default: the median sample spacing.
    surface_frame : bool
        If True, subtract the fitted ``U(0)`` so that ``U(0) = 0``.
    name : str
        Name of the velocity variable, used in error messages.

    Returns
    -------
    SampledProfile
        ``U`` is the fit above the deepest sample and tapers to a uniform
        current below it (see :class:`SampledProfile`).  Above the shallowest
        sample (when it is below ``z = 0``) the fit simply continues; to choose
        how a measured profile reaches the surface use
        :mod:`estuarywaves.extrapolation`.

    Raises
    ------
    ValueError
        NaN or infinite samples, ``z > 0``, non-monotonic or repeated ``z``,
        mismatched lengths, or fewer samples than the fit needs.
    """
    z = np.asarray(z, dtype=float)
    u = np.asarray(u, dtype=float)
    if z.ndim != 1 or u.ndim != 1:
        raise ValueError(
            f"sampled profile: z and {name} must be 1-D, got shapes {z.shape}, {u.shape}"
        )
    if z.shape != u.shape:
        raise ValueError(
            f"sampled profile: z has {z.size} samples but {name} has {u.size}; they must match"
        )
    for label, arr in (("z", z), (name, u)):
        bad = ~np.isfinite(arr)
        if bad.any():
            idx = np.flatnonzero(bad)[:5].tolist()
            raise ValueError(
                f"sampled profile: {label} has {bad.sum()} NaN/inf value(s) at index {idx}; "
                "remove invalid bins before fitting"
            )
    if np.any(z > 0):
        raise ValueError(
            f"sampled profile: z must be <= 0 (upward, surface at 0); max z = {z.max():g}"
        )
    dz = np.diff(z)
    if z.size > 1 and not (np.all(dz > 0) or np.all(dz < 0)):
        raise ValueError("sampled profile: z must be strictly monotonic (no repeats, no reversals)")
    order = np.argsort(z)
    z, u = z[order], u[order]
    if method == "polynomial":
        deg = 7 if degree is None else int(degree)
        need = deg + 2
        if z.size < need:
            raise ValueError(
                f"sampled profile: a degree-{deg} polynomial needs at least {need} samples, "
                f"got {z.size}; lower `degree` or use method='spline'"
            )
        fit = np.polynomial.Polynomial.fit(z, u, deg)
    elif method == "spline":
        k = 5 if degree is None else int(degree)
        if k not in (3, 5):
            raise ValueError(f"sampled profile: spline degree must be 3 or 5, got {k}")
        need = k + 1
        if z.size < need:
            raise ValueError(
                f"sampled profile: a degree-{k} spline needs at least {need} samples, got {z.size}"
            )
        if smoothing == 0:
            fit = interpolate.make_interp_spline(z, u, k=k)
        else:
            fit = interpolate.UnivariateSpline(z, u, k=k, s=float(smoothing), ext=0)
        deg = k
    else:
        raise ValueError(
            f"sampled profile: method must be 'spline' or 'polynomial', got {method!r}"
        )
    ell = float(np.median(np.diff(z))) if taper is None else float(taper)
    if not (np.isfinite(ell) and ell > 0):
        raise ValueError(f"sampled profile: taper must be > 0, got {taper!r}")
    prof = SampledProfile(z, u, method, deg, float(smoothing), fit, ell)
    if surface_frame:
        return to_surface_frame(prof)  # type: ignore[return-value]
    return prof


def to_surface_frame(profile: Profile) -> Profile:
    """Shift ``profile`` by a constant so that ``U(0) = 0`` (removes the Doppler shift)."""
    u0 = profile.surface_value
    if u0 == 0.0:
        return profile
    return ShiftedProfile(profile, -u0)


def require_surface_frame(profile: Profile, *, rtol: float = 1e-10) -> None:
    """Raise ``ValueError`` unless ``U(0) = 0`` (relative to the profile's velocity scale)."""
    u0 = profile.surface_value
    zz = np.linspace(max(profile.z_min, -50.0), 0.0, 101)
    scale = max(float(np.max(np.abs(profile.U(zz)))), 1e-300)
    if abs(u0) > rtol * scale and abs(u0) > 1e-300:
        raise ValueError(
            f"profile is not in the surface frame: U(0) = {u0:g}, expected 0; "
            "use estuarywaves.profiles.to_surface_frame(profile)"
        )


def profile_chain(profile: Profile) -> list[Profile]:
    """The profile and the profiles it wraps (their ``base``), outermost first."""
    out = [profile]
    while isinstance(getattr(out[-1], "base", None), Profile):
        out.append(out[-1].base)
    return out


def breakpoints(profile: Profile) -> NDArray[np.float64]:
    """Levels where a profile may change character: samples and joins, ascending.

    The sample depths of every sampled profile in the chain (spline knots), the
    deepest sample, and the bottom and top of a zero-shear taper layer
    (``z_top``, ``z_top + taper``).  Empty for analytic profiles.
    """
    pts: list[float] = []
    for p in profile_chain(profile):
        zs = getattr(p, "z", None)
        if isinstance(zs, np.ndarray):
            pts.extend(np.asarray(zs, dtype=float).tolist())
        if hasattr(p, "z_top") and hasattr(p, "taper"):
            pts.extend([float(p.z_top), float(p.z_top + p.taper)])
    return np.unique(np.asarray(pts, dtype=float))


def weighted_shear(
    k: ArrayLike, profile: Profile, lower: float = -np.inf, upper: float = 0.0
) -> NDArray[np.float64]:
    """``∫_lower^upper U'(z) e^{2kz} dz`` for each ``k`` (the wave-weighted shear).

    In ``s = −2kz`` the weight is ``e^{−s}``; the integral is taken on
    Gauss-Legendre panels (16 nodes) with edges at ``s = 0.25·2^j``,
    ``j = −20 … 8`` (resolving shear confined to a layer much thinner than the
    wavelength) and at the profile's :func:`breakpoints` (spline knots and
    joins, where ``U''`` may be rough), truncated at ``s = 80`` and at the
    profile's uniform level ``z_min``.  About 1e-14 relative for smooth ``U'``.

    Parameters
    ----------
    k : array_like
        Wavenumbers (> 0).
    profile : Profile
    lower, upper : float
        Integration limits in ``z`` (``lower`` is raised to
        ``max(z_min, −40/k)``).

    Returns
    -------
    ndarray
        Same shape as ``k`` (units of ``U``).
    """
    k = np.asarray(k, dtype=float)
    if np.any(~(k > 0)):
        raise ValueError("weighted_shear: k must be > 0")
    nodes, weights = np.polynomial.legendre.leggauss(16)
    base_edges = np.concatenate([[0.0], 0.25 * 2.0 ** np.arange(-20, 9), [80.0]])
    breaks = breakpoints(profile)
    z_lo = max(float(lower), float(profile.z_min)) if np.isfinite(profile.z_min) else lower
    out = np.empty(k.size)
    for i, kk in enumerate(k.ravel()):
        s_top = -2.0 * kk * min(float(upper), 0.0)
        s_bot = 80.0 if not np.isfinite(z_lo) else min(80.0, -2.0 * kk * z_lo)
        if not s_bot > s_top:
            out[i] = 0.0
            continue
        cuts = np.concatenate([base_edges, -2.0 * kk * breaks, [s_top, s_bot]])
        edges = np.unique(cuts[(cuts >= s_top) & (cuts <= s_bot)])
        a, b = edges[:-1, None], edges[1:, None]
        sq = 0.5 * (a + b) + 0.5 * (b - a) * nodes[None, :]
        vals = profile.dU(-sq / (2.0 * kk)) * np.exp(-sq)
        out[i] = float(np.sum(0.5 * (b - a) * weights[None, :] * vals)) / (2.0 * kk)
    return out.reshape(k.shape)


def weak_shear_delta(k: ArrayLike, profile: Profile, g: float = 9.81) -> NDArray[np.float64]:
    """Weak-shear parameter ``δ(k)``.

    Dimensional form (``U`` in m/s, ``k`` in 1/m)::

        δ(k) = sqrt(k / g) ∫_{-∞}^{0} U'(z) exp(2 k z) dz

    which for ``g = 1`` is the paper's ``δ(k) = sqrt(k) ∫ U'(z) e^{2kz} dz``.
    To first order in ``δ``, the phase velocity relative to the surface is
    ``c ≈ c₀ (1 − δ)`` with ``c₀ = sqrt(g/k)``.  The integral is
    :func:`weighted_shear`.

    Parameters
    ----------
    k : array_like
        Wavenumbers (> 0).
    profile : Profile
        Current profile (surface frame).
    g : float
        Gravitational acceleration.

    Returns
    -------
    ndarray
        ``δ`` (nondimensional), same shape as ``k``.
    """
    k = np.asarray(k, dtype=float)
    if np.any(~(k > 0)):
        raise ValueError("weak_shear_delta: k must be > 0")
    return np.sqrt(k / g) * weighted_shear(k, profile)


def weak_shear_delta_omega(
    omega: ArrayLike, profile: Profile, g: float = 9.81
) -> NDArray[np.float64]:
    """Frequency form ``δ_ω(ω) = 2 δ(ω²/g)``.

    To first order, ``k(ω) ≈ k₀ (1 + δ_ω)`` with ``k₀ = ω²/g`` (paper appendix D):
    opposing shear (``U' > 0``) gives ``δ_ω > 0`` and a shorter wave.
    """
    omega = np.asarray(omega, dtype=float)
    if np.any(~(omega > 0)):
        raise ValueError("weak_shear_delta_omega: omega must be > 0")
    return 2.0 * weak_shear_delta(omega**2 / g, profile, g)
