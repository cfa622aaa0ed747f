r"""Exact second-order elevation and crest tails of a sea state with any kernels.

The elevation ``ζ`` and its time derivative ``ζ_t`` at a point are quadratic
forms in ``2N`` standard normals (:mod:`estuarywaves.theory.quadratic_sea`),
whatever the kernels: shear, finite depth, spreading, a sensor's filter.
With ``X = ζ/σ``, ``Y = ζ_t/σ`` and their cumulant generating function
``K(s, t)``:

**Elevation.**  ``P(ζ > xσ)`` is the inversion of the characteristic function
along the vertical line through the saddlepoint ``ŝ`` (``K'(ŝ) = x``),

.. math:: P(X > x) = \frac{1}{2πi}\int_{c-i∞}^{c+i∞} \frac{e^{K(s) - sx}}{s}\, ds
          \quad (c > 0;\ 1 + \text{the same for } c < 0),

computed by the trapezoidal rule after ``y = a sinh u`` (``s = c + iy``),
which converges exponentially for an integrand analytic in a strip: it is
exact to round-off, not an asymptotic approximation.

**Up-crossing rate** (Rice 1944): ``ν⁺(xσ) = E[ζ_t⁺ δ(ζ − xσ)] =
E[Y⁺ δ(X − x)]``, and exactly

.. math:: ν^+ = \frac{1}{2πi}\int e^{K(s, 0) - sx}\, G(s)\, ds, \qquad
          G(s) = \tilde E_s[Y^+],

the mean positive part of ``Y`` under the exponential tilt ``e^{sX − K(s)}``
(under a real tilt the ``y_k`` stay independent normals with variances
``τ_k = 1/(1 − 2sλ_k)`` and means ``s b_k τ_k``, and ``Y`` stays a quadratic
form).  The saddlepoint step (after Butler, Machado & Rychlik 2009, who apply
the saddlepoint method to the Rice formula of a quadratic sea) is

.. math:: G(s) ≈ F(κ_1(s), κ_2(s)) \, \frac{G(ŝ)}{F(κ_1(ŝ), κ_2(ŝ))},
          \qquad F(μ, V) = μΦ(μ/\sqrt V) + \sqrt V φ(μ/\sqrt V),

``κ_1 = ∂_tK(s, 0)`` and ``κ_2 = ∂²_tK(s, 0)`` the tilted mean and variance of
``Y`` in closed form (``F`` is ``E[Y⁺]`` of a normal ``Y``), and ``G(ŝ)``
itself exact at the real saddlepoint (``E[Y⁺] = (1/2πi)∫ e^{K_Y(t)} t^{−2} dt``
by the same quadrature).  Only the non-Gaussian shape factor of the tilted
``Y`` is taken constant along the contour: the rate is exact for Gaussian
``Y`` (zero kernels), and the shape factor varies slowly with ``s``.  The
reference for its error is the unbiased line-sampling estimator of
:mod:`estuarywaves.theory.unbiased_tails`; see ``docs/rogue_probability.md``.

**Crests.** ``P(ζ_c > h) = ν⁺(h)/ν⁺(0)``: the share of zero up-crossing waves
whose crest exceeds ``h``, exact for waves with one crest above ``h``; stated
valid for ``h ≥ 0.5 Hs`` (below, waves with several local maxima above ``h``
are counted once per crossing).

**Largest crest.**  With up-crossings of high levels as a Poisson process
(Rice–Poisson), the largest crest of a record of duration ``T`` has
``P(max ≤ h) = exp(−T ν⁺(h))``, and among ``n`` waves ``T = n/ν⁺(0)``.

``Hs = 4σ``, ``σ² = Σ E_i`` the linear variance of the components (of the
record the sensor writes, for a sensor's sea state).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import integrate, special
from scipy.interpolate import PchipInterpolator

from estuarywaves.theory import compiled_tails
from estuarywaves.theory.quadratic_sea import SeaQuadraticForm, sea_quadratic_form

__all__ = [
    "CREST_VALID_FROM",
    "RATE_ERROR_BOUND",
    "NONLINEARITY_LIMIT",
    "SecondOrderTails",
    "second_order_tails",
    "form_tails",
    "elevation_exceedance",
    "upcrossing_rate",
    "expected_largest_crest_exact",
    "largest_crests",
]

#: Lowest crest level (in Hs) for which ``ν⁺(h)/ν⁺(0)`` is the crest exceedance.
CREST_VALID_FROM = 0.5

#: Stated bound on the relative error of the saddlepoint up-crossing rate, and so
#: of the crest exceedance, for seas whose quadratic part has
#: ``max |λ_k| ≤ NONLINEARITY_LIMIT`` (in units of σ); the elevation exceedance
#: is exact to round-off whatever the sea.
RATE_ERROR_BOUND = 5e-3

#: Highest level, in Hs, to which the expected largest crest follows the up-crossing rate.
LARGEST_CREST_LIMIT = 4.0

#: Levels whose rates the expected largest crest computes together, ahead of its walk.
_PREFETCH = 8

#: Largest ``max |λ_k|`` (``SecondOrderTails.nonlinearity``) for which
#: :data:`RATE_ERROR_BOUND` is stated: beyond it (steep seas on strong opposing
#: shear, ``k_p Hs/2 ≳ 0.3``) the error grows (docs/rogue_probability.md, §6).
NONLINEARITY_LIMIT = 0.17

_STEP = 0.125  # trapezoidal step in u, y = a sinh(u): relative error below 1e-12
_COARSE_STEP = 0.2  # below 1e-8 (largest for a single component)


def _step(rtol: float) -> float:
    """Trapezoidal step in ``u`` for a relative accuracy ``rtol`` of every inversion."""
    return _STEP if rtol < 1e-8 else _COARSE_STEP
_CHUNK = 24
_TAIL_FROM = 16  # a block ends the sum once its last third adds less than _TOL of it
_MAX_NODES = 4000
_TOL = 1e-16


@dataclass(frozen=True)
class _Diagonal:
    """``c₀ + Σ_k (b_k y_k + λ_k y_k²) + r`` with ``y_k`` and ``r`` independent normals.

    ``r`` has variance ``extra``.  Its cumulant generating function is
    ``K(t) = c₀t + Σ[−½ log(1 − 2tλ) + t²b²/(2(1 − 2tλ))] + extra·t²/2``
    (:mod:`estuarywaves.theory.compiled_tails`).
    """

    lam: NDArray[np.float64]
    b: NDArray[np.float64]
    const: float = 0.0
    extra: float = 0.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "lam", np.ascontiguousarray(self.lam, dtype=float))
        object.__setattr__(self, "b2", np.ascontiguousarray(self.b, dtype=float) ** 2)

    def domain(self) -> tuple[float, float]:
        lam = self.lam
        hi = 0.5 / lam.max() if lam.size and lam.max() > 0 else np.inf
        lo = 0.5 / lam.min() if lam.size and lam.min() < 0 else -np.inf
        return float(lo), float(hi)

    def cgf(self, s: NDArray) -> NDArray:
        """``K`` at complex ``s`` on one vertical line (all of the same real part)."""
        s = np.asarray(s, dtype=complex)
        re, im = compiled_tails.cgf_on_line(float(s.real[0]), np.ascontiguousarray(s.imag),
                                            self.lam, self.b2, float(self.const),
                                            float(self.extra))
        return re + 1j * im

    def derivatives(self, s: float) -> tuple[float, float, float]:
        return compiled_tails.cgf_derivatives(float(s), self.lam, self.b2, float(self.const),
                                              float(self.extra))


def _solve(diag: _Diagonal, target: float, *, pole_order: int = 0, start: float = 0.0) -> float:
    """Real root ``s`` of ``K'(s) − pole_order/s = target`` inside the domain.

    ``pole_order = 0``: the saddlepoint of ``K(s) − s·target``; ``2``: that of
    ``K(t) − 2 log t`` on ``t > 0`` (``target = 0``); safeguarded Newton
    (:func:`~estuarywaves.theory.compiled_tails.solve_saddlepoint`).
    """
    lo, hi = diag.domain()
    if pole_order:
        lo = 0.0
    return float(compiled_tails.solve_saddlepoint(diag.lam, diag.b2, float(diag.const),
                                                  float(diag.extra), float(target),
                                                  int(pole_order), float(start), lo, hi))


def _line_integral(values, c: float, width: float, distance: float, step: float | None = None,
                   ) -> float:
    """``(1/π) ∫_0^∞ Re f(c + iy) dy`` by the trapezoidal rule in ``u``, ``y = a sinh u``.

    ``values(s)`` gives ``f`` at complex nodes; ``a = min(width, distance)``
    with ``width = 1/sqrt(K''(c))`` and ``distance`` that of the nearest
    singularity from ``c``; nodes are added, a block at a time, until the last
    third of a block adds less than 1e-16 of the sum.
    """
    a = min(width, distance)
    h = _STEP if step is None else step
    total, start = 0.0, 0
    while start < _MAX_NODES:
        u = h * np.arange(start, start + _CHUNK)
        f = values(c + 1j * a * np.sinh(u)).real * a * np.cosh(u)
        f = np.where(np.isfinite(f), f, 0.0)
        if start == 0:
            f[0] *= 0.5
        total += float(f.sum())
        if np.max(np.abs(f[_TAIL_FROM:])) <= _TOL * abs(total):
            break
        start += _CHUNK
    return total * h / np.pi


def _exceedance(diag: _Diagonal, x: float, start: float = 0.0, s_hat: float | None = None,
                step: float | None = None) -> tuple[float, float]:
    """``P(X > x)`` by inversion through the saddlepoint, and that saddlepoint.

    The inversion is exact on any vertical line inside the domain; the
    saddlepoint only makes the integrand narrow and smooth there.
    """
    if s_hat is None:
        s_hat = _solve(diag, x, start=start)
    _, _, k2 = diag.derivatives(s_hat)
    width = 1.0 / np.sqrt(k2)
    lo, hi = diag.domain()
    c = s_hat
    if abs(c) < 0.5 * width:  # keep the contour off the pole at 0
        c = min(0.5 * width, 0.5 * (s_hat + hi)) if c >= 0 else max(-0.5 * width,
                                                                    0.5 * (s_hat + lo))
    k0c, _, k2c = diag.derivatives(c)
    scale = k0c - c * x
    distance = min(hi - c, c - lo, abs(c))

    def values(s):
        return np.exp(diag.cgf(s) - s * x - scale) / s

    val = _line_integral(values, c, 1.0 / np.sqrt(k2c), distance, step) * np.exp(scale)
    return (val if c > 0 else 1.0 + val), s_hat


def _normal_positive_mean(mu, var):
    """``E[Y⁺] = μΦ(μ/√V) + √V φ(μ/√V)`` of a normal ``Y``, continued to complex ``μ``, ``V``."""
    sd = np.sqrt(var)
    z = mu / sd
    return mu * special.ndtr(z) + sd * np.exp(-0.5 * z * z) / np.sqrt(2.0 * np.pi)


def _tilted_rate_moments(form: SeaQuadraticForm, s: NDArray) -> tuple[NDArray, NDArray]:
    """Tilted mean ``κ₁(s) = ∂_tK(s, 0)`` and variance ``κ₂(s) = ∂²_tK(s, 0)`` of ``Y``.

    With ``D = 1/(1 − 2sλ)``, ``m = s b D``, ``R'`` and ``g`` of the form:
    ``κ₁ = Σ R'_kk D_k + gᵀm + mᵀR'm`` and
    ``κ₂ = 2 Σ_jk R'_jk² D_j D_k + Σ_k (g + 2R'm)_k² D_k``.
    """
    r, rr = form.rate_quadratic, form.rate_quadratic_squared
    d = 1.0 / (1.0 - 2.0 * s[:, None] * form.eigenvalues)
    m = s[:, None] * form.linear * d
    if np.iscomplexobj(d):  # real matrices times complex vectors, in two real products
        rm = m.real @ r + 1j * (m.imag @ r)
        drr = d.real @ rr + 1j * (d.imag @ rr)
    else:
        rm, drr = m @ r, d @ rr
    k1 = d @ np.diag(r) + m @ form.rate_linear + np.sum(rm * m, 1)
    gg = form.rate_linear + 2.0 * rm
    k2 = 2.0 * np.sum(drr * d, 1) + np.sum(gg * gg * d, 1)
    return k1, k2


def _upcrossings(form: SeaQuadraticForm, xs: NDArray, s_hats: NDArray, step: float | None = None,
                 ) -> NDArray[np.float64]:
    """:func:`_upcrossing` of several levels at once: the nodes of every level's contour
    in one evaluation of the tilted moments, a block of nodes at a time, until the last
    third of every level's block adds less than 1e-16 of its sum."""
    marginal = _Diagonal(form.eigenvalues, form.linear)
    lo, hi = marginal.domain()
    h = _STEP if step is None else step
    n = xs.size
    k0 = np.empty(n)
    k2 = np.empty(n)
    for i in range(n):
        k0[i], _, k2[i] = marginal.derivatives(s_hats[i])
    factor = compiled_tails.tilted_positive_means(
        np.ascontiguousarray(s_hats, dtype=float), marginal.lam,
        np.ascontiguousarray(form.linear, dtype=float),
        np.ascontiguousarray(form.rate_linear, dtype=float),
        np.ascontiguousarray(form.rate_quadratic, dtype=float), bool(form.in_phase), h, _TOL,
        _CHUNK, _MAX_NODES)
    k1h, k2h = _tilted_rate_moments(form, s_hats)
    factor /= _normal_positive_mean(k1h, k2h).real
    scale = k0 - s_hats * xs
    a = np.minimum(1.0 / np.sqrt(k2), np.minimum(hi - s_hats, s_hats - lo))
    total = np.zeros(n)
    active = np.arange(n)
    start = 0
    while active.size and start < _MAX_NODES:
        u = h * np.arange(start, start + _CHUNK)
        y = a[active, None] * np.sinh(u)
        nodes = s_hats[active, None] + 1j * y
        re, im = compiled_tails.cgf_on_lines(np.ascontiguousarray(s_hats[active]), y,
                                             marginal.lam, marginal.b2, 0.0, 0.0)
        kk = re + 1j * im
        m1, m2 = _tilted_rate_moments(form, nodes.ravel())
        f = (np.exp(kk - nodes * xs[active, None] - scale[active, None])
             * _normal_positive_mean(m1, m2).reshape(nodes.shape)).real
        f = np.where(np.isfinite(f), f * a[active, None] * np.cosh(u), 0.0)
        if start == 0:
            f[:, 0] *= 0.5
        total[active] += f.sum(1)
        tail = np.max(np.abs(f[:, _TAIL_FROM:]), axis=1)
        active = active[tail > _TOL * np.abs(total[active])]
        start += _CHUNK
    return total * h / np.pi * np.exp(scale) * factor


