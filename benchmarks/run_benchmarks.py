"""Run the benchmarks: every ``benchmarks/bench_*.py`` module's ``BENCHMARKS`` list.

Each entry is a callable ``bench(quick: bool) -> None`` that prints its own
figures (times and ratios measured in this run).  Usage::

    python benchmarks/run_benchmarks.py [--quick] [--only SUBSTRING]
"""

from __future__ import annotations

import argparse
import importlib
import pathlib
import platform
import sys
import time

HERE = pathlib.Path(__file__).resolve().parent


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
    args = parser.parse_args(argv)
    import numpy as np

    print(f"python {platform.python_version()}, numpy {np.__version__}, {platform.machine()}")
    for name, bench in discover():
        if args.only and args.only not in name:
            continue
        print(f"\n== {name} ==", flush=True)
        t0 = time.perf_counter()
        bench(args.quick)
        print(f"   ({time.perf_counter() - t0:.1f} s)", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
