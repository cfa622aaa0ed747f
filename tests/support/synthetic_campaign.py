"""A synthetic campaign with a known truth, for the coverage of the input intervals.

Sea state ``i`` of campaign ``c`` draws from ``SeedSequence(seed, spawn_key=(c, i))``:
a JONSWAP sea (Hs 1-2.5 m, Tp 6-10 s) on 20 m of water and an exponential
current profile, opposing the waves at ebb and following them at flood, with
a cross-wave component.  The measurement adds what each instrument adds: every
band density times ``χ²_ν/ν``, every ADCP bin's two components ``N(0, σ_b²)``,
the mean wave direction ``N(0, σ_θ²)``, the water depth ``N(0, σ_h²)``, and one
shift of the bins' height per campaign ``N(0, σ_z²)``.  The true effect of a
sea state is that of its noise-free inputs through the same processing.

The ebb − flood interval reads from each sea state's propagation only the moves
of the inputs common to the campaign; :func:`common_only` propagates those alone
(three screenings of the thirteen a sea state needs here), which gives the same
difference and interval at about a quarter of the cost.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from estuarywaves.campaign.config import CampaignConfig
from estuarywaves.campaign.config import replace as config_replace
from estuarywaves.campaign.inputs import SeaStateInput
from estuarywaves.fielddata import pairing
from estuarywaves.fielddata.input_uncertainty import InputUncertainty, UncertaintyDefaults
from estuarywaves.seas import spectra

DEPTH = 20.0
FREQ = np.linspace(0.04, 0.45, 48)
BINS = -np.arange(2.0, 18.0, 1.0)[::-1]


def config(components: int = 16, scale: float = 1.0) -> CampaignConfig:
    """A campaign configuration for the synthetic sea states (zero-shear continuation)."""
    return CampaignConfig(name="synthetic", output=None, seed=0, spectra_files=(),
                          adcp_files=(), methods=("zero_shear",), primary="zero_shear",
                          exact_components=components,
                          uncertainty=UncertaintyDefaults(pairing=False, scale=scale))


def truth(campaign: int, i: int, seed: int = 28) -> SeaStateInput:
    """The noise-free sea state ``i`` of ``campaign`` (even ``i``: ebb, odd: flood)."""
    rng = np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(campaign, i, 0)))
    hs, tp = rng.uniform(1.0, 2.5), rng.uniform(6.0, 10.0)
    omega = 2 * np.pi * FREQ
    density = spectra.jonswap(omega, hs, 2 * np.pi / tp, 3.3)
    phase = "ebb" if i % 2 == 0 else "flood"
    sign = -1.0 if phase == "ebb" else 1.0
    amp, scale = rng.uniform(0.3, 0.9), rng.uniform(2.0, 6.0)
    along = sign * (0.2 + amp * np.exp(BINS / scale))
    cross = 0.3 * along
    wdir = 270.0  # waves going east: along = east, cross = north
    params = spectra.spectral_parameters(omega, density)
    return SeaStateInput(index=i, time=np.datetime64("2020-01-01T00:00") + np.timedelta64(
        30 * i, "m"), phase=phase, omega=omega, density=density, hs=params.hs,
        tp=2 * np.pi / params.omega_peak, fit={}, wave_dir_from=wdir, z=BINS.copy(),
        u=np.asarray(pairing.along_wave_component(along, cross, wdir), dtype=float),
        adcp_file=0, ensemble=i, dt_pair=0.0, depth=DEPTH, depth_source="adcp",
        u_east=along, u_north=cross, frame="surface")


def measured(state: SeaStateInput, campaign: int, defaults: UncertaintyDefaults,
             bin_shift: float, seed: int = 28) -> SeaStateInput:
    """The sea state as the instruments record it (``bin_shift``: the campaign's, m)."""
    rng = np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(campaign, state.index,
                                                                        1)))
    s = defaults.scale
    nu = defaults.spectrum_dof
    chi = rng.chisquare(nu, state.omega.size) / nu
    density = state.density * (1.0 + s * (chi - 1.0))
    ue = state.u_east + s * defaults.velocity_std_m_s * rng.standard_normal(state.z.size)
    un = state.u_north + s * defaults.velocity_std_m_s * rng.standard_normal(state.z.size)
    wdir = state.wave_dir_from + s * defaults.direction_deg * rng.standard_normal()
    depth = state.depth + s * defaults.depth_m["adcp"] * rng.standard_normal()
    u = np.asarray(pairing.along_wave_component(ue, un, wdir), dtype=float)
    return replace(state, density=density, u_east=ue, u_north=un, u=u, wave_dir_from=wdir,
                   depth=depth, z=state.z + s * bin_shift)


def uncertainty_of(state: SeaStateInput, defaults: UncertaintyDefaults) -> InputUncertainty:
    """The input uncertainty the toolkit is told (the defaults, as for a file without any)."""
    return InputUncertainty(np.full(state.omega.size, defaults.spectrum_dof),
                            np.full(state.z.size, defaults.velocity_std_m_s),
                            defaults.bin_depth_m, defaults.depth_m["adcp"],
                            defaults.direction_deg, np.zeros(state.z.size),
                            {"spectrum": "default"}, defaults.scale)


def campaign(c: int, n: int, cfg: CampaignConfig, seed: int = 28):
    """``(truths, measured states)`` of synthetic campaign ``c`` with ``n`` sea states."""
    d = cfg.uncertainty
    rng = np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(c, 10**6)))
    shift = d.bin_depth_m * rng.standard_normal()
    truths = [truth(c, i, seed) for i in range(n)]
    return truths, [measured(t, c, d, shift, seed) for t in truths]


def common_only(cfg: CampaignConfig,
                unc: InputUncertainty) -> tuple[CampaignConfig, InputUncertainty]:
    """``(cfg, unc)`` that propagate only the inputs common to the campaign.

    No draws of the spectrum, and no ADCP noise, direction or pairing error: the
    propagation then holds the effects and the moves of the bins' height and of
    the depth, the same as the full propagation's (a test checks it), and nothing
    of the independent inputs, which the ebb − flood interval does not read.
    """
    quiet = replace(unc, velocity_std=np.zeros_like(unc.velocity_std), direction_deg=0.0,
                    pairing_shift=np.zeros_like(unc.pairing_shift))
    return config_replace(cfg, uncertainty_draws=0), quiet
