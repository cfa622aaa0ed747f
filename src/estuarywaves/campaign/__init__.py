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

from .config import CampaignConfig, config_from_dict, load_config
from .inputs import CampaignInputs, SeaStateInput, build_sea_states, load_inputs
from .pipeline import (
    CampaignResult,
    reasons_summary,
    run_campaign,
    screen,
    sea_state_seed,
    select_for_ensembles,
    simulate_selected,
)
from .report import write_campaign
from .summary import summarise

__all__ = [
    "CampaignInputs",
    "SeaStateInput",
    "CampaignResult",
    "load_inputs",
    "build_sea_states",
    "sea_state_seed",
    "screen",
    "select_for_ensembles",
    "simulate_selected",
    "summarise",
    "run_campaign",
    "reasons_summary",
    "CampaignConfig",
    "load_config",
    "config_from_dict",
    "write_campaign",
]
