"""The fast narrow-band path against the full kernel matrices on the array path.

:func:`estuarywaves.physics.second_order.entries.kernel_entries` solves only the requested
pairs, and :mod:`estuarywaves.physics.vertical` steps the columns in compiled code;
both must reproduce :func:`estuarywaves.physics.second_order.kernels` computed
entirely on the array path (``COMPILED = False``) to rounding.
"""

import warnings

import numpy as np
import pytest

from estuarywaves.physics import profiles, second_order, vertical
from estuarywaves.physics.dispersion import CriticalLayerWarning
from estuarywaves.physics.second_order.entries import kernel_entries

G = 9.81
RTOL = 1e-12


def _sampled():
    """A measured-like sampled profile (as in the screening benchmark), surface frame."""
    rng = np.random.default_rng(3)
    z = -np.arange(1.35, 25.0, 0.5)[::-1]
    u = 0.6 * (0.3 + 0.7 * np.exp(z / 6.0)) + 0.005 * rng.standard_normal(z.size)
    prof = profiles.sampled(z, u, smoothing=z.size * 0.01**2, warn=False)
    return profiles.to_surface_frame(prof)


CASES = [
    ("exponential", lambda: profiles.exponential(2.5, 0.3), None, 1.0, 1.0),
    ("exponential opposing", lambda: profiles.exponential(2.5, -0.2), None, 1.0, 1.2),
    ("sampled", _sampled, None, G, 0.7),
    ("sampled, 25 m", _sampled, 25.0, G, 0.6),
    ("exponential, finite depth", lambda: profiles.exponential(2.5, 0.3), 3.0, 1.0, 1.0),
    ("uniform, finite depth", profiles.uniform, 25.0, G, 0.7),
]


def _reference_kernels(monkeypatch, om, prof, g, depth):
    with monkeypatch.context() as m:
        m.setattr(vertical, "COMPILED", False)
        return second_order.kernels(om, prof, g, depth, estimate_error=False)


@pytest.mark.parametrize(("name", "make", "depth", "g", "omega"), CASES,
                         ids=[c[0] for c in CASES])
def test_narrowband_coefficients_equal_full_kernels(monkeypatch, name, make, depth, g, omega):
    prof = make()
    eps = second_order.SETDOWN_STEP
    om = omega * np.array([1.0 - 2.0 * eps, 1.0 - eps, 1.0, 1.0 + eps, 1.0 + 2.0 * eps])
    ap, am = _reference_kernels(monkeypatch, om, prof, g, depth)
    a, a0 = second_order.narrowband_coefficients(omega, prof, g, depth)
    np.testing.assert_allclose(a, ap[2, 2], rtol=RTOL, atol=0)
    np.testing.assert_allclose(a0, (4.0 * am[1, 3] - am[0, 4]) / 3.0, rtol=RTOL, atol=0)
    diag = _reference_kernels(monkeypatch, np.array([omega]), prof, g, depth)[0][0, 0]
    np.testing.assert_allclose(second_order.narrowband_coefficient(omega, prof, g, depth),
                               diag, rtol=RTOL, atol=0)


@pytest.mark.parametrize(("name", "make", "depth", "g", "omega"), CASES,
                         ids=[c[0] for c in CASES])
def test_arbitrary_entries_equal_full_kernels(monkeypatch, name, make, depth, g, omega):
    prof = make()
    om = omega * np.linspace(0.7, 1.6, 7)
    ap, am = _reference_kernels(monkeypatch, om, prof, g, depth)
    plus = [(0, 0), (1, 5), (6, 2), (6, 6)]
    minus = [(1, 0), (2, 6), (5, 3)]
    vp, vm, bp, bm = kernel_entries(om, prof, g, depth, plus=plus, minus=minus)
    np.testing.assert_allclose(vp, [ap[i, j] for i, j in plus], rtol=RTOL, atol=0)
    np.testing.assert_allclose(vm, [am[i, j] for i, j in minus], rtol=RTOL, atol=0)
    assert not bp.any() and not bm.any()


def test_stokes_coefficient_equals_kernel_diagonal(monkeypatch):
    prof = _sampled()
    om = np.array([0.9, 0.5, 0.7])
    ref = [_reference_kernels(monkeypatch, np.array([w]), prof, G, 25.0)[0][0, 0] for w in om]
    np.testing.assert_allclose(second_order.stokes_coefficient(om, prof, G, 25.0), ref,
                               rtol=RTOL, atol=0)


def test_omitted_entries_are_flagged_with_a_warning():
    # kh ≈ 0.1 on 1 m depth: the mean wave's bound components are near-resonant
    with pytest.warns(CriticalLayerWarning):
        vp, _, bp, _ = kernel_entries(np.array([0.1]), profiles.uniform(), 1.0, 1.0,
                                      plus=[(0, 0)])
    assert bp[0] and vp[0] == 0.0


