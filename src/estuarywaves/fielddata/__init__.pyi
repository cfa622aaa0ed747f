"""The public names of :mod:`estuarywaves.fielddata`, loaded on first use."""

from .extrapolation import METHODS as METHODS
from .extrapolation import Extrapolation as Extrapolation
from .extrapolation import compare_methods as compare_methods
from .extrapolation import extrapolate as extrapolate
from .extrapolation import extrapolate_vector as extrapolate_vector
from .frames import FrameSpectrum as FrameSpectrum
from .frames import absolute_spectrum as absolute_spectrum
from .frames import blocking_frequency as blocking_frequency
from .frames import intrinsic_spectrum as intrinsic_spectrum
from .jonswap_fit import JonswapFit as JonswapFit
from .jonswap_fit import fit_jonswap as fit_jonswap
from .jonswap_fit import fit_jonswap_1d as fit_jonswap_1d
from .pairing import along_wave_profile as along_wave_profile
from .pairing import mean_wave_direction as mean_wave_direction
from .pairing import pair as pair
from .tidal import PHASES as PHASES
from .tidal import tidal_phase as tidal_phase
from .water_depth import SeaStateDepth as SeaStateDepth
from .water_depth import sea_state_depth as sea_state_depth
