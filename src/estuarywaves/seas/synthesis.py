"""Exact synthesis of linear and second-order elevation time series at x = 0.

For components ``i = 1..N`` with amplitudes ``a_i``, phases ``θ_i`` and
angular frequencies ``ω_i`` (``ψ_i = −ω_i t + θ_i`` at x = 0)::

    ζ₁(t) = Σ_i a_i cos ψ_i
    ζ₂(t) = Σ_i Σ_j a_i a_j [A⁺_ij cos(ψ_i + ψ_j) + A⁻_ij cos(ψ_i − ψ_j)]

with real symmetric kernels ``A⁺``, ``A⁻`` (diagonal of ``A⁻`` ignored).  With
``c_i = a_i e^{iθ_i}`` the double sum is a sum of ``N(N+1)/2`` sum-frequency
and ``N(N−1)/2`` difference-frequency exponentials::

    ζ₂(t) = Re Σ_{i≤j} w_ij A⁺_ij c_i c_j e^{−i(ω_i+ω_j)t}
          + Re Σ_{i<j} 2 A⁻_ij c_i c̄_j e^{−i(ω_i−ω_j)t},      w_ii = 1, w_ij = 2.

Two evaluations are provided:

* :func:`elevation_direct` — the reference: at every time step the two
  quadratic forms ``Re(uᵀA⁺u) + uᴴA⁻u`` with ``u_i = c_i e^{−iω_i t}``
  (matrix products on BLAS, ``O(N² N_t)``).
* :class:`Synthesizer` — production: on a uniform time grid
  ``t_n = t₀ + n Δt`` every exponential is ``e^{−i n x_p}`` with
  ``x_p = Ω_p Δt`` wrapped to ``[−π, π)`` (exact, because ``n`` is an
  integer), so the whole record, both orders, is one type-1 non-uniform FFT
  with real output (:class:`~estuarywaves.seas.kept_points_nufft.RealTransform`,
  requested relative tolerance 1e-13) of the ``N`` linear and ``N²`` pair
  strengths: ``O(N² + N_t log N_t)`` per realisation.  The points and their
  kernel values are set once per frequency set and grid and reused for every
  realisation.  The NUFFT error is bounded by about ``tol · Σ_p |s_p|``
  (:meth:`Synthesizer.error_bound`; its errors against the direct sum are in
  ``docs/campaign.md``, "Accuracy of the synthesis").  Point sets too large to keep their
  kernel values (:data:`PLAN_MEMORY`) and non-uniform times use FINUFFT
  (type 1 and type 3).  Records longer than :data:`TIME_BLOCK` samples are
  synthesised block by block, so that the transforms' memory does not grow
  with the record.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from estuarywaves.seas.finufft_plans import reachable_plan
from estuarywaves.seas.kept_points_nufft import RealTransform, kept_bytes

__all__ = [
    "NUFFT_TOLERANCE",
    "TIME_BLOCK",
    "PLAN_MEMORY",
    "check_components",
    "check_kernels",
    "elevation_direct",
    "Synthesizer",
    "uniform_step",
]

#: Requested relative tolerance of the non-uniform FFTs.
NUFFT_TOLERANCE = 1e-13
#: Longest stretch of samples one transform synthesises (:class:`Synthesizer`).
TIME_BLOCK = 1 << 21
#: Largest memory, bytes, of the kernel values kept for a uniform-grid transform
#: (8 bytes × kernel width × points); a larger point set is transformed by FINUFFT.
PLAN_MEMORY = 1 << 27


def check_components(
    omega: ArrayLike, amplitude: ArrayLike, phase: ArrayLike
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Validate component arrays (each shape (N,), finite; ``omega > 0``, ``amplitude >= 0``)."""
    omega = np.asarray(omega, dtype=float)
    amplitude = np.asarray(amplitude, dtype=float)
    phase = np.asarray(phase, dtype=float)
    if omega.ndim != 1 or amplitude.shape != omega.shape or phase.shape != omega.shape:
        raise ValueError(
            "components: omega, amplitude and phase must be 1-D of equal length, got shapes "
            f"{omega.shape}, {amplitude.shape}, {phase.shape}"
        )
    for name, arr in (("omega", omega), ("amplitude", amplitude), ("phase", phase)):
        if not np.all(np.isfinite(arr)):
            raise ValueError(f"components: {name} has NaN/inf values")
    if np.any(omega <= 0):
        raise ValueError("components: omega must be > 0")
    if np.any(amplitude < 0):
        raise ValueError("components: amplitude must be >= 0")
    return omega, amplitude, phase


