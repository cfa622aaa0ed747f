"""Instants of the synthetic field records: minutes after a fixed start, in nanoseconds."""

from __future__ import annotations

import numpy as np

T0 = np.datetime64("2021-03-01T00:00", "ns")


def minutes_after_t0(m):
    return T0 + (np.asarray(m, dtype=float) * 60e9).astype("timedelta64[ns]")
