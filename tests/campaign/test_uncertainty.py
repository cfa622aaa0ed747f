"""The input uncertainty of the effects: its pieces against closed forms and independent
methods, and its coverage on a synthetic campaign with a known truth.

The slow checks (``make slow``): the coverage of the input intervals on 400 synthetic sea
states and of the ebb − flood difference over 100 synthetic campaigns, and the linearised
propagation against a parametric bootstrap on five demo sea states."""

from __future__ import annotations

import warnings
from concurrent.futures import ProcessPoolExecutor
from dataclasses import replace
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from statsmodels.stats.weightstats import DescrStatsW, ttest_ind

from estuarywaves.campaign import config, predictions, uncertainty, uncertainty_summary
from estuarywaves.campaign.config import replace as config_replace
from estuarywaves.campaign.inputs import G, build_sea_states, continue_profile, load_inputs
from estuarywaves.campaign.pipeline import screen
from estuarywaves.physics.still_water import no_current_wavenumber
from support import synthetic_campaign as synthetic


def test_the_effects_restricted_to_three_predictions_are_the_screenings() -> None:
    cfg = synthetic.config(8)
    state = synthetic.truth(0, 1)
    ext = {state.index: continue_profile(state.z, state.u, state.tp, ("zero_shear",),
                                         cfg.polynomial_degree, cfg.noise_m_s)}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        full = {r.profile: r for r in screen(cfg, [state], ext)[state.index]}
        eff, _ = uncertainty.effects_of(cfg, uncertainty._screen(cfg, state), state.frame)
    prim, ref = full["zero_shear"], full[predictions.NO_SHEAR]
    assert eff["exact_skewness_change"] == prim.exact_skewness / ref.exact_skewness - 1.0
    # the tails on fewer levels: the same saddlepoint at 1.25 Hs, batched differently
    assert eff["exact_rogue_ratio"] == pytest.approx(prim.exact_rogue / ref.exact_rogue,
                                                     rel=1e-9)
    assert eff["exact_rogue"] == pytest.approx(prim.exact_rogue, rel=1e-9)


def test_adcp_modes_hold_the_whole_response_of_a_polynomial_continuation() -> None:
    """A polynomial continuation of degree 2 is linear in the bins; in the surface frame its
    response (less U(0)) has rank 2, and the modes give its covariance exactly."""
    cfg = config_replace(synthetic.config(8), methods=("polynomial",), primary="polynomial",
                         polynomial_degree=2)
    state = synthetic.truth(0, 0)
    std = np.linspace(0.01, 0.04, state.z.size)
    zg = np.linspace(state.z[0], 0.0, uncertainty.RESPONSE_POINTS)
    w = np.exp((2 * np.pi / state.tp) ** 2 / G * zg)
    base = uncertainty._response(cfg, state, state.u, zg, w)

    def response(du):
        return uncertainty._response(cfg, state, state.u + du, zg, w) - base

    full = sum(np.outer(r, r) for r in (response(np.eye(state.z.size)[j] * std[j])
                                       for j in range(state.z.size)))
    modes, held = uncertainty.adcp_modes(cfg, state, std)
    assert len(modes) == 2 and held == pytest.approx(1.0, abs=1e-12)
    approx = sum(np.outer(r, r) for r in (response(m) for m in modes))
    np.testing.assert_allclose(approx, full, atol=1e-10 * np.abs(full).max())


def _prop(values: dict) -> uncertainty.Propagated:
    deltas = {name: {e: np.asarray(values.get(name, []), dtype=float)
                     for e in uncertainty.EFFECTS} for name in uncertainty.INPUTS}
    return uncertainty.Propagated({e: 0.0 for e in uncertainty.EFFECTS}, deltas)


def test_variance_degrees_of_freedom_and_quantile() -> None:
    e = uncertainty.EFFECTS[0]
    p = _prop({"spectrum": [0.1, -0.3, 0.2, 0.2], "adcp": [0.1, 0.2], "depth": [0.5]})
    spec = np.mean(np.square([0.1, -0.3, 0.2, 0.2]))
    assert p.variance(e, "spectrum") == pytest.approx(spec)
    assert p.variance(e) == pytest.approx(spec + 0.05 + 0.25)
    assert p.dof(e) == pytest.approx((spec + 0.3) ** 2 / (spec**2 / 4))
    only = _prop({"spectrum": [0.1, -0.3, 0.2, 0.2]})
    assert only.dof(e) == pytest.approx(4.0)
    from scipy import stats
    assert only.quantile(e) == pytest.approx(stats.t.ppf(0.975, 4))
    assert _prop({"adcp": [0.1]}).quantile(e) == uncertainty.Z95


