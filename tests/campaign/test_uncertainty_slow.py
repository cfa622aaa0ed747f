"""Coverage of the input intervals on 400 synthetic sea states and of the ebb − flood
difference over 100 synthetic campaigns, and the linearised propagation against a
parametric bootstrap on the demo (``make slow``)."""

from __future__ import annotations

import warnings
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
import pytest

from estuarywaves.campaign import config, uncertainty, uncertainty_summary
from estuarywaves.campaign.inputs import build_sea_states, load_inputs
from support import synthetic_campaign as synthetic

pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parents[2]
CAMPAIGNS, PER_CAMPAIGN, COMPONENTS = 100, 4, 8
SHOWN = uncertainty.EFFECTS[:4]


def _one_campaign(c: int):
    """Truths, effects and propagations of synthetic campaign ``c``."""
    cfg = synthetic.config(COMPONENTS)
    rows = []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        truths, measured = synthetic.campaign(c, PER_CAMPAIGN, cfg)
        for t, m in zip(truths, measured, strict=True):
            true, _ = uncertainty.effects_of(cfg, uncertainty._screen(cfg, t), t.frame)
            p = uncertainty.propagate_sea_state(
                cfg, m, synthetic.uncertainty_of(m, cfg.uncertainty), seed=1000 * c + m.index)
            rows.append((m.index, m.phase, true, p))
    return rows


@pytest.fixture(scope="module")
def campaigns():
    with ProcessPoolExecutor(2) as pool:
        return list(pool.map(_one_campaign, range(CAMPAIGNS)))


def test_input_intervals_cover_the_true_effect_in_93_to_97_percent(campaigns) -> None:
    rows = [r for c in campaigns for r in c]
    assert len(rows) == 400
    for e in SHOWN:
        inside = [abs(p.effects[e] - true[e]) <= p.quantile(e) * np.sqrt(p.variance(e))
                  for _, _, true, p in rows]
        print(f"{e}: {np.mean(inside):.3f}")
        assert 0.93 <= np.mean(inside) <= 0.97, e


def test_ebb_flood_intervals_cover_the_true_difference(campaigns) -> None:
    """The true difference is that of the phases' populations (the mean true effect of the
    400 sea states by phase).  Over 100 campaigns an exact 95 % interval covers in 89-99 %
    of them with probability 0.99 (binomial)."""
    import pandas as pd

    rows = [r for c in campaigns for r in c]
    truth = {}
    for e in SHOWN:
        ebb = np.mean([t[e] for _, ph, t, _ in rows if ph == "ebb"])
        flood = np.mean([t[e] for _, ph, t, _ in rows if ph == "flood"])
        truth[e] = ebb - flood
    keys = {v: k for k, v in uncertainty_summary.PHASE_EFFECTS.items()}
    covered = {e: [] for e in SHOWN}
    for c in campaigns:
        per = pd.DataFrame([{"index": i, "phase": ph, "profile": "zero_shear", **p.effects}
                            for i, ph, _, p in c])
        props = {i: p for i, _, _, p in c}
        d = uncertainty_summary.phase_differences(per, "zero_shear", props).set_index("effect")
        for e in SHOWN:
            lo, hi = d.at[keys[e], "difference_lo"], d.at[keys[e], "difference_hi"]
            covered[e].append(lo <= truth[e] <= hi)
    for e in SHOWN:
        print(f"ebb - flood {e}: {np.mean(covered[e]):.2f}")
        assert 0.89 <= np.mean(covered[e]) <= 0.99, e


@pytest.mark.xfail(strict=True, reason="demo sea state 40: the shear effect on the skewness's "
                   "modal standard deviation is 0.80 of the bootstrap's (docs/uncertainty.md)")
def test_linearised_propagation_agrees_with_the_bootstrap_on_the_demo() -> None:
    """On demo sea states, the modes' standard deviation of every effect (ADCP noise, bins'
    height, depth, direction, pairing) against that of 200 bootstrap draws of the same
    inputs: within 10 % of it (the draws' own standard error: 5 %)."""
    cfg = config.load_config(ROOT / "sample_data" / "demo_campaign.toml")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        inputs = load_inputs(cfg)
        states, _ = build_sea_states(cfg, inputs)
    picked = [states[i] for i in (5, 40)]
    modal = tuple(k for k in uncertainty.INPUTS if k not in uncertainty.DRAWN)
    with ProcessPoolExecutor(2) as pool:
        found = list(pool.map(_compare, [(cfg, s, inputs) for s in picked],
                              [modal] * len(picked)))
    for delta, boot in found:
        for e, d, b in zip(uncertainty.EFFECTS, delta, boot, strict=True):
            print(f"{e}: delta {d:.4g}, bootstrap {b:.4g}, ratio {d / b:.3f}")
            assert abs(d / b - 1.0) <= 0.10, e


def _compare(payload, modal):
    cfg, state, inputs = payload
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        unc = uncertainty.sea_state_uncertainty(cfg, state, inputs.spectra,
                                                inputs.adcp[state.adcp_file])
        p = uncertainty.propagate_sea_state(cfg, state, unc, seed=1)
        draws = uncertainty.bootstrap_effects(cfg, state, unc, 200, seed=2, inputs=modal)
    delta = [np.sqrt(sum(p.variance(e, k) for k in modal)) for e in uncertainty.EFFECTS]
    return delta, list(draws.std(axis=0, ddof=1))
