"""What a file format declares: its key, a description, how to recognise it and its reader.

Each reader module declares its formats in a tuple ``FORMATS`` of :class:`Format`;
:mod:`estuarywaves.io.registry` collects them, and the dispatchers
(:func:`estuarywaves.io.read_spectra`, :func:`estuarywaves.io.read_adcp`,
:func:`estuarywaves.io.read_elevation`) and the detectors
(:func:`estuarywaves.io.detect.sniff`,
:func:`estuarywaves.io.elevation_records.sniff_elevation`) loop over the registry.
A format recognises a file from a :class:`Probe`: the container of the file
(``"netcdf"``, ``"binary"`` or ``"text"``), its first bytes, its netCDF groups and
variables or its first lines.  The formats of one family are tried by increasing
``order``, and the first that recognises the file names its format.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

import xarray as xr

from estuarywaves.io._common import PathLike

__all__ = ["Format", "Probe", "FAMILIES"]

#: The kinds of data a format holds, each with its dispatcher.
FAMILIES = ("spectra", "adcp", "elevation")


@dataclass
class Probe:
    """What the detectors know of a file when they ask the formats whether it is theirs.

    Attributes
    ----------
    path : path
        The file.
    container : {"netcdf", "binary", "text"}
        ``"netcdf"``: netCDF or HDF5 magic bytes, with ``groups`` and ``names``
        (its groups and variables); ``"binary"``: any other file, before it is
        judged text; ``"text"``: a text file, with ``lines`` (its lines that are
        not blank, and for elevation records not comments).
    head : bytes
        The first bytes of the file (decompressed when it is gzip).
    """

    path: PathLike
    container: str
    head: bytes = b""
    groups: frozenset[str] = frozenset()
    names: frozenset[str] = frozenset()
    lines: list[str] = field(default_factory=list)

    @property
    def first(self) -> str:
        """The first line of a text file, stripped (empty for other containers)."""
        return self.lines[0].strip() if self.lines else ""

    @property
    def tokens(self) -> list[str]:
        """The first line's words, upper case, with ``#`` read as a space."""
        return self.first.upper().replace("#", " ").split()


@dataclass(frozen=True)
class Format:
    """A file format known to the readers.

    Attributes
    ----------
    key : str
        The format's name, as :func:`~estuarywaves.io.detect.sniff` returns it.
    family : {"spectra", "adcp", "elevation"}
        What the file holds, and so which dispatcher reads it.
    description : str
        One line for the lists of known formats and the documentation.
    reader : callable or None
        ``reader(path, **options)`` → :class:`xarray.Dataset`; None for a file
        that is recognised but holds nothing to read (``refusal`` says why).
    guess_can_open : callable or None
        ``guess_can_open(probe)`` → bool: whether a :class:`Probe` is this format.
        None for a format chosen by option rather than by content.
    order : int
        Formats of one family are tried by increasing ``order`` (then in the
        order of the registry).
    options : tuple of str
        The dispatcher's keywords that the reader takes.
    refusal : str or None
        The error message for a recognised file that has no reader.
    """

    key: str
    family: str
    description: str
    reader: Callable[..., xr.Dataset] | None
    guess_can_open: Callable[[Probe], bool] | None = None
    order: int = 100
    options: tuple[str, ...] = ()
    refusal: str | None = None

    def read(self, path: PathLike, given: Mapping[str, object], **extra: object) -> xr.Dataset:
        """Read ``path`` with the dispatcher's keywords ``given`` that the reader takes
        (:attr:`options`; every one of them must be in ``given``) and the keywords
        ``extra`` meant for the reader itself (an ADCP export's geometry)."""
        if self.reader is None:
            raise ValueError(f"format {self.key!r} has no reader: {self.refusal}")
        return self.reader(path, **{name: given[name] for name in self.options}, **extra)

