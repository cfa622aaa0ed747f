"""Options and option parsers shared by the subcommands of the ``estuarywaves`` command line.

``--depth`` (:func:`add_depth_option`, read by :func:`depth_from_args` and
handed to the physics as :func:`physics_depth`), the sea and profile options of
``kernels`` and ``simulate`` (:func:`add_sea_options`, validated by
:func:`sea_options`; :func:`profile_from_args`, :func:`sea_from_args`,
:func:`frame_line`) and the ``--geometry KEY=VALUE`` list of ``read``
(:func:`parse_geometry`).  A bad value is a
:class:`~estuarywaves.runtime.errors.UsageError` naming the option.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

if TYPE_CHECKING:
    from estuarywaves.campaign.predictions import Mapped
    from estuarywaves.campaign.schema import SeaOptions
    from estuarywaves.physics.profiles import Profile

__all__ = ["add_depth_option", "physics_depth", "depth_from_args", "parse_geometry",
           "profile_from_args", "add_sea_options", "sea_options", "sea_from_args", "frame_line"]


def add_depth_option(parser: argparse.ArgumentParser, *, campaign: bool = False,
                     help: str | None = None) -> None:
    """``--depth``: water depth in m or ``deep`` (validated by :mod:`estuarywaves.campaign.schema`).

    On a campaign (``campaign=True``) a number given is the depth of every sea
    state, in place of the measured one (``[site] depth_source = "config"``).
    """
    if help is not None:
        text = help
    elif campaign:
        text = ("water depth in m of every sea state, used in place of the depth measured by "
                "the ADCP or stated in the buoy file, or 'deep' for the deep-water limit "
                "(default: the config's [site] depth and depth_source; without them, the "
                "measured depth)")
    else:
        text = ("water depth in the profile's length unit (m with g = 9.81), or 'deep' "
                "(default: deep water)")
    parser.add_argument("--depth", default=None, metavar="METRES|deep", help=text)


def physics_depth(value: float | str | None) -> float | None:
    """The ``depth`` argument of the physics functions: ``None`` (deep) for ``"deep"``/None."""
    return value if isinstance(value, float) else None


def depth_from_args(args: argparse.Namespace) -> float | str | None:
    """The ``--depth`` option, parsed: a depth in m, ``"deep"`` or ``None``; else a usage error."""
    from estuarywaves.campaign.schema import parse_depth
    from estuarywaves.runtime.errors import UsageError

    try:
        return parse_depth(getattr(args, "depth", None))
    except ValueError as exc:
        raise UsageError(f"option --depth: {exc}") from None


def parse_geometry(items: list[str]) -> dict[str, object]:
    """The ``--geometry KEY=VALUE`` items as keywords of the ADCP readers (numbers as floats)."""
    from estuarywaves.runtime.errors import UsageError

    geometry: dict[str, object] = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or not key:
            raise UsageError(f"option --geometry {item!r}: expected KEY=VALUE")
        try:
            number = float(value)
        except ValueError:
            number = None
        if number is not None and not np.isfinite(number):
            raise UsageError(f"option --geometry {item!r}: expected a finite number")
        geometry[key] = number if number is not None else value
    return geometry


def profile_from_args(args: argparse.Namespace) -> Profile:
    """The current profile of ``--profile`` and its parameters (surface frame)."""
    from estuarywaves.io.profile_file import read_profile_csv
    from estuarywaves.physics import profiles
    from estuarywaves.runtime.errors import UsageError

    if args.profile == "uniform":
        return profiles.uniform()
    if args.profile == "linear":
        return profiles.linear(args.shear)
    if args.profile == "exponential":
        return profiles.exponential(args.alpha, args.beta)
    if args.profile_file is None:
        raise UsageError("option --profile sampled needs --profile-file FILE (CSV of z, U)")
    z, u = read_profile_csv(args.profile_file)
    return profiles.sampled(z, u, surface_frame=True)


def add_sea_options(parser: argparse.ArgumentParser) -> None:
    """The sea, profile and frame options of ``kernels`` and ``simulate``, and ``--depth``."""
    parser.add_argument("--hs", type=float, default=0.14 * 2 * 2,
                        help="significant wave height Hs, > 0 (default: %(default)s, "
                        "ε = 0.14 at ωp = 1, g = 1)")
    parser.add_argument("--omega-p", type=float, default=1.0,
                        help="peak angular frequency, > 0 (default: %(default)s)")
    parser.add_argument("--gamma", type=float, default=3.3,
                        help="JONSWAP peak enhancement, 1-20 (default: %(default)s)")
    parser.add_argument("--g", type=float, default=1.0,
                        help="gravity (default %(default)s: nondimensional as the paper)")
    parser.add_argument("--profile", choices=("uniform", "linear", "exponential", "sampled"),
                        default="exponential", help="current profile (default: %(default)s)")
    parser.add_argument("--alpha", type=float, default=2.5,
                        help="exponential profile α, > 0 (default: %(default)s)")
    parser.add_argument("--beta", type=float, default=0.3,
                        help="exponential profile β (default: %(default)s)")
    parser.add_argument("--shear", type=float, default=0.3,
                        help="linear profile S (default: %(default)s)")
    parser.add_argument("--profile-file", type=Path, default=None,
                        help="CSV of z, U (z <= 0, optional header) for --profile sampled "
                        "(default: none)")
    parser.add_argument("--components", type=int, default=128,
                        help="random-sea components N, 2-2048 (default: %(default)s)")
    parser.add_argument("--surface-current", type=float, default=0.0,
                        help="surface current U(0) along the waves (m/s with g = 9.81; "
                        "negative: opposing); the profile is the current relative to it "
                        "(default: %(default)s)")
    parser.add_argument("--frame", choices=("earth", "surface"), default="surface",
                        help="frame of the JONSWAP spectrum: 'surface' (intrinsic "
                        "frequencies, as a drifter measures them) or 'earth' (absolute "
                        "frequencies of a moored buoy, mapped to the surface frame with the "
                        "Doppler shift on the current U(0) + profile) (default: %(default)s)")
    add_depth_option(parser)


def sea_options(args: argparse.Namespace, **extra: object) -> SeaOptions:
    """Validate the sea options through the schema; a bad one is a usage error."""
    from pydantic import ValidationError

    from estuarywaves.campaign.schema import SeaOptions, format_errors
    from estuarywaves.runtime.errors import UsageError

    names = ("hs", "omega_p", "gamma", "g", "alpha", "beta", "shear", "components",
             "surface_current", "frame")
    values = {n: getattr(args, n) for n in names}
    values.update(extra)
    values["depth"] = getattr(args, "depth", None)
    options = {(n,): "--" + n.replace("_", "-") for n in values}
    try:
        return SeaOptions.model_validate(values)
    except ValidationError as exc:
        msg, _ = format_errors(exc, options=options)
        raise UsageError(msg) from None


def sea_from_args(
    args: argparse.Namespace, profile: Profile | None = None
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Frequency grid, JONSWAP density and equal-energy components of the options' sea.

    With ``--frame earth`` and a ``profile`` (surface frame), the JONSWAP is an
    Earth-frame spectrum: it is mapped to the surface frame on the current
    ``U(0) + profile`` (:func:`estuarywaves.fielddata.frames.intrinsic_spectrum`),
    blocked components left out; a line says what the mapping did.
    """
    from estuarywaves.seas import random_sea, spectra

    om = spectra.omega_grid(args.omega_p, n=max(4001, 32 * args.components))
    dens = spectra.jonswap(om, args.hs, args.omega_p, args.gamma)
    if profile is not None:
        om, dens = _frame_sea(args, profile, om, dens)
    w, energy, _ = random_sea.equal_energy_components(om, dens, args.components)
    return om, dens, w, energy


