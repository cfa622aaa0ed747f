r"""A moored buoy at an inlet on a strong opposing current: blocking and the Doppler step.
======================================================================================

A moored buoy reports the spectrum in the Earth frame, at absolute frequencies
``ω_a = ω + k U(0)``.  On an opposing surface current the intrinsic waves of a
given ``ω_a`` are shorter and steeper than ``ω_a²/g`` suggests, and no wave at
all exists above the blocking frequency (deep water, uniform current:
``ω_a,max = g/(4|U(0)|)``).  This example takes a buoy's JONSWAP spectrum
(``T_p = 8 s``, ``Hs = 1.5 m``, band 0.04-0.45 Hz, deep water) on surface
currents of −1 and −2 m/s (an ebb at a river mouth) and +1 m/s, either uniform
or an ebb jet sheared over the top metres (``U(z) = U(0) e^{z/h}``, ``h = 3 m``),
and compares three predictions per current
(:mod:`estuarywaves.campaign.predictions`):

* ``no_current``: the buoy's spectrum taken as intrinsic, no current — the
  Doppler step skipped;
* ``no_shear``: mapped on the uniform current ``U(0)`` (the Doppler step);
* ``jet``: mapped on the sheared jet (Doppler step and shear).

It prints, per current, the blocked share of the buoy's variance, the Doppler
shift at the peak ``k_p U(0)/ω_p``, the peak wavenumber against the engine's
``ω_a²/g``, the narrow-band and Monte Carlo skewness and ``P(crest > 1.25 Hs)``,
and the error of skipping the Doppler step; a figure shows the skewness and the
blocked share of each prediction.  Its numbers are in
docs/columbia_river.md ("A strong opposing current").

Usage::

    python examples/strong_opposing_current.py [--quick] [--output DIR]
"""

from __future__ import annotations

import argparse
import json
import pathlib
import sys
import time
import warnings

import numpy as np
import pandas as pd

import estuarywaves
from estuarywaves.campaign import predictions, shear_effect
from estuarywaves.cli.console import HelpFormatter
from estuarywaves.fielddata import frames
from estuarywaves.io.tables import write_csv
from estuarywaves.physics import profiles
from estuarywaves.seas import spectra

# the folder of this script (the gallery runs it from there, without __file__)
HERE = pathlib.Path(__file__).resolve().parent if "__file__" in globals() else pathlib.Path.cwd()
sys.path.insert(0, str(HERE))
from model_currents import markdown_table  # noqa: E402

G = 9.81
TP = 8.0
HS = 1.5
GAMMA = 3.3
BAND_HZ = (0.04, 0.45)
#: Surface currents along the waves, m/s (negative: opposing).
CURRENTS = (-2.0, -1.0, 1.0)
#: e-folding depth of the sheared jet, m.
JET_DEPTH = 3.0

COLUMNS = ["surface_current_m_s", "prediction", "blocked_share", "doppler_peak",
           "kp_over_engine", "tp_intrinsic_s", "nb_skewness", "nb_rogue", "mc_skewness",
           "mc_skewness_se", "mc_rogue", "mc_crests", "skip_error_nb", "skip_error_mc",
           "valid", "validity_note"]
UNITS = {"surface_current_m_s": "m/s", "blocked_share": "-", "doppler_peak": "-",
         "kp_over_engine": "-", "tp_intrinsic_s": "s", "nb_skewness": "-", "nb_rogue": "-",
         "mc_skewness": "-", "mc_skewness_se": "-", "mc_rogue": "-", "mc_crests": "-",
         "skip_error_nb": "-", "skip_error_mc": "-"}


def buoy_spectrum() -> tuple[np.ndarray, np.ndarray]:
    """The buoy's JONSWAP ``S_a(ω_a)`` (m²·s on rad/s) in the band, 0.005 Hz bins."""
    f = np.arange(BAND_HZ[0], BAND_HZ[1] + 1e-9, 0.005)
    om = 2 * np.pi * f
    return om, spectra.jonswap(om, HS, 2 * np.pi / TP, GAMMA)


