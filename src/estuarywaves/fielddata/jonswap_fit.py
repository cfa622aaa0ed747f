"""Least-squares JONSWAP fits to measured frequency spectra.

The model is the JONSWAP spectrum of :func:`estuarywaves.seas.spectra.jonswap`
written per Hz::

    E(f) = 2π S(2πf; H_s, 2πf_p, γ, σ_a, σ_b)      [m²/Hz]

scaled so that ``4 sqrt(∫ E df) = H_s`` over the frequencies of the fitting
band (trapezoidal rule on the measured grid).  The five parameters are found
by bounded nonlinear least squares (:func:`scipy.optimize.curve_fit`, trust
region reflective) on the valid (finite) bins of the band:

    minimise Σ_i w_i² (E_obs(f_i) − E(f_i))²

with ``w_i = 1`` (``weighting="uniform"``) or ``w_i = 1/max(E_obs, floor)``
(``weighting="relative"``, for errors proportional to the density).  Parameter
standard errors are the square roots of the diagonal of the covariance that
``curve_fit`` returns (scaled by the residual variance).

Goodness of fit, per spectrum: ``r2 = 1 − Σ res² / Σ (E_obs − mean)²``,
``nrmse = rms(res) / max(E_obs)`` and the relative error of ``m₀``.

Flags (bit mask ``flag``; ``ok`` is False when any bit but ``at_bound`` is set):

====  ==============  ==========================================================
1     too_few_bins    fewer than ``min_bins`` finite bins in the band
2     no_convergence  the optimiser failed
4     poor_fit        ``r2 < min_r2`` (e.g. bimodal sea + swell)
8     at_bound        a parameter ended on its bound (its std is NaN); alone
                      (σ_a or σ_b at a bound) it does not make the fit unusable
16    no_covariance   the covariance is not finite
32    no_energy       no positive density in the band
64    shape_at_bound  ``hs``, ``fp`` or ``γ`` ended on its bound: the optimum
                      lies outside the JONSWAP family allowed (e.g. γ = 20)
128   m0_mismatch     ``|m0_rel_error| > max_m0_error`` (default 0.2): the fit
                      misses the band's energy
====  ==============  ==========================================================
"""

from __future__ import annotations

import warnings
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
import xarray as xr
from numpy.typing import ArrayLike, NDArray
from scipy import integrate, optimize

from estuarywaves.seas.spectra import jonswap

__all__ = [
    "PARAMETERS",
    "FIT_FLAGS",
    "FIT_FLAG_DESCRIPTIONS",
    "flag_legend",
    "JonswapFit",
    "jonswap_f",
    "jonswap_f_jacobian",
    "fit_jonswap_1d",
    "fit_jonswap",
]

#: Fitted parameter names, in order.
PARAMETERS: tuple[str, ...] = ("hs", "fp", "gamma", "sigma_a", "sigma_b")

#: Flag bits of a fit.
FIT_FLAGS: dict[str, int] = {
    "too_few_bins": 1,
    "no_convergence": 2,
    "poor_fit": 4,
    "at_bound": 8,
    "no_covariance": 16,
    "no_energy": 32,
    "shape_at_bound": 64,
    "m0_mismatch": 128,
}
_FATAL = sum(v for k, v in FIT_FLAGS.items() if k != "at_bound")

#: One line per flag bit, for command-line output and reports.
FIT_FLAG_DESCRIPTIONS: dict[str, str] = {
    "too_few_bins": "fewer than min_bins finite bins in the band",
    "no_convergence": "the optimiser failed",
    "poor_fit": "r2 below min_r2 (e.g. a bimodal swell + wind sea)",
    "at_bound": "a parameter ended on its bound (its std is NaN); alone (sigma_a or "
    "sigma_b) the fit stays usable",
    "no_covariance": "the parameter covariance is not finite",
    "no_energy": "no positive density in the band",
    "shape_at_bound": "hs, fp or gamma ended on its bound (e.g. gamma = 20): not a JONSWAP "
    "spectrum within the bounds",
    "m0_mismatch": "the fit's m0 differs from the band's by more than max_m0_error",
}

