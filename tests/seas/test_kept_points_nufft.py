"""The fixed-point type-1 NUFFT with real output against the exponential sums it evaluates."""

from __future__ import annotations

import numpy as np
import pytest

from estuarywaves.seas.kept_points_nufft import RealTransform, kernel_width


def _problem(rng, n_factors=20, m1=40, m2=300):
    x1 = rng.uniform(-np.pi, np.pi, m1)
    x1[:3] = [0.0, -np.pi, np.pi]  # the ends of the period and the origin
    x2 = rng.uniform(-7.0, 7.0, m2)  # beyond one period: used mod 2π
    c = rng.normal(size=n_factors) + 1j * rng.normal(size=n_factors)
    one = (x1, rng.integers(0, n_factors, m1), -np.ones(m1, int), np.zeros(m1, bool))
    two = (x2, rng.integers(0, n_factors, m2), rng.integers(0, n_factors, m2), rng.random(m2) < 0.5)
    pre = (rng.normal(size=m1) + 1j * rng.normal(size=m1),
           rng.normal(size=m2) + 1j * rng.normal(size=m2))
    return c, (one, two), pre


def _strengths(c, points, pre):
    x, ia, ib, conj_b = points
    s = pre * c[ia]
    pair = ib >= 0
    second = np.where(conj_b, np.conj(c[ib]), c[ib])
    return np.where(pair, s * second, s)


def _exact(n_modes, x, s):
    k = np.arange(n_modes) - n_modes // 2
    return (np.exp(-1j * np.outer(k, x)) @ s).real


@pytest.mark.parametrize("n_modes", [1, 2, 3, 101, 5000])
@pytest.mark.parametrize("tol", [1e-4, 1e-6, 1e-9, 1e-13])
def test_both_outputs_equal_the_exponential_sums(n_modes, tol):
    rng = np.random.default_rng(n_modes)
    c, sets, pre = _problem(rng)
    rt = RealTransform(n_modes, sets, tol)
    z = rt.execute(c, [p[rt.sorted_order(i)] for i, p in enumerate(pre)])
    for i in range(2):
        s = _strengths(c, sets[i], pre[i])
        err = np.max(np.abs(z[i] - _exact(n_modes, sets[i][0], s))) / np.sum(np.abs(s))
        # the requested tolerance, above a floor of FFT round-off: measured at most 0.5 tol for
        # tol >= 1e-9 and 2.7e-13 at tol = 1e-13 with 5000 modes (FINUFFT there: 1.2e-13)
        assert err <= tol + 3e-13, (i, err)


def test_one_output_alone_is_the_same_sum():
    rng = np.random.default_rng(3)
    c, sets, pre = _problem(rng)
    rt = RealTransform(4001, sets, 1e-13)
    ordered = [p[rt.sorted_order(i)] for i, p in enumerate(pre)]
    both = rt.execute(c, ordered)
    first, none = rt.execute(c, [ordered[0], None])
    none2, second = rt.execute(c, [None, ordered[1]])
    assert none is None and none2 is None
    for alone, shared, i in ((first, both[0], 0), (second, both[1], 1)):
        s = _strengths(c, sets[i], pre[i])
        assert np.max(np.abs(alone - shared)) < 1e-13 * np.sum(np.abs(s))


def test_a_unit_point_at_the_origin_gives_ones():
    # Re Σ e^{-ik·0} = 1 for every mode: checks the kernel's Fourier transform alone (measured
    # 2.2e-13 at the outermost modes, the round-off floor of the test above)
    rt = RealTransform(999, [(np.zeros(1), np.zeros(1, int), -np.ones(1, int),
                              np.zeros(1, bool))], 1e-13)
    z, _ = rt.execute(np.ones(1, complex), [np.ones(1, complex)])
    assert np.max(np.abs(z - 1.0)) < 3e-13


def test_error_falls_with_the_tolerance():
    rng = np.random.default_rng(11)
    c, sets, pre = _problem(rng)
    s = _strengths(c, sets[1], pre[1])
    exact = _exact(2000, sets[1][0], s)
    errors = []
    for tol in (1e-3, 1e-5, 1e-7, 1e-9, 1e-11):
        rt = RealTransform(2000, sets, tol)
        z = rt.execute(c, [None, pre[1][rt.sorted_order(1)]])[1]
        errors.append(np.max(np.abs(z - exact)) / np.sum(np.abs(s)))
    assert all(b < 0.1 * a for a, b in zip(errors, errors[1:], strict=False)), errors


def test_kernel_width_and_bad_input():
    assert kernel_width(1e-13) == 18  # ⌈ln(1e14)/(π√(1/3))⌉ = ⌈17.75⌉
    assert kernel_width(1e-6) == 9    # ⌈ln(1e7)/(π√(1/3))⌉ = ⌈8.89⌉
    with pytest.raises(ValueError, match="tolerance"):
        kernel_width(0.0)
    with pytest.raises(ValueError, match="n_modes"):
        RealTransform(0, [(np.zeros(1), np.zeros(1, int), -np.ones(1, int), np.zeros(1, bool))],
                      1e-9)
