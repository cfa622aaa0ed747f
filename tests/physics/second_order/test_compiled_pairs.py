"""The compiled long-crested kernel solve against the numpy reference (``compiled=False``).

Both solve the same RK4 problem on the same levels; the compiled loop
(``compiled_pairs.solve_along_x``, the directional ``solve(..., divide=True)``
without its vanishing terms) forms the coefficients with the numpy solve's order
of operations, and on the development machine the
two gave the same numbers to the last bit in every case below (measured
maximum difference 0).  The tolerances are the required agreement, far below
any real defect: dropping a forcing term or a sign changes the kernels by
1e-3 or more of their largest entry, and an error in the coarse grid changes
the error estimates by O(1) of themselves.
"""

import warnings

import numpy as np
import pytest

from estuarywaves.physics import dispersion, profiles, second_order
from estuarywaves.physics.dispersion import CriticalLayerWarning
from estuarywaves.physics.second_order import compiled_pairs, directional, entries
from estuarywaves.seas import random_sea, spectra
from support.veering_current import component_grid, veering_current

pytest.importorskip("numba")

# required agreement of the kernels, relative to the largest entry of each matrix
KERNEL_RTOL = 1e-13
# required agreement of the Richardson error estimates, relative to their largest entry
# (the estimates are differences of kernels that agree to ~1e-9 of themselves, so this
# needs the kernels themselves to agree to well below an ulp of the entries)
ERROR_RTOL = 1e-10


def _jonswap_omega(n=128):
    w = spectra.omega_grid(1.0, 20001)
    zero = np.zeros((n, n))
    st = random_sea.sea_state(w, spectra.jonswap(w, 0.28, 1.0), None, n, g=1.0,
                              kernels=(zero, zero))
    return st.omega


def _both(om, prof, depth=None, **kw):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CriticalLayerWarning)
        fast = second_order.kernels(om, prof, 1.0, depth, return_info=True, compiled=True, **kw)
        ref = second_order.kernels(om, prof, 1.0, depth, return_info=True, compiled=False, **kw)
    return fast, ref


def _assert_close(fast, ref):
    for a, b in zip(fast[:2], ref[:2], strict=True):
        assert np.max(np.abs(a - b)) <= KERNEL_RTOL * np.max(np.abs(b))
    fi, ri = fast[2], ref[2]
    for name in ("error_plus", "error_minus"):
        a, b = getattr(fi, name), getattr(ri, name)
        assert np.max(np.abs(a - b)) <= ERROR_RTOL * np.max(np.abs(b))
        assert np.max(b) > 0  # the estimate was computed
    # the same pairs flagged and omitted, at the same levels
    for name in ("critical_plus", "critical_minus", "omitted_plus", "omitted_minus",
                 "resonant_plus", "resonant_minus"):
        np.testing.assert_array_equal(getattr(fi, name), getattr(ri, name), err_msg=name)
    for name in ("z_critical_plus", "z_critical_minus"):
        np.testing.assert_array_equal(getattr(fi, name), getattr(ri, name), err_msg=name)
    for name in ("resonance_plus", "resonance_minus"):
        a, b = getattr(fi, name), getattr(ri, name)
        ok = np.isfinite(b)
        np.testing.assert_array_equal(np.isfinite(a), ok, err_msg=name)
        np.testing.assert_allclose(a[ok], b[ok], rtol=1e-12, atol=0, err_msg=name)
    assert fi.n_steps == ri.n_steps and fi.n_critical == ri.n_critical


@pytest.fixture(scope="module")
def jonswap_omega():
    return _jonswap_omega()


def test_deep_water_exponential_profile(jonswap_omega):
    fast, ref = _both(jonswap_omega, profiles.exponential(2.5, 0.3))
    _assert_close(fast, ref)
    assert fast[2].n_critical == 0


def test_finite_depth(jonswap_omega):
    # kh of the lowest component ≈ 0.7: the bed matters
    fast, ref = _both(jonswap_omega, profiles.exponential(2.5, 0.3), depth=3.0)
    _assert_close(fast, ref)


def test_sampled_profile():
    # an ADCP-like record: 13 bins, a smooth shear with a small bump, monotone interpolant
    z = np.linspace(-6.0, -0.25, 13)
    u = 0.25 * np.exp(2.0 * z) + 0.01 * np.sin(1.7 * z)
    prof = profiles.to_surface_frame(profiles.sampled(z, u, warn=False))
    fast, ref = _both(_jonswap_omega(64), prof, depth=8.0)
    _assert_close(fast, ref)


@pytest.mark.parametrize("depth", [None, 4.0])
def test_critical_layers(jonswap_omega, depth):
    # an opposing current: difference components slower than 0.5 meet U(z) = W/K
    # (about 400 of the 8128 difference pairs)
    fast, ref = _both(jonswap_omega, profiles.exponential(2.5, -0.5), depth=depth)
    _assert_close(fast, ref)
    info = fast[2]
    assert info.n_critical > 300
    assert np.all(fast[1][info.omitted_minus] == 0.0)
    # the critical pairs' residuals come from the same Ω₂ → 1 solve as in the reference
    crit = info.critical_minus
    np.testing.assert_array_equal(info.resonance_minus[crit], ref[2].resonance_minus[crit])


