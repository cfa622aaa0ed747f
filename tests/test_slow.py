"""Longer checks (``make slow``): production-size kernels and a paper-scale ensemble."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from estuarywaves.physics import profiles, second_order
from estuarywaves.physics.dispersion import CriticalLayerWarning
from estuarywaves.seas import random_sea, spectra
from estuarywaves.seas.ensemble import run_ensemble
from estuarywaves.theory import narrow_band
from support.example_loader import load_example

pytestmark = pytest.mark.slow


@pytest.mark.parametrize("beta", [0.3, -0.3])
def test_production_kernels_accurate_to_1e_6(beta: float) -> None:
    om = spectra.omega_grid(1.0)
    dens = spectra.jonswap(om, 0.28, 1.0)
    w, _, _ = random_sea.equal_energy_components(om, dens, 128)
    prof = profiles.exponential(2.5, beta)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CriticalLayerWarning)
        ap, am = second_order.kernels(w, prof, 1.0)
        rp, rm = second_order.kernels(w, prof, 1.0, n_steps=1024)
    scale = np.abs(rp).max()
    assert np.abs(ap - rp).max() < 1e-6 * scale
    assert np.abs(am - rm).max() < 1e-6 * scale


def test_opposing_shear_skewness_increase_matches_exact_value() -> None:
    """β = 0.3 raises the second-order skewness by the exact value from the kernels (ε = 0.14).

    The independent value is :func:`narrow_band.second_order_skewness` (the exact
    skewness of the simulated second-order sea, from the kernels and the
    component variances) of each profile: +82.1 %.  The paper quotes +86 % for
    the same case from its own simulation (with |A±| instead of signed kernels).
    The leading-order value (+110.8 %) is rejected: the check resolves the
    higher orders.
    """
    om = spectra.omega_grid(1.0)
    dens = spectra.jonswap(om, 0.28, 1.0)
    out, exact, lo = {}, {}, {}
    for name, prof in (("free", profiles.uniform()), ("opp", profiles.exponential(2.5, 0.3))):
        sea = random_sea.sea_state(om, dens, prof, 128, g=1.0)
        res = run_ensemble(sea, 200, 5638.0, 0.1, seed=11)
        out[name] = res
        exact[name] = narrow_band.second_order_skewness(sea.energy, sea.a_plus, sea.a_minus)
        lo[name] = narrow_band.leading_order_skewness(sea.energy, sea.a_plus, sea.a_minus)
        m = res.nonlinear.moments
        assert abs(m["skewness"] - exact[name]) < 3 * m["skewness_se"], name
    f, o = (out[k].paired_skewness for k in ("free", "opp"))
    change = o["difference"] / f["difference"] - 1.0
    ratio = o["difference"] / f["difference"]
    # SE of the ratio as if the two estimates were independent; they share random
    # numbers and are positively correlated, so this overstates it
    se = ratio * np.hypot(o["se"] / o["difference"], f["se"] / f["difference"])
    expected = exact["opp"] / exact["free"] - 1.0
    assert abs(change - expected) < 3 * se, (change, expected, se)
    assert abs(change - (lo["opp"] / lo["free"] - 1.0)) > 10 * se


#: The Monte Carlo and narrow-band numbers of docs/columbia_river.md, section "Result with the
#: documented choices" (the command below, seed 2017), at the precision printed there.
COLUMBIA_DOCUMENTED = {
    "no_shear": dict(nb_skewness=0.2953, mc_skewness=0.2075, nb_rogue=1.81e-4, mc_rogue_count=381,
                     exact_rogue=1.13e-4),
    "ebb_polynomial": dict(nb_skewness=0.1852, mc_skewness=0.1549, nb_rogue=6.20e-5,
                           mc_rogue_count=204, critical_pairs=92, exact_rogue=5.64e-5),
    "flood_polynomial": dict(nb_skewness=0.3547, mc_skewness=0.2369, nb_rogue=2.89e-4,
                             mc_rogue_count=540, exact_rogue=1.59e-4),
}


def test_columbia_documented_numbers(tmp_path) -> None:
    """The reconstruction reproduces the numbers its documentation quotes.

    It also checks them against the paper within the Monte Carlo error where the
    documentation says they agree: the ebb rogue-probability change (−44.6 %,
    paper §5.5: 6.20e-5 / 1.12e-4 − 1) and the no-shear rogue probability (1.12e-4),
    each within 3 SE; the flood change is not checked (it rests on a free choice).
    """
    from estuarywaves.io.tables import read_table

    mod = load_example("columbia_river_reconstruction")
    argv = ["--realisations", "3000", "--continuation-realisations", "20",
            "--output", str(tmp_path), "--workers", "2"]
    assert mod.main(argv) == 0
    rows = {r["profile"]: r for r in read_table(tmp_path / "results.csv").to_dict("records")}
    for name, values in COLUMBIA_DOCUMENTED.items():
        for key, doc in values.items():
            got = float(rows[name][key])
            if key in ("mc_rogue_count", "critical_pairs"):
                assert got == doc, (name, key, got)
            else:
                # printed to 4 significant figures (3 for probabilities)
                digits = 3 if "rogue" in key else 4
                assert float(f"{got:.{digits}g}") == pytest.approx(doc, rel=1e-12), (name, key)
    r0, eb = rows["no_shear"], rows["ebb_polynomial"]
    n0, c0 = int(r0["mc_rogue_count"]), int(r0["mc_crests"])
    n, c = int(eb["mc_rogue_count"]), int(eb["mc_crests"])
    ratio = (n / c) / (n0 / c0)
    se = ratio * np.sqrt(1 / n + 1 / n0)
    assert abs(ratio - 6.20e-5 / 1.12e-4) < 3 * se
    assert abs(n0 / c0 - 1.12e-4) < 3 * np.sqrt(n0) / c0
