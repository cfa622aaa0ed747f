"""Independent finite-depth references: dispersion and second-order kernels.

Plain numpy/scipy implementations, derived from potential theory, that the
finite-depth engine (``estuarywaves.physics.dispersion`` / ``estuarywaves.physics.second_order``
with ``depth=h``) is compared against.  Nothing here imports the engine.

Conventions (``/work/shared/DESIGN.md``): waves ``∝ exp(i(kx − ωt))`` along +x,
``z`` up, still surface ``z = 0``, flat bed ``z = −h``, surface frame
``U(0) = 0``.  Second order at ``x = 0``::

    ζ₂ = Σ_i Σ_j a_i a_j [A⁺_ij cos(ψ_i + ψ_j) + A⁻_ij cos(ψ_i − ψ_j)]

a double sum over ordered pairs with real, signed, symmetric kernels and
``A⁻_ii = 0``; ``A⁺_ii`` is the Stokes coefficient and an off-diagonal entry is
half the total coefficient of the pair's bound wave.  ``h = np.inf`` is deep
water throughout.  The derivations are written out in
``docs/finite_depth_theory.md``.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import optimize

__all__ = [
    "wavenumber_no_current",
    "wavenumber_linear_shear",
    "group_velocity_linear_shear",
    "kernels_no_current",
    "kernels_linear_shear",
    "kernels_sharma_dean",
    "stokes_coefficient_no_current",
    "setdown_coefficient",
    "collocation_wavenumber",
    "collocation_kernels",
]

_RTOL = 4.0 * np.finfo(float).eps


def _tanh_kh(k: NDArray[np.float64], h: float) -> NDArray[np.float64]:
    """``tanh(k h)`` with ``h = inf`` meaning deep water (``sign k``; 0 at k = 0)."""
    if np.isinf(h):
        return np.sign(k).astype(float)
    return np.tanh(k * h)


def _solve_increasing(fun: Callable[[float], float], lo: float, hi: float) -> float:
    """Root of an increasing function with ``fun(lo) < 0``: expand ``hi``, then Brent."""
    while fun(hi) <= 0.0:
        lo, hi = hi, 2.0 * hi
    return optimize.brentq(fun, lo, hi, xtol=1e-300, rtol=_RTOL, maxiter=500)


def wavenumber_no_current(omega: ArrayLike, h: float, g: float = 9.81) -> NDArray[np.float64]:
    """Wavenumber ``k`` (rad/m) of ``ω² = g k tanh(k h)`` without current.

    Solved for each ω by Brent's method on ``f(k) = g k tanh(kh) − ω²``, which
    is increasing in ``k > 0``; the bracket starts at
    ``max(ω²/g, ω/sqrt(g h))`` (both are lower bounds because
    ``tanh x ≤ min(1, x)``) and is doubled until the sign changes.  Relative
    accuracy ``4 ε_machine`` (about 1e-15).

    Parameters
    ----------
    omega : array_like
        Angular frequencies ω > 0, rad/s.
    h : float
        Water depth, m (``np.inf``: deep water, ``k = ω²/g``).
    g : float
        Gravity, m/s².

    Returns
    -------
    ndarray
        ``k``, same shape as ``omega``.
    """
    om = np.asarray(omega, dtype=float)
    if np.isinf(h):
        return om**2 / g
    out = np.empty(om.size)
    for i, w in enumerate(om.ravel()):
        lo = max(w**2 / g, w / np.sqrt(g * h))

        def f(k: float, w: float = w) -> float:
            return g * k * np.tanh(k * h) - w**2

        out[i] = lo if f(lo) >= 0.0 else _solve_increasing(f, lo, 2.0 * lo)
    return out.reshape(om.shape)


def wavenumber_linear_shear(
    omega: ArrayLike, shear: float, h: float, g: float = 9.81
) -> NDArray[np.float64]:
    """Wavenumber on the linear profile ``U(z) = S z`` over a flat bed at ``z = −h``.

    Derivation.  With ``U'' = 0`` the Rayleigh equation
    ``(kU − ω)(ŵ'' − k²ŵ) − kU''ŵ = 0`` reduces to ``ŵ'' = k²ŵ``; the bed
    condition ``ŵ(−h) = 0`` gives ``ŵ = sinh k(z + h)`` (the perturbation is
    irrotational).  The surface condition of DESIGN.md,
    ``ω² ŵ'(0) = (g k² − ω k U'(0)) ŵ(0)``, becomes
    ``ω² k cosh kh = (g k² − ω k S) sinh kh``, i.e.::

        ω² + S ω tanh(kh) − g k tanh(kh) = 0 .

    Checks: ``h → ∞`` gives ``ω² + S ω − g k = 0`` (DESIGN.md); ``S = 0``
    gives ``ω² = g k tanh kh``; ``k → 0`` gives the long-wave speed
    ``c² + S h c − g h = 0``.  An independent potential-flow derivation
    (perturbation potential ``Φ = F cosh k(z+h)``, Bernoulli for uniform
    vorticity) gives the same relation.

    Solution.  ``G(k) = tanh(kh)(g k − S ω) − ω²`` is negative for
    ``0 < k ≤ max(0, Sω/g)`` and strictly increasing beyond, so the root is
    unique; it is found by Brent's method to ``4 ε_machine`` relative.  On
    finite depth there is no low-frequency cut-off on following shear
    (``S < 0``); in deep water a root needs ``ω > −S``.

    Parameters
    ----------
    omega : array_like
        ω > 0, rad/s.
    shear : float
        ``S = U'`` (1/s); ``S > 0`` opposing shear, ``S < 0`` following.
    h : float
        Depth, m (``np.inf``: deep water, ``k = (ω² + Sω)/g``).
    g : float
        Gravity, m/s².

    Returns
    -------
    ndarray
        ``k`` (rad/m), same shape as ``omega``.
    """
    om = np.asarray(omega, dtype=float)
    s = float(shear)
    if np.isinf(h):
        if np.any(om <= -s):
            raise ValueError("deep water on following linear shear needs ω > −S")
        return (om**2 + s * om) / g
    out = np.empty(om.size)
    for i, w in enumerate(om.ravel()):
        lo = max(s * w / g, 0.0)

        def f(k: float, w: float = w) -> float:
            return np.tanh(k * h) * (g * k - s * w) - w**2

        hi = max(lo, w**2 / g, w / np.sqrt(g * h)) * 2.0
        out[i] = _solve_increasing(f, lo, hi)
    return out.reshape(om.shape)


def group_velocity_linear_shear(
    omega: ArrayLike, k: ArrayLike, shear: float, h: float, g: float = 9.81
) -> NDArray[np.float64]:
    """Group velocity ``dω/dk`` (m/s, surface frame) on ``U = S z``, depth ``h``.

    Implicit differentiation of ``F = ω² + S ω T − g k T = 0``, ``T = tanh kh``::

        c_g = [g T + (g k − S ω) h sech²(kh)] / (2ω + S T) .

    ``S = 0``: ``c_g = (c/2)(1 + 2kh/sinh 2kh)``; deep water: ``c_g = g/(2ω + S)``.
    """
    om = np.asarray(omega, dtype=float)
    k = np.asarray(k, dtype=float)
    if np.isinf(h):
        return g / (2.0 * om + shear)
    t = np.tanh(k * h)
    e = np.exp(-2.0 * k * h)
    sech2 = 4.0 * e / (1.0 + e) ** 2
    return (g * t + (g * k - shear * om) * h * sech2) / (2.0 * om + shear * t)


def _kernels_closed_form(
    om: NDArray[np.float64], k: NDArray[np.float64], shear: float, h: float, g: float
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    t = _tanh_kh(k, h)
    wa, wb = om[:, None], om[None, :]
    ta, tb = t[:, None], t[None, :]
    sig = wa / ta + wb / tb + shear
    out = []
    for s in (1.0, -1.0):
        kk = k[:, None] + s * k[None, :]
        ww = wa + s * wb
        tk = _tanh_kh(kk, h)
        num = tk * (wa**2 + wb**2 - wa * wb * (1.0 / (ta * tb) - s)) - (ww + shear * tk) * sig
        den = g * kk * tk - ww**2 - shear * ww * tk
        with np.errstate(invalid="ignore", divide="ignore"):
            a = 0.25 * kk * num / den
        if s < 0:
            np.fill_diagonal(a, 0.0)
        out.append(a)
    return out[0], out[1]


def kernels_linear_shear(
    omega: ArrayLike, shear: float, h: float, g: float = 9.81
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Second-order kernels ``(A⁺, A⁻)`` (1/m) on ``U = S z`` over a bed at ``z = −h``.

    Potential route.  The base vorticity is uniform, so the perturbation stays
    irrotational at every order: velocity ``(S z + Φ_x, Φ_z)`` with ``∇²Φ = 0``,
    ``Φ_z(−h) = 0``, stream function ``ψ`` (``ψ_z = Φ_x``, ``ψ_x = −Φ_z``).  The
    momentum equation integrates to the Bernoulli equation for uniform
    vorticity ``Φ_t + ½|V|² − S ψ_T + p/ρ + g z = 0`` (``ψ_T = S z²/2 + ψ``).  At
    ``z = ζ``, with ``p = 0``, and expanded about ``z = 0`` to second order (the
    terms ``± S ζ Φ_x`` cancel)::

        kinematic:  ζ₂_t − Φ₂_z          = Q_k ≡ ζ₁Φ₁_zz − Φ₁_x ζ₁_x − S ζ₁ ζ₁_x
        dynamic:    Φ₂_t − S ψ₂ + g ζ₂   = −Q_d,  Q_d ≡ ζ₁Φ₁_tz + ½(Φ₁_x² + Φ₁_z²)

    Linear component of unit elevation (``T = tanh kh``): ``Φ̂ = −(iω/(kT))
    cosh k(z+h)/cosh kh``, so at ``z = 0``: ``Φ_x = ω/T``, ``Φ_z = −iω``,
    ``Φ_zz = −iωk/T``, ``Φ_tz = −ω²``, ``ζ_x = ik``.  Pair products in the
    kernel convention, ``P⁺[f,g] = ¼(f_a g_b + f_b g_a)``,
    ``P⁻[f,g] = ¼(f_a g_b* + f_b* g_a)``, give with ``s = ±1``::

        Q_k = −(i/4) K (ω_a/T_a + ω_b/T_b + S)
        Q_d = −¼(ω_a² + ω_b²) + ¼ ω_a ω_b (1/(T_a T_b) − s)

    The bound component ``Φ₂ = F cosh K(z+h)/cosh Kh e^{i(Kx − Wt)}``
    (``ψ̂₂(0) = i F T_K``), ``K = k_a + s k_b``, ``W = ω_a + s ω_b``,
    ``T_K = tanh Kh``, solves the 2 × 2 surface system; eliminating ``F``::

        A^s_ab = (K/4) [T_K (ω_a² + ω_b² − ω_a ω_b (1/(T_a T_b) − s))
                        − (W + S T_K)(ω_a/T_a + ω_b/T_b + S)]
                 / [g K T_K − W² − S W T_K]

    The denominator is the linear dispersion relation of the bound component:
    it vanishes only at free-wave resonance.  The expression is invariant
    under ``(K, W) → (−K, −W)``, hence symmetric in ``a, b``.

    Checks (``tests/references/test_finite_depth.py``): ``h → ∞`` reproduces
    the deep-water potential-flow kernels of ``tests/physics/second_order/test_long_crested.py``;
    ``S = 0`` gives :func:`kernels_no_current`; a Chebyshev collocation of the
    rotational ``ŵ``-formulation on the finite depth agrees.

    Parameters
    ----------
    omega : array_like
        Frequencies, rad/s, shape (N,).
    shear : float
        ``S``, 1/s.
    h : float
        Depth, m (``np.inf`` for deep water).
    g : float
        Gravity, m/s².

    Returns
    -------
    A_plus, A_minus : ndarray
        (N, N), 1/m; ``A_minus`` has a zero diagonal.
    """
    om = np.asarray(omega, dtype=float).ravel()
    k = wavenumber_linear_shear(om, shear, h, g)
    return _kernels_closed_form(om, k, float(shear), h, g)


