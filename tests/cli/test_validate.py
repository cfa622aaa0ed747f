"""``estuarywaves validate`` on the shared CDIP 067 record."""

from __future__ import annotations

import time
from pathlib import Path

import pandas as pd
import pytest

from estuarywaves.cli.app import main

CDIP = Path(__file__).resolve().parents[2] / "sample_data" / "067.20201225_1200.20201225_1600.nc"
pytestmark = pytest.mark.filterwarnings("ignore")


def test_validate_cdip_067(tmp_path, capsys):
    out = tmp_path / "v"
    t0 = time.perf_counter()
    rc = main(["validate", str(CDIP), "--spectra", str(CDIP), "--depth", "262",
               "--realisations", "4", "--output", str(out)])
    assert rc == 0 and time.perf_counter() - t0 < 60
    df = pd.read_csv(out / "validation_blocks.csv")
    for col in ("block_start [UTC]", "hs_m [m]", "measured_skewness [-]",
                "measured_skewness_se [-]", "predicted_skewness [-]"):
        assert col in df.columns
    assert len(df) == 9 and df["valid"].sum() == 8
    ok = df[df["valid"]]
    assert ok["hs_m [m]"].between(1.0, 1.4).all()
    assert ok["measured_skewness_se [-]"].mean() == pytest.approx(0.07, abs=0.015)
    assert ok["predicted_skewness_fixed [-]"].mean() == pytest.approx(0.016, abs=0.004)
    text = (out / "summary.md").read_text()
    assert "cannot test second-order theory" in text
    for name in ("crest_exceedance.png", "skewness_blocks.png", "provenance.json",
                 "validation_pooled.csv"):
        assert (out / name).exists()


def test_validate_bad_option_is_one_line(tmp_path, capsys):
    with pytest.raises(SystemExit) as exc:
        main(["validate", str(CDIP), "--depth", "shallow"])
    assert exc.value.code == 2
    assert main(["validate", str(tmp_path / "missing.nc")]) == 1
    assert "no such file" in capsys.readouterr().err
