"""Format detection of spectra and ADCP files from their content (magic bytes, header, variables).

The container is judged here (netCDF/HDF5, binary, text); the formats of
:mod:`estuarywaves.io.registry` then say which of them the file is.
"""

from __future__ import annotations

from pathlib import Path

from estuarywaves.io._common import PathLike, ReadError, is_gzip, read_head
from estuarywaves.io.formats import Probe
from estuarywaves.io.registry import descriptions, recognise

__all__ = ["sniff", "SPECTRA_FORMATS", "ADCP_FORMATS"]

#: Spectra formats known to :func:`estuarywaves.io.read_spectra`, with a description.
SPECTRA_FORMATS: dict[str, str] = descriptions("spectra")

#: ADCP formats known to :func:`estuarywaves.io.read_adcp`.
ADCP_FORMATS: dict[str, str] = descriptions("adcp")

_HDF5 = b"\x89HDF\r\n\x1a\n"

#: The families :func:`sniff` recognises.
_FAMILIES = ("spectra", "adcp")


def netcdf_probe(path: PathLike, head: bytes) -> Probe:
    """The :class:`~estuarywaves.io.formats.Probe` of a netCDF/HDF5 file (groups, variables)."""
    import netCDF4

    try:
        with netCDF4.Dataset(path) as nc:
            groups = frozenset(nc.groups)
            names = frozenset(nc.variables)
    except (OSError, RuntimeError, ValueError) as exc:
        raise ReadError(path, f"looks like netCDF/HDF5 but cannot be opened ({exc})") from exc
    return Probe(path, "netcdf", head, groups=groups, names=names)


def _text_lines(head: bytes) -> list[str]:
    head = head.removeprefix(b"\xef\xbb\xbf")  # UTF-8 byte-order mark (spreadsheets)
    try:
        text = head.decode("utf-8", errors="strict")
    except UnicodeDecodeError:
        text = head[: max(0, len(head) - 3)].decode("utf-8", errors="replace")
    return [ln for ln in text.splitlines() if ln.strip()]


def sniff(path: PathLike) -> str:
    """Name of the format of ``path`` judged from its content.

    Returns one of the keys of :data:`SPECTRA_FORMATS` or :data:`ADCP_FORMATS`, or
    ``"ndbc_companion"``, ``"empty"``, ``"netcdf_unknown"``, ``"text_unknown"``,
    ``"binary_unknown"``.
    """
    if Path(path).is_dir():
        raise ReadError(path, "is a directory, expected a data file")
    if not Path(path).is_file():
        raise ReadError(path, "no such file")
    with open(path, "rb") as fh:
        raw = fh.read(8)
    if not raw:
        return "empty"
    head = read_head(path, 8192)
    if head.startswith(_HDF5) or head[:4] in (b"CDF\x01", b"CDF\x02", b"CDF\x05"):
        if is_gzip(raw):
            return "binary_unknown"
        return recognise(netcdf_probe(path, head), *_FAMILIES) or "netcdf_unknown"
    kind = recognise(Probe(path, "binary", head), *_FAMILIES)
    if kind is not None:
        return kind
    sample = head.removeprefix(b"\xef\xbb\xbf")[:4096]
    printable = sum(32 <= b < 127 or b in (9, 10, 13) for b in sample)
    if printable < 0.95 * len(sample):
        return "binary_unknown"
    lines = _text_lines(head)
    if not lines:
        return "empty"
    return recognise(Probe(path, "text", head, lines=lines), *_FAMILIES) or "text_unknown"
