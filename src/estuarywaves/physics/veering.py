r"""How a current that turns with depth meets the waves: the veering report.

Conventions (``docs/vector_currents.md``): ``+x`` east, ``+y`` north, every
direction in radians counter-clockwise from ``+x`` and "towards" (the waves'
propagation direction ``θ_wave``, the direction the current goes to).

The peak wave of angular frequency ``ω_p`` feels the shear through the
first-order Doppler weight of Kirby & Chen (1989), as in
:func:`estuarywaves.physics.profiles.weighted_shear`:

.. math::

    w(z) = \frac{\sinh 2k(z + h)}{\sinh 2kh} \quad (e^{2kz} \text{ in deep water}),
    \qquad \int_{-h}^{0} w\,dz = \frac{\tanh kh}{2k},

with ``k`` the still-water wavenumber of ``ω_p`` on the same depth (the
wavenumber the weak-shear estimate :func:`estuarywaves.physics.profiles.weak_shear_delta_omega`
starts from).  The report gives

* the *effective depth* ``z_e = ∫ z w dz / ∫ w dz``
  ``= [h/\sinh 2kh − 1/(2k)] / \tanh kh`` (``−1/(2k)`` in deep water,
  ``−h/3`` as ``kh → 0``);
* the *weighted shear* vector, the weighted mean of ``U'``,

  .. math::

      \mathbf{S} = \frac{\int_{-h}^{0} \mathbf{U}'(z)\, w(z)\, dz}{\int_{-h}^{0} w\, dz}
      \quad (\text{1/s}),

  one :func:`~estuarywaves.physics.profiles.weighted_shear` per component (for
  ``U = S z`` it is ``S`` exactly), its direction, its components along the
  waves (``S·e_θ``; positive is opposing shear) and across them
  (``S·e_{θ+π/2}``), and the angle from ``θ_wave`` to it, in (−π, π];
* the *current difference* ``ΔU = U(0) − U(z_e)`` and its direction;
* the *total veering*: the angle through which the current (Earth frame)
  turns from the deepest to the shallowest sample, counter-clockwise positive,
  accumulated along the profile (so it may exceed π).

Directions of a zero vector are NaN.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from estuarywaves.physics import profiles
from estuarywaves.physics.profiles import Profile, VectorProfile
from estuarywaves.physics.still_water import no_current_wavenumber
from estuarywaves.physics.water_column import check_depth

__all__ = [
    "VeeringReport",
    "veering",
    "effective_depth",
    "weight_integral",
    "weighted_shear_vector",
    "sample_range",
    "total_veering",
    "wrap_angle",
    "compass_to",
]

#: Levels per profile on which the total veering is accumulated (plus the samples).
_VEERING_LEVELS = 2001


def wrap_angle(angle: ArrayLike) -> NDArray[np.float64]:
    """Angle(s) wrapped to (−π, π] (radians)."""
    a = np.asarray(angle, dtype=float)
    return np.arctan2(np.sin(a), np.cos(a))


def compass_to(theta: ArrayLike) -> NDArray[np.float64]:
    """Engine direction (radians counter-clockwise from east) as degrees clockwise from north.

    ``(90° − deg(θ)) mod 360``: the "going to" compass direction of ADCP
    currents (waves: add 180° for the "coming from" direction of buoys).
    """
    return np.mod(90.0 - np.rad2deg(np.asarray(theta, dtype=float)), 360.0)


def _direction(v: NDArray[np.float64]) -> float:
    if not np.all(np.isfinite(v)) or np.hypot(v[0], v[1]) == 0.0:
        return float("nan")
    return float(np.arctan2(v[1], v[0]))


def weight_integral(k: ArrayLike, depth: float | None = None) -> NDArray[np.float64]:
    """``∫_{−h}^0 w dz = tanh(kh)/(2k)`` (``1/(2k)`` in deep water), m."""
    k = np.asarray(k, dtype=float)
    tanh = 1.0 if depth is None else np.tanh(k * float(depth))
    return tanh / (2.0 * k)


def effective_depth(k: ArrayLike, depth: float | None = None) -> NDArray[np.float64]:
    """Effective depth of the Doppler weight, ``z_e = ∫ z w dz / ∫ w dz`` (m, < 0).

    ``z_e = [h/\\sinh 2kh − 1/(2k)] / \\tanh kh`` on depth ``h``, written as
    ``2h e^{−2kh}/(1 − e^{−4kh})`` for ``h/\\sinh 2kh``; ``−1/(2k)`` in deep water.

    Parameters
    ----------
    k : array_like
        Wavenumbers, 1/m (> 0).
    depth : float or None
        Water depth ``h``, m; ``None`` for deep water.
    """
    k = np.asarray(k, dtype=float)
    if np.any(~(k > 0)):
        raise ValueError("effective_depth: k must be > 0")
    if depth is None:
        return -0.5 / k
    h = float(depth)
    x = 2.0 * k * h
    h_over_sinh = -2.0 * h * np.exp(-x) / np.expm1(-2.0 * x)
    return (h_over_sinh - 0.5 / k) / np.tanh(k * h)


def weighted_shear_vector(
    k: ArrayLike, profile: Profile | VectorProfile, depth: float | None = None
) -> NDArray[np.float64]:
    """``∫ U'(z) w(z) dz`` for each component (m/s): shape ``k.shape + (2,)``.

    :func:`estuarywaves.physics.profiles.weighted_shear` of ``u_x`` and of ``u_y``; a
    scalar profile is the current along ``+x``.
    """
    vec = profiles.as_vector(profile)
    return np.stack([profiles.weighted_shear(k, p, depth=depth) for p in vec.components], axis=-1)


def sample_range(profile: Profile | VectorProfile) -> tuple[float, float]:
    """``(deepest, shallowest)`` sample level over both components (NaN, NaN if none).

    The samples are those of every sampled profile in the components (see
    :func:`estuarywaves.physics.profiles.profile_tree`), in the continued profile's
    coordinates (a ``shifted`` continuation has its shallowest sample at 0).
    """
    levels: list[float] = []
    for comp in profiles.as_vector(profile).components:
        for p in profiles.profile_tree(comp):
            zs = getattr(p, "z", None)
            if isinstance(zs, np.ndarray) and zs.size:
                levels.extend([float(np.min(zs)), float(np.max(zs))])
    if not levels:
        return float("nan"), float("nan")
    return min(levels), max(levels)


def total_veering(
    profile: Profile | VectorProfile,
    z_bottom: float,
    z_top: float,
    *,
    surface_current: ArrayLike | None = None,
) -> float:
    """Angle through which the current turns from ``z_bottom`` up to ``z_top`` (radians).

    The direction ``atan2(u_y, u_x)`` of ``U(z) + surface_current`` is
    unwrapped on 2001 levels between the two (plus the profile's
    :func:`~estuarywaves.physics.profiles.breakpoints`), so a current that turns by
    more than π is followed; counter-clockwise (seen from above) going up is
    positive.  NaN where the speed vanishes at one of the levels (the
    direction is undefined there).

    Parameters
    ----------
    profile : Profile or VectorProfile
        The current; a surface-frame profile needs ``surface_current`` for
        the directions of the current itself.
    z_bottom, z_top : float
        Levels, m (``z_bottom < z_top``).
    surface_current : array_like, shape (2,), optional
        Constant added to ``U`` (e.g. :attr:`VectorExtrapolation.surface_current`).
    """
    vec = profiles.as_vector(profile)
    zb, zt = float(z_bottom), float(z_top)
    if not (np.isfinite(zb) and np.isfinite(zt)) or not zb < zt:
        raise ValueError(
            f"total_veering: need finite z_bottom < z_top, got {z_bottom!r}, {z_top!r}"
        )
    br = np.concatenate([profiles.breakpoints(c) for c in vec.components])
    zz = np.unique(np.concatenate([np.linspace(zb, zt, _VEERING_LEVELS),
                                   br[(br > zb) & (br < zt)]]))
    u = vec.U(zz)
    if surface_current is not None:
        u = u + np.asarray(surface_current, dtype=float)
    if np.any(np.hypot(u[:, 0], u[:, 1]) == 0.0):
        return float("nan")
    ang = np.unwrap(np.arctan2(u[:, 1], u[:, 0]))
    return float(ang[-1] - ang[0])


@dataclass(frozen=True)
class VeeringReport:
    """Directions of the current's shear against the peak wave (radians from ``+x``, CCW).

    Attributes
    ----------
    omega_p : float
        Peak angular frequency, rad/s.
    k : float
        Still-water wavenumber of ``omega_p`` on ``depth``, 1/m.
    depth : float or None
        Water depth, m (None: deep water).
    z_effective : float
        Effective depth ``z_e`` of the peak wave, m (< 0).
    shear : ndarray, shape (2,)
        Weighted mean shear vector ``S`` (x, y), 1/s.
    shear_direction : float
        Direction of ``S``, (−π, π].
    shear_along, shear_cross : float
        ``S·e_θ`` (positive: opposing shear) and ``S·e_{θ+π/2}``, 1/s.
    theta_wave : float
        Mean wave direction (travelling towards), as given.
    shear_wave_angle : float
        ``shear_direction − theta_wave`` wrapped to (−π, π].
    current_difference : ndarray, shape (2,)
        ``U(0) − U(z_e)``, m/s.
    current_difference_direction : float
        Its direction, (−π, π].
    z_range : tuple of float
        ``(z_bottom, z_top)`` of the total veering, m (NaN, NaN when unknown).
    veering_total : float
        Turn of the current from ``z_bottom`` to ``z_top`` (CCW positive),
        radians; NaN when ``z_range`` is unknown.
    """

    omega_p: float
    k: float
    depth: float | None
    z_effective: float
    shear: NDArray[np.float64]
    shear_direction: float
    shear_along: float
    shear_cross: float
    theta_wave: float
    shear_wave_angle: float
    current_difference: NDArray[np.float64]
    current_difference_direction: float
    z_range: tuple[float, float]
    veering_total: float

    def as_dict(self) -> dict[str, float | None]:
        """Flat dictionary of scalars (vectors split into ``_x`` and ``_y``), for tables."""
        d = asdict(self)
        out: dict[str, float | None] = {}
        for key, val in d.items():
            if key in ("shear", "current_difference"):
                out[f"{key}_x"], out[f"{key}_y"] = float(val[0]), float(val[1])
            elif key == "z_range":
                out["z_bottom"], out["z_top"] = float(val[0]), float(val[1])
            else:
                out[key] = val
        return out


def veering(
    profile: Profile | VectorProfile,
    omega_p: float,
    theta_wave: float,
    depth: float | None = None,
    g: float = 9.81,
    *,
    surface_current: ArrayLike | None = None,
    z_range: tuple[float, float] | None = None,
) -> VeeringReport:
    """Report the shear of a (veering) current at the peak wave's effective depth.

    Parameters
    ----------
    profile : VectorProfile or Profile
        The current (a scalar profile is the current along ``+x``).  Shear
        and current difference do not depend on the frame; the total veering
        is that of ``U + surface_current``.
    omega_p : float
        Peak angular frequency, rad/s (> 0).
    theta_wave : float
        Mean wave direction, travelling towards, radians counter-clockwise
        from ``+x`` (east).
    depth : float or None
        Water depth ``h``, m; ``None`` for deep water.
    g : float
        Gravitational acceleration, m/s².
    surface_current : array_like, shape (2,), optional
        Current removed by the surface frame, added back for the total veering.
    z_range : (float, float), optional
        ``(z_bottom, z_top)`` of the total veering; default the deepest and
        shallowest sample (:func:`sample_range`); NaN veering for a profile
        without samples and no ``z_range``.

    Returns
    -------
    VeeringReport
        See the module docstring for the definitions.
    """
    om = float(omega_p)
    if not (np.isfinite(om) and om > 0):
        raise ValueError(f"veering: omega_p must be finite and > 0, got {omega_p!r}")
    th = float(theta_wave)
    if not np.isfinite(th):
        raise ValueError(f"veering: theta_wave must be finite, got {theta_wave!r}")
    depth = check_depth(depth)
    vec = profiles.as_vector(profile)
    k = float(no_current_wavenumber(om, g, depth))
    ze = float(effective_depth(k, depth))
    shear = weighted_shear_vector(k, vec, depth) / float(weight_integral(k, depth))
    e_th = np.array([np.cos(th), np.sin(th)])
    e_cross = np.array([-np.sin(th), np.cos(th)])
    s_dir = _direction(shear)
    diff = vec.U(np.array(0.0)) - vec.U(np.array(ze))
    zr = sample_range(vec) if z_range is None else (float(z_range[0]), float(z_range[1]))
    turn = (
        total_veering(vec, zr[0], zr[1], surface_current=surface_current)
        if np.all(np.isfinite(zr)) and zr[0] < zr[1]
        else float("nan")
    )
    return VeeringReport(
        omega_p=om,
        k=k,
        depth=None if depth is None else float(depth),
        z_effective=ze,
        shear=shear,
        shear_direction=s_dir,
        shear_along=float(shear @ e_th),
        shear_cross=float(shear @ e_cross),
        theta_wave=th,
        shear_wave_angle=float(wrap_angle(s_dir - th)) if np.isfinite(s_dir) else float("nan"),
        current_difference=diff,
        current_difference_direction=_direction(diff),
        z_range=zr,
        veering_total=turn,
    )
