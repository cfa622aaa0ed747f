"""The input uncertainties a sea state takes from its files, or from the defaults."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
import xarray as xr

from estuarywaves.fielddata import input_uncertainty, pairing

FREQ = np.linspace(0.05, 0.4, 8)


def _with(ds: xr.Dataset, extra: dict) -> xr.Dataset:
    """``ds`` with ``extra``: tuples as variables, anything else as attributes."""
    for name, value in extra.items():
        if isinstance(value, tuple):
            ds[name] = value
        else:
            ds.attrs[name] = value
    return ds


def _spectra(**extra) -> xr.Dataset:
    t = pd.date_range("2020-01-01", periods=3, freq="30min").values
    return _with(xr.Dataset({"efth": (("time", "freq"), np.ones((3, FREQ.size)))},
                            coords={"time": t, "freq": FREQ}), extra)


def test_spectrum_dof_default_when_the_file_states_none() -> None:
    dof, src = input_uncertainty.spectrum_dof(_spectra(), 1, FREQ, 32.0)
    assert src == "default"
    np.testing.assert_array_equal(dof, np.full(FREQ.size, 32.0))


def test_spectrum_dof_from_an_attribute_a_time_variable_and_a_band_variable() -> None:
    dof, src = input_uncertainty.spectrum_dof(_spectra(degrees_of_freedom=48), 0, FREQ, 32.0)
    assert src == "file" and np.all(dof == 48.0)
    dof, src = input_uncertainty.spectrum_dof(_spectra(dof=("time", [10.0, 20.0, 30.0])), 2,
                                              FREQ, 32.0)
    assert src == "file" and np.all(dof == 30.0)
    per_band = np.arange(1.0, FREQ.size + 1) * np.array([[1.0], [2.0], [3.0]])
    ds = _spectra(dof=(("time", "freq"), per_band))
    dof, _ = input_uncertainty.spectrum_dof(ds, 1, FREQ[2:5], 32.0)
    np.testing.assert_allclose(dof, per_band[1, 2:5])


def test_spectrum_dof_that_is_not_positive_is_an_error_naming_it() -> None:
    ds = _spectra(dof=("time", [10.0, -1.0, 30.0]))
    ds.attrs["source_file"] = "buoy.nc"
    with pytest.raises(ValueError, match="buoy.nc: degrees of freedom"):
        input_uncertainty.spectrum_dof(ds, 1, FREQ, 32.0)


def _adcp(n_time: int = 5, slope: float = 0.0, **extra) -> xr.Dataset:
    t = pd.date_range("2020-01-01", periods=n_time, freq="10min").values
    z = np.array([-8.0, -6.0, -4.0, -2.0])
    secs = (t - t[0]) / np.timedelta64(1, "s")
    ue = 0.1 + slope * secs[:, None] * (1 + z[None, :] / 10)
    ds = xr.Dataset({"u_east": (("time", "bin"), ue),
                     "u_north": (("time", "bin"), np.zeros_like(ue)),
                     "z": (("time", "bin"), np.broadcast_to(z, ue.shape).copy()),
                     "good": (("time", "bin"), np.ones(ue.shape, bool))},
                    coords={"time": t, "bin": np.arange(1, 5)})
    return _with(ds, extra)


def test_velocity_std_default_file_variable_and_pings() -> None:
    std, src = input_uncertainty.velocity_std(_adcp(), 1, 4, 0.02)
    assert src == "default" and np.all(std == 0.02)
    per_bin = np.tile([0.01, 0.02, 0.03, 0.04], (5, 1))
    std, src = input_uncertainty.velocity_std(_adcp(velocity_std=(("time", "bin"), per_bin)),
                                              2, 4, 0.02)
    assert src == "file"
    np.testing.assert_allclose(std, [0.01, 0.02, 0.03, 0.04])  # ascending z, as the bins
    std, src = input_uncertainty.velocity_std(_adcp(single_ping_std=0.12, pings=36), 0, 4, 0.02)
    assert src == "file"
    np.testing.assert_allclose(std, 0.02)


def test_velocity_std_that_is_not_finite_is_an_error() -> None:
    bad = np.full((5, 4), 0.02)
    bad[3, 1] = np.nan
    with pytest.raises(ValueError, match="ensemble 3: velocity_std"):
        input_uncertainty.velocity_std(_adcp(velocity_std=(("time", "bin"), bad)), 3, 4, 0.02)


def test_pairing_shift_of_a_current_changing_linearly_in_time() -> None:
    slope = 1e-5  # m/s per s at the surface
    ds = _adcp(slope=slope)
    z, _ = pairing.along_wave_profile(ds, 2, 270.0)
    for dt in (-600.0, 300.0):
        shift = input_uncertainty.pairing_shift(ds, 2, z, 270.0, dt)
        np.testing.assert_allclose(shift, -slope * (1 + z / 10) * dt, rtol=1e-9)
    # one-sided at the end of the record, none without a neighbour or an offset
    end = input_uncertainty.pairing_shift(ds, 4, z, 270.0, 600.0)
    np.testing.assert_allclose(end, -slope * (1 + z / 10) * 600.0, rtol=1e-9)
    assert not np.any(input_uncertainty.pairing_shift(ds, 2, z, 270.0, 0.0))
    assert not np.any(input_uncertainty.pairing_shift(_adcp(n_time=1), 0, z, 270.0, 600.0))


def test_columns_say_where_each_value_came_from() -> None:
    unc = input_uncertainty.InputUncertainty(
        np.full(4, 32.0), np.array([0.01, 0.03]), 0.1, 0.5, 5.0, np.array([0.0, -0.02]),
        {"spectrum": "file", "adcp": "default"})
    cols = unc.columns()
    assert cols["input_spectrum_source"] == "file" and cols["input_adcp_source"] == "default"
    assert cols["input_velocity_std_m_s"] == 0.03 and cols["input_pairing_m_s"] == 0.02
