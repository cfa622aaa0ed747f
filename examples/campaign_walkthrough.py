"""A field campaign in ten steps
=============================

This walkthrough takes one wave spectrum and two current profiles from the
files in ``sample_data/`` through the whole chain: read, fit, classify the
tide, project the current on the wave direction, continue it to the
surface, and see what the vertical shear does to the second-order wave
statistics.  Each ``# %%`` cell runs on its own in an editor that knows cells
(VS Code, Spyder, Jupytext); as a script it runs in well under a minute::

    python examples/campaign_walkthrough.py [--output DIR] [--realisations R]

**Demonstration only.**  The wave spectra (CDIP 036, Grays Harbor, WA,
February 2020) and the ADCP record (CMAR, Long Beach, St. Mary's Bay, Nova
Scotia, January 2019) come from different sites and different years (see
``sample_data/README.md``).  Putting one of these spectra on one of these
profiles shows how the toolkit is used; it is not a statement about either
site.  A real campaign pairs spectra and profiles measured at the same place
and time (:func:`estuarywaves.fielddata.pairing.pair`).
"""

from __future__ import annotations

import argparse
import pathlib
import time
import warnings

import numpy as np

from estuarywaves import io
from estuarywaves.campaign import shear_effect
from estuarywaves.cli.console import HelpFormatter
from estuarywaves.fielddata import extrapolation, pairing, tidal
from estuarywaves.fielddata.jonswap_fit import fit_jonswap_1d, jonswap_f
from estuarywaves.io import ReadWarning
from estuarywaves.physics import dispersion
from estuarywaves.seas import spectra

# the folder of this script (the gallery runs it from there, without __file__)
HERE = pathlib.Path(__file__).resolve().parent if "__file__" in globals() else pathlib.Path.cwd()
SAMPLE = HERE.parent / "sample_data"
SPECTRA_FILE = SAMPLE / "cdip.036.c1.20200210.180000_first10days.nc"
ADCP_FILE = SAMPLE / "2019-01-17_Long_Beach.txt"
G = 9.81


def parse_args(argv: list[str] | None = None) -> argparse.Namespace:
    """Command-line options (the defaults keep the run under a minute)."""
    ap = argparse.ArgumentParser(description="Campaign walkthrough on the sample data",
                                 formatter_class=HelpFormatter)
    ap.add_argument("--output", type=pathlib.Path, default=None,
                    help="folder for a figure of the profiles (default: no figure)")
    ap.add_argument("--realisations", type=int, default=16,
                    help="Monte Carlo records per profile (default 16)")
    ap.add_argument("--duration", type=float, default=200.0,
                    help="record length in peak periods (default 200)")
    ap.add_argument("--seed", type=int, default=1, help="ensemble seed (default 1)")
    ap.add_argument("--workers", type=int, default=1, help="worker processes (default 1)")
    return ap.parse_args(argv)


