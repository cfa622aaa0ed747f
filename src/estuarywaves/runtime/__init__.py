"""Runtime: errors, threads, chunking, atomic outputs and scale-out; the package's lowest role.

Nothing here knows about waves.  Every other role may import it; it imports no
other role of the package.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from estuarywaves._lazy import attach

__getattr__, __dir__, __all__ = attach(__name__, {
    "errors": [
        "EstuaryWavesError", "EstuaryWavesWarning", "UsageError", "ConfigError", "DataError",
        "ResourceError", "OutputError",
    ],
    "atomic": ["atomic_write_bytes", "staged_folder", "write_via_temporary"],
    "threads": ["single_threaded", "solver_threads", "thread_count"],
    "chunking": ["chunked_over"],
    "scaleout": ["cluster", "map_tasks"],
})

if TYPE_CHECKING:  # for static analysis; loaded on first use at run time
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
