"""The package's error types: what a user can get wrong, and what the command line makes of it.

Every user mistake (a bad file, option, configuration or an impossible request)
is raised as a subclass of :class:`EstuaryWavesError` with a message that names
the file, line, key or option and what was expected.  The command line prints
that message on one line and exits with :attr:`EstuaryWavesError.exit_code`:
2 for usage errors, 1 for data, configuration and runtime errors.  Every
warning the package issues about the user's data or request derives from
:class:`EstuaryWavesWarning`, so that a caller can filter or escalate them all
at once.  The subpackages add their own kinds (``CriticalLayerError``,
``ReadError``, ``ProfileFitWarning``, …) below these bases.
"""

from __future__ import annotations

__all__ = [
    "EstuaryWavesError",
    "UsageError",
    "ConfigError",
    "DataError",
    "ResourceError",
    "OutputError",
    "EstuaryWavesWarning",
]


class EstuaryWavesError(Exception):
    """Base of the user-facing errors; ``exit_code`` is the command line's exit status.

    Examples
    --------
    >>> import estuarywaves as ew
    >>> [issubclass(e, ew.EstuaryWavesError) for e in (ew.ConfigError, ew.DataError, ew.UsageError)]
    [True, True, True]
    >>> ew.ConfigError.exit_code, ew.DataError.exit_code, ew.UsageError.exit_code
    (1, 1, 2)
    """

    exit_code: int = 1


class UsageError(EstuaryWavesError, ValueError):
    """A command-line option that is missing, malformed or out of range (exit status 2).

    Examples
    --------
    The command line turns it into one line on stderr and exit status 2:

    >>> import estuarywaves as ew
    >>> issubclass(ew.UsageError, ValueError), ew.UsageError.exit_code
    (True, 2)
    >>> ew.cli.main(["fit", "--band", "0.3", "0.1", str(sample_data / "41010.data_spec")])
    2
    """

    exit_code = 2


class ConfigError(EstuaryWavesError, ValueError):
    """A campaign configuration that cannot be run (exit status 1).

    Examples
    --------
    >>> import pathlib
    >>> import tempfile
    >>> import estuarywaves as ew
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "inlet.toml"
    >>> _ = path.write_text('[spectra]\\nfiles = ["a.nc"]\\n[adcp]\\nfiles = ["b.000"]\\n'
    ...                     '[simulation]\\nrealisations = 40.5\\n')
    >>> try:
    ...     ew.load_config(path)
    ... except ew.ConfigError as err:
    ...     print(str(err).removeprefix(str(path.parent)))
    /inlet.toml, line 6: [simulation] realisations: input should be a valid integer, got 40.5
    """


class DataError(EstuaryWavesError, ValueError):
    """Input data that cannot give the requested result (exit status 1).

    Examples
    --------
    >>> import estuarywaves as ew
    >>> try:
    ...     ew.read_spectra(sample_data / "README.md")
    ... except ew.DataError as err:
    ...     print(type(err).__name__, "|", str(err).split(": ")[1])
    ReadError | unrecognised spectra format (text_unknown); known formats
    """


class ResourceError(EstuaryWavesError):
    """A request that does not fit in the memory or time available (exit status 1)."""


class OutputError(EstuaryWavesError, OSError):
    """An output file or folder that cannot be written (exit status 1)."""


class EstuaryWavesWarning(UserWarning):
    """Base of the package's warnings: data skipped or replaced, a fit or result to mind.

    Examples
    --------
    >>> import warnings
    >>> import estuarywaves as ew
    >>> issubclass(ew.CriticalLayerWarning, ew.EstuaryWavesWarning)
    True
    >>> issubclass(ew.io.ReadWarning, ew.EstuaryWavesWarning)
    True
    >>> with warnings.catch_warnings():
    ...     warnings.simplefilter("error", ew.EstuaryWavesWarning)  # every one of them an error
    ...     try:
    ...         ew.kernels([1.7, 2.6], ew.exponential(2.5, -0.3), g=1.0)
    ...     except ew.CriticalLayerWarning as warning:
    ...         print(str(warning).split(":")[0])
    1 frequency pair(s) have a critical layer (W/K = U(z) where U'' ≠ 0)
    """
