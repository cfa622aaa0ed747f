"""The paper's model-current study (Zheng, Li & Ellingsen 2023, §4-5).
===================================================================

JONSWAP spectrum (γ = 3.3, ω_p = 1, Hs = 0.28 so that ε = k_p Hs/2 = 0.14
without current, truncated at 0.01-2.6 ω_p), g = 1, surface frame; exponential
profiles U = β(e^{αz} − 1) with α = 2.5, β = −0.3 … 0.3, and linear profiles
U = S z with S = −0.4 … 0.4.  Each case: 2000 realisations of 128 components
over 0 <= t <= 5638 (time step 0.1) by default.

Writes into the output folder (default ``output/model_currents``): PNG figures
of the paper's results section, a CSV table of every figure's numbers, a
Markdown summary and a JSON provenance file; prints a comparison with the
paper's statements.

Usage::

    python examples/model_currents.py [--quick] [--output DIR] [--realisations R]
        [--steepness EPS] ...

Each case also carries two independent values of the Monte Carlo skewness,
computed from the kernels and the component variances alone
(:func:`estuarywaves.theory.narrow_band.leading_order_skewness`, exact to leading order
in the steepness, and :func:`estuarywaves.theory.narrow_band.second_order_skewness`, exact
to all orders for the simulated second-order sea), and the paired estimate
"skewness of ζ₁ + ζ₂ minus skewness of ζ₁ on the same records" with its
standard error.
"""

from __future__ import annotations

import argparse
import json
import pathlib
import platform
import sys
import time
import warnings
from dataclasses import dataclass

import numpy as np
from scipy import optimize
from scipy.integrate import trapezoid

import estuarywaves
from estuarywaves.cli.console import HelpFormatter
from estuarywaves.physics import profiles, second_order
from estuarywaves.plotting.common import atomic_write_bytes, figure_png_bytes
from estuarywaves.seas import ensemble, random_sea, spectra
from estuarywaves.theory import exact_tails, narrow_band

G = 1.0
OMEGA_P = 1.0
EPSILON = 0.14
HS = 2.0 * EPSILON * G / OMEGA_P**2  # ε = k_p Hs / 2 without current: 0.28
ALPHA = 2.5
PAPER = {
    "nu": 0.5284,
    "nu_l": 0.2689,
    "skewness_increase": 0.86,
    "largest_opposing": 0.18,
    "largest_following": -0.08,
}


@dataclass
class Case:
    name: str
    family: str  # "exponential" or "linear"
    value: float  # beta or S
    profile: profiles.Profile


def cases(quick: bool) -> list[Case]:
    betas = [-0.3, 0.0, 0.3] if quick else [-0.3, -0.2, -0.1, 0.0, 0.1, 0.2, 0.3]
    shears = [-0.4, 0.0, 0.4] if quick else [-0.4, -0.3, -0.2, -0.1, 0.0, 0.1, 0.2, 0.3, 0.4]
    out = [Case("no current", "none", 0.0, profiles.uniform())]
    out += [
        Case(f"exp beta={b:+.1f}", "exponential", b, profiles.exponential(ALPHA, b))
        for b in betas
        if b != 0
    ]
    out += [Case(f"linear S={s:+.1f}", "linear", s, profiles.linear(s)) for s in shears if s != 0]
    return out


# ---------------------------------------------------------------------------------------------
# atomic output


def write_text(path: pathlib.Path, text: str) -> None:
    atomic_write_bytes(path, text.encode("utf-8"))


def _header(name: str, values: np.ndarray) -> str:
    """``name [-]`` for a numeric column (every number of the study is nondimensional,
    g = 1, ω_p = 1); text columns and names that already end in ``[unit]`` as they are."""
    v = np.atleast_1d(values)
    if name.endswith("]") or all(isinstance(x, str) for x in v):
        return name
    return f"{name} [-]"


def write_csv(path: pathlib.Path, columns: dict[str, np.ndarray]) -> None:
    """Columns of unequal length as a CSV table (quoted where needed by :mod:`csv`).

    The header carries the units in the convention of :mod:`estuarywaves.io.tables`.
    """
    import csv
    import io

    names = list(columns)
    n = max(len(np.atleast_1d(v)) for v in columns.values())
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow([_header(k, columns[k]) for k in names])
    for i in range(n):
        cells = []
        for k in names:
            v = np.atleast_1d(columns[k])
            x = v[i] if i < len(v) else ""
            cells.append(f"{x:.8g}" if isinstance(x, float | np.floating) else str(x))
        writer.writerow(cells)
    write_text(path, buf.getvalue())


