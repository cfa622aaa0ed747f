r"""Cost before commitment: time and memory of a Monte Carlo run, estimated before it starts.

The model counts the work of a run in three units, each with a constant cost
in process CPU time and memory (128 components on a curved profile, one worker;
the calibration of the constants and the command that reproduces it are in
``docs/campaign.md``, "The cost model"):

* a *sample*: one time step of one second-order record — about
  :data:`SECONDS_PER_SAMPLE` of CPU and :data:`BYTES_PER_SAMPLE` of memory
  while its time block is being synthesised and summarised (records longer
  than :data:`estuarywaves.seas.synthesis.TIME_BLOCK` samples are handled block by
  block), plus :data:`BYTES_PER_RECORD_SAMPLE` kept for the whole record (its
  times, maxima and zero crossings); statistics are streamed, so memory does
  not grow with the number of records;
* a *record point*: one of the ``N²`` component pairs of one record (its
  strength spread onto the transform grid, and the record's fixed costs) —
  about :data:`SECONDS_PER_RECORD_POINT`;
* a *pair*: one entry of the N × N kernels of one profile — about
  :data:`SECONDS_PER_PAIR` of CPU; the kernels and their error and
  critical-level arrays take :data:`BYTES_PER_PAIR` each, and each worker's
  synthesis keeps the kernel values of its ``N + N²`` transform points
  (``8 w`` bytes each, :mod:`estuarywaves.seas.kept_points_nufft`, at most
  :data:`estuarywaves.seas.synthesis.PLAN_MEMORY`).

The CPU time of ``R`` records of ``n_t`` samples on ``N`` components with ``P``
kernel sets is

.. math::

    t_{CPU} = R\,(n_t\, s_{sample} + N^2 s_{record\ point}) + P N^2 s_{pair},

with ``s`` the constants above, in seconds; the wall time is ``t_CPU`` over the
workers (the overhead of a pool of workers is left out).

:func:`estimate` turns a request into an :class:`Estimate`;
:meth:`Estimate.check` refuses a request whose peak memory exceeds the memory
available (:func:`available_memory`), unless forced.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass

from estuarywaves.runtime.errors import ResourceError
from estuarywaves.seas.kept_points_nufft import kept_bytes
from estuarywaves.seas.synthesis import NUFFT_TOLERANCE, PLAN_MEMORY, TIME_BLOCK

__all__ = [
    "SECONDS_PER_SAMPLE",
    "SECONDS_PER_RECORD_POINT",
    "BYTES_PER_SAMPLE",
    "BYTES_PER_RECORD_SAMPLE",
    "SECONDS_PER_PAIR",
    "BYTES_PER_PAIR",
    "Estimate",
    "estimate",
    "samples_per_record",
    "available_memory",
    "format_bytes",
    "format_seconds",
]

#: CPU seconds per time sample of one record with its second-order part.
SECONDS_PER_SAMPLE = 6.0e-8
#: CPU seconds per component pair (N² of them) of one record.
SECONDS_PER_RECORD_POINT = 9.0e-8
#: Peak bytes per time sample of the block being synthesised (both orders, statistics).
BYTES_PER_SAMPLE = 96.0
#: Bytes per time sample kept for the whole record (times, maxima, zero crossings).
BYTES_PER_RECORD_SAMPLE = 24.0
#: CPU seconds per kernel entry (one (ω_i, ω_j) pair of one sign, curved profile; the
#: directional kernels, wavenumbers and narrow-band coefficients of a sea state included).
SECONDS_PER_PAIR = 6.0e-5
#: Bytes per kernel entry: A±, their errors and critical levels, plus the block workspace.
BYTES_PER_PAIR = 8.0 * 12
#: Fixed memory of a worker process (interpreter, libraries).
BASE_BYTES = 300e6


def samples_per_record(
    duration_peak_periods: float, steps_per_peak_period: float | None, omega_max_over_peak: float
) -> int:
    """Time samples of one record.

    ``steps_per_peak_period = None`` is the simulation default: 8 samples per
    period of the highest sum frequency, i.e. ``16 ω_max/ω_p`` per peak period.
    """
    steps = 16.0 * omega_max_over_peak if steps_per_peak_period is None else steps_per_peak_period
    return int(math.ceil(duration_peak_periods * steps)) + 1


@dataclass(frozen=True)
class Estimate:
    """Estimated cost of a run.

    Attributes
    ----------
    seconds : float
        Wall time on ``workers`` processes.
    peak_bytes : float
        Peak memory of all workers together.
    records, samples, pairs : int
        Records to simulate, samples per record, kernel entries to compute.
    workers : int
    """

    seconds: float
    peak_bytes: float
    records: int
    samples: int
    pairs: int
    workers: int

    def describe(self) -> str:
        """One line: the work, the time and the memory."""
        return (
            f"estimate: {self.records:,} record(s) of {self.samples:,} samples and "
            f"{self.pairs:,} kernel entries, about {format_seconds(self.seconds)} on "
            f"{self.workers} idle core(s), peak memory {format_bytes(self.peak_bytes)} "
            f"(available {format_bytes(available_memory())})"
        )

    def check(self, *, force: bool = False, what: str = "this run") -> None:
        """Refuse a run that does not fit in the available memory.

        Raises
        ------
        ResourceError
            ``peak_bytes`` exceeds :func:`available_memory` and ``force`` is
            False; the message gives the estimate, the limit and what to change.
        """
        limit = available_memory()
        if self.peak_bytes > limit and not force:
            raise ResourceError(
                f"{what} needs about {format_bytes(self.peak_bytes)} of memory "
                f"({self.samples:,} samples per record on {self.workers} worker(s)), more than "
                f"the {format_bytes(limit)} available; shorten the records, use fewer "
                "components or workers, or pass --force to run anyway"
            )


def estimate(
    *,
    records: int,
    samples: int,
    components: int,
    profiles: int,
    workers: int = 1,
) -> Estimate:
    """Time and memory of ``records`` records of ``samples`` samples each.

    Parameters
    ----------
    records : int
        Records in total (over profiles and sea states).
    samples : int
        Samples per record (:func:`samples_per_record`).
    components : int
        Random-sea components N.
    profiles : int
        Kernel sets to compute (one per profile and sea state with records).
    workers : int
        Processes running in parallel.
    """
    workers = max(1, int(workers))
    n = int(components)
    pairs = int(profiles) * n * n
    cpu = (records * (samples * SECONDS_PER_SAMPLE + n * n * SECONDS_PER_RECORD_POINT)
           + pairs * SECONDS_PER_PAIR)
    record = min(int(samples), TIME_BLOCK) * BYTES_PER_SAMPLE
    if samples > TIME_BLOCK:
        record += samples * BYTES_PER_RECORD_SAMPLE
    plan = kept_bytes(n + n * n, NUFFT_TOLERANCE)
    per_worker = BASE_BYTES + record + n * n * BYTES_PER_PAIR + (plan if plan <= PLAN_MEMORY else 0)
    return Estimate(
        seconds=cpu / workers,
        peak_bytes=per_worker * workers,
        records=int(records),
        samples=int(samples),
        pairs=pairs,
        workers=workers,
    )


def available_memory() -> float:
    """Bytes of memory available to a new computation (``MemAvailable``, else physical)."""
    try:
        with open("/proc/meminfo", encoding="ascii") as fh:
            for line in fh:
                if line.startswith("MemAvailable:"):
                    return float(line.split()[1]) * 1024.0
    except OSError:
        pass
    try:
        return float(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES"))
    except (ValueError, OSError, AttributeError):  # pragma: no cover - exotic platforms
        return float("inf")


def format_bytes(n: float) -> str:
    """``1.2 GiB``-style size."""
    if not math.isfinite(n):
        return "unknown"
    for unit in ("B", "KiB", "MiB", "GiB", "TiB"):
        if abs(n) < 1024 or unit == "TiB":
            return f"{n:.0f} {unit}" if unit == "B" else f"{n:.1f} {unit}"
        n /= 1024.0
    return f"{n:.1f} TiB"  # pragma: no cover


def format_seconds(s: float) -> str:
    """``45 s``, ``12 min``, ``3.5 h``, ``4.2 days``, ``12 years``."""
    if s < 90:
        return f"{s:.0f} s"
    if s < 5400:
        return f"{s / 60:.0f} min"
    if s < 2 * 86400:
        return f"{s / 3600:.1f} h"
    if s < 730 * 86400:
        return f"{s / 86400:.1f} days"
    return f"{s / (365.25 * 86400):.3g} years"