def test_long_wave_resonance_on_shallow_water():
    # kh from 0.17 to 1.2: difference components near sqrt(gh) (67 resonant pairs)
    om = np.linspace(0.2, 1.2, 48)
    fast, ref = _both(om, profiles.exponential(2.5, 0.3), depth=0.5)
    _assert_close(fast, ref)
    assert fast[2].n_resonant > 30


def test_independent_of_threads_and_blocks(jonswap_omega):
    prof = profiles.exponential(2.5, -0.3)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CriticalLayerWarning)
        one = second_order.kernels(jonswap_omega, prof, 1.0, return_info=True, workers=1)
        two = second_order.kernels(jonswap_omega, prof, 1.0, return_info=True, workers=2)
    for a, b in zip(one[:2], two[:2], strict=True):
        assert np.array_equal(a, b)
    for name in ("error_plus", "error_minus", "z_critical_plus", "z_critical_minus",
                 "resonance_plus", "resonance_minus"):
        np.testing.assert_array_equal(getattr(one[2], name), getattr(two[2], name))
    assert np.array_equal(one[0], one[0].T) and np.array_equal(one[1], one[1].T)


def test_default_is_compiled_and_entries_agree(jonswap_omega):
    om = jonswap_omega[::4]
    prof = profiles.exponential(2.5, 0.3)
    default = second_order.kernels(om, prof, 1.0, estimate_error=False)
    fast = second_order.kernels(om, prof, 1.0, estimate_error=False, compiled=True)
    assert np.array_equal(default[0], fast[0]) and np.array_equal(default[1], fast[1])
    # the single-entry solver (numpy) gives the same entries
    ap, am, _, _ = entries.kernel_entries(om, prof, 1.0, plus=[(3, 20), (7, 7)],
                                          minus=[(20, 3)])
    scale = np.max(np.abs(fast[0]))
    assert abs(ap[0] - fast[0][3, 20]) <= KERNEL_RTOL * scale
    assert abs(ap[1] - fast[0][7, 7]) <= KERNEL_RTOL * scale
    assert abs(am[0] - fast[1][20, 3]) <= KERNEL_RTOL * scale


def test_uncurved_profile_and_progress():
    om = np.linspace(0.6, 2.0, 40)
    lin = [second_order.kernels(om, profiles.linear(0.2), 1.0, compiled=c) for c in
           (True, False)]
    assert np.array_equal(lin[0][0], lin[1][0]) and np.array_equal(lin[0][1], lin[1][1])
    calls = []
    second_order.kernels(om, profiles.exponential(2.5, 0.3), 1.0, workers=2,
                         progress=lambda d, t: calls.append((d, t)))
    done = [d for d, _ in calls]
    assert done == sorted(done) and calls[-1] == (40 * 41 // 2 + 40 * 39 // 2,) * 2


def test_bad_workers():
    with pytest.raises(ValueError, match="workers"):
        second_order.kernels(np.array([1.0, 1.5]), profiles.exponential(2.5, 0.3), 1.0,
                             workers=0)


@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_the_long_crested_loop_is_the_directional_one_along_x(sign):
    """``solve_along_x`` against the directional ``solve`` with every direction along +x, to
    the last bit, on random fields over a current whose ``Ω₂`` changes sign for some pairs
    (critical levels) and vanishes on a level for one."""
    from estuarywaves.physics.second_order import compiled_pairs

    rng = np.random.default_rng(7)
    n, nl = 9, 2 * 40 + 1
    z = -np.geomspace(30.0, 0.01, nl)
    z[-1] = 0.0
    ux, xy, wr = (rng.standard_normal((n, nl)) for _ in range(3))
    U = 0.8 * np.exp(z / 4.0) - 0.8
    cur = np.stack([U, 0.2 * np.exp(z / 4.0), 0.05 * np.exp(z / 4.0)])
    ia, ib = np.triu_indices(n, 1)
    K = rng.uniform(0.05, 2.0, ia.size)
    W = K * rng.uniform(-0.8, 0.2, ia.size) + 0.3
    W[0] = K[0] * U[nl // 2]  # Ω₂ = 0 on a level
    yh0, vh0 = rng.standard_normal(ia.size), rng.standard_normal(ia.size)
    zero, one = np.zeros((n, nl)), np.ones(ia.size)
    tol = 1e-8 * float(np.max(np.abs(cur[2])))
    full = compiled_pairs.solve(z, ia, ib, sign, K, one, 0 * one, W, ux, zero, zero, xy, wr,
                                zero, np.zeros((n, nl), dtype=bool),
                                np.concatenate([cur, np.zeros((3, nl))]), tol, yh0, vh0, True)
    along = compiled_pairs.solve_along_x(z, ia, ib, sign, K, W, ux, xy, wr, cur, tol, yh0, vh0)
    assert np.isfinite(full[4]).sum() > 3 and np.isnan(full[4]).sum() > 3
    for a, b in zip(along, full, strict=True):
        np.testing.assert_array_equal(a, b)


@pytest.fixture(scope="module")
def veer():
    return veering_current()


def test_critical_scan_finds_the_levels_of_the_full_solve(veer):
    om, th = component_grid(8, 5)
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
