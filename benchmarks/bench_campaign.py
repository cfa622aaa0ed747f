"""Campaign: demo wall time, a 1000-sea-state narrow-band screening pass, 1 vs 2 workers.

The screening pass runs in deep water and on a 25 m depth (where the campaign
also screens the deep-water reference of the shear-free and primary profiles),
on spectra in the surface frame; then on 25 m depth with the spectra measured
in the Earth frame (a moored buoy: every prediction maps the spectrum to the
surface-current frame), against the bracketed mapping of every prediction on
full dispersion solves (``frames._BRACKETED_ONLY``, the previous code path)
on every twentieth of the same sea states, in the same run on the same two workers.
"""

from __future__ import annotations

import dataclasses
import pathlib
import resource
import time
import warnings

import numpy as np

from estuarywaves.campaign import config, pipeline, predictions, shear_effect
from estuarywaves.campaign.inputs import G
from estuarywaves.fielddata import frames
from estuarywaves.physics import profiles
from estuarywaves.runtime.scaleout import map_tasks
from estuarywaves.seas import spectra

ROOT = pathlib.Path(__file__).resolve().parents[1]


def _cpu_seconds() -> float:
    """CPU time of this process and of its finished child processes (the workers)."""
    return sum(r.ru_utime + r.ru_stime for r in (resource.getrusage(resource.RUSAGE_SELF),
                                                resource.getrusage(resource.RUSAGE_CHILDREN)))


def _synthetic_sea_states(n: int):
    """``n`` sea states ``(ω, S, Earth-frame profile)``: JONSWAP spectra and sampled,
    measured-like profiles (SI units), the same for every seed-11 call."""
    rng = np.random.default_rng(11)
    z = -np.arange(1.35, 25.0, 0.5)[::-1]
    for _ in range(n):
        tp = rng.uniform(6.0, 12.0)
        wp = 2 * np.pi / tp
        om = np.linspace(0.6 * wp, 2.6 * wp, 64)
        dens = spectra.jonswap(om, rng.uniform(0.5, 3.0), wp, 3.3)
        amp = rng.uniform(-0.8, 0.8)
        u = amp * (0.3 + 0.7 * np.exp(z / 6.0)) + 0.005 * rng.standard_normal(z.size)
        yield om, dens, profiles.sampled(z, u, smoothing=z.size * 0.01**2, warn=False)


def _screen(task):
    """Narrow-band results of one sea state's profiles on its measured spectrum, as the
    campaign screens it (:func:`estuarywaves.campaign.shear_effect.analyse_sea_state`)."""
    settings = shear_effect.SimulationSettings(realisations=0, exact_tails=False)
    return shear_effect.analyse_sea_state(task.omega, task.density, task.profiles, settings,
                                          g=G, depth=task.depth,
                                          deep_reference=task.deep_reference)


def _screen_plan(task):
    """One sea state's predictions mapped to the surface frame and screened, as the campaign
    screens them (:func:`estuarywaves.campaign.predictions.map_plan`, ``analyse_plan``)."""
    settings = shear_effect.SimulationSettings(realisations=0, exact_tails=task.exact_tails,
                                               exact_components=task.exact_components,
                                               reference_samples=task.reference_samples,
                                               seed=task.seed)
    mapped = [predictions.map_plan(task.omega, task.density, p, task.frame, g=G)
              for p in task.plan]
    results = [predictions.analyse_plan(p, m, settings, task.frame, g=G)
               for p, m in zip(task.plan, mapped, strict=True)]
    return results, mapped


def _synthetic_payloads(n: int, depth: float | None = None):
    """Payloads of :func:`_screen` for :func:`_synthetic_sea_states` (the
    surface frame: the profiles shifted to ``U(0) = 0``)."""
    deep_reference = ("no_shear", "shifted_like") if depth is not None else ()
    return [pipeline.ScreenTask(om, dens, {"shifted_like": profiles.to_surface_frame(prof)},
                                depth, deep_reference)
            for om, dens, prof in _synthetic_sea_states(n)]


def _earth_payloads(n: int, depth: float):
    """The sea states of :func:`_synthetic_sea_states` measured in the Earth frame: the
    payloads of :func:`_screen_plan` (no_current, no_shear, the profile and
    the deep-water references of both, each mapped on its Earth-frame current)."""
    out = []
    for om, dens, earth in _synthetic_sea_states(n):
        u0 = float(earth.U(np.array(0.0)))
        plan = predictions.plan_for({"shifted_like": profiles.to_surface_frame(earth)},
                                    {"shifted_like": u0}, "shifted_like", "earth", depth,
                                    ("no_shear", "shifted_like"))
        out.append(pipeline.PlanScreenTask(om, dens, plan, "earth", False, 64, 0, 0))  # narrow band
    return out


def bench_screening(quick: bool) -> None:
    for depth in (None, 25.0):
        _screening(40 if quick else 1000, depth)
    _screening_earth(40 if quick else 1000, 25.0)


def _largest_change(new, ref) -> float:
    """Largest relative change of a narrow-band number between two screenings (of
    ``k_p/k₀ − 1``, itself relative and 0 without shear, the absolute change)."""
    worst = 0.0
    for rn, rr in zip(new, ref, strict=True):
        for a, b in zip(rn[0], rr[0], strict=True):
            for key in ("nb_skewness", "nb_rogue", "a_plus_mm", "kp_shift", "steepness"):
                x, y = getattr(a, key), getattr(b, key)
                if np.isnan(x) and np.isnan(y):
                    continue
                scale = 1.0 if key == "kp_shift" else max(abs(y), 1e-300)
                worst = max(worst, abs(x - y) / scale)
    return worst


