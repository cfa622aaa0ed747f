"""The surface frame of a current profile: ``U(0) = 0``.

Waves are solved in the frame that moves with the surface current, where
``U(0) = 0``; a profile measured in the bed frame is brought there by the
Galilean shift ``U(z) → U(z) − U(0)`` (the Doppler shift ``k·U(0)`` of the
frequency is removed).  For a horizontal current vector each component is
shifted, ``(u_x, u_y)(z) → (u_x, u_y)(z) − (u_x, u_y)(0)``.
:func:`to_surface_frame` makes the shift, :func:`require_surface_frame` checks
that a profile needs none.
"""

from __future__ import annotations

import numpy as np

from estuarywaves.physics.profiles.analytic import Profile, shifted_to_surface
from estuarywaves.physics.profiles.horizontal import VectorProfile

__all__ = ["to_surface_frame", "require_surface_frame"]


def to_surface_frame(profile: Profile) -> Profile:
    """Shift ``profile`` by a constant so that ``U(0) = 0`` (removes the Doppler shift).

    A :class:`VectorProfile` has each component shifted (its
    :meth:`VectorProfile.to_surface_frame`).
    """
    if isinstance(profile, VectorProfile):
        return profile.to_surface_frame()  # type: ignore[return-value]
    return shifted_to_surface(profile)


def require_surface_frame(profile: Profile, *, rtol: float = 1e-10) -> None:
    """Raise ``ValueError`` unless ``U(0) = 0`` (relative to the profile's velocity scale).

    A :class:`VectorProfile` is checked component by component.  Profiles are
    immutable: a profile that passed is not checked again at the same ``rtol``.
    """
    if isinstance(profile, VectorProfile):
        for part in profile.components:
            require_surface_frame(part, rtol=rtol)
        return
    store = getattr(profile, "__dict__", None)
    key = f"_surface_frame_within_{rtol!r}"
    if store is not None and store.get(key):
        return
    u0 = profile.surface_value
    zz = np.linspace(max(profile.z_min, -50.0), 0.0, 101)
    scale = max(float(np.max(np.abs(profile.U(zz)))), 1e-300)
    if abs(u0) > rtol * scale and abs(u0) > 1e-300:
        raise ValueError(
            f"profile is not in the surface frame: U(0) = {u0:g}, expected 0; "
            "use estuarywaves.physics.profiles.to_surface_frame(profile)"
        )
    if store is not None:
        store[key] = True