def save_figure(fig, path: pathlib.Path) -> None:
    atomic_write_bytes(path, figure_png_bytes(fig, dpi=130))


def markdown_table(header: list[str], rows: list[list]) -> str:
    def fmt(x):
        return f"{x:.4g}" if isinstance(x, float | np.floating) else str(x)

    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(fmt(x) for x in r) + " |" for r in rows]
    return "\n".join(lines)


# ---------------------------------------------------------------------------------------------
# computation


#: Crest levels (in Hs) of the exact second-order tails.
EXACT_LEVELS = np.round(np.arange(0.5, 1.6001, 0.05), 2)


def run_case(case: Case, omega, density, args) -> dict:
    t0 = time.perf_counter()
    wi, energy, _ = random_sea.equal_energy_components(omega, density, args.components)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        ap, am, info = second_order.kernels(wi, case.profile, G, return_info=True)
    crit = second_order.critical_energy_fraction(info, np.sqrt(2 * energy))
    sea = random_sea.sea_state(omega, density, case.profile, args.components, G, kernels=(ap, am))
    t_kernels = time.perf_counter() - t0
    res = ensemble.run_ensemble(
        sea, args.realisations, args.duration, args.dt, seed=args.seed, workers=args.workers
    )
    p = sea.params
    a_mm = second_order.narrowband_coefficient(p.omega_m, case.profile, G)
    lo = narrow_band.leading_order_skewness(sea.energy, sea.a_plus, sea.a_minus)
    exact = narrow_band.second_order_skewness(sea.energy, sea.a_plus, sea.a_minus)
    tails = exact_tails.second_order_tails(sea, EXACT_LEVELS, hs=sea.hs)
    k_p = float(np.interp(OMEGA_P, sea.omega, sea.k))
    return dict(
        case=case,
        sea=sea,
        result=res,
        a_mm=a_mm,
        k_p=k_p,
        eps=spectra.bulk_steepness(p.hs, OMEGA_P, k_p=k_p),
        nb_skewness=narrow_band.narrowband_skewness(p.sigma, a_mm),
        lo_skewness=lo,
        exact_skewness=exact,
        tails=tails,
        critical=crit,
        warnings=[str(w.message) for w in caught],
        seconds=time.perf_counter() - t0,
        kernel_seconds=t_kernels,
    )


def cutoff_for_nu(target: float, key: str) -> float:
    def f(hi):
        w = spectra.omega_grid(OMEGA_P, 20001, (0.01, hi))
        return (
            getattr(spectra.spectral_parameters(w, spectra.jonswap(w, 1.0, OMEGA_P)), key) - target
        )

    return float(optimize.brentq(f, 2.0, 3.0, xtol=1e-5))


# ---------------------------------------------------------------------------------------------
# figures and tables