_UNITS = {"hs": "m", "fp": "Hz", "gamma": "1", "sigma_a": "1", "sigma_b": "1"}


def jonswap_f(
    freq: ArrayLike,
    hs: float,
    fp: float,
    gamma: float = 3.3,
    sigma_a: float = 0.07,
    sigma_b: float = 0.09,
) -> NDArray[np.float64]:
    """JONSWAP variance density per Hz, ``E(f) = 2π S(2πf)``.

    Parameters
    ----------
    freq : array_like, shape (n,)
        Frequencies, Hz, > 0 and increasing.
    hs : float
        Significant wave height over ``freq``, m: ``4 sqrt(∫ E df) = hs``.
    fp : float
        Peak frequency, Hz.
    gamma, sigma_a, sigma_b : float
        Peak enhancement and widths, as in :func:`estuarywaves.seas.spectra.jonswap`.

    Returns
    -------
    ndarray, shape (n,)
        ``E(f)`` in m²/Hz.
    """
    f = np.asarray(freq, dtype=float)
    return 2.0 * np.pi * jonswap(2.0 * np.pi * f, hs, 2.0 * np.pi * fp, gamma, sigma_a, sigma_b)


def jonswap_f_jacobian(
    freq: ArrayLike,
    hs: float,
    fp: float,
    gamma: float = 3.3,
    sigma_a: float = 0.07,
    sigma_b: float = 0.09,
) -> NDArray[np.float64]:
    r"""Derivatives of :func:`jonswap_f` with respect to ``(hs, fp, γ, σ_a, σ_b)``.

    With ``E = (hs²/16) F/m_F``, ``F = f⁻⁵ exp[−(5/4)(f_p/f)⁴] γ^b`` and ``m_F``
    the trapezoidal integral of ``F`` over ``freq`` (the normalisation of
    :func:`jonswap_f`), ``∂E/∂hs = 2E/hs`` and, for the shape parameters,
    ``∂E/∂p = E (∂_p ln F − m_F⁻¹ ∫ F ∂_p ln F df)``, with

    .. math::

        ∂_{f_p} \ln F = −5 f_p^3/f^4 + \ln γ\, b\, (f − f_p) f/(σ^2 f_p^3),\quad
        ∂_γ \ln F = b/γ,\quad
        ∂_{σ} \ln F = \ln γ\, b\, (f − f_p)^2/(σ^3 f_p^2)

    (``σ = σ_a`` at ``f ≤ f_p``, ``σ_b`` above; the derivative by the other is 0).

    Parameters
    ----------
    freq : array_like, shape (n,)
        Frequencies, Hz, > 0 and increasing.
    hs, fp, gamma, sigma_a, sigma_b : float
        As in :func:`jonswap_f` (m, Hz and nondimensional).

    Returns
    -------
    ndarray, shape (n, 5)
        ``∂E/∂p`` in m²/Hz per unit of each parameter.
    """
    f = np.asarray(freq, dtype=float)
    e = jonswap_f(f, hs, fp, gamma, sigma_a, sigma_b)
    below = f <= fp
    sig = np.where(below, sigma_a, sigma_b)
    b = np.exp(-((f - fp) ** 2) / (2.0 * sig**2 * fp**2))
    log_gamma = np.log(gamma)
    peak = log_gamma * b * (f - fp) ** 2 / (sig**3 * fp**2)
    shape = np.stack([
        -5.0 * fp**3 / f**4 + log_gamma * b * (f - fp) * f / (sig**2 * fp**3),
        b / gamma,
        np.where(below, peak, 0.0),
        np.where(below, 0.0, peak),
    ], axis=1)
    # the normalisation's share: the E-weighted mean of ∂ ln F (E ∝ F, same trapezoid)
    mean = integrate.trapezoid(e[:, None] * shape, f, axis=0) / integrate.trapezoid(e, f)
    out = np.empty((f.size, 5))
    out[:, 0] = 2.0 * e / hs
    out[:, 1:] = e[:, None] * (shape - mean[None, :])
    return out


