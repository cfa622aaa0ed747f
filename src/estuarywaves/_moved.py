"""Old module paths of estuarywaves, kept for one release as deprecation aliases.

The old paths are those of the flat layout (every module directly in
``estuarywaves/``: ``estuarywaves.dispersion``, ``from estuarywaves.synthesis
import …``) and the measured-record modules in ``estuarywaves.seas``
(``estuarywaves.seas.record_qc``, ``estuarywaves.seas.measured``, …).  Each
still imports, as the very module that lives in its role's subpackage, with a
:class:`DeprecationWarning` that names the new place and the release that
removes the old name (:data:`REMOVED_IN`), once per name.
"""

from __future__ import annotations

import importlib
import importlib.abc
import importlib.util
import sys
import warnings

__all__ = ["MOVED", "REMOVED_IN", "deprecation_message", "install", "module_for"]

#: The release that removes the old names: the minor release after the current one (0.1.x).
REMOVED_IN = "0.2.0"

#: Old module (below ``estuarywaves``) → its new dotted path.
MOVED: dict[str, str] = {
    "errors": "estuarywaves.runtime.errors",
    "threads": "estuarywaves.runtime.threads",
    "chunking": "estuarywaves.runtime.chunking",
    "outputs": "estuarywaves.runtime.atomic",
    "scaleout": "estuarywaves.runtime.scaleout",
    "profiles": "estuarywaves.physics.profiles",
    "still_water": "estuarywaves.physics.still_water",
    "water_column": "estuarywaves.physics.water_column",
    "vertical": "estuarywaves.physics.vertical",
    "dispersion": "estuarywaves.physics.dispersion",
    "veering": "estuarywaves.physics.veering",
    "diagnostics": "estuarywaves.physics.shear_diagnostics",
    "second_order": "estuarywaves.physics.second_order",
    "directional_kernels": "estuarywaves.physics.second_order.directional",
    "kernel_entries": "estuarywaves.physics.second_order.entries",
    "bound_pairs": "estuarywaves.physics.second_order.compiled_pairs",
    "spectra": "estuarywaves.seas.spectra",
    "directions": "estuarywaves.seas.directions",
    "spreading": "estuarywaves.seas.spreading",
    "simulate": "estuarywaves.seas.random_sea",
    "directional_sampling": "estuarywaves.seas.directional_sampling",
    "synthesis": "estuarywaves.seas.synthesis",
    "fixed_point_nufft": "estuarywaves.seas.kept_points_nufft",
    "ensemble": "estuarywaves.seas.ensemble",
    "statistics": "estuarywaves.seas.record_statistics",
    "binning": "estuarywaves.seas.histograms",
    "block_summary": "estuarywaves.seas.block_summary",
    "validity": "estuarywaves.theory.validity",
    "critical_omission": "estuarywaves.theory.critical_omission",
    "tables": "estuarywaves.io.tables",
    "profile_file": "estuarywaves.io.profile_file",
    "fitting": "estuarywaves.fielddata.jonswap_fit",
    "extrapolation": "estuarywaves.fielddata.extrapolation",
    "pairing": "estuarywaves.fielddata.pairing",
    "tidal": "estuarywaves.fielddata.tidal",
    "water_depth": "estuarywaves.fielddata.water_depth",
    "fit_plots": "estuarywaves.plotting.fits",
    "frames": "estuarywaves.fielddata.frames",
    "config": "estuarywaves.campaign.config",
    "schema": "estuarywaves.campaign.schema",
    "preflight": "estuarywaves.campaign.preflight",
    "cost": "estuarywaves.campaign.cost",
    "report": "estuarywaves.campaign.report",
    "shear_comparison": "estuarywaves.campaign.shear_effect",
    "short_crested": "estuarywaves.campaign.short_crested",
    "commands": "estuarywaves.cli.commands",
    "io.ndbc_text": "estuarywaves.io",
    "console": "estuarywaves.cli.console",
    "seas.record_qc": "estuarywaves.records.qc",
    "seas.measured": "estuarywaves.records.block_statistics",
    "seas.pressure_records": "estuarywaves.records.pressure_elevation",
    "seas.block_plausibility": "estuarywaves.records.block_plausibility",
    "seas.band_split": "estuarywaves.records.band_split",
}

_warned: set[str] = set()


def deprecation_message(old: str) -> str:
    """The warning for the old name ``estuarywaves.<old>``: its new place and its removal."""
    return (
        f"estuarywaves.{old} is deprecated and will be removed in estuarywaves {REMOVED_IN}; "
        f"use {MOVED[old]} instead"
    )


def _warn(old: str, new: str, stacklevel: int) -> None:
    if old in _warned:
        return
    _warned.add(old)
    warnings.warn(deprecation_message(old), DeprecationWarning, stacklevel=stacklevel)


class _Alias(importlib.abc.Loader):
    """Loads an old name as the module at its new place."""

    def __init__(self, old: str, new: str) -> None:
        self.old, self.new = old, new

    def create_module(self, spec):
        _warn(self.old, self.new, 3)
        return importlib.import_module(self.new)

    def exec_module(self, module) -> None:
        """The new module is already executed."""


class _OldNames(importlib.abc.MetaPathFinder):
    """Finds ``estuarywaves.<old name>`` for every entry of :data:`MOVED`."""

    def find_spec(self, fullname, path=None, target=None):
        prefix, _, old = fullname.partition(".")
        if prefix != "estuarywaves" or old not in MOVED:
            return None
        return importlib.util.spec_from_loader(fullname, _Alias(old, MOVED[old]))


def module_for(old: str):
    """The module an old top-level name stands for (``estuarywaves.<old>`` attribute access)."""
    new = MOVED[old]
    _warn(old, new, 4)
    return importlib.import_module(new)


def install() -> None:
    """Put the finder of the old names on :data:`sys.meta_path` (once)."""
    if not any(isinstance(f, _OldNames) for f in sys.meta_path):
        sys.meta_path.append(_OldNames())
