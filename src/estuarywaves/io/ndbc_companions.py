"""NDBC directional companions: α1, α2, r1 and r2 per frequency, and the moments a1 … b2.

NDBC publishes the directional information of a spectrum in four companion
files: α1 (mean direction), α2 (principal direction), r1 and r2, the polar form
of the first four Fourier moments of
``D(α) = (1/π)[1/2 + r1 cos(α − α1) + r2 cos(2(α − α2))]``.  They are found by
NDBC's own names next to the density file, with the same stem:

=========  ==============================  ====================================
quantity   realtime (``41010.data_spec``)  historical (``41010w2019.txt.gz``)
=========  ==============================  ====================================
α1         ``41010.swdir``                 ``41010d2019.txt.gz``
α2         ``41010.swdir2``                ``41010i2019.txt.gz``
r1         ``41010.swr1``                  ``41010j2019.txt.gz``
r2         ``41010.swr2``                  ``41010k2019.txt.gz``
=========  ==============================  ====================================

or given explicitly (``companions={"alpha1": ..., "r1": ...}``).  Realtime r1
and r2 are 0-1 (two decimals); the historical ``j`` and ``k`` files give them in
hundredths (integers 0-100) and are scaled by 0.01.  Missing values, as NDBC
documents them: directions and r1/r2 ``999.0``.  Missing companions give a
non-directional Dataset; a companion whose times or frequencies differ from the
spectrum's is an error naming it.  The Dataset then holds ``dir`` (α1), ``dir2``
(α2), ``r1``, ``r2`` and the moments in the nautical coming-from angle α::

    a1 = r1 cos α1,  b1 = r1 sin α1,  a2 = r2 cos 2α2,  b2 = r2 sin 2α2,

which are ``∫ D(α) {cos α, sin α, cos 2α, sin 2α} dα`` of NDBC's ``D`` (the
convention of CDIP's a1 … b2; NDBC's technical documents write their own
Fourier coefficients in a mathematical angle instead, ``α1 = 270° − atan2(b1, a1)``).
Directions are in degrees clockwise from true north, the direction the waves
come **from**.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from pathlib import Path

import numpy as np
import xarray as xr
from numpy.typing import NDArray

from estuarywaves.io._common import (
    PathLike,
    ReadError,
    check_unit_interval,
    count_missing,
    moment_variables,
    moments_from_polar,
    read_head,
    warn,
)
from estuarywaves.io.formats import Format, Probe
from estuarywaves.io.ndbc_records import parse_historical, parse_realtime

__all__ = [
    "read_ndbc_directional_companion",
    "historical_kind",
    "find_companions",
    "attach_companions",
]

#: Directional companions: kind -> (variable, units, standard_name, long_name,
#: realtime suffix, historical letter).
_COMPANIONS = {
    "alpha1": (
        "dir",
        "degree",
        "sea_surface_wave_from_direction",
        "mean wave direction alpha1 per frequency (coming from, clockwise from true N)",
        "swdir",
        "d",
    ),
    "alpha2": (
        "dir2",
        "degree",
        None,
        "principal wave direction alpha2 per frequency (coming from, clockwise from true N)",
        "swdir2",
        "i",
    ),
    "r1": (
        "r1",
        "1",
        None,
        "first normalised polar coordinate of the Fourier coefficients",
        "swr1",
        "j",
    ),
    "r2": (
        "r2",
        "1",
        None,
        "second normalised polar coordinate of the Fourier coefficients",
        "swr2",
        "k",
    ),
}
_BY_SUFFIX = {v[4]: k for k, v in _COMPANIONS.items()}
_BY_LETTER = {v[5]: k for k, v in _COMPANIONS.items()}
_HISTORICAL = re.compile(r"^(?P<station>[0-9a-zA-Z]{5})(?P<letter>[wdijk])(?P<rest>\d{4}.*)$")


def historical_kind(path: PathLike) -> str | None:
    """The companion kind of an NDBC historical file name (``41010j2019.txt.gz`` → ``"r1"``).

    ``None`` for a spectral density (``w``) file or a name NDBC does not use.
    """
    m = _HISTORICAL.match(Path(path).name)
    if not m or m.group("letter").lower() == "w":
        return None
    return _BY_LETTER[m.group("letter").lower()]


def _companion_kind(path: PathLike) -> str:
    suffix = Path(path).suffix.lstrip(".").lower()
    if suffix in _BY_SUFFIX:
        return _BY_SUFFIX[suffix]
    kind = historical_kind(path)
    if kind is not None:
        return kind
    raise ReadError(
        path,
        "not an NDBC directional companion name: expected a realtime suffix "
        f"({', '.join('.' + v[4] for v in _COMPANIONS.values())}) or a historical "
        "name such as 41010d2019.txt.gz (d alpha1, i alpha2, j r1, k r2); give kind=",
    )


def read_ndbc_directional_companion(path: PathLike, kind: str | None = None) -> xr.DataArray:
    """Read one directional companion file, realtime or historical.

    Parameters
    ----------
    path : path
        Realtime ``.swdir``, ``.swdir2``, ``.swr1``, ``.swr2`` (``value (freq)``
        pairs, newest first) or historical ``d``, ``i``, ``j``, ``k`` file
        (the swden layout: a header of frequencies, one record per line).
    kind : {"alpha1", "alpha2", "r1", "r2"}, optional
        What the file holds; by default from its name.

    Returns
    -------
    xarray.DataArray
        dims ``(time, freq)``, time ascending, named ``dir`` (α1), ``dir2`` (α2),
        ``r1`` or ``r2``.  Directions in degrees (coming from, clockwise from
        true north), r1/r2 in 0-1.  Missing values as NDBC documents them,
        ``999``/``999.0`` (``999.00`` for r in realtime files), become NaN, as do
        directions outside 0-360° and r outside 0-1 (with a warning); all are
        counted in ``attrs["missing_values_replaced"]``.  The historical ``j``
        and ``k`` files give r in hundredths (integers 0-100), scaled by 0.01 here.

    Examples
    --------
    >>> from estuarywaves.io import read_ndbc_directional_companion
    >>> alpha1 = read_ndbc_directional_companion(sample_data / "41010.swdir")
    >>> alpha1.name, dict(alpha1.sizes), alpha1.attrs.get("units")
    ('dir', {'time': 149, 'freq': 46}, 'degree')
    >>> round(float(alpha1.isel(time=0, freq=10)), 1)
    72.0
    """
    if kind is None:
        kind = _companion_kind(path)
    if kind not in _COMPANIONS:
        raise ReadError(path, f"kind must be one of {', '.join(_COMPANIONS)}, got {kind!r}")
    name, units, std, long, _, _ = _COMPANIONS[kind]
    head = read_head(path, 512).lstrip()
    realtime = b"(" in head.split(b"\n", 1)[0]
    if realtime:
        time, freq, vals, _, n_missing, skipped = parse_realtime(
            path, with_sep=False, what=name, sentinels=(999.0,)
        )
        scale = 1.0
    else:
        time, freq, raw, skipped = parse_historical(path, name)
        vals, n_missing = count_missing(raw, (999.0,))
        scale = 0.01 if kind in ("r1", "r2") else 1.0
        vals = vals * scale
    if kind in ("r1", "r2"):
        vals, n_bad = check_unit_interval(path, vals, name)
    else:
        bad = np.isfinite(vals) & ((vals < 0) | (vals > 360))
        n_bad = int(bad.sum())
        if n_bad:
            warn(path, f"{name}: {n_bad} direction(s) outside 0-360 degrees set to NaN")
        vals = np.where(bad, np.nan, np.mod(vals, 360.0))
    order = np.argsort(time, kind="stable")
    attrs: dict[str, object] = {
        "units": units,
        "long_name": long,
        "missing_values_replaced": n_missing + n_bad,
        "records_skipped": skipped,
        "source_file": str(path),
    }
    if std:
        attrs["standard_name"] = std
    if scale != 1.0:
        attrs["comment"] = "file gives hundredths; scaled by 0.01"
    return xr.DataArray(
        vals[order],
        dims=("time", "freq"),
        coords={"time": time[order], "freq": freq},
        name=name,
        attrs=attrs,
    )


def find_companions(
    path: PathLike, companions: bool | Mapping[str, PathLike], *, historical: bool
) -> dict[str, Path]:
    """The companion files to use: found by NDBC's names next to ``path``, or given."""
    if companions is False or companions is None:
        return {}
    if companions is True:
        p = Path(path)
        found: dict[str, Path] = {}
        if historical:
            m = _HISTORICAL.match(p.name)
            if not m or m.group("letter").lower() != "w":
                return {}
            for kind, v in _COMPANIONS.items():
                letter = v[5] if m.group("letter") == "w" else v[5].upper()
                cp = p.with_name(m.group("station") + letter + m.group("rest"))
                if cp.is_file():
                    found[kind] = cp
        else:
            for kind, v in _COMPANIONS.items():
                cp = p.with_suffix("." + v[4])
                if cp.is_file():
                    found[kind] = cp
        return found
    if not isinstance(companions, Mapping):
        raise ReadError(path, f"companions must be True, False or a mapping, got {companions!r}")
    out: dict[str, Path] = {}
    for kind, cp in companions.items():
        if kind not in _COMPANIONS:
            raise ReadError(
                path, f"companions: unknown kind {kind!r}; expected {', '.join(_COMPANIONS)}"
            )
        if not Path(cp).is_file():
            raise ReadError(path, f"companions: {kind} file {cp} does not exist")
        out[kind] = Path(cp)
    return out