def _frame_sea(args, profile, om, dens):
    """The options' spectrum in the engine's frame, and one printed line on its frame."""
    from estuarywaves.campaign import predictions
    from estuarywaves.fielddata import frames
    from estuarywaves.runtime.errors import DataError

    u0 = float(args.surface_current)
    frame = args.frame
    earth = frames.earth_current(profile, u0) if frame == "earth" else None
    depth = physics_depth(depth_from_args(args))
    plan = predictions.Plan(args.profile, profile, depth, earth, u0)
    mapped = predictions.map_plan(om, dens, plan, frame, g=args.g)
    if mapped.error:
        raise DataError(f"option --surface-current {u0:g}: {mapped.error}")
    print(frame_line(frame, mapped))
    return mapped.omega, mapped.density


def frame_line(frame: str, mapped: Mapped) -> str:
    """One line on the frame of a spectrum: U(0), the Doppler shift at the peak, blocking."""
    text = (f"frame: {frame}; U(0) = {mapped.u_along:+.3g} along the waves; Doppler shift at "
            f"the peak k_p U(0)/ω_p = {mapped.doppler_peak:+.3g}; peak period intrinsic "
            f"{mapped.tp_intrinsic:.4g}, absolute {mapped.tp_absolute:.4g}; blocked share "
            f"{100 * mapped.blocked_share:.2g}%")
    return text + "".join(f"\nnote: {n}" for n in mapped.notes)
