r"""Shear diagnostics of a current profile: how strongly the waves feel it.

For a profile ``U(z)`` (surface frame, along the wave direction) and a peak
frequency ``ω_p`` this module tabulates

* ``k(ω_p)/k₀`` with ``k₀`` the still-water wavenumber on the same depth
  (``ω_p²/g`` in deep water): the wavenumber from the Rayleigh equation
  (:func:`estuarywaves.physics.dispersion.solve`) relative to still water;
  ``> 1`` for opposing shear (``U' > 0``), ``< 1`` for following shear;
* ``δ_ω(ω_p) = 2 δ(ω_p²/g)``, the first-order prediction ``k ≈ k₀(1 + δ_ω)``
  (:func:`estuarywaves.physics.profiles.weak_shear_delta_omega`);
* ``max |δ(k)|`` over ``k = ω²/g`` with ``ω/ω_p`` in :data:`DELTA_BAND`: the
  largest weak-shear parameter over the energetic part of a spectrum, where
  ``δ(k) = sqrt(k/g) ∫ U'(z) e^{2kz} dz``;
* ``U'(0)`` in the profile's units (1/s or nondimensional) and ``U'(0)/ω_p``;
* critical layers: the lowest ``ω/ω_p`` in :data:`SCAN_BAND` at which
  ``ω − kU(z) = 0`` inside the water column with ``U'' ≠ 0`` (no neutral mode
  exists there), and the highest ``ω/ω_p`` below which no wave travels along
  +x (following shear, e.g. ``ω ≤ −S`` for ``U = S z``).

The functions are pure: they return numbers and tables and write nothing.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

import numpy as np
import pandas as pd
from numpy.typing import NDArray

from estuarywaves.physics import dispersion
from estuarywaves.physics.profiles import Profile, weak_shear_delta, weak_shear_delta_omega

__all__ = [
    "DELTA_BAND",
    "SCAN_BAND",
    "ShearCase",
    "ShearDiagnostics",
    "shear_diagnostics",
    "diagnostics_table",
    "format_table",
]

#: ``ω/ω_p`` range over which ``max |δ(k)|`` is taken (``k = ω²/g``).
DELTA_BAND: tuple[float, float] = (0.5, 3.0)
#: ``ω/ω_p`` range scanned for the dispersion curve and critical layers.
SCAN_BAND: tuple[float, float] = (0.3, 5.0)


@dataclass(frozen=True)
class ShearCase:
    """A named profile with the units it is expressed in.

    Attributes
    ----------
    name : str
        Label used in tables and figures.
    profile : Profile
        Surface-frame current along the wave direction.
    g : float
        Gravitational acceleration in the profile's units (1 for the paper's
        nondimensional cases, 9.81 m/s² for field data).
    omega_p : float
        Peak angular frequency (rad/s, or 1 when nondimensional).
    source : str
        Where the profile comes from (free text, for provenance).
    depth : float or None
        Water depth in the profile's length unit (``None``: deep water).
    """

    name: str
    profile: Profile
    g: float = 1.0
    omega_p: float = 1.0
    source: str = "analytic"
    depth: float | None = None


@dataclass(frozen=True)
class ShearDiagnostics:
    """Diagnostics of one :class:`ShearCase` (see the module docstring).

    Attributes
    ----------
    name, source : str
        From the case.
    g, omega_p : float
        From the case.
    k_ratio_peak : float
        ``k(ω_p)/k₀``; NaN if no mode exists at ``ω_p``.
    k_error_peak : float
        Estimated relative error of ``k(ω_p)``.
    delta_omega_peak : float
        ``δ_ω(ω_p)``.
    max_abs_delta : float
        ``max |δ(k)|`` over :data:`DELTA_BAND`.
    dU0 : float
        ``U'(0)`` (1/s, or nondimensional).
    critical_from : float
        Lowest scanned ``ω/ω_p`` with a critical layer; NaN if none.
    no_wave_below : float
        Highest scanned ``ω/ω_p`` at which no wave along +x exists (without a
        critical layer); NaN if a wave exists at every scanned frequency.
    omega_ratio : ndarray, shape (m,)
        Scanned ``ω/ω_p``.
    k_ratio : ndarray, shape (m,)
        ``k/k₀`` at ``omega_ratio`` (NaN where no mode).
    critical : ndarray of bool, shape (m,)
        Critical layer present at ``omega_ratio``.
    """

    name: str
    source: str
    g: float
    omega_p: float
    k_ratio_peak: float
    k_error_peak: float
    delta_omega_peak: float
    max_abs_delta: float
    dU0: float
    critical_from: float
    no_wave_below: float
    omega_ratio: NDArray[np.float64] = field(repr=False)
    k_ratio: NDArray[np.float64] = field(repr=False)
    critical: NDArray[np.bool_] = field(repr=False)

    @property
    def dU0_scaled(self) -> float:
        """``U'(0)/ω_p`` (nondimensional surface shear)."""
        return self.dU0 / self.omega_p

    @property
    def flags(self) -> str:
        """Short text: critical layers and wave cut-off in the scanned band."""
        out = []
        if np.isfinite(self.critical_from):
            out.append(f"critical layer for ω/ωp ≥ {self.critical_from:.2f}")
        if np.isfinite(self.no_wave_below):
            out.append(f"no +x wave for ω/ωp ≤ {self.no_wave_below:.2f}")
        return "; ".join(out) if out else "none"