def _first_difference(a: NDArray, b: NDArray) -> str:
    only_a = np.setdiff1d(a, b)
    only_b = np.setdiff1d(b, a)
    parts = []
    if only_a.size:
        parts.append(f"{only_a.size} time(s) only in the companion (first {str(only_a[0])[:16]})")
    if only_b.size:
        parts.append(f"{only_b.size} time(s) only in the spectrum (first {str(only_b[0])[:16]})")
    if not parts:
        parts.append(f"{a.size} companion records against {b.size} spectra (duplicated times)")
    return "; ".join(parts)


def attach_companions(ds: xr.Dataset, path: PathLike, files: Mapping[str, Path]) -> xr.Dataset:
    """Add ``dir``, ``dir2``, ``r1``, ``r2`` and the moments ``a1 … b2`` from the companions."""
    if not files:
        return ds
    got: dict[str, NDArray[np.float64]] = {}
    for kind, cp in files.items():
        try:
            da = read_ndbc_directional_companion(cp, kind)
        except ReadError as exc:
            raise ReadError(path, f"directional companion cannot be read: {exc}") from exc
        if da.sizes["freq"] != ds.sizes["freq"] or not np.allclose(
            da.freq.values, ds.freq.values, rtol=0.0, atol=1e-4
        ):
            raise ReadError(
                path,
                f"directional companion {cp}: its {da.sizes['freq']} frequencies "
                f"({float(da.freq[0]):g}-{float(da.freq[-1]):g} Hz) differ from the spectrum's "
                f"{ds.sizes['freq']} ({float(ds.freq[0]):g}-{float(ds.freq[-1]):g} Hz); "
                "pass companions=False to read the spectrum alone",
            )
        if da.sizes["time"] != ds.sizes["time"] or not np.array_equal(
            da.time.values, ds.time.values
        ):
            raise ReadError(
                path,
                f"directional companion {cp}: times differ from the spectrum's: "
                f"{_first_difference(da.time.values, ds.time.values)}; "
                "pass companions=False to read the spectrum alone",
            )
        name = str(da.name)
        ds[name] = (("time", "freq"), da.values, dict(da.attrs))
        ds[name].attrs.pop("records_skipped", None)
        ds.attrs[f"{name}_source_file"] = str(cp)
        ds.attrs["missing_values_replaced"] = int(ds.attrs["missing_values_replaced"]) + int(
            da.attrs["missing_values_replaced"]
        )
        got[kind] = da.values
    values = moments_from_polar(got.get("alpha1"), got.get("r1"), got.get("alpha2"), got.get("r2"))
    src = "derived: a1 = r1 cos(alpha1), b1 = r1 sin(alpha1), a2 = r2 cos(2 alpha2), " \
          "b2 = r2 sin(2 alpha2)"
    for name, da in moment_variables(values, src).items():
        ds[name] = da
    return ds


def _is_ndbc_companion(probe: Probe) -> bool:
    up = probe.tokens
    return (probe.container == "text" and probe.first.startswith("#")
            and up[:5] == ["YY", "MM", "DD", "HH", "MM"] and "(FREQ_1)" in up)


FORMATS = (
    Format("ndbc_companion", "spectra",
           "NDBC realtime directional companion text (.swdir/.swdir2/.swr1/.swr2)",
           None, _is_ndbc_companion, order=30,
           refusal="an NDBC directional companion file (.swdir/.swdir2/.swr1/.swr2) "
           "holds no spectral density; read the station's .data_spec file, which "
           "picks up this file when it lies next to it"),
)