@dataclass(frozen=True)
class JonswapFit:
    """Result of one JONSWAP fit.

    Attributes
    ----------
    params : dict
        ``hs`` (m), ``fp`` (Hz), ``gamma``, ``sigma_a``, ``sigma_b``.
    std : dict
        Standard errors of the parameters (NaN when undefined or at a bound).
    covariance : ndarray, shape (5, 5)
        Parameter covariance in the order of :data:`PARAMETERS`.
    r2, nrmse, m0_rel_error : float
        Goodness of fit (see the module docstring).
    n_bins : int
        Finite bins used.
    flag : int
        Bit mask of :data:`FIT_FLAGS`.
    band : (float, float)
        Fitting band, Hz.
    """

    params: dict[str, float]
    std: dict[str, float]
    covariance: NDArray[np.float64]
    r2: float
    nrmse: float
    m0_rel_error: float
    n_bins: int
    flag: int
    band: tuple[float, float]
    messages: tuple[str, ...] = field(default=())

    @property
    def ok(self) -> bool:
        """True when no flag other than ``at_bound`` is set."""
        return not (self.flag & _FATAL)

    def flag_names(self) -> list[str]:
        """Names of the set flags."""
        return [k for k, v in FIT_FLAGS.items() if self.flag & v]


def flag_legend() -> str:
    """The flag bits of a fit, one per line: ``"  8 at_bound: ..."``."""
    return "\n".join(
        f"{FIT_FLAGS[k]:4d} {k}: {FIT_FLAG_DESCRIPTIONS[k]}" for k in FIT_FLAGS
    )


def _failed(flag: int, band: tuple[float, float], n: int, msg: str) -> JonswapFit:
    nan = {p: np.nan for p in PARAMETERS}
    return JonswapFit(
        dict(nan), dict(nan), np.full((5, 5), np.nan), np.nan, np.nan, np.nan, n, flag, band, (msg,)
    )


def _trapz(y: NDArray[np.float64], x: NDArray[np.float64]) -> float:
    return float(np.sum(0.5 * (y[1:] + y[:-1]) * np.diff(x)))


