r"""Current profiles and their dispersion curves, in the paper's nondimensional units.

Every case is drawn in units of its own peak frequency: depth ``z ω_p²/g``,
current ``U ω_p/g`` and frequency ``ω/ω_p``, so that nondimensional model
profiles (``g = 1``, ``ω_p = 1``) and dimensional field profiles share axes.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from matplotlib.figure import Figure

from estuarywaves.physics.shear_diagnostics import ShearCase, ShearDiagnostics

__all__ = ["plot_profiles_and_dispersion"]


def plot_profiles_and_dispersion(
    cases: Sequence[ShearCase],
    diags: Sequence[ShearDiagnostics],
    *,
    depth: float = 3.0,
) -> Figure:
    """Two panels: ``U(z)`` (left) and ``k/k₀`` against ``ω/ω_p`` (right).

    Parameters
    ----------
    cases : sequence of ShearCase
        Profiles with their ``g`` and ``ω_p``.
    diags : sequence of ShearDiagnostics
        The matching :func:`estuarywaves.physics.shear_diagnostics.shear_diagnostics` results
        (same order); frequencies with a critical layer are marked with crosses
        on the line ``k/k₀ = 1`` and left out of the curve.
    depth : float
        Nondimensional depth ``|z| ω_p²/g`` shown in the profile panel.

    Returns
    -------
    matplotlib.figure.Figure
    """
    if len(cases) != len(diags):
        raise ValueError(f"plot: {len(cases)} cases but {len(diags)} diagnostics")
    fig = Figure(figsize=(11.0, 4.6))
    ax_u, ax_k = fig.subplots(1, 2, gridspec_kw={"width_ratios": [1.0, 1.6]})
    zn = np.linspace(-depth, 0.0, 301)
    for i, (case, d) in enumerate(zip(cases, diags, strict=True)):
        color = f"C{i % 10}"
        length = case.g / case.omega_p**2
        speed = case.g / case.omega_p
        ax_u.plot(case.profile.U(zn * length) / speed, zn, color=color, label=case.name)
        ax_k.plot(d.omega_ratio, d.k_ratio, color=color, label=case.name)
        if d.critical.any():
            ax_k.plot(d.omega_ratio[d.critical], np.ones(int(d.critical.sum())), "x",
                      color=color, ms=4)
    ax_u.axvline(0.0, color="0.7", lw=0.8)
    ax_u.set_xlabel(r"$U\,\omega_p/g$ (surface frame)")
    ax_u.set_ylabel(r"$z\,\omega_p^2/g$")
    ax_u.set_title("current profiles")
    ax_k.axhline(1.0, color="0.7", lw=0.8)
    ax_k.set_xlabel(r"$\omega/\omega_p$")
    ax_k.set_ylabel(r"$k/k_0$,  $k_0=\omega^2/g$")
    ax_k.set_title("dispersion (× : critical layer, no mode)")
    ax_k.legend(fontsize=8, loc="best")
    fig.tight_layout()
    return fig