def main(argv: list[str] | None = None) -> dict[str, object]:
    """Run every cell in order; returns the main numbers (used by the tests)."""
    args = parse_args(argv)
    t_start = time.perf_counter()
    out: dict[str, object] = {}

    # %% [markdown]
    # ## 1. Read a spectrum file
    # `read_spectra` detects the format and returns `efth(time, freq)` in m²/Hz,
    # `freq` in Hz, with the mean direction `dir` (coming from) when the file
    # has it.  We take the most energetic sea state of the record.

    # %%
    spec = io.read_spectra(SPECTRA_FILE)
    m0 = (spec["efth"] * spec["df"]).sum("freq")
    i_sea = int(np.argmax(m0.values))
    freq = spec["freq"].values
    efth = spec["efth"].values[i_sea]
    when = np.datetime_as_string(spec["time"].values[i_sea], unit="m")
    print(f"[1] {SPECTRA_FILE.name}: {spec.sizes['time']} spectra; using {when} "
          f"(Hs = {4 * np.sqrt(float(m0[i_sea])):.2f} m)")

    # %% [markdown]
    # ## 2. Fit a JONSWAP spectrum
    # The fit gives Hs, the peak frequency, γ and the peak widths, with a flag
    # when the fit is poor.  The simulation below uses the measured shape; the
    # fit is a compact summary and a sanity check.

    # %%
    fit = fit_jonswap_1d(freq, efth)
    fp = fit.params["fp"]
    print(f"[2] JONSWAP fit: Hs = {fit.params['hs']:.2f} m, Tp = {1 / fp:.1f} s, "
          f"γ = {fit.params['gamma']:.2f}, r² = {fit.r2:.3f}, flags {fit.flag_names() or 'none'}")
    out["fit"] = fit.params
    out["fit_r2"] = fit.r2
    _ = jonswap_f  # the fitted model itself: jonswap_f(freq, **fit.params)

    # %% [markdown]
    # ## 3. Read the ADCP record
    # The CMAR text format has no bin geometry and does not say in which zone
    # its clock is, so both are given here (from the data set's documentation:
    # AST = UTC-04:00); the reader returns UTC times.  `z` is the height of each bin relative to the
    # instantaneous surface (≤ 0); bins hit by side-lobe echo near the surface
    # are flagged in `good`.

    # %%
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ReadWarning)  # 3 out-of-water ensembles, reported
        adcp = io.read_adcp(ADCP_FILE, timezone="UTC-04:00", instrument_height=0.5,
                            first_bin_range=1.0, bin_size=1.0)
    print(f"[3] {ADCP_FILE.name}: {adcp.sizes['time']} ensembles × {adcp.sizes['bin']} bins")

    # %% [markdown]
    # ## 4. Tidal phase
    # The depth-mean current's principal axis is the tidal axis; flood is the
    # sense that goes with a rising water level (the transducer depth).

    # %%
    phase = tidal.tidal_phase(adcp)
    print(f"[4] flood axis {phase.attrs['flood_axis_direction_deg']:.0f}° (going to); "
          f"{phase.attrs['n_ebb']} ebb, {phase.attrs['n_flood']} flood, "
          f"{phase.attrs['n_slack']} slack ensembles")

    # %% [markdown]
    # ## 5. Pick an ebb and a flood profile
    # The strongest ebb and the strongest flood ensembles with at least eight
    # good bins.

    # %%
    n_good = adcp["good"].sum("bin").values
    u_major = phase["u_major"].values
    ok = n_good >= 8
    i_ebb = int(np.nanargmin(np.where(ok & (phase["phase"].values == "ebb"), u_major, np.nan)))
    i_flood = int(np.nanargmax(np.where(ok & (phase["phase"].values == "flood"), u_major,
                                        np.nan)))
    print(f"[5] ebb ensemble {i_ebb} (depth-mean {u_major[i_ebb]:+.2f} m/s), "
          f"flood ensemble {i_flood} ({u_major[i_flood]:+.2f} m/s)")

    # %% [markdown]
    # ## 6. Project on the wave direction
    # `U(z)` is the current along the direction the waves travel.  Buoys give
    # the direction waves come *from*; ADCPs the direction currents go *to*;
    # `along_wave_profile` takes care of that.  We use the spectrum's
    # energy-weighted mean direction.

    # %%
    wave_from = float(pairing.mean_wave_direction(spec).values[i_sea])
    z_ebb, u_ebb = pairing.along_wave_profile(adcp, i_ebb, wave_from)
    z_fl, u_fl = pairing.along_wave_profile(adcp, i_flood, wave_from)
    print(f"[6] waves from {wave_from:.0f}°; ebb bins {z_ebb[0]:.1f} to {z_ebb[-1]:.1f} m, "
          f"flood bins {z_fl[0]:.1f} to {z_fl[-1]:.1f} m")

    # %% [markdown]
    # ## 7. Continue each profile to the surface
    # The ADCP does not see the top few metres (here the shallowest good bin is
    # about 6 m deep: side-lobe echo).  The paper continued its profiles over a
    # 1.35 m gap with a 7th-order polynomial; over a 6 m gap a high-order
    # polynomial extrapolates wildly (look at its "surface current" below), so
    # for this record we use a quadratic and, as the conservative bracket, the
    # zero-surface-shear continuation.  Every continued profile is in the
    # surface frame (`U(0) = 0`).  `shear_fraction_above` tells how much of
    # what the peak wave feels comes from the unmeasured layer.

    # %%
    omega_p = 2 * np.pi * fp
    diag_omega = np.array([omega_p])
    cont = {}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # "degree lowered" notices
        for tide, z, u in (("ebb", z_ebb, u_ebb), ("flood", z_fl, u_fl)):
            wild = extrapolation.polynomial(z, u, degree=7, omega=diag_omega, g=G)
            print(f"[7] {tide:5s} 7th-order polynomial: surface current "
                  f"{wild.surface_current:+.1f} m/s from a top bin of {u[-1]:+.2f} m/s "
                  "-- not usable over this gap")
            for method, kw in (("polynomial", {"degree": 2}), ("zero_shear", {})):
                ex = extrapolation.extrapolate(z, u, method, omega=diag_omega, g=G, **kw)
                cont[f"{tide}_{method}"] = ex
                print(f"[7] {tide:5s} {method:10s}: surface current {ex.surface_current:+.2f} "
                      f"m/s, U'(0) = {float(ex.profile.dU(np.array(0.0))):+.4f} 1/s, "
                      f"δ(k_p) = {ex.delta_k[0]:+.4f}, "
                      f"{100 * ex.shear_fraction_above[0]:.0f}% of it above the top bin")
    out["continuations"] = cont

    # %% [markdown]
    # ## 8. Dispersion: how much does the shear change the peak wavelength?
    # `wavenumber` solves the Rayleigh equation for k(ω) on the profile; the
    # weak-shear estimate is `k ≈ k₀(1 + 2δ)`.  The estimate is first order in
    # the shear and blind to curvature; where the two disagree (here for the
    # zero-shear continuations, whose shear changes sharply just above the top
    # bin), the Rayleigh-equation value is the one the engine uses.

    # %%
    k0 = omega_p**2 / G
    for name, ex in cont.items():
        kp = float(dispersion.wavenumber(diag_omega, ex.profile, G)[0])
        print(f"[8] {name:17s} k_p/k₀ − 1 = {kp / k0 - 1:+.4f} "
              f"(weak shear {2 * ex.delta_k[0]:+.4f})")

    # %% [markdown]
    # ## 9. Narrow-band shear effects and a small Monte Carlo ensemble
    # `analyse_sea_state` adds the shear-free reference and, for each profile,
    # computes the narrow-band skewness and rogue probability (instant) and a
    # Monte Carlo ensemble of second-order records on the same random
    # components.  A few records give the skewness to a few per cent; rogue
    # probabilities of 1e-4 need thousands (see
    # `examples/columbia_river_reconstruction.py`).

    # %%
    omega, density = spectra.density_omega_from_f(freq, efth)
    settings = shear_effect.SimulationSettings(
        n_components=64, realisations=args.realisations,
        duration_peak_periods=args.duration, seed=args.seed, workers=args.workers,
    )
    chosen = {k: cont[k].profile for k in ("ebb_polynomial", "flood_polynomial")}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        results = shear_effect.analyse_sea_state(omega, density, chosen, settings, g=G)
    print("[9] profile            k_p shift  N.B. skew   MC skew ± SE     N.B. P(>1.25Hs)")
    for r in results:
        print(f"    {r.profile:17s} {r.kp_shift:+9.4f} {r.nb_skewness:10.4f} "
              f"{r.mc_skewness:9.4f} ± {r.mc_skewness_se:.4f} {r.nb_rogue:12.3g}")
    out["results"] = results

    # %% [markdown]
    # ## 10. Read the result
    # In the surface frame the sign of the shear, not of the current, decides:
    # following shear (`U' < 0`) lowers skewness and crest heights, opposing
    # shear (`U' > 0`) raises them.  Here the tidal currents are weak (tens of
    # cm/s against waves of ~10 m/s phase speed), so the changes are small.

    # %%
    if args.output is not None:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        from estuarywaves.plotting.common import save_figure

        fig, ax = plt.subplots(figsize=(5, 5))
        zz = np.linspace(min(z_ebb[0], z_fl[0]), 0, 200)
        for (name, ex), style in zip(cont.items(), ("r-", "r:", "b-", "b:"), strict=True):
            ax.plot(ex.profile.U(zz), zz, style, label=name.replace("_", " "))
        ax.set_xlabel("U(z) − U(0), m/s (along the waves)")
        ax.set_ylabel("z, m")
        ax.set_title("sample data (demonstration pairing)", fontsize=9)
        ax.legend(fontsize=7)
        fig.tight_layout()
        save_figure(fig, args.output / "walkthrough_profiles.png")
        plt.close(fig)
        print(f"[10] figure written to {args.output / 'walkthrough_profiles.png'}")
    print(f"done in {time.perf_counter() - t_start:.0f} s")
    return out


if __name__ == "__main__":
    main()
