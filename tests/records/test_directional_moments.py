"""Directional moments of a 2-D spectrum (``records.directional_moments``) against closed forms."""

import numpy as np
import pytest

from estuarywaves.records.directional_moments import from_2d
from estuarywaves.seas import spreading as sp
from support.two_d_spectra import cos2s_spectrum_2d


def test_from_2d_against_closed_form():
    two, e = cos2s_spectrum_2d()
    one = from_2d(two)
    assert one["efth"].dims == ("time", "freq")
    assert one["efth"].values[1] == pytest.approx(e, rel=1e-10)
    r1, r2 = sp.cos2s_moments(6.0)
    a = np.deg2rad(250.0)
    assert one["a1"].values == pytest.approx(np.full((3, 30), r1 * np.cos(a)), abs=1e-10)
    assert one["b2"].values == pytest.approx(np.full((3, 30), r2 * np.sin(2 * a)), abs=1e-10)
    assert one["a1"].attrs["direction_convention"] == "nautical_coming_from"