NEW_SUB, REF_SUB = "new, every 20th", "bracketed, every 20th"


def _screening_earth(n: int, depth: float) -> None:
    payloads = _earth_payloads(n, depth)
    sub = payloads[::20]
    times, cpu, out = {}, {}, {}
    for label, reference, items in (("new", False, payloads), (NEW_SUB, False, sub),
                                    (REF_SUB, True, sub)):
        frames._BRACKETED_ONLY = reference
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                c0 = _cpu_seconds()
                t0 = time.perf_counter()
                out[label] = map_tasks(_screen_plan, items, workers=2,
                                       progress=False)
                times[label] = time.perf_counter() - t0
                cpu[label] = _cpu_seconds() - c0
        finally:
            frames._BRACKETED_ONLY = False
    blocked = sum(m.blocked_share > 0 for r in out["new"] for m in r[1])
    same_blocked = all(a.blocked_share == b.blocked_share and a.error == b.error
                       for rn, rr in zip(out[NEW_SUB], out[REF_SUB],
                                         strict=True)
                       for a, b in zip(rn[1], rr[1], strict=True))
    change = _largest_change(out[NEW_SUB], out[REF_SUB])
    ref = times[REF_SUB]
    print(f"   narrow-band screening of {n} sea states measured in the Earth frame, depth "
          f"{depth:g} m, {len(payloads[0].plan)} predictions each (no_current, no_shear, one "
          "sampled profile, the deep-water references of both), 2 workers:")
    print(f"     all {n}: {times['new']:.1f} s (CPU {1e3 * cpu['new'] / n:.0f} ms per sea "
          f"state; aim for 1000: 10 s); {blocked} predictions with blocked components")
    print(f"     every 20th ({len(sub)}): {times[NEW_SUB]:.1f} s; bracketed "
          f"mapping on full dispersion solves {ref:.1f} s (CPU "
          f"{1e3 * cpu[REF_SUB] / len(sub):.0f} ms per sea state), "
          f"{ref / times[NEW_SUB]:.2f}x; all {n} at its pace: "
          f"{ref * n / len(sub):.0f} s")
    print(f"     largest relative change of a narrow-band number {change:.1e}; "
          f"identical blocked shares and errors: {same_blocked}")


def _screening(n: int, depth: float | None) -> None:
    payloads = _synthetic_payloads(n, depth)
    times = {}
    cpu = {}
    results = {}
    for workers in (1, 2):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            c0 = _cpu_seconds()
            t0 = time.perf_counter()
            results[workers] = map_tasks(_screen, payloads, workers=workers,
                                         progress=False)
            times[workers] = time.perf_counter() - t0
            cpu[workers] = _cpu_seconds() - c0
    same = all(
        a.nb_skewness == b.nb_skewness or (np.isnan(a.nb_skewness) and np.isnan(b.nb_skewness))
        for ra, rb in zip(results[1], results[2], strict=True)
        for a, b in zip(ra, rb, strict=True)
    )
    where = "deep water" if depth is None else (
        f"depth {depth:g} m, with the deep-water reference of both profiles")
    print(f"   narrow-band screening of {n} sea states (shear-free + one sampled profile each), "
          f"{where}:")
    print(f"     1 worker : {times[1]:.1f} s ({1e3 * times[1] / n:.0f} ms per sea state; "
          f"CPU {1e3 * cpu[1] / n:.0f} ms per sea state)")
    print(f"     2 workers: {times[2]:.1f} s (speed-up {times[1] / times[2]:.2f}x, worker "
          f"start-up included; CPU {cpu[2]:.1f} s in all; aim for 1000: 10 s); identical "
          f"numbers: {same}")


def bench_demo(quick: bool) -> None:
    cfg = config.load_config(ROOT / "sample_data" / "demo_campaign.toml")
    if quick:
        cfg = dataclasses.replace(cfg, realisations=4, max_ensembles=3)
    times, tables = {}, {}
    for workers in (1, 2):
        c = dataclasses.replace(cfg, workers=workers,
                                output=ROOT / "output" / f"bench_demo_{workers}")
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            c0 = _cpu_seconds()
            t0 = time.perf_counter()
            res = pipeline.run_campaign(c, progress=False)
            times[workers] = time.perf_counter() - t0
            cpu = _cpu_seconds() - c0
        tables[workers] = res.per_sea_state
        per = res.per_sea_state
        jobs = int(per["ensemble"].astype(bool).sum())
        print(f"   demo campaign ({len(res.sea_states)} sea states, {len(res.curves)} "
              f"ensembles of {c.realisations} records, {jobs} ensemble rows: long- and "
              f"short-crested, measured depth and deep water), "
              f"{workers} worker(s): {times[workers]:.1f} s (CPU {cpu:.1f} s in all)")
    same = tables[1].equals(tables[2])
    print(f"   speed-up from the second worker {times[1] / times[2]:.2f}x; "
          f"identical tables: {same}")


BENCHMARKS = [bench_screening, bench_demo]