def test_phase_interval_is_the_t_interval_without_common_errors_and_wider_with() -> None:
    rng = np.random.default_rng(5)
    v = rng.normal(0.02, 0.01, 9)
    props = [_prop({"adcp": [0.003]}) for _ in v]
    e = uncertainty.EFFECTS[0]
    mean, lo, hi, _ = uncertainty_summary.phase_interval(v, props, e)
    assert (lo, hi) == DescrStatsW(v).tconfint_mean(0.05)
    common = [_prop({"bin_depth": [0.004]}) for _ in v]
    _, lo2, hi2, var = uncertainty_summary.phase_interval(v, common, e)
    assert var == pytest.approx(v.var(ddof=1) / v.size + 0.004**2)
    assert lo2 < lo and hi2 > hi


def test_ebb_flood_difference_is_welch_without_common_errors() -> None:
    rng = np.random.default_rng(6)
    rows = [{"index": i, "phase": "ebb" if i < 7 else "flood", "profile": "p",
             **{e: rng.normal(0.03 if i < 7 else 0.0, 0.02) for e in uncertainty.EFFECTS}}
            for i in range(16)]
    per = pd.DataFrame(rows)
    props = {i: _prop({"adcp": [0.001]}) for i in range(16)}
    d = uncertainty_summary.phase_differences(per, "p", props).set_index("effect")
    a, b = per.loc[per.phase == "ebb", "exact_rogue"], per.loc[per.phase == "flood", "exact_rogue"]
    _, p_welch, df = ttest_ind(a, b, usevar="unequal")
    assert d.at["exact_rogue_shear", "p_value"] == pytest.approx(p_welch, rel=1e-10)
    assert d.at["exact_rogue_shear", "df"] == pytest.approx(df, rel=1e-10)
    # a common error that moves both phases alike cancels; one that moves them apart does not
    alike = {i: _prop({"depth": [0.01]}) for i in range(16)}
    d2 = uncertainty_summary.phase_differences(per, "p", alike).set_index("effect")
    assert d2.at["exact_rogue_shear", "p_value"] == pytest.approx(p_welch, rel=1e-10)
    apart = {i: _prop({"depth": [0.01 if i < 7 else -0.01]}) for i in range(16)}
    d3 = uncertainty_summary.phase_differences(per, "p", apart).set_index("effect")
    assert d3.at["exact_rogue_shear", "p_value"] > p_welch


def test_zero_scale_has_no_modes() -> None:
    cfg = synthetic.config(8, scale=0.0)
    state = synthetic.truth(0, 0)
    unc = synthetic.uncertainty_of(state, cfg.uncertainty)
    assert not any(uncertainty.modes(cfg, state, unc).values())
    p = uncertainty.propagate_sea_state(cfg, state, unc)
    cols = uncertainty.input_columns(p, p.effects)
    for e in uncertainty.EFFECTS:
        assert cols[f"{e}_input_lo"] == cols[f"{e}_input_hi"] == p.effects[e]


def _coverage(campaigns: int, per_campaign: int, components: int, scale: float = 1.0):
    """``(z, effects)``: ``(y − truth)/(q σ)`` of every synthetic sea state and effect."""
    cfg = synthetic.config(components, scale)
    out = []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for c in range(campaigns):
            truths, measured = synthetic.campaign(c, per_campaign, cfg)
            for t, m in zip(truths, measured, strict=True):
                true, _ = uncertainty.effects_of(cfg, uncertainty._screen(cfg, t), t.frame)
                p = uncertainty.propagate_sea_state(
                    cfg, m, synthetic.uncertainty_of(m, cfg.uncertainty), seed=1000 * c + m.index)
                out.append([(p.effects[e] - true[e]) / (p.quantile(e) * np.sqrt(p.variance(e)))
                            for e in uncertainty.EFFECTS[:4]])
    return np.asarray(out)


