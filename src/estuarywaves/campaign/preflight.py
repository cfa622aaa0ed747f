"""Checks made before any computation: ADCP geometry keywords and the dask scheduler.

Inputs, time overlap and output folders are checked where they are read or
created (:mod:`estuarywaves.campaign.config`, :func:`estuarywaves.campaign.inputs.load_inputs`,
:mod:`estuarywaves.runtime.atomic`); this module holds the checks that need a file's
format or the network.
"""

from __future__ import annotations

import inspect
import socket
from collections.abc import Mapping
from pathlib import Path
from urllib.parse import urlsplit

from estuarywaves.runtime.errors import ConfigError, UsageError

__all__ = ["adcp_keywords", "check_adcp_geometry", "parse_scheduler", "check_scheduler"]

#: CMAR exports carry no bin geometry: these keywords are required.
CMAR_REQUIRED = ("instrument_height", "first_bin_range", "bin_size")


def adcp_keywords(path: str | Path) -> tuple[str, dict[str, str], tuple[str, ...]]:
    """Format of an ADCP file and the geometry keywords its reader accepts and requires.

    Returns
    -------
    kind : str
        Format name (:func:`estuarywaves.io.sniff`).
    accepted : dict
        Keyword → its annotation (e.g. ``"float | None"``).
    required : tuple of str
    """
    from estuarywaves import io
    from estuarywaves.io import adcp_netcdf, cmar

    kind = io.sniff(path)
    if kind == "cmar":
        func, skip = cmar.read_cmar, {"path"}
        required = CMAR_REQUIRED
    elif kind in ("adcp_netcdf", "trdi_pd0", "nortek_ad2cp", "nortek_awac"):
        func, skip = adcp_netcdf.from_dolfyn_dataset, {"path", "ds", "fmt"}
        required = ()
    else:
        return kind, {}, ()
    params = inspect.signature(func).parameters
    accepted = {n: str(p.annotation) for n, p in params.items() if n not in skip
                and p.kind is inspect.Parameter.KEYWORD_ONLY}
    return kind, accepted, required


def check_adcp_geometry(
    path: str | Path, geometry: Mapping[str, object], where: str = "[adcp] geometry",
    *, usage: bool = False,
) -> None:
    """Check the geometry keywords for an ADCP file before reading it.

    Raises
    ------
    ConfigError or UsageError (``usage=True``)
        An unknown keyword, or a required one missing; the message names the
        file, its format and the keywords expected.
    """
    err = UsageError if usage else ConfigError
    kind, accepted, required = adcp_keywords(path)
    if not accepted:
        return
    unknown = sorted(set(geometry) - set(accepted))
    if unknown:
        raise err(f"{where}: {path} ({kind}) does not take {', '.join(unknown)}; "
                  f"known keywords: {', '.join(accepted)}")
    for key, value in geometry.items():
        numeric = "float" in accepted[key] and "str" not in accepted[key]
        if numeric and (isinstance(value, bool) or not isinstance(value, int | float)):
            raise err(f"{where}: {key} for {path} ({kind}): expected a number, got {value!r}")
    missing = [k for k in required if k not in geometry]
    if missing:
        raise err(f"{where}: {path} is a CMAR text export, which does not record the bin "
                  f"geometry; give {', '.join(f'{k}=<m>' for k in missing)}")


def parse_scheduler(address: str, where: str, *, usage: bool = False) -> tuple[str, int]:
    """Host and port of a dask scheduler address (``tcp://host:port`` or ``host:port``)."""
    err = UsageError if usage else ConfigError
    text = address.strip()
    url = urlsplit(text if "://" in text else f"tcp://{text}")
    if url.scheme not in ("tcp", "tls"):
        raise err(f"{where} {address!r}: expected tcp://HOST:PORT (or tls://HOST:PORT)")
    try:
        port = url.port
    except ValueError:
        port = None
    if not url.hostname or port is None or url.path not in ("", "/"):
        raise err(f"{where} {address!r}: expected tcp://HOST:PORT, e.g. tcp://127.0.0.1:8786")
    return url.hostname, port


def check_scheduler(
    address: str, where: str = "[run] scheduler", *, timeout: float = 3.0, usage: bool = False
) -> None:
    """Check that a dask scheduler answers at ``address`` within ``timeout`` seconds.

    Raises
    ------
    ConfigError or UsageError
        A malformed address (``UsageError`` when it came from an option).
    ConfigError
        Nothing listens there (connection refused, unknown host, timeout).
    """
    if not address:
        return
    host, port = parse_scheduler(address, where, usage=usage)
    try:
        with socket.create_connection((host, port), timeout=timeout):
            pass
    except TimeoutError:
        raise ConfigError(f"{where} {address}: no answer within {timeout:g} s") from None
    except OSError as exc:
        reason = exc.strerror or str(exc)
        raise ConfigError(f"{where} {address}: not reachable ({reason})") from None
