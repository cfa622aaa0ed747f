"""Current profiles U(z) for waves travelling along +x.

Conventions (see ``docs/conventions.md``): ``z`` is upward with ``z = 0`` at the
still surface and ``z <= 0`` in the water; ``U(z)`` is the current component
along the wave direction.  In the surface-following frame ``U(0) = 0``;
``U'(z) < 0`` is a *following* shear, ``U'(z) > 0`` an *opposing* shear.

Every profile object exposes ``U(z)``, ``dU(z)`` and ``d2U(z)`` vectorised over
``z`` (any array shape in, the same shape out), and ``z_min``: the depth below
which the profile is uniform (``U' = U'' = 0``).  Analytic profiles have
``z_min = -inf``.

A horizontal current vector ``(u_x(z), u_y(z))`` whose direction may change
with depth is a :class:`VectorProfile` (:func:`vector`); its component along a
direction θ, ``cos θ u_x + sin θ u_y`` (:meth:`VectorProfile.along`), is a
scalar profile like the others.

Units are those of the caller: ``z`` in metres and ``U`` in m/s for field data,
or nondimensional (length g/ωp², time 1/ωp) for the paper's cases.

The modules, one job each:

``analytic``
    The :class:`Profile` base and the closed forms (:func:`linear`,
    :func:`exponential`, :func:`uniform`, shifted profiles).
``measured``
    A fit of measured samples (:func:`sampled`) and its departures from them.
``horizontal``
    Horizontal current vectors (:func:`vector`) and their components along a
    direction.
``structure``
    The profiles a profile wraps or combines, and the levels where it may
    change character (:func:`breakpoints`).
``surface_frame``
    The shift to ``U(0) = 0`` and its check.
``shear_integrals``
    The wave-weighted shear and the weak-shear parameter ``δ``.
"""

from __future__ import annotations

from estuarywaves.physics.profiles.analytic import (
    ExponentialProfile,
    LinearProfile,
    Profile,
    ShiftedProfile,
    exponential,
    linear,
    uniform,
)
from estuarywaves.physics.profiles.horizontal import (
    ProjectedProfile,
    VectorProfile,
    as_vector,
    vector,
)
from estuarywaves.physics.profiles.measured import (
    DEFAULT_OVERSHOOT,
    FitReport,
    ProfileFitWarning,
    SampledProfile,
    combine_sampled,
    departures,
    sampled,
    warn_departures,
)
from estuarywaves.physics.profiles.shear_integrals import (
    weak_shear_delta,
    weak_shear_delta_omega,
    weighted_shear,
)
from estuarywaves.physics.profiles.structure import (
    breakpoints,
    derived,
    profile_chain,
    profile_parts,
    profile_tree,
)
from estuarywaves.physics.profiles.surface_frame import require_surface_frame, to_surface_frame

__all__ = [
    "Profile",
    "LinearProfile",
    "ExponentialProfile",
    "SampledProfile",
    "ShiftedProfile",
    "ProfileFitWarning",
    "FitReport",
    "DEFAULT_OVERSHOOT",
    "warn_departures",
    "departures",
    "linear",
    "exponential",
    "sampled",
    "combine_sampled",
    "uniform",
    "to_surface_frame",
    "require_surface_frame",
    "weak_shear_delta",
    "weak_shear_delta_omega",
    "weighted_shear",
    "breakpoints",
    "derived",
    "profile_chain",
    "profile_parts",
    "profile_tree",
    "ProjectedProfile",
    "VectorProfile",
    "vector",
    "as_vector",
]
