"""A field campaign run: every paired sea state screened, the telling ones simulated.

Steps (each a plain function; :func:`run_campaign` chains them):

1. :func:`~estuarywaves.campaign.inputs.load_inputs` reads the spectra and ADCP
   files, classifies every ADCP ensemble as ebb / flood / slack and pairs every
   spectrum with the nearest ensemble in time (:mod:`estuarywaves.campaign.inputs`).
2. :func:`~estuarywaves.campaign.inputs.build_sea_states` makes one
   :class:`~estuarywaves.campaign.inputs.SeaStateInput` per pair, whose profile
   is then continued to the surface; unusable pairs are listed with the reason.
3. :func:`screen` runs the narrow-band theory for every sea state and every
   surface continuation (fast), and :func:`select_for_ensembles` picks the sea
   states where the shear changes the narrow-band skewness most, phase by
   phase, for the Monte Carlo ensembles.
   :func:`estuarywaves.campaign.uncertainty.propagate` then moves every input
   of every sea state by one standard deviation per mode and screens again the
   predictions of the effects (the delta method of the input intervals).
4. :func:`simulate_selected` runs the ensembles (every profile of a sea state
   on the same random components), in this process or on dask.
5. :func:`~estuarywaves.campaign.summary.summarise` builds the tables
   (:mod:`estuarywaves.campaign.summary`): per sea state, per tidal phase (the
   risk table, against the shear-free prediction, with confidence intervals),
   and the comparison of the continuations.

Seeds: sea state ``i`` uses ``SeedSequence(seed, spawn_key=(i,))``, so its
numbers do not depend on which other sea states are run, on the number of
workers, or on the order of execution.
"""

from __future__ import annotations

import contextlib
import re
import warnings
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np
import pandas as pd
from numpy.typing import NDArray

from estuarywaves.campaign import (
    predictions,
    shear_effect,
    short_crested,
    uncertainty,
    uncertainty_summary,
)
from estuarywaves.campaign.config import CampaignConfig, ConfigError
from estuarywaves.campaign.inputs import (
    CampaignInputs,
    G,
    SeaStateInput,
    build_sea_states,
    continuations,
    load_inputs,
    vector_continuation,
)
from estuarywaves.campaign.measured_columns import (
    ElevationRecords,
    add_measured_columns,
    block_sensor,
    read_records,
)
from estuarywaves.campaign.sensor_predictions import SensorTask, sensor_task
from estuarywaves.campaign.summary import summarise
from estuarywaves.campaign.warning_summary import SEA_STATE_PREFIX
from estuarywaves.fielddata import extrapolation, frames
from estuarywaves.physics import profiles
from estuarywaves.runtime.scaleout import cluster, map_tasks
from estuarywaves.runtime.threads import single_threaded, solver_threads

__all__ = [
    "CampaignResult",
    "sea_state_seed",
    "screen",
    "select_for_ensembles",
    "simulate_selected",
    "run_campaign",
    "reasons_summary",
]


@dataclass
class CampaignResult:
    """Tables (pandas DataFrames) and the inputs behind them."""

    config: CampaignConfig
    sea_states: list[SeaStateInput]
    skipped: pd.DataFrame
    per_sea_state: pd.DataFrame
    per_phase: pd.DataFrame
    extrapolation: pd.DataFrame
    curves: dict[int, list[shear_effect.ProfileResult]]
    profiles: dict[int, dict[str, extrapolation.Extrapolation]]
    inputs: CampaignInputs
    elevation: ElevationRecords | None = None
    predictions: dict[int, list[shear_effect.ProfileResult]] = field(default_factory=dict)
    #: Ebb − flood of every effect, with and without the input uncertainty.
    differences: pd.DataFrame = field(default_factory=pd.DataFrame)
    #: Shares of each input in the variance of each phase mean.
    budget: pd.DataFrame = field(default_factory=pd.DataFrame)
    #: ``{index: uncertainty.Propagated}`` of every sea state (empty when off).
    propagated: dict = field(default_factory=dict)


def sea_state_label(time: np.datetime64) -> str:
    """A sea state's time as warnings and tables name it: ``YYYY-MM-DDTHH:MMZ`` (UTC)."""
    return pd.Timestamp(time).strftime("%Y-%m-%dT%H:%MZ")


