"""Campaigns: every paired sea state of a field campaign, screened, simulated and reported.

* :mod:`.pipeline` — ``run_campaign(config)``;
* :mod:`.config`, :mod:`.schema` — the campaign TOML, validated;
* :mod:`.shear_effect`, :mod:`.short_crested` — one sea state with and without shear;
* :mod:`.report`, :mod:`.warning_summary` — tables, figures and provenance;
* :mod:`.cost`, :mod:`.preflight` — what is checked before a run starts.
"""

from __future__ import annotations

from .config import CampaignConfig, config_from_dict, load_config
from .pipeline import (
    CampaignInputs,
    CampaignResult,
    SeaStateInput,
    build_sea_states,
    load_inputs,
    reasons_summary,
    run_campaign,
    screen,
    sea_state_seed,
    select_for_ensembles,
    simulate_selected,
    summarise,
)
from .report import write_campaign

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
