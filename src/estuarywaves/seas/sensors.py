r"""What a sensor records: sea states for fixed, surface-following and filtered sensors.

A prediction compared with a measurement is made for the sensor that
measured.  :func:`sensor_sea` turns the engine's (Eulerian, fixed-point)
:class:`~estuarywaves.seas.random_sea.SeaState` into the sea state of the
record the sensor writes, so that the exact skewness from the kernels
(:func:`estuarywaves.theory.second_order_skewness`) and the Monte Carlo
ensemble (:func:`estuarywaves.seas.ensemble.run_ensemble`) apply unchanged:

``fixed``
    unchanged (a laser, radar or acoustic surface tracker).
``surface_following``
    the Lagrangian kernels of :func:`estuarywaves.physics.lagrangian.lagrangian_kernels`.
``waverider`` (and any filtered sensor)
    surface-following, then the instrument's filter: a linear filter of
    gain ``|H(ω)|`` and linear phase (a pure delay ``τ``, which shifts the
    record in time and changes no statistic) turns ``a_i cos ψ_i`` into
    ``|H(ω_i)| a_i cos(ψ_i − ω_i τ)``, the sum term of a pair into
    ``|H(ω_i + ω_j)|`` times itself and the difference term into
    ``|H(|ω_i − ω_j|)|`` times itself (delayed alike).  In terms of the
    filtered linear amplitudes ``b_i = |H(ω_i)| a_i`` the record is a
    second-order sea with variances ``|H_i|² v_i`` and kernels

    .. math:: A^±_{f,ij} = A^±_{ij} \, |H(ω_i ± ω_j)| / (|H(ω_i)| |H(ω_j)|).

    This needs ``|H(ω_i)| > 0`` at every component (true of a Butterworth
    band-pass at every ``ω > 0``); the division is exact, not an approximation.

The filter is an :class:`InstrumentResponse`: Butterworth magnitudes
``|H| = [1 + (f_c/f)^{2n}]^{−1/2}`` (high-pass) and ``[1 + (f/f_c)^{2n}]^{−1/2}``
(low-pass), −3 dB at ``f_c`` and ``6n`` dB per octave beyond it, and a delay.
:data:`DATAWELL_MKIII` is the Datawell DWR-MkIII heave filter as its manual
states it: phase-linear, −3 dB at 0.033 Hz, 24 dB/octave below (``n = 4``),
delay 133.3 s; the manual's high-frequency roll-off (above the band CDIP
reports, 0.58 Hz) is not modelled (``lowpass_hz=None``).  Give another
response for another instrument.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from estuarywaves.physics.dispersion import wavenumber
from estuarywaves.physics.lagrangian import lagrangian_kernels
from estuarywaves.seas.random_sea import SeaState

__all__ = ["SENSOR_MODELS", "InstrumentResponse", "DATAWELL_MKIII", "filter_kernels",
           "sensor_sea"]

#: Sensor models of :func:`sensor_sea`.
SENSOR_MODELS = ("fixed", "surface_following", "waverider")


@dataclass(frozen=True)
class InstrumentResponse:
    """A phase-linear instrument filter (see the module docstring).

    Attributes
    ----------
    name : str
    highpass_hz, lowpass_hz : float or None
        −3 dB corner frequencies, Hz (None: no such side).
    highpass_order, lowpass_order : int
        Butterworth orders ``n`` (``6n`` dB per octave).
    delay_s : float
        Group delay, s (a time shift of the record; no effect on statistics).
    source : str
        Where the numbers come from.
    """

    name: str
    highpass_hz: float | None = None
    highpass_order: int = 4
    lowpass_hz: float | None = None
    lowpass_order: int = 4
    delay_s: float = 0.0
    source: str = ""

    def gain(self, f: ArrayLike) -> NDArray[np.float64]:
        """``|H(f)|`` at frequencies ``f`` (Hz, ≥ 0); 0 at ``f = 0`` with a high-pass."""
        f = np.abs(np.asarray(f, dtype=float))
        g = np.ones_like(f)
        if self.highpass_hz:
            with np.errstate(divide="ignore"):
                r = np.where(f > 0, self.highpass_hz / np.where(f > 0, f, 1.0), np.inf)
            g = g / np.sqrt(1.0 + r ** (2 * self.highpass_order))
        if self.lowpass_hz:
            g = g / np.sqrt(1.0 + (f / self.lowpass_hz) ** (2 * self.lowpass_order))
        return g

    def gain_omega(self, omega: ArrayLike) -> NDArray[np.float64]:
        """``|H|`` at angular frequencies ``omega`` (rad/s)."""
        return self.gain(np.asarray(omega, dtype=float) / (2.0 * np.pi))


#: The Datawell DWR-MkIII heave filter (Datawell DWR-MkIII manual).
DATAWELL_MKIII = InstrumentResponse(
    name="Datawell DWR-MkIII", highpass_hz=0.033, highpass_order=4, lowpass_hz=None,
    delay_s=133.3,
    source="Datawell DWR-MkIII manual: phase-linear, -3 dB at 0.033 Hz, 24 dB/octave below, "
    "filter delay 133.3 s (CDIP XYZ/FilterDelay)",
)


def filter_kernels(
    omega: ArrayLike, variance: ArrayLike, a_plus: ArrayLike, a_minus: ArrayLike,
    response: InstrumentResponse,
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Variances and kernels of the filtered record (module docstring).

    Returns
    -------
    variance_f : ndarray, shape (N,)
        ``|H(ω_i)|² v_i``, m².
    a_plus_f, a_minus_f : ndarray, shape (N, N)
        1/m; diagonal of ``a_minus_f`` zero.
    """
    w = np.asarray(omega, dtype=float)
    h = response.gain_omega(w)
    if np.any(h <= 0):
        raise ValueError(f"filter_kernels: {response.name} has zero gain at a component "
                         f"({w[h <= 0].min():g} rad/s)")
    hh = np.outer(h, h)
    gp = response.gain_omega(w[:, None] + w[None, :])
    gm = response.gain_omega(np.abs(w[:, None] - w[None, :]))
    ap = np.asarray(a_plus, dtype=float) * gp / hh
    am = np.asarray(a_minus, dtype=float) * gm / hh
    np.fill_diagonal(am, 0.0)
    return np.asarray(variance, dtype=float) * h**2, ap, am


