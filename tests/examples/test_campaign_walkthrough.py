"""The campaign walkthrough (``examples/campaign_walkthrough.py``), run on a short ensemble."""

from __future__ import annotations

import numpy as np
import pytest

from support.example_loader import load_example


def test_walkthrough_runs_and_is_consistent(tmp_path):
    mod = load_example("campaign_walkthrough")
    res = mod.main(["--output", str(tmp_path), "--realisations", "4", "--duration", "100"])
    assert (tmp_path / "walkthrough_profiles.png").read_bytes()[:4] == b"\x89PNG"
    assert res["fit_r2"] > 0.9
    results = res["results"]
    assert results[0].profile == "no_shear" and results[0].kp_shift == 0.0
    free = results[0]
    for r in results[1:]:
        assert np.isfinite(r.mc_skewness)
        # shorter peak wave (opposing shear) <-> larger narrow-band skewness, and vice versa
        if abs(r.kp_shift) > 5e-3:
            assert np.sign(r.nb_skewness - free.nb_skewness) == np.sign(r.kp_shift)
    for ex in res["continuations"].values():
        assert float(ex.profile.U(np.array(0.0))) == pytest.approx(0.0, abs=1e-12)
