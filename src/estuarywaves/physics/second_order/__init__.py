"""Second-order bound waves: the kernels ``A±`` of long- and short-crested seas.

* :mod:`.solver` — the pair problems every kernel shares (grids, the vertical
  integration, the surface terms, the compiled and threaded runs);
* :mod:`.long_crested` — ``kernels(omega, profile, g, depth)``, waves along +x;
* :mod:`.directional` — ``directional_kernels(omega, theta, profile, g, depth)``,
  short-crested seas on a current that may turn with depth;
* :mod:`.entries` — a few entries without the full matrices;
* :mod:`.coefficients` — the narrow-band coefficients (Stokes, set-down);
* :mod:`.compiled_pairs` — the compiled per-pair solves (numba);
* :mod:`.refinement` — which pairs the adaptive directional kernels solve on the full
  vertical grid.
"""

from __future__ import annotations

from .coefficients import (
    SETDOWN_STEP,
    narrowband_coefficient,
    narrowband_coefficients,
    setdown_coefficient,
    stokes_coefficient,
)
from .directional import DirectionalKernelInfo, check_directions, directional_kernels
from .entries import kernel_entries
from .long_crested import KernelInfo, critical_energy_fraction, kernels
from .solver import PAIR_STEPS, RESONANCE_TOL, check_component_frequencies, grid_levels

__all__ = [
    "kernels",
    "directional_kernels",
    "kernel_entries",
    "KernelInfo",
    "DirectionalKernelInfo",
    "critical_energy_fraction",
    "stokes_coefficient",
    "setdown_coefficient",
    "narrowband_coefficients",
    "narrowband_coefficient",
    "SETDOWN_STEP",
    "PAIR_STEPS",
    "RESONANCE_TOL",
    "check_component_frequencies",
    "check_directions",
    "grid_levels",
]
