"""Instrument binaries (TRDI PD0, Nortek AD2CP, Nortek AWAC) through ``mhkit.dolfyn``.

``mhkit`` is an optional dependency: ``pip install estuarywaves[adcp]``.
Velocities in beam or instrument coordinates are rotated to earth
coordinates with ``dolfyn.rotate2`` when the file holds the attitude data.
"""

from __future__ import annotations

import contextlib
import io as _io
import warnings

import xarray as xr

from estuarywaves.io._common import PathLike, ReadError
from estuarywaves.io.adcp_netcdf import from_dolfyn_dataset
from estuarywaves.io.formats import Format, Probe

__all__ = ["read_dolfyn", "have_dolfyn"]

_MISSING = (
    "reading ADCP instrument binaries (TRDI PD0, Nortek AD2CP/AWAC) needs mhkit.dolfyn: "
    "pip install 'estuarywaves[adcp]' (or pip install mhkit)"
)


def have_dolfyn() -> bool:
    """True when ``mhkit.dolfyn`` can be imported."""
    try:
        from mhkit import dolfyn  # noqa: F401
    except ImportError:
        return False
    return True


def _dolfyn():  # type: ignore[no-untyped-def]
    try:
        from mhkit import dolfyn
    except ImportError as exc:
        raise ImportError(_MISSING) from exc
    return dolfyn


def read_dolfyn(path: PathLike, *, timezone: str | None = None,
                **geometry: object) -> xr.Dataset:
    """Read a TRDI PD0, Nortek AD2CP or Nortek AWAC binary with ``mhkit.dolfyn``.

    Parameters
    ----------
    path : path
        The binary file.  Reading an ``.ad2cp`` file writes an index file next to it.
    timezone : str, optional
        Zone of the instrument clock: see
        :func:`estuarywaves.io.adcp_netcdf.from_dolfyn_dataset`.
    **geometry
        As for :func:`estuarywaves.io.adcp_netcdf.from_dolfyn_dataset`
        (``orientation``, ``transducer_depth``, ``beam_angle``, ...).

    Returns
    -------
    xarray.Dataset
        See :mod:`estuarywaves.io.adcp_common`.

    Raises
    ------
    ImportError
        ``mhkit`` is not installed (the message says how to install it).
    ReadError
        dolfyn cannot parse the file, or the velocities cannot be put in
        earth coordinates.

    Examples
    --------
    >>> from estuarywaves.io import read_dolfyn
    >>> adcp = read_dolfyn(sample_data / "RDI_test01.000", timezone="UTC")  # TRDI PD0
    >>> dict(adcp.sizes), adcp["u_east"].attrs["units"]
    ({'time': 22, 'bin': 36}, 'm s-1')
    >>> round(float(adcp["z"].max()), 2)  # z of the shallowest bin, m
    -194.76
    """
    dolfyn = _dolfyn()
    try:
        with warnings.catch_warnings(), contextlib.redirect_stdout(_io.StringIO()):
            warnings.simplefilter("ignore")
            ds = dolfyn.read(str(path))
    except Exception as exc:  # dolfyn raises many exception types on bad input
        raise ReadError(
            path, f"dolfyn could not read the file ({type(exc).__name__}: {exc})"
        ) from exc
    cs = str(ds.attrs.get("coord_sys", "")).lower()
    if cs not in ("earth", "enu"):
        try:
            with warnings.catch_warnings(), contextlib.redirect_stdout(_io.StringIO()):
                warnings.simplefilter("ignore")
                out = dolfyn.rotate2(ds, "earth", inplace=True)
            ds = out if out is not None else ds
        except Exception as exc:  # rotation needs heading/pitch/roll
            raise ReadError(
                path,
                f"velocities are in {cs!r} coordinates and could not be rotated "
                f"to earth coordinates ({type(exc).__name__}: {exc})",
            ) from exc
    kind = {"Nortek": "nortek", "TRDI": "trdi"}.get(str(ds.attrs.get("inst_make")), "dolfyn")
    return from_dolfyn_dataset(path, ds, fmt=f"{kind}_binary", timezone=timezone,
                               **geometry)  # type: ignore[arg-type]


def _is_trdi_pd0(probe: Probe) -> bool:
    return probe.container == "binary" and probe.head[:2] == b"\x7f\x7f"


def _is_nortek_ad2cp(probe: Probe) -> bool:
    # AD2CP headers are 0xA5 0x0A/0x0C
    return (probe.container == "binary" and probe.head[:1] == b"\xa5"
            and probe.head[1:2] in (b"\x0a", b"\x0c"))


def _is_nortek_awac(probe: Probe) -> bool:
    # older instruments (AWAC, Aquadopp) start with the hardware/head configuration
    # block 0xA5 0x05 / 0x04 (tried after the AD2CP)
    return probe.container == "binary" and probe.head[:1] == b"\xa5"


FORMATS = (
    Format("trdi_pd0", "adcp", "Teledyne RDI PD0 binary (needs estuarywaves[adcp])",
           read_dolfyn, _is_trdi_pd0, order=10, options=("timezone",)),
    Format("nortek_ad2cp", "adcp", "Nortek Signature AD2CP binary (needs estuarywaves[adcp])",
           read_dolfyn, _is_nortek_ad2cp, order=20, options=("timezone",)),
    Format("nortek_awac", "adcp",
           "Nortek AWAC/Aquadopp profiler .wpr/.prf binary (needs estuarywaves[adcp])",
           read_dolfyn, _is_nortek_awac, order=30, options=("timezone",)),
)
