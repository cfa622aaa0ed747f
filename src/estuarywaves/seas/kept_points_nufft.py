r"""Type-1 non-uniform FFT of fixed points with real output, for many strength vectors.

The synthesis of an ensemble evaluates, for every realisation, the real parts

.. math::

    ζ(n) = \operatorname{Re} \sum_p s_p\, e^{-i k_n x_p},\qquad k_n = n − ⌊N/2⌋,\quad
    n = 0 … N−1,

at the same points ``x_p ∈ [−π, π)`` with new strengths ``s_p``.  This module
does it as a type-1 NUFFT (Dutt & Rokhlin 1993; the "exponential of
semicircle" kernel of FINUFFT, Barnett, Magland & af Klinteberg 2019): spread
the strengths onto a fine periodic grid of ``n_f ≥ σN`` points with the kernel
``φ(z) = exp(β(√(1−z²) − 1))``, ``|z| ≤ 1``, of width ``w`` grid points, take
one FFT, and divide mode ``k`` by the kernel's Fourier transform ``φ̂(k)``.
Because the points do not change, the kernel values of every point
(``w`` per point) are computed once and kept; a realisation costs the
spreading (``w`` multiply-adds per point), one FFT and the division.

Real output comes from a Hermitian grid: each strength is spread at ``x_p``
as ``s_p/2`` and at ``−x_p`` as ``s̄_p/2``, so that the FFT of the grid is the
real part.  Two real outputs share one complex FFT, the second spread with
``i s/2`` and ``i s̄/2``: its real part lands in the imaginary part of the FFT.
The linear and the second-order elevation of a realisation therefore cost one
FFT together.

The kernel parameters follow FINUFFT's rule for an upsampling factor
``σ = 1.5``, with its margin of a factor 10 on the tolerance:
``w = ⌈ln(10/tol)/(π√(1 − 1/σ))⌉`` and ``β = 0.97 π w (1 − 1/(2σ))``; for
``tol = 1e-13`` that is ``w = 18`` and a fine grid of 1.5 N points (FINUFFT's
default ``σ = 2`` needs 2 N at ``w = 14``, and evaluates the kernel at every
execution).  The error is about ``tol · Σ|s_p|`` down to the floor that the
round-off of the FFT sets near 1e-13 (``docs/campaign.md``, "Accuracy of the
synthesis").  ``φ̂`` is
computed by Gauss–Legendre quadrature of ``∫ φ(2y/w) cos(2πky/n_f) dy`` over
the kernel's support.
"""

from __future__ import annotations

import functools

import numpy as np
import scipy.fft
from numba import njit
from numpy.typing import NDArray
from scipy.special import roots_legendre

__all__ = ["UPSAMPLING", "kernel_width", "kept_bytes", "RealTransform"]

#: Fine-grid upsampling factor σ.
UPSAMPLING = 1.5


def kernel_width(tol: float, sigma: float = UPSAMPLING) -> int:
    """Kernel width ``w`` (grid points) for the relative tolerance ``tol`` (FINUFFT's rule)."""
    if not 0.0 < tol < 1.0:
        raise ValueError(f"tolerance must be in (0, 1), got {tol}")
    return max(2, int(np.ceil(np.log(10.0 / tol) / (np.pi * np.sqrt(1.0 - 1.0 / sigma)))))


def kept_bytes(n_points: int, tol: float) -> int:
    """Memory of the kernel values :class:`RealTransform` keeps for ``n_points`` points, bytes."""
    return 8 * kernel_width(tol) * int(n_points)


def _smooth_size(n: int) -> int:
    """Smallest even ``m >= n`` with no prime factor above 5 (fast FFT lengths)."""
    m = max(2, int(n))
    while True:
        r = m
        for p in (2, 3, 5):
            while r % p == 0:
                r //= p
        if r == 1 and m % 2 == 0:
            return m
        m += 1


@njit(cache=True, nogil=True)
def _spread(grid, n_fine, width, c, start, weights, pre, ia, ib, conj_b, scale):
    """Add ``scale·s_p`` at ``x_p`` and ``scale·s̄_p`` at ``−x_p`` for ``s_p = pre_p c_a c_b``.

    ``ib[p] < 0``: no second factor (``s_p = pre_p c_a``); ``conj_b``: ``c̄_b``.
    The grid is padded by ``width + 1`` cells either side (folded by :func:`_fold`).
    """
    off = width + 1
    for p in range(start.size):
        v = pre[p] * c[ia[p]]
        b = ib[p]
        if b >= 0:
            cb = c[b]
            if conj_b[p]:
                cb = np.conj(cb)
            v = v * cb
        s = scale * v
        sm = scale * np.conj(v)
        j0 = start[p] + off
        jm = n_fine - start[p] + off
        for m in range(width):
            wt = weights[p, m]
            grid[j0 + m] += s * wt
            grid[jm - m] += sm * wt


@njit(cache=True, nogil=True)
def _fold(grid, n_fine, width, out):
    """The periodic fine grid from the padded one."""
    off = width + 1
    for j in range(n_fine):
        out[j] = grid[j + off]
    for j in range(off):
        out[n_fine - off + j] += grid[j]
    for j in range(n_fine + off, grid.size):
        out[j - off - n_fine] += grid[j]


@njit(cache=True, nogil=True)
def _deconvolve(modes, inverse, n, first, second):
    """``first`` and ``second``: real and imaginary parts of the modes ``k = −⌊n/2⌋ …``."""
    n_fine = modes.size
    h = n // 2
    for j in range(n):
        k = j - h
        if k < 0:
            k += n_fine
        v = modes[k]
        first[j] = v.real * inverse[j]
        second[j] = v.imag * inverse[j]