def fit_jonswap_1d(
    freq: ArrayLike,
    density: ArrayLike,
    band: tuple[float, float] | None = None,
    *,
    weighting: str = "uniform",
    min_bins: int = 8,
    min_r2: float = 0.8,
    max_m0_error: float = 0.2,
    gamma_bounds: tuple[float, float] = (1.0, 20.0),
    sigma_bounds: tuple[float, float] = (0.01, 0.5),
    p0: dict[str, float] | None = None,
    gamma_starts: tuple[float, ...] = (3.3, 1.5, 7.0),
) -> JonswapFit:
    """Fit a JONSWAP spectrum to one measured spectrum.

    Parameters
    ----------
    freq : array_like, shape (n,)
        Frequencies, Hz, strictly increasing.
    density : array_like, shape (n,)
        Measured variance density, m²/Hz; NaN bins are ignored.
    band : (float, float), optional
        Fitting band ``[f_lo, f_hi]`` in Hz (default: all frequencies).
    weighting : {"uniform", "relative"}
        Residual weights (see the module docstring).
    min_bins : int
        Minimum number of finite bins in the band (at least 6 for 5 parameters).
    min_r2 : float
        Fits with ``r2`` below this are flagged ``poor_fit``.
    max_m0_error : float
        Fits with ``|m₀_fit/m₀_obs − 1|`` above this are flagged ``m0_mismatch``.
    gamma_bounds, sigma_bounds : (float, float)
        Bounds of ``γ`` and of ``σ_a``, ``σ_b``; ``hs`` is bounded by
        ``(0, ∞)`` and ``fp`` by the band.
    p0 : dict, optional
        Starting values (default: ``hs`` from the band's ``m₀``, ``fp`` at the
        maximum, ``γ`` from ``gamma_starts``, ``σ_a = 0.07``, ``σ_b = 0.09``).
    gamma_starts : tuple of float
        Starting values of ``γ`` tried in turn (multi-start against local
        minima); the fit with the smallest residual is kept, and the search
        stops early once ``r2 > 0.95``.

    Returns
    -------
    JonswapFit

    Raises
    ------
    ValueError
        Mismatched shapes, non-increasing frequencies, an empty band, or an
        unknown ``weighting``.
    """
    f = np.asarray(freq, dtype=float)
    e = np.asarray(density, dtype=float)
    _check_inputs(f, e, weighting)
    lo, hi = (float(f[0]), float(f[-1])) if band is None else (float(band[0]), float(band[1]))
    inband = (f >= lo) & (f <= hi)
    if inband.sum() < 2:
        raise ValueError(
            f"fit_jonswap_1d: band [{lo:g}, {hi:g}] Hz holds fewer than 2 of the "
            f"frequencies {f[0]:g}..{f[-1]:g} Hz"
        )
    fb, eb = f[inband], e[inband]
    valid = np.isfinite(eb)
    n = int(valid.sum())
    bnd = (lo, hi)
    if n < max(min_bins, 6):
        return _failed(FIT_FLAGS["too_few_bins"], bnd, n, f"{n} finite bins in the band")
    fv, ev = fb[valid], eb[valid]
    if not np.any(ev > 0):
        return _failed(FIT_FLAGS["no_energy"], bnd, n, "no positive density in the band")
    m0_obs = _trapz(ev, fv)
    start = {
        "hs": 4.0 * np.sqrt(max(m0_obs, 1e-300)),
        "fp": float(fv[np.argmax(ev)]),
        "gamma": gamma_starts[0] if gamma_starts else 3.3,
        "sigma_a": 0.07,
        "sigma_b": 0.09,
    }
    start.update(p0 or {})
    lower = np.array([1e-6 * start["hs"], fb[0], gamma_bounds[0], sigma_bounds[0], sigma_bounds[0]])
    upper = np.array([1e3 * start["hs"], fb[-1], gamma_bounds[1], sigma_bounds[1], sigma_bounds[1]])
    sigma = None
    if weighting == "relative":
        sigma = np.maximum(ev, 1e-3 * ev.max())

    model = _BandModel(fb, valid)

    ss_tot = float(np.sum((ev - ev.mean()) ** 2))
    gammas = [start["gamma"]] if p0 and "gamma" in p0 else list(gamma_starts or (3.3,))
    best, error = _best_fit(model, fv, ev, sigma, (lower, upper), start, gammas, ss_tot)
    if best is None:
        return _failed(FIT_FLAGS["no_convergence"], bnd, n, error)
    _, popt, pcov = best
    fit = model(fv, *popt)
    res = ev - fit
    flag, msgs, r2, nrmse, m0_rel, std = _judge(popt, pcov, res, ev, ss_tot, m0_obs,
                                                (lower, upper), (min_r2, max_m0_error))
    return JonswapFit(
        params={p: float(v) for p, v in zip(PARAMETERS, popt, strict=True)},
        std={p: float(v) for p, v in zip(PARAMETERS, std, strict=True)},
        covariance=np.asarray(pcov, dtype=float),
        r2=float(r2),
        nrmse=nrmse,
        m0_rel_error=m0_rel,
        n_bins=n,
        flag=int(flag),
        band=bnd,
        messages=tuple(msgs),
    )


