"""Elevation text files (io.elevation_text): units, offsets, half-hour zones to UTC."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

import estuarywaves.io as eio


def test_elevation_text_centimetres_and_offset(tmp_path):
    t0 = np.datetime64("2020-06-01T20:45:00", "ns")
    t = t0 + np.arange(64) * np.timedelta64(500, "ms")
    eta_cm = 10.0 * np.sin(2 * np.pi * np.arange(64) / 16.0)
    lines = ["time, elevation [cm]"] + [
        f"{np.datetime_as_string(ti, unit='ms')}, {e:.6f}" for ti, e in zip(t, eta_cm, strict=True)
    ]
    p = tmp_path / "eta.csv"
    p.write_text("\n".join(lines) + "\n")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ds = eio.read_elevation(p, timezone="UTC−03:30")
    np.testing.assert_allclose(ds["eta"].values, np.round(eta_cm, 6) * 0.01, atol=1e-12)
    assert ds["time"].values[0] == np.datetime64("2020-06-02T00:15:00", "ns")


def _eta_lines(times: list[str]) -> list[str]:
    return ["time, eta [m]"] + [f"{t}, {0.1 * np.sin(i / 3):.5f}" for i, t in enumerate(times)]


@pytest.mark.parametrize("offset", ["-03:30", "-0330"])
def test_elevation_text_iso_offsets_are_converted_to_utc(tmp_path, offset):
    t0 = np.datetime64("2020-06-01T20:45:00", "ms")
    stamps = [np.datetime_as_string(t0 + i * np.timedelta64(500, "ms"), unit="ms") + offset
              for i in range(64)]
    p = tmp_path / "eta.csv"
    p.write_text("\n".join(_eta_lines(stamps)) + "\n")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ds = eio.read_elevation(p)
    assert ds["time"].values[0] == np.datetime64("2020-06-02T00:15:00", "ns")
    assert ds.attrs["time_zone"] == "UTC"


@pytest.mark.parametrize(
    ("start", "timezone"),
    [("2020-06-01T20:45:00-03:30", None), ("2020-06-01T20:45:00", "UTC−03:30")],
)
def test_elevation_text_seconds_from_a_local_start(tmp_path, start, timezone):
    p = tmp_path / "eta.csv"
    p.write_text("\n".join(_eta_lines([f"{0.5 * i:.1f}" for i in range(64)])) + "\n")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ds = eio.read_elevation(p, start=start, timezone=timezone)
    assert ds["time"].values[0] == np.datetime64("2020-06-02T00:15:00", "ns")
    assert ds["time"].values[-1] == np.datetime64("2020-06-02T00:15:31.5", "ns")
