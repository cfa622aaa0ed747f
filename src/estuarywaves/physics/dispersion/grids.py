r"""The levels the Rayleigh equation is integrated on, from a starting level up to the surface.

For a wavenumber ``k`` the integration starts at

.. math::

    z_b = \max(z_u,\ −L/k,\ −h), \qquad L = 20 \ (\texttt{DEPTH\_FACTOR}),

with ``z_u`` the level below which the profile is uniform and ``h`` the depth
(the bed solution is exact below ``max(z_u, −h)``; ``e^{−2L}`` is the weight
truncated in deep water).  The grid is geometric,

.. math::

    z(t) = z_b\, \frac{e^{γt} − 1}{e^{γ} − 1}, \qquad γ = \ln(1 + |z_b|/ℓ),
    \quad t \in [0, 1] \text{ uniform},

so that the spacing is ``≈ γ(|z| + ℓ)/n`` with ``ℓ = min(1/k,
profile_length_scale)``: waves and profile are resolved near the surface where
they matter.  A measured profile can bend at any sampled depth, so the levels
where it does, under the waves, are merged into every grid
(:func:`profile_nodes`: a subset of the sample levels of :func:`sample_nodes`,
chosen by the curvature, so that the cost of a smooth profile is set by its
shape, not by the number of its bins); the finer grid of a Richardson pair takes them
bisected (:func:`bisected`).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from estuarywaves.physics.profiles import (
    ExponentialProfile,
    LinearProfile,
    Profile,
    SampledProfile,
    breakpoints,
    derived,
    profile_chain,
    profile_parts,
    profile_tree,
)
from estuarywaves.physics.water_column import WaterColumn

__all__ = ["DEPTH_FACTOR", "DISPERSION_STEPS", "PROFILE_TOL", "profile_length_scale",
           "sample_nodes", "profile_joins", "profile_nodes", "bisected", "bottom_level",
           "integration_grid", "nodes_above"]

#: Deep-water truncation: a wave ``k`` is integrated from no deeper than ``z = −DEPTH_FACTOR/k``
#: (the weight ``e^{−2·DEPTH_FACTOR}`` of the water below is left out).
DEPTH_FACTOR = 20.0
#: RK4 steps of the finer of the two dispersion grids of every frequency.
DISPERSION_STEPS = 400
#: Relative tolerance of :func:`profile_nodes`: the weighted curvature integral of every cell
#: by Simpson's rule on its ends and midpoint, against the same integral on every sub-step.
PROFILE_TOL = 1e-6


def _base(profile: Profile) -> Profile:
    return profile_chain(profile)[-1]


def profile_length_scale(profile: Profile, samples: bool = True) -> float:
    """Length over which the profile's curvature changes (``inf`` for linear).

    A combination of profiles (:func:`~estuarywaves.physics.profiles.profile_parts`)
    takes the smallest length of its parts.  A sampled profile's length is
    twice its median sample spacing (or its taper, if shorter); with
    ``samples=False`` it is that of its bending, ``max|U'|/max|U''|`` over the
    fitted range, for grids that resolve the samples where they need to by
    :func:`profile_nodes`.

    Kept with the profile (:func:`~estuarywaves.physics.profiles.derived`).
    """
    parts = profile_parts(profile)
    # a wrapped profile has the length of the profile it wraps: kept with that one
    owner = profile if parts else _base(profile)
    return derived(owner, ("length_scale", bool(samples)),
                   lambda: _length_scale(owner, samples))


def _length_scale(profile: Profile, samples: bool = True) -> float:
    """:func:`profile_length_scale`, computed."""
    parts = profile_parts(profile)
    if parts:
        return min(profile_length_scale(p, samples) for p in parts)
    base = _base(profile)
    if isinstance(base, ExponentialProfile):
        return 1.0 / base.alpha
    if isinstance(base, LinearProfile):
        return np.inf
    if isinstance(base, SampledProfile):
        if not samples:
            # the length of its bending, max|U'|/max|U''| over the fitted range (1/α for a
            # sampled exponential, however finely sampled); the tail is left to profile_nodes
            zs = np.asarray(base.z, dtype=float)
            zz = np.unique(np.concatenate([zs, 0.5 * (zs[1:] + zs[:-1])]))
            d1 = float(np.max(np.abs(base.dU(zz))))
            d2 = float(np.max(np.abs(base.d2U(zz))))
            return d1 / d2 if d2 > 0 else np.inf
        return min(float(np.median(np.diff(base.z))) * 2.0, base.taper)
    return 1.0


def sample_nodes(profile: Profile, per_spacing: int) -> NDArray:
    """Levels that resolve a sampled profile wherever it was sampled.

    A measured profile can bend at any sampled depth, not only near the
    surface, so the geometric grids are merged with these levels: every
    sample depth, ``per_spacing`` equal sub-steps between consecutive samples
    and between the shallowest sample and the surface, steps of
    ``ℓ / per_spacing`` over the 10 taper lengths ``ℓ`` below the deepest
    sample, and the joins of a continued profile (the bottom and top of a
    zero-shear taper layer).  Empty for analytic profiles; for a combination
    of profiles, the union over its parts.

    Kept with the profile (:func:`~estuarywaves.physics.profiles.derived`); read-only.
    """
    return derived(profile, ("sample_nodes", int(per_spacing)),
                   lambda: _sample_nodes(profile, per_spacing))


def _sample_nodes(profile: Profile, per_spacing: int) -> NDArray:
    """:func:`sample_nodes`, computed."""
    parts = profile_parts(profile)
    if parts:
        return np.unique(np.concatenate([sample_nodes(p, per_spacing) for p in parts]))
    base = _base(profile)
    if not isinstance(base, SampledProfile):
        return np.empty(0)
    zs = np.asarray(base.z, dtype=float)
    if zs[-1] < 0:
        zs = np.append(zs, 0.0)
    t = np.arange(per_spacing)[None, :] / per_spacing
    inner = (zs[:-1, None] + t * np.diff(zs)[:, None]).ravel()
    ell = base.taper
    tail = base.z_bottom - ell * np.arange(10 * per_spacing, 0, -1) / per_spacing
    nodes = np.concatenate([tail, inner, breakpoints(profile)])
    return np.unique(nodes[nodes < 0])


def profile_joins(profile: Profile) -> NDArray:
    """Levels where a profile's fit changes piece in a way no grid may straddle.

    The deepest sample of every sampled profile (where the fit meets its
    tail) and the bottom and top of a zero-shear taper layer.  Unlike
    :func:`~estuarywaves.physics.profiles.breakpoints`, the sample depths
    themselves are not joins: there the fit is C² and :func:`profile_nodes`
    decides whether the grid needs them.

    Kept with the profile (:func:`~estuarywaves.physics.profiles.derived`); read-only.
    """
    return derived(profile, ("joins",), lambda: _profile_joins(profile))


def _profile_joins(profile: Profile) -> NDArray:
    """:func:`profile_joins`, computed."""
    pts: list[float] = []
    for p in profile_tree(profile):
        if isinstance(p, SampledProfile):
            pts.append(p.z_bottom)
        if hasattr(p, "z_top") and hasattr(p, "taper"):
            pts.extend([float(p.z_top), float(p.z_top + p.taper)])
    pts = [z for z in pts if z < 0]
    return np.unique(np.asarray(pts, dtype=float))


def profile_nodes(profile: Profile, z_b: float, k_min: float, tol: float = PROFILE_TOL,
                  base: NDArray | None = None) -> NDArray:
    r"""The few levels a grid needs, besides ``base``, to resolve a sampled profile above ``z_b``.

    A measured profile can bend at any sampled depth, but a densely sampled
    smooth profile does not bend at every sample: the grid follows the
    curvature, not the sampling.  With the weight of the waves,
    ``f(z) = U''(z) e^{2 k_min z}``, the candidates are the levels of
    :func:`sample_nodes` (two per sample spacing, the tail, the joins).  The
    cells of ``base`` (the geometric grid of the solve; none: the column
    between its joins) are split at the candidate nearest their midpoint until
    on every cell Simpson's rule on its two ends and its midpoint gives the
    integrals of ``f`` and of ``|f|`` within

    .. math::

        |S_{cell} − S_{sub}| ≤ \mathrm{tol}\,\frac{|z_1 − z_0|}{|z_b|}\int_{z_b}^0 |f|\,dz,

    ``S_sub`` the integral by Simpson's rule on every candidate sub-step
    (there the fit is one quintic and ``U''`` a cubic, which Simpson's rule
    integrates exactly but for the weight; the test on ``|f|`` catches
    oscillations whose signed integral Simpson's rule happens to match).  No
    cell straddles a join (:func:`profile_joins`).  The cost of a grid then
    depends on how the profile bends, not on how many bins measured it; the
    Richardson estimate of the solves built on these levels checks the rest.

    Returns the added levels (the joins included; those of ``base``, ``z_b``
    and 0 not), ascending; empty for analytic profiles (their length scale
    sets the geometric grid, :func:`profile_length_scale`).
    """
    cand = sample_nodes(profile, 2)
    if cand.size == 0:
        return cand
    cand = cand[cand > z_b]
    joins = profile_joins(profile)
    joins = joins[joins > z_b]
    given = np.array([z_b, 0.0])
    if base is not None:
        base = np.asarray(base, dtype=float)
        given = np.concatenate([given, base[(base > z_b) & (base < 0)]])
    start = np.concatenate([given, joins])
    pts = np.unique(np.concatenate([cand, start]))
    if pts.size < 3:
        return np.setdiff1d(cand, given)

    # every cell the splitting can reach: it splits a cell at the candidate nearest the
    # cell's midpoint, whatever f is, so the cells, level by level, with each one's
    # parent, are known before f is (and f is evaluated once, at all of them)
    first = np.zeros(pts.size, dtype=bool)
    first[np.searchsorted(pts, np.unique(start))] = True
    idx = np.flatnonzero(first)
    lo, hi, parent = idx[:-1], idx[1:], np.full(idx.size - 1, -1)
    levels = []
    count = 0
    while lo.size:
        wide = hi - lo > 1                              # a single sub-step needs no test
        lo, hi, parent = lo[wide], hi[wide], parent[wide]
        if not lo.size:
            break
        mid = np.clip(np.searchsorted(pts, 0.5 * (pts[lo] + pts[hi])), lo + 1, hi - 1)
        levels.append((lo, hi, mid, parent))
        ids = count + np.arange(lo.size)
        count += lo.size
        lo, hi, parent = (np.concatenate([lo, mid]), np.concatenate([mid, hi]),
                          np.concatenate([ids, ids]))
    c_lo, c_hi, c_mid, c_parent = (np.concatenate([lv[i] for lv in levels]) if levels
                                   else np.zeros(0, dtype=int) for i in range(4))
    z_all = np.concatenate([pts, 0.5 * (pts[1:] + pts[:-1]), 0.5 * (pts[c_lo] + pts[c_hi])])
    f_all = np.asarray(profile.d2U(z_all), dtype=float) * np.exp(2.0 * k_min * z_all)
    fp, fm, fmid = np.split(f_all, [pts.size, 2 * pts.size - 1])
    h = np.diff(pts)
    cum = np.concatenate([[0.0], np.cumsum(h / 6.0 * (fp[:-1] + 4.0 * fm + fp[1:]))])
    cab = np.concatenate([[0.0], np.cumsum(h / 6.0 * (np.abs(fp[:-1]) + 4.0 * np.abs(fm)
                                                        + np.abs(fp[1:])))])
    if cab[-1] == 0.0:
        return np.setdiff1d(joins, given)
    per_length = tol * cab[-1] / abs(z_b)
    a, b = pts[c_lo], pts[c_hi]
    s = (b - a) / 6.0 * (fp[c_lo] + 4.0 * fmid + fp[c_hi])
    sa = (b - a) / 6.0 * (np.abs(fp[c_lo]) + 4.0 * np.abs(fmid) + np.abs(fp[c_hi]))
    allowed = per_length * (b - a)
    bad = (np.abs(s - (cum[c_hi] - cum[c_lo])) > allowed) | (
        np.abs(sa - (cab[c_hi] - cab[c_lo])) > allowed)
    # a cell is tested when it is a first cell or its parent was tested and failed
    tested = c_parent < 0
    start_of = np.cumsum([0] + [lv[0].size for lv in levels])
    for i in range(1, len(levels)):
        rows = slice(start_of[i], start_of[i + 1])
        par = c_parent[rows]
        tested[rows] = tested[par] & bad[par]
    keep = first.copy()
    keep[c_mid[tested & bad]] = True
    return np.setdiff1d(pts[keep], given)


def bisected(nodes: NDArray) -> NDArray:
    """``nodes`` with the midpoints of their cells and of the top cell (up to 0) added.

    The finer of two grids of a Richardson pair takes these where the coarser
    takes ``nodes``, so that the cells the profile needs are halved too.
    """
    if nodes.size == 0:
        return nodes
    top = np.append(nodes, 0.0)
    return np.unique(np.concatenate([nodes, 0.5 * (top[1:] + top[:-1])]))


def integration_grid(z_b: NDArray, ell: NDArray, n: int, extra: NDArray | None = None) -> NDArray:
    """Geometric grids from ``z_b`` (row 0) up to 0 (last row), one column per ``z_b``.

    Shape (n + 1 + len(extra), m): ``extra`` levels (clipped to ``z_b``; a
    clipped level makes a zero-length step) are merged into every column.
    """
    gamma = np.log1p(np.abs(z_b) / ell)
    t = np.linspace(1.0, 0.0, n + 1)[:, None]
    with np.errstate(invalid="ignore"):
        z = z_b * np.expm1(gamma * t) / np.expm1(gamma)
    z[0] = z_b
    z[-1] = 0.0
    if extra is not None and extra.size:
        more = np.maximum(extra[:, None], z_b[None, :])
        z = np.sort(np.concatenate([z, more], axis=0), axis=0)
    return z


def nodes_above(nodes: NDArray, column: WaterColumn) -> NDArray:
    """The levels of ``nodes`` inside the column (above the bed)."""
    return nodes[nodes > column.bed]


def bottom_level(k: NDArray, column: WaterColumn) -> NDArray:
    return column.start_level(-DEPTH_FACTOR / k)