def elevation_exceedance(form: SeaQuadraticForm, h: ArrayLike, *, rtol: float = 1e-10,
                         ) -> NDArray[np.float64]:
    """``P(ζ > h)`` of a :class:`SeaQuadraticForm`, exact (module docstring); ``h`` in m.

    ``rtol``: relative accuracy of the quadrature (below 1e-8: to about 1e-12).
    """
    h = np.atleast_1d(np.asarray(h, dtype=float))
    marginal = _Diagonal(form.eigenvalues, form.linear)
    out, s = np.empty(h.size), 0.0
    for i in np.argsort(h):
        out[i], s = _exceedance(marginal, h[i] / form.sigma, start=s, step=_step(rtol))
    return out


def upcrossing_rate(form: SeaQuadraticForm, h: ArrayLike, *, rtol: float = 1e-10,
                    ) -> NDArray[np.float64]:
    """Rice up-crossing rate ``ν⁺(h)`` of level ``h`` (m), 1/s (module docstring).

    ``rtol``: relative accuracy of the quadratures (the saddlepoint step has the
    error of :data:`RATE_ERROR_BOUND`, whatever ``rtol``).
    """
    h = np.atleast_1d(np.asarray(h, dtype=float))
    marginal = _Diagonal(form.eigenvalues, form.linear)
    xs = h / form.sigma
    s_hats, s = np.empty(h.size), 0.0
    for i in np.argsort(h):
        s_hats[i] = s = _solve(marginal, xs[i], start=s)
    return _upcrossings(form, xs, s_hats, _step(rtol))


