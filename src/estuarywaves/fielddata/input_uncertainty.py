r"""The measurement uncertainty of one sea state's inputs, from its files or from defaults.

Each input of a sea state has an uncertainty, taken from the file where the file
states it and otherwise from a documented default of the instrument class
(:class:`UncertaintyDefaults`, the campaign's ``[uncertainty]`` section); the
``*_source`` fields say which (``"file"``, ``"data"`` when it is computed
from the record itself, or ``"default"``).

* **Spectrum**: every band density of a Welch estimate is ``S χ²_ν/ν``, with
  ``ν`` the degrees of freedom of its averaging.  A Dataset states them as a
  variable ``dof`` (or ``degrees_of_freedom``) on ``time`` or ``(time, freq)``,
  or as an attribute of the same name.
* **ADCP velocity**: the ensemble-mean noise of each bin, from a variable
  ``velocity_std`` (m/s, on ``(time, bin)``), or ``single_ping_std`` (m/s,
  attribute or variable) over ``sqrt(pings)`` (``pings`` attribute or variable
  on ``time``).
* **Bin depth**: the height of the bins below the surface (sensor height,
  the tide, the side-lobe cut of the top bins), one shift of every bin, m.
* **Water depth**: by its source (``adcp``, ``buoy``, ``config``), m.
* **Direction**: the angle between the mean wave direction and the current, degrees.
* **Pairing**: the change of the current between the spectrum's time and the
  paired profile's (:func:`pairing_shift`, from the neighbouring ensembles).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import xarray as xr
from numpy.typing import NDArray

from estuarywaves.fielddata import pairing

__all__ = [
    "INPUTS",
    "COMMON_INPUTS",
    "UncertaintyDefaults",
    "InputUncertainty",
    "spectrum_dof",
    "velocity_std",
    "pairing_shift",
]

#: The inputs, in the order of every table.
INPUTS = ("spectrum", "adcp", "bin_depth", "depth", "direction", "pairing")

#: Inputs whose error is common to every sea state of a campaign (a calibration: the
#: sensor's height, the depth datum); the others are independent between sea states.
COMMON_INPUTS = ("bin_depth", "depth")


@dataclass(frozen=True)
class UncertaintyDefaults:
    """Defaults of the input uncertainties where the files do not state them.

    Attributes
    ----------
    spectrum_dof : float
        Degrees of freedom of each band density of a buoy spectrum (a 30-min
        record averaged over 16 half-overlapping segments: 32).
    velocity_std_m_s : float
        Ensemble-mean noise of one ADCP bin, m/s (a 600 kHz ADCP with 1 m bins,
        single-ping noise about 0.13 m/s, over about 40 pings).
    bin_depth_m : float
        Standard deviation of the height of the bins below the surface, m.
    depth_m : dict
        Standard deviation of the water depth by its source, m.
    direction_deg : float
        Standard deviation of the mean wave direction against the current, degrees.
    pairing : bool
        Whether the change of the current over the pairing offset is an input error.
    scale : float
        Multiplies every standard deviation (0: the inputs are taken as exact).
    """

    spectrum_dof: float = 32.0
    velocity_std_m_s: float = 0.02
    bin_depth_m: float = 0.1
    depth_m: dict = field(default_factory=lambda: {"adcp": 0.1, "buoy": 0.5, "config": 1.0})
    direction_deg: float = 5.0
    pairing: bool = True
    scale: float = 1.0


@dataclass
class InputUncertainty:
    """The uncertainty of one sea state's inputs (one standard deviation each).

    Attributes
    ----------
    spectrum_dof : ndarray, shape (n_freq,)
        Degrees of freedom of each band density of the sea state's spectrum.
    velocity_std : ndarray, shape (n_bins,)
        Noise of the along-wave current of each good bin, m/s.
    bin_depth_m, depth_m, direction_deg : float
        Standard deviations (m, m, degrees); ``depth_m`` 0 in deep water.
    pairing_shift : ndarray, shape (n_bins,)
        The along-wave current at the spectrum's time minus the paired
        profile's, m/s (one standard deviation of the pairing error).
    sources : dict
        ``{input: "file" | "data" | "default"}``.
    scale : float
        The multiplier of every standard deviation (``UncertaintyDefaults.scale``).
    """

    spectrum_dof: NDArray[np.float64]
    velocity_std: NDArray[np.float64]
    bin_depth_m: float
    depth_m: float
    direction_deg: float
    pairing_shift: NDArray[np.float64]
    sources: dict[str, str]
    scale: float = 1.0

    def columns(self) -> dict[str, object]:
        """The per-sea-state columns: the values used and where each came from."""
        out: dict[str, object] = {
            "input_spectrum_dof": float(np.median(self.spectrum_dof)),
            "input_velocity_std_m_s": float(np.max(self.velocity_std, initial=0.0)),
            "input_bin_depth_m": self.bin_depth_m,
            "input_depth_m": self.depth_m,
            "input_direction_deg": self.direction_deg,
            "input_pairing_m_s": float(np.max(np.abs(self.pairing_shift), initial=0.0)),
            "input_scale": self.scale,
        }
        out.update({f"input_{k}_source": v for k, v in self.sources.items()})
        return out


def _first(ds: xr.Dataset, names: tuple[str, ...]):
    for name in names:
        if name in ds.variables:
            return ds[name]
        if name in ds.attrs:
            return ds.attrs[name]
    return None


def _positive(value: NDArray, where: str) -> NDArray:
    v = np.asarray(value, dtype=float)
    if not np.all(np.isfinite(v)) or np.any(v <= 0):
        raise ValueError(f"{where}: expected finite positive values, got {v.ravel()[:4]}")
    return v


def spectrum_dof(spectra: xr.Dataset, i: int, freq_hz: NDArray, default: float
                 ) -> tuple[NDArray[np.float64], str]:
    """Degrees of freedom of spectrum ``i``'s band densities at ``freq_hz``, and their source.

    Parameters
    ----------
    spectra : xarray.Dataset
        The campaign's spectra (``freq`` in Hz); ``dof`` or ``degrees_of_freedom``
        as a variable on ``time`` or ``(time, freq)``, or an attribute.
    i : int
        Time index.
    freq_hz : ndarray
        The frequencies of the sea state's band, Hz.
    default : float
        Used when the file states nothing.

    Raises
    ------
    ValueError
        The stated degrees of freedom are not finite and positive (names the
        variable and the file).
    """
    found = _first(spectra, ("dof", "degrees_of_freedom"))
    f = np.asarray(freq_hz, dtype=float)
    if found is None:
        return np.full(f.size, float(default)), "default"
    where = f"{spectra.attrs.get('source_file', 'spectra')}: degrees of freedom"
    if isinstance(found, xr.DataArray):
        v = found.isel(time=i) if "time" in found.dims else found
        if "freq" in v.dims:
            vals = _positive(v.values, where)
            return np.interp(f, np.asarray(v["freq"].values, dtype=float), vals), "file"
        return np.full(f.size, float(_positive(v.values, where).ravel()[0])), "file"
    return np.full(f.size, float(_positive(np.asarray(found), where).ravel()[0])), "file"


def velocity_std(adcp: xr.Dataset, ensemble: int, n_bins: int, default: float
                 ) -> tuple[NDArray[np.float64], str]:
    """Ensemble-mean velocity noise of the ensemble's good bins (ascending z), and its source.

    ``velocity_std`` (m/s, on ``(time, bin)``), else ``single_ping_std`` over
    ``sqrt(pings)``, else ``default`` for every bin.  Bins the file marks with
    a non-finite noise are an error, never dropped.
    """
    where = f"{adcp.attrs.get('source_file', 'adcp')}: ensemble {ensemble}"
    std = _first(adcp, ("velocity_std",))
    if isinstance(std, xr.DataArray):
        e = adcp.isel(time=int(ensemble))
        good = np.asarray(e["good"].values, dtype=bool)
        z = np.asarray(e["z"].values, dtype=float)[good]
        vals = np.asarray(std.isel(time=int(ensemble)).values, dtype=float)[good][np.argsort(z)]
        vals = _positive(vals, f"{where}: velocity_std")
        return vals[: n_bins], "file"
    ping = _first(adcp, ("single_ping_std",))
    pings = _first(adcp, ("pings", "pings_per_ensemble"))
    if ping is not None and pings is not None:
        sp = ping.isel(time=int(ensemble)).values if isinstance(ping, xr.DataArray) else ping
        n = pings.isel(time=int(ensemble)).values if isinstance(pings, xr.DataArray) else pings
        sp = float(_positive(np.asarray(sp), f"{where}: single_ping_std").ravel()[0])
        n = float(_positive(np.asarray(n), f"{where}: pings").ravel()[0])
        return np.full(n_bins, sp / np.sqrt(n)), "file"
    return np.full(n_bins, float(default)), "default"


def pairing_shift(adcp: xr.Dataset, ensemble: int, z: NDArray, wave_dir_from: float,
                  dt_pair: float) -> NDArray[np.float64]:
    """The along-wave current's change from the profile's time to the spectrum's, m/s.

    ``−(du/dt) · dt_pair``, with ``du/dt`` the centred difference of the
    neighbouring ensembles (one-sided at the record's ends) interpolated on the
    bins ``z``; zeros without a neighbour.

    Parameters
    ----------
    adcp : xarray.Dataset
    ensemble : int
    z : ndarray
        The sea state's good bins, m, ascending.
    wave_dir_from : float
        Degrees, coming from.
    dt_pair : float
        Profile time − spectrum time, s.
    """
    nt = adcp.sizes["time"]
    lo, hi = max(int(ensemble) - 1, 0), min(int(ensemble) + 1, nt - 1)
    if lo == hi or dt_pair == 0:
        return np.zeros(np.size(z))
    t = adcp["time"].values
    span = float((t[hi] - t[lo]) / np.timedelta64(1, "s"))
    try:
        za, ua = pairing.along_wave_profile(adcp, lo, wave_dir_from)
        zb, ub = pairing.along_wave_profile(adcp, hi, wave_dir_from)
    except ValueError:
        return np.zeros(np.size(z))
    dudt = (np.interp(z, zb, ub) - np.interp(z, za, ua)) / span
    return -dudt * float(dt_pair)
