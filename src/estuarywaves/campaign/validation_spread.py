"""Short-crested predictions of ``validate``: the record of a directionally spread sea.

A spread ``D(θ; ω)`` about the mean direction (``θ = 0``, engine convention) is
sampled into ``n_components`` components, ``n_frequencies × DIRECTIONS`` on a
grid (:func:`estuarywaves.seas.directional_sampling.directional_components`),
with the directional kernels of the current along the mean direction
(:func:`estuarywaves.physics.second_order.directional.directional_kernels`).
Spreading weakens the set-down (``A⁻`` of two waves at an angle) and changes
the low-frequency term.  The record is the Eulerian elevation, filtered by the
sensor's instrument response for a ``waverider`` or ``spotter``
(:func:`estuarywaves.seas.sensors.filter_kernels`); the Lagrangian motion of a
surface-following hull is long-crested only, and a hull leaves the
leading-order skewness unchanged.

:func:`cos2s_spread` gives ``D = cos²ˢ(θ/2)`` (``--spread S``);
:func:`file_spread` the campaign's distribution from a spectra file's
directional moments (:func:`estuarywaves.campaign.inputs.sea_state_spreading`),
turned so that its mean direction is ``θ = 0``.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import xarray as xr
from numpy.typing import ArrayLike, NDArray

from estuarywaves.campaign.sensor_predictions import RESAMPLE_POINTS
from estuarywaves.campaign.shear_effect import resample
from estuarywaves.physics.dispersion import CriticalLayerWarning
from estuarywaves.physics.profiles import Profile
from estuarywaves.physics.second_order.directional import directional_kernels
from estuarywaves.seas.directional_sampling import directional_components
from estuarywaves.seas.sensors import DATAWELL_MKIII, SPOTTER, Response, filter_kernels
from estuarywaves.seas.spreading import cos2s

__all__ = ["DIRECTIONS", "Spread", "cos2s_spread", "file_spread", "short_crested_record"]

#: Directions per frequency bin of the short-crested sea.
DIRECTIONS = 8


@dataclass(frozen=True)
class Spread:
    """``D(θ; ω)`` about the mean direction: ``theta`` (nθ,), ``omega`` (nω,) rad/s,
    ``density`` (nω, nθ) 1/rad, and where it comes from."""

    theta: NDArray[np.float64]
    omega: NDArray[np.float64]
    density: NDArray[np.float64]
    source: str


@dataclass
class _Sea:
    energy: NDArray[np.float64]
    a_plus: NDArray[np.float64]
    a_minus: NDArray[np.float64]


@dataclass
class DirectionalRecord:
    """Variances and kernels of a short-crested record, and its frequencies (rad/s).

    ``diagonal`` is the discrete sea's ``A⁻_ii = 0`` (a component's neighbours in the
    arrays are other directions, not a continuum); ``discrete`` the sea itself.
    """

    sea: _Sea
    omega_record: NDArray[np.float64]
    warning: str = ""

    @property
    def diagonal(self) -> NDArray[np.float64]:
        return np.zeros(self.omega_record.size)

    @property
    def discrete(self) -> _Sea:
        return self.sea


def cos2s_spread(s: float, n_theta: int = 360) -> Spread:
    """``D(θ) = cos²ˢ(θ/2)`` normalised, the same at every frequency (``s > 0``)."""
    if not s > 0:
        raise ValueError(f"the spreading parameter s must be > 0, got {s}")
    theta = np.arange(n_theta) * (2 * np.pi / n_theta)
    d = cos2s(theta, np.zeros(2), np.full(2, float(s)))
    return Spread(theta, np.array([0.0, 1e3]), d, f"cos-2s, s = {s:g} (given)")


def file_spread(spectra: xr.Dataset, time: np.datetime64, wave_dir_from: float,
                band_hz: tuple[float, float]) -> Spread | None:
    """The campaign's ``D(θ; ω)`` of the spectrum at ``time`` (None: the file has none)."""
    from estuarywaves.campaign.config import CampaignConfig
    from estuarywaves.campaign.inputs import sea_state_spreading

    cfg = CampaignConfig(name="validate", output=Path("."), seed=0, spectra_files=(),
                         adcp_files=(), band_hz=band_hz)
    i = int(np.flatnonzero(spectra["time"].values == np.datetime64(time, "ns"))[0])
    spread, _ = sea_state_spreading(cfg, spectra, i, wave_dir_from)
    if spread is None:
        return None
    shift = int(round(spread.theta_mean / (spread.theta[1] - spread.theta[0])))
    return Spread(spread.theta, spread.omega, np.roll(spread.density, -shift, axis=1),
                  spread.source)


def short_crested_record(omega: ArrayLike, density: ArrayLike, spread: Spread, profile: Profile,
                         sensor: str, *, response: Response | None = None,
                         depth: float | None = None, g: float = 9.81,
                         n_components: int = 64) -> DirectionalRecord:
    """The short-crested record of a spectrum (module docstring).

    Parameters
    ----------
    omega, density : array_like
        ``S(ω)``, rad/s and m²·s.
    spread : Spread
    profile : Profile
        Current along the mean direction, surface frame.
    sensor : str
        ``waverider`` and ``spotter`` filter the record (``response`` or their default).
    depth, g, n_components
        m (None deep), m/s², components (``n_components // DIRECTIONS`` frequency bins).
    """
    n_f = max(4, int(n_components) // DIRECTIONS)
    om, dens = resample(np.asarray(omega, dtype=float), np.asarray(density, dtype=float),
                        RESAMPLE_POINTS)
    comp = directional_components(om, dens, spread.density, n_frequencies=n_f,
                                  n_directions=DIRECTIONS, theta_grid=spread.theta,
                                  spreading_omega=spread.omega)
    note = ""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", CriticalLayerWarning)
        ap, am = directional_kernels(comp.omega, comp.theta, profile, g, depth)
    for w in caught:
        if issubclass(w.category, CriticalLayerWarning):
            note = str(w.message)
        else:
            warnings.warn_explicit(w.message, w.category, w.filename, w.lineno)
    energy = np.asarray(comp.energy, dtype=float)
    if sensor in ("waverider", "spotter") or (response is not None and sensor != "fixed"):
        default = SPOTTER if sensor == "spotter" else DATAWELL_MKIII
        energy, ap, am = filter_kernels(comp.omega, energy, ap, am, response or default)
    return DirectionalRecord(_Sea(energy, ap, am), np.asarray(comp.omega, dtype=float), note)