@functools.lru_cache(maxsize=8)
def _kernel_transform(n_modes: int, n_fine: int, width: int, beta: float) -> NDArray[np.float64]:
    """``φ̂(k)`` of the output modes, by Gauss–Legendre quadrature over ``|y| < w/2``; the
    same for every transform of a record length (kept for the next, read-only)."""
    q, wq = roots_legendre(4 * width + 40)
    y = 0.5 * width * q
    phi = np.exp(beta * (np.sqrt(1.0 - q * q) - 1.0)) * wq * (0.5 * width)
    h = n_modes // 2
    k = np.arange(max(h, n_modes - 1 - h) + 1)
    half = np.cos((2.0 * np.pi / n_fine) * np.outer(k, y)) @ phi
    out = half[np.abs(np.arange(n_modes) - h)]
    out.flags.writeable = False
    return out


class _Points:
    """Start cells and kernel values of a fixed point set, sorted by cell."""

    def __init__(self, x: NDArray, ia: NDArray, ib: NDArray, conj_b: NDArray, n_fine: int,
                 width: int, beta: float) -> None:
        u = np.mod(np.asarray(x, dtype=float), 2.0 * np.pi) * (n_fine / (2.0 * np.pi))
        u = np.where(u >= n_fine, u - n_fine, u)
        start = np.ceil(u - 0.5 * width).astype(np.int64)
        order = np.argsort(start, kind="stable")
        self.order = order
        self.start = np.ascontiguousarray(start[order])
        z = 2.0 * ((self.start[:, None] + np.arange(width)[None, :]) - u[order][:, None]) / width
        inside = np.abs(z) < 1.0
        root = np.sqrt(np.where(inside, 1.0 - z * z, 0.0))
        self.weights = np.ascontiguousarray(np.where(inside, np.exp(beta * (root - 1.0)), 0.0))
        self.ia = np.ascontiguousarray(np.asarray(ia, dtype=np.int64)[order])
        self.ib = np.ascontiguousarray(np.asarray(ib, dtype=np.int64)[order])
        self.conj_b = np.ascontiguousarray(np.asarray(conj_b, dtype=np.bool_)[order])


class RealTransform:
    """``Re Σ_p s_p e^{−i k x_p}`` at ``k = −⌊N/2⌋ … N−1−⌊N/2⌋`` for two fixed point sets.

    Each set's strengths are products of the entries of one complex vector
    ``c``: ``s_p = pre_p c_{a_p}`` or ``s_p = pre_p c_{a_p} c_{b_p}`` (``c̄_{b_p}``
    where ``conj_b``), so that a realisation passes only ``c``.

    Parameters
    ----------
    n_modes : int
        Number of output modes ``N``.
    sets : sequence of (x, ia, ib, conj_b)
        At most two point sets: points ``x`` (rad, any real values; used mod
        2π), the factor indices ``ia``, ``ib`` (``ib < 0``: one factor) and
        the conjugation flags, each shape (M,).
    tol : float
        Requested relative tolerance (error about ``tol · Σ|s_p|``).

    Notes
    -----
    Memory: ``8 w`` bytes per point for the kernel values.
    """

    def __init__(self, n_modes: int, sets, tol: float) -> None:
        self.n_modes = int(n_modes)
        if self.n_modes < 1:
            raise ValueError(f"RealTransform: n_modes must be >= 1, got {n_modes}")
        if not 1 <= len(sets) <= 2:
            raise ValueError("RealTransform: one or two point sets")
        self.width = kernel_width(tol)
        sigma = UPSAMPLING
        self.n_fine = _smooth_size(max(int(np.ceil(sigma * self.n_modes)), 2 * self.width + 4))
        self.beta = 0.97 * np.pi * self.width * (1.0 - 1.0 / (2.0 * sigma))
        self.sets = [_Points(x, ia, ib, cb, self.n_fine, self.width, self.beta)
                     for x, ia, ib, cb in sets]
        self._inverse = 1.0 / self._kernel_transform()
        self._grid = np.zeros(self.n_fine + 2 * (self.width + 1), dtype=complex)

    def _kernel_transform(self) -> NDArray[np.float64]:
        """``φ̂(k)`` of the output modes (:func:`_kernel_transform`)."""
        return _kernel_transform(self.n_modes, self.n_fine, self.width, self.beta)

    def sorted_order(self, which: int) -> NDArray[np.intp]:
        """The permutation from the given points to the stored order of set ``which``."""
        return self.sets[which].order

    def execute(self, c: NDArray[np.complex128], pres) -> tuple[NDArray, NDArray | None]:
        """The real outputs of the sets, each shape (N,) (None for an absent second set).

        ``pres``: per set, the factors ``pre_p`` in the stored (sorted) order;
        a set whose entry is None is skipped (its output is None).
        """
        grid = self._grid
        grid[:] = 0.0
        c = np.ascontiguousarray(c, dtype=complex)
        used = []
        for which, (pts, pre) in enumerate(zip(self.sets, pres, strict=False)):
            if pre is None:
                continue
            scale = 0.5 if not used else 0.5j
            _spread(grid, self.n_fine, self.width, c, pts.start, pts.weights,
                    np.ascontiguousarray(pre, dtype=complex), pts.ia, pts.ib, pts.conj_b, scale)
            used.append(which)
        fine = np.empty(self.n_fine, dtype=complex)
        _fold(grid, self.n_fine, self.width, fine)
        modes = scipy.fft.fft(fine, overwrite_x=True, workers=1)
        first = np.empty(self.n_modes)
        second = np.empty(self.n_modes)
        _deconvolve(modes, self._inverse, self.n_modes, first, second)
        out: list[NDArray | None] = [None, None]
        for slot, which in enumerate(used):
            out[which] = first if slot == 0 else second
        return out[0], out[1]