@dataclass(frozen=True)
class SecondOrderTails:
    """Exact second-order tails of a sea state (:func:`second_order_tails`).

    Attributes
    ----------
    levels : ndarray, shape (L,)
        Levels ``x``, in units of ``hs``.
    hs : float
        ``Hs = 4 sqrt(m₀)`` of the linear components, m.
    elevation : ndarray, shape (L,)
        ``P(ζ > x·Hs)``.
    upcrossing_rate : ndarray, shape (L,)
        ``ν⁺(x·Hs)``, 1/s.
    zero_upcrossing_rate : float
        ``ν⁺(0)``, 1/s.
    crest : ndarray, shape (L,)
        ``P(ζ_c > x·Hs) = ν⁺(x·Hs)/ν⁺(0)``; NaN below :data:`CREST_VALID_FROM`.
    cutoff : float
        Highest angular frequency of the components (the top bin edge where
        known), rad/s: the bound-wave variance and so every statistic beyond
        leading order depend on it.
    n_components : int
        Number of components ``N``.
    nonlinearity : float
        ``max |λ_k|``, the largest coefficient of the quadratic part of ``ζ/σ``
        in its eigenbasis: the saddlepoint's error is within
        :data:`RATE_ERROR_BOUND` up to :data:`NONLINEARITY_LIMIT`.
    """

    levels: NDArray[np.float64]
    hs: float
    elevation: NDArray[np.float64]
    upcrossing_rate: NDArray[np.float64]
    zero_upcrossing_rate: float
    crest: NDArray[np.float64]
    cutoff: float
    n_components: int
    nonlinearity: float = np.nan

    def at(self, level: float) -> float:
        """``crest`` at one of the ``levels`` (KeyError-free: ValueError if absent)."""
        hit = np.flatnonzero(np.isclose(self.levels, level, rtol=0, atol=1e-12))
        if not hit.size:
            raise ValueError(f"level {level} is not among the tails' levels {self.levels}")
        return float(self.crest[hit[0]])


