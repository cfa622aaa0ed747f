"""What a profile is built of: the profiles it wraps, the parts it combines, the levels it joins.

A profile may wrap another (a :class:`~estuarywaves.physics.profiles.analytic.ShiftedProfile`
``U = U_base + c``, a continued measured profile; their ``base``) and a
:class:`~estuarywaves.physics.profiles.horizontal.ProjectedProfile` combines
parts, ``U = Σ_i w_i U_i``.  :func:`profile_chain` walks the wrapped profiles,
:func:`profile_parts` gives the parts of a combination and :func:`profile_tree`
both, down to the leaves.  The solvers read from these the levels where ``U''``
may be rough (:func:`breakpoints`: sample depths, deepest sample, the joins
``z_top`` and ``z_top + taper`` of a zero-shear taper layer), since ``U`` of a
wrapped profile is, up to a constant, that of its base, and ``U`` of a
combination a linear combination of its parts.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TypeVar

import numpy as np
from numpy.typing import NDArray

from estuarywaves.physics.profiles.analytic import Profile, ShiftedProfile
from estuarywaves.physics.profiles.horizontal import ProjectedProfile

__all__ = ["profile_chain", "profile_parts", "profile_tree", "breakpoints", "derived"]

#: Type of a quantity derived from a profile.
T = TypeVar("T")


def derived(profile: Profile, key: tuple, compute: Callable[[], T]) -> T:
    """``compute()``, computed once per profile and ``key`` and kept on the profile.

    Profiles are immutable, so what is derived from one alone (its breakpoints,
    the candidate levels of a grid, its length scale) can be kept with it; the
    result is returned as stored (arrays read-only).  For what does not change
    when a constant is added (the levels, ``U'`` and ``U''``: all that is kept
    this way), a :class:`~estuarywaves.physics.profiles.analytic.ShiftedProfile`
    shares the store of the profile it wraps, so that the profiles shifted to
    and from the surface frame do not compute it again.
    """
    while type(profile) is ShiftedProfile:
        profile = profile.base
    store = profile.__dict__.setdefault("_derived", {})
    if key not in store:
        value = compute()
        if isinstance(value, np.ndarray):
            value.setflags(write=False)
        store[key] = value
    return store[key]


def profile_chain(profile: Profile) -> list[Profile]:
    """The profile and the profiles it wraps (their ``base``), outermost first."""
    out = [profile]
    while isinstance(getattr(out[-1], "base", None), Profile):
        out.append(out[-1].base)
    return out


def profile_parts(profile: Profile) -> tuple[Profile, ...]:
    """The parts of the first :class:`ProjectedProfile` in the chain (empty if none).

    ``U`` of ``profile`` is, up to a constant, a linear combination of these
    profiles, so the levels where it may change character are theirs.
    """
    for p in profile_chain(profile):
        if isinstance(p, ProjectedProfile):
            return p.parts
    return ()


def profile_tree(profile: Profile) -> list[Profile]:
    """The profile, the profiles it wraps and, for a combination, those of every part.

    As :func:`profile_chain`, descending into the parts of every
    :class:`ProjectedProfile` met (outermost first).
    """
    out: list[Profile] = []
    for p in profile_chain(profile):
        out.append(p)
        if isinstance(p, ProjectedProfile):
            for q in p.parts:
                out.extend(profile_tree(q))
    return out


def breakpoints(profile: Profile) -> NDArray[np.float64]:
    """Levels where a profile may change character: samples and joins, ascending.

    The sample depths of every sampled profile in the chain (spline knots), the
    deepest sample, and the bottom and top of a zero-shear taper layer
    (``z_top``, ``z_top + taper``); for a :class:`ProjectedProfile`, the union
    over its parts.  Empty for analytic profiles.
    """
    return derived(profile, ("breakpoints",), lambda: _breakpoints(profile))


def _breakpoints(profile: Profile) -> NDArray[np.float64]:
    pts: list[float] = []
    for p in profile_tree(profile):
        zs = getattr(p, "z", None)
        if isinstance(zs, np.ndarray):
            pts.extend(np.asarray(zs, dtype=float).tolist())
        if hasattr(p, "z_top") and hasattr(p, "taper"):
            pts.extend([float(p.z_top), float(p.z_top + p.taper)])
    return np.unique(np.asarray(pts, dtype=float))