def test_input_intervals_cover_the_truth_of_a_synthetic_campaign() -> None:
    """16 sea states, 4 effects: the 95 % intervals cover the true effect in at least 85 % of
    the 64 cases (binomial: 3.6 standard errors below 95 %); intervals half as wide would
    cover about 67 % (3 standard errors below 85 %) and fail."""
    z = _coverage(4, 4, 8)
    assert np.mean(np.abs(z) <= 1.0) >= 0.85
    assert np.mean(np.abs(z) <= 0.5) < 0.85


def test_common_only_propagation_gives_the_full_ebb_flood_interval() -> None:
    """The ebb − flood interval reads only the effects and the common inputs' moves, and the
    propagation of the common inputs alone gives those of the full one, bit for bit."""
    cfg = synthetic.config(8)
    _, measured = synthetic.campaign(3, 4, cfg)
    full, common = {}, {}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for m in measured[:2]:
            unc = synthetic.uncertainty_of(m, cfg.uncertainty)
            full[m.index] = uncertainty.propagate_sea_state(cfg, m, unc, seed=m.index)
            run_cfg, run_unc = synthetic.common_only(cfg, unc)
            common[m.index] = uncertainty.propagate_sea_state(run_cfg, m, run_unc, seed=m.index)
    for i in full:
        assert full[i].effects == common[i].effects
        for k in uncertainty_summary.COMMON_INPUTS:
            for e in uncertainty.EFFECTS:
                np.testing.assert_array_equal(full[i].deltas[k][e], common[i].deltas[k][e])
        assert all(not common[i].deltas[k][e].size for k in ("spectrum", "adcp", "direction")
                   for e in uncertainty.EFFECTS)


def _differences(campaigns: range, per_phase: int, truth_campaigns: range) -> np.ndarray:
    """``(d − truth)/half-width`` of the ebb − flood interval of every campaign and of the
    four effects; the truth the population difference, from the true effects of
    ``truth_campaigns`` (other sea states than the campaigns')."""
    cfg = synthetic.config(8)
    n = 2 * per_phase
    keys = {v: k for k, v in uncertainty_summary.PHASE_EFFECTS.items()}
    shown = uncertainty.EFFECTS[:4]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        true = [(t.phase, uncertainty.effects_of(cfg, uncertainty._screen(cfg, t), t.frame)[0])
                for c in truth_campaigns for t in (synthetic.truth(c, i) for i in range(n))]
        truth = {e: np.mean([x[e] for ph, x in true if ph == "ebb"])
                 - np.mean([x[e] for ph, x in true if ph == "flood"]) for e in shown}
        out = []
        for c in campaigns:
            _, measured = synthetic.campaign(c, n, cfg)
            props = {}
            for m in measured:
                run_cfg, run_unc = synthetic.common_only(
                    cfg, synthetic.uncertainty_of(m, cfg.uncertainty))
                props[m.index] = uncertainty.propagate_sea_state(run_cfg, m, run_unc)
            per = pd.DataFrame([{"index": m.index, "phase": m.phase, "profile": "zero_shear",
                                 **props[m.index].effects} for m in measured])
            d = uncertainty_summary.phase_differences(per, "zero_shear", props)
            d = d.set_index("effect")
            out.append([(d.at[keys[e], "difference"] - truth[e])
                        / (d.at[keys[e], "difference_hi"] - d.at[keys[e], "difference"])
                        for e in shown])
    return np.asarray(out)


def test_ebb_flood_intervals_cover_the_true_difference_of_synthetic_campaigns() -> None:
    """12 campaigns of 4 ebb and 4 flood sea states, 4 effects: the 95 % ebb − flood
    intervals cover the population's difference (from 96 other sea states) in at least
    85 % of the 48 cases (3.2 binomial standard errors below 95 %); intervals half as wide
    (Welch with 3-6 degrees of freedom: an exact method's would cover 73-79 %) cover fewer
    than 85 % and fail."""
    z = _differences(range(12), 4, range(12, 24))
    assert np.mean(np.abs(z) <= 1.0) >= 0.85
    assert np.mean(np.abs(z) <= 0.5) < 0.85


