"""Independent references for the directional second-order kernels.

Plain numpy implementations that ``estuarywaves.physics.second_order.directional`` is
compared against; nothing here imports the engine.

* :func:`kernels_sharma_dean_directional`: the published directional kernels
  without current, Sharma & Dean (1981) in the form written by Forristall
  (2000, eqs. 7-10; Dalzell 1999), with the dot products ``k_m·k_n`` and
  ``|k_m ± k_n|`` of the wavevectors.
* :func:`collocation_directional_kernels`: Chebyshev collocation of the
  three-dimensional rotational problem on a finite column, with the
  nonlinear terms ``(V·∇)V`` formed directly in complex form (no divergence
  form, no vorticity), derivatives by spectral differentiation.

Conventions (``/work/shared/DESIGN.md``): components travel towards ``θ``
(radians, counter-clockwise from +x); ``ζ₂ = Σ_i Σ_j a_i a_j [A⁺_ij cos(ψ_i +
ψ_j) + A⁻_ij cos(ψ_i − ψ_j)]`` with symmetric kernels, ``A⁻_ii = 0``.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from references.finite_depth import (
    _cheb,
    _linear_mode,
    collocation_wavenumber,
    wavenumber_no_current,
)

__all__ = ["kernels_sharma_dean_directional", "collocation_directional_kernels"]


def kernels_sharma_dean_directional(
    omega: ArrayLike, theta: ArrayLike, h: float, g: float = 9.81
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Directional kernels without current (Sharma & Dean 1981, as in Forristall 2000).

    With ``R = ω²/g = k tanh kh``, ``k_m·k_n = k_m k_n cos(θ_m − θ_n)`` and
    ``k± = |k_m ± k_n|``::

        D⁺ = {(√R_m + √R_n)[√R_m (k_n² − R_n²) + √R_n (k_m² − R_m²)]
              + 2(√R_m + √R_n)² (k_m·k_n − R_m R_n)} / [(√R_m + √R_n)² − k⁺ tanh k⁺h]
        D⁻ = {(√R_m − √R_n)[√R_n (k_m² − R_m²) − √R_m (k_n² − R_n²)]
              + 2(√R_m − √R_n)² (k_m·k_n + R_m R_n)} / [(√R_m − √R_n)² − k⁻ tanh k⁻h]
        K± = [D± − (k_m·k_n ∓ R_m R_n)] / sqrt(R_m R_n) + (R_m + R_n)

    and ``A± = K±/4``; ``h = inf`` is deep water (``tanh → 1``).  Without
    spreading this is the collinear transcription of
    ``references.finite_depth.kernels_sharma_dean``.
    """
    om = np.asarray(omega, dtype=float).ravel()
    th = np.asarray(theta, dtype=float).ravel()
    k = wavenumber_no_current(om, h, g)
    r = om**2 / g
    rm, rn = r[:, None], r[None, :]
    km, kn = k[:, None], k[None, :]
    dot = km * kn * np.cos(th[:, None] - th[None, :])
    qm, qn = np.sqrt(rm), np.sqrt(rn)
    kp = np.sqrt(np.maximum(km**2 + kn**2 + 2.0 * dot, 0.0))
    kd = np.sqrt(np.maximum(km**2 + kn**2 - 2.0 * dot, 0.0))

    def tanh_h(x):
        return np.ones_like(x) if np.isinf(h) else np.tanh(x * h)

    dp = ((qm + qn) * (qm * (kn**2 - rn**2) + qn * (km**2 - rm**2))
          + 2.0 * (qm + qn) ** 2 * (dot - rm * rn)) / ((qm + qn) ** 2 - kp * tanh_h(kp))
    with np.errstate(invalid="ignore", divide="ignore"):
        dm = ((qm - qn) * (qn * (km**2 - rm**2) - qm * (kn**2 - rn**2))
              + 2.0 * (qm - qn) ** 2 * (dot + rm * rn)) / ((qm - qn) ** 2 - kd * tanh_h(kd))
    big_kp = (dp - (dot - rm * rn)) / np.sqrt(rm * rn) + (rm + rn)
    big_km = (dm - (dot + rm * rn)) / np.sqrt(rm * rn) + (rm + rn)
    np.fill_diagonal(big_km, 0.0)
    return 0.25 * big_kp, 0.25 * big_km


class _Along:
    """The component ``cos θ u_x + sin θ u_y`` of two profile-like objects."""

    def __init__(self, ux, uy, theta: float) -> None:
        self.ux, self.uy, self.c, self.s = ux, uy, np.cos(theta), np.sin(theta)

    def U(self, z):  # noqa: N802
        return self.c * self.ux.U(z) + self.s * self.uy.U(z)

    def dU(self, z):  # noqa: N802
        return self.c * self.ux.dU(z) + self.s * self.uy.dU(z)

    def d2U(self, z):  # noqa: N802
        return self.c * self.ux.d2U(z) + self.s * self.uy.d2U(z)