def shear_diagnostics(case: ShearCase, *, n_scan: int = 95) -> ShearDiagnostics:
    """Compute the diagnostics of one profile.

    Parameters
    ----------
    case : ShearCase
        Profile, ``g`` and ``ω_p``.
    n_scan : int
        Number of frequencies in :data:`SCAN_BAND` (linearly spaced in ``ω/ω_p``).

    Returns
    -------
    ShearDiagnostics
    """
    g, wp, prof, h = float(case.g), float(case.omega_p), case.profile, case.depth
    ratio = np.linspace(SCAN_BAND[0], SCAN_BAND[1], int(n_scan))
    res = dispersion.solve(ratio * wp, prof, g, depth=h)
    k0 = dispersion.no_current_wavenumber(ratio * wp, g, h)
    peak = dispersion.solve(np.array([wp]), prof, g, depth=h)
    k0p = float(dispersion.no_current_wavenumber(np.array([wp]), g, h)[0])
    kp = float(peak.k[0])
    band = np.linspace(DELTA_BAND[0], DELTA_BAND[1], 101) * wp
    delta = weak_shear_delta(dispersion.no_current_wavenumber(band, g, h), prof, g, h)
    critical = np.asarray(res.critical, dtype=bool)
    missing = ~np.asarray(res.converged, dtype=bool) & ~critical
    return ShearDiagnostics(
        name=case.name,
        source=case.source,
        g=g,
        omega_p=wp,
        k_ratio_peak=kp / k0p,
        k_error_peak=float(peak.error[0]) / kp if np.isfinite(kp) else np.nan,
        delta_omega_peak=float(weak_shear_delta_omega(np.array([wp]), prof, g, h)[0]),
        max_abs_delta=float(np.max(np.abs(delta))),
        dU0=float(prof.dU(np.array(0.0))),
        critical_from=float(ratio[critical].min()) if critical.any() else np.nan,
        no_wave_below=float(ratio[missing].max()) if missing.any() else np.nan,
        omega_ratio=ratio,
        k_ratio=res.k / k0,
        critical=critical,
    )


COLUMNS: dict[str, str] = {
    "case": "case",
    "k_ratio_peak": "k(ωp)/k0",
    "delta_omega_peak": "δω(ωp)",
    "max_abs_delta": "max|δ|",
    "dU0": "U'(0)",
    "dU0_scaled": "U'(0)/ωp",
    "k_rel_error": "k rel. error",
    "flags": "critical layers / cut-off",
}


def diagnostics_table(diags: Iterable[ShearDiagnostics]) -> pd.DataFrame:
    """One row per case, the columns of :data:`COLUMNS` (raw keys) plus ``g``, ``omega_p``."""
    rows = []
    for d in diags:
        rows.append(
            {
                "case": d.name,
                "k_ratio_peak": d.k_ratio_peak,
                "delta_omega_peak": d.delta_omega_peak,
                "max_abs_delta": d.max_abs_delta,
                "dU0": d.dU0,
                "dU0_scaled": d.dU0_scaled,
                "k_rel_error": d.k_error_peak,
                "flags": d.flags,
                "g": d.g,
                "omega_p": d.omega_p,
                "source": d.source,
            }
        )
    return pd.DataFrame(rows)


def format_table(table: pd.DataFrame, columns: Sequence[str] | None = None) -> str:
    """Fixed-width text rendering of :func:`diagnostics_table` for a terminal.

    Numbers are printed with 6 significant digits (errors with 2).
    """
    cols = list(columns) if columns is not None else list(COLUMNS)

    def fmt(key: str, value: object) -> str:
        if isinstance(value, str):
            return value
        v = float(value)  # type: ignore[arg-type]
        if not np.isfinite(v):
            return "nan"
        return f"{v:.1e}" if key == "k_rel_error" else f"{v:.6g}"

    cells = [[COLUMNS.get(c, c) for c in cols]]
    for _, row in table.iterrows():
        cells.append([fmt(c, row[c]) for c in cols])
    widths = [max(len(r[i]) for r in cells) for i in range(len(cols))]
    lines = []
    for j, r in enumerate(cells):
        lines.append("  ".join(s.ljust(w) if i in (0, len(cols) - 1) else s.rjust(w)
                               for i, (s, w) in enumerate(zip(r, widths, strict=True))).rstrip())
        if j == 0:
            lines.append("  ".join("-" * w for w in widths))
    return "\n".join(lines)