def test_bootstrap_draws_are_reproducible_and_centred() -> None:
    cfg = synthetic.config(8)
    state = synthetic.truth(1, 0)
    unc = synthetic.uncertainty_of(state, cfg.uncertainty)
    a = uncertainty.bootstrap_effects(cfg, state, unc, 3, seed=4)
    b = uncertainty.bootstrap_effects(cfg, state, unc, 3, seed=4)
    np.testing.assert_array_equal(a, b)
    quiet = replace(unc, scale=0.0)
    base, _ = uncertainty.effects_of(cfg, uncertainty._screen(cfg, state), state.frame)
    same = uncertainty.bootstrap_effects(cfg, state, quiet, 2, seed=4)
    np.testing.assert_array_equal(same[0], [base[e] for e in uncertainty.EFFECTS])


def test_moment_matched_adcp_noise_has_exact_moments_and_is_reproducible() -> None:
    eps = uncertainty.adcp_noise(7, 40, seed=3)
    np.testing.assert_allclose(eps.mean(axis=0), 0.0, atol=1e-13)
    np.testing.assert_allclose(eps.T @ eps / 39, np.eye(7), atol=1e-12)
    np.testing.assert_array_equal(eps, uncertainty.adcp_noise(7, 40, seed=3))
    with pytest.raises(ValueError, match="whiten"):
        uncertainty.adcp_noise(7, 8, seed=3)


def test_antithetic_adcp_noise_has_exact_moments_and_mirrored_pairs() -> None:
    eps = uncertainty.adcp_antithetic_noise(7, 8, seed=3)
    assert eps.shape == (16, 7)
    np.testing.assert_array_equal(eps[8:], -eps[:8])
    np.testing.assert_allclose(eps.mean(axis=0), 0.0, atol=1e-14)
    np.testing.assert_allclose(eps.T @ eps / 15, np.eye(7), atol=1e-12)
    np.testing.assert_array_equal(eps, uncertainty.adcp_antithetic_noise(7, 8, seed=3))
    with pytest.raises(ValueError, match="whiten"):
        uncertainty.adcp_antithetic_noise(7, 6, seed=3)


def test_profile_modes_of_a_polynomial_continuation_are_its_exact_linear_propagation(
        monkeypatch) -> None:
    """A polynomial continuation is linear in the bins, U = J u: with moment-matched draws the
    components' Σ_m φ_m φ_mᵀ is J diag(σ²) Jᵀ to round-off, on every level (tail included),
    and in the surface frame its rank is that of the fit less U(0) (degree 2: 2 components)."""
    cfg = config_replace(synthetic.config(8), methods=("polynomial",), primary="polynomial",
                         polynomial_degree=2)
    state = synthetic.truth(0, 0)
    std = np.linspace(0.01, 0.04, state.z.size)
    monkeypatch.setattr(uncertainty, "ADCP_SHARE", 1.0)  # every component
    moves, held = uncertainty.adcp_profile_modes(cfg, state, std, seed=5)
    assert len(moves) == 2 and held == pytest.approx(1.0, abs=1e-12)
    zg = np.linspace(state.z[0] - 5.0, 0.0, 61)

    def surface(u):
        p = continue_profile(state.z, u, state.tp, ("polynomial",), 2, cfg.noise_m_s)
        return np.asarray(p["polynomial"].profile.U(zg))

    base = surface(state.u)
    jac = np.stack([surface(state.u + np.eye(state.z.size)[j] * std[j]) - base
                    for j in range(state.z.size)], axis=1)
    exact = jac @ jac.T
    phi = [0.5 * (np.asarray(p.profile.U(zg)) - np.asarray(m.profile.U(zg))) for p, m in moves]
    approx = sum(np.outer(f, f) for f in phi)
    np.testing.assert_allclose(approx, exact, atol=1e-9 * np.abs(exact).max())
    # the moves are symmetric about the measured continuation
    mid = 0.5 * (np.asarray(moves[0][0].profile.U(zg)) + np.asarray(moves[0][1].profile.U(zg)))
    np.testing.assert_allclose(mid, base, atol=1e-12)