def fit_jonswap(
    spectra: xr.Dataset,
    band: tuple[float, float] | None = None,
    *,
    var: str = "efth",
    progress: Callable[[int, int], None] | None = None,
    **kwargs: object,
) -> xr.Dataset:
    """Fit a JONSWAP spectrum to every spectrum of a Dataset.

    Parameters
    ----------
    spectra : xarray.Dataset
        With ``var(time, freq)`` in m²/Hz and ``freq`` in Hz (as returned by
        :func:`estuarywaves.io.read_spectra`).
    band : (float, float), optional
        Fitting band in Hz (default: all frequencies).
    var : str
        Name of the density variable.
    progress : callable, optional
        ``progress(done, total)`` after each spectrum; ``None`` (default) is
        silent.
    **kwargs
        Passed to :func:`fit_jonswap_1d` (``weighting``, ``min_bins``, ``min_r2``...).

    Returns
    -------
    xarray.Dataset
        dims ``(time,)``: ``hs`` (m), ``fp`` (Hz), ``gamma``, ``sigma_a``,
        ``sigma_b``, each with ``<name>_std``; ``omega_p`` (rad/s); ``r2``,
        ``nrmse``, ``m0_rel_error``, ``n_bins``, ``flag``, ``ok``; and
        ``efth_fit(time, freq)`` (NaN outside the band).  ``attrs`` count the
        flagged fits.

    Raises
    ------
    ValueError
        ``var`` missing or not (time, freq).

    Examples
    --------
    >>> import numpy as np
    >>> import xarray as xr
    >>> import estuarywaves as ew
    >>> f = np.linspace(0.04, 0.45, 83)  # Hz
    >>> efth = 2 * np.pi * ew.jonswap(2 * np.pi * f, hs=1.5, omega_p=2 * np.pi * 0.1)  # m²/Hz
    >>> spec = xr.Dataset({"efth": (("time", "freq"), efth[None, :])},
    ...                   coords={"time": [np.datetime64("2020-01-01")], "freq": f})
    >>> fit = ew.fit_jonswap(spec)
    >>> [round(float(fit[name][0]), 3) for name in ("hs", "fp", "gamma")], bool(fit["ok"][0])
    ([1.5, 0.1, 3.3], True)
    """
    if var not in spectra:
        raise ValueError(f"fit_jonswap: the Dataset has no variable {var!r}")
    da = spectra[var]
    if set(da.dims) != {"time", "freq"}:
        raise ValueError(f"fit_jonswap: {var} must have dims (time, freq), got {da.dims}")
    da = da.transpose("time", "freq")
    f = np.asarray(spectra["freq"].values, dtype=float)
    e = np.asarray(da.values, dtype=float)
    nt = e.shape[0]
    out = {p: np.full(nt, np.nan) for p in PARAMETERS}
    std = {p: np.full(nt, np.nan) for p in PARAMETERS}
    gof = {k: np.full(nt, np.nan) for k in ("r2", "nrmse", "m0_rel_error")}
    n_bins = np.zeros(nt, dtype=int)
    flags = np.zeros(nt, dtype=int)
    efit = np.full_like(e, np.nan)
    lo, hi = (f[0], f[-1]) if band is None else band
    inband = (f >= lo) & (f <= hi)
    for i in range(nt):
        r = fit_jonswap_1d(f, e[i], band, **kwargs)  # type: ignore[arg-type]
        for p in PARAMETERS:
            out[p][i] = r.params[p]
            std[p][i] = r.std[p]
        gof["r2"][i], gof["nrmse"][i], gof["m0_rel_error"][i] = r.r2, r.nrmse, r.m0_rel_error
        n_bins[i], flags[i] = r.n_bins, r.flag
        if np.isfinite(r.params["hs"]):
            efit[i, inband] = jonswap_f(f[inband], *(r.params[p] for p in PARAMETERS))
        if progress is not None:
            progress(i + 1, nt)
    ds = xr.Dataset(coords={"time": spectra["time"].values, "freq": f})
    for p in PARAMETERS:
        ds[p] = ("time", out[p], {"units": _UNITS[p], "long_name": f"fitted JONSWAP {p}"})
        ds[f"{p}_std"] = (
            "time",
            std[p],
            {"units": _UNITS[p], "long_name": f"standard error of {p}"},
        )
    ds["omega_p"] = (
        "time",
        2 * np.pi * out["fp"],
        {"units": "rad s-1", "long_name": "fitted peak angular frequency"},
    )
    ds["r2"] = ("time", gof["r2"], {"long_name": "coefficient of determination of the fit"})
    ds["nrmse"] = ("time", gof["nrmse"], {"long_name": "rms residual / max density"})
    ds["m0_rel_error"] = ("time", gof["m0_rel_error"], {"long_name": "m0_fit / m0_obs - 1"})
    ds["n_bins"] = ("time", n_bins, {"long_name": "finite bins in the band"})
    ds["flag"] = (
        "time",
        flags,
        {"flag_masks": np.array(list(FIT_FLAGS.values())), "flag_meanings": " ".join(FIT_FLAGS)},
    )
    ds["ok"] = ("time", (flags & _FATAL) == 0, {"long_name": "fit usable"})
    ds["efth_fit"] = (
        ("time", "freq"),
        efit,
        {"units": "m2 Hz-1", "long_name": "fitted JONSWAP density"},
    )
    ds.attrs = {
        "band_hz": [float(lo), float(hi)],
        "model": "JONSWAP (estuarywaves.seas.spectra.jonswap)",
        "n_fits": nt,
        "n_ok": int(ds["ok"].sum()),
    }
    for k, v in FIT_FLAGS.items():
        ds.attrs[f"n_{k}"] = int(np.count_nonzero(flags & v))
    if nt and ds.attrs["n_ok"] < nt:
        warnings.warn(
            f"fit_jonswap: {nt - ds.attrs['n_ok']} of {nt} spectra not fitted "
            "acceptably (see 'flag')",
            RuntimeWarning,
            stacklevel=2,
        )
    return ds


