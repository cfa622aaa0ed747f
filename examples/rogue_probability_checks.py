"""The exact second-order rogue probability, checked: limits, its unbiased reference, N and cut-off.
=================================================================================================

Prints four tables (Markdown) for the deep-water JONSWAP sea of the paper's
units (``g = 1``, ``ω_p = 1``, ``k_p Hs/2 = 0.1``) without current and on the
paper's exponential profile ``U = β(e^{2.5z} − 1)``, ``β = ±0.3``:

1. one component ``ζ = u + A(u² − v²)``: the exact marginal against a 1-D
   quadrature of the same law, and the crest exceedance against the
   narrow-band law (paper eq. epd), which is exact for one component;
2. the saddlepoint crest exceedance ``ν⁺(h)/ν⁺(0)`` against the unbiased
   line-sampling estimate of the same sea, and the shear ratio against the
   same estimate on common random numbers;
3. how the crest exceedance at 1.25 Hs and its shear ratio move with the
   number of components ``N``;
4. how they move with the spectrum's upper cut-off (3, 4 and 5 peak
   frequencies), each in units of its own Hs.

Usage::

    python examples/rogue_probability_checks.py [--quick]
"""

from __future__ import annotations

import argparse
import time
import warnings

import numpy as np
from scipy import integrate, special

import estuarywaves as ew
from estuarywaves.physics.dispersion import CriticalLayerWarning
from estuarywaves.theory import (
    crest_exceedance,
    form_tails,
    line_sampling,
    quadratic_form,
    sea_quadratic_form,
    second_order_tails,
)

PROFILES = {"no shear": ew.uniform(), "beta +0.3": ew.exponential(2.5, 0.3),
            "beta -0.3": ew.exponential(2.5, -0.3)}


def sea(profile, n: int = 64, upper: float = 5.0):
    """The JONSWAP sea (Hs 0.2, ω_p 1, g 1) on ``profile``, cut at ``upper`` ω_p."""
    w = np.linspace(0.2, upper, 3000)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CriticalLayerWarning)
        return ew.sea_state(w, ew.jonswap(w, 0.2, 1.0), profile, n_components=n, g=1.0)


def one_component_table() -> str:
    rows = ["| A σ | x = h/Hs | P(ζ > h), exact | 1-D quadrature | rel. diff. | crest, "
            "saddlepoint | crest, eq. epd | rel. diff. |", "|---|---|---|---|---|---|---|---|"]
    for a in (0.02, 0.05):
        t = form_tails(quadratic_form([1.0], [1.0], [[a]], [[0.0]]), [0.5, 1.0, 1.25, 1.5], 4.0)
        for k, x in enumerate(t.levels):
            h = 4 * x

            def given_v(v, h=h, a=a):
                disc = 1 + 4 * a * (h + a * v * v)
                hi, lo = (-1 + np.sqrt(disc)) / (2 * a), (-1 - np.sqrt(disc)) / (2 * a)
                return special.ndtr(-hi) + special.ndtr(lo)

            ref = integrate.quad(lambda v: np.exp(-v * v / 2) / np.sqrt(2 * np.pi) * given_v(v),
                                 -np.inf, np.inf, epsabs=0, epsrel=1e-13, limit=400)[0]
            law = float(crest_exceedance(x, a))
            rows.append(f"| {a} | {x} | {t.elevation[k]:.6e} | {ref:.6e} | "
                        f"{t.elevation[k] / ref - 1:+.1e} | {t.crest[k]:.4e} | {law:.4e} | "
                        f"{t.crest[k] / law - 1:+.1e} |")
    return "\n".join(rows)


def line_sampling_table(samples: int) -> str:
    levels = np.array([0.5, 1.0, 1.25, 1.5])
    seas = {name: sea(p) for name, p in PROFILES.items()}
    forms = [sea_quadratic_form(s) for s in seas.values()]
    ref = line_sampling(forms, levels, samples=samples, seed=1)
    rows = ["| sea | x = h/Hs | crest, saddlepoint | crest, line sampling | rel. diff. | "
            "rel. SE |", "|---|---|---|---|---|---|"]
    exact = {}
    for i, (name, s) in enumerate(seas.items()):
        t = second_order_tails(s, levels)
        exact[name] = t.crest
        for k, x in enumerate(levels):
            rows.append(f"| {name} | {x} | {t.crest[k]:.4e} | {ref.crest[i, k]:.4e} | "
                        f"{t.crest[k] / ref.crest[i, k] - 1:+.2%} | "
                        f"{ref.crest_se(i, k) / ref.crest[i, k]:.2%} |")
    rows += ["", "| shear ratio at 1.25 Hs | saddlepoint | line sampling, common random numbers "
             "[95 %] |", "|---|---|---|"]
    for i, name in ((1, "beta +0.3"), (2, "beta -0.3")):
        r, lo, hi = ref.crest_ratio(i, 0, 2)
        rows.append(f"| {name} / no shear | {exact[name][2] / exact['no shear'][2]:.4f} | "
                    f"{r:.4f} [{lo:.4f}, {hi:.4f}] |")
    return "\n".join(rows)


def convergence_table(ns) -> str:
    rows = ["| N | P(crest > 1.25 Hs), no shear | beta +0.3 | shear ratio | leading-order "
            "skewness, no shear |", "|---|---|---|---|---|"]
    for n in ns:
        s0, s1 = sea(PROFILES["no shear"], n), sea(PROFILES["beta +0.3"], n)
        p0 = second_order_tails(s0, [1.25]).crest[0]
        p1 = second_order_tails(s1, [1.25]).crest[0]
        lam = ew.theory.leading_order_skewness(s0.energy, s0.a_plus, s0.a_minus)
        rows.append(f"| {n} | {p0:.4e} | {p1:.4e} | {p1 / p0:.4f} | {lam:.4f} |")
    return "\n".join(rows)


def cutoff_table() -> str:
    rows = ["| cut-off (ω_p) | P(crest > 1.25 Hs), no shear | beta +0.3 | shear ratio |",
            "|---|---|---|---|"]
    for upper in (3.0, 4.0, 5.0):
        p0 = second_order_tails(sea(PROFILES["no shear"], 64, upper), [1.25]).crest[0]
        p1 = second_order_tails(sea(PROFILES["beta +0.3"], 64, upper), [1.25]).crest[0]
        rows.append(f"| {upper:g} | {p0:.4e} | {p1:.4e} | {p1 / p0:.4f} |")
    return "\n".join(rows)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=(__doc__ or "").partition("\n")[0])
    parser.add_argument("--quick", action="store_true", help="fewer draws and sizes")
    args = parser.parse_args(argv)
    t0 = time.perf_counter()
    print("## One component\n\n" + one_component_table() + "\n")
    print("## Saddlepoint against line sampling (N = 64)\n\n"
          + line_sampling_table(20_000 if args.quick else 200_000) + "\n")
    print("## Number of components\n\n"
          + convergence_table((16, 32) if args.quick else (16, 32, 64, 128, 256)) + "\n")
    if not args.quick:
        print("## Upper cut-off\n\n" + cutoff_table() + "\n")
    print(f"({time.perf_counter() - t0:.0f} s)")
    return 0


if __name__ == "__main__":
    main()