def kernels_no_current(
    omega: ArrayLike, h: float, g: float = 9.81
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Unidirectional finite-depth kernels without current (Sharma & Dean 1981).

    :func:`kernels_linear_shear` at ``S = 0``, i.e. with ``T = tanh kh``,
    ``ω² = g k T``::

        A^s_ab = (K/4) [T_K (ω_a² + ω_b² − ω_a ω_b (1/(T_a T_b) − s))
                        − W (ω_a/T_a + ω_b/T_b)] / [g K T_K − W²]

    ``s = +1``: ``K = k_a + k_b``, ``W = ω_a + ω_b``; ``s = −1``: differences.
    Checked against: the finite-depth Stokes coefficient on the diagonal,
    ``(k/4) cosh kh (2 + cosh 2kh)/sinh³ kh`` (shown analytically in
    ``docs/finite_depth_theory.md``); Longuet-Higgins' deep-water
    ``(k_a + k_b)/4`` and ``−|k_a − k_b|/4`` as ``h → ∞``; the independently
    transcribed published form :func:`kernels_sharma_dean`; the group set-down
    :func:`setdown_coefficient` as ``ω_b → ω_a``.

    Near the diagonal ``A⁻_ab`` tends to the finite, negative set-down
    coefficient (not to 0 as in deep water); the convention's ``A⁻_aa = 0``
    is a jump that removes the constant mean level of each single component.
    """
    om = np.asarray(omega, dtype=float).ravel()
    k = wavenumber_no_current(om, h, g)
    return _kernels_closed_form(om, k, 0.0, h, g)


def kernels_sharma_dean(
    omega: ArrayLike, h: float, g: float = 9.81
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Published form of the Sharma & Dean (1981) kernels, as written by Forristall (2000).

    ``η₂ = ¼ Σ_m Σ_n a_m a_n [K⁻_mn cos(ψ_m − ψ_n) + K⁺_mn cos(ψ_m + ψ_n)]`` with,
    for collinear waves, ``R = k tanh kh = ω²/g``::

        K± = [D± − (k_m k_n ∓ R_m R_n)] / sqrt(R_m R_n) + (R_m + R_n)
        D⁺ = {(√R_m + √R_n)[√R_m (k_n² − R_n²) + √R_n (k_m² − R_m²)]
              + 2(√R_m + √R_n)² (k_m k_n − R_m R_n)}
             / [(√R_m + √R_n)² − k⁺ tanh k⁺h]
        D⁻ = {(√R_m − √R_n)[√R_n (k_m² − R_m²) − √R_m (k_n² − R_n²)]
              + 2(√R_m − √R_n)² (k_m k_n + R_m R_n)}
             / [(√R_m − √R_n)² − k⁻ tanh k⁻h]

    ``k± = |k_m ± k_n|``.  In this package's convention ``A± = K±/4``; ``D⁻``
    is 0/0 on the diagonal, where ``A⁻`` is set to 0.  This is a transcription
    independent of :func:`kernels_no_current`; it reduces to Longuet-Higgins
    in deep water (``R = k``: ``D⁺ = 0``, ``K⁺ = k_m + k_n``,
    ``K⁻ = −|k_m − k_n|``), and the two agree to round-off on finite depth.
    """
    om = np.asarray(omega, dtype=float).ravel()
    k = wavenumber_no_current(om, h, g)
    r = om**2 / g
    rm, rn = r[:, None], r[None, :]
    km, kn = k[:, None], k[None, :]
    qm, qn = np.sqrt(rm), np.sqrt(rn)
    kp = km + kn
    kd = np.abs(km - kn)
    dp = ((qm + qn) * (qm * (kn**2 - rn**2) + qn * (km**2 - rm**2))
          + 2.0 * (qm + qn) ** 2 * (km * kn - rm * rn)) / ((qm + qn) ** 2 - kp * np.tanh(kp * h))
    with np.errstate(invalid="ignore", divide="ignore"):
        dm = ((qm - qn) * (qn * (km**2 - rm**2) - qm * (kn**2 - rn**2))
              + 2.0 * (qm - qn) ** 2 * (km * kn + rm * rn)) / (
            (qm - qn) ** 2 - kd * np.tanh(kd * h))
    big_kp = (dp - (km * kn - rm * rn)) / np.sqrt(rm * rn) + (rm + rn)
    big_km = (dm - (km * kn + rm * rn)) / np.sqrt(rm * rn) + (rm + rn)
    np.fill_diagonal(big_km, 0.0)
    return 0.25 * big_kp, 0.25 * big_km


def stokes_coefficient_no_current(omega: ArrayLike, h: float, g: float = 9.81) -> NDArray:
    """Finite-depth second-order Stokes coefficient ``(k/4) cosh kh (2 + cosh 2kh)/sinh³ kh``.

    Equal to ``(k/4)(3 − T²)/T³``, ``T = tanh kh``; ``k/2`` in deep water and
    ``3/(4 k² h³)`` in the shallow limit.  1/m.
    """
    om = np.asarray(omega, dtype=float)
    k = wavenumber_no_current(om, h, g)
    t = np.tanh(k * h)
    return 0.25 * k * (3.0 - t**2) / t**3


def setdown_coefficient(
    omega: ArrayLike, h: float, g: float = 9.81, shear: float = 0.0
) -> NDArray[np.float64]:
    """Near-diagonal limit ``A⁻₀(ω) = lim_{ω_b → ω} A⁻(ω, ω_b)`` (1/m): the group set-down.

    As ``ω_b → ω_a``, ``K, W → 0`` with ``W/K → c_g``, ``T_K ≈ K h``, and the
    closed form of :func:`kernels_linear_shear` gives::

        A⁻₀ = −[h ω²/sinh² kh + (c_g + S h)(2ω/tanh kh + S)]
              / [4 (g h − c_g² − S h c_g)]

    Without current (``2ω/tanh kh = 2g/c``, ``h ω²/sinh² kh = g(2c_g/c − 1)``)::

        A⁻₀ = −g (4 c_g/c − 1) / [4 (g h − c_g²)]
            = −(2 c_g/c − ½) g / [2 (g h − c_g²)]

    which is the Longuet-Higgins & Stewart (1962) set-down under a wave group
    of local amplitude ``a``, ``ζ̄ = −S_xx/(ρ(gh − c_g²))`` with radiation
    stress ``S_xx = ½ρ g a² (2c_g/c − ½)``: in the double sum the
    near-diagonal entries add up to ``A⁻₀ (|B|² − Σ a_i²)`` for the envelope
    ``B``.  It tends to 0 in deep water (like ``−|k_a − k_b|/4``); as
    ``kh → 0`` (``g h − c_g² ≈ g h (kh)²``) it tends to ``−3/(4 k² h³)``, minus
    the shallow-water Stokes coefficient.  The denominator vanishes at the
    long-wave resonance ``c_g² + S h c_g = g h``.

    Parameters
    ----------
    omega : array_like
        Carrier frequency, rad/s.
    h : float
        Depth, m (``np.inf`` gives 0).
    g : float
        Gravity, m/s².
    shear : float
        Linear shear ``S`` (1/s), default 0.
    """
    om = np.asarray(omega, dtype=float)
    if np.isinf(h):
        return np.zeros_like(om)
    k = wavenumber_linear_shear(om, shear, h, g)
    cg = group_velocity_linear_shear(om, k, shear, h, g)
    e = np.exp(-2.0 * k * h)
    csch2 = 4.0 * e / (1.0 - e) ** 2
    num = h * om**2 * csch2 + (cg + shear * h) * (2 * om / np.tanh(k * h) + shear)
    return -num / (4.0 * (g * h - cg**2 - shear * h * cg))


# ------------------------------------------------------------------ collocation


def _cheb(n: int, z_b: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Chebyshev points on ``[z_b, 0]`` (ascending) and the differentiation matrix."""
    x = np.cos(np.pi * np.arange(n + 1) / n)
    c = np.hstack([2.0, np.ones(n - 1), 2.0]) * (-1.0) ** np.arange(n + 1)
    xx = np.tile(x, (n + 1, 1)).T
    dx = xx - xx.T
    dm = np.outer(c, 1.0 / c) / (dx + np.eye(n + 1))
    dm -= np.diag(dm.sum(axis=1))
    z = 0.5 * z_b * (1.0 - x)
    dz = dm * (-2.0 / z_b)
    order = np.argsort(z)
    return z[order], dz[np.ix_(order, order)]


def _linear_mode(k, w, z, d1, d2, u, d2u):
    nz = z.size
    m = d2 - np.diag(k**2 + k * d2u / (k * u - w))
    rhs = np.zeros(nz)
    m[-1] = 0.0
    m[-1, -1] = 1.0
    rhs[-1] = 1.0  # φ(0) = 1
    m[0] = 0.0
    m[0, 0] = 1.0  # φ(−h) = 0
    return np.linalg.solve(m, rhs)


def collocation_wavenumber(
    omega: ArrayLike, profile, h: float, g: float = 9.81, n: int = 64
) -> NDArray[np.float64]:
    """Wavenumber on an arbitrary profile over depth ``h`` by Chebyshev collocation.

    The Rayleigh equation ``φ'' = (k² + kU''/(kU − ω)) φ`` with ``φ(−h) = 0``,
    ``φ(0) = 1`` is solved by collocation on ``n + 1`` Chebyshev points, and
    the surface residual ``ω² φ'(0) − (g k² − ω k U'(0))`` is driven to zero
    by Brent's method in a bracket around the shear-free root.  ``profile``
    needs vectorised ``U``, ``dU``, ``d2U`` (any object of that shape, e.g.
    ``estuarywaves.physics.profiles``).  No critical layer may lie in the column.
    """
    om = np.asarray(omega, dtype=float).ravel()
    z, d1 = _cheb(n, -float(h))
    d2 = d1 @ d1
    u, d2u = profile.U(z), profile.d2U(z)
    du0 = float(profile.dU(np.array(0.0)))
    k0 = wavenumber_no_current(om, h, g)
    out = np.empty(om.size)
    for i, w in enumerate(om):

        def res(k: float, w: float = w) -> float:
            phi = _linear_mode(k, w, z, d1, d2, u, d2u)
            return (w**2 * (d1[-1] @ phi) - (g * k**2 - w * k * du0)) / (g * k**2)

        lo, hi = 0.5 * k0[i], 2.0 * k0[i]
        for _ in range(40):
            if res(lo) * res(hi) <= 0:
                break
            lo, hi = 0.5 * lo, 2.0 * hi
        else:
            raise ValueError(f"collocation_wavenumber: no root bracketed at omega = {w}")
        out[i] = optimize.brentq(res, lo, hi, xtol=1e-300, rtol=1e-14)
    return out


def collocation_kernels(
    omega: ArrayLike,
    profile,
    h: float,
    g: float = 9.81,
    n: int = 64,
    k: ArrayLike | None = None,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Second-order kernels on finite depth from the rotational ``ŵ``-formulation.

    Independent of the potential route: Chebyshev collocation on ``[−h, 0]`` of
    ``docs/second_order.md`` §4 with the bed condition ``ŵ₂(−h) = 0``::

        Ω₂ (ŵ₂'' − K² ŵ₂) + K U'' ŵ₂ = K R,      R = −(u q_x + w q_z)^
        W² ŵ₂'(0) − (g K² − W K U'(0)) ŵ₂(0) = g K² C_k − W K N_x + i K² W C_d
        A = Re[i (ŵ₂(0) + C_k) / W]

    with the products formed directly in complex form (``q_z`` by spectral
    differentiation) and linear modes by :func:`collocation_wavenumber`
    (or the given ``k``).  Valid for any smooth profile without critical
    layers; on a linear profile the interior forcing vanishes and only the
    surface forcing is tested.  Cost O(N² n³); use for a few frequencies.
    """
    om = np.asarray(omega, dtype=float).ravel()
    kk = collocation_wavenumber(om, profile, h, g, n) if k is None else np.asarray(k, float)
    z, d1 = _cheb(n, -float(h))
    d2 = d1 @ d1
    u_b, d2u = profile.U(z), profile.d2U(z)
    du0 = float(profile.dU(np.array(0.0)))
    nz = z.size
    phi = np.column_stack(
        [_linear_mode(kk[j], om[j], z, d1, d2, u_b, d2u) for j in range(om.size)]
    )
    dphi, d2phi = d1 @ phi, d2 @ phi
    om_rel = om - kk * u_b[:, None]
    w = -1j * om * phi
    dw = -1j * om * dphi
    u = om * dphi / kk
    du = om * d2phi / kk
    q = -d2u[:, None] * om * phi / om_rel
    dq = d1 @ q
    nom = om.size
    ones = np.ones(nom)
    eye = np.eye(nz)
    ap, am = np.zeros((nom, nom)), np.zeros((nom, nom))
    for a in range(nom):
        for b in range(nom):
            for sign, out in ((1, ap), (-1, am)):
                if (sign > 0 and a < b) or (sign < 0 and om[a] <= om[b]):
                    continue

                def p(f, gg, s=sign, a=a, b=b):
                    if s > 0:
                        return 0.25 * (f[..., a] * gg[..., b] + f[..., b] * gg[..., a])
                    return 0.25 * (
                        f[..., a] * np.conj(gg[..., b]) + np.conj(f[..., b]) * gg[..., a]
                    )

                big_k, big_w = kk[a] + sign * kk[b], om[a] + sign * om[b]
                r = -(p(u, 1j * kk * q) + p(w, dq))
                om2 = big_w - big_k * u_b
                m = (np.diag(om2) @ (d2 - big_k**2 * eye) + np.diag(big_k * d2u)).astype(complex)
                rhs = big_k * r
                nx = p(u[-1], 1j * kk * u[-1]) + p(w[-1], du[-1])
                ck = p(ones, dw[-1]) - du0 * p(ones, 1j * kk) - p(u[-1], 1j * kk)
                cd = p(ones, om_rel[-1] * om * phi[-1])
                m[-1] = big_w**2 * d1[-1] - (g * big_k**2 - big_w * big_k * du0) * eye[-1]
                rhs[-1] = g * big_k**2 * ck - big_w * big_k * nx + 1j * big_k**2 * big_w * cd
                m[0] = eye[0]
                rhs[0] = 0.0
                w2 = np.linalg.solve(m, rhs)
                zeta = 1j * (w2[-1] + ck) / big_w
                out[a, b] = out[b, a] = zeta.real
    return ap, am