def jet(u0: float) -> profiles.Profile:
    """The sheared jet in the surface frame, ``U(0)(e^{z/h} − 1)`` (its Earth frame adds U(0))."""
    return profiles.exponential(1.0 / JET_DEPTH, u0)


def peak_wavenumber(omega_abs: float, earth: profiles.Profile, depth: float | None) -> float:
    """Wavenumber of the absolute frequency ``omega_abs`` on the Earth-frame current, 1/m."""
    fs = frames.intrinsic_spectrum(np.array([omega_abs]), np.array([1.0]), earth, g=G,
                                   depth=depth)
    return float(fs.k[0])


def analyse(u0: float, settings: shear_effect.SimulationSettings,
            depth: float | None) -> list[list[object]]:
    """The three predictions on the surface current ``u0`` (module docstring)."""
    om, dens = buoy_spectrum()
    plan = predictions.plan_for({"jet": jet(u0)}, {"jet": u0}, "jet", "earth", depth)
    plan = [p for p in plan if p.name in ("no_current", "no_shear", "jet")]
    rows, res = [], {}
    wp_a = float(om[np.argmax(dens)])
    for p in plan:
        mapped = predictions.map_plan(om, dens, p, "earth", g=G)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)
            r = predictions.analyse_plan(p, mapped, settings, "earth", g=G)
        res[p.name] = r
        kp = peak_wavenumber(wp_a, p.earth or profiles.uniform(), depth)
        rows.append([u0, p.name, r.blocked_share, r.doppler_peak,
                     kp / peak_wavenumber(wp_a, profiles.uniform(), depth),
                     r.tp_intrinsic, r.nb_skewness, r.nb_rogue, r.mc_skewness,
                     r.mc_skewness_se, r.mc_rogue, r.mc_crests, np.nan, np.nan, r.valid,
                     r.validity_note])
    skip = res["no_current"]
    for row in rows:
        r = res[row[1]]
        row[12] = skip.nb_skewness / r.nb_skewness - 1.0
        row[13] = skip.mc_skewness / r.mc_skewness - 1.0
    return rows


def parse_args(argv: list[str] | None) -> argparse.Namespace:
    ap = argparse.ArgumentParser(description=(__doc__ or "").partition("\n")[0],
                                 formatter_class=HelpFormatter)
    ap.add_argument("--quick", action="store_true",
                    help="a short run: 64 components, 12 realisations of 200 T_p "
                    "(default: 128 components, 200 realisations of 897 T_p)")
    ap.add_argument("--output", type=pathlib.Path,
                    default=pathlib.Path("output/strong_opposing_current"),
                    help="output folder (default: %(default)s)")
    ap.add_argument("--seed", type=int, default=18, help="ensemble seed (default: %(default)s)")
    ap.add_argument("--workers", type=int, default=1,
                    help="processes per ensemble (default: %(default)s)")
    ap.add_argument("--depth", type=float, default=None,
                    help="water depth in m (default: deep water)")
    return ap.parse_args(argv)