@contextlib.contextmanager
def sea_state_warnings(time: np.datetime64) -> Iterator[None]:
    """Re-issue the block's warnings with ``"sea state <time>: "`` in front, in their category.

    The warnings pass the caller's filters; only their text gains the
    sea state they concern (:data:`estuarywaves.campaign.warning_summary.SEA_STATE_PREFIX`).
    """
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        yield
    label = sea_state_label(time)
    for w in caught:
        warnings.warn_explicit(f"{SEA_STATE_PREFIX}{label}: {w.message}", w.category,
                               w.filename, w.lineno)


def short_crested_jobs(cfg: CampaignConfig, state: SeaStateInput) -> list:
    """``(name, profile, earth, u_along)`` of the short-crested analyses (empty without a
    directional distribution).

    Surface frame: shear-free, then the primary continuation as a vector
    current, on the measured spectrum (``earth`` None).  Earth frame:
    ``no_current`` (the measured spectrum, no current), ``no_shear`` (mapped on
    the uniform vector current of the continuation's surface value) and the
    primary continuation (mapped on its Earth-frame vector current); see
    :mod:`estuarywaves.campaign.predictions`.
    """
    if state.spreading is None:
        return []
    sfx = short_crested.SPREAD_SUFFIX
    if state.frame == "surface" or state.vector is None:
        jobs = [("no_shear" + sfx, profiles.uniform(), None, 0.0)]
        if state.vector is not None:
            jobs.append((cfg.primary + sfx, state.vector.profile, None, 0.0))
        return jobs
    u0 = state.vector.surface_current
    th = state.spreading.theta_mean
    along = float(np.cos(th) * u0[0] + np.sin(th) * u0[1])
    return [(predictions.NO_CURRENT + sfx, profiles.uniform(), None, 0.0),
            ("no_shear" + sfx, profiles.uniform(), frames.uniform_vector(u0), along),
            (cfg.primary + sfx, state.vector.profile, frames.earth_vector(state.vector),
             along)]


def sea_state_seed(seed: int, index: int) -> int:
    """Ensemble seed of sea state ``index``: ``SeedSequence(seed, spawn_key=(index,))``."""
    ss = np.random.SeedSequence(int(seed), spawn_key=(int(index),))
    return int(ss.generate_state(1, dtype=np.uint32)[0])


# ---------------------------------------------------------------- screening


@dataclass(frozen=True, eq=False)
class ScreenTask:
    """One sea state's profiles on its measured spectrum (the surface frame).

    ``omega`` (rad/s) and ``density`` (m²·s) the spectrum, ``profiles`` the
    surface-frame profiles by name, ``depth`` (m or None) and
    ``deep_reference`` the profiles also analysed in deep water.
    """

    omega: NDArray
    density: NDArray
    profiles: dict
    depth: float | None
    deep_reference: tuple[str, ...]


@dataclass(frozen=True, eq=False)
class PlanScreenTask:
    """One sea state's predictions (:func:`sea_state_plan`) to map and screen.

    ``omega``, ``density`` the measured spectrum, ``plan`` its
    :class:`~estuarywaves.campaign.predictions.Plan` list, ``frame`` the
    spectrum's frame; ``exact_tails``, ``exact_components``,
    ``reference_samples`` and ``seed`` those of
    :class:`~estuarywaves.campaign.shear_effect.SimulationSettings`.
    """

    omega: NDArray
    density: NDArray
    plan: list
    frame: str
    exact_tails: bool
    exact_components: int
    reference_samples: int
    seed: int


@dataclass(frozen=True, eq=False)
class EnsembleTask:
    """One prediction's Monte Carlo ensemble.

    ``omega``, ``density`` the spectrum (mapped for a long-crested prediction,
    measured for a short-crested one), ``name`` and ``profile`` the prediction,
    ``settings`` its :class:`~estuarywaves.campaign.shear_effect.SimulationSettings`,
    ``depth`` (m or None) and ``frame`` the spectrum's frame.  A long-crested
    prediction (``spreading`` None) carries its ``plan`` and ``mapped`` spectrum;
    a short-crested one its ``spreading``, the Earth-frame current ``earth``
    (None in the surface frame) and ``u_along``, ``U(0)`` along the mean
    direction (m/s).
    """

    omega: NDArray
    density: NDArray
    name: str
    profile: object
    settings: shear_effect.SimulationSettings
    depth: float | None
    frame: str
    spreading: object = None
    earth: object = None
    u_along: float = 0.0
    plan: object = None
    mapped: object = None


