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

A filter whose phase is not linear (a causal IIR filter, such as a
Spotter's) shifts each bound pair against its carriers: with ``φ = arg H``
and ``δ±_ij = φ(ω_i ± ω_j) − φ(ω_i) ∓ φ(ω_j)``, the pair becomes
``|H(ω_i ± ω_j)| A±_ij [cos δ± cos(ψ'_i ± ψ'_j) + sin δ± sin(ψ'_i ± ψ'_j)]``
in the filtered phases ``ψ'_i = ψ_i − φ(ω_i)``.  The in-phase kernels

.. math:: A^±_{f,ij} = A^±_{ij} \, |H(ω_i ± ω_j)| \cos δ^±_{ij} / (|H(ω_i)| |H(ω_j)|)

are returned (``cos δ = 1`` for a phase-linear filter: the form above); the
quadrature part (``sin δ``) adds nothing to the leading-order skewness,
since ``E[ζ₁² sin(ψ_i ± ψ_j)] = 0`` for uniform phases, and
:func:`filter_kernels` returns it on request.  A sea state built from the
in-phase kernels therefore has the filtered record's exact second-order
skewness; its crests (Monte Carlo) lack the quadrature part.  :func:`sensor_sea`
keeps the quadrature kernels too (``b_plus``, ``b_minus``), so that the exact
tails of :func:`estuarywaves.theory.second_order_tails` have them.

The filter is an :class:`InstrumentResponse`: Butterworth magnitudes
``|H| = [1 + (f_c/f)^{2n}]^{−1/2}`` (high-pass) and ``[1 + (f/f_c)^{2n}]^{−1/2}``
(low-pass), −3 dB at ``f_c`` and ``6n`` dB per octave beyond it, and a delay.
:data:`DATAWELL_MKIII` is the Datawell DWR-MkIII heave filter as its manual
states it: phase-linear, −3 dB at 0.033 Hz, 24 dB/octave below (``n = 4``),
delay 133.3 s; the manual's high-frequency roll-off (above the band CDIP
reports, 0.58 Hz) is not modelled (``lowpass_hz=None``).  Give another
response for another instrument.

:class:`DigitalResponse` is a causal digital filter given by its second-order
sections at a sample rate (``scipy.signal.sosfreqz``).
:func:`spotter_response` builds a Sofar Spotter's processing of its GPS
vertical velocity into heave as Sofar's own open-source re-implementation of
the on-board pipeline states it (``roguewave``, module
``timeseries_analysis.pipeline``, ``DEFAULT_SPOTTER_PIPELINE``; Sofar Ocean,
Apache-2.0): at 2.5 Hz, an exponential filter on the velocity's successive
differences (smoothing factor ``α = 0.004``: the first-order high-pass
``(1 − α)(1 − z⁻¹)/(1 − (1 − α) z⁻¹)``, −3 dB near 0.0016 Hz), a fourth-order
time integration (Adams–Moulton; its response differs from an exact
integral by less than 0.2 % in amplitude below 0.2 Hz and by a pure delay
in phase, so it is not modelled), then a fourth-order Butterworth high-pass
at 0.04 Hz applied forward only (``scipy.signal.butter(4, 0.04, 'high',
fs=2.5)``, ``sosfilt``): causal, not phase-linear.  :data:`SPOTTER` is that
response with those documented defaults; each is a parameter of
:func:`spotter_response`.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from estuarywaves.physics.dispersion import wavenumber
from estuarywaves.physics.lagrangian import lagrangian_kernels
from estuarywaves.seas.random_sea import SeaState

__all__ = ["SENSOR_MODELS", "InstrumentResponse", "DigitalResponse", "DATAWELL_MKIII",
           "SPOTTER", "spotter_response", "filter_kernels", "sensor_sea", "Response"]

#: Sensor models of :func:`sensor_sea`.
SENSOR_MODELS = ("fixed", "surface_following", "waverider", "spotter")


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

    def response_omega(self, omega: ArrayLike) -> NDArray[np.complex128]:
        """``H = |H| e^{−iωτ}`` (phase-linear) at ``omega`` (rad/s; negative: conjugate)."""
        w = np.asarray(omega, dtype=float)
        return self.gain_omega(w) * np.exp(-1j * w * self.delay_s)


