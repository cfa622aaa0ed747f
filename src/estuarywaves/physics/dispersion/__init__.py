r"""Linear waves on a depth-varying current: dispersion relation and eigenfunctions.

Waves ``∝ exp(i(kx − ωt))`` travel along +x on a current ``U(z)`` (surface
frame, ``U(0) = 0``) over a flat bed at ``z = −h`` (``depth=h``) or in deep
water (``depth=None``).  The vertical velocity amplitude ``ŵ(z)`` obeys the
Rayleigh equation

.. math::

    (kU - ω)(ŵ'' - k^2 ŵ) - k U'' ŵ = 0, \qquad ŵ(−h) = 0 \ (ŵ \to 0 \ \text{as}\ z \to -∞),

with the combined kinematic-dynamic surface condition

.. math::

    ω^2 ŵ'(0) = (g k^2 - ω k U'(0))\, ŵ(0).

For ``U = S z`` this gives ``ω² + Sω − gk = 0`` in deep water and
``ω² + Sω tanh kh − gk tanh kh = 0`` on depth ``h``; without current
``ω² = gk tanh kh``.

Method (direct integration, Li & Ellingsen 2019)
------------------------------------------------
For each ω the Rayleigh equation, written as the first-order system
``y = (ŵ, ŵ')``, ``y' = [[0, 1], [k² + kU''/(kU − ω), 0]] y``, is integrated
upward with the classical fourth-order Runge-Kutta scheme from a level ``z_b``
where the solution is known, the bed solution ``ŵ ∝ sinh k(z + h)`` of
``ŵ'' = k²ŵ`` (``e^{kz}`` in deep water; see
:mod:`estuarywaves.physics.water_column`):

* ``z_b = max(z_u, −L/k, −h)`` with ``L = 20`` (truncation weight
  ``e^{−2L}``), and ``z_u`` the level below which the profile is uniform
  (``U'' = 0``) to round-off: ``z_u = ln(1e-17)/α`` for an exponential
  profile, ``z_min`` of a sampled profile (40 taper lengths below its deepest
  sample), ``−∞`` for a linear profile.  Below ``max(z_u, −h)`` the bed
  solution is exact; a profile without curvature needs no integration at all.
* The grid is geometric, ``z(t) = z_b (e^{γt} − 1)/(e^{γ} − 1)`` with
  uniform ``t``: spacing ``≈ γ(|z| + ℓ)/n`` with ``ℓ = min(1/k, profile length
  scale)``, so that waves and profile are resolved near the surface where
  they matter.
* The surface condition is solved for ``ln k`` by a vectorised secant
  iteration started from the weak-shear estimate ``k₀(1 + δ_ω)``, with ``k₀``
  the no-current wavenumber on the same depth.

The scheme converges as ``n⁻⁴``.  Each ω is solved on ``n`` and ``n/2``
steps; the Richardson estimate ``|k_n − k_{n/2}| / (2⁴ − 1)`` of the error of
``k_n``, multiplied by a safety factor 2, is returned as ``error``.

Critical layers
---------------
Where ``ω − kU(z) = 0`` inside the water column and ``U'' ≠ 0`` there, the
Rayleigh equation is singular and the inviscid neutral mode does not exist.
Such ω are detected on the grid; :func:`wavenumber` raises
:class:`CriticalLayerError` (or returns NaN with a warning if
``on_critical="nan"``).  A linear profile has no singular term and never
triggers this.

Modules
-------
``grids``
    The starting level and the geometric grids, merged with the levels of a
    measured profile.
``critical_levels``
    Where ``ω − kU = 0`` with ``U'' ≠ 0``, and the error and warning that report it.
``rayleigh``
    The RK4 integration of the Rayleigh system and the secant iteration on the
    surface condition.
``along_x``
    :func:`solve` and :func:`wavenumber`, waves along +x.
``towards``
    :func:`solve_towards`, :func:`wavenumber_towards` and
    :func:`linear_modes_towards`, waves towards directions on a current vector.
``modes``
    :func:`linear_modes`, the eigenfunctions normalised to a unit surface elevation.
``interpolated``
    :class:`InterpolatedDispersion`, ``k(ω)`` from a Chebyshev interpolant of solves.
"""

from __future__ import annotations

from estuarywaves.physics.dispersion.along_x import DispersionResult, solve, wavenumber
from estuarywaves.physics.dispersion.critical_levels import (
    CriticalLayerError,
    CriticalLayerWarning,
    highest_sign_change,
)
from estuarywaves.physics.dispersion.grids import (
    DEPTH_FACTOR,
    DISPERSION_STEPS,
    profile_joins,
    profile_length_scale,
    profile_nodes,
    sample_nodes,
)
from estuarywaves.physics.dispersion.interpolated import InterpolatedDispersion
from estuarywaves.physics.dispersion.modes import LinearModes, linear_modes
from estuarywaves.physics.dispersion.rayleigh import check_profile
from estuarywaves.physics.dispersion.towards import (
    linear_modes_towards,
    solve_towards,
    wavenumber_towards,
)
from estuarywaves.physics.still_water import no_current_wavenumber
from estuarywaves.physics.water_column import uniform_level

__all__ = [
    "CriticalLayerError",
    "CriticalLayerWarning",
    "DispersionResult",
    "InterpolatedDispersion",
    "LinearModes",
    "solve",
    "wavenumber",
    "linear_modes",
    "no_current_wavenumber",
    "uniform_level",
    "profile_length_scale",
    "sample_nodes",
    "profile_nodes",
    "profile_joins",
    "check_profile",
    "highest_sign_change",
    "solve_towards",
    "wavenumber_towards",
    "linear_modes_towards",
    "DEPTH_FACTOR",
    "DISPERSION_STEPS",
]
