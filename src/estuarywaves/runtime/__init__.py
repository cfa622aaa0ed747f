"""Runtime: errors, threads, chunking, atomic outputs and scale-out; the package's lowest role.

Nothing here knows about waves.  Every other role may import it; it imports no
other role of the package.
"""

from __future__ import annotations

from .atomic import atomic_write_bytes, staged_folder, write_via_temporary
from .chunking import chunked_over
from .errors import (
    ConfigError,
    DataError,
    EstuaryWavesError,
    EstuaryWavesWarning,
    OutputError,
    ResourceError,
    UsageError,
)
from .scaleout import cluster, map_tasks
from .threads import single_threaded, solver_threads, thread_count

__all__ = [
    "EstuaryWavesError",
    "EstuaryWavesWarning",
    "UsageError",
    "ConfigError",
    "DataError",
    "ResourceError",
    "OutputError",
    "atomic_write_bytes",
    "staged_folder",
    "write_via_temporary",
    "single_threaded",
    "solver_threads",
    "thread_count",
    "chunked_over",
    "cluster",
    "map_tasks",
]
