"""The Columbia River reconstruction reproduces the numbers its documentation quotes."""

from __future__ import annotations

import numpy as np
import pytest

from support.example_loader import load_example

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


@pytest.mark.slow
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
