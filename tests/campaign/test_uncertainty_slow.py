"""Coverage of the input intervals on 400 synthetic sea states and of the ebb − flood
difference over 100 synthetic campaigns, and the linearised propagation against a
parametric bootstrap on five demo sea states (``make slow``)."""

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
#: 100 campaigns of 16 sea states (8 ebb, 8 flood); the first 4 of each fully propagated
#: (the 400 sea states of the per-sea-state coverage), the others through the common
#: inputs only (all the ebb − flood interval reads of them).
CAMPAIGNS, PER_CAMPAIGN, PROPAGATED, COMPONENTS = 100, 16, 4, 8
SHOWN = uncertainty.EFFECTS[:4]


def _one_campaign(c: int):
    """``(index, phase, true effects, propagation, fully propagated)`` of every sea state of
    synthetic campaign ``c``."""
    cfg = synthetic.config(COMPONENTS)
    rows = []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        truths, measured = synthetic.campaign(c, PER_CAMPAIGN, cfg)
        for t, m in zip(truths, measured, strict=True):
            true, _ = uncertainty.effects_of(cfg, uncertainty._screen(cfg, t), t.frame)
            unc = synthetic.uncertainty_of(m, cfg.uncertainty)
            full = m.index < PROPAGATED
            run_cfg, run_unc = (cfg, unc) if full else synthetic.common_only(cfg, unc)
            p = uncertainty.propagate_sea_state(run_cfg, m, run_unc, seed=1000 * c + m.index)
            rows.append((m.index, m.phase, true, p, full))
    return rows


@pytest.fixture(scope="module")
def campaigns():
    with ProcessPoolExecutor(2) as pool:
        return list(pool.map(_one_campaign, range(CAMPAIGNS)))


def test_input_intervals_cover_the_true_effect_in_93_to_97_percent(campaigns) -> None:
    rows = [r for c in campaigns for r in c if r[4]]
    assert len(rows) == 400
    for e in SHOWN:
        inside = [abs(p.effects[e] - true[e]) <= p.quantile(e) * np.sqrt(p.variance(e))
                  for _, _, true, p, _ in rows]
        print(f"{e}: {np.mean(inside):.3f}")
        assert 0.93 <= np.mean(inside) <= 0.97, e


