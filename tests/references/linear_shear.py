"""Second-order kernels on a linear shear ``U = S z`` by an independent formulation: the
perturbation is irrotational, so a potential and a stream function solve it in closed form."""

import numpy as np


def pair_product(sign, a, b):
    """Coefficient of exp(i(ψ_a ± ψ_b)) of a product, in the A-kernel convention."""

    def prod(f, g):
        if sign > 0:
            return 0.25 * (f[a] * g[b] + f[b] * g[a])
        return 0.25 * (f[a] * np.conj(g[b]) + np.conj(f[b]) * g[a])

    return prod


def potential_flow_kernels(omega, shear, g):
    """Linear shear U = S z: the perturbation is irrotational.

    Independent formulation: perturbation potential Φ (harmonic) and stream
    function Ψ, the Bernoulli equation for uniform vorticity
    ``Φ_t + ½|V|² − S ψ_T + p/ρ + g z = 0`` and the kinematic condition, both
    expanded about z = 0 to second order.  Each bound component is
    ``Φ₂ = F e^{Kz}``, so the surface conditions give a 2 × 2 system.
    """
    om = np.asarray(omega, float)
    k = om * (om + shear) / g
    F = -1j * om / k  # Φ̂ at z = 0 for unit elevation
    one = np.ones(om.size, complex)
    phx, phz, phzz, phtz, zx = 1j * k * F, k * F, k**2 * F, -1j * om * k * F, 1j * k
    n = om.size
    ap, am = np.zeros((n, n)), np.zeros((n, n))
    for a in range(n):
        for b in range(n):
            for sign, out in ((1, ap), (-1, am)):
                if (sign > 0 and a < b) or (sign < 0 and om[a] <= om[b]):
                    continue
                P = pair_product(sign, a, b)
                qk = P(one, phzz) - shear * P(one, zx) - P(phx, zx)
                qd = P(one, phtz) + 0.5 * (P(phx, phx) + P(phz, phz))
                K, W = k[a] + sign * k[b], om[a] + sign * om[b]
                Z = (-qd - 1j * (W + shear) * qk / K) / (g - W * (W + shear) / K)
                assert abs(Z.imag) <= 1e-12 * abs(Z)
                out[a, b] = out[b, a] = Z.real
    return ap, am
