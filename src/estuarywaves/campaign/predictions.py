r"""The predictions of one sea state, each in the engine's (surface-current) frame.

The engine computes in the frame that moves with the surface current.  What the
spectrum means depends on the frame of the sensor that measured it
(:mod:`estuarywaves.fielddata.frames`, docs/conventions.md):

* ``frame = "surface"`` (a drifter: SWIFT, a drifting Spotter): the measured
  ``S(ω)`` is intrinsic.  The predictions are those of the paper: ``no_shear``
  (``U = 0``) and every continuation of the profile, all on the measured
  spectrum.  ``no_current`` coincides with ``no_shear`` and is not repeated.
* ``frame = "earth"`` (a moored buoy): the measured ``S_a(ω_a)`` has absolute
  frequencies ``ω_a = ω + k·U(0)``.  Three kinds of prediction:

  - ``no_current``: the measured spectrum taken as intrinsic, no current (what
    is predicted without any knowledge of the current);
  - ``no_shear``: a depth-uniform current equal to the primary continuation's
    surface current ``U(0)``: the spectrum mapped with the Doppler shift only
    (:func:`~estuarywaves.fielddata.frames.intrinsic_spectrum` on ``U = U(0)``),
    analysed on ``U = 0``; ``no_shear/<method>`` the same for another
    continuation's ``U(0)``;
  - every continuation ``<method>``: the spectrum mapped on its Earth-frame
    current (the continuation before the surface frame is taken,
    ``U(z) − U(0) + U(0)``), analysed on its surface-frame profile.

  The *shear effect* of a continuation is its change against the uniform
  current with the same ``U(0)`` (the paper's quantity); the *current effect*
  its change against ``no_current``.

Blocked components (no wave for ``ω_a`` on the current) are omitted; their share
of the variance is reported per prediction, and a prediction above
:data:`~estuarywaves.fielddata.frames.BLOCKED_LIMIT` is flagged invalid with a
note, never analysed silently.

Short-crested seas map every direction on the current component along it: the
directional spectrum ``S_a(ω_a) D(θ; ω_a)`` is mapped on
``SPREAD_MAP_DIRECTIONS`` directions (those carrying energy), put on a common
intrinsic frequency grid, and written again as ``S(ω) D(θ; ω)``
(:func:`map_spread`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from estuarywaves.campaign import shear_effect, short_crested
from estuarywaves.fielddata import frames
from estuarywaves.fielddata.frames import (  # noqa: F401
    DOPPLER_NOTE,
    SPREAD_MAP_DIRECTIONS,
    earth_current,
    frame_notes,
    peak,
)
from estuarywaves.physics.profiles import Profile, VectorProfile, uniform

if TYPE_CHECKING:
    from estuarywaves.campaign.inputs import SeaStateInput

__all__ = [
    "NO_CURRENT",
    "NO_SHEAR",
    "UNIFORM_PREFIX",
    "Plan",
    "Mapped",
    "plan_for",
    "long_crested_plan",
    "analyse_plan",
    "error_result",
    "map_plan",
    "map_spread",
    "frame_fields",
]

NO_CURRENT = "no_current"
NO_SHEAR = "no_shear"
#: ``no_shear/<method>``: the uniform current of another continuation's ``U(0)``.
UNIFORM_PREFIX = "no_shear/"

@dataclass(frozen=True)
class Plan:
    """One prediction to make: analyse on ``profile`` (surface frame) at ``depth``.

    ``earth`` is the Earth-frame current the measured spectrum is mapped on
    (None: the measured spectrum as it is); ``u_along`` its surface value along
    the mean wave direction, m/s.
    """

    name: str
    profile: Profile
    depth: float | None
    earth: Profile | None
    u_along: float


@dataclass
class Mapped:
    """A prediction's spectrum in the engine's frame and its frame diagnostics.

    ``omega`` (rad/s) and ``density`` (m²·s) are the unblocked components;
    ``doppler_peak`` is ``k_p U(0)/ω_p`` at the intrinsic peak, ``tp_intrinsic``
    and ``tp_absolute`` (s) the peak periods in the two frames,
    ``blocked_share`` the share of the measured variance omitted; ``interpolant``
    the ``k(ω)`` the mapping found its roots on
    (:class:`~estuarywaves.fielddata.frames.InterpolatedDispersion`), for the
    narrow-band analysis, or None.
    """

    omega: NDArray[np.float64]
    density: NDArray[np.float64]
    u_along: float = 0.0
    doppler_peak: float = 0.0
    tp_intrinsic: float = np.nan
    tp_absolute: float = np.nan
    blocked_share: float = 0.0
    error: str = ""
    notes: list[str] = field(default_factory=list)
    interpolant: frames.InterpolatedDispersion | None = None


def plan_for(profs: dict, u0: dict, primary: str, frame: str, depth: float | None,
             deep_reference: tuple[str, ...] = ()) -> list[Plan]:
    """The long-crested predictions of one spectrum, in analysis order (module docstring).

    Parameters
    ----------
    profs : dict
        Surface-frame profiles (``U(0) = 0``) by name.
    u0 : dict
        Their surface currents ``U(0)`` along the waves, m/s (Earth frame).
    primary : str
        The profile whose ``U(0)`` the ``no_shear`` prediction takes.
    frame : str
        ``"surface"`` (the spectrum is intrinsic: exactly the jobs of
        :func:`estuarywaves.campaign.shear_effect.sea_state_jobs`) or
        ``"earth"`` (absolute frequencies: ``no_current``, ``no_shear``, every
        profile and ``no_shear/<name>`` for the others).
    depth : float or None
    deep_reference : tuple of str
        Predictions also made in deep water on a finite depth.
    """
    u0_ref = float(u0.get(primary, 0.0))
    if frame == "surface":
        return [Plan(name, prof, h, None,
                     float(u0.get(name.split(shear_effect.DEEP_SUFFIX)[0], u0_ref)))
                for name, prof, h in shear_effect.sea_state_jobs(profs, depth, deep_reference)]
    plan = [Plan(NO_CURRENT, uniform(), depth, None, 0.0),
            Plan(NO_SHEAR, uniform(), depth, earth_current(uniform(), u0_ref), u0_ref)]
    for m, prof in profs.items():
        um = float(u0[m])
        plan.append(Plan(m, prof, depth, earth_current(prof, um), um))
        if m != primary:
            plan.append(Plan(UNIFORM_PREFIX + m, uniform(), depth,
                             earth_current(uniform(), um), um))
    if depth is not None:
        known = {NO_SHEAR: (uniform(), u0_ref),
                 **{m: (p, float(u0[m])) for m, p in profs.items()}}
        for name in deep_reference:
            prof, u = known[name]
            plan.append(Plan(name + shear_effect.DEEP_SUFFIX, prof, None,
                             earth_current(prof, u), u))
    return plan


def long_crested_plan(state: SeaStateInput, extraps: dict, primary: str,
                      deep_reference: tuple[str, ...]) -> list[Plan]:
    """:func:`plan_for` of a campaign's sea state (a
    :class:`~estuarywaves.campaign.inputs.SeaStateInput`) and its continuations."""
    return plan_for({m: e.profile for m, e in extraps.items()},
                    {m: float(e.surface_current) for m, e in extraps.items()}, primary,
                    state.frame, state.depth, deep_reference)


def error_result(name: str, profile: Profile | VectorProfile, depth: float | None,
                 message: str) -> shear_effect.ProfileResult:
    """A prediction that could not be made: NaN numbers, ``valid`` False, ``error`` why."""
    vec = isinstance(profile, VectorProfile)
    return shear_effect.ProfileResult(
        profile=name, kp_shift=np.nan, steepness=np.nan, delta_max=np.nan,
        surface_shear=float((profile.along(0.0) if vec else profile).dU(np.array(0.0))),
        a_plus_mm=np.nan, nb_skewness=np.nan, nb_rogue=np.nan,
        depth=np.nan if depth is None else float(depth), valid=False, error=message,
    )


def analyse_plan(plan: Plan, mapped: Mapped, settings: shear_effect.SimulationSettings,
                 frame: str, g: float = 9.81) -> shear_effect.ProfileResult:
    """One long-crested prediction on its mapped spectrum, with its frame fields.

    A mapped (Earth-frame) prediction's records are sampled at a point fixed in
    the Earth frame, as a moored buoy records them
    (``surface_current`` of :func:`estuarywaves.campaign.shear_effect.analyse_profile`).
    """
    if mapped.error:
        res = error_result(plan.name, plan.profile, plan.depth, mapped.error)
    else:
        u0 = plan.u_along if plan.earth is not None else 0.0
        try:
            res = shear_effect.analyse_job(mapped.omega, mapped.density, plan.name,
                                           plan.profile, settings, g=g, depth=plan.depth,
                                           surface_current=u0, interpolant=mapped.interpolant)
        except ValueError as exc:
            res = error_result(plan.name, plan.profile, plan.depth, str(exc))
    return frame_fields(res, mapped, frame)


def map_plan(omega_abs: NDArray, density_abs: NDArray, plan: Plan, frame: str,
             g: float = 9.81) -> Mapped:
    """The spectrum of one :class:`Plan`: mapped on ``plan.earth`` (or the measured one).

    Notes are added for a large Doppler shift at the peak (``|k_p U(0)/ω_p| >
    DOPPLER_NOTE``, Earth frame) and for blocked variance; a share above
    :data:`~estuarywaves.fielddata.frames.BLOCKED_LIMIT` is a validity failure.
    """
    if plan.earth is None:
        out = Mapped(np.asarray(omega_abs), np.asarray(density_abs), plan.u_along)
        try:
            out.doppler_peak, out.tp_intrinsic, out.tp_absolute = peak(
                out.omega, out.density, plan.profile, plan.u_along, g, plan.depth)
        except ValueError:
            pass
        if plan.name == NO_CURRENT:
            out.doppler_peak, out.tp_absolute = 0.0, out.tp_intrinsic
        return out
    fs = frames.intrinsic_spectrum(omega_abs, density_abs, plan.earth, g=g, depth=plan.depth)
    keep = ~fs.blocked
    order = np.argsort(fs.omega[keep])
    out = Mapped(fs.omega[keep][order], fs.density[keep][order], plan.u_along,
                 blocked_share=float(fs.blocked_fraction), interpolant=fs.dispersion)
    if keep.sum() < frames.MIN_MAPPED_COMPONENTS or not np.any(out.density > 0):
        out.error = (f"only {int(keep.sum())} of {keep.size} components have a wave on the "
                     f"current (blocked share {fs.blocked_fraction:.0%})")
        return out
    i = int(np.argmax(out.density))
    wp, kp = float(out.omega[i]), float(fs.k[keep][order][i])
    out.doppler_peak = kp * plan.u_along / wp
    out.tp_intrinsic, out.tp_absolute = 2 * np.pi / wp, 2 * np.pi / (wp + kp * plan.u_along)
    out.notes = frame_notes(out.doppler_peak, out.blocked_share, frame)
    return out


def frame_fields(result: shear_effect.ProfileResult, mapped: Mapped, frame: str
                 ) -> shear_effect.ProfileResult:
    """Copy the frame diagnostics of ``mapped`` into ``result`` (and its validity)."""
    result.frame = frame
    result.surface_current_along = float(mapped.u_along)
    result.doppler_peak = float(mapped.doppler_peak)
    result.tp_intrinsic = float(mapped.tp_intrinsic)
    result.tp_absolute = float(mapped.tp_absolute)
    result.blocked_share = float(mapped.blocked_share)
    if mapped.notes:
        result.validity_note = "; ".join(x for x in (result.validity_note, *mapped.notes) if x)
        if mapped.blocked_share > frames.BLOCKED_LIMIT:
            result.valid = False
    return result


def map_spread(omega_abs: NDArray, density_abs: NDArray, spreading: short_crested.SeaStateSpread,
               earth: Profile | VectorProfile, g: float = 9.81, depth: float | None = None
               ) -> tuple[NDArray, NDArray, short_crested.SeaStateSpread, float]:
    """A short-crested Earth-frame spectrum in the engine's frame: ``(ω, S, spread, share)``.

    ``D(θ; ω_a)`` of ``spreading`` at every measured frequency, mapped by
    :func:`~estuarywaves.fielddata.frames.intrinsic_spread`; ``spread`` is the
    mapped :class:`~estuarywaves.campaign.short_crested.SeaStateSpread` on the
    common intrinsic grid, ``share`` the blocked share of the variance.
    """
    thf = np.asarray(spreading.theta, dtype=float)
    dfine = np.array([spreading.at(w) for w in omega_abs])                 # (nω, nθ)
    grid, total, dist, share = frames.intrinsic_spread(omega_abs, density_abs, thf, dfine,
                                                       earth, g=g, depth=depth)
    spread = short_crested.SeaStateSpread(grid, thf, dist, spreading.theta_mean,
                                          spreading.source + ", mapped from the Earth frame",
                                          spreading.directions, spreading.frequencies)
    return grid, total, spread, share
