r"""Is a block of an elevation record a sea?  Plausibility tests of whole blocks.

The sample tests of :mod:`estuarywaves.records.qc` remove spikes, flat
runs and jumps.  What they pass may still not be the surface: a buoy that
dips, snags its mooring or loses its GPS fix writes excursions of several
samples that are smooth enough to pass a spike test.  A block is marked
*suspect* when it fails one of these tests, each with its reason and count;
nothing is removed or filled, and suspect blocks stay in the block tables.

``trough``
    an *isolated* trough (the lowest elevation between a zero down-crossing
    and the next up-crossing) deeper than ``trough_limit · Hs`` (default 1.5).
    Troughs of a linear sea are Rayleigh distributed (Longuet-Higgins 1952):
    ``P(trough > x Hs) = exp(−8x²)``, ``1.5·10⁻⁸`` per wave at 1.5 Hs, and
    second-order bound waves make troughs *shallower* (Tayfun 1980), so the
    linear value is an upper bound.  An extreme of a Gaussian sea is, on
    average, the centre of a wave group shaped like the autocorrelation
    function (Lindgren 1970; Boccotti 1983; the NewWave of Tromans, Anaturk &
    Hagemeijer 1991): a deep trough of depth ``d`` lies between crests of
    about ``0.6 d`` to ``0.75 d`` for wind-sea spectra (and the troughs beside
    a real extreme crest are deep).  A trough counts only where the highest
    elevation within one peak period either side is below ``isolation · d``
    (default 0.4): a dip of the buoy, not the trough of a group.
``crest``
    a crest higher than ``crest_limit · Hs`` (default 3.0).  The limit is
    asymmetric on purpose: second order raises crests, and the crests of
    2 to 2.5 Hs that a record may hold are what the toolkit studies, so
    only crests beyond any recorded sea are suspect.
``excursion``
    a run of samples below the block's median by more than
    ``excursion_sigma`` (default 6) robust standard deviations
    (``1.4826 MAD`` of the block, which a few excursions do not inflate),
    isolated as a trough is, or above it by more than twice as many.  This
    is QARTOD's "mean ± N standard deviations" test of wave displacement
    records (U.S. IOOS, *Manual for Real-Time Quality Control of In-situ
    Surface Wave Data*), on a robust scale and with the asymmetry of a
    second-order sea; it counts excursions of any length, not only one- or
    two-sample spikes.  A
    Gaussian sample is 6σ below its mean with probability ``10⁻⁹``.
``acceleration``
    more than ``acceleration_share`` (default 10⁻³) of the block's samples
    with ``|Δ²η|/Δt² > acceleration_limit · g`` (default 1).  The crest of a
    limiting Stokes wave accelerates downward at ``g/2`` (Longuet-Higgins
    1963), the critical second difference ``g Δt²/2`` of WAFO's
    ``findoutliers`` (Brodtkorb et al. 2000); QARTOD's wave-data manual
    (U.S. IOOS) lists an acceleration limit among its tests of displacement
    records, the limit left to the operator.  A second-order sea that steep
    with its sum harmonics passes ``g/2`` at some crests, so the default is
    twice that limit: only motions that no wave makes are counted.
``kurtosis``
    the kurtosis of the block with its most extreme wave group left out
    (two peak periods either side of the largest ``|η|``) above
    ``3 + 24 μ² + kurtosis_margin + 4 SE(λ₄)`` with ``μ = k_p σ``.
    Second-order theory gives an excess kurtosis of about ``24 μ²`` (Tayfun &
    Fedele 2007, with ``λ₃ ≈ 3μ``); the margin (default 1) covers third-order
    (quasi-resonant) effects, whose excess kurtosis stays below about 1 even
    in long-crested tank seas (Janssen 2003).  One group is left out because a
    single real extreme crest raises its block's kurtosis far by itself;
    several implausible excursions do not go away with one group.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray

from estuarywaves.records.qc import runs_of

__all__ = ["PlausibilityOptions", "Plausibility", "block_plausibility", "PLAUSIBILITY_TESTS",
           "troughs"]

#: The tests, in the order they are reported.
PLAUSIBILITY_TESTS = ("trough", "crest", "excursion", "acceleration", "kurtosis")


@dataclass(frozen=True)
class PlausibilityOptions:
    """Thresholds of :func:`block_plausibility` (module docstring)."""

    trough_limit: float = 1.5
    isolation: float = 0.4
    crest_limit: float = 3.0
    excursion_sigma: float = 6.0
    acceleration_limit: float = 1.0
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
    return np.asarray([d for _, d in _trough_minima(np.asarray(x, dtype=float))])


def _isolated(s: NDArray, i: int, depth: float, window: int, isolation: float) -> bool:
    """True if no elevation within ``window`` samples of ``i`` reaches ``isolation · depth``."""
    a, b = max(0, i - window), min(s.size, i + window + 1)
    return float(s[a:b].max()) < isolation * depth


def _trough_minima(s: NDArray) -> list[tuple[int, float]]:
    """``(index, depth)`` of each trough of a zero-mean run (as :func:`troughs`)."""
    neg = np.signbit(s)
    down = np.flatnonzero(~neg[:-1] & neg[1:]) + 1
    up = np.flatnonzero(neg[:-1] & ~neg[1:]) + 1
    out = []
    for a in down:
        j = np.searchsorted(up, a)
        if j < up.size:
            i = a + int(np.argmin(s[a:up[j]]))
            out.append((i, -float(s[i])))
    return out


def _without_largest_group(segments: list[NDArray], width: int) -> NDArray:
    """The block's samples with ``width`` samples either side of its largest ``|η|`` left out."""
    best = max(range(len(segments)), key=lambda j: float(np.abs(segments[j]).max()))
    out = []
    for j, s in enumerate(segments):
        if j == best:
            i = int(np.argmax(np.abs(s)))
            s = np.concatenate([s[:max(0, i - width)], s[i + width + 1:]])
        out.append(s)
    return np.concatenate(out)


