"""Directional sampling: components ``(ω_i, θ_i, a_i, phase_i)`` for a short-crested sea.

A directional spectrum ``S(ω) D(θ; ω)`` (``∫ D dθ = 1``, θ in the engine
convention: radians, the direction the component travels **towards**,
counter-clockwise from ``+x`` = east, see :mod:`estuarywaves.seas.directions`) is
discretised on the frequency bins of :func:`estuarywaves.seas.random_sea.equal_energy_components`
(equal energy ``m₀/N``, component frequency the bin's energy centroid), with
amplitudes and phases drawn by :func:`estuarywaves.seas.random_sea.random_components`
(Rayleigh amplitudes with ``⟨a²⟩/2`` the component energy, uniform phases,
``SeedSequence(seed, spawn_key=(index,))``).  Two ways to give the components
directions:

* ``method="grid"``: ``n_frequencies`` bins, each split into ``n_directions``
  components of equal energy ``E_i/n_directions``: the directional bins are
  equal-probability bins of ``D(θ; ω_i)`` (edges where the cumulative
  distribution, started at the direction of least ``D``, crosses ``j/n``) and
  each component travels towards the probability centroid of its bin,
  ``θ_ij = n ∫_bin θ D dθ``.  Directional moments converge as
  ``n_directions⁻²``.
* ``method="random"``: ``n_frequencies · n_directions`` components on as many
  equal-energy frequency bins, each with one direction drawn from
  ``D(θ; ω_i)`` by inverse-transform sampling; the draws come from
  ``SeedSequence(seed, spawn_key=(index, 1))``, a stream apart from the one of
  the amplitudes and phases, so that a realisation's amplitudes and phases are
  those of the long-crested sea with the same number of components.
  Directional moments converge as ``N^{-1/2}`` (Monte Carlo).

In both methods ``Σ E = m₀`` exactly (``Σ a²/2 = m₀`` in expectation with
Rayleigh amplitudes, exactly with ``random_amplitudes=False``).  The
long-crested limit is exact: a single direction (a number instead of ``D``)
with ``n_directions=1`` (grid) or with ``method="random"`` gives the 1-D
components of :mod:`estuarywaves.seas.random_sea` with every ``θ_i`` equal to it.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from estuarywaves.seas import directions, random_sea, spreading

__all__ = [
    "DirectionalComponents",
    "directional_components",
    "sampled_moments",
    "spreading_from_file_moments",
]

_TWO_PI = 2.0 * np.pi
Spreading = Callable[[NDArray[np.float64], NDArray[np.float64]], ArrayLike] | ArrayLike | float


@dataclass(frozen=True)
class DirectionalComponents:
    """Components of a short-crested sea, each shape (N,).

    Attributes
    ----------
    omega : ndarray
        Angular frequencies, rad/s.
    theta : ndarray
        Directions of travel, radians counter-clockwise from ``+x`` (east), in ``[0, 2π)``.
    amplitude : ndarray
        Amplitudes, m.
    phase : ndarray
        Phases, rad, uniform on ``[0, 2π)``.
    energy : ndarray
        Expected ``a²/2`` of each component, m² (``Σ energy = m₀``).
    method : str
        ``"grid"`` or ``"random"``.
    n_frequencies, n_directions : int
        Frequency bins and directions per bin (``"random"``: ``n_directions = 1``
        and ``n_frequencies = N``).
    """

    omega: NDArray[np.float64]
    theta: NDArray[np.float64]
    amplitude: NDArray[np.float64]
    phase: NDArray[np.float64]
    energy: NDArray[np.float64]
    method: str
    n_frequencies: int
    n_directions: int

    @property
    def n_components(self) -> int:
        return int(self.omega.size)

    @property
    def variance(self) -> float:
        """``Σ a_i²/2`` of this realisation, m²."""
        return float(np.sum(0.5 * self.amplitude**2))


@dataclass(frozen=True)
class _Bins:
    """The part of a sea state :func:`random_sea.random_components` draws from."""

    energy: NDArray[np.float64]

    @property
    def n_components(self) -> int:
        return int(self.energy.size)


def sampled_moments(
    theta: ArrayLike, weight: ArrayLike
) -> tuple[float, float, float, float]:
    """Weighted directional moments ``Σ w {cos θ, sin θ, cos 2θ, sin 2θ} / Σ w`` of components.

    With ``weight = a²/2`` (or the expected energies) these are the sampled
    counterparts of the spectrum's energy-weighted ``a1, b1, a2, b2`` (engine
    convention).
    """
    th = np.asarray(theta, dtype=float)
    w = np.asarray(weight, dtype=float)
    total = float(np.sum(w))
    return tuple(  # type: ignore[return-value]
        float(np.sum(w * f(n * th)) / total) for n in (1, 2) for f in (np.cos, np.sin)
    )


def _distribution(
    spreading: Spreading,
    omega_i: NDArray[np.float64],
    theta: NDArray[np.float64],
    theta_grid: ArrayLike | None,
    spreading_omega: NDArray[np.float64],
) -> NDArray[np.float64]:
    """``D(θ; ω_i)`` on the uniform grid ``theta``, shape (N, nθ), non-negative."""
    if callable(spreading):
        d = np.asarray(spreading(theta, omega_i), dtype=float)
        if d.shape != (omega_i.size, theta.size):
            raise ValueError(
                f"spreading(theta, omega) returned shape {d.shape}, expected "
                f"(n_omega, n_theta) = {(omega_i.size, theta.size)}"
            )
    else:
        table = np.asarray(spreading, dtype=float)
        if theta_grid is None:
            raise ValueError("directional_components: an array spreading needs theta_grid")
        tg = np.asarray(theta_grid, dtype=float)
        if table.shape != (spreading_omega.size, tg.size):
            raise ValueError(
                f"spreading: shape {table.shape}, expected (n_omega, n_theta) = "
                f"{(spreading_omega.size, tg.size)} (spreading_omega by theta_grid)"
            )
        if np.any(np.diff(spreading_omega) <= 0):
            raise ValueError("spreading_omega must be strictly increasing")
        # linear in ω onto the component frequencies, then periodic-linear in θ
        last = max(spreading_omega.size - 2, 0)
        j = np.clip(np.searchsorted(spreading_omega, omega_i) - 1, 0, last)
        if spreading_omega.size == 1:
            rows = np.repeat(table, omega_i.size, axis=0)
        else:
            w0, w1 = spreading_omega[j], spreading_omega[j + 1]
            t = np.clip((omega_i - w0) / (w1 - w0), 0.0, 1.0)[:, None]
            rows = (1 - t) * table[j] + t * table[j + 1]
        order = np.argsort(np.mod(tg, _TWO_PI))
        tp = np.mod(tg, _TWO_PI)[order]
        d = np.stack([np.interp(theta, tp, r[order], period=_TWO_PI) for r in rows])
    if not np.all(np.isfinite(d)):
        bad = int(np.sum(~np.all(np.isfinite(d), axis=1)))
        raise ValueError(f"spreading: D is not finite at {bad} component frequencies")
    if np.any(d < 0):
        raise ValueError("spreading: D must be >= 0")
    total = d.sum(axis=1) * (_TWO_PI / theta.size)
    if np.any(total <= 0):
        raise ValueError("spreading: D integrates to 0 at some component frequencies")
    return d / total[:, None]


def _cumulative(theta: NDArray[np.float64], d: NDArray[np.float64]):  # noqa: ANN202
    """Per row: the angle axis from the least-D direction, cumulative D and cumulative θD."""
    n = theta.size
    start = np.argmin(d, axis=1)
    idx = (start[:, None] + np.arange(n + 1)[None, :]) % n
    ang = theta[start][:, None] + (_TWO_PI / n) * np.arange(n + 1)[None, :]
    dd = np.take_along_axis(d, idx, axis=1)
    h = _TWO_PI / n
    cdf = np.concatenate(
        [np.zeros((d.shape[0], 1)), np.cumsum(0.5 * h * (dd[:, 1:] + dd[:, :-1]), axis=1)], axis=1
    )
    td = ang * dd
    cm1 = np.concatenate(
        [np.zeros((d.shape[0], 1)), np.cumsum(0.5 * h * (td[:, 1:] + td[:, :-1]), axis=1)], axis=1
    )
    total = cdf[:, -1:]
    return ang, cdf / total, cm1 / total


def spreading_from_file_moments(
    freq: ArrayLike,
    a1: ArrayLike,
    b1: ArrayLike,
    a2: ArrayLike,
    b2: ArrayLike,
    *,
    method: str = "mem",
    n_theta: int = 360,
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """``D(θ; ω)`` in the engine convention from a buoy's moments, as a table for sampling.

    The moments of one record, in the readers' file convention (coming from,
    clockwise from north), are converted to the engine's
    (:func:`estuarywaves.seas.directions.moments_nautical_to_engine`) and turned into
    ``D`` on a uniform θ grid by :func:`estuarywaves.seas.spreading.from_moments`.

    Parameters
    ----------
    freq : array_like, shape (nf,)
        Frequencies, Hz.
    a1, b1, a2, b2 : array_like, shape (nf,)
        Moments in the file convention (a reader's ``a1 … b2`` at one time).
    method : {"mem", "cos2s"}
        Reconstruction (MEM falls back to cos-2s with a warning where it must).
    n_theta : int
        Directions of the table.

    Returns
    -------
    spreading_omega : ndarray, shape (n,)
        Angular frequencies (rad/s) of the rows kept.
    theta_grid : ndarray, shape (n_theta,)
        Engine directions, radians.
    table : ndarray, shape (n, n_theta)
        ``D`` in 1/rad; pass the three as ``directional_components(...,
        table, theta_grid=theta_grid, spreading_omega=spreading_omega)``.

    Warns
    -----
    spreading.SpreadingWarning
        Frequencies without moments are left out (D is interpolated across
        them); the warning gives their number.
    """
    f = np.asarray(freq, dtype=float)
    m = directions.moments_nautical_to_engine(a1, b1, a2, b2)
    theta = np.arange(int(n_theta)) * (_TWO_PI / int(n_theta))
    table = spreading.from_moments(theta, *m, method=method)
    keep = np.all(np.isfinite(table), axis=1)
    if not keep.any():
        raise ValueError("spreading_from_file_moments: no frequency has finite moments")
    if not keep.all():
        import warnings

        warnings.warn(
            f"spreading_from_file_moments: {int((~keep).sum())} of {keep.size} frequencies "
            "have no moments and are left out (D interpolated across them)",
            spreading.SpreadingWarning,
            stacklevel=2,
        )
    return _TWO_PI * f[keep], theta, table[keep]


def _invert(
    ang: NDArray[np.float64], cdf: NDArray[np.float64], p: NDArray[np.float64]
) -> NDArray[np.float64]:
    """Per row ``i``, the angles where the piecewise-linear ``cdf[i]`` reaches ``p[i, :]``."""
    n = cdf.shape[1]
    k = np.clip(np.sum(cdf[:, None, :] < p[:, :, None], axis=2), 1, n - 1)
    c0 = np.take_along_axis(cdf, k - 1, axis=1)
    c1 = np.take_along_axis(cdf, k, axis=1)
    t0 = np.take_along_axis(ang, k - 1, axis=1)
    t1 = np.take_along_axis(ang, k, axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        f = np.where(c1 > c0, (p - c0) / (c1 - c0), 0.0)
    return t0 + np.clip(f, 0.0, 1.0) * (t1 - t0)


def _along(
    ang: NDArray[np.float64], values: NDArray[np.float64], x: NDArray[np.float64]
) -> NDArray[np.float64]:
    """Per row, linear interpolation of ``values[i]`` (on the uniform ``ang[i]``) at ``x[i, :]``."""
    h = ang[:, 1:2] - ang[:, 0:1]
    pos = np.clip((x - ang[:, 0:1]) / h, 0.0, ang.shape[1] - 1.0)
    k = np.clip(np.floor(pos).astype(int), 0, ang.shape[1] - 2)
    f = pos - k
    return (1 - f) * np.take_along_axis(values, k, axis=1) + f * np.take_along_axis(
        values, k + 1, axis=1
    )


def directional_components(
    omega: ArrayLike,
    density: ArrayLike,
    spreading: Spreading,
    *,
    n_frequencies: int = 64,
    n_directions: int = 16,
    method: str = "grid",
    theta_grid: ArrayLike | None = None,
    spreading_omega: ArrayLike | None = None,
    n_theta: int = 2048,
    seed: int = 0,
    index: int = 0,
    random_amplitudes: bool = True,
) -> DirectionalComponents:
    """Sample a directional spectrum into components for the random-sea simulation.

    Parameters
    ----------
    omega, density : array_like, shape (n,)
        ``S(ω)`` (m²·s) on an angular-frequency grid (rad/s), as for
        :func:`estuarywaves.seas.random_sea.equal_energy_components`.
    spreading : callable, array or float
        ``D(θ; ω)`` in 1/rad, θ in the engine convention: a callable
        ``spreading(theta (nθ,), omega (nω,)) -> (nω, nθ)``; an array of shape
        ``(len(spreading_omega), len(theta_grid))`` (linear interpolation in ω,
        periodic-linear in θ); or a number, the single direction of a
        long-crested sea (radians).  ``D`` is renormalised to ``∫ D dθ = 1`` at
        every component frequency.
    n_frequencies, n_directions : int
        ``"grid"``: frequency bins and directions per bin (``N = n_f n_d``
        components).  ``"random"``: ``N = n_f n_d`` components on ``N``
        frequency bins.
    method : {"grid", "random"}
        See the module docstring.
    theta_grid : array_like, optional
        Directions (radians) of an array ``spreading``.
    spreading_omega : array_like, optional
        Angular frequencies of the rows of an array ``spreading``; default ``omega``.
    n_theta : int
        Points of the uniform direction grid on which ``D`` is integrated (>= 64).
    seed, index : int
        Realisation ``index`` of ``seed`` (as :func:`random_sea.random_components`).
    random_amplitudes : bool
        Rayleigh amplitudes (default) or the deterministic ``sqrt(2 E)``.

    Returns
    -------
    DirectionalComponents
        Components in frequency-major order (grid: ``k = i n_d + j``).

    Raises
    ------
    ValueError
        Unknown method, counts below 1, a ``D`` of the wrong shape, negative or
        not finite, or a spectrum the frequency binning refuses.
    """
    if method not in ("grid", "random"):
        raise ValueError(
            f"directional_components: method must be 'grid' or 'random', got {method!r}"
        )
    n_f, n_d = int(n_frequencies), int(n_directions)
    if n_f < 1 or n_d < 1:
        raise ValueError("directional_components: n_frequencies and n_directions must be >= 1")
    if int(n_theta) < 64:
        raise ValueError(f"directional_components: n_theta must be >= 64, got {n_theta}")
    n_bins = n_f if method == "grid" else n_f * n_d
    w_i, e_i, _ = random_sea.equal_energy_components(omega, density, max(n_bins, 2))
    if n_bins == 1:  # one bin: the energy centroid of the whole spectrum
        w_i, e_i = np.array([np.sum(w_i * e_i) / np.sum(e_i)]), np.array([np.sum(e_i)])
    s_omega = np.asarray(omega if spreading_omega is None else spreading_omega, dtype=float)
    single = np.ndim(spreading) == 0 and not callable(spreading)
    if method == "grid":
        omega_c = np.repeat(w_i, n_d)
        energy = np.repeat(e_i / n_d, n_d)
        if single:
            theta_c = np.full(omega_c.size, float(spreading))  # type: ignore[arg-type]
        else:
            theta = np.arange(int(n_theta)) * (_TWO_PI / int(n_theta))
            d = _distribution(spreading, w_i, theta, theta_grid, s_omega)
            ang, cdf, cm1 = _cumulative(theta, d)
            targets = np.broadcast_to(np.arange(n_d + 1) / n_d, (n_f, n_d + 1))
            edges = _invert(ang, cdf, targets)
            first = _along(ang, cm1, edges)
            theta_c = (np.diff(first, axis=1) * n_d).ravel()
    else:
        omega_c, energy = w_i, e_i
        if single:
            theta_c = np.full(omega_c.size, float(spreading))  # type: ignore[arg-type]
        else:
            theta = np.arange(int(n_theta)) * (_TWO_PI / int(n_theta))
            d = _distribution(spreading, w_i, theta, theta_grid, s_omega)
            ang, cdf, _ = _cumulative(theta, d)
            seq = np.random.SeedSequence(int(seed), spawn_key=(int(index), 1))
            rng = np.random.default_rng(seq)
            u = rng.uniform(0.0, 1.0, omega_c.size)
            theta_c = _invert(ang, cdf, u[:, None])[:, 0]
        n_f, n_d = omega_c.size, 1
    amplitude, phase = random_sea.random_components(_Bins(energy), seed, index, random_amplitudes)
    return DirectionalComponents(
        omega=omega_c,
        theta=np.mod(theta_c, _TWO_PI),
        amplitude=amplitude,
        phase=phase,
        energy=energy,
        method=method,
        n_frequencies=n_f,
        n_directions=n_d,
    )