def _screen_task(task: ScreenTask):
    """Narrow-band results of one sea state's profiles on its measured spectrum."""
    settings = shear_effect.SimulationSettings(realisations=0, exact_tails=False)
    return shear_effect.analyse_sea_state(task.omega, task.density, task.profiles, settings,
                                              g=G, depth=task.depth,
                                              deep_reference=task.deep_reference)


def _screen_plan_task(task: PlanScreenTask):
    """One sea state's predictions (:func:`sea_state_plan`), mapped and screened."""
    omega, density, plan, frame = task.omega, task.density, task.plan, task.frame
    settings = shear_effect.SimulationSettings(realisations=0, exact_tails=task.exact_tails,
                                                   exact_components=task.exact_components,
                                                   reference_samples=task.reference_samples,
                                                   seed=task.seed)
    mapped = [predictions.map_plan(omega, density, p, frame, g=G) for p in plan]
    results = [predictions.analyse_plan(p, m, settings, frame, g=G)
               for p, m in zip(plan, mapped, strict=True)]
    return results, mapped


def _simulate_task(task: EnsembleTask):
    omega, density, name, prof = task.omega, task.density, task.name, task.profile
    settings, depth, spread, frame = task.settings, task.depth, task.spreading, task.frame
    if spread is not None:
        earth, u_along = task.earth, task.u_along
        measured = None if earth is None else short_crested.EarthFrameSea(omega, density,
                                                                          spread, earth)
        mapped = predictions.Mapped(omega, density, u_along)
        try:
            if earth is not None:
                om, dens, spread, share = predictions.map_spread(omega, density, spread, earth,
                                                                 g=G, depth=depth)
                mapped = predictions.Mapped(om, dens, u_along, blocked_share=share)
            along = profiles.as_vector(prof).along(spread.theta_mean)
            mapped.doppler_peak, mapped.tp_intrinsic, mapped.tp_absolute = frames.peak(
                mapped.omega, mapped.density, along, u_along, G, depth)
            if name.startswith(predictions.NO_CURRENT):
                mapped.doppler_peak, mapped.tp_absolute = 0.0, mapped.tp_intrinsic
            mapped.notes = frames.frame_notes(mapped.doppler_peak, mapped.blocked_share,
                                                   frame if earth is not None else "surface")
        except ValueError as exc:
            return predictions.frame_fields(predictions.error_result(name, prof, depth, str(exc)),
                                            mapped, frame)
        try:
            res = short_crested.analyse_short_crested(
                mapped.omega, mapped.density, name, prof, spread, settings, g=G, depth=depth,
                earth=measured)
        except ValueError as exc:
            res = predictions.error_result(name, prof, depth, str(exc))
        return predictions.frame_fields(res, mapped, frame)
    return predictions.analyse_plan(task.plan, task.mapped, settings, frame, g=G)


def deep_reference(cfg: CampaignConfig) -> tuple[str, ...]:
    """Profiles also analysed in deep water on finite-depth sea states: the shear-free
    reference and the primary continuation (what the deep-water assumption predicts)."""
    return ("no_shear", cfg.primary)


def sea_state_plan(cfg: CampaignConfig, state: SeaStateInput,
                   extraps: dict[str, extrapolation.Extrapolation]) -> list[predictions.Plan]:
    """The long-crested predictions of a sea state (:func:`predictions.long_crested_plan`)."""
    return predictions.long_crested_plan(state, extraps, cfg.primary, deep_reference(cfg))


def screen(cfg: CampaignConfig, states: Sequence[SeaStateInput],
           extraps: dict[int, dict[str, extrapolation.Extrapolation]], *,
           progress: bool = False, client: Any = None,
           mapped_out: dict[int, list[predictions.Mapped]] | None = None
           ) -> dict[int, list[shear_effect.ProfileResult]]:
    """Narrow-band results for every sea state: ``{index: [ProfileResult, ...]}``.

    Every prediction's spectrum is mapped to the engine's frame here
    (:mod:`estuarywaves.campaign.predictions`); ``mapped_out``, if given, receives
    ``{index: [Mapped, ...]}`` in plan order for the ensembles.
    """
    payloads = [PlanScreenTask(s.omega, s.density, sea_state_plan(cfg, s, extraps[s.index]),
                               s.frame, cfg.exact_tails, cfg.exact_components,
                               cfg.reference_samples, sea_state_seed(cfg.seed, s.index))
                for s in states]
    out = map_tasks(_screen_plan_task, payloads, workers=cfg.workers, scheduler=cfg.scheduler,
                    label="screening", progress=progress, client=client)
    if mapped_out is not None:
        mapped_out.update({s.index: r[1] for s, r in zip(states, out, strict=True)})
    return {s.index: r[0] for s, r in zip(states, out, strict=True)}


