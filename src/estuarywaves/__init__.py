"""estuarywaves: second-order wave statistics on vertically sheared currents.

Field-data analysis of wave-buoy spectra and ADCP current profiles: how the
measured vertical shear changes skewness, crest heights and rogue-wave
probability compared with the shear-free prediction (Zheng, Li & Ellingsen,
Phys. Rev. Fluids 8, 2023).
"""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("estuarywaves")
except PackageNotFoundError:  # pragma: no cover - running from a source tree
    __version__ = "0.0.0"

__all__ = ["__version__"]
