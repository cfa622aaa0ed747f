"""Check that a CSV table written by the toolkit reads back with pandas to the same table."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pandas as pd

from estuarywaves.io.tables import NO_UNIT, strip_units, with_units

_UNIT = re.compile(r" \[[^\[\]]+\]$")


def assert_reads_back(path: Path, df: pd.DataFrame, *, length: str = "m",
                      time: str = "s") -> pd.DataFrame:
    """Read ``path`` with :func:`pandas.read_csv` and compare it with ``df``.

    The header must be ``df``'s columns with their units (every numeric column
    carries one), and every value must read back: numbers to 12 digits, times
    exactly, text as written (an empty field reads back as NaN).
    """
    back = pd.read_csv(path)
    header = with_units(df, length=length, time=time, strict=True).columns
    assert list(back.columns) == list(header), path
    assert strip_units(back.columns) == [str(c) for c in df.columns], path
    for col, label in zip(df.columns, back.columns, strict=True):
        if df[col].dtype.kind in "fiuM" and col not in NO_UNIT:
            assert _UNIT.search(label), f"{path.name}: numeric column {label!r} has no unit"
    assert len(back) == len(df), path
    for col, label in zip(df.columns, back.columns, strict=True):
        a, b = df[col], back[label]
        if a.dtype.kind in "fiub":
            np.testing.assert_allclose(b.to_numpy(float), a.to_numpy(float), rtol=1e-12,
                                       err_msg=f"{path.name}: {label}")
        elif a.dtype.kind == "M":
            assert (pd.to_datetime(b).to_numpy() == a.to_numpy()).all(), f"{path.name}: {label}"
        else:
            def text(s: pd.Series) -> list[str]:
                return ["" if pd.isna(v) else str(v) for v in s]

            assert text(b) == text(a), f"{path.name}: {label}"
    return back