def select_for_ensembles(cfg: CampaignConfig, states: Sequence[SeaStateInput],
                         screened: dict[int, list[shear_effect.ProfileResult]]) -> list[int]:
    """Sea states for the Monte Carlo ensembles (at most ``max_ensembles``).

    Within each tidal phase the sea states are ranked by the narrow-band
    ``|λ₃(primary)/λ₃(no shear) − 1|``; phases take turns (ebb, flood, slack,
    unknown) until the budget is spent.  Returns spectrum indices, sorted.
    """
    budget = cfg.max_ensembles if cfg.realisations > 0 else 0
    ranked: dict[str, list[tuple[float, int]]] = {}
    for s in states:
        res = {r.profile: r for r in screened[s.index]}
        change = abs(res[cfg.primary].nb_skewness / res["no_shear"].nb_skewness - 1.0)
        ranked.setdefault(s.phase, []).append((change, s.index))
    for v in ranked.values():
        v.sort(key=lambda x: (-x[0], x[1]))
    order = [p for p in ("ebb", "flood", "slack", "unknown") if p in ranked]
    chosen: list[int] = []
    while len(chosen) < budget and any(ranked[p] for p in order):
        for p in order:
            if ranked[p] and len(chosen) < budget:
                chosen.append(ranked[p].pop(0)[1])
    return sorted(chosen)


def _ensemble_cost(task: EnsembleTask) -> float:
    """Relative cost of an ensemble task: the kernels and the frame mapping dominate it, the
    directional ones most, those of a curved profile (Rayleigh solves) several times the
    closed forms of an uncurved one."""
    curved = not getattr(task.profile, "is_linear", False)
    if task.spreading is not None:
        return 24.0 if curved else 4.0
    return 2.0 if curved else 1.0


def simulate_selected(cfg: CampaignConfig, states: Sequence[SeaStateInput],
                      extraps: dict[int, dict[str, extrapolation.Extrapolation]],
                      selected: Sequence[int], *, progress: bool = False, client: Any = None,
                      mapped: dict[int, list[predictions.Mapped]] | None = None
                      ) -> dict[int, list[shear_effect.ProfileResult]]:
    """Monte Carlo ensembles of the selected sea states: ``{index: [ProfileResult, ...]}``.

    ``mapped`` are the screening's spectra in the engine's frame
    (:func:`screen`); without them they are mapped again.
    """
    by_index = {s.index: s for s in states}
    payloads, counts = [], []
    for i in selected:
        s = by_index[i]
        settings = shear_effect.SimulationSettings(
            n_components=cfg.n_components,
            realisations=cfg.realisations,
            duration_peak_periods=cfg.duration_peak_periods,
            steps_per_peak_period=cfg.steps_per_peak_period,
            seed=sea_state_seed(cfg.seed, i),
            workers=1,
            exact_tails=cfg.exact_tails,
            exact_components=cfg.exact_components,
            reference_samples=cfg.reference_samples,
        )
        # one task per prediction (the shear-free reference first), so that the workers
        # share the ensembles evenly; each prediction's numbers depend only on the seed
        plan = sea_state_plan(cfg, s, extraps[i])
        spectra_i = (mapped or {}).get(i) or [predictions.map_plan(s.omega, s.density, p,
                                                                   s.frame, g=G) for p in plan]
        payloads += [EnsembleTask(m.omega, m.density, p.name, p.profile,
                                  replace(settings,
                                          exact_sensitivity=p.name in ("no_shear", cfg.primary)),
                                  p.depth, s.frame, plan=p, mapped=m)
                     for p, m in zip(plan, spectra_i, strict=True)]
        # the short-crested sea on the vector current (the same seed)
        sc_jobs = short_crested_jobs(cfg, s)
        payloads += [EnsembleTask(s.omega, s.density, name, prof, settings, s.depth, s.frame,
                                  spreading=s.spreading, earth=earth, u_along=u_along)
                     for name, prof, earth, u_along in sc_jobs]
        counts.append(len(plan) + len(sc_jobs))
    # longest tasks first, so that no worker is left with a long one at the end; the
    # results come back in payload order whatever the order of execution
    order = sorted(range(len(payloads)), key=lambda i: -_ensemble_cost(payloads[i]))
    done = map_tasks(_simulate_task, [payloads[i] for i in order], workers=cfg.workers,
                     scheduler=cfg.scheduler, label="ensembles", progress=progress,
                     client=client, batch_size=1)
    out = [None] * len(payloads)
    for i, r in zip(order, done, strict=True):
        out[i] = r
    results, pos = {}, 0
    for i, n in zip(selected, counts, strict=True):
        results[i] = out[pos : pos + n]
        pos += n
    return results


