"""The public names of :mod:`estuarywaves.campaign`, loaded on first use."""

from .config import CampaignConfig as CampaignConfig
from .config import config_from_dict as config_from_dict
from .config import load_config as load_config
from .inputs import CampaignInputs as CampaignInputs
from .inputs import SeaStateInput as SeaStateInput
from .inputs import build_sea_states as build_sea_states
from .inputs import load_inputs as load_inputs
from .pipeline import CampaignResult as CampaignResult
from .pipeline import reasons_summary as reasons_summary
from .pipeline import run_campaign as run_campaign
from .pipeline import screen as screen
from .pipeline import sea_state_seed as sea_state_seed
from .pipeline import select_for_ensembles as select_for_ensembles
from .pipeline import simulate_selected as simulate_selected
from .report import write_campaign as write_campaign
from .summary import summarise as summarise
