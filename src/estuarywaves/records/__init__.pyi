"""The public names of :mod:`estuarywaves.records`, loaded on first use."""

from .band_split import BandMoments as BandMoments
from .band_split import band_edges as band_edges
from .band_split import band_moments as band_moments
from .band_split import split_run as split_run
from .block_plausibility import PLAUSIBILITY_TESTS as PLAUSIBILITY_TESTS
from .block_plausibility import Plausibility as Plausibility
from .block_plausibility import PlausibilityOptions as PlausibilityOptions
from .block_plausibility import troughs as troughs
from .block_statistics import EXCEEDANCE_LEVELS as EXCEEDANCE_LEVELS
from .block_statistics import BlockStatistics as BlockStatistics
from .block_statistics import block_edges as block_edges
from .block_statistics import block_segments as block_segments
from .block_statistics import good_runs as good_runs
from .block_statistics import lagged_products as lagged_products
from .block_statistics import moment_standard_errors as moment_standard_errors
from .block_statistics import welch_spectrum as welch_spectrum
from .directional_moments import from_2d as from_2d
from .pressure_elevation import PressureElevation as PressureElevation
from .pressure_elevation import elevation_gain as elevation_gain
from .pressure_elevation import pressure_to_elevation as pressure_to_elevation
from .qc import QC_REASONS as QC_REASONS
from .qc import QCOptions as QCOptions
from .qc import qc_masks as qc_masks
from .qc import runs_of as runs_of
