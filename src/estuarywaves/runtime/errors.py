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
    """Base of the user-facing errors; ``exit_code`` is the command line's exit status."""

    exit_code: int = 1


class UsageError(EstuaryWavesError, ValueError):
    """A command-line option that is missing, malformed or out of range (exit status 2)."""

    exit_code = 2


class ConfigError(EstuaryWavesError, ValueError):
    """A campaign configuration that cannot be run (exit status 1)."""


class DataError(EstuaryWavesError, ValueError):
    """Input data that cannot give the requested result (exit status 1)."""


class ResourceError(EstuaryWavesError):
    """A request that does not fit in the memory or time available (exit status 1)."""


class OutputError(EstuaryWavesError, OSError):
    """An output file or folder that cannot be written (exit status 1)."""


class EstuaryWavesWarning(UserWarning):
    """Base of the package's warnings: data skipped or replaced, a fit or result to mind."""
