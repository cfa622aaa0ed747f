r"""A second-order sea at a point as two quadratic forms in Gaussian variables.

With Rayleigh amplitudes and uniform phases, the components
``c_i = a_i e^{iθ_i} = σ_i (z_{u,i} + i z_{v,i})`` (``σ_i² = E_i`` the
component variance) have independent standard normal ``z = (z_u, z_v)``,
``2N`` of them.  At ``x = 0`` and ``t = 0`` the elevation and its time
derivative are, for any kernels,

.. math::

    ζ = \mathrm{Re} \sum_i c_i
        + \mathrm{Re} \sum_{ij} [Z^+_{ij} c_i c_j + Z^-_{ij} c_i \bar c_j],
    \qquad
    ζ_t = \mathrm{Re} \sum_i (-iω_i) c_i
        + \mathrm{Re} \sum_{ij} [-i(ω_i + ω_j) Z^+_{ij} c_i c_j
                                 - i(ω_i - ω_j) Z^-_{ij} c_i \bar c_j],

with ``Z± = A± − i B±``: ``A±`` the (in-phase) kernels of
:func:`estuarywaves.physics.second_order.kernels` and ``B±`` the quadrature
kernels a filter without linear phase adds
(:func:`estuarywaves.seas.sensors.filter_kernels`; zero otherwise), and the
diagonal of ``Z⁻`` (a mean level) zero.  Both are quadratic forms in ``z``:

.. math:: ζ/σ = β^T z + z^T P z, \qquad ζ_t/σ = γ^T z + z^T R z,

``σ² = Σ E_i`` the linear variance.  For in-phase kernels ``P`` is block
diagonal, ``P_uu = S(A⁺ + A⁻)S`` and ``P_vv = S(A⁻ − A⁺)S`` (``S = diag σ_i/σ``),
and ``R`` couples ``u`` and ``v`` only,
``R_uv = S[A⁺_ij(ω_i + ω_j) − A⁻_ij(ω_i − ω_j)]S``; ``β = (σ_i/σ, 0)``,
``γ = (0, ω_i σ_i/σ)``.  Quadrature kernels add ``u``–``v`` terms to ``P`` and
``u u``, ``v v`` terms to ``R``.

In the eigenbasis of ``P`` (Kac & Siegert 1947: two ``N × N`` symmetric
eigenproblems when ``P`` is block diagonal, one of ``2N`` otherwise),
``ζ/σ = Σ_k (b_k y_k + λ_k y_k²)`` with independent standard normal ``y``,
and the cumulant generating functions are closed forms:

.. math::

    K(s) = \sum_k \Big[-\tfrac12 \log(1 - 2sλ_k) + \frac{s^2 b_k^2}{2(1 - 2sλ_k)}\Big],

    K(s, t) = -\tfrac12 \log\det(I - 2sΛ - 2tR') + \tfrac12 q^T (I - 2sΛ - 2tR')^{-1} q,
    \quad q = s b + t g,

(``Λ = diag λ``, ``R'`` and ``g`` are ``R`` and ``γ`` in that basis), valid
for ``I − 2sΛ − 2tR'`` positive definite and continued analytically to
complex ``(s, t)``.  Derivation and checks: ``docs/rogue_probability.md``.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["SeaQuadraticForm", "quadratic_form", "sea_quadratic_form"]


@dataclass(frozen=True, eq=False)
class SeaQuadraticForm:
    """``ζ/σ`` and ``ζ_t/σ`` of a second-order sea as quadratic forms in ``2N`` normals.

    Attributes
    ----------
    sigma : float
        Linear standard deviation ``σ = sqrt(Σ E_i)``, m.
    eigenvalues : ndarray, shape (2N,)
        ``λ_k`` of ``P`` (nondimensional).
    linear : ndarray, shape (2N,)
        ``b = Eᵀβ``: the linear part of ``ζ/σ`` in the eigenbasis (``Σ b_k² = 1``).
    rate_linear : ndarray, shape (2N,)
        ``g = Eᵀγ``: the linear part of ``ζ_t/σ``, 1/s.
    rate_quadratic : ndarray, shape (2N, 2N)
        ``R' = EᵀRE``, 1/s.
    basis : ndarray, shape (2N, 2N)
        ``E``, the orthonormal eigenvectors of ``P`` (columns) in the
        coordinates ``z = (z_u, z_v)`` of the components.
    in_phase : bool
        No quadrature kernels: ``P`` block diagonal, ``R`` off-diagonal.
    """

    sigma: float
    eigenvalues: NDArray[np.float64]
    linear: NDArray[np.float64]
    rate_linear: NDArray[np.float64]
    rate_quadratic: NDArray[np.float64]
    basis: NDArray[np.float64]
    in_phase: bool

    @cached_property
    def rate_quadratic_squared(self) -> NDArray[np.float64]:
        """``R'²`` elementwise (the tilted variance of ``ζ_t`` needs it at every node)."""
        return self.rate_quadratic**2

    @property
    def size(self) -> int:
        """Number of Gaussian variables, ``2N``."""
        return int(self.eigenvalues.size)

    @property
    def rate_sigma(self) -> float:
        """Standard deviation of the linear ``ζ_t``, ``sqrt(m₂)``, m/s."""
        return float(self.sigma * np.sqrt(np.sum(self.rate_linear**2)))

    def domain(self) -> tuple[float, float]:
        """Open interval of real ``s`` where ``K(s)`` is finite: ``1 − 2sλ_k > 0`` for all k."""
        lam = self.eigenvalues
        hi = 0.5 / lam.max() if lam.max() > 0 else np.inf
        lo = 0.5 / lam.min() if lam.min() < 0 else -np.inf
        return float(lo), float(hi)

    def cgf(self, s: ArrayLike) -> NDArray:
        """``K(s) = log E[exp(s ζ/σ)]``, real or complex ``s`` of any shape (module docstring)."""
        s = np.asarray(s)
        d = 1.0 - 2.0 * s[..., None] * self.eigenvalues
        return np.sum(-0.5 * np.log(d) + (s[..., None] ** 2) * self.linear**2 / (2.0 * d), -1)

    def cgf_derivatives(self, s: ArrayLike) -> tuple[NDArray, NDArray, NDArray]:
        """``(K, K', K'')`` of :meth:`cgf` at ``s``.

        ``K' = Σ [λ/d + s b²/d + s² λ b²/d²]`` and
        ``K'' = Σ [2λ²/d² + b²/d + 4sλb²/d² + 4s²λ²b²/d³]`` with ``d = 1 − 2sλ``.
        """
        s = np.asarray(s)
        lam, b2 = self.eigenvalues, self.linear**2
        sk = s[..., None]
        d = 1.0 - 2.0 * sk * lam
        k0 = np.sum(-0.5 * np.log(d) + sk**2 * b2 / (2.0 * d), -1)
        k1 = np.sum(lam / d + sk * b2 / d + sk**2 * lam * b2 / d**2, -1)
        k2 = np.sum(2.0 * lam**2 / d**2 + b2 / d + 4.0 * sk * lam * b2 / d**2
                    + 4.0 * sk**2 * lam**2 * b2 / d**3, -1)
        return k0, k1, k2

    def joint_cgf(self, s: complex, t: complex) -> complex:
        """``K(s, t) = log E[exp(s ζ/σ + t ζ_t/σ)]`` for scalar ``s``, ``t`` (module docstring).

        Costs one ``2N × 2N`` factorisation; the tails use the structure instead.
        """
        lam = self.eigenvalues
        m = np.diag(1.0 - 2.0 * s * lam) - 2.0 * t * self.rate_quadratic
        q = s * self.linear + t * self.rate_linear
        sign, logdet = np.linalg.slogdet(m)
        return complex(-0.5 * (logdet + np.log(sign)) + 0.5 * q @ np.linalg.solve(m, q))

    def real_form(self) -> tuple[NDArray, NDArray, NDArray, NDArray]:
        """``(β, P, γ, R)`` in the components' coordinates ``z = (z_u, z_v)``."""
        e = self.basis
        p = (e * self.eigenvalues) @ e.T
        r = e @ self.rate_quadratic @ e.T
        return e @ self.linear, 0.5 * (p + p.T), e @ self.rate_linear, 0.5 * (r + r.T)