# ---------------------------------------------------------------- the run


def predict_for_sensors(cfg: CampaignConfig, records: ElevationRecords,
                        states: Sequence[SeaStateInput],
                        extraps: dict[int, dict[str, extrapolation.Extrapolation]],
                        mapped: dict, *, progress: bool = False, client: Any = None) -> dict:
    """The skewness the record's sensor writes, for every sea state with a measured block.

    ``{index: {"sensor", "primary", "no_shear", "notes"}}`` (λ₃ of the primary
    continuation and of the shear-free prediction, and why one is missing): the primary
    continuation's and the shear-free prediction's spectra as the screening
    mapped them (``mapped``, plan order), for the sensor of the block
    (:func:`estuarywaves.campaign.sensor_predictions.sensor_skewness`, on
    ``n_components`` components).
    """
    payloads, keys = [], []
    for s in states:
        sensor = block_sensor(records, s.time)
        if sensor is None:
            continue
        plan = sea_state_plan(cfg, s, extraps[s.index])
        for name in (cfg.primary, predictions.NO_SHEAR):
            i = next(j for j, p in enumerate(plan) if p.name == name)
            m = mapped[s.index][i]
            if m.error:
                continue
            u0 = m.u_along if (s.frame == "earth" and plan[i].earth is not None) else 0.0
            payloads.append(SensorTask(m.omega, m.density, plan[i].profile, sensor, u0,
                                       plan[i].depth, cfg.n_components))
            keys.append((s.index, name, sensor))
    out = map_tasks(sensor_task, payloads, workers=cfg.workers, scheduler=cfg.scheduler,
                    label="sensor predictions", progress=progress, client=client)
    sensed: dict = {}
    for (index, name, sensor), (lam, why) in zip(keys, out, strict=True):
        entry = sensed.setdefault(index, {"sensor": sensor, "notes": []})
        entry["primary" if name == cfg.primary else name] = lam
        if why:
            entry["notes"].append(f"{name}: {why}")
    return sensed


def reasons_summary(reasons: Iterable[str]) -> str:
    """Reasons that differ only in their numbers and times, counted once each.

    ``"73 × water depth 1.00 m (config) at 2019-01-18 00:00:00 is shallower
    than ... (e.g.)"``: the count and the first reason of each kind.
    """
    groups: dict[str, list[str]] = {}
    for reason in reasons:
        groups.setdefault(re.sub(r"\d+(?:[.:-]\d+)*", "#", str(reason)), []).append(str(reason))
    return "; ".join(f"{len(v)} × {v[0]}" + (" (e.g.)" if len(v) > 1 else "")
                     for v in groups.values())