def sensor_sea(
    sea: SeaState, sensor: str, *, response: InstrumentResponse | None = None,
    omega_hull: ArrayLike | None = None,
) -> SeaState:
    """The sea state of the record written by ``sensor`` (module docstring).

    Parameters
    ----------
    sea : SeaState
        Eulerian sea state with its profile (or ``k`` and a profile of zero current).
    sensor : {"fixed", "surface_following", "waverider"}
    response : InstrumentResponse, optional
        The filter of a ``waverider`` (default :data:`DATAWELL_MKIII`); with
        ``surface_following`` it is applied too when given.
    omega_hull : array_like, shape (N,), optional
        Frequencies of the hull's excursion (absolute frequencies for a
        moored hull; default the intrinsic ones).

    Returns
    -------
    SeaState
        A copy with ``energy``, ``a_plus`` and ``a_minus`` of the sensor's record.
    """
    if sensor not in SENSOR_MODELS:
        raise ValueError(f"sensor must be one of {', '.join(SENSOR_MODELS)}, got {sensor!r}")
    if sensor == "fixed":
        return sea
    profile = sea.profile
    if profile is None:
        from estuarywaves.physics.profiles import uniform

        profile = uniform()
    k = sea.k if sea.k is not None else wavenumber(sea.omega, profile, g=sea.g, depth=sea.depth)
    ap, am = lagrangian_kernels(sea.omega, sea.a_plus, sea.a_minus, profile, sea.g, sea.depth,
                                k=k, omega_hull=omega_hull)
    energy = sea.energy
    if sensor == "waverider" or response is not None:
        energy, ap, am = filter_kernels(sea.omega, energy, ap, am, response or DATAWELL_MKIII)
    return dataclasses.replace(sea, energy=energy, a_plus=ap, a_minus=am)
