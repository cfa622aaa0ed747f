"""Components sampled from a buoy record's directional moments keep the record's moments and
its bulk mean direction."""

from __future__ import annotations

import numpy as np

from estuarywaves.seas import directional_sampling as dsamp
from estuarywaves.seas import directions
from support.sample_paths import SAMPLE


def test_buoy_record_end_to_end():
    # CDIP 067, first record: the sampled components' energy-weighted moments (engine
    # convention) match the record's, Σ E(f) c(f) df / m0, converted by the closed-form
    # map; and the mean direction converted back is the file's bulk mean direction
    import estuarywaves.io as eio

    ds = eio.read_spectra(SAMPLE / "067.20201225_1200.20201225_1600.nc").isel(time=0)
    f, e, df = ds["freq"].values, ds["efth"].values, ds["df"].values
    mom = [ds[v].values for v in ("a1", "b1", "a2", "b2")]
    s_omega, tg, table = dsamp.spreading_from_file_moments(f, *mom, n_theta=720)
    w = np.linspace(2 * np.pi * f[0], 2 * np.pi * f[-1], 4000)
    s_w = np.interp(w / (2 * np.pi), f, e) / (2 * np.pi)
    c = dsamp.directional_components(w, s_w, table, theta_grid=tg, spreading_omega=s_omega,
                                     n_frequencies=48, n_directions=32, random_amplitudes=False)
    got = np.array(dsamp.sampled_moments(c.theta, c.energy))
    # the same weighting on the components' own frequencies: the record's moments
    # interpolated linearly in frequency (as the D table is)
    fi = c.omega[::32] / (2 * np.pi)
    eng = directions.moments_nautical_to_engine(*[np.interp(fi, f, m) for m in mom])
    expect = np.array([np.sum(c.energy[::32] * m) / np.sum(c.energy[::32]) for m in eng])
    # measured with 32 directions: 8e-4, 4e-4 (first), 7e-3, 7e-3 (second moments)
    err = np.abs(got - expect)
    assert err[:2].max() < 2e-3 and err[2:].max() < 1.5e-2
    bulk_file = np.rad2deg(np.arctan2(np.sum(e * df * mom[1]), np.sum(e * df * mom[0]))) % 360
    bulk_sampled = directions.engine_to_nautical_from(np.arctan2(got[1], got[0]))
    # 233.4° in the file, 233.5° sampled; a convention error would be off by 90° or more
    assert abs((bulk_sampled - bulk_file + 180) % 360 - 180) < 0.5