def figures_and_tables(runs: list[dict], out: pathlib.Path, params) -> dict:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    by_name = {r["case"].name: r for r in runs}
    base = by_name["no current"]
    exp_runs = sorted(
        [r for r in runs if r["case"].family in ("exponential", "none")],
        key=lambda r: r["case"].value,
    )
    lin_runs = sorted(
        [r for r in runs if r["case"].family in ("linear", "none")], key=lambda r: r["case"].value
    )
    strong = [
        r for r in exp_runs if abs(r["case"].value) == max(abs(x["case"].value) for x in exp_runs)
    ]
    sel = [base] + strong
    nu = params.nu
    numbers = {}

    # -- elevation PDF
    h = base["result"].linear.elevation
    x = h.centres
    cols = {
        "zeta_over_sigma": x,
        "linear_no_current": h.density(),
        "gaussian": narrow_band.gaussian_pdf(x),
    }
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    ax[0].semilogy(x, h.density(), "kd", ms=3, label="linear, no current")
    ax[0].semilogy(x, narrow_band.gaussian_pdf(x), "k-", lw=1, label="Gaussian")
    for r in sel:
        d = r["result"].nonlinear.elevation.density()
        cols[f"2nd_order {r['case'].name}"] = d
        ax[0].semilogy(x, d, ".", ms=4, label=f"2nd order, {r['case'].name}")
    for r in strong:
        lam = r["nb_skewness"]
        gc = narrow_band.gram_charlier_pdf(x, lam)
        cols[f"gram_charlier {r['case'].name}"] = gc
        ax[1].semilogy(
            x, r["result"].nonlinear.elevation.density(), ".", ms=4, label=f"sim. {r['case'].name}"
        )
        ax[1].semilogy(
            x, np.where(gc > 0, gc, np.nan), "-", lw=1, label=f"N.B. Gram-Charlier λ₃={lam:.3f}"
        )
    for a in ax:
        a.set_xlabel("ζ/σ")
        a.set_ylabel("PDF")
        a.set_ylim(1e-6, 1)
        a.set_xlim(-5, 6)
        a.legend(fontsize=7)
    ax[0].set_title("(a) elevation")
    ax[1].set_title("(b) narrow-band theory")
    fig.tight_layout()
    save_figure(fig, out / "fig_elevation_pdf.png")
    plt.close(fig)
    write_csv(out / "fig_elevation_pdf.csv", cols)

    # -- maxima PDF
    h = base["result"].linear.maxima
    x = h.centres
    clh = narrow_band.cartwright_longuet_higgins_pdf(x, nu)
    cols = {"maxima_over_sigma": x, "linear_no_current": h.density(), "clh_theory": clh}
    fig, ax = plt.subplots(figsize=(6, 4.2))
    ax.plot(x, h.density(), "kd", ms=3, label="linear, no current")
    ax.plot(x, clh, "k-", lw=1, label=f"Cartwright & Longuet-Higgins, ν={nu:.4f}")
    for r in sel:
        d = r["result"].nonlinear.maxima.density()
        cols[f"2nd_order {r['case'].name}"] = d
        ax.plot(x, d, ".-", ms=3, lw=0.6, label=f"2nd order, {r['case'].name}")
    ax.set_xlabel("ξ = ζ_m/σ")
    ax.set_ylabel("PDF")
    ax.legend(fontsize=7)
    fig.tight_layout()
    save_figure(fig, out / "fig_maxima_pdf.png")
    plt.close(fig)
    write_csv(out / "fig_maxima_pdf.csv", cols)
    numbers["clh_max_abs_diff"] = float(np.max(np.abs(h.density() - clh)))

    # -- crests: PDF, exceedance, narrow band, rogue probability
    hc = base["result"].linear.crests
    xe = hc.edges
    fig, ax = plt.subplots(2, 2, figsize=(11, 8))
    xc = hc.centres
    ax[0, 0].plot(xc, hc.density(), "kd", ms=2, label="linear, no current")
    ax[0, 0].plot(xc, narrow_band.rayleigh_crest_pdf(xc), "k-", lw=1, label="Rayleigh")
    ax[0, 0].set_xlim(0, 1.0)
    ax[0, 0].set_xlabel("ζ_c/Hs")
    ax[0, 0].set_ylabel("PDF")
    ax[0, 0].legend(fontsize=7)
    ax[0, 0].set_title("(a) crest PDF, linear")
    cols = {
        "crest_over_hs": xe,
        "rayleigh": narrow_band.rayleigh_crest_exceedance(xe),
        "linear_no_current": hc.exceedance(),
        "tayfun_no_current": narrow_band.crest_exceedance(xe, base["a_mm"] * params.sigma),
    }
    ax[0, 1].semilogy(xe, cols["rayleigh"], "k-", lw=1, label="Rayleigh")
    ax[0, 1].semilogy(xe, cols["tayfun_no_current"], "k--", lw=1, label="Tayfun (no current)")
    for r in exp_runs:
        ex = r["result"].nonlinear.crests.exceedance()
        cols[f"2nd_order {r['case'].name}"] = ex
        cols[f"exact {r['case'].name}"] = np.interp(xe, r["tails"].levels, r["tails"].crest,
                                                    left=np.nan, right=np.nan)
        line, = ax[0, 1].semilogy(r["tails"].levels, r["tails"].crest, lw=1,
                                  label=f"{r['case'].name}, exact")
        ax[0, 1].semilogy(xe[::8], np.where(ex > 0, ex, np.nan)[::8], ".", ms=3,
                          color=line.get_color())
    for r in strong:
        nb = narrow_band.crest_exceedance(xe, r["a_mm"] * params.sigma)
        cols[f"narrow_band {r['case'].name}"] = nb
        ex = r["result"].nonlinear.crests.exceedance()
        ax[1, 0].semilogy(xe, np.where(ex > 0, ex, np.nan), lw=1, label=f"sim. {r['case'].name}")
        ax[1, 0].semilogy(xe, nb, "--", lw=1, label=f"N.B. {r['case'].name}")
    for a in (ax[0, 1], ax[1, 0]):
        a.axvline(1.25, color="gray", ls=":")
        a.set_xlim(0, 1.6)
        a.set_ylim(1e-7, 1)
        a.set_xlabel("ζ_c/Hs")
        a.set_ylabel("P(crest > ζ_c)")
        a.legend(fontsize=6)
    ax[0, 1].set_title("(b) crest exceedance: exact (lines), Monte Carlo (dots)")
    ax[1, 0].set_title("(c) narrow band vs simulation")
    write_csv(out / "fig_crest_exceedance.csv", cols)
    betas = np.array([r["case"].value for r in exp_runs])
    rog = np.array([r["result"].nonlinear.rogue for r in exp_runs])
    ax[1, 1].errorbar(
        betas,
        rog[:, 0],
        # a Wilson limit can lie a rounding error beyond p when no crest exceeds
        yerr=[np.maximum(rog[:, 0] - rog[:, 1], 0), np.maximum(rog[:, 2] - rog[:, 0], 0)],
        fmt="o",
        capsize=3,
    )
    exact_rogue = np.array([r["tails"].at(1.25) for r in exp_runs])
    ax[1, 1].semilogy(betas, exact_rogue, "k-", lw=1, label="exact")
    ax[1, 1].legend(fontsize=7)
    ax[1, 1].set_xlabel("β")
    ax[1, 1].set_ylabel("P(crest > 1.25 Hs)")
    ax[1, 1].set_title("(d) rogue-wave probability: exact, Monte Carlo (95 % Wilson CI)")
    fig.tight_layout()
    save_figure(fig, out / "fig_crests.png")
    plt.close(fig)
    write_csv(
        out / "fig_rogue_probability.csv",
        {
            "beta": betas,
            "p": rog[:, 0],
            "ci_low": rog[:, 1],
            "ci_high": rog[:, 2],
            "exact": exact_rogue,
            "n_rogue": np.array([r["result"].nonlinear.n_rogue for r in exp_runs]),
            "n_crests": np.array([r["result"].nonlinear.n_crests for r in exp_runs]),
        },
    )

    # -- largest crest among N
    lg = base["result"].linear.largest
    n = lg["n"]
    cols = {
        "N": n,
        "formula": narrow_band.expected_largest_crest(n, nu),
        "linear_no_current": lg["mean"],
        "linear_no_current_se": lg["se"],
    }
    fig, ax = plt.subplots(figsize=(6, 4.2))
    ax.semilogx(n, cols["formula"], "k-", label="Cartwright & Longuet-Higgins (linear)")
    ax.errorbar(n, lg["mean"], lg["se"], fmt="kd", ms=3, label="linear, no current")
    for r in sel:
        lr = r["result"].nonlinear.largest
        m = min(len(lr["mean"]), len(n))
        cols[f"2nd_order {r['case'].name}"] = lr["mean"][:m]
        cols[f"2nd_order {r['case'].name} se"] = lr["se"][:m]
        ax.errorbar(
            n[:m],
            lr["mean"][:m],
            lr["se"][:m],
            fmt="o-",
            ms=3,
            lw=0.8,
            label=f"2nd order, {r['case'].name}",
        )
    lc = base["result"].linear.largest_crests
    if lc is not None:
        nc = lc["n"]
        cols["N_zero_crossing"] = nc
        cols["formula_zero_crossing"] = largest_among_n_crests_formula(nc)
        cols["linear_no_current_zero_crossing"] = lc["mean"]
        cols["linear_no_current_zero_crossing_se"] = lc["se"]
        ax.semilogx(nc, cols["formula_zero_crossing"], "k:", label="formula, N zero-crossing waves")
        ax.errorbar(nc, lc["mean"], lc["se"], fmt="ks", mfc="none", ms=3,
                    label="linear, no current, N zero-crossing crests")
        for r in sel:
            lr = r["result"].nonlinear.largest_crests
            m = min(len(lr["mean"]), len(nc))
            cols[f"2nd_order {r['case'].name} zero_crossing"] = lr["mean"][:m]
            cols[f"2nd_order {r['case'].name} zero_crossing se"] = lr["se"][:m]
    ax.set_xlabel("N waves (maxima; zero-crossing waves for the open symbols)")
    ax.set_ylabel("mean largest crest / σ")
    ax.legend(fontsize=7)
    fig.tight_layout()
    save_figure(fig, out / "fig_largest_crest.png")
    plt.close(fig)
    write_csv(out / "fig_largest_crest.csv", cols)

    # -- skewness vs S and beta
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    sk_cols = {}
    for a, runs_f, label in ((ax[0], lin_runs, "S"), (ax[1], exp_runs, "β")):
        v = np.array([r["case"].value for r in runs_f])
        sk = np.array([r["result"].nonlinear.moments["skewness"] for r in runs_f])
        se = np.array([r["result"].nonlinear.moments["skewness_se"] for r in runs_f])
        nb = np.array([r["nb_skewness"] for r in runs_f])
        ex = np.array([r["exact_skewness"] for r in runs_f])
        a.errorbar(v, sk, 2 * se, fmt="o", capsize=3, label="simulation (±2 SE)")
        a.plot(v, ex, "kx", ms=7, label="exact, from the kernels")
        a.plot(v, nb, "k-", label="narrow band 6σA⁺(ω_m,ω_m)")
        a.axhline(
            base["result"].nonlinear.moments["skewness"], color="gray", ls="--", label="no shear"
        )
        a.set_xlabel(label)
        a.set_ylabel("skewness λ₃")
        a.legend(fontsize=7)
        key = "linear" if label == "S" else "exponential"
        sk_cols.update(
            {
                f"{key}_param": v,
                f"{key}_skewness": sk,
                f"{key}_skewness_se": se,
                f"{key}_narrow_band": nb,
                f"{key}_exact": ex,
            }
        )
    ax[0].set_title("(a) linear profiles")
    ax[1].set_title(f"(b) exponential, α = {ALPHA}")
    fig.tight_layout()
    save_figure(fig, out / "fig_skewness.png")
    plt.close(fig)
    write_csv(out / "fig_skewness.csv", sk_cols)
    return numbers