def block_plausibility(
    segments: list[NDArray], fs: float, hs: float, crests: ArrayLike, kurtosis: float,
    kurtosis_se: float, *, kp: float | None = None, tp: float | None = None,
    options: PlausibilityOptions | None = None,
) -> Plausibility:
    """The plausibility tests of the module docstring on one block.

    Parameters
    ----------
    segments, fs
        The block's good runs (m, its mean removed) and the sample rate (Hz), as
        :func:`estuarywaves.records.block_statistics.block_segments` gives them.
    hs : float
        The block's ``4σ``, m.
    crests : array_like
        The block's zero up-crossing crests, m.
    kurtosis, kurtosis_se : float
        The block's ``λ₄`` and its standard error.
    kp : float, optional
        Peak wavenumber, rad/m (no kurtosis test without it).
    tp : float, optional
        Peak period, s (default ``2π sqrt(1/(g k_p))``, else 10 s): the window of
        the isolation and of the left-out group.
    options : PlausibilityOptions, optional
    """
    o = options or PlausibilityOptions()
    out = Plausibility()
    if tp is None:
        tp = 2 * np.pi / np.sqrt(o.g * kp) if kp is not None and kp > 0 else 10.0
    window = max(2, int(round(tp * fs)))
    allz = np.concatenate(segments) if segments else np.empty(0)
    deep = [(s, i, d) for s in segments for i, d in _trough_minima(s)
            if d > o.trough_limit * hs]
    lone = [d for s, i, d in deep if _isolated(s, i, d, window, o.isolation)]
    n_cr = int(np.sum(np.asarray(crests, dtype=float) > o.crest_limit * hs))
    out.counts.update(trough=len(lone), crest=n_cr)
    if lone:
        out.reasons.append(f"{len(lone)} isolated trough(s) deeper than {o.trough_limit:g} Hs "
                           f"(deepest {max(lone) / hs:.2f} Hs)")
    if n_cr:
        out.reasons.append(f"{n_cr} crest(s) higher than {o.crest_limit:g} Hs")
    med = float(np.median(allz)) if allz.size else 0.0
    scale = 1.4826 * float(np.median(np.abs(allz - med))) if allz.size else 0.0
    n_exc, longest = 0, 0
    for s in segments:
        d = s - med
        for a, b in runs_of(d < -o.excursion_sigma * scale):
            i = a + int(np.argmin(d[a:b]))
            if _isolated(d, i, -float(d[i]), window, o.isolation):
                n_exc += 1
                longest = max(longest, int(b - a))
        high = runs_of(d > 2.0 * o.excursion_sigma * scale)
        n_exc += len(high)
        if len(high):
            longest = max(longest, int((high[:, 1] - high[:, 0]).max()))
    out.counts["excursion"] = n_exc
    if n_exc:
        out.reasons.append(f"{n_exc} excursion(s) beyond {o.excursion_sigma:g} robust σ below "
                           f"(isolated) or {2 * o.excursion_sigma:g} above the median (longest "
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
    if kp is not None and np.isfinite(kp) and allz.size > 4 * window:
        mu = kp * hs / 4.0
        rest = _without_largest_group(segments, 2 * window)
        rest = rest - rest.mean()
        k_rest = float(np.mean(rest**4) / np.mean(rest**2) ** 2)
        allowed = 3.0 + 24.0 * mu**2 + o.kurtosis_margin + 4.0 * (
            kurtosis_se if np.isfinite(kurtosis_se) else 0.0)
        if k_rest > allowed:
            out.counts["kurtosis"] = 1
            out.reasons.append(f"kurtosis {k_rest:.2f} without the largest group (with it "
                               f"{kurtosis:.2f}) above the {allowed:.2f} the steepness "
                               f"k_p σ = {mu:.3f} allows")
    return out