def check_kernels(
    a_plus: ArrayLike, a_minus: ArrayLike, n: int
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Validate kernel matrices: real, finite, shape (n, n), symmetric."""
    out = []
    for name, a in (("A_plus", a_plus), ("A_minus", a_minus)):
        a = np.asarray(a)
        if np.iscomplexobj(a):
            raise ValueError(f"kernels: {name} must be real (signed amplitudes), got complex")
        a = a.astype(float)
        if a.shape != (n, n):
            raise ValueError(f"kernels: {name} must have shape ({n}, {n}), got {a.shape}")
        if not np.all(np.isfinite(a)):
            raise ValueError(f"kernels: {name} has NaN/inf entries")
        scale = max(float(np.max(np.abs(a))), 1e-300)
        if np.max(np.abs(a - a.T)) > 1e-10 * scale:
            raise ValueError(f"kernels: {name} must be symmetric")
        out.append(a)
    return out[0], out[1]


def uniform_step(t: NDArray[np.float64], rtol: float = 1e-12) -> float | None:
    """``Δt`` if ``t`` is an increasing uniform grid (to ``rtol`` of its span), else None."""
    if t.ndim != 1 or t.size < 2:
        return None
    dt = (t[-1] - t[0]) / (t.size - 1)
    if not dt > 0:
        return None
    grid = t[0] + dt * np.arange(t.size)
    span = max(abs(t[0]), abs(t[-1]), dt)
    if np.max(np.abs(grid - t)) <= rtol * span:
        return float(dt)
    return None


def elevation_direct(
    t: ArrayLike,
    omega: ArrayLike,
    amplitude: ArrayLike,
    phase: ArrayLike,
    a_plus: ArrayLike,
    a_minus: ArrayLike,
    block: int = 4096,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Reference synthesis by the direct double sum (two quadratic forms per time step).

    Parameters
    ----------
    t : array_like, shape (Nt,)
        Times, s.
    omega, amplitude, phase : array_like, shape (N,)
        Angular frequencies (rad/s), amplitudes (m), phases (rad).
    a_plus, a_minus : array_like, shape (N, N)
        Second-order kernels, 1/m (real, symmetric; the diagonal of ``a_minus`` is ignored).
    block : int
        Time steps per BLAS block (memory ``16·block·N`` bytes).

    Returns
    -------
    zeta1, zeta2 : ndarray, shape (Nt,)
        Linear and second-order elevation, m.
    """
    omega, amplitude, phase = check_components(omega, amplitude, phase)
    a_plus, a_minus = check_kernels(a_plus, a_minus, omega.size)
    a_minus = a_minus.copy()
    np.fill_diagonal(a_minus, 0.0)
    t = np.asarray(t, dtype=float)
    c = amplitude * np.exp(1j * phase)
    z1 = np.empty(t.shape)
    z2 = np.empty(t.shape)
    ap = a_plus.astype(complex)
    am = a_minus.astype(complex)
    for s in range(0, t.size, block):
        u = c * np.exp(-1j * np.outer(t[s : s + block], omega))
        z1[s : s + block] = u.real.sum(axis=1)
        z2[s : s + block] = (
            np.einsum("ij,ij->i", u @ ap, u).real + np.einsum("ij,ij->i", u @ am, u.conj()).real
        )
    return z1, z2


class Synthesizer:
    """Fast exact synthesis for a fixed set of frequencies, kernels and times.

    Build once per sea state and time grid; call :meth:`__call__` for every
    realisation (amplitudes and phases).  Not picklable (it holds transform
    plans): build it inside each worker process.

    On a uniform grid both orders come from one type-1 NUFFT with real output
    (:class:`~estuarywaves.seas.kept_points_nufft.RealTransform`): the kernel values
    of the ``N + N²`` fixed points are computed once, so a realisation costs
    the spreading, one FFT of about ``1.5 N_t`` points and a division.  A
    point set whose kernel values would exceed :data:`PLAN_MEMORY` bytes is
    transformed by FINUFFT instead (``finufft``, which evaluates the kernel
    at every execution; one transform per order, since spreading the many
    pair points twice for one shared transform would cost more than the
    second FFT).  Non-uniform times use FINUFFT's type-3 transform.

    Parameters
    ----------
    t : array_like, shape (Nt,)
        Times, s.  A uniform grid uses type-1 NUFFTs, otherwise type 3.
    omega : array_like, shape (N,)
        Angular frequencies, rad/s.
    a_plus, a_minus : array_like, shape (N, N)
        Kernels as in :func:`elevation_direct`.
    tol : float
        Requested NUFFT relative tolerance.
    block : int, optional
        Longest stretch of samples synthesised by one transform (default
        :data:`TIME_BLOCK`).  A longer record is synthesised block by block,
        so that the transforms' memory is set by the block, not by the
        record: on a uniform grid block ``b`` starting at sample ``o`` is the
        same transform of ``block`` modes, its strengths multiplied by
        ``e^{−i o x_p}`` (``o x_p`` reduced modulo 2π in extended precision).
        A record of at most ``block`` samples is one transform; a blocked
        record equals the one-transform record within the NUFFT tolerance.
    """

    def __init__(
        self,
        t: ArrayLike,
        omega: ArrayLike,
        a_plus: ArrayLike,
        a_minus: ArrayLike,
        tol: float = NUFFT_TOLERANCE,
        *,
        block: int | None = None,
    ) -> None:
        omega = np.asarray(omega, dtype=float)
        check_components(omega, np.zeros_like(omega), np.zeros_like(omega))
        a_plus, a_minus = check_kernels(a_plus, a_minus, omega.size)
        self.t = np.asarray(t, dtype=float)
        if self.t.ndim != 1 or self.t.size < 1:
            raise ValueError("Synthesizer: t must be a non-empty 1-D array")
        self.block = TIME_BLOCK if block is None else int(block)
        if self.block < 2:
            raise ValueError(f"Synthesizer: block must be >= 2 samples, got {block}")
        self.omega = omega
        self.tol = float(tol)
        n = omega.size
        iu, ju = np.triu_indices(n)
        di, dj = np.triu_indices(n, 1)
        self._iu, self._ju, self._di, self._dj = iu, ju, di, dj
        freq2 = np.concatenate([omega[iu] + omega[ju], omega[di] - omega[dj]])
        weight2 = np.concatenate(
            [np.where(iu == ju, 1.0, 2.0) * a_plus[iu, ju], 2.0 * a_minus[di, dj]]
        )
        self.dt = uniform_step(self.t) if self.t.size > 1 else None
        nt = self.t.size
        self.blocked = nt > self.block
        size = min(nt, self.block)
        self._freq = (omega, freq2)
        self._x: list[NDArray[np.float64]] = []
        self._pre: list[NDArray[np.complex128]] = []
        self._plans: list = []
        self._real = None
        for freq, weight in ((omega, np.ones(n)), (freq2, weight2)):
            if self.dt is not None:
                x = np.mod(freq * self.dt + np.pi, 2.0 * np.pi) - np.pi
                # e^{-iΩ(t0 + nΔt)} = e^{-iΩt0} e^{-i(k + nt//2)x}, k = n − nt//2 (the modes)
                pre = weight * np.exp(-1j * freq * self.t[0])
                if not self.blocked:
                    pre = pre * np.exp(-1j * (nt // 2) * x)
                self._x.append(x)
            else:
                pre = weight.astype(complex)
            self._pre.append(pre)
        self._used = [self.tol, self.tol]
        if self.dt is None:
            if not self.blocked:
                for which, freq in enumerate(self._freq):
                    plan, self._used[which] = reachable_plan(3, 1, self.tol, freq, self.t)
                    self._plans.append(plan)
            return
        if kept_bytes(n + freq2.size, self.tol) <= PLAN_MEMORY:
            one = np.full(n, -1)
            pairs = (np.concatenate([iu, di]), np.concatenate([ju, dj]),
                     np.concatenate([np.zeros(iu.size, bool), np.ones(di.size, bool)]))
            self._real = RealTransform(
                size, [(self._x[0], np.arange(n), one, np.zeros(n, bool)), (self._x[1], *pairs)],
                self.tol)
            self._order = [self._real.sorted_order(0), self._real.sorted_order(1)]
            self._pre_sorted = [pre[o] for pre, o in zip(self._pre, self._order, strict=True)]
            return
        for which, x in enumerate(self._x):
            plan, self._used[which] = reachable_plan(1, (size,), self.tol, x)
            self._plans.append(plan)

    @property
    def one_transform(self) -> bool:
        """Both orders from one transform (on a uniform grid with kept kernel values)."""
        return self._real is not None

    @property
    def tolerance(self) -> tuple[float, float]:
        """Tolerance of the linear and of the second-order transforms, as used.

        ``tol`` where the transform reached it; FINUFFT's floor above it where
        the library cannot (:func:`~estuarywaves.seas.finufft_plans.reachable_plan`).
        Type-3 blocks of a long irregular record are planned as they are
        synthesised, so their entry is final after the record.
        """
        return self._used[0], self._used[1]

    def error_bound(self, amplitude: ArrayLike) -> tuple[float, float]:
        """Bound on ``max |ζ₁ − ζ₁,exact|`` and ``max |ζ₂ − ζ₂,exact|``, m, for these amplitudes.

        ``(2 tol_used + n ε) Σ_p |s_p|`` per order, with the tolerance of
        :attr:`tolerance`, ``ε`` the double-precision round-off, ``n`` the
        transform's modes (the round-off of its FFT, which sets the floor near
        1e-13) and ``s_p`` the strengths: ``a_i`` for ``ζ₁``;
        ``w_ij |A⁺_ij| a_i a_j`` and ``2 |A⁻_ij| a_i a_j`` for ``ζ₂``.  The
        transforms' relative error is about ``tol``; the factor 2 is a margin
        over it (the errors against the direct sum: ``docs/campaign.md``,
        "Accuracy of the synthesis").
        """
        a = np.abs(np.asarray(amplitude, dtype=float))
        strengths1 = float(np.sum(a))
        pairs = np.concatenate([a[self._iu] * a[self._ju], a[self._di] * a[self._dj]])
        strengths2 = float(np.sum(np.abs(self._pre[1]) * pairs))
        floor = min(self.t.size, self.block) * np.finfo(float).eps
        return ((2.0 * self._used[0] + floor) * strengths1,
                (2.0 * self._used[1] + floor) * strengths2)

    @property
    def n_points(self) -> int:
        """Number of sum and difference exponentials in ``ζ₂``."""
        return int(self._pre[1].size)

    def _blocks(self):
        """``(slice of the record, first sample)`` of every block."""
        nt = self.t.size
        for start in range(0, nt, self.block):
            yield slice(start, min(start + self.block, nt)), start

    def _shift(self, which: int, start: int) -> NDArray[np.complex128]:
        """``e^{−i (start + block//2) x_p}`` of a uniform-grid block, phase reduced mod 2π."""
        x = self._x[which].astype(np.longdouble)
        turn = 2.0 * np.pi * np.longdouble(1.0)
        arg = np.mod(np.longdouble(start + self.block // 2) * x, turn).astype(float)
        return np.exp(-1j * arg)

    @staticmethod
    def _coefficients(amplitude: ArrayLike, phase: ArrayLike) -> NDArray[np.complex128]:
        return np.asarray(amplitude, dtype=float) * np.exp(1j * np.asarray(phase, dtype=float))

    def _pair_strengths(self, c: NDArray[np.complex128]) -> NDArray[np.complex128]:
        return self._pre[1] * np.concatenate([c[self._iu] * c[self._ju],
                                              c[self._di] * c[self._dj].conj()])

    def _uniform(self, c: NDArray[np.complex128], orders: tuple[bool, bool],
                 start: int | None = None):
        """Both orders (None where not asked) of one transform, of the record or of a block."""
        if self._real is not None:
            pres = []
            for which, wanted in enumerate(orders):
                pre = None
                if wanted:
                    pre = self._pre_sorted[which]
                    if start is not None:
                        pre = pre * self._shift(which, start)[self._order[which]]
                pres.append(pre)
            return self._real.execute(c, pres)
        out = []
        for which, wanted in enumerate(orders):
            if not wanted:
                out.append(None)
                continue
            s = self._pre[0] * c if which == 0 else self._pair_strengths(c)
            if start is not None:
                s = s * self._shift(which, start)
            z = self._plans[which].execute(np.ascontiguousarray(s))
            out.append(np.ascontiguousarray(z.real))
        return out[0], out[1]

    def _scattered(self, which: int, strengths: NDArray[np.complex128],
                   sl: slice | None = None) -> NDArray[np.float64]:
        """Order ``which + 1`` at non-uniform times (type 3), of the record or of a block."""
        if sl is None:
            out = self._plans[which].execute(np.ascontiguousarray(strengths))
            return np.ascontiguousarray(out.real)
        plan, used = reachable_plan(3, 1, self.tol, self._freq[which], self.t[sl])
        self._used[which] = max(self._used[which], used)
        return np.ascontiguousarray(plan.execute(np.ascontiguousarray(strengths)).real)

    def _orders(self, amplitude: ArrayLike, phase: ArrayLike, orders: tuple[bool, bool]):
        c = self._coefficients(amplitude, phase)
        if not self.blocked:
            if self.dt is not None:
                return self._uniform(c, orders)
            return (self._scattered(0, self._pre[0] * c) if orders[0] else None,
                    self._scattered(1, self._pair_strengths(c)) if orders[1] else None)
        z = [np.empty(self.t.size) if wanted else None for wanted in orders]
        for sl, b1, b2 in self._iter_blocks(c, orders):
            for zz, bb in zip(z, (b1, b2), strict=True):
                if zz is not None:
                    zz[sl] = bb
        return z[0], z[1]

    def linear(self, amplitude: ArrayLike, phase: ArrayLike) -> NDArray[np.float64]:
        """``ζ₁(t)``, shape (Nt,)."""
        return self._orders(amplitude, phase, (True, False))[0]

    def second_order(self, amplitude: ArrayLike, phase: ArrayLike) -> NDArray[np.float64]:
        """``ζ₂(t)``, shape (Nt,)."""
        return self._orders(amplitude, phase, (False, True))[1]

    def __call__(
        self, amplitude: ArrayLike, phase: ArrayLike
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """``(ζ₁, ζ₂)`` for one realisation; each shape (Nt,), m."""
        return self._orders(amplitude, phase, (True, True))

    def iter_blocks(self, amplitude: ArrayLike, phase: ArrayLike, *, linear_only: bool = False):
        """``(slice, ζ₁, ζ₂)`` of every time block of the record, in order.

        The blocks of a record longer than ``block`` samples, computed one at
        a time (the same numbers as :meth:`__call__`, whose blocks they are);
        a shorter record is one block.  ``ζ₂`` is None with ``linear_only``.
        """
        orders = (True, not linear_only)
        if not self.blocked:
            yield (slice(0, self.t.size), *self._orders(amplitude, phase, orders))
            return
        yield from self._iter_blocks(self._coefficients(amplitude, phase), orders)

    def _iter_blocks(self, c: NDArray[np.complex128], orders: tuple[bool, bool]):
        strengths = None
        if self.dt is None:
            strengths = (self._pre[0] * c if orders[0] else None,
                         self._pair_strengths(c) if orders[1] else None)
        for sl, start in self._blocks():
            n = sl.stop - start
            if self.dt is not None:
                b1, b2 = self._uniform(c, orders, start)
                yield sl, None if b1 is None else b1[:n], None if b2 is None else b2[:n]
            else:
                yield (sl, *(None if s is None else self._scattered(which, s, sl)
                             for which, s in enumerate(strengths)))