@dataclass(frozen=True, eq=False)
class _BandModel:
    """:func:`jonswap_f` normalised on the band's grid ``freq``, sampled at its ``valid``
    bins, and its Jacobian (:func:`jonswap_f_jacobian`), in the form ``curve_fit`` calls."""

    freq: NDArray[np.float64]
    valid: NDArray[np.bool_]

    def __call__(self, _: NDArray[np.float64], *p: float) -> NDArray[np.float64]:
        return jonswap_f(self.freq, *p)[self.valid]

    def jacobian(self, _: NDArray[np.float64], *p: float) -> NDArray[np.float64]:
        return jonswap_f_jacobian(self.freq, *p)[self.valid]


def _check_inputs(f: NDArray[np.float64], e: NDArray[np.float64], weighting: str) -> None:
    """Raise :class:`ValueError` unless ``f`` (Hz) is 1-D, finite, > 0 and strictly
    increasing, ``e`` has its shape, and ``weighting`` is ``"uniform"`` or ``"relative"``."""
    if f.ndim != 1 or e.shape != f.shape:
        raise ValueError(
            f"fit_jonswap_1d: freq and density must be 1-D of equal length, got "
            f"{f.shape} and {e.shape}"
        )
    if f.size < 2 or np.any(~np.isfinite(f)) or np.any(np.diff(f) <= 0) or f[0] <= 0:
        raise ValueError("fit_jonswap_1d: freq must be finite, > 0 and strictly increasing (Hz)")
    if weighting not in ("uniform", "relative"):
        raise ValueError(
            f"fit_jonswap_1d: weighting must be 'uniform' or 'relative', got {weighting!r}"
        )


