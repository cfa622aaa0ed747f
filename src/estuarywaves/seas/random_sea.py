"""Random sea states: components, kernels and elevation time series at x = 0.

A sea state is discretised as (paper §4.1, Tayfun 1980; Tucker et al. 1984):

* **Equal-energy bins.**  The spectrum ``S(ω)`` (trapezoidal cumulative
  integral on its grid) is cut into ``N`` bins of equal energy ``m₀/N``; bin
  edges are found by linear interpolation of the cumulative energy.
* **Component frequency** ``ω_i`` is the energy centroid of its bin,
  ``ω_i = ∫_bin ω S dω / ∫_bin S dω``, so that ``Σ_i E_i ω_i = m₁`` (to the
  grid interpolation).
* **Amplitudes** are Rayleigh distributed with ``⟨a_i²⟩/2 = E_i = m₀/N``
  (``numpy`` ``rayleigh(scale=sqrt(E_i))``), phases uniform on ``[0, 2π)``;
  ``Σ a_i²/2 = m₀`` holds in expectation.  ``random_amplitudes=False`` gives
  the deterministic ``a_i = sqrt(2 E_i)``.
* **Seeds.**  Realisation ``r`` of seed ``s`` draws from
  ``numpy.random.SeedSequence(s, spawn_key=(r,))`` — the ``r``-th child of
  ``SeedSequence(s)`` — so a realisation does not depend on which worker or
  chunk computes it.

Linear and second-order elevation at ``x = 0`` (``ψ_i = −ω_i t + θ_i``)::

    ζ₁ = Σ_i a_i cos ψ_i,
    ζ₂ = Σ_i Σ_j a_i a_j [A⁺_ij cos(ψ_i + ψ_j) + A⁻_ij cos(ψ_i − ψ_j)],

with the kernels of :func:`estuarywaves.physics.second_order.kernels`; the synthesis
is :mod:`estuarywaves.seas.synthesis` (exact NUFFT, direct double sum as reference).
"""

from __future__ import annotations

import warnings
from collections import OrderedDict
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray

from estuarywaves.runtime.chunking import chunked_over
from estuarywaves.seas import spectra
from estuarywaves.seas.synthesis import (
    Synthesizer,
    check_components,
    check_kernels,
    elevation_direct,
)

__all__ = [
    "MIN_COMPONENTS",
    "SeaState",
    "equal_energy_components",
    "compute_kernels",
    "sea_state",
    "random_components",
    "time_axis",
    "check_sampling",
    "elevation",
    "realisation",
    "clear_cache",
]

#: Fewer components than this draws a warning (the elevation is then far from Gaussian).
MIN_COMPONENTS = 32

_KERNEL_CACHE: OrderedDict = OrderedDict()
_SYNTH_CACHE: OrderedDict = OrderedDict()
_CACHE_SIZE = 8


def clear_cache() -> None:
    """Forget cached kernels and synthesizers."""
    _KERNEL_CACHE.clear()
    _SYNTH_CACHE.clear()