def test_profile_moves_are_twice_differentiable_continuations() -> None:
    """The moved zero-shear continuation is the exact linear combination of continuations, C²:
    U' and U'' agree with central differences of U and U' (second-order convergence), and U,
    U', U'' are continuous across the bins and the taper layer's joins."""
    cfg = synthetic.config(8)
    state = synthetic.truth(0, 0)
    moves, held = uncertainty.adcp_profile_modes(cfg, state, np.full(state.z.size, 0.02), seed=2)
    assert moves and 0.0 < held <= 1.0 and held >= uncertainty.ADCP_SHARE - 1e-12
    prof = moves[0][0].profile
    assert prof.surface_value == pytest.approx(0.0, abs=1e-14)
    z_top = float(state.z[-1])
    taper = 0.5 * float(np.median(np.diff(state.z)))
    joins = np.concatenate([state.z, [z_top + taper]])
    for zj in joins:
        for f in (prof.U, prof.dU, prof.d2U):
            lo, hi = float(f(np.array(zj - 1e-9))), float(f(np.array(zj + 1e-9)))
            assert abs(hi - lo) <= 1e-6 * (1.0 + abs(lo)), (zj, f)
    z = np.linspace(state.z[0] - 3.0, -0.05, 300)
    errs = []
    for h in (1e-2, 5e-3):
        d1 = (prof.U(z + h) - prof.U(z - h)) / (2 * h)
        d2 = (prof.dU(z + h) - prof.dU(z - h)) / (2 * h)
        errs.append((np.max(np.abs(d1 - prof.dU(z))), np.max(np.abs(d2 - prof.d2U(z)))))
    for (e1a, e2a), (e1b, e2b) in zip(errs[:-1], errs[1:], strict=True):
        assert e1b <= 0.3 * e1a + 1e-12 and e2b <= 0.3 * e2a + 1e-10


def test_bound_wave_currents_are_the_effective_current_of_known_profiles() -> None:
    """Row ``i`` over its weight is the effective current at ``κ_i = 2 k_i``: 1 for a uniform
    current, on finite depth (``∫ cosh 2κ(z + h) dz = sinh(2κh)/2κ``) and in deep water, to
    round-off (the kernel is integrated exactly); ``2κ/(2κ + a)`` for ``U = e^{a z}`` in deep
    water and ``2κ (cosh(a h) − …)`` closed form on finite depth, to the interpolation error
    of ``U`` on the levels; the weights are the bands' amplitudes, of unit norm."""
    state = synthetic.truth(0, 0)
    kp = (2 * np.pi / state.tp) ** 2 / G
    amp = np.sqrt(state.density * np.abs(np.gradient(state.omega)))
    w = amp / np.sqrt(np.sum(amp**2))
    a = 0.3
    for depth in (20.0, 8.0, None):
        s = replace(state, depth=depth)
        zg, _ = uncertainty._levels(s, kp)
        rows = uncertainty.bound_wave_currents(s, zg)
        np.testing.assert_allclose(rows.sum(axis=1) / w, 1.0, rtol=1e-10)
        kappa = 2.0 * no_current_wavenumber(s.omega, G, depth)
        c = 2.0 * kappa
        if depth is None:
            exact = c / (c + a)
        else:
            # 2κ/sinh(2κh) ∫_{-h}^0 e^{az} cosh(c(z + h))/… with c = 2κ
            num = (np.exp(c * depth) * (1 - np.exp(-(a + c) * depth)) / (a + c)
                   + np.exp(-c * depth) * (1 - np.exp(-(a - c) * depth)) / (a - c)) / 2
            exact = c * num / np.sinh(c * depth)
        np.testing.assert_allclose(rows @ np.exp(a * zg) / w, exact, rtol=2e-3)


