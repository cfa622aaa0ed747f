"""The common ADCP layout (io.adcp_common): bin geometry and QC thresholds at their value."""

from __future__ import annotations

import warnings

import numpy as np

import estuarywaves.io as eio
from support.qc_flags import qc_flags_of


def _adcp(orientation: str, depth, r, *, ue=None, beam_angle=0.0, cell_size=1.0, **kw):
    depth = np.atleast_1d(np.asarray(depth, dtype=float))
    r = np.asarray(r, dtype=float)
    nt, nb = depth.size, r.size
    t = np.datetime64("2020-01-01T00:00", "ns") + np.arange(nt) * np.timedelta64(10, "m")
    ue = np.full((nt, nb), 0.1) if ue is None else np.asarray(ue, dtype=float)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return eio.adcp_dataset(
            "synthetic", t, r, ue, np.zeros((nt, nb)), transducer_depth=depth,
            orientation=orientation, beam_angle=beam_angle, cell_size=cell_size, fmt="test",
            **kw,
        )


def test_down_looking_geometry_and_bottom_track_depth():
    ds = _adcp("down", 2.0, [1.0, 2.0, 3.0], bottom_range=[12.0], instrument_height=None)
    np.testing.assert_allclose(ds["z"].values[0], [-3.0, -4.0, -5.0])
    np.testing.assert_allclose(ds["water_depth"].values, [14.0])
    up = _adcp("up", 10.0, [1.0, 2.0, 3.0], instrument_height=0.75)
    np.testing.assert_allclose(up["z"].values[0], [-9.0, -8.0, -7.0])
    np.testing.assert_allclose(up["height_above_bed"].values, [1.75, 2.75, 3.75])
    np.testing.assert_allclose(up["water_depth"].values, [10.75])


def test_surface_side_lobe_threshold_is_exclusive():
    # beam angle 0: the limit is D − Δ = 10 − 1 = 9 m exactly
    ds = _adcp("up", 10.0, [8.0, 9.0, 9.5])
    np.testing.assert_array_equal(qc_flags_of(ds, "surface_sidelobe")[0], [False, False, True])


def test_bed_side_lobe_threshold_is_exclusive():
    ds = _adcp("down", 2.0, [8.0, 9.0, 9.5], bottom_range=[10.0])
    np.testing.assert_array_equal(qc_flags_of(ds, "bed_sidelobe")[0], [False, False, True])


def test_bin_at_the_surface_is_flagged():
    # a bin centre exactly at z = 0 is not in the water
    ds = _adcp("up", 20.0, [19.0, 20.0], cell_size=0.5, beam_angle=0.0)
    np.testing.assert_array_equal(qc_flags_of(ds, "above_surface")[0], [False, True])


def test_min_depth_and_max_speed_are_inclusive_limits():
    ds = _adcp("up", [1.0, 0.999], [0.25], cell_size=0.1, min_depth=1.0)
    np.testing.assert_array_equal(qc_flags_of(ds, "out_of_water")[:, 0], [False, True])
    fast = _adcp("up", 10.0, [1.0, 2.0], ue=[[4.0, 4.0000001]], max_speed=4.0)
    np.testing.assert_array_equal(qc_flags_of(fast, "bad_velocity")[0], [False, True])