def _best_fit(
    model: _BandModel,
    fv: NDArray[np.float64],
    ev: NDArray[np.float64],
    sigma: NDArray[np.float64] | None,
    bounds: tuple[NDArray[np.float64], NDArray[np.float64]],
    start: dict[str, float],
    gammas: list[float],
    ss_tot: float,
) -> tuple[tuple[float, NDArray[np.float64], NDArray[np.float64]] | None, str]:
    """Least-squares fits of ``model`` to ``ev`` at ``fv`` (Hz), one per starting ``γ``.

    Each start is ``start`` with its ``γ``, clipped inside ``bounds = (lower, upper)``;
    the fits run in the order of ``gammas`` and stop at the first whose
    ``r² = 1 − Σ res² / ss_tot`` exceeds 0.95.  Returns the fit of the smallest
    weighted sum of squares ``Σ (res/σ)²`` as ``(sum, popt, pcov)`` (``None`` if none
    converged) and the message of the last failure.
    """
    lower, upper = bounds
    best: tuple[float, NDArray[np.float64], NDArray[np.float64]] | None = None
    error = ""
    for g0 in gammas:
        trial = dict(start, gamma=g0)
        x0 = np.clip(
            [trial[p] for p in PARAMETERS],
            lower + 1e-9 * (upper - lower),
            upper - 1e-9 * (upper - lower),
        )
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", optimize.OptimizeWarning)
                popt, pcov = optimize.curve_fit(
                    model,
                    fv,
                    ev,
                    p0=x0,
                    sigma=sigma,
                    bounds=(lower, upper),
                    method="trf",
                    jac=model.jacobian,
                    x_scale="jac",
                    max_nfev=2000,
                )
        except (RuntimeError, ValueError) as exc:
            error = str(exc)
            continue
        resid = ev - model(fv, *popt)
        ss = float(np.sum((resid / (1.0 if sigma is None else sigma)) ** 2))
        if best is None or ss < best[0]:
            best = (ss, popt, pcov)
        if ss_tot > 0 and 1.0 - float(np.sum(resid**2)) / ss_tot > 0.95:
            break
    return best, error


def _judge(
    popt: NDArray[np.float64],
    pcov: NDArray[np.float64],
    res: NDArray[np.float64],
    ev: NDArray[np.float64],
    ss_tot: float,
    m0_obs: float,
    bounds: tuple[NDArray[np.float64], NDArray[np.float64]],
    limits: tuple[float, float],
) -> tuple[int, list[str], float, float, float, NDArray[np.float64]]:
    """The quality of a fit: flag bits, messages, ``r²``, normalised RMSE, the relative
    error of ``m₀`` and the standard errors of the parameters (NaN at a bound).

    ``res`` are the residuals at the valid bins, ``ev`` the densities there (m²/Hz),
    ``m0_obs`` the observed ``m₀`` (m²), ``bounds = (lower, upper)`` of the parameters
    and ``limits = (min_r2, max_m0_error)``.
    """
    lower, upper = bounds
    min_r2, max_m0_error = limits
    flag = 0
    msgs: list[str] = []
    r2 = 1.0 - float(np.sum(res**2)) / ss_tot if ss_tot > 0 else np.nan
    nrmse = float(np.sqrt(np.mean(res**2)) / ev.max())
    m0_fit = (popt[0] / 4.0) ** 2
    m0_rel = float(m0_fit / m0_obs - 1.0) if m0_obs > 0 else np.nan
    if not (r2 >= min_r2):
        flag |= FIT_FLAGS["poor_fit"]
        msgs.append(f"r2 = {r2:.3f} < {min_r2}")
    span = upper - lower
    at_bound = (np.abs(popt - lower) <= 1e-4 * span) | (np.abs(popt - upper) <= 1e-4 * span)
    if at_bound.any():
        flag |= FIT_FLAGS["at_bound"]
        msgs.append(
            "at bound: " + ", ".join(p for p, b in zip(PARAMETERS, at_bound, strict=True) if b)
        )
    if at_bound[:3].any():
        flag |= FIT_FLAGS["shape_at_bound"]
    if not (abs(m0_rel) <= max_m0_error):
        flag |= FIT_FLAGS["m0_mismatch"]
        msgs.append(f"m0 error {m0_rel:+.1%} beyond ±{max_m0_error:.0%}")
    std = np.sqrt(np.abs(np.diag(pcov))) if np.all(np.isfinite(np.diag(pcov))) else None
    if std is None:
        flag |= FIT_FLAGS["no_covariance"]
        std = np.full(5, np.nan)
        msgs.append("covariance not finite")
    std = np.where(at_bound, np.nan, std)
    return flag, msgs, r2, nrmse, m0_rel, std
