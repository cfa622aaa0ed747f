"""Sample files with the documented sentinels in every variable: a CDIP archive and NDBC
realtime spectra with their mean-direction companion."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import xarray as xr


def write_cdip_archive(path: Path, bad: float) -> Path:
    nt, nf = 3, 4
    f = np.array([0.05, 0.1, 0.15, 0.2])
    efth = np.full((nt, nf), 0.5)
    direc = np.full((nt, nf), 30.0)
    mom = {k: np.full((nt, nf), 0.2) for k in ("A1", "B1", "A2", "B2")}
    spread = np.full((nt, nf), 25.0)
    hs = np.full(nt, 1.0)
    efth[0, 1] = bad
    direc[1, 2] = bad
    for i, k in enumerate(mom):
        mom[k][i % nt, (i + 1) % nf] = bad
    spread[2, 3] = bad
    hs[1] = bad
    ds = xr.Dataset(
        {
            "waveEnergyDensity": (("waveTime", "waveFrequency"), efth),
            "waveMeanDirection": (("waveTime", "waveFrequency"), direc),
            **{f"wave{k}Value": (("waveTime", "waveFrequency"), v) for k, v in mom.items()},
            "waveSpread": (("waveTime", "waveFrequency"), spread),
            "waveHs": (("waveTime",), hs),
            "waveBandwidth": (("waveFrequency",), np.full(nf, 0.05)),
        },
        coords={
            "waveFrequency": f,
            "waveTime": ("waveTime", 1_600_000_000 + 1800 * np.arange(nt),
                         {"units": "seconds since 1970-01-01 00:00:00 UTC"}),
        },
    )
    ds.to_netcdf(path)
    return path


def write_ndbc_realtime(tmp_path: Path) -> Path:
    f = [0.05, 0.1, 0.15]
    head = "#YY  MM DD hh mm Sep_Freq  < spec_1 (freq_1) spec_2 (freq_2) spec_3 (freq_3) ... >"
    rows = [("2020 06 08 03 50", "0.225", ["0.100", "999.00", "0.300"]),
            ("2020 06 08 02 50", "9.999", ["0.100", "0.200", "0.300"])]
    p = tmp_path / "99999.data_spec"
    p.write_text("\n".join([head] + [
        f"{t} {sep} " + " ".join(f"{v} ({fi:.3f})" for v, fi in zip(vals, f, strict=True))
        for t, sep, vals in rows]) + "\n")
    dhead = "#YY  MM DD hh mm alpha1_1 (freq_1) alpha1_2 (freq_2) alpha1_3 (freq_3) ... >"
    drows = [("2020 06 08 03 50", ["30.0", "120.0", "999.0"]),
             ("2020 06 08 02 50", ["300.0", "210.0", "30.0"])]
    (tmp_path / "99999.swdir").write_text("\n".join([dhead] + [
        f"{t} " + " ".join(f"{v} ({fi:.3f})" for v, fi in zip(vals, f, strict=True))
        for t, vals in drows]) + "\n")
    return p
