"""The model-current study (``make paper``) in its quick mode, checked against independent values.

Every Monte Carlo skewness is compared with values computed from the kernels
and the component variances alone (no simulation): the exact skewness of the
simulated second-order sea, :func:`narrow_band.second_order_skewness`, at the
paper's steepness, and the exact leading-order skewness
``3E[ζ₁²ζ₂]/σ³``, :func:`narrow_band.leading_order_skewness`, at a small steepness
where the higher orders are below the Monte Carlo error.  Tolerances are
3 standard errors of the estimate being checked.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from support.example_loader import load_example

Z = 3.0  # tolerance in standard errors


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    mod = load_example("model_currents")
    paper = mod.run(["--quick", "--output", str(tmp_path_factory.mktemp("paper")),
                     "--workers", "2"])
    # kernels do not depend on Hs and are cached: the small-steepness run reuses them
    small = mod.run(["--quick", "--steepness", "0.02", "--realisations", "60",
                     "--output", str(tmp_path_factory.mktemp("small")), "--workers", "2"])
    return mod, paper, small


def _cases(res):
    return {r["case"].name: r for r in res["runs"]}


def test_quick_mode_writes_its_outputs(study):
    _, paper, _ = study
    out = paper["args"].output
    for name in ("fig_elevation_pdf.png", "fig_maxima_pdf.png", "fig_crests.png",
                 "fig_largest_crest.png", "fig_skewness.png"):
        assert (out / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    text = (out / "summary.md").read_text(encoding="utf-8")
    assert "exact skewness" in text and "paired SE" in text
    assert not list(out.glob(".*.tmp"))


def test_skewness_matches_exact_second_order_skewness_at_paper_steepness(study):
    _, paper, _ = study
    for name, r in _cases(paper).items():
        m = r["result"].nonlinear.moments
        ps = r["result"].paired_skewness
        exact = r["exact_skewness"]
        assert abs(m["skewness"] - exact) < Z * m["skewness_se"], name
        assert abs(ps["difference"] - exact) < Z * ps["se"], name
        # the paired estimate removes the noise of ζ₁'s third moment
        assert ps["se"] < 0.7 * m["skewness_se"], name


def test_higher_orders_are_resolved_at_paper_steepness(study):
    """At ε = 0.14 the leading order is rejected for strong opposing shear: the check has power."""
    _, paper, _ = study
    c = _cases(paper)
    for name in ("exp beta=+0.3", "linear S=+0.4"):
        ps = c[name]["result"].paired_skewness
        assert abs(ps["difference"] - c[name]["lo_skewness"]) > 10 * ps["se"], name


def test_skewness_matches_leading_order_at_small_steepness(study):
    _, _, small = study
    for name, r in _cases(small).items():
        ps = r["result"].paired_skewness
        lo = r["lo_skewness"]
        # the higher orders (O((kσ)²) relative, exact from the kernels) are below one SE here
        assert abs(r["exact_skewness"] - lo) < ps["se"], name
        assert abs(ps["difference"] - lo) < Z * ps["se"], name
        assert ps["se"] < 0.05 * abs(lo), name  # a 15 % error in the kernels would fail


def test_narrowband_skewness_closed_forms(study):
    _, paper, _ = study
    p = paper["params"]
    c = _cases(paper)
    wm, sigma = p.omega_m, p.sigma
    # no current: A⁺(ω, ω) = k/2 = ω²/2 (g = 1), λ₃ = 6σA⁺ = 3 ω_m² σ
    assert c["no current"]["nb_skewness"] == pytest.approx(3 * wm**2 * sigma, rel=1e-6)
    for s in (-0.4, 0.4):
        # linear shear U = S z: k = ω(ω + S)/g and the Stokes coefficient from the
        # potential-flow formulation (tests/physics/second_order/test_long_crested.py) at k₁ = k₂:
        # A⁺(ω, ω) = k (2ω² + 4ωS + S²) / (4ω²)
        k = wm * (wm + s)
        a = k * (2 * wm**2 + 4 * wm * s + s**2) / (4 * wm**2)
        assert c[f"linear S={s:+.1f}"]["nb_skewness"] == pytest.approx(6 * sigma * a, rel=1e-6)


def test_linear_statistics_match_gaussian_theory(study):
    mod, paper, _ = study
    lin = _cases(paper)["no current"]["result"].linear
    m = lin.moments
    assert abs(m["skewness"]) < Z * m["skewness_se"]
    assert abs(m["kurtosis"] - 3.0) < Z * m["kurtosis_se"]
    # maxima histogram against Cartwright & Longuet-Higgins: chi² over bins with
    # >= 25 expected maxima, within 4 standard deviations of its distribution
    prob = mod.cartwright_longuet_higgins_bins(lin.maxima.edges, paper["params"].nu)
    expected = lin.maxima.total * prob
    keep = expected >= 25
    chi2 = np.sum((lin.maxima.counts - expected)[keep] ** 2 / (expected * (1 - prob))[keep])
    dof = int(keep.sum())
    assert abs(chi2 - dof) < 4 * np.sqrt(2 * dof), (chi2, dof)
    # a wrong bandwidth (the narrow-band limit ν → 0.3) would fail it
    prob_w = mod.cartwright_longuet_higgins_bins(lin.maxima.edges, 0.3)
    exp_w = lin.maxima.total * prob_w
    chi2_w = np.sum((lin.maxima.counts - exp_w)[keep] ** 2 / (exp_w * (1 - prob_w))[keep])
    assert chi2_w > dof + 10 * np.sqrt(2 * dof)


def test_tables_read_back_with_units(study):
    mod, paper, _ = study
    out = paper["args"].output
    header, rows = mod.summary_rows(paper["runs"])
    back = pd.read_csv(out / "summary.csv")
    assert back.columns[0] == "case" and back.columns[-1] == "time [s]"
    assert [c.removesuffix(" [-]") for c in back.columns] == header
    assert back["case"].tolist() == [r[0] for r in rows]
    for j, col in enumerate(back.columns[1:], start=1):
        np.testing.assert_allclose(back[col].to_numpy(float), [float(r[j]) for r in rows],
                                   rtol=1e-7, err_msg=col)
    for path in sorted(out.glob("fig_*.csv")):
        table = pd.read_csv(path)
        assert len(table) > 0, path.name
        for col in table.columns:
            assert col.endswith(" [-]"), (path.name, col)
