r"""Is a block of an elevation record a sea?  Plausibility tests of whole blocks.

The sample tests of :mod:`estuarywaves.seas.record_qc` remove spikes, flat
runs and jumps.  What they pass may still not be the surface: a buoy that
dips, snags its mooring or loses its GPS fix writes excursions of several
samples that are smooth enough to pass a spike test.  A block is marked
*suspect* when it fails one of these tests, each with its reason and count;
nothing is removed or filled, and suspect blocks stay in the block tables.

``trough``
    a trough (the lowest elevation between a zero down-crossing and the next
    up-crossing) deeper than ``trough_limit · Hs`` (default 1.5).  Troughs of a
    linear sea are Rayleigh distributed (Longuet-Higgins 1952):
    ``P(trough > x Hs) = exp(−8x²)``, ``1.5·10⁻⁸`` per wave at 1.5 Hs, and
    second-order bound waves make troughs *shallower* (Tayfun 1980), so the
    linear value is an upper bound.
``crest``
    a crest higher than ``crest_limit · Hs`` (default 3.0).  The limit is
    asymmetric on purpose: second order raises crests, and the crests of
    2 to 2.5 Hs that a record may hold are what the toolkit studies, so
    only crests beyond any recorded sea are suspect.
``excursion``
    a run of samples below the block's median by more than
    ``excursion_sigma`` (default 6) robust standard deviations
    (``1.4826 MAD`` of the block, which a few excursions do not inflate), or
    above it by more than twice as many.  This is QARTOD's "mean ± N standard
    deviations" test of wave displacement records (U.S. IOOS, *Manual for
    Real-Time Quality Control of In-situ Surface Wave Data*), on a robust
    scale and with the asymmetry of a second-order sea; it counts
    excursions of any length, not only one- or two-sample spikes.  A
    Gaussian sample is 6σ below its mean with probability ``10⁻⁹``.
``acceleration``
    more than ``acceleration_share`` (default 10⁻³) of the block's samples
    with ``|Δ²η|/Δt² > acceleration_limit · g`` (default 1/2): the limit of
    WAFO's ``findoutliers`` (its default critical second difference is
    ``g Δt²/2``; Brodtkorb et al. 2000) and the downward acceleration of a
    limiting Stokes crest.
``kurtosis``
    a kurtosis ``λ₄ > 3 + 24 μ² + kurtosis_margin + 4 SE(λ₄)`` with
    ``μ = k_p σ``: second-order theory gives an excess kurtosis of about
    ``24 μ²`` (Tayfun & Fedele 2007, with ``λ₃ ≈ 3μ``); the margin (default 1)
    covers third-order (quasi-resonant) effects, whose excess kurtosis stays
    below about 1 even in long-crested tank seas (Janssen 2003).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray

from estuarywaves.seas.record_qc import runs_of

__all__ = ["PlausibilityOptions", "Plausibility", "block_plausibility", "PLAUSIBILITY_TESTS",
           "troughs"]

#: The tests, in the order they are reported.
PLAUSIBILITY_TESTS = ("trough", "crest", "excursion", "acceleration", "kurtosis")


@dataclass(frozen=True)
class PlausibilityOptions:
    """Thresholds of :func:`block_plausibility` (module docstring)."""

    trough_limit: float = 1.5
    crest_limit: float = 3.0
    excursion_sigma: float = 6.0
    acceleration_limit: float = 0.5
    acceleration_share: float = 1e-3
    kurtosis_margin: float = 1.0
    g: float = 9.81


@dataclass
class Plausibility:
    """Result of :func:`block_plausibility`: counts per test and the reason of a failure."""

    counts: dict[str, int] = field(default_factory=dict)
    reasons: list[str] = field(default_factory=list)

    @property
    def suspect(self) -> bool:
        """True when a test failed."""
        return bool(self.reasons)

    @property
    def reason(self) -> str:
        """The failures, ``"; "``-joined (``""`` when none)."""
        return "; ".join(self.reasons)


def troughs(x: ArrayLike) -> NDArray[np.float64]:
    """Depths (> 0, m) of the troughs of a zero-mean run: ``−min`` between a zero
    down-crossing and the next up-crossing."""
    z = np.asarray(x, dtype=float)
    s = np.signbit(z)
    down = np.flatnonzero(~s[:-1] & s[1:]) + 1
    up = np.flatnonzero(s[:-1] & ~s[1:]) + 1
    out = []
    for a in down:
        j = np.searchsorted(up, a)
        if j < up.size:
            out.append(-float(z[a:up[j]].min()))
    return np.asarray(out)


def block_plausibility(
    segments: list[NDArray], fs: float, hs: float, crests: ArrayLike, kurtosis: float,
    kurtosis_se: float, kp: float | None = None, options: PlausibilityOptions | None = None,
) -> Plausibility:
    """The plausibility tests of the module docstring on one block.

    Parameters
    ----------
    segments : list of ndarray
        The block's good runs, m, with the block's mean removed.
    fs : float
        Sample rate, Hz.
    hs : float
        The block's ``4σ``, m.
    crests : array_like
        The block's zero up-crossing crests, m.
    kurtosis, kurtosis_se : float
        The block's ``λ₄`` and its standard error.
    kp : float, optional
        Peak wavenumber, rad/m (no kurtosis test without it).
    options : PlausibilityOptions, optional
    """
    o = options or PlausibilityOptions()
    out = Plausibility()
    allz = np.concatenate(segments) if segments else np.empty(0)
    tr = np.concatenate([troughs(s) for s in segments]) if segments else np.empty(0)
    n_tr = int(np.sum(tr > o.trough_limit * hs))
    n_cr = int(np.sum(np.asarray(crests, dtype=float) > o.crest_limit * hs))
    out.counts.update(trough=n_tr, crest=n_cr)
    if n_tr:
        out.reasons.append(f"{n_tr} trough(s) deeper than {o.trough_limit:g} Hs "
                           f"(deepest {tr.max() / hs:.2f} Hs)")
    if n_cr:
        out.reasons.append(f"{n_cr} crest(s) higher than {o.crest_limit:g} Hs")
    med = float(np.median(allz)) if allz.size else 0.0
    scale = 1.4826 * float(np.median(np.abs(allz - med))) if allz.size else 0.0
    n_exc, longest = 0, 0
    for s in segments:
        d = s - med
        bad = (d < -o.excursion_sigma * scale) | (d > 2.0 * o.excursion_sigma * scale)
        r = runs_of(bad)
        n_exc += len(r)
        if len(r):
            longest = max(longest, int((r[:, 1] - r[:, 0]).max()))
    out.counts["excursion"] = n_exc
    if n_exc:
        out.reasons.append(f"{n_exc} excursion(s) beyond {o.excursion_sigma:g} robust σ below "
                           f"or {2 * o.excursion_sigma:g} above the median (longest "
                           f"{longest} samples, {longest / fs:.1f} s)")
    limit = o.acceleration_limit * o.g
    n_acc = sum(int(np.sum(np.abs(np.diff(s, 2)) * fs**2 > limit)) for s in segments
                if s.size > 2)
    out.counts["acceleration"] = n_acc
    if allz.size and n_acc > o.acceleration_share * allz.size:
        out.reasons.append(f"{n_acc} sample(s) accelerate faster than "
                           f"{o.acceleration_limit:g} g (more than "
                           f"{o.acceleration_share:.1%} of the block)")
    out.counts["kurtosis"] = 0
    if kp is not None and np.isfinite(kp) and np.isfinite(kurtosis):
        mu = kp * hs / 4.0
        allowed = 3.0 + 24.0 * mu**2 + o.kurtosis_margin + 4.0 * (
            kurtosis_se if np.isfinite(kurtosis_se) else 0.0)
        if kurtosis > allowed:
            out.counts["kurtosis"] = 1
            out.reasons.append(f"kurtosis {kurtosis:.2f} above the {allowed:.2f} the "
                               f"steepness k_p σ = {mu:.3f} allows")
    return out