def run_campaign(
    cfg: CampaignConfig,
    *,
    progress: bool = False,
    before_ensembles: Callable[[CampaignConfig, list[SeaStateInput], list[int]], None]
    | None = None,
) -> CampaignResult:
    """Load, pair, screen, simulate and summarise (see the module docstring).

    ``progress`` draws a bar with the time left on stderr for the fits, the
    screening and the ensembles (default: silent, as the command line with
    ``--quiet``).

    ``before_ensembles(cfg, states, selected)``, if given, is called after the
    screening and before the Monte Carlo ensembles (e.g. to estimate their
    cost and refuse what cannot fit).  With ``workers > 1`` one pool of
    worker processes serves every step.  The ``workers`` are the cores the
    campaign uses: each process runs its compiled kernel solves and its BLAS
    on one thread (:func:`estuarywaves.runtime.threads.single_threaded`, unless the
    caller set :data:`estuarywaves.runtime.threads.solver_threads`).

    Examples
    --------
    One sea state of the sample data, screened without Monte Carlo ensembles:

    >>> import pathlib
    >>> import tempfile
    >>> import warnings
    >>> import estuarywaves as ew
    >>> folder = pathlib.Path(tempfile.mkdtemp())
    >>> spectra = sample_data / "cdip.036.c1.20200210.180000_first10days.nc"
    >>> adcp = sample_data / "2019-01-17_Long_Beach.txt"
    >>> _ = (folder / "one.toml").write_text(f'''
    ... [spectra]
    ... files = ["{spectra.as_posix()}"]
    ... time_offset = "-390days"
    ... start = "2019-01-18T11:30"
    ... end = "2019-01-18T11:30"
    ... [adcp]
    ... files = ["{adcp.as_posix()}"]
    ... timezone = "UTC-04:00"
    ... geometry = {{ instrument_height = 0.5, first_bin_range = 1.0, bin_size = 1.0 }}
    ... drop_top_bins = 1
    ... [profiles]
    ... methods = ["zero_shear"]
    ... [simulation]
    ... realisations = 0
    ... short_crested = false
    ... exact_tails = false
    ... [uncertainty]
    ... enabled = false
    ... ''')
    >>> with warnings.catch_warnings():
    ...     warnings.simplefilter("ignore")
    ...     result = ew.run_campaign(ew.load_config(folder / "one.toml"))
    >>> result.per_sea_state["profile"].tolist()
    ['no_current', 'no_shear', 'zero_shear', 'no_shear@deep', 'zero_shear@deep']
    >>> row = result.per_sea_state.set_index("profile").loc["zero_shear"]
    >>> row["phase"], round(float(row["hs_m"]), 3), round(float(row["nb_skewness"]), 4)
    ('flood', 2.746, 0.0799)
    """
    if solver_threads.get() is not None:
        return _run_campaign(cfg, progress, before_ensembles)
    with single_threaded():
        return _run_campaign(cfg, progress, before_ensembles)


def _run_campaign(cfg, progress, before_ensembles) -> CampaignResult:
    inputs = load_inputs(cfg)
    records = read_records(cfg, inputs.spectra["time"].values)
    with cluster(cfg.workers, cfg.scheduler) as client:
        states, skipped = build_sea_states(cfg, inputs, progress=progress, client=client)
        if not states:
            raise ConfigError(
                f"none of the {int(sum(int(p['paired'].sum()) for p in inputs.pairs))} paired "
                f"spectra is usable: {reasons_summary(skipped['reason'])}"
            )
        extraps, usable = {}, []
        extra_skips = []
        for s in states:
            with sea_state_warnings(s.time):
                try:
                    extraps[s.index] = continuations(cfg, s)
                    usable.append(s)
                except ValueError as exc:
                    extra_skips.append({"index": s.index, "time": s.time, "reason": str(exc)})
                    continue
                try:
                    if s.spreading is not None:
                        s.vector = vector_continuation(cfg, s)
                except ValueError as exc:
                    s.spreading_note = f"no vector continuation of the current: {exc}"
        if extra_skips:
            skipped = pd.concat([skipped, pd.DataFrame(extra_skips)], ignore_index=True)
        states = usable
        if not states:
            raise ConfigError(
                f"no profile could be continued to the surface: {extra_skips[:3]}"
            )
        mapped: dict = {}
        screened = screen(cfg, states, extraps, progress=progress, client=client,
                          mapped_out=mapped)
        propagated, sources = ({}, {})
        if cfg.input_uncertainty and cfg.exact_tails:
            propagated, sources = uncertainty.propagate(cfg, states, inputs, progress=progress,
                                                        client=client)
        selected = select_for_ensembles(cfg, states, screened)
        if before_ensembles is not None:
            before_ensembles(cfg, states, selected)
        simulated = simulate_selected(cfg, states, extraps, selected, progress=progress,
                                      client=client, mapped=mapped)
        sensed = (None if records is None else
                  predict_for_sensors(cfg, records, states, extraps, mapped, progress=progress,
                                      client=client))
    per, per_phase, comp = summarise(cfg, states, extraps, screened, simulated)
    differences, budget = pd.DataFrame(), pd.DataFrame()
    if propagated and not per_phase.empty:
        per = uncertainty_summary.sea_state_columns(per, cfg.primary, propagated, sources)
        per_phase = uncertainty_summary.phase_columns(per_phase, per, cfg.primary, propagated)
        differences = uncertainty_summary.phase_differences(per, cfg.primary, propagated)
        budget = uncertainty_summary.budget(per, cfg.primary, propagated)
    per, per_phase = add_measured_columns(cfg, records, states, per, per_phase, inputs.notes,
                                          sensed=sensed)
    every = {s.index: simulated.get(s.index, screened[s.index]) for s in states}
    return CampaignResult(cfg, states, skipped, per, per_phase, comp, simulated, extraps, inputs,
                          records, every, differences, budget, propagated)
