"""Process pools of the ensemble still work after the compiled directional solver ran."""

from __future__ import annotations

import numpy as np

from estuarywaves.physics import profiles
from support.veering_current import VEER, quiet_directional_kernels


def test_process_pools_still_work_after_the_compiled_solver_ran():
    # the compiled loops must not leave a threading runtime that a fork cannot survive
    from estuarywaves.seas import ensemble, random_sea, spectra

    om = np.repeat(np.linspace(0.7, 2.0, 4), 2)
    th = np.tile([0.0, 0.6], 4)
    quiet_directional_kernels(om, th, profiles.vector(*VEER), 1.0, 3.0, compiled=True, workers=2)
    w = spectra.omega_grid(1.0, 2001)
    sea = random_sea.sea_state(w, spectra.jonswap(w, 0.1, 1.0), profiles.uniform(), 32, g=1.0)
    res = ensemble.run_ensemble(sea, 4, 200.0, 0.25, seed=1, workers=2)
    assert res.n_realisations == 4
