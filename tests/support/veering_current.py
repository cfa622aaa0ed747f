"""A current that turns with depth, grids of wave components spread in direction, and
directional kernels computed with the critical-layer warnings silenced."""

import warnings

import numpy as np

from estuarywaves.physics import profiles, second_order
from estuarywaves.physics.dispersion import CriticalLayerWarning

VEER = (profiles.exponential(2.5, 0.25), profiles.exponential(1.2, 0.15))


def veering_current():
    """The vector current of :data:`VEER`: exponential components along x and along y."""
    return profiles.vector(*VEER)


def component_grid(n_f: int, n_d: int, lo: float = 0.7, hi: float = 2.4, spread: float = 1.2,
                   mean: float = 0.3):
    om = np.repeat(np.geomspace(lo, hi, n_f), n_d)
    th = np.tile(mean + np.linspace(-spread, spread, n_d), n_f)
    return om, th


def quiet_directional_kernels(*args, **kwargs):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CriticalLayerWarning)
        return second_order.directional_kernels(*args, return_info=True, **kwargs)
