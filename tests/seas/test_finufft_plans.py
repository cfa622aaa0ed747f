"""FINUFFT plans at a reachable tolerance, and the synthesis below the library's floor."""

from __future__ import annotations

import os
import sys
import types

import numpy as np
import pytest

from estuarywaves.seas import finufft_plans, random_sea, spectra, synthesis
from estuarywaves.seas.synthesis import Synthesizer, elevation_direct


class _StrictLibrary:
    """A stand-in for finufft 2.6: refuses ``eps`` below ``floor``, printing it on descriptor 2."""

    def __init__(self, floor: float, *, warn: bool = False, prints: bool = True) -> None:
        self.floor, self.warn, self.prints, self.asked = floor, warn, prints, []
        outer = self

        class Plan:
            def __init__(self, nufft_type, modes, eps, isign, nthreads):
                outer.asked.append(eps)
                self.eps = eps

            def setpts(self, x, s=None):
                if self.eps >= outer.floor:
                    return
                if outer.prints:
                    os.write(2, f"check_sigma error: tol={self.eps:.3g} is below cond#-limited "
                                f"achievable error {outer.floor:.2g}\n".encode())
                if outer.warn:
                    import warnings

                    warnings.warn("FINUFFT eps tolerance too small to achieve", Warning,
                                  stacklevel=2)
                    return
                raise RuntimeError("FINUFFT eps tolerance too small to achieve")

        self.module = types.SimpleNamespace(Plan=Plan)


@pytest.mark.parametrize("warn", [False, True])
def test_refused_tolerance_is_asked_again_at_the_reported_floor(warn, monkeypatch, capfd):
    """Both behaviours (2.6's error, earlier releases' warning): the request is repeated once,
    at the floor the library printed times the margin, and the library's text is not shown."""
    lib = _StrictLibrary(3.2e-13, warn=warn)
    monkeypatch.setitem(sys.modules, "finufft", lib.module)
    _, used = finufft_plans.reachable_plan(1, (4096,), 1e-13, np.zeros(3))
    assert used == pytest.approx(finufft_plans.TOLERANCE_MARGIN * 3.2e-13, rel=1e-12)
    assert lib.asked == [1e-13, used]
    assert "check_sigma" not in capfd.readouterr().err


def test_refusal_without_a_reported_floor_doubles_until_accepted(monkeypatch):
    lib = _StrictLibrary(1e-12, prints=False)
    monkeypatch.setitem(sys.modules, "finufft", lib.module)
    _, used = finufft_plans.reachable_plan(3, 1, 1e-13, np.zeros(3), np.zeros(3))
    assert used == pytest.approx(1.6e-12) and lib.asked == pytest.approx(
        [1e-13, 2e-13, 4e-13, 8e-13, 1.6e-12])


def test_a_library_that_refuses_everything_is_an_error_not_a_loop(monkeypatch):
    monkeypatch.setitem(sys.modules, "finufft", _StrictLibrary(1.0).module)
    with pytest.raises(RuntimeError, match="refuses every tolerance"):
        finufft_plans.reachable_plan(1, (64,), 1e-13, np.zeros(3))


def test_other_library_errors_pass_through(monkeypatch):
    def plan(*args, **kwargs):
        raise RuntimeError("FINUFFT malloc size requested greater than MAX_NF")

    monkeypatch.setitem(sys.modules, "finufft", types.SimpleNamespace(Plan=plan))
    with pytest.raises(RuntimeError, match="MAX_NF"):
        finufft_plans.reachable_plan(1, (64,), 1e-13, np.zeros(3))


def _deep_sea(n: int):
    w = spectra.omega_grid(1.0, max(4001, 32 * n))
    s = spectra.jonswap(w, 0.28, 1.0)
    wi, _, _ = random_sea.equal_energy_components(w, s, n)
    k = wi**2
    kern = ((k[:, None] + k[None, :]) / 4, -np.abs(k[:, None] - k[None, :]) / 4)
    return random_sea.sea_state(w, s, n_components=n, g=1.0, kernels=kern)


@pytest.mark.parametrize("scattered", [False, True])
@pytest.mark.parametrize("finufft", [False, True])
@pytest.mark.parametrize("tol", [1e-15, 1e-13, 1e-10, 1e-8])
def test_synthesis_is_within_its_reported_bound(tol, finufft, scattered, monkeypatch):
    """At every tolerance, 1e-15 (below every release's floor for 4096 modes) included: a
    result, not an exception, within the bound the synthesis reports for the tolerance it
    used; and the bound is informative (within 100 times the error)."""
    if finufft:
        monkeypatch.setattr(synthesis, "PLAN_MEMORY", 0)
    sea = _deep_sea(32)
    a, th = random_sea.random_components(sea, 5, 0)
    t = 2.0 + 0.25 * np.arange(4096)
    if scattered:
        t = np.sort(t + np.random.default_rng(1).uniform(0, 0.1, t.size))
    synth = Synthesizer(t, sea.omega, sea.a_plus, sea.a_minus, tol=tol)
    assert (synth._real is None) == (finufft or scattered)
    assert all(tol <= u <= max(tol, finufft_plans.LARGEST_TOLERANCE) for u in synth.tolerance)
    z1, z2 = synth(a, th)
    d1, d2 = elevation_direct(t, sea.omega, a, th, sea.a_plus, sea.a_minus)
    for z, d, bound in zip((z1, z2), (d1, d2), synth.error_bound(a), strict=True):
        error = np.max(np.abs(z - d))
        assert error <= bound
        assert bound < 100 * max(error, 1e-15 * sea.hs)
    if tol == 1e-15:  # the record is synthesised to 1e-10 Hs
        assert max(synth.error_bound(a)) < 1e-10 * sea.hs


def test_thousand_components_within_the_documented_bound():
    """``simulate --components 1000``: point sets above :data:`PLAN_MEMORY` take FINUFFT; the
    record agrees with the direct sum within :meth:`Synthesizer.error_bound`."""
    sea = _deep_sea(1000)
    t = random_sea.time_axis(60.0, 0.35)
    synth = Synthesizer(t, sea.omega, sea.a_plus, sea.a_minus)
    assert synth._real is None  # too many points to keep their kernel values
    a, th = random_sea.random_components(sea, 0, 0)
    z1, z2 = synth(a, th)
    d1, d2 = elevation_direct(t, sea.omega, a, th, sea.a_plus, sea.a_minus)
    b1, b2 = synth.error_bound(a)
    assert np.max(np.abs(z1 - d1)) <= b1
    assert np.max(np.abs(z2 - d2)) <= b2 < 1e-9 * sea.hs