def test_difference_pair_needs_distinct_frequencies():
    with pytest.raises(ValueError, match="distinct"):
        kernel_entries(np.array([1.0, 1.1]), profiles.uniform(), 1.0, minus=[(1, 1)])


# ---------------------------------------------------------- compiled steps of vertical


def _random_problem(m, n=64, seed=0):
    rng = np.random.default_rng(seed)
    cn, cm = rng.uniform(0.5, 2.0, (n + 1, m)), rng.uniform(0.5, 2.0, (n, m))
    h = rng.uniform(0.01, 0.05, n)
    y0, v0, scale = (rng.uniform(0.1, 1.0, m) for _ in range(3))
    s = [rng.standard_normal(x.shape) for x in (cn, cm, cn, cm)]
    return cn, cm, h, y0, v0, scale, s


@pytest.mark.parametrize("m", [1, 3, 12, 60])
def test_compiled_steps_equal_array_steps(monkeypatch, m):
    cn, cm, h, y0, v0, scale, s = _random_problem(m)
    fast = [vertical.homogeneous(cn, cm, h, y0, v0, scale, keep=keep) for keep in (False, True)]
    fast_f = vertical.forced(cn, cm, *s, h)
    fast_h2 = vertical.homogeneous(cn, cm, np.repeat(h[:, None], m, 1), y0, v0, scale)
    monkeypatch.setattr(vertical, "COMPILED", False)
    ref = [vertical.homogeneous(cn, cm, h, y0, v0, scale, keep=keep) for keep in (False, True)]
    for a, b in zip(fast, ref, strict=True):
        for x, y in zip(a, b, strict=True):
            np.testing.assert_array_equal(x, y)
    for x, y in zip(fast_f, vertical.forced(cn, cm, *s, h), strict=True):
        np.testing.assert_array_equal(x, y)
    for x, y in zip(fast_h2, ref[0], strict=True):
        np.testing.assert_array_equal(x, y)


def test_compiled_steps_on_division_by_zero_equal_array_steps(monkeypatch):
    cn, cm, h, y0, v0, scale, _ = _random_problem(2)
    zero = np.zeros(2)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        fast = vertical.homogeneous(cn, cm, h, zero, zero, scale, keep=True)
        monkeypatch.setattr(vertical, "COMPILED", False)
        ref = vertical.homogeneous(cn, cm, h, zero, zero, scale, keep=True)
    for x, y in zip(fast, ref, strict=True):
        np.testing.assert_array_equal(x, y)


@pytest.mark.parametrize("depth", [None, 3.0])
def test_kernels_without_error_estimate_are_the_same_to_the_last_bit(depth):
    # the simulation and the campaign's ensembles skip the Richardson solve
    om = np.linspace(0.7, 1.8, 9)
    prof = profiles.exponential(2.5, 0.3)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CriticalLayerWarning)
        full = second_order.kernels(om, prof, 1.0, depth, return_info=True)
        fast = second_order.kernels(om, prof, 1.0, depth, return_info=True,
                                    estimate_error=False)
    for a, b in zip(full[:2], fast[:2], strict=True):
        np.testing.assert_array_equal(a, b)
    for name in ("critical_plus", "critical_minus", "resonance_plus", "resonance_minus"):
        np.testing.assert_array_equal(getattr(full[2], name), getattr(fast[2], name))


@pytest.mark.parametrize("depth", [None, 25.0])
def test_given_wavenumbers_are_those_used(depth):
    """``kernel_entries(wavenumbers=k)`` with the solved ``k`` gives the same bits as
    solving them; wavenumbers of the wrong size or not positive are refused."""
    from estuarywaves.physics import dispersion

    prof = _sampled()
    eps = second_order.SETDOWN_STEP
    om = 0.7 * np.array([1.0 - 2.0 * eps, 1.0 - eps, 1.0, 1.0 + eps, 1.0 + 2.0 * eps])
    k = dispersion.wavenumber(om, prof, G, depth)
    solved = kernel_entries(om, prof, G, depth, plus=[(2, 2)], minus=[(1, 3), (0, 4)])
    given = kernel_entries(om, prof, G, depth, plus=[(2, 2)], minus=[(1, 3), (0, 4)],
                           wavenumbers=k)
    for a, b in zip(solved, given, strict=True):
        np.testing.assert_array_equal(a, b)
    for bad in (k[:4], -k):
        with pytest.raises(ValueError, match="wavenumbers"):
            kernel_entries(om, prof, G, depth, plus=[(2, 2)], wavenumbers=bad)