def summary_rows(runs: list[dict]) -> tuple[list[str], list[list]]:
    header = [
        "case",
        "k_p",
        "eps",
        "A+(w_m,w_m)",
        "skewness",
        "skew SE",
        "paired skewness",
        "paired SE",
        "exact skewness",
        "leading-order skewness",
        "N.B. skewness",
        "kurtosis",
        "kurt SE",
        "P(crest>1.25Hs)",
        "CI low",
        "CI high",
        "exact P(crest>1.25Hs)",
        "crests",
        "critical pairs",
        "time [s]",
    ]
    rows = []
    for r in runs:
        m = r["result"].nonlinear.moments
        p, lo, hi = r["result"].nonlinear.rogue
        rows.append(
            [
                r["case"].name,
                r["k_p"],
                r["eps"],
                r["a_mm"],
                m["skewness"],
                m["skewness_se"],
                r["result"].paired_skewness["difference"],
                r["result"].paired_skewness["se"],
                r["exact_skewness"],
                r["lo_skewness"],
                r["nb_skewness"],
                m["kurtosis"],
                m["kurtosis_se"],
                p,
                lo,
                hi,
                r["tails"].at(1.25),
                r["result"].nonlinear.n_crests,
                r["critical"]["pairs"],
                round(r["seconds"], 1),
            ]
        )
    return header, rows