def collocation_directional_kernels(
    omega: ArrayLike,
    theta: ArrayLike,
    u_x,
    u_y,
    h: float,
    g: float = 9.81,
    n: int = 64,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Directional kernels on a veering current by collocation of the 3-D problem.

    ``u_x``, ``u_y``: objects with vectorised ``U``, ``dU``, ``d2U`` (surface
    frame).  For each component, ``k`` and the mode ``φ`` come from
    :func:`collocation_wavenumber` on the projected current ``U_j = k̂_j·U``;
    the linear fields are, in complex form, ``ŵ = −iωφ``, the horizontal
    velocity ``(ωφ'/k) k̂_j + (−i T_j' ŵ/Ω_j) ẑ×k̂_j`` (``T_j`` the current
    across the wave, ``Ω_j = ω − kU_j``), ``∇ → i k_j``, ``∂_z`` by the
    Chebyshev matrix.  For the bound component ``e^{i(K·x − Wt)}``::

        Ω₂ (ŵ₂'' − K² ŵ₂) + K U_K'' ŵ₂ = K (−∂_z N̂_∥ + iK N̂_z),   N = (V·∇)V
        W² ŵ₂'(0) − (g K² − W K U_K'(0)) ŵ₂(0) = g K² C_k − W K N̂_∥ + i K² W C_d
        C_k = ζw_z − ζ U'(0)·∇ζ − u·∇ζ,  C_d = ζ p_z,   ζ̂₂ = i (ŵ₂(0) + C_k)/W

    with ``N̂_∥ = K̂·N̂_h`` and the pair products of
    ``docs/second_order.md`` §3.  Components must have distinct frequencies;
    no critical layer may lie in the column.
    """
    om = np.asarray(omega, dtype=float).ravel()
    th = np.asarray(theta, dtype=float).ravel()
    z, d1 = _cheb(n, -float(h))
    d2 = d1 @ d1
    nz, nom = z.size, om.size
    e = np.stack([np.cos(th), np.sin(th)])          # (2, N) wave directions
    ep = np.stack([-np.sin(th), np.cos(th)])        # ẑ × k̂
    kk = np.array([collocation_wavenumber([om[j]], _Along(u_x, u_y, th[j]), h, g, n)[0]
                   for j in range(nom)])
    ux_z = np.stack([u_x.U(z), u_y.U(z)])           # (2, nz)
    dux_z = np.stack([u_x.dU(z), u_y.dU(z)])
    d2ux_z = np.stack([u_x.d2U(z), u_y.d2U(z)])
    phi = np.empty((nz, nom))
    for j in range(nom):
        uj = e[:, j] @ ux_z
        phi[:, j] = _linear_mode(kk[j], om[j], z, d1, d2, uj, e[:, j] @ d2ux_z)
    dphi = d1 @ phi
    U_j = e.T @ ux_z                                 # (N, nz)
    T_j = ep.T @ dux_z                               # T_j'
    Om = (om[:, None] - kk[:, None] * U_j).T        # (nz, N)
    w = -1j * om * phi
    u_par = om * dphi / kk
    u_perp = -1j * T_j.T * w / Om
    uh = u_par[None] * e[:, None, :] + u_perp[None] * ep[:, None, :]   # (2, nz, N)
    V = np.concatenate([uh, w[None]], axis=0)        # (3, nz, N)
    dV = np.einsum("ij,cjn->cin", d1, V)
    kvec = kk * e                                    # (2, N)
    pz = Om * om * phi
    du0 = dux_z[:, -1]
    ap, am = np.zeros((nom, nom)), np.zeros((nom, nom))
    eye = np.eye(nz)
    for a in range(nom):
        for b in range(nom):
            for sign, out in ((1, ap), (-1, am)):
                if (sign > 0 and a < b) or (sign < 0 and om[a] <= om[b]):
                    continue

                def p(f, gg, s=sign, a=a, b=b):
                    if s > 0:
                        return 0.25 * (f[..., a] * gg[..., b] + f[..., b] * gg[..., a])
                    return 0.25 * (f[..., a] * np.conj(gg[..., b])
                                   + np.conj(f[..., b]) * gg[..., a])

                Kv = kvec[:, a] + sign * kvec[:, b]
                big_k = float(np.hypot(*Kv))
                khat = Kv / big_k
                big_w = om[a] + sign * om[b]
                # N_c = u_x ∂x V_c + u_y ∂y V_c + w ∂z V_c, products of the two waves
                grad_x = 1j * kvec[0] * V                # ∂x V of each wave: (3, nz, N)
                grad_y = 1j * kvec[1] * V
                N = p(V[0], grad_x) + p(V[1], grad_y) + p(V[2], dV)      # (3, nz)
                n_par = khat @ N[:2]
                r = -(d1 @ n_par) + 1j * big_k * N[2]
                uK = khat @ ux_z
                d2uK = khat @ d2ux_z
                duK0 = float(khat @ du0)
                om2 = big_w - big_k * uK
                m = (np.diag(om2) @ (d2 - big_k**2 * eye) + np.diag(big_k * d2uK)).astype(complex)
                rhs = big_k * r
                zeta1 = np.ones(nom, dtype=complex)
                grad_zeta = 1j * kvec                     # (2, N)
                ck = (p(zeta1, dV[2, -1]) - p(zeta1, grad_zeta.T @ du0)
                      - (p(uh[0, -1], grad_zeta[0]) + p(uh[1, -1], grad_zeta[1])))
                cd = p(zeta1, pz[-1])
                m[-1] = big_w**2 * d1[-1] - (g * big_k**2 - big_w * big_k * duK0) * eye[-1]
                rhs[-1] = g * big_k**2 * ck - big_w * big_k * n_par[-1] + 1j * big_k**2 * big_w * cd
                m[0] = eye[0]
                rhs[0] = 0.0
                w2 = np.linalg.solve(m, rhs)
                zeta = 1j * (w2[-1] + ck) / big_w
                out[a, b] = out[b, a] = zeta.real
    return ap, am