def plot(df: pd.DataFrame, path: pathlib.Path) -> None:
    """The skewness of each prediction against the surface current, and the blocked share."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from estuarywaves.plotting.common import save_figure

    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4), constrained_layout=True)
    for i, (name, rows) in enumerate(df.groupby("prediction", sort=False)):
        u0 = rows["surface_current_m_s"].to_numpy() + 0.04 * (i - 1)
        left.errorbar(u0, rows["mc_skewness"], yerr=2 * rows["mc_skewness_se"], fmt="o",
                      color=f"C{i}", label=f"{name}, Monte Carlo (±2 SE)")
        left.plot(u0, rows["nb_skewness"], "x", color=f"C{i}", label=f"{name}, narrow band")
        right.bar(u0, 100 * rows["blocked_share"], width=0.04, color=f"C{i}", label=name)
    left.set(xlabel="surface current U(0) along the waves (m/s)", ylabel="skewness",
             title="skewness of the buoy's sea")
    right.set(xlabel="surface current U(0) along the waves (m/s)",
              ylabel="blocked share of the variance (%)", title="blocked components")
    left.legend(fontsize=7)
    right.legend(fontsize=8)
    save_figure(fig, path)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    """Run the example; returns the exit code."""
    args = parse_args(argv)
    t0 = time.perf_counter()
    settings = shear_effect.SimulationSettings(
        n_components=64 if args.quick else 128, realisations=12 if args.quick else 200,
        duration_peak_periods=200.0 if args.quick else 897.0, seed=args.seed,
        workers=args.workers)
    print(f"buoy spectrum: JONSWAP T_p = {TP:g} s, Hs = {HS:g} m, γ = {GAMMA:g}, "
          f"{BAND_HZ[0]}-{BAND_HZ[1]} Hz, Earth frame; "
          f"{'deep water' if args.depth is None else f'depth {args.depth:g} m'}; "
          f"{settings.realisations} realisations × {settings.n_components} components × "
          f"{settings.duration_peak_periods:g} T_p")
    rows = []
    for u0 in CURRENTS:
        wa_max = frames.blocking_frequency(u0, profiles.uniform(), G, args.depth)[0]
        print(f"\nU(0) = {u0:+g} m/s; blocking frequency of the uniform current "
              f"{wa_max / (2 * np.pi):.3f} Hz" if np.isfinite(wa_max) else
              f"\nU(0) = {u0:+g} m/s; no blocking (following current)")
        part = analyse(u0, settings, args.depth)
        for r in part:
            print(f"  {r[1]:10s} blocked {100 * r[2]:5.1f}%  k_p U(0)/ω_p {r[3]:+.3f}  "
                  f"k_p/(ω_a²/g) {r[4]:.3f}  skewness N.B. {r[6]:.4f}  MC {r[8]:.4f} ± "
                  f"{r[9]:.4f}  P(>1.25 Hs) N.B. {r[7]:.2e}  skipping the Doppler step: "
                  f"{100 * r[12]:+.0f}% (N.B.), {100 * r[13]:+.0f}% (MC)"
                  f"{'  [invalid: ' + r[15] + ']' if not r[14] else ''}")
        rows += part
    out = args.output
    out.mkdir(parents=True, exist_ok=True)
    df = pd.DataFrame(rows, columns=COLUMNS)
    write_csv(out / "strong_current.csv", df, units=UNITS, float_format="%.6g")
    plot(df, out / "fig_strong_current.png")
    md = ["# A moored buoy on a strong opposing current", "",
          "`skip_error_*`: the skewness of `no_current` (the buoy's spectrum taken as "
          "intrinsic) against each prediction; `kp_over_engine`: the wavenumber of the "
          "buoy's peak frequency against the engine's without current (`ω_a²/g` in deep "
          "water).", "",
          markdown_table(COLUMNS[:-1], [r[:-1] for r in rows]), ""]
    (out / "summary.md").write_text("\n".join(md), encoding="utf-8")
    (out / "provenance.json").write_text(json.dumps(dict(
        package="estuarywaves", version=estuarywaves.__version__, seed=args.seed,
        tp_s=TP, hs_m=HS, gamma=GAMMA, band_hz=BAND_HZ, currents_m_s=CURRENTS,
        jet_depth_m=JET_DEPTH, depth_m=args.depth, quick=args.quick,
        realisations=settings.realisations, components=settings.n_components,
        duration_peak_periods=settings.duration_peak_periods,
        elapsed_s=time.perf_counter() - t0), indent=2), encoding="utf-8")
    print(f"\nwrote {out}/ in {time.perf_counter() - t0:.0f} s")
    return 0


if __name__ == "__main__":
    main()