def _hs_of(sea: object, form: SeaQuadraticForm, hs: float | None) -> float:
    if hs is None:
        return 4.0 * form.sigma
    hs = float(hs)
    if not (np.isfinite(hs) and hs > 0):
        raise ValueError(f"second_order_tails: hs must be a positive number of metres, got {hs!r}")
    return hs


def form_tails(form: SeaQuadraticForm, levels: ArrayLike, hs: float, *, cutoff: float = np.nan,
               elevation: bool = True, rtol: float = 1e-10) -> SecondOrderTails:
    """:func:`second_order_tails` of a prepared :class:`SeaQuadraticForm` (``hs`` in m).

    ``elevation=False`` leaves the elevation exceedance out (NaN); ``rtol`` is the
    relative accuracy of the quadratures (below 1e-8: to about 1e-12; else 1e-8).
    """
    x = np.atleast_1d(np.asarray(levels, dtype=float))
    if x.ndim != 1 or not np.all(np.isfinite(x)):
        raise ValueError(
            f"second_order_tails: levels must be finite numbers (in Hs), got {levels!r}")
    marginal = _Diagonal(form.eigenvalues, form.linear)
    scaled = np.concatenate([[0.0], x]) * hs / form.sigma
    step = _step(rtol)
    exceed, s_hats, s = np.full(scaled.size, np.nan), np.empty(scaled.size), 0.0
    for i in np.argsort(scaled, kind="stable"):
        s_hats[i] = s = _solve(marginal, scaled[i], start=s)
        if elevation and i > 0:
            exceed[i] = _exceedance(marginal, scaled[i], s_hat=s, step=step)[0]
    rates = _upcrossings(form, scaled, s_hats, step)
    zero, up, exceed = float(rates[0]), rates[1:], exceed[1:]
    crest = np.where(x >= CREST_VALID_FROM - 1e-12, up / zero, np.nan)
    return SecondOrderTails(levels=x, hs=float(hs), elevation=exceed, upcrossing_rate=up,
                            zero_upcrossing_rate=zero, crest=crest, cutoff=float(cutoff),
                            n_components=form.size // 2,
                            nonlinearity=float(np.max(np.abs(form.eigenvalues))))