def equal_energy_components(
    omega: ArrayLike, density: ArrayLike, n_components: int = 128
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Discretise a spectrum into equal-energy bins.

    Parameters
    ----------
    omega : array_like, shape (n,)
        Angular frequency grid, rad/s.
    density : array_like, shape (n,)
        ``S(ω)``, m²·s (>= 0).
    n_components : int
        Number of bins ``N`` (>= 2).

    Returns
    -------
    omega_i : ndarray, shape (N,)
        Energy centroid of each bin, rad/s.
    energy : ndarray, shape (N,)
        Bin energy ``E_i = m₀/N``, m².
    edges : ndarray, shape (N + 1,)
        Bin edges, rad/s.
    """
    omega, density = spectra.check_density(omega, density)
    n = int(n_components)
    if n < 2:
        raise ValueError(f"equal_energy_components: need at least 2 components, got {n}")
    dw = np.diff(omega)
    e = np.concatenate([[0.0], np.cumsum(0.5 * (density[1:] + density[:-1]) * dw)])
    wS = omega * density
    m1c = np.concatenate([[0.0], np.cumsum(0.5 * (wS[1:] + wS[:-1]) * dw)])
    m0 = e[-1]
    keep = np.concatenate([[True], np.diff(e) > 0])
    targets = m0 * np.arange(n + 1) / n
    edges = np.interp(targets, e[keep], omega[keep])
    m1_edges = np.interp(edges, omega, m1c)
    energy = np.full(n, m0 / n)
    centroid = np.diff(m1_edges) / energy
    if np.any(np.diff(centroid) <= 0):
        raise ValueError(
            f"equal_energy_components: {n} bins are too many for a grid of {omega.size} points; "
            "refine the frequency grid"
        )
    return centroid, energy, edges


def compute_kernels(
    omega: NDArray[np.float64],
    profile: object,
    g: float = 9.81,
    depth: float | None = None,
    theta: ArrayLike | None = None,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Second-order kernels ``(A⁺, A⁻)`` for ``omega`` on ``profile``, cached.

    Calls :func:`estuarywaves.physics.second_order.kernels` (long-crested, ``theta``
    ``None``) or :func:`estuarywaves.physics.second_order.directional_kernels` (one
    direction per component, radians counter-clockwise from +x) once per
    distinct ``(omega, theta, profile, g, depth)``; later calls return the
    cached matrices.  The components may come in any order (the matrices
    follow it); repeated frequencies are an error unless their directions
    differ.
    """
    omega = np.ascontiguousarray(omega, dtype=float)
    th = None if theta is None else np.ascontiguousarray(theta, dtype=float)
    key = (omega.tobytes(), None if th is None else th.tobytes(), float(g),
           None if depth is None else float(depth))
    for entry_key, (prof, a_plus, a_minus) in _KERNEL_CACHE.items():
        if entry_key[0] == key and _same_profile(prof, profile):
            _KERNEL_CACHE.move_to_end(entry_key)
            return a_plus, a_minus
    from estuarywaves.physics import second_order

    if th is not None:
        if th.shape != omega.shape:
            raise ValueError(f"theta must have the shape of omega {omega.shape}, got {th.shape}")
        a_plus, a_minus = second_order.directional_kernels(omega, th, profile, g=g, depth=depth)
    else:
        # the kernels are computed for increasing frequencies; components may come in any order
        order = np.argsort(omega, kind="stable")
        a_plus, a_minus = second_order.kernels(omega[order], profile, g=g, depth=depth,
                                               estimate_error=False)
        inverse = np.empty_like(order)
        inverse[order] = np.arange(order.size)
        a_plus, a_minus = a_plus[np.ix_(inverse, inverse)], a_minus[np.ix_(inverse, inverse)]
    a_plus, a_minus = check_kernels(a_plus, a_minus, omega.size)
    a_minus = a_minus.copy()
    np.fill_diagonal(a_minus, 0.0)
    for arr in (a_plus, a_minus):
        arr.setflags(write=False)
    _KERNEL_CACHE[(key, id(profile))] = (profile, a_plus, a_minus)
    while len(_KERNEL_CACHE) > _CACHE_SIZE:
        _KERNEL_CACHE.popitem(last=False)
    return a_plus, a_minus


def _same_profile(a: object, b: object) -> bool:
    if a is b:
        return True
    try:
        return bool(type(a) is type(b) and a == b)
    except Exception:  # noqa: BLE001 - profiles with array fields may not compare
        return False


@dataclass(frozen=True, eq=False)
class SeaState:
    """A discretised sea state with its second-order kernels.

    Attributes
    ----------
    omega : ndarray, shape (N,)
        Component angular frequencies, rad/s (bin energy centroids).
    energy : ndarray, shape (N,)
        Expected ``a_i²/2`` per component, m².
    a_plus, a_minus : ndarray, shape (N, N)
        Second-order kernels, 1/m (diagonal of ``a_minus`` zero).
    params : spectra.SpectralParameters
        Parameters of the continuous spectrum the components were drawn from.
    k : ndarray, shape (N,) or None
        Wavenumbers, 1/m, when known.
    profile : object or None
        Current profile, when the kernels were computed from one.
    g : float
        Gravitational acceleration.
    edges : ndarray, shape (N + 1,) or None
        Bin edges, rad/s.
    depth : float or None
        Water depth the kernels were computed for, m (``None``: deep water).
    theta : ndarray, shape (N,) or None
        Directions of travel of a short-crested sea (radians counter-clockwise
        from +x); ``None``: long-crested.  The kernels already hold them.
    draws : ndarray of int, shape (N,) or None
        Positions of these components among the ``draw_size`` components of a
        larger discretisation whose random numbers they take
        (:func:`random_components`): a sea state that omits some components of
        another (e.g. waves blocked by a current) keeps the amplitudes and
        phases of the others, so that the two ensembles share their random
        numbers component by component.  ``None``: the components are the draws.
    draw_size : int or None
        Number of components of that larger discretisation.
    b_plus, b_minus : ndarray, shape (N, N) or None
        Quadrature kernels of ``sin(ψ_i ± ψ_j)``, 1/m, of a record behind a
        filter without linear phase (:func:`estuarywaves.seas.sensors.sensor_sea`);
        ``None`` otherwise.  The exact tails
        (:func:`estuarywaves.theory.second_order_tails`) include them; the
        synthesis, the Monte Carlo ensemble and the skewness do not need them
        (they add nothing to the leading-order skewness).
    """

    omega: NDArray[np.float64]
    energy: NDArray[np.float64]
    a_plus: NDArray[np.float64]
    a_minus: NDArray[np.float64]
    params: spectra.SpectralParameters
    k: NDArray[np.float64] | None = None
    profile: object | None = None
    g: float = 9.81
    edges: NDArray[np.float64] | None = field(default=None, repr=False)
    depth: float | None = None
    theta: NDArray[np.float64] | None = None
    draws: NDArray[np.int64] | None = None
    draw_size: int | None = None
    b_plus: NDArray[np.float64] | None = field(default=None, repr=False)
    b_minus: NDArray[np.float64] | None = field(default=None, repr=False)

    def __post_init__(self) -> None:
        if (self.draws is None) != (self.draw_size is None):
            raise ValueError("SeaState: draws and draw_size go together")
        if self.draws is not None:
            d = np.asarray(self.draws)
            if (d.shape != self.omega.shape or d.dtype.kind not in "iu"
                    or (d.size and (d.min() < 0 or d.max() >= int(self.draw_size)))
                    or np.unique(d).size != d.size):
                raise ValueError(f"SeaState: draws must be {self.omega.size} distinct integers "
                                 f"in [0, {self.draw_size}), got {d!r}")

    @property
    def n_components(self) -> int:
        return int(self.omega.size)

    @property
    def hs(self) -> float:
        """``Hs = 4 sqrt(m₀)`` of the spectrum, m."""
        return self.params.hs

    @property
    def sigma(self) -> float:
        """``sqrt(m₀)``, m."""
        return self.params.sigma


def sea_state(
    omega: ArrayLike,
    density: ArrayLike,
    profile: object | None = None,
    n_components: int = 128,
    g: float = 9.81,
    depth: float | None = None,
    *,
    kernels: tuple[ArrayLike, ArrayLike] | None = None,
    wavenumbers: ArrayLike | None = None,
    max_steepness: float = 0.3,
) -> SeaState:
    """Discretise a spectrum and compute (or accept) its second-order kernels once.

    Parameters
    ----------
    omega, density : array_like, shape (n,)
        The spectrum ``S(ω)`` (m²·s) on an angular-frequency grid (rad/s).
    profile : Profile, optional
        Current profile (surface frame).  Needed unless ``kernels`` is given.
    n_components : int
        Number of components ``N`` (default 128).  Fewer than 2 is an error,
        fewer than :data:`MIN_COMPONENTS` a warning.
    g : float
        Gravitational acceleration.
    depth : float or None
        Water depth, m (``None``: deep water).
    kernels : (A_plus, A_minus), optional
        Precomputed kernels for the component frequencies (each (N, N)); use
        :func:`equal_energy_components` to get those frequencies first.
    wavenumbers : array_like, shape (N,), optional
        Precomputed ``k(ω_i)``; otherwise from :func:`estuarywaves.physics.dispersion.wavenumber`
        when a profile is given.
    max_steepness : float
        Warn when the bulk steepness ``k_p Hs/2`` exceeds this (second-order
        theory is for moderate steepness; the paper uses 0.14).

    Returns
    -------
    SeaState

    Examples
    --------
    >>> import numpy as np
    >>> import estuarywaves as ew
    >>> omega = np.linspace(0.3, 4.0, 400)
    >>> density = ew.jonswap(omega, 0.28, 1.0)
    >>> sea = ew.sea_state(omega, density, ew.uniform(), n_components=16, g=1.0)
    >>> sea.omega.shape, sea.a_plus.shape
    ((16,), (16, 16))
    >>> round(4 * float(np.sqrt(sea.energy.sum())), 4)  # the components keep Hs
    0.28
    >>> round(float(sea.a_plus[3, 3] / (sea.omega[3] ** 2 / 2)), 6)  # Stokes: A⁺_ii = k_i/2
    1.0
    """
    params = spectra.spectral_parameters(omega, density)
    if int(n_components) < 2:
        raise ValueError(f"sea_state: need at least 2 components, got {n_components}")
    if int(n_components) < MIN_COMPONENTS:
        warnings.warn(
            f"sea_state: only {n_components} components; a random sea needs many "
            f"(>= {MIN_COMPONENTS}, default 128) for Gaussian linear statistics",
            UserWarning,
            stacklevel=2,
        )
    w, energy, edges = equal_energy_components(omega, density, n_components)
    if kernels is None:
        if profile is None:
            raise ValueError("sea_state: give a profile or explicit kernels")
        a_plus, a_minus = compute_kernels(w, profile, g, depth)
    else:
        a_plus, a_minus = check_kernels(kernels[0], kernels[1], w.size)
        a_minus = a_minus.copy()
        np.fill_diagonal(a_minus, 0.0)
    k = None
    if wavenumbers is not None:
        k = np.asarray(wavenumbers, dtype=float)
        if k.shape != w.shape:
            raise ValueError(f"sea_state: wavenumbers must have shape {w.shape}, got {k.shape}")
    elif profile is not None:
        from estuarywaves.physics.dispersion import wavenumber

        k = np.asarray(wavenumber(w, profile, g=g, depth=depth), dtype=float)
    if k is not None:
        k_p = float(np.interp(params.omega_peak, w, k))
        eps = spectra.bulk_steepness(params.hs, params.omega_peak, k_p=k_p)
        if eps > max_steepness:
            warnings.warn(
                f"sea_state: bulk steepness k_p Hs/2 = {eps:.3f} exceeds {max_steepness}; "
                "second-order theory is for moderate steepness",
                UserWarning,
                stacklevel=2,
            )
    return SeaState(
        omega=w,
        energy=energy,
        a_plus=a_plus,
        a_minus=a_minus,
        params=params,
        k=k,
        profile=profile,
        g=float(g),
        edges=edges,
        depth=None if depth is None else float(depth),
    )


def random_components(
    sea: SeaState, seed: int, index: int, random_amplitudes: bool = True
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Amplitudes (m) and phases (rad) of realisation ``index`` of ``seed``, each (N,).

    Drawn from ``SeedSequence(seed, spawn_key=(index,))``: Rayleigh amplitudes
    with ``⟨a²⟩/2 = E_i`` (or ``sqrt(2E_i)`` if not ``random_amplitudes``) and
    phases uniform on ``[0, 2π)``.  A sea state with ``draws`` takes the unit
    Rayleigh variates and phases of positions ``draws`` among ``draw_size``
    components (the same numbers the larger discretisation draws; numpy's
    Rayleigh variate of scale ``s`` is ``s`` times that of scale 1, bit for bit).
    """
    rng = np.random.default_rng(np.random.SeedSequence(int(seed), spawn_key=(int(index),)))
    draws = getattr(sea, "draws", None)
    if draws is not None:  # the draws of the larger discretisation, then these components
        n = int(sea.draw_size)
        unit = rng.rayleigh(size=n)[draws] if random_amplitudes else None
        phase = rng.uniform(0.0, 2.0 * np.pi, n)[draws]
        amplitude = (np.sqrt(sea.energy) * unit if random_amplitudes
                     else np.sqrt(2.0 * sea.energy))
        return amplitude, phase
    if random_amplitudes:
        amplitude = rng.rayleigh(scale=np.sqrt(sea.energy))
    else:
        amplitude = np.sqrt(2.0 * sea.energy)
    phase = rng.uniform(0.0, 2.0 * np.pi, sea.n_components)
    return amplitude, phase


def time_axis(duration: float, dt: float, t0: float = 0.0) -> NDArray[np.float64]:
    """Uniform times ``t0 + n·dt`` for ``0 <= n·dt <= duration``, shape (floor(duration/dt)+1,)."""
    if not (np.isfinite(duration) and duration > 0):
        raise ValueError(f"time_axis: duration must be > 0, got {duration!r}")
    if not (np.isfinite(dt) and dt > 0):
        raise ValueError(f"time_axis: dt must be > 0, got {dt!r}")
    n = int(np.floor(duration / dt * (1 + 1e-12))) + 1
    return t0 + dt * np.arange(n)


def check_sampling(
    sea: SeaState,
    duration: float,
    dt: float,
    min_periods: float = 5.0,
    samples_per_period: float = 6.0,
) -> None:
    """Check that a record resolves the sea state.

    Raises
    ------
    ValueError
        ``duration`` shorter than ``min_periods`` peak periods, or ``dt`` at or
        beyond the Nyquist limit of the highest sum frequency
        (``2 ω_max dt >= π``: the second-order components alias).

    Warns
    -----
    UserWarning
        Fewer than ``samples_per_period`` samples per period of the highest sum
        frequency (maxima and crests are then under-resolved).
    """
    t_p = 2.0 * np.pi / sea.params.omega_peak
    if duration < min_periods * t_p:
        raise ValueError(
            f"duration {duration:g} is shorter than {min_periods:g} peak periods "
            f"({min_periods * t_p:g}); statistics need a long record"
        )
    w_sum = 2.0 * float(np.max(sea.omega))
    if w_sum * dt >= np.pi:
        raise ValueError(
            f"dt = {dt:g} does not resolve the highest sum frequency 2ω_max = {w_sum:g} "
            f"(need dt < π/(2ω_max) = {np.pi / w_sum:g})"
        )
    if w_sum * dt > 2.0 * np.pi / samples_per_period:
        warnings.warn(
            f"dt = {dt:g} gives only {2 * np.pi / (w_sum * dt):.1f} samples per period of the "
            f"highest sum frequency; maxima and crests are under-resolved "
            f"(dt <= {2 * np.pi / (samples_per_period * w_sum):g} recommended)",
            UserWarning,
            stacklevel=2,
        )


def _synthesizer(
    t: NDArray[np.float64],
    omega: NDArray[np.float64],
    a_plus: NDArray,
    a_minus: NDArray,
    *,
    checked: bool = False,
) -> Synthesizer:
    """The cached :class:`Synthesizer` for these times, frequencies and kernels.

    An entry is found by comparing the arrays with the stored copies
    (``numpy.array_equal``, a memory comparison) instead of hashing them; the kernels are validated
    (:func:`check_kernels`) only when an entry is made, unless ``checked``.
    """
    for key, (tc, wc, apc, amc, synth) in _SYNTH_CACHE.items():
        if (
            tc.shape == t.shape
            and wc.shape == omega.shape
            and np.array_equal(wc, omega)
            and (apc is a_plus or np.array_equal(apc, a_plus))
            and (amc is a_minus or np.array_equal(amc, a_minus))
            and np.array_equal(tc, t)
        ):
            _SYNTH_CACHE.move_to_end(key)
            return synth
    if not checked:
        a_plus, a_minus = check_kernels(a_plus, a_minus, omega.size)
    synth = Synthesizer(t, omega, a_plus, a_minus)
    entry = tuple(np.array(x, dtype=float, copy=True) for x in (t, omega, a_plus, a_minus))
    for x in entry:
        x.setflags(write=False)
    _SYNTH_CACHE[object()] = (*entry, synth)
    while len(_SYNTH_CACHE) > _CACHE_SIZE:
        _SYNTH_CACHE.popitem(last=False)
    return synth


@chunked_over(1 << 21)  # bounded memory for long records: blocks of 2M time samples
def elevation(
    t: ArrayLike,
    omega: ArrayLike,
    amplitude: ArrayLike,
    phase: ArrayLike,
    profile: object | None = None,
    g: float = 9.81,
    depth: float | None = None,
    theta: ArrayLike | None = None,
    *,
    kernels: tuple[ArrayLike, ArrayLike] | None = None,
    method: str = "fast",
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Linear and second-order elevation at ``x = 0``.

    Implements ``ζ₁ = Σ a_i cos ψ_i`` and
    ``ζ₂ = Σ_i Σ_j a_i a_j [A⁺_ij cos(ψ_i+ψ_j) + A⁻_ij cos(ψ_i−ψ_j)]`` with
    ``ψ_i = −ω_i t + θ_i``.  The kernels for the same ``omega``, ``profile``,
    ``g`` and ``depth`` are computed once (:func:`compute_kernels`) and reused, as is
    the NUFFT set-up for the same times (found by comparing the arrays, not
    hashing them), so repeated calls cost the synthesis alone.

    Parameters
    ----------
    t : array_like, shape (Nt,)
        Times, s.
    omega, amplitude, phase : array_like, shape (N,)
        Angular frequencies (rad/s), amplitudes (m), phases (rad).
    profile : Profile, optional
        Current profile (surface frame); needed unless ``kernels`` is given.
    g : float
        Gravitational acceleration.
    depth : float or None
        Water depth, m (flat bed at ``z = −depth``); ``None``: deep water.
    theta : array_like, shape (N,), optional
        Direction of travel of each component (radians, counter-clockwise
        from +x): the short-crested sea at the point ``x = 0``, with the
        kernels of :func:`estuarywaves.physics.second_order.directional_kernels`.
        ``None``: long-crested, every component along +x.  At a point the
        directions enter only through the kernels, so the synthesis is the
        same exact one.
    kernels : (A_plus, A_minus), optional
        Explicit kernels, each (N, N), 1/m.
    method : {"fast", "direct"}
        ``"fast"``: exact NUFFT synthesis; ``"direct"``: the double sum.

    Returns
    -------
    zeta1, zeta2 : ndarray, shape (Nt,)
        Elevations, m.

    Examples
    --------
    >>> import estuarywaves as ew
    >>> zeta1, zeta2 = ew.elevation([0.0], [1.0], [0.1], [0.0], ew.uniform(), g=1.0)
    >>> round(float(zeta1[0]), 6), round(float(zeta2[0]), 6)  # a and a² k/2 (Stokes)
    (0.1, 0.005)
    """
    omega, amplitude, phase = check_components(omega, amplitude, phase)
    t = np.asarray(t, dtype=float)
    if method not in ("fast", "direct"):
        raise ValueError(f"elevation: method must be 'fast' or 'direct', got {method!r}")
    if kernels is None:
        if profile is None:
            raise ValueError("elevation: give a profile or explicit kernels")
        a_plus, a_minus = compute_kernels(omega, profile, g, depth, theta)
        checked = True
    else:
        a_plus, a_minus = np.asarray(kernels[0]), np.asarray(kernels[1])
        if np.iscomplexobj(a_plus) or np.iscomplexobj(a_minus):
            check_kernels(a_plus, a_minus, omega.size)  # raises: kernels are real
        checked = False
    if method == "direct":
        return elevation_direct(t, omega, amplitude, phase, a_plus, a_minus)
    return _synthesizer(t, omega, a_plus, a_minus, checked=checked)(amplitude, phase)


def realisation(
    sea: SeaState,
    t: ArrayLike,
    seed: int,
    index: int = 0,
    random_amplitudes: bool = True,
    method: str = "fast",
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """``(ζ₁, ζ₂)`` of realisation ``index`` of ``seed`` on times ``t`` (see :func:`elevation`)."""
    amplitude, phase = random_components(sea, seed, index, random_amplitudes)
    return elevation(
        t, sea.omega, amplitude, phase, kernels=(sea.a_plus, sea.a_minus), method=method
    )
