"""A second-order sea with a known set-down, and its records with and without an added set-up.

The records are realisations of the package's second-order sea (finite depth, where the
set-down under the groups is strong), 32 independent half-hours at 2 Hz; the known values
are explicit sums over the pairs of components, written apart from the code under test:
the set-down term ``3 E[η_W² η_L]/σ³ = 6 Σ_{i≠j} v_i v_j A⁻_ij / σ³`` over the pairs of the
wave band whose difference frequency is below its lower edge (no linear energy lies below
it), and for the added set-up (a difference-frequency term of constant kernel ``C`` on the
same pairs) ``6 C Σ v_i v_j / σ³``.
"""

from __future__ import annotations

import numpy as np

from estuarywaves.physics.profiles import uniform
from estuarywaves.seas import spectra
from estuarywaves.seas.random_sea import elevation, random_components, sea_state

DEPTH, HS, TP, FS = 12.0, 2.0, 10.0, 2.0
LO, HI = 0.05, 0.45
SEGMENTS = 32


def band_sea():
    """The finite-depth second-order sea of 128 components whose records these are."""
    om = np.linspace(2 * np.pi * 0.055, 2 * np.pi * 0.44, 2000)
    return sea_state(om, spectra.jonswap(om, HS, 2 * np.pi / TP), uniform(), n_components=128,
                     depth=DEPTH)


def low_pairs(sea):
    """The pairs of components whose difference frequency is below the band's lower edge."""
    f = sea.omega / (2 * np.pi)
    low = np.abs(f[:, None] - f[None, :]) < LO
    np.fill_diagonal(low, False)
    return low


def set_down_records(sea, setup_kernel: float):
    """Half-hour segments of ζ₁ + ζ₂, and of ζ₁ + ζ₂ + a set-up of constant kernel."""
    t = np.arange(int(1800 * FS)) / FS
    setup = np.where(low_pairs(sea), setup_kernel, 0.0)
    plain, lifted = [], []
    for i in range(SEGMENTS):
        a, ph = random_components(sea, 11, i)
        z1, z2 = elevation(t, sea.omega, a, ph, kernels=(sea.a_plus, sea.a_minus))
        _, s = elevation(t, sea.omega, a, ph, kernels=(np.zeros_like(setup), setup))
        plain.append(z1 + z2 - (z1 + z2).mean())
        lifted.append(plain[-1] + s - s.mean())
    return plain, lifted
