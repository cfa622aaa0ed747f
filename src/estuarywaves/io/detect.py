"""Format detection from a file's content (magic bytes, header, variables)."""

from __future__ import annotations

from pathlib import Path

from estuarywaves.io._common import PathLike, ReadError, is_gzip, read_head

__all__ = ["sniff", "SPECTRA_FORMATS", "ADCP_FORMATS"]

#: Spectra formats known to :func:`estuarywaves.io.read_spectra`, with a description.
SPECTRA_FORMATS: dict[str, str] = {
    "ndbc_swden": "NDBC historical spectral density text (swden; 2/4-digit year, "
    "with or without minutes, optionally gzip; with d/i/j/k directional companions)",
    "ndbc_realtime": "NDBC realtime .data_spec text (with .swdir/.swdir2/.swr1/.swr2 companions)",
    "ndbc_netcdf": "NDBC spectral wave netCDF (DODS, spectral_wave_density)",
    "cdip": "CDIP netCDF (grouped realtime product, archive or tsdat flat files)",
    "csv": "CSV with columns time, frequency, density",
    "estuarywaves_netcdf": "netCDF spectra written by estuarywaves (efth(time, freq)), "
    "or wavespectra-style efth(time, freq, dir)",
}

#: ADCP formats known to :func:`estuarywaves.io.read_adcp`.
ADCP_FORMATS: dict[str, str] = {
    "cmar": "CMAR ADCP text export (SensorDepth/WaterSpeed/WaterDirection row triplets)",
    "adcp_netcdf": "netCDF ADCP profiles (dolfyn layout: vel(dir, range, time))",
    "trdi_pd0": "Teledyne RDI PD0 binary (needs estuarywaves[adcp])",
    "nortek_ad2cp": "Nortek Signature AD2CP binary (needs estuarywaves[adcp])",
    "nortek_awac": "Nortek AWAC/Aquadopp profiler .wpr/.prf binary (needs estuarywaves[adcp])",
}

_HDF5 = b"\x89HDF\r\n\x1a\n"


def _netcdf_kind(path: PathLike) -> str:
    import netCDF4

    try:
        with netCDF4.Dataset(path) as nc:
            groups = set(nc.groups)
            names = set(nc.variables)
    except (OSError, RuntimeError, ValueError) as exc:
        raise ReadError(path, f"looks like netCDF/HDF5 but cannot be opened ({exc})") from exc
    if "Wave" in groups or {"waveEnergyDensity", "wave_energy_density"} & names:
        return "cdip"
    if "spectral_wave_density" in names:
        return "ndbc_netcdf"
    if "efth" in names and "freq" in names:
        return "estuarywaves_netcdf"
    if "vel" in names or {"u_east", "u_north"} <= names:
        return "adcp_netcdf"
    return "netcdf_unknown"


def _text_kind(head: bytes) -> str:
    head = head.removeprefix(b"\xef\xbb\xbf")  # UTF-8 byte-order mark (spreadsheets)
    try:
        text = head.decode("utf-8", errors="strict")
    except UnicodeDecodeError:
        text = head[: max(0, len(head) - 3)].decode("utf-8", errors="replace")
    lines = [ln for ln in text.splitlines() if ln.strip()]
    if not lines:
        return "empty"
    first = lines[0].strip()
    up = first.upper().replace("#", " ").split()
    if first.startswith("Num,Year,Month,Day,Hour,Min,Sec"):
        return "cmar"
    if first.startswith("#") and up[:5] == ["YY", "MM", "DD", "HH", "MM"]:
        if len(up) > 5 and up[5] == "SEP_FREQ":
            return "ndbc_realtime"
        if "(FREQ_1)" in up:
            return "ndbc_companion"
    if up[:4] in (["YY", "MM", "DD", "HH"], ["YYYY", "MM", "DD", "HH"]):
        return "ndbc_swden"
    if "," in first:
        # a name may carry its unit, "frequency [Hz]"
        cols = {c.strip().lower().partition(" [")[0].strip() for c in first.split(",")}
        if cols & {"time", "datetime", "date"} and cols & {
            "frequency",
            "freq",
            "f",
            "frequency_hz",
        }:
            return "csv"
    return "text_unknown"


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
        return _netcdf_kind(path)
    if head[:2] == b"\x7f\x7f":
        return "trdi_pd0"
    if head[:1] == b"\xa5":
        # Nortek: AD2CP headers are 0xA5 0x0A/0x0C; older instruments (AWAC, Aquadopp)
        # start with the hardware/head configuration block 0xA5 0x05 / 0x04.
        return "nortek_ad2cp" if head[1:2] in (b"\x0a", b"\x0c") else "nortek_awac"
    sample = head.removeprefix(b"\xef\xbb\xbf")[:4096]
    printable = sum(32 <= b < 127 or b in (9, 10, 13) for b in sample)
    if printable < 0.95 * len(sample):
        return "binary_unknown"
    return _text_kind(head)