def _real_quadratic(zp: NDArray, zm: NDArray) -> NDArray[np.float64]:
    """Symmetric ``2N × 2N`` matrix of ``Re Σ [Z⁺ c_i c_j + Z⁻ c_i c̄_j]`` in ``(u, v)``."""
    n = zp.shape[0]
    uu = zp.real + zm.real
    vv = zm.real - zp.real
    uv = -zp.imag - zp.imag.T + zm.imag - zm.imag.T  # coefficient of u_i v_j
    q = np.empty((2 * n, 2 * n))
    q[:n, :n] = 0.5 * (uu + uu.T)
    q[n:, n:] = 0.5 * (vv + vv.T)
    q[:n, n:] = 0.5 * uv
    q[n:, :n] = 0.5 * uv.T
    return q


def quadratic_form(
    omega: ArrayLike,
    variance: ArrayLike,
    a_plus: ArrayLike,
    a_minus: ArrayLike,
    *,
    b_plus: ArrayLike | None = None,
    b_minus: ArrayLike | None = None,
) -> SeaQuadraticForm:
    """The quadratic forms of ``ζ`` and ``ζ_t`` of a second-order sea (module docstring).

    Parameters
    ----------
    omega : array_like, shape (N,)
        Component angular frequencies in the frame of the point, rad/s.
    variance : array_like, shape (N,)
        Component variances ``E_i = E[a_i²]/2``, m² (> 0).
    a_plus, a_minus : array_like, shape (N, N)
        In-phase kernels of ``cos(ψ_i ± ψ_j)``, 1/m, symmetric; the diagonal of
        ``a_minus`` is ignored (a mean level).
    b_plus, b_minus : array_like, shape (N, N), optional
        Quadrature kernels of ``sin(ψ_i ± ψ_j)`` (a filter without linear
        phase), 1/m: ``b_plus`` symmetric, ``b_minus`` antisymmetric.

    Returns
    -------
    SeaQuadraticForm
    """
    w = np.asarray(omega, dtype=float)
    v = np.asarray(variance, dtype=float)
    n = w.size
    ap = np.asarray(a_plus, dtype=float)
    am = np.array(a_minus, dtype=float)
    if w.ndim != 1 or v.shape != w.shape or ap.shape != (n, n) or am.shape != (n, n):
        raise ValueError(f"quadratic_form: omega and variance (N,), kernels (N, N) expected, got "
                         f"{w.shape}, {v.shape}, {ap.shape}, {am.shape}")
    if not (np.all(np.isfinite(v)) and np.all(v > 0)):
        raise ValueError("quadratic_form: component variances must be finite and > 0")
    if not (np.all(np.isfinite(ap)) and np.all(np.isfinite(am)) and np.all(np.isfinite(w))):
        raise ValueError("quadratic_form: frequencies and kernels must be finite")
    np.fill_diagonal(am, 0.0)
    in_phase = b_plus is None and b_minus is None
    bp = np.zeros((n, n)) if b_plus is None else np.asarray(b_plus, dtype=float)
    bm = np.zeros((n, n)) if b_minus is None else np.array(b_minus, dtype=float)
    if bp.shape != (n, n) or bm.shape != (n, n):
        raise ValueError(f"quadratic_form: quadrature kernels must be ({n}, {n})")
    np.fill_diagonal(bm, 0.0)
    sigma = float(np.sqrt(v.sum()))
    scale = np.sqrt(v) / sigma
    ss = np.outer(scale, scale)
    zp = (ap - 1j * bp) * ss * sigma
    zm = (am - 1j * bm) * ss * sigma
    wsum = w[:, None] + w[None, :]
    wdif = w[:, None] - w[None, :]
    p = _real_quadratic(zp, zm)
    r = _real_quadratic(-1j * wsum * zp, -1j * wdif * zm)
    beta = np.concatenate([scale, np.zeros(n)])
    gamma = np.concatenate([np.zeros(n), w * scale])
    if in_phase:
        lu, eu = np.linalg.eigh(p[:n, :n])
        lv, ev = np.linalg.eigh(p[n:, n:])
        lam = np.concatenate([lu, lv])
        basis = np.zeros((2 * n, 2 * n))
        basis[:n, :n], basis[n:, n:] = eu, ev
        rq = np.zeros((2 * n, 2 * n))
        cross = eu.T @ r[:n, n:] @ ev
        rq[:n, n:], rq[n:, :n] = cross, cross.T
        lin = np.concatenate([eu.T @ scale, np.zeros(n)])
        rate = np.concatenate([np.zeros(n), ev.T @ (w * scale)])
    else:
        lam, basis = np.linalg.eigh(p)
        rq = basis.T @ r @ basis
        rq = 0.5 * (rq + rq.T)
        lin, rate = basis.T @ beta, basis.T @ gamma
    return SeaQuadraticForm(sigma=sigma, eigenvalues=lam, linear=lin, rate_linear=rate,
                            rate_quadratic=rq, basis=basis, in_phase=in_phase)


def sea_quadratic_form(sea: object) -> SeaQuadraticForm:
    """:func:`quadratic_form` of a :class:`~estuarywaves.seas.random_sea.SeaState`.

    Reads ``omega``, ``energy``, ``a_plus``, ``a_minus`` and, where the sea
    has them (a sensor's record behind a filter without linear phase),
    ``b_plus`` and ``b_minus``.  Long- or short-crested, any depth: the
    directions and the depth are in the kernels.
    """
    for name in ("omega", "energy", "a_plus", "a_minus"):
        if getattr(sea, name, None) is None:
            raise TypeError(f"sea_quadratic_form: the sea state has no {name!r}")
    return quadratic_form(sea.omega, sea.energy, sea.a_plus, sea.a_minus,
                          b_plus=getattr(sea, "b_plus", None),
                          b_minus=getattr(sea, "b_minus", None))
