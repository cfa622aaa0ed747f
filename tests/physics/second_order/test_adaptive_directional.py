"""Adaptive directional kernels (``method="adaptive"``) against the direct solves.

The adaptive method keeps a coarse vertical solve where its Richardson estimate is below
``0.1 · tolerance · max|A|`` and solves every other pair as the direct method does.  These
tests compare both methods entry by entry on veering currents at finite depth, including a
current strong enough that critical layers lie among the spectrum's difference components,
and check that the critical and resonant pairs are the direct method's.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from estuarywaves.physics import dispersion, profiles, second_order
from estuarywaves.physics.dispersion import CriticalLayerWarning
from estuarywaves.physics.second_order import compiled_pairs, directional, refinement

TOL = 1e-6


def _grid(n_f: int, n_d: int, lo: float = 0.7, hi: float = 2.4, spread: float = 1.2,
          mean: float = 0.3):
    om = np.repeat(np.geomspace(lo, hi, n_f), n_d)
    th = np.tile(mean + np.linspace(-spread, spread, n_d), n_f)
    return om, th


def _both(om, th, prof, depth, **kwargs):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CriticalLayerWarning)
        d = second_order.directional_kernels(om, th, prof, 1.0, depth, return_info=True,
                                             method="direct", **kwargs)
        a = second_order.directional_kernels(om, th, prof, 1.0, depth, return_info=True,
                                             method="adaptive", **kwargs)
    return d, a


def _check_contract(d, a, tol=TOL):
    """Flags identical; refined entries direct; kept entries within their bound."""
    di, ai = d[2], a[2]
    assert ai.method == "adaptive"
    for name in ("critical_plus", "critical_minus", "resonant_plus", "resonant_minus"):
        assert np.array_equal(getattr(di, name), getattr(ai, name)), name
    for name in ("z_critical_plus", "z_critical_minus"):
        assert np.array_equal(getattr(di, name), getattr(ai, name), equal_nan=True), name
    scale = max(np.abs(d[0]).max(), np.abs(d[1]).max())
    # kept entries report the contract; on these small seas they stay within the tenth of
    # it that their coarse estimate was kept under
    bound = 0.1 * tol * scale
    for x, (e_a, e_d) in enumerate(((ai.error_plus, di.error_plus),
                                    (ai.error_minus, di.error_minus))):
        diff = np.abs(a[x] - d[x])
        # every entry within its reported error of the direct one (and the direct one's own)
        assert np.all(diff <= e_a + e_d + 1e-14 * scale)
        # and within the contract wherever the direct estimate is within it
        good = e_d <= bound
        assert np.all(diff[good] <= 1.01 * bound)
    return scale


@pytest.fixture(scope="module")
def veer():
    return profiles.vector(profiles.exponential(2.5, 0.25), profiles.exponential(1.2, 0.15))


def test_adaptive_matches_direct_on_a_veering_current_on_finite_depth(veer):
    om, th = _grid(12, 6)
    d, a = _both(om, th, veer, 3.0)
    _check_contract(d, a)
    info = a[2]
    assert info.coarse_steps == second_order.PAIR_STEPS // 4
    assert info.n_checked > 0
    # the coarse grid alone is not good enough everywhere: some pairs were refined ...
    assert 0 < info.n_refined < om.size * (om.size + 1) // 2
    # ... and those are the direct entries
    scale = np.abs(d[0]).max()
    for x, full in ((0, info.full_plus), (1, info.full_minus)):
        assert full.any() and not full.all()
        assert np.abs(a[x] - d[x])[full].max() <= 1e-13 * scale
        # the coarse values kept differ from the direct ones (else nothing was saved)
        kept = ~full & ~(info.omitted_plus if x == 0 else info.omitted_minus)
        np.fill_diagonal(kept, False)
        assert np.abs(a[x] - d[x])[kept].max() > 1e-12 * scale


def test_adaptive_with_critical_layers_among_the_difference_components():
    # a strong following current: the deep current outruns the difference components of
    # high-frequency pairs, whose critical layers lie inside the column
    prof = profiles.vector(profiles.exponential(2.0, 0.6), profiles.exponential(1.0, 0.35))
    om, th = _grid(14, 5, lo=0.8, hi=3.0, spread=0.9, mean=0.2)
    d, a = _both(om, th, prof, 2.5)
    assert d[2].n_critical > 20
    _check_contract(d, a)
    # the pairs next to a critical one are the hardest; the coarse grid must not be kept
    # there where it is wrong by more than the bound
    crit = d[2].critical_minus
    near = np.zeros_like(crit)
    order = np.lexsort((th, om))
    ix = np.ix_(order, order)
    from scipy import ndimage
    near[ix] = ndimage.binary_dilation(crit[ix]) & ~crit[ix]
    scale = max(np.abs(d[0]).max(), np.abs(d[1]).max())
    assert np.abs(a[1] - d[1])[near].max() <= 0.1 * TOL * scale + d[2].error_minus[near].max()


def test_the_comparison_fails_when_the_coarse_grid_is_kept_everywhere(monkeypatch):
    # the contract check above is tight enough to see the coarse grid's own error
    monkeypatch.setattr(refinement, "refine_mask",
                        lambda estimate, omitted, threshold: np.zeros_like(omitted))
    monkeypatch.setattr(refinement, "SAMPLE_EVERY", 10**9)
    prof = profiles.vector(profiles.exponential(2.0, 0.6), profiles.exponential(1.0, 0.35))
    om, th = _grid(14, 5, lo=0.8, hi=3.0, spread=0.9, mean=0.2)
    d, a = _both(om, th, prof, 2.5)
    with pytest.raises(AssertionError):
        _check_contract(d, a)


def test_adaptive_on_a_sampled_41_bin_veering_profile(veer):
    z = np.linspace(-3.0, 0.0, 41)
    ux, uy = veer.components
    prof = profiles.vector(profiles.sampled(z, ux.U(z)), profiles.sampled(z, uy.U(z)))
    om, th = _grid(10, 6)
    d, a = _both(om, th, prof, 3.0)
    _check_contract(d, a)


def test_a_tiny_tolerance_refines_every_pair_to_the_direct_kernels(veer):
    om, th = _grid(6, 4)
    d, a = _both(om, th, veer, 3.0, tolerance=1e-14)
    scale = np.abs(d[0]).max()
    assert np.abs(a[0] - d[0]).max() <= 1e-13 * scale
    assert np.abs(a[1] - d[1]).max() <= 1e-13 * scale


def test_failed_checks_send_their_neighbourhood_to_the_full_grid(veer, monkeypatch):
    # keep every coarse value whatever its estimate: the sampled checks then fail where
    # the coarse grid is off by more than the bound, and their neighbourhoods are solved
    # on the full grid
    monkeypatch.setattr(refinement, "refine_mask",
                        lambda estimate, omitted, threshold: np.zeros_like(omitted))
    monkeypatch.setattr(refinement, "SAMPLE_EVERY", 3)
    om, th = _grid(12, 6)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CriticalLayerWarning)
        d = second_order.directional_kernels(om, th, veer, 1.0, 3.0, return_info=True)
        a = second_order.directional_kernels(om, th, veer, 1.0, 3.0, return_info=True,
                                             method="adaptive", tolerance=1e-9)
    info = a[2]
    assert info.n_check_failed > 0
    assert info.n_refined > 0
    # the entries solved on the full grid, checks and their failed neighbourhoods, are the
    # direct ones; there are more of them than checks
    scale = np.abs(d[0]).max()
    for x, full in ((0, info.full_plus), (1, info.full_minus)):
        assert np.abs(a[x] - d[x])[full].max() <= 1e-13 * scale
    assert int(np.triu(info.full_plus).sum() + np.triu(info.full_minus, 1).sum()) == (
        info.n_checked + info.n_refined)
    assert info.n_refined > info.n_check_failed


def test_critical_scan_finds_the_levels_of_the_full_solve(veer):
    om, th = _grid(8, 5)
    order = np.lexsort((th, om))
    om_s, th_s = om[order], th[order]
    k = dispersion.wavenumber_towards(om_s, th_s, veer, 1.0, 3.0)
    z = directional._levels(veer, 3.0, k, 128)
    f = directional._fields(om_s, th_s, k, veer, 3.0, z)
    scale = max(float(np.max(np.abs(f.cur[2]))), float(np.max(np.abs(f.cur[5]))))
    cur = np.ascontiguousarray(np.stack(f.cur))
    rows = f.rows()
    column = directional.water_column(veer.components[0], 3.0)
    found = 0
    for sign, first in ((1, 0), (-1, 1)):
        ia, ib = np.triu_indices(om.size, first)
        if sign == -1:
            ia, ib = ib, ia
        K, Theta, W = directional._pair_geometry(om_s, th_s, k, ia, ib, sign)
        Yh0, Vh0 = column.bed_state(K, z[0])
        tol = directional._ACTIVE_TOL * scale
        full = compiled_pairs.solve(z, ia, ib, float(sign), K, np.cos(Theta), np.sin(Theta), W,
                                    *rows, cur, tol, np.ascontiguousarray(Yh0),
                                    np.ascontiguousarray(Vh0), False)
        scan = compiled_pairs.critical_scan(z, ia, ib, K, np.cos(Theta), np.sin(Theta), W,
                                            rows[6], cur, tol)
        found += int(np.isfinite(full[4]).sum())
        assert np.array_equal(full[4], scan, equal_nan=True)
    assert found > 0


def test_refinement_masks():
    order = np.array([2, 0, 1, 3])
    failed = np.zeros((4, 4), dtype=bool)
    failed[order[0], order[3]] = failed[order[3], order[0]] = True
    grown = refinement.failed_checks(failed, order, reach=1)
    assert np.array_equal(grown, grown.T)
    ranks = np.argsort(order)
    rows, cols = np.nonzero(grown)
    # within one sorted component of (0, 3) or of (3, 0)
    assert np.all((np.abs(ranks[rows] - 0) <= 1) & (np.abs(ranks[cols] - 3) <= 1)
                  | (np.abs(ranks[rows] - 3) <= 1) & (np.abs(ranks[cols] - 0) <= 1))
    kept = np.ones((4, 4), dtype=bool)
    s1 = refinement.sample_mask(kept, order, every=3)
    s2 = refinement.sample_mask(kept, order, every=3)
    assert np.array_equal(s1, s2) and np.array_equal(s1, s1.T) and s1.any()
    p, q = refinement.sorted_pairs(s1, order)
    assert np.all(p <= q)


@pytest.mark.parametrize("kwargs, match", [({"method": "interp"}, "method"),
                                           ({"tolerance": 0.0}, "tolerance"),
                                           ({"tolerance": np.nan}, "tolerance")])
def test_bad_method_or_tolerance(kwargs, match, veer):
    with pytest.raises(ValueError, match=match):
        second_order.directional_kernels([1.0, 1.2], [0.0, 0.3], veer, 1.0, 3.0, **kwargs)


def test_without_curvature_the_adaptive_method_is_the_closed_form():
    om, th = _grid(5, 3)
    d, a = _both(om, th, profiles.linear(0.0), 4.0)
    assert a[2].method == "direct"
    assert np.array_equal(a[0], d[0]) and np.array_equal(a[1], d[1])