@dataclass(frozen=True)
class DigitalResponse:
    """A causal digital filter: second-order sections at a sample rate.

    Attributes
    ----------
    name : str
    sos : tuple of 6-tuples
        Second-order sections ``(b0, b1, b2, 1, a1, a2)`` (``scipy.signal`` layout).
    sample_rate_hz : float
        Hz.
    source : str
        Where the filter comes from.
    """

    name: str
    sos: tuple[tuple[float, ...], ...]
    sample_rate_hz: float
    source: str = ""

    def response(self, f: ArrayLike) -> NDArray[np.complex128]:
        """``H(e^{i 2π f/fs})`` at frequencies ``f`` (Hz; negative: the conjugate)."""
        from scipy.signal import sosfreqz

        f = np.asarray(f, dtype=float)
        flat = np.abs(f).ravel()
        if flat.size == 0:
            return np.zeros(f.shape, dtype=complex)
        _, h = sosfreqz(np.asarray(self.sos, dtype=float), worN=flat, fs=self.sample_rate_hz)
        h = h.reshape(f.shape)
        return np.where(f < 0, np.conj(h), h)

    def gain(self, f: ArrayLike) -> NDArray[np.float64]:
        """``|H(f)|`` (Hz)."""
        return np.abs(self.response(f))

    def gain_omega(self, omega: ArrayLike) -> NDArray[np.float64]:
        """``|H|`` at angular frequencies ``omega`` (rad/s)."""
        return self.gain(np.asarray(omega, dtype=float) / (2.0 * np.pi))

    def response_omega(self, omega: ArrayLike) -> NDArray[np.complex128]:
        """``H`` at angular frequencies ``omega`` (rad/s)."""
        return self.response(np.asarray(omega, dtype=float) / (2.0 * np.pi))


#: An instrument filter: phase-linear Butterworth or causal digital.
Response = InstrumentResponse | DigitalResponse


def spotter_response(
    highpass_hz: float = 0.04, highpass_order: int = 4, smoothing_factor: float = 0.004,
    sample_rate_hz: float = 2.5,
) -> DigitalResponse:
    """A Sofar Spotter's heave processing (module docstring), with its documented defaults.

    Parameters
    ----------
    highpass_hz, highpass_order : float, int
        The forward (causal) Butterworth high-pass: −3 dB frequency, Hz, and order.
    smoothing_factor : float
        ``α`` of the exponential filter of the velocity differences (0 < α < 1).
    sample_rate_hz : float
        Hz.

    Returns
    -------
    DigitalResponse
        Sections: the Butterworth high-pass, then
        ``(1 − α)(1 − z⁻¹)/(1 − (1 − α) z⁻¹)``.
    """
    from scipy.signal import butter

    if not 0.0 < smoothing_factor < 1.0:
        raise ValueError(f"smoothing_factor must be in (0, 1), got {smoothing_factor}")
    sos = butter(int(highpass_order), float(highpass_hz), btype="high", output="sos",
                 fs=float(sample_rate_hz))
    c = 1.0 - float(smoothing_factor)
    sections = [tuple(float(x) for x in row) for row in sos]
    sections.append((c, -c, 0.0, 1.0, -c, 0.0))
    return DigitalResponse(
        name="Sofar Spotter heave", sos=tuple(sections), sample_rate_hz=float(sample_rate_hz),
        source=("Sofar roguewave timeseries_analysis.pipeline DEFAULT_SPOTTER_PIPELINE: "
                f"exponential_delta (smoothing {smoothing_factor:g}), integrate, sos forward "
                f"butter({highpass_order}, {highpass_hz:g} Hz, high, fs={sample_rate_hz:g})"),
    )


#: The Datawell DWR-MkIII heave filter (Datawell DWR-MkIII manual).
DATAWELL_MKIII = InstrumentResponse(
    name="Datawell DWR-MkIII", highpass_hz=0.033, highpass_order=4, lowpass_hz=None,
    delay_s=133.3,
    source="Datawell DWR-MkIII manual: phase-linear, -3 dB at 0.033 Hz, 24 dB/octave below, "
    "filter delay 133.3 s (CDIP XYZ/FilterDelay)",
)

#: A Sofar Spotter's heave processing with the documented defaults (:func:`spotter_response`).
SPOTTER = spotter_response()