def test_ebb_flood_intervals_cover_the_true_difference_in_93_to_97_percent(campaigns) -> None:
    """The true difference is that of the phases' populations: the mean true effect of the
    800 ebb sea states less that of the 800 flood ones (its own standard error a tenth of a
    campaign's).  Each campaign has 8 sea states per phase; with 2 per phase Welch's
    interval has 1-2 degrees of freedom and covers 97 % of such campaigns even when the
    sea states are resampled from these 1600 (docs/uncertainty.md, section 5).

    Over 100 campaigns an exact 95 % interval covers in 93-97 of them with probability
    0.75 only (binomial; 89-99 with probability 0.99), so this window can fail an exact
    method one time in four.  Measured at this seed (printed): 95, 97, 96 and 96 % for the
    shear effect on the skewness, P(crest > 1.25 Hs), its shear ratio and the shear effect
    on the largest of 1000 crests.
    """
    import pandas as pd

    rows = [r for c in campaigns for r in c]
    assert len(rows) == CAMPAIGNS * PER_CAMPAIGN
    truth = {}
    for e in SHOWN:
        ebb = np.mean([t[e] for _, ph, t, _, _ in rows if ph == "ebb"])
        flood = np.mean([t[e] for _, ph, t, _, _ in rows if ph == "flood"])
        truth[e] = ebb - flood
    keys = {v: k for k, v in uncertainty_summary.PHASE_EFFECTS.items()}
    covered = {e: [] for e in SHOWN}
    for c in campaigns:
        per = pd.DataFrame([{"index": i, "phase": ph, "profile": "zero_shear", **p.effects}
                            for i, ph, _, p, _ in c])
        props = {i: p for i, _, _, p, _ in c}
        d = uncertainty_summary.phase_differences(per, "zero_shear", props).set_index("effect")
        assert (d["ebb_sea_states"] == PER_CAMPAIGN // 2).all()
        for e in SHOWN:
            lo, hi = d.at[keys[e], "difference_lo"], d.at[keys[e], "difference_hi"]
            covered[e].append(lo <= truth[e] <= hi)
    for e in SHOWN:
        print(f"ebb - flood {e}: {np.mean(covered[e]):.2f}")
        assert 0.93 <= np.mean(covered[e]) <= 0.97, e


#: Draws of the reference bootstrap.  The effects' response to the ADCP noise is heavy-tailed
#: (the continuation chooses its knots and limits its slopes from the noisy bins; kurtosis up
#: to 4.5 on the demo), so the relative standard error of a bootstrap standard deviation,
#: sqrt((κ − 1)/(4 B)), is 4.5-6.5 % at 200 draws, and its spread over ten seeds of 200 draws
#: (docs/uncertainty.md, section 5) 3.5-9 %: too coarse for a 10 % check.  At 800 it is
#: 2.3-3.3 %.
BOOTSTRAP_DRAWS = 800

#: The demo's sea states of the check (two of them, and three more spread over the record in
#: ``test_linearised_propagation_agrees_with_the_bootstrap_on_more_demo_sea_states``).
DEMO_STATES, MORE_DEMO_STATES = (5, 40), (15, 55, 70)


def _agreement(picked: tuple[int, ...]) -> None:
    cfg = config.load_config(ROOT / "sample_data" / "demo_campaign.toml")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        inputs = load_inputs(cfg)
        states, _ = build_sea_states(cfg, inputs)
    chosen = [states[i] for i in picked]
    modal = tuple(k for k in uncertainty.INPUTS if k not in uncertainty.DRAWN)
    with ProcessPoolExecutor(2) as pool:
        found = list(pool.map(_compare, [(cfg, s, inputs) for s in chosen],
                              [modal] * len(chosen)))
    bad = []
    for i, (delta, boot) in zip(picked, found, strict=True):
        for e, d, b in zip(uncertainty.EFFECTS, delta, boot, strict=True):
            print(f"sea state {i}, {e}: delta {d:.4g}, bootstrap {b:.4g}, ratio {d / b:.3f}")
            if abs(d / b - 1.0) > 0.10:
                bad.append((i, e, round(d / b, 3)))
    assert not bad, bad


def test_linearised_propagation_agrees_with_the_bootstrap_on_the_demo() -> None:
    """On demo sea states 5 and 40, the modes' standard deviation of every effect (ADCP noise,
    bins' height, depth, direction, pairing) against that of a parametric bootstrap of the
    same inputs: within 10 % of it.  Neither side is exact: the bootstrap's standard
    deviation has a relative standard error of 2.3-3.3 % at :data:`BOOTSTRAP_DRAWS`, and
    the ADCP modes come from 100 continuations of noisy bins (antithetic, moment-matched
    pairs), whose own sampling error is 0.3-6.3 % (docs/uncertainty.md, section 5)."""
    _agreement(DEMO_STATES)


def test_linearised_propagation_agrees_with_the_bootstrap_on_more_demo_sea_states() -> None:
    """The same check on three more sea states, spread over the record."""
    _agreement(MORE_DEMO_STATES)


def _compare(payload, modal):
    cfg, state, inputs = payload
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        unc = uncertainty.sea_state_uncertainty(cfg, state, inputs.spectra,
                                                inputs.adcp[state.adcp_file])
        p = uncertainty.propagate_sea_state(cfg, state, unc, seed=1)
        draws = uncertainty.bootstrap_effects(cfg, state, unc, BOOTSTRAP_DRAWS, seed=2,
                                              inputs=modal)
    delta = [np.sqrt(sum(p.variance(e, k) for k in modal)) for e in uncertainty.EFFECTS]
    return delta, list(draws.std(axis=0, ddof=1))