def test_effective_modes_of_a_polynomial_continuation_are_its_exact_linear_propagation(
        ) -> None:
    """A polynomial continuation of degree 2 is linear in the bins, U = J u, and in the surface
    frame of rank 2: with moment-matched draws the two components' effective currents
    ``K φ_m`` give ``K J diag(σ²) Jᵀ Kᵀ`` to round-off, they hold all of it, and the moves are
    symmetric about the measured continuation."""
    cfg = config_replace(synthetic.config(8), methods=("polynomial",), primary="polynomial",
                         polynomial_degree=2)
    state = synthetic.truth(0, 0)
    std = np.linspace(0.01, 0.04, state.z.size)
    moves, held = uncertainty.adcp_effective_modes(cfg, state, std, seed=5)
    assert len(moves) == 2 and held == pytest.approx(1.0, abs=1e-12)
    kp = (2 * np.pi / state.tp) ** 2 / G
    zg, _ = uncertainty._levels(state, kp)
    rows = uncertainty.bound_wave_currents(state, zg)

    def effective(u):
        p = continue_profile(state.z, u, state.tp, ("polynomial",), 2, cfg.noise_m_s)
        return rows @ np.asarray(p["polynomial"].profile.U(zg))

    base = effective(state.u)
    jac = np.stack([effective(state.u + np.eye(state.z.size)[j] * std[j]) - base
                    for j in range(state.z.size)], axis=1)
    exact = jac @ jac.T
    phi = [0.5 * rows @ (np.asarray(p.profile.U(zg)) - np.asarray(m.profile.U(zg)))
           for p, m in moves]
    approx = sum(np.outer(f, f) for f in phi)
    np.testing.assert_allclose(approx, exact, atol=1e-9 * np.abs(exact).max())
    mid = 0.5 * (np.asarray(moves[0][0].profile.U(zg)) + np.asarray(moves[0][1].profile.U(zg)))
    np.testing.assert_allclose(mid, np.asarray(continue_profile(
        state.z, state.u, state.tp, ("polynomial",), 2, cfg.noise_m_s)["polynomial"].profile.U(zg)),
        atol=1e-12)


def test_the_adcp_shapes_key_is_read_and_checked(tmp_path):
    from estuarywaves.campaign import config
    from estuarywaves.runtime.errors import ConfigError

    root = Path(__file__).resolve().parents[2]
    data = root / "sample_data"
    text = (data / "demo_campaign.toml").read_text()
    for name in ("cdip.036.c1.20200210.180000_first10days.nc", "2019-01-17_Long_Beach.txt"):
        text = text.replace(f'"{name}"', f'"{(data / name).as_posix()}"')
    assert config.load_config(root / "sample_data" / "demo_campaign.toml"
                              ).uncertainty_adcp_shapes == "effective"
    for value, ok in (("profile", True), ("response", True), ("effective", True),
                      ("svd", False)):
        path = tmp_path / f"{value}.toml"
        path.write_text(text.replace("[uncertainty]", f'[uncertainty]\nadcp_shapes = "{value}"')
                        if "[uncertainty]" in text else
                        text + f'\n[uncertainty]\nadcp_shapes = "{value}"\n')
        if ok:
            assert config.load_config(path).uncertainty_adcp_shapes == value
        else:
            with pytest.raises(ConfigError, match="adcp_shapes"):
                config.load_config(path)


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


@pytest.mark.slow
def test_input_intervals_cover_the_true_effect_in_93_to_97_percent(campaigns) -> None:
    rows = [r for c in campaigns for r in c if r[4]]
    assert len(rows) == 400
    for e in SHOWN:
        inside = [abs(p.effects[e] - true[e]) <= p.quantile(e) * np.sqrt(p.variance(e))
                  for _, _, true, p, _ in rows]
        print(f"{e}: {np.mean(inside):.3f}")
        assert 0.93 <= np.mean(inside) <= 0.97, e


@pytest.mark.slow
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


@pytest.mark.slow
def test_linearised_propagation_agrees_with_the_bootstrap_on_the_demo() -> None:
    """On demo sea states 5 and 40, the modes' standard deviation of every effect (ADCP noise,
    bins' height, depth, direction, pairing) against that of a parametric bootstrap of the
    same inputs: within 10 % of it.  Neither side is exact: the bootstrap's standard
    deviation has a relative standard error of 2.3-3.3 % at :data:`BOOTSTRAP_DRAWS`, and
    the ADCP modes come from 100 continuations of noisy bins (antithetic, moment-matched
    pairs), whose own sampling error is 0.3-6.3 % (docs/uncertainty.md, section 5)."""
    _agreement(DEMO_STATES)


@pytest.mark.slow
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
