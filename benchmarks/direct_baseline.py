"""The direct double sum as the baseline of the synthesis benchmarks, measured on the same cores.

A benchmark of an ensemble on ``W`` worker processes is compared with the direct
sum given the same ``W`` cores: the faster of one process whose BLAS uses every
core and ``W`` single-threaded processes side by side (started together, each
summing over the same stretch of the record).  The time per realisation is the
time the slowest process took, divided by the realisations all of them did,
scaled from the stretch to the full record.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

_SCRIPT = r"""
import json, sys, time
import numpy as np
from estuarywaves.seas.synthesis import elevation_direct
data = np.load(sys.argv[1])
start_at, reps = float(sys.argv[2]), int(sys.argv[3])
args = (data["t"], data["omega"], data["amplitude"], data["phase"], data["a_plus"],
        data["a_minus"])
elevation_direct(*args)
while time.time() < start_at:
    time.sleep(0.001)
t0 = time.perf_counter()
for _ in range(reps):
    elevation_direct(*args)
print(json.dumps(dict(elapsed=time.perf_counter() - t0, samples=reps * data["t"].size)))
"""


def seconds_per_realisation(arrays: Path, full_samples: int, processes: int,
                            blas_threads: int | None, reps: int = 3) -> float:
    """Direct-sum seconds per realisation of ``full_samples`` samples on ``processes`` at once.

    ``arrays``: an ``.npz`` with ``t`` (the stretch summed), ``omega``, ``amplitude``,
    ``phase``, ``a_plus``, ``a_minus``.  ``blas_threads``: BLAS threads of each process
    (None: the library's default).
    """
    env = dict(os.environ)
    if blas_threads is not None:
        for var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
            env[var] = str(blas_threads)
    start_at = time.time() + 6.0
    procs = [subprocess.Popen([sys.executable, "-c", _SCRIPT, str(arrays), repr(start_at),
                               str(reps)], stdout=subprocess.PIPE, text=True, env=env)
             for _ in range(processes)]
    outs = [p.communicate()[0] for p in procs]
    if any(p.returncode for p in procs):
        raise RuntimeError("a direct-sum benchmark process failed")
    runs = [json.loads(o.strip().splitlines()[-1]) for o in outs]
    return max(r["elapsed"] for r in runs) / sum(r["samples"] / full_samples for r in runs)


def baseline(t_stretch, omega, amplitude, phase, a_plus, a_minus, full_samples: int,
             workers: int, reps: int = 3) -> dict[str, float]:
    """The direct sum per realisation on one core and on ``workers`` cores, measured now.

    Returns ``one_core`` (one process, one BLAS thread), ``blas_all_cores`` (one process,
    BLAS on every core), ``side_by_side`` (``workers`` single-threaded processes) and
    ``all_cores``, the faster of the last two: the baseline of a run on ``workers`` cores.
    """
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "direct.npz"
        np.savez(path, t=t_stretch, omega=omega, amplitude=amplitude, phase=phase,
                 a_plus=a_plus, a_minus=a_minus)
        one = seconds_per_realisation(path, full_samples, 1, 1, reps)
        blas = seconds_per_realisation(path, full_samples, 1, None, reps)
        side = (seconds_per_realisation(path, full_samples, workers, 1, reps) if workers > 1
                else one)
    return dict(one_core=one, blas_all_cores=blas, side_by_side=side, all_cores=min(blas, side))


def describe(base: dict[str, float], workers: int) -> str:
    """One line of the four figures."""
    return (f"{base['one_core']:.3f} s on one core; on {workers} cores "
            f"{base['blas_all_cores']:.3f} s (BLAS threads), {base['side_by_side']:.3f} s "
            f"({workers} processes side by side)")
