"""Vertical grids that follow a sampled profile's curvature, not its sampling.

The pair problems and the dispersion solves place nodes where the profile
bends under the waves (:func:`estuarywaves.physics.dispersion.profile_nodes`);
the kernels on a densely sampled profile must then cost about what they cost
on a coarsely sampled one, and their Richardson estimate must still bound the
error against a much finer reference solved on every sample.
"""

import warnings

import numpy as np
import pytest

from estuarywaves.physics import dispersion, profiles, second_order
from estuarywaves.physics.dispersion import CriticalLayerWarning
from estuarywaves.physics.second_order import long_crested, solver
from estuarywaves.physics.water_column import water_column

LENGTH = 9.81 / (2 * np.pi / 8.0) ** 2      # g/ωp² of an 8 s peak, m
DEPTH = 25.0 / LENGTH
ANALYTIC = profiles.exponential(3.0, -0.2)   # opposing, U'' ≠ 0


def _sampled(n_bins, kind="smooth", seed=1):
    z = np.append(np.linspace(-25.0 / LENGTH, -1.35 / LENGTH, n_bins), 0.0)
    u = ANALYTIC.U(z)
    if kind == "ripple":
        u = u + 0.003 * np.sin(40.0 * z)
    elif kind == "noisy":
        u = u + 0.002 * np.random.default_rng(seed).standard_normal(z.size)
    return profiles.sampled(z, u, surface_frame=True)


def _every_sample_grid(column, k, n):
    """The reference grid: geometric steps merged with every sample (4 sub-steps each)."""
    prof = column.profile
    z_u = column.uniform_level
    z_b = z_u if np.isfinite(z_u) else -dispersion.DEPTH_FACTOR / (2.0 * k.min())
    ell = min(1.0 / (2.0 * k.max()), dispersion.profile_length_scale(prof))
    return solver.grid_levels(z_b, ell, dispersion.sample_nodes(prof, 4), n)


def _levels(prof, om):
    k = dispersion.wavenumber(om, prof, 1.0, DEPTH)
    return solver.pair_grid(water_column(prof, DEPTH), k, solver.PAIR_STEPS).size


def test_nodes_follow_curvature_not_sampling():
    om = np.linspace(0.45, 2.6, 16)
    few, many = _sampled(25), _sampled(201)
    assert dispersion.profile_nodes(many, -DEPTH, 0.3).size < 40
    assert _levels(many, om) <= 1.1 * _levels(few, om)
    assert _levels(many, om) <= 1.4 * _levels(ANALYTIC, om)
    # a profile that bends at every sample gets nodes there
    assert dispersion.profile_nodes(_sampled(41, "noisy"), -DEPTH, 0.3).size > 41
    # the joins (deepest sample) are always nodes
    deepest = profiles.profile_chain(many)[-1].z_bottom
    assert np.isclose(dispersion.profile_nodes(many, -2 * DEPTH, 0.3), deepest).any()


@pytest.mark.parametrize("n_bins, kind", [(201, "smooth"), (201, "ripple"), (25, "ripple"),
                                          (41, "noisy")])
def test_error_estimate_bounds_error_against_every_sample_reference(monkeypatch, n_bins, kind):
    om = np.linspace(0.45, 2.6, 20)
    prof = _sampled(n_bins, kind)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CriticalLayerWarning)
        ap, am, info = second_order.kernels(om, prof, g=1.0, depth=DEPTH, return_info=True)
        with monkeypatch.context() as m:
            m.setattr(long_crested, "pair_grid", _every_sample_grid)
            rp, rm = second_order.kernels(om, prof, g=1.0, depth=DEPTH, n_steps=1024,
                                          estimate_error=False)
    scale = np.abs(rp).max()
    worst = max(np.abs(ap - rp).max(), np.abs(am - rm).max())
    largest = max(info.error_plus.max(), info.error_minus.max())
    assert worst < 1e-5 * scale
    assert worst <= largest
    # entry by entry, to 1e-2 of the largest estimate: the fit of a rough profile has
    # kinks at its samples inside cells where it barely bends, whose error converges
    # at a lower order than the estimate assumes
    assert np.all(info.error_plus >= np.abs(ap - rp) - 1e-2 * largest - 1e-12 * scale)
    assert np.all(info.error_minus >= np.abs(am - rm) - 1e-2 * largest - 1e-12 * scale)


@pytest.mark.parametrize("kind", ["smooth", "ripple"])
def test_wavenumber_error_estimate_bounds_error_on_dense_profile(kind):
    om = np.linspace(0.45, 2.6, 20)
    prof = _sampled(201, kind)
    r = dispersion.solve(om, prof, g=1.0, depth=DEPTH)
    ref = dispersion.solve(om, prof, g=1.0, depth=DEPTH, n_steps=3200)
    assert np.all(np.abs(r.k - ref.k) <= r.error + 1e-13 * ref.k)


def test_dense_and_coarse_sampling_of_one_profile_agree_with_the_analytic_kernels():
    om = np.linspace(0.45, 2.6, 12)
    ap, am = second_order.kernels(om, ANALYTIC, g=1.0, depth=DEPTH)
    scale = np.abs(ap).max()
    for n_bins in (25, 201):
        sp, sm = second_order.kernels(om, _sampled(n_bins), g=1.0, depth=DEPTH)
        # the fit's own departure from the exponential, not the grid, sets this
        assert np.max(np.abs(sp - ap)) < 1e-3 * scale
        assert np.max(np.abs(sm - am)) < 1e-3 * scale