def second_order_tails(sea: object, levels: ArrayLike, *, hs: float | None = None,
                       ) -> SecondOrderTails:
    """Exact second-order tails of a sea state with any kernels (module docstring).

    Parameters
    ----------
    sea : SeaState
        Any :class:`~estuarywaves.seas.random_sea.SeaState`: long- or
        short-crested, any depth, any kernels, a sensor's
        (:func:`~estuarywaves.seas.sensors.sensor_sea`, with its quadrature
        kernels where its filter has them).
    levels : array_like, shape (L,)
        Levels in units of ``hs``.
    hs : float, optional
        Significant wave height the levels are in, m; default ``4 sqrt(m₀)`` of
        the linear components (the convention of the Monte Carlo statistics
        and of measured records: near 1.25 Hs the crest exceedance moves by
        about 18 % per 1 % of Hs).

    Returns
    -------
    SecondOrderTails

    Examples
    --------
    >>> import numpy as np
    >>> import estuarywaves as ew
    >>> from estuarywaves.theory import second_order_tails
    >>> w = np.linspace(0.3, 4.0, 600)
    >>> sea = ew.sea_state(w, ew.jonswap(w, 0.2, 1.0), ew.uniform(), n_components=32, g=1.0)
    >>> tails = second_order_tails(sea, [1.0, 1.25])
    >>> bool(tails.crest[1] > np.exp(-8 * 1.25**2))   # higher than Rayleigh
    True
    """
    form = sea_quadratic_form(sea)
    edges = getattr(sea, "edges", None)
    cutoff = float(edges[-1]) if edges is not None else float(np.max(sea.omega))
    return form_tails(form, levels, _hs_of(sea, form, hs), cutoff=cutoff)


