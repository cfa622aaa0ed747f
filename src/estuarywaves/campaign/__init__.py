"""Campaigns: every paired sea state of a field campaign, screened, simulated and reported.

* :mod:`.inputs` — the spectra and ADCP files read and paired, one sea state per pair;
* :mod:`.pipeline` — ``run_campaign(config)``: screening, selection, ensembles;
* :mod:`.summary` — the per-sea-state, per-phase and continuation tables;
* :mod:`.config`, :mod:`.schema` — the campaign TOML, validated;
* :mod:`.shear_effect`, :mod:`.short_crested` — one sea state with and without shear;
* :mod:`.report`, :mod:`.warning_summary` — tables, figures and provenance;
* :mod:`.cost`, :mod:`.preflight` — what is checked before a run starts.
"""

from __future__ import annotations

from estuarywaves._lazy import attach

__getattr__, __dir__, __all__ = attach(__name__, __file__)
