r"""Unbiased line-sampling estimates of second-order tails, on common random numbers.

The reference against which the saddlepoint tails of
:mod:`estuarywaves.theory.exact_tails` are checked.  With ``X = ζ/σ`` and
``Y = ζ_t/σ`` the quadratic forms of :mod:`estuarywaves.theory.quadratic_sea`
in the components' standard normals ``z``, split ``z = r e + z_⊥`` along the
unit vector ``e = β/|β|`` of the linear part of ``X`` (Koutsourelakis et al.
2004; the linear direction dominates a weakly nonlinear sea).  Given
``z_⊥``, ``X(r) = a r² + b r + c`` is a quadratic in one standard normal
``r`` with ``a = eᵀPe``, ``b = |β| + 2eᵀPz_⊥``, ``c = z_⊥ᵀPz_⊥``, so that

* ``P(X > x | z_⊥)`` is the normal measure of ``{r : X(r) > x}`` (between or
  outside the two roots), and
* the Rice integrand ``E[Y⁺ δ(X − x) | z_⊥] = Σ_roots φ(r) Y(r)⁺ / |X'(r)|``,

both in closed form.  Their means over draws of ``z`` are unbiased for
``P(ζ > xσ)`` and ``ν⁺(xσ)``, with the sample standard error.  Every sea
state is given the same draws of ``z`` (common random numbers: the same
amplitudes and phases component by component), so that the ratio of two
crest probabilities carries far less noise than either.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import special, stats

from estuarywaves.theory.quadratic_sea import SeaQuadraticForm

__all__ = ["LineSampling", "line_sampling"]


@dataclass(frozen=True)
class LineSampling:
    """Line-sampling estimates for several sea states on the same draws.

    Attributes
    ----------
    levels : ndarray, shape (L,)
        Levels, in units of each sea state's ``Hs = 4σ``.
    elevation, elevation_se : ndarray, shape (S, L)
        ``P(ζ > x·Hs)`` and its standard error, per sea state.
    upcrossing_rate, upcrossing_se : ndarray, shape (S, L)
        ``ν⁺(x·Hs)`` (1/s) and its standard error.
    zero_upcrossing_rate : ndarray, shape (S,)
        ``ν⁺(0)``, 1/s.
    samples : int
        Draws of ``z``.
    """

    levels: NDArray[np.float64]
    elevation: NDArray[np.float64]
    elevation_se: NDArray[np.float64]
    upcrossing_rate: NDArray[np.float64]
    upcrossing_se: NDArray[np.float64]
    zero_upcrossing_rate: NDArray[np.float64]
    samples: int
    _sums: NDArray[np.float64]  # (S, L + 1, ) sums of the rate terms, level 0 first
    _cross: NDArray[np.float64]  # (S·(L+1), S·(L+1)) sums of products

    @property
    def crest(self) -> NDArray[np.float64]:
        """``ν⁺(x·Hs)/ν⁺(0)``, shape (S, L)."""
        return self.upcrossing_rate / self.zero_upcrossing_rate[:, None]

    def crest_se(self, i: int, level: int) -> float:
        """Standard error of ``crest[i, level]`` (delta method on the joint means)."""
        n_levels = self.levels.size + 1
        idx = [i * n_levels + level + 1, i * n_levels]
        n = self.samples
        means = self._sums.ravel()[idx] / n
        cov = (self._cross[np.ix_(idx, idx)] / n - np.outer(means, means)) / (n - 1)
        grad = np.array([1.0, -1.0]) / means
        return float(means[0] / means[1] * np.sqrt(max(grad @ cov @ grad, 0.0)))

    def crest_ratio(self, i: int, j: int, level: int, confidence: float = 0.95,
                    ) -> tuple[float, float, float]:
        """Ratio of the crest exceedance of sea state ``i`` to that of ``j`` at ``levels[level]``.

        ``Q_i/Q_j = ν_i(h) ν_j(0) / (ν_i(0) ν_j(h))`` from the sample means, with
        a delta-method interval on the log ratio from the joint covariance of
        the four means (common random numbers make it narrow).

        Returns
        -------
        (ratio, lo, hi)
        """
        n_levels = self.levels.size + 1
        idx = [i * n_levels + level + 1, j * n_levels, i * n_levels, j * n_levels + level + 1]
        sign = np.array([1.0, 1.0, -1.0, -1.0])
        n = self.samples
        means = self._sums.ravel()[idx] / n
        cov = (self._cross[np.ix_(idx, idx)] / n - np.outer(means, means)) / (n - 1)
        grad = sign / means
        log_ratio = float(sign @ np.log(means))
        se = float(np.sqrt(max(grad @ cov @ grad, 0.0)))
        z = stats.norm.ppf(0.5 + 0.5 * confidence)
        return np.exp(log_ratio), np.exp(log_ratio - z * se), np.exp(log_ratio + z * se)


def _batch_terms(form_parts, z: NDArray, x: NDArray) -> tuple[NDArray, NDArray]:
    """Conditional exceedance and Rice terms of one sea state for draws ``z`` (B, 2N)."""
    beta_norm, e, p, gamma, r, a, ye, ree = form_parts
    zp = z - np.outer(z @ e, e)
    pz, rz = zp @ p, zp @ r
    b = beta_norm + 2.0 * (pz @ e)
    c = np.sum(pz * zp, 1)
    y0 = zp @ gamma + np.sum(rz * zp, 1)
    y1 = ye + 2.0 * (rz @ e)
    exceed = np.empty((z.shape[0], x.size))
    rate = np.zeros((z.shape[0], x.size))
    for k, level in enumerate(x):
        disc = b * b - 4.0 * a * (c - level)
        real = disc > 0
        sq = np.sqrt(np.where(real, disc, 0.0))
        if a != 0.0:
            r1, r2 = (-b - sq) / (2.0 * a), (-b + sq) / (2.0 * a)
            lo, hi = np.minimum(r1, r2), np.maximum(r1, r2)
            if a > 0:  # X > x outside the roots
                exceed[:, k] = np.where(real, special.ndtr(lo) + special.ndtr(-hi), 1.0)
            else:  # X > x between them
                exceed[:, k] = np.where(real, special.ndtr(hi) - special.ndtr(lo), 0.0)
            roots = (r1, r2)
        else:
            root = (level - c) / b
            exceed[:, k] = np.where(b > 0, special.ndtr(-root), special.ndtr(root))
            roots, real = (root,), np.ones(z.shape[0], bool)
        for root in roots:
            y = y0 + root * y1 + root * root * ree
            slope = np.abs(2.0 * a * root + b)
            with np.errstate(divide="ignore", invalid="ignore"):
                density = np.exp(-0.5 * root * root) / np.sqrt(2.0 * np.pi)
                term = density * np.maximum(y, 0.0) / slope
            rate[:, k] += np.where(real & np.isfinite(term), term, 0.0)
    return exceed, rate


def line_sampling(
    forms: list[SeaQuadraticForm], levels: ArrayLike, *, samples: int = 20000, seed: int = 0,
    batch: int = 4096,
) -> LineSampling:
    """Line-sampling estimates of the tails of sea states on common random numbers.

    Parameters
    ----------
    forms : list of SeaQuadraticForm
        The sea states (:func:`~estuarywaves.theory.quadratic_sea.sea_quadratic_form`),
        all with the same number of components.
    levels : array_like, shape (L,)
        Levels in units of each sea state's ``Hs = 4σ``.
    samples : int
        Draws of ``z`` (the standard error falls as ``samples^{-1/2}``).
    seed : int
        Batch ``b`` draws from ``SeedSequence(seed, spawn_key=(b,))``, so the
        estimates do not depend on how the draws are split.
    batch : int
        Draws per batch (memory ``batch × 2N`` floats per sea state).

    Returns
    -------
    LineSampling
    """
    if not forms:
        raise ValueError("line_sampling: give at least one sea state")
    size = forms[0].size
    if any(f.size != size for f in forms):
        raise ValueError("line_sampling: common random numbers need the same number of components")
    if int(samples) < 2:
        raise ValueError(f"line_sampling: samples must be >= 2, got {samples}")
    x = np.atleast_1d(np.asarray(levels, dtype=float))
    levels_sigma = np.concatenate([[0.0], 4.0 * x])
    parts = []
    for f in forms:
        beta, p, gamma, r = f.real_form()
        beta_norm = float(np.linalg.norm(beta))
        e = beta / beta_norm
        parts.append((beta_norm, e, p, gamma, r, float(e @ p @ e), float(gamma @ e),
                      float(e @ r @ e)))
    n_s, n_l = len(forms), levels_sigma.size
    sums_e = np.zeros((n_s, n_l))
    sq_e = np.zeros((n_s, n_l))
    sums = np.zeros(n_s * n_l)
    cross = np.zeros((n_s * n_l, n_s * n_l))
    done, index = 0, 0
    while done < samples:
        m = min(int(batch), int(samples) - done)
        rng = np.random.default_rng(np.random.SeedSequence(int(seed), spawn_key=(index,)))
        z = rng.standard_normal((m, size))
        terms = []
        for s, part in enumerate(parts):
            exceed, rate = _batch_terms(part, z, levels_sigma)
            sums_e[s] += exceed.sum(0)
            sq_e[s] += (exceed**2).sum(0)
            terms.append(rate)
        t = np.concatenate(terms, axis=1)
        sums += t.sum(0)
        cross += t.T @ t
        done += m
        index += 1
    n = float(samples)
    mean_e = sums_e / n
    se_e = np.sqrt(np.maximum(sq_e / n - mean_e**2, 0.0) / (n - 1))
    mean_r = (sums / n).reshape(n_s, n_l)
    se_r = np.sqrt(np.maximum(np.diag(cross) / n - (sums / n) ** 2, 0.0) / (n - 1)).reshape(
        n_s, n_l)
    return LineSampling(levels=x, elevation=mean_e[:, 1:], elevation_se=se_e[:, 1:],
                        upcrossing_rate=mean_r[:, 1:], upcrossing_se=se_r[:, 1:],
                        zero_upcrossing_rate=mean_r[:, 0], samples=int(samples),
                        _sums=sums.reshape(n_s, n_l), _cross=cross)
