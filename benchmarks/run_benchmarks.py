"""Run the benchmarks: every ``benchmarks/bench_*.py`` module's ``BENCHMARKS`` list.

Each entry is a callable ``bench(quick: bool) -> None`` that prints its own
figures (times and ratios measured in this run).  Usage::

    python benchmarks/run_benchmarks.py [--quick] [--only SUBSTRING]
"""

from __future__ import annotations

import argparse
import importlib
import platform
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent


def discover() -> list:
    sys.path.insert(0, str(HERE))
    found = []
    for path in sorted(HERE.glob("bench_*.py")):
        module = importlib.import_module(path.stem)
        for bench in getattr(module, "BENCHMARKS", []):
            found.append((f"{path.stem}.{bench.__name__}", bench))
    return found


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="small sizes, for a smoke run")
    parser.add_argument("--only", default="", help="run benchmarks whose name contains this")
    parser.add_argument("--single", default="", help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    import numpy as np

    if args.single:
        # one benchmark in this (fresh) process
        dict(discover())[args.single](args.quick)
        return 0

    print(f"python {platform.python_version()}, numpy {np.__version__}, {platform.machine()}")
    failed = 0
    for name, _bench in discover():
        if args.only and args.only not in name:
            continue
        print(f"\n== {name} ==", flush=True)
        t0 = time.perf_counter()
        # each benchmark runs in its own process, so that pools, clusters and caches
        # left by one do not slow down the next
        cmd = [sys.executable, str(Path(__file__).resolve()), "--single", name]
        if args.quick:
            cmd.append("--quick")
        status = subprocess.run(cmd, check=False).returncode
        print(f"   ({time.perf_counter() - t0:.1f} s)", flush=True)
        failed += status != 0
    if failed:
        print(f"\n{failed} benchmark(s) failed")
    return 1 if failed else 0


if __name__ == "__main__":
    raise SystemExit(main())