def comparison(runs: list[dict], params, numbers: dict) -> list[list]:
    by = {r["case"].name: r for r in runs}
    base = by["no current"]
    sk0 = base["result"].nonlinear.moments["skewness"]
    rows = []
    hi_nu = cutoff_for_nu(PAPER["nu"], "nu")
    hi_nul = cutoff_for_nu(PAPER["nu_l"], "nu_l")
    rows.append(
        [
            "ν",
            PAPER["nu"],
            f"{params.nu:.4f}",
            f"0.01-2.6 ω_p as stated; the paper's value needs an upper cut-off {hi_nu:.3f} ω_p",
        ]
    )
    rows.append(
        ["ν_L", PAPER["nu_l"], f"{params.nu_l:.4f}", f"needs an upper cut-off {hi_nul:.3f} ω_p"]
    )
    incr = {r["case"].name: r["result"].nonlinear.moments["skewness"] / sk0 - 1 for r in runs}
    top = max(incr, key=lambda k: incr[k])
    rows.append(
        [
            "max skewness increase vs no shear",
            f"+{100 * PAPER['skewness_increase']:.0f}%",
            f"{100 * incr[top]:+.0f}%",
            f"({top})",
        ]
    )
    for attr, label in (("largest", "N maxima"), ("largest_crests", "N zero-crossing crests")):
        lg0 = getattr(base["result"].nonlinear, attr)
        for key, name in (
            ("largest_opposing", "exp beta=+0.3"),
            ("largest_following", "exp beta=-0.3"),
        ):
            if name not in by or lg0 is None:
                continue
            lr = getattr(by[name]["result"].nonlinear, attr)
            m = min(lr["mean"].size, lg0["mean"].size)
            nn = lg0["n"][:m]
            ratio = (lr["mean"][:m] / lg0["mean"][:m] - 1)[nn >= 10]
            rows.append(
                [
                    f"largest crest among {label}, {name} vs no shear",
                    f"{100 * PAPER[key]:+.0f}%",
                    f"{100 * np.mean(ratio):+.1f}% (mean over N >= 10)",
                    f"range {100 * ratio.min():+.1f}% to {100 * ratio.max():+.1f}%",
                ]
            )
    z_mc = [
        (r["result"].nonlinear.moments["skewness"] - r["exact_skewness"])
        / r["result"].nonlinear.moments["skewness_se"]
        for r in runs
    ]
    z_paired = [
        (r["result"].paired_skewness["difference"] - r["exact_skewness"])
        / r["result"].paired_skewness["se"]
        for r in runs
    ]
    rows.append(
        [
            "skewness vs exact skewness of the second-order sea (from kernels)",
            "",
            f"(MC − exact)/SE from {min(z_mc):+.1f} to {max(z_mc):+.1f}; paired estimate "
            f"{min(z_paired):+.1f} to {max(z_paired):+.1f}",
            "narrow_band.second_order_skewness; cases share random numbers",
        ]
    )
    exp_runs = [r for r in runs if r["case"].family == "exponential"]
    over = [r["nb_skewness"] > r["result"].nonlinear.moments["skewness"] for r in exp_runs]
    rows.append(
        [
            "narrow band overestimates skewness, exponential",
            "always",
            f"{sum(over)}/{len(over)} cases",
            "",
        ]
    )
    lin_f = [r for r in runs if r["case"].family == "linear" and r["case"].value <= -0.2]
    under = [r["nb_skewness"] < r["result"].nonlinear.moments["skewness"] for r in lin_f]
    rows.append(
        [
            "narrow band underestimates, linear S <= -0.2",
            "may",
            f"{sum(under)}/{len(under)} cases",
            "",
        ]
    )
    lin = base["result"].linear
    n_max = lin.maxima.total
    clh_bins = cartwright_longuet_higgins_bins(lin.maxima.edges, params.nu)
    counts = lin.maxima.counts
    # binomial SE of each bin's count under the formula; bins with >= 25 expected counts
    expected = n_max * clh_bins
    keep = expected >= 25
    z_bins = (counts - expected)[keep] / np.sqrt(expected * (1 - clh_bins))[keep]
    rows.append(
        [
            "linear: skewness, kurtosis",
            "0, 3",
            f"{lin.moments['skewness']:.4f} ± {lin.moments['skewness_se']:.4f}, "
            f"{lin.moments['kurtosis']:.4f} ± {lin.moments['kurtosis_se']:.4f}",
            "",
        ]
    )
    rows.append(
        [
            "linear: maxima vs Cartwright & Longuet-Higgins",
            "coincide",
            f"max |PDF diff| {numbers['clh_max_abs_diff']:.4f}; bin counts: chi²/dof "
            f"{np.sum(z_bins**2) / max(z_bins.size, 1):.2f} over {z_bins.size} bins, "
            f"max |z| {np.max(np.abs(z_bins)):.1f}",
            "binomial SE per bin, maxima treated as independent",
        ]
    )
    ex = lin.crests.exceedance()
    edges = lin.crests.edges
    n_c = lin.crests.total
    i = np.searchsorted(edges, [0.5, 0.75, 1.0])
    ray = narrow_band.rayleigh_crest_exceedance(edges[i])
    se_c = np.sqrt(ray * (1 - ray) / max(n_c, 1))
    rows.append(
        [
            "linear: crest tail vs Rayleigh at 0.5/0.75/1.0 Hs",
            "agree",
            " / ".join(
                f"{a:.3g} vs {b:.3g} ({(a - b) / s:+.1f} SE)"
                for a, b, s in zip(ex[i], ray, se_c, strict=True)
            ),
            f"binomial SE over {n_c} crests, crests treated as independent",
        ]
    )
    lg = lin.largest
    n_min = min(100, int(lg["n"].max()))
    big = lg["n"] >= n_min
    f = narrow_band.expected_largest_crest(lg["n"], params.nu)
    z = (lg["mean"] - f) / lg["se"]
    j = int(np.nanargmax(np.where(big, np.abs(z), -np.inf)))
    rows.append(
        [
            f"linear: largest among N maxima vs formula (N >= {n_min})",
            "agree",
            f"max |diff| {np.nanmax(np.abs(lg['mean'] - f)[big]):.3f} σ; largest "
            f"{z[j]:+.1f} SE at N = {lg['n'][j]}",
            "formula (paper eq. 5.2) with N counting maxima; asymptotic in N",
        ]
    )
    lc = lin.largest_crests
    if lc is not None:
        n_min = min(100, int(lc["n"].max()))
        big = lc["n"] >= n_min
        f = largest_among_n_crests_formula(lc["n"])
        z = (lc["mean"] - f) / lc["se"]
        j = int(np.nanargmax(np.where(big, np.abs(z), -np.inf)))
        rows.append(
            [
                f"linear: largest among N zero-crossing crests vs formula (N >= {n_min})",
                "",
                f"max |diff| {np.nanmax(np.abs(lc['mean'] - f)[big]):.3f} σ; largest "
                f"{z[j]:+.1f} SE at N = {lc['n'][j]}",
                "eq. 5.2 with (1 − ν²)^½ N replaced by N; asymptotic in N",
            ]
        )
    return rows


