"""The names of the former ``estuarywaves.commands``, kept for the release that deprecates it.

The old path ``estuarywaves.commands`` (:mod:`estuarywaves._moved`) imports this
module.  Each subcommand has its own module — :mod:`.analyze` (``analyze``
and ``demo``), :mod:`.read`, :mod:`.fit`, :mod:`.kernels`, :mod:`.simulate` —
and the shared options are in :mod:`.options`; nothing in the package imports
this module.
"""

from __future__ import annotations

from estuarywaves.cli.analyze import DEMO_CONFIG, DEMO_OUTPUT, build_analyze, build_demo
from estuarywaves.cli.fit import build_fit
from estuarywaves.cli.kernels import build_kernels, kernel_pairs
from estuarywaves.cli.options import add_depth_option
from estuarywaves.cli.read import build_read, spectra_table
from estuarywaves.cli.simulate import build_simulate

__all__ = [
    "build_analyze",
    "build_demo",
    "build_read",
    "build_fit",
    "build_kernels",
    "build_simulate",
    "kernel_pairs",
    "spectra_table",
    "add_depth_option",
    "DEMO_CONFIG",
    "DEMO_OUTPUT",
]