def expected_largest_crest_exact(
    form: SeaQuadraticForm, *, duration: float | None = None, n_waves: float | None = None,
    hs: float | None = None, step: float = 0.1, known: SecondOrderTails | None = None,
) -> float:
    """Expected largest crest of a record, in units of ``hs``, from the exact up-crossing rate.

    ``E[max] = ∫_0^∞ [1 − exp(−T ν⁺(x·Hs))] dx`` (Rice–Poisson, module
    docstring) with ``T = duration`` (s) or ``T = n_waves/ν⁺(0)``.  ``ν⁺`` is
    taken from ``known`` (tails of the same form and ``hs``) where given and
    computed in steps of ``step`` beyond them, down to where
    ``exp(−T ν⁺) < 1e-9`` and up to where ``T ν⁺ < 1e-7`` (what lies beyond adds less than
    about 1e-8 Hs), and interpolated
    monotonically in ``log ν⁺``; below the lowest level the integrand is 1.

    Parameters
    ----------
    form : SeaQuadraticForm
    duration : float, optional
        Record length ``T``, s.
    n_waves : float, optional
        Number of zero up-crossing waves (instead of ``duration``).
    hs : float, optional
        Unit of the result, m (default ``4σ``).
    step : float
        Level step, in Hs, of the rates computed here.
    known : SecondOrderTails, optional
        Rates already computed (their ``hs`` must be ``hs``).

    Returns
    -------
    float
        ``E[max ζ_c]/Hs``; NaN when ``T ν⁺`` still exceeds 1e-7 at
        :data:`LARGEST_CREST_LIMIT` (a crest tail far outside second-order theory).
    """
    if (duration is None) == (n_waves is None):
        raise ValueError("expected_largest_crest_exact: give one of duration or n_waves")
    rates = _RateTable(form, 4.0 * form.sigma if hs is None else float(hs), known)
    t = float(duration) if duration is not None else float(n_waves) / rates.zero
    return rates.largest(t, step)


