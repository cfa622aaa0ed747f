"""The public names of :mod:`estuarywaves.physics`, loaded on first use."""

from .dispersion import CriticalLayerError as CriticalLayerError
from .dispersion import CriticalLayerWarning as CriticalLayerWarning
from .dispersion import linear_modes as linear_modes
from .dispersion import wavenumber as wavenumber
from .profiles import Profile as Profile
from .profiles import ProfileFitWarning as ProfileFitWarning
from .profiles import VectorProfile as VectorProfile
from .profiles import exponential as exponential
from .profiles import linear as linear
from .profiles import sampled as sampled
from .profiles import uniform as uniform
from .profiles import vector as vector
from .second_order import DirectionalKernelInfo as DirectionalKernelInfo
from .second_order import KernelInfo as KernelInfo
from .second_order import directional_kernels as directional_kernels
from .second_order import kernels as kernels
from .still_water import no_current_wavenumber as no_current_wavenumber