def largest_among_n_crests_formula(n: np.ndarray) -> np.ndarray:
    """Eq. 5.2 with ``N`` counting zero-crossing waves: ``sqrt(2 ln N) + γ_E/sqrt(2 ln N)``."""
    return narrow_band.expected_largest_crest(np.asarray(n, dtype=float), 0.0)


def cartwright_longuet_higgins_bins(edges: np.ndarray, nu: float) -> np.ndarray:
    """Probability of each bin of ``edges`` under the maxima density (fine trapezoid rule)."""
    out = np.empty(edges.size - 1)
    for b in range(out.size):
        x = np.linspace(edges[b], edges[b + 1], 33)
        out[b] = trapezoid(narrow_band.cartwright_longuet_higgins_pdf(x, nu), x)
    return out


def run(argv: list[str] | None = None) -> dict:
    """Run the study and write its outputs.

    Returns
    -------
    dict
        ``runs`` (one dict per case, as :func:`run_case`), ``params`` (spectral
        parameters), ``comparison`` (rows of the comparison with the paper) and
        ``args``.
    """
    ap = argparse.ArgumentParser(description="The paper's model-current study",
                                 formatter_class=HelpFormatter)
    ap.add_argument("--quick", action="store_true", help="3+3 cases, 40 realisations, t <= 2000")
    ap.add_argument("--output", type=pathlib.Path, default=pathlib.Path("output/model_currents"),
                    help="output folder (default: %(default)s)")
    ap.add_argument("--realisations", type=int, default=None,
                    help="records per case (default: 2000; 40 with --quick)")
    ap.add_argument("--components", type=int, default=128,
                    help="random-sea components (default: %(default)s)")
    ap.add_argument("--duration", type=float, default=None,
                    help="record length in 1/ω_p (default: 5638; 2000 with --quick)")
    ap.add_argument("--dt", type=float, default=0.1,
                    help="time step in 1/ω_p (default: %(default)s)")
    ap.add_argument("--seed", type=int, default=2023, help="ensemble seed (default: %(default)s)")
    ap.add_argument("--workers", type=int, default=None,
                    help="processes (default: all local cores)")
    ap.add_argument(
        "--steepness",
        type=float,
        default=EPSILON,
        help=f"ε = k_p Hs / 2 without current (default {EPSILON}, the paper's)",
    )
    args = ap.parse_args(argv)
    if args.realisations is None:
        args.realisations = 40 if args.quick else 2000
    if args.duration is None:
        args.duration = 2000.0 if args.quick else 5638.0

    hs = 2.0 * args.steepness * G / OMEGA_P**2
    omega = spectra.omega_grid(OMEGA_P, 20001)
    density = spectra.jonswap(omega, hs, OMEGA_P)
    params = spectra.spectral_parameters(omega, density)
    print(
        f"JONSWAP γ=3.3, Hs={hs:.4g} (ε={args.steepness:g}), ν={params.nu:.4f}, "
        f"ν_L={params.nu_l:.4f}, "
        f"ω_m={params.omega_m:.4f}; {args.realisations} realisations × {args.components} "
        f"components, t ≤ {args.duration:g}, dt = {args.dt}"
    )
    runs = []
    t0 = time.perf_counter()
    for case in cases(args.quick):
        r = run_case(case, omega, density, args)
        runs.append(r)
        m = r["result"].nonlinear.moments
        crit = (
            f", {r['critical']['pairs']} critical-layer pairs omitted "
            f"({100 * r['critical']['difference']:.2g}% of difference-pair energy)"
            if r["critical"]["pairs"]
            else ""
        )
        ps = r["result"].paired_skewness
        print(
            f"  {case.name:16s} skewness {m['skewness']:.4f} ± {m['skewness_se']:.4f}, paired "
            f"{ps['difference']:.4f} ± {ps['se']:.4f} (exact {r['exact_skewness']:.4f}, leading "
            f"order {r['lo_skewness']:.4f}, N.B. {r['nb_skewness']:.4f}), "
            f"P(>1.25Hs) {r['result'].nonlinear.rogue[0]:.2e}, "
            f"{r['seconds']:.1f} s{crit}",
            flush=True,
        )
    out = args.output
    numbers = figures_and_tables(runs, out, params)
    header, rows = summary_rows(runs)
    write_csv(
        out / "summary.csv",
        {h: np.array([r[i] for r in rows], dtype=object) for i, h in enumerate(header)},
    )
    comp = comparison(runs, params, numbers)
    md = [
        "# Model-current study",
        "",
        markdown_table(header, rows),
        "",
        "## Comparison with the paper",
        "",
        markdown_table(["quantity", "paper", "this run", "note"], comp),
        "",
    ]
    write_text(out / "summary.md", "\n".join(md))
    prov = dict(
        package="estuarywaves",
        version=estuarywaves.__version__,
        python=platform.python_version(),
        numpy=np.__version__,
        command=" ".join([pathlib.Path(sys.argv[0]).name, *(argv or sys.argv[1:])]),
        parameters=dict(
            g=G,
            omega_p=OMEGA_P,
            hs=hs,
            gamma=3.3,
            alpha=ALPHA,
            truncation=list(spectra.TRUNCATION),
            **{k: (str(v) if isinstance(v, pathlib.Path) else v) for k, v in vars(args).items()},
        ),
        seed=args.seed,
        elapsed_s=time.perf_counter() - t0,
        warnings={r["case"].name: r["warnings"] for r in runs if r["warnings"]},
    )
    write_text(out / "provenance.json", json.dumps(prov, indent=2, default=str))
    print("\nComparison with the paper")
    for q, p, ours, note in comp:
        print(f"  {q:52s} paper {str(p):>8s}   here {ours}  {note}")
    print(f"\nwrote figures, tables and provenance to {out}/ in {time.perf_counter() - t0:.0f} s")
    return dict(runs=runs, params=params, comparison=comp, args=args)


def main(argv: list[str] | None = None) -> int:
    """Command-line entry point; returns the exit code."""
    run(argv)
    return 0


if __name__ == "__main__":
    main()