def filter_kernels(
    omega: ArrayLike, variance: ArrayLike, a_plus: ArrayLike, a_minus: ArrayLike,
    response: Response, *, quadrature: bool = False,
) -> tuple[NDArray[np.float64], ...]:
    """Variances and kernels of the filtered record (module docstring).

    Returns
    -------
    variance_f : ndarray, shape (N,)
        ``|H(ω_i)|² v_i``, m².
    a_plus_f, a_minus_f : ndarray, shape (N, N)
        In-phase kernels, 1/m; diagonal of ``a_minus_f`` zero.
    b_plus_f, b_minus_f : ndarray, shape (N, N)
        Only with ``quadrature=True``: the kernels of ``sin(ψ'_i ± ψ'_j)``
        (``A± |H(ω_i ± ω_j)| sin δ± / (|H_i||H_j|)``; zero for a phase-linear
        filter), 1/m.
    """
    w = np.asarray(omega, dtype=float)
    hc = response.response_omega(w)
    h = np.abs(hc)
    if np.any(h <= 0):
        raise ValueError(f"filter_kernels: {response.name} has zero gain at a component "
                         f"({w[h <= 0].min():g} rad/s)")
    hh = np.outer(h, h)
    phi = np.angle(hc)
    hp = response.response_omega(w[:, None] + w[None, :])
    hm = response.response_omega(w[:, None] - w[None, :])
    dp = np.angle(hp) - phi[:, None] - phi[None, :]
    dm = np.angle(hm) - phi[:, None] + phi[None, :]
    ap0 = np.asarray(a_plus, dtype=float) * np.abs(hp) / hh
    am0 = np.asarray(a_minus, dtype=float) * np.abs(hm) / hh
    ap, am = ap0 * np.cos(dp), am0 * np.cos(dm)
    np.fill_diagonal(am, 0.0)
    v = np.asarray(variance, dtype=float) * h**2
    if not quadrature:
        return v, ap, am
    bp, bm = ap0 * np.sin(dp), am0 * np.sin(dm)
    np.fill_diagonal(bm, 0.0)
    return v, ap, am, bp, bm


def sensor_sea(
    sea: SeaState, sensor: str, *, response: Response | None = None,
    omega_hull: ArrayLike | None = None, omega_record: ArrayLike | None = None,
) -> SeaState:
    """The sea state of the record written by ``sensor`` (module docstring).

    Parameters
    ----------
    sea : SeaState
        Eulerian sea state with its profile (or ``k`` and a profile of zero current).
    sensor : {"fixed", "surface_following", "waverider", "spotter"}
    response : InstrumentResponse or DigitalResponse, optional
        The filter of a ``waverider`` (default :data:`DATAWELL_MKIII`) or a
        ``spotter`` (default :data:`SPOTTER`); with ``surface_following`` it is
        applied too when given.
    omega_hull : array_like, shape (N,), optional
        Frequencies of the hull's excursion (absolute frequencies for a
        moored hull; default the intrinsic ones).
    omega_record : array_like, shape (N,), optional
        Frequencies of the components in the record, at which the filter acts
        (absolute frequencies for a moored buoy; default ``sea.omega``).

    Returns
    -------
    SeaState
        A copy with ``energy``, ``a_plus`` and ``a_minus`` of the sensor's
        record, and ``b_plus``, ``b_minus`` its quadrature kernels where the
        filter's phase is not linear (else ``None``).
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
    energy, bp, bm = sea.energy, None, None
    if sensor in ("waverider", "spotter") or response is not None:
        default = SPOTTER if sensor == "spotter" else DATAWELL_MKIII
        w = sea.omega if omega_record is None else np.asarray(omega_record, dtype=float)
        energy, ap, am, bp, bm = filter_kernels(w, energy, ap, am, response or default,
                                                quadrature=True)
        size = max(float(np.max(np.abs(ap))), float(np.max(np.abs(am))), 1e-300)
        if max(float(np.max(np.abs(bp))), float(np.max(np.abs(bm)))) <= 1e-12 * size:
            bp = bm = None  # phase-linear: no quadrature part (to round-off of the phases)
    return dataclasses.replace(sea, energy=energy, a_plus=ap, a_minus=am, b_plus=bp, b_minus=bm)
