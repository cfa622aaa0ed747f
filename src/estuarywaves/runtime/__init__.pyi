"""The public names of :mod:`estuarywaves.runtime`, loaded on first use."""

from .atomic import atomic_write_bytes as atomic_write_bytes
from .atomic import staged_folder as staged_folder
from .atomic import write_via_temporary as write_via_temporary
from .chunking import chunked_over as chunked_over
from .errors import ConfigError as ConfigError
from .errors import DataError as DataError
from .errors import EstuaryWavesError as EstuaryWavesError
from .errors import EstuaryWavesWarning as EstuaryWavesWarning
from .errors import OutputError as OutputError
from .errors import ResourceError as ResourceError
from .errors import UsageError as UsageError
from .scaleout import cluster as cluster
from .scaleout import map_tasks as map_tasks
from .threads import single_threaded as single_threaded
from .threads import solver_threads as solver_threads
from .threads import thread_count as thread_count