class _RateTable:
    """``ν⁺(x·Hs)`` by level ``x``, computed once each (for :func:`largest_crests`)."""

    def __init__(self, form: SeaQuadraticForm, hs: float, known: SecondOrderTails | None,
                 rtol: float = 1e-10):
        self.form, self.hs, self.rates, self.rtol = form, hs, {}, rtol
        if known is not None:
            if not np.isclose(known.hs, hs, rtol=1e-12):
                raise ValueError("expected_largest_crest_exact: known tails are in another Hs")
            self.rates.update(zip(np.round(known.levels, 12), known.upcrossing_rate, strict=True))
            self.rates[0.0] = known.zero_upcrossing_rate
        self.zero = self.rate(0.0)

    def rate(self, x: float) -> float:
        key = round(float(x), 12)
        if key not in self.rates:
            self.rates[key] = float(upcrossing_rate(self.form, [key * self.hs],
                                                    rtol=self.rtol)[0])
        return self.rates[key]

    def prefetch(self, start: float, step: float, ratio: float, bounds: tuple[float, float],
                 ) -> None:
        """Compute, in one solve, the rates of the levels of a walk from ``start`` by
        ``step`` (rounded as the walk rounds them, within ``bounds``) up to where a
        Gaussian tail through ``ν⁺(start)`` reaches ``ν⁺/ν⁺(0) = ratio``, and one more."""
        now = self.rates[round(float(start), 12)] / self.zero
        if not (0.0 < now < 1.0 and start > 0):
            return
        width = start / np.sqrt(-np.log(now))
        goal = width * np.sqrt(max(-np.log(ratio), 0.0))
        keys, x = [], start
        while len(keys) < _PREFETCH:
            x = round(x + step, 12)
            if not bounds[0] - 1e-12 <= x <= bounds[1] + 1e-12:
                break
            if x not in self.rates:
                keys.append(x)
            if (x - goal) * np.sign(step) > 0:
                break
        if len(keys) > 1:
            values = upcrossing_rate(self.form, np.array(keys) * self.hs, rtol=self.rtol)
            self.rates.update(zip(keys, (float(v) for v in values), strict=True))

    def largest(self, t: float, step: float) -> float:
        if not (np.isfinite(t) and t > 0):
            raise ValueError(
                f"expected_largest_crest_exact: duration / n_waves must be > 0, got {t}")
        top = max(self.rates)
        while t * self.rate(top) > 1e-7:
            if top >= LARGEST_CREST_LIMIT:
                return np.nan  # a tail this heavy is far outside second-order theory
            self.prefetch(top, step, 1e-7 / (t * self.zero), (0.0, LARGEST_CREST_LIMIT))
            top = round(top + step, 12)
        positive = sorted(x for x in self.rates if x > 0)
        bottom = positive[0] if positive else step
        while np.exp(-t * self.rate(bottom)) > 1e-9 and bottom > step / 2:
            self.prefetch(bottom, -step, -np.log(1e-9) / (t * self.zero), (step / 2, top))
            bottom = round(bottom - step, 12)
        xs = np.array(sorted(x for x in self.rates if bottom - 1e-12 <= x <= top + 1e-12))
        log_rate = PchipInterpolator(xs, np.log(np.maximum([self.rates[x] for x in xs],
                                                           1e-300)))
        fine = np.linspace(xs[0], xs[-1], 64 * xs.size)
        integrand = 1.0 - np.exp(-t * np.exp(log_rate(fine)))
        return float(xs[0] + integrate.trapezoid(integrand, fine))


def largest_crests(form: SeaQuadraticForm, n_waves, *, hs: float | None = None,
                   known: SecondOrderTails | None = None, step: float = 0.1,
                   rtol: float = 1e-10) -> NDArray[np.float64]:
    """:func:`expected_largest_crest_exact` for several numbers of waves, sharing the rates
    (``rtol``: that of :func:`upcrossing_rate`)."""
    rates = _RateTable(form, 4.0 * form.sigma if hs is None else float(hs), known, rtol)
    return np.array([rates.largest(float(n) / rates.zero, step) for n in np.atleast_1d(n_waves)])
