"""Direction conventions: cardinal directions, round trips and the map of directional moments."""

from __future__ import annotations

import numpy as np
import pytest

from estuarywaves.seas import directions
from estuarywaves.seas import spreading as sp
from support.circular_distributions import TH, wrapped_cauchy


def test_cardinal_directions():
    # waves from the north travel south (θ = 3π/2), from the east travel west (π),
    # from the west travel east (0), from the south travel north (π/2)
    got = directions.nautical_from_to_engine([0.0, 90.0, 270.0, 180.0])
    assert got == pytest.approx([1.5 * np.pi, np.pi, 0.0, 0.5 * np.pi], abs=1e-12)
    # an ADCP current going to the north-east travels towards θ = π/4
    assert directions.bearing_to_engine(45.0) == pytest.approx(0.25 * np.pi)
    assert directions.bearing_to_engine(180.0) == pytest.approx(1.5 * np.pi)


def test_direction_round_trips():
    rng = np.random.default_rng(1)
    alpha = rng.uniform(0, 360, 1000)
    back = directions.engine_to_nautical_from(directions.nautical_from_to_engine(alpha))
    assert np.max(np.abs((back - alpha + 180) % 360 - 180)) < 1e-10
    beta = rng.uniform(0, 360, 1000)
    back = directions.engine_to_bearing(directions.bearing_to_engine(beta))
    assert np.max(np.abs((back - beta + 180) % 360 - 180)) < 1e-10
    # coming from α is going to α + 180°
    assert directions.nautical_from_to_engine(alpha) == pytest.approx(
        directions.bearing_to_engine(alpha + 180.0), abs=1e-12
    )
    assert np.isnan(directions.nautical_from_to_engine(np.nan))


def test_moment_transform_against_quadrature():
    # a skewed distribution in the nautical angle α; its moments in the engine angle θ
    # computed by quadrature (θ of every α grid point) must equal the closed-form map
    alpha = TH
    d = 0.6 * wrapped_cauchy(alpha, 0.8, 0.9) + 0.4 * wrapped_cauchy(alpha, 0.5, 3.0)
    m_file = np.array(sp.moments(alpha, d))
    theta = directions.nautical_from_to_engine(np.rad2deg(alpha))
    m_engine = np.array(sp.moments(theta, d))  # D(θ) = D(α(θ)): the map has unit Jacobian
    assert np.array(directions.moments_nautical_to_engine(*m_file)) == pytest.approx(
        m_engine, abs=1e-10
    )
    assert np.array(directions.moments_engine_to_nautical(*m_engine)) == pytest.approx(
        m_file, abs=1e-10
    )
    # the explicit form (−b1, −a1, −a2, b2)
    a1, b1, a2, b2 = m_file
    assert np.array(directions.moments_nautical_to_engine(a1, b1, a2, b2)) == pytest.approx(
        [-b1, -a1, -a2, b2], abs=1e-15
    )
