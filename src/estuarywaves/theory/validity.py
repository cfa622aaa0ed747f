"""Where a second-order result stands with respect to the theory's validity.

Second-order random-sea theory needs moderate steepness (the paper works at
``ε = k_p Hs/2 = 0.14``); pairs with a critical layer are omitted from the
kernels (their entries set to 0); a profile on which no wave mode exists gives
no result.  :func:`validity_flags` states these for one
:class:`~estuarywaves.campaign.shear_effect.ProfileResult`, so that ``simulate``,
``kernels``, ``analyze`` and the Python API report them the same way, in the
output and not only as a warning.
"""

from __future__ import annotations

import math

__all__ = ["STEEPNESS_LIMIT", "PAPER_STEEPNESS", "steepness_flag", "validity_flags"]

#: Bulk steepness ``k_p Hs/2`` above which a result is flagged as outside second-order theory.
STEEPNESS_LIMIT = 0.3
#: The steepness of the paper's cases.
PAPER_STEEPNESS = 0.14


def steepness_flag(steepness: float) -> str:
    """A flag for a bulk steepness ``ε = k_p Hs/2`` outside second-order theory, or ``""``."""
    if not math.isfinite(steepness) or steepness <= STEEPNESS_LIMIT:
        return ""
    if steepness > 0.44:  # Stokes limit of a regular wave (k H/2 ≈ 0.44)
        return (f"steepness {steepness:.3g} exceeds the breaking limit of a regular wave "
                "(0.44): the second-order statistics are meaningless")
    return (f"steepness {steepness:.3g} > {STEEPNESS_LIMIT:g}: outside second-order theory "
            f"(the paper uses {PAPER_STEEPNESS:g})")


def validity_flags(result: object) -> str:
    """Semicolon-separated validity flags of a profile result (``""`` when none apply).

    Parameters
    ----------
    result : ProfileResult
        Uses ``steepness``, ``critical_pairs``, ``critical_energy`` and ``error``.
    """
    flags = []
    error = str(getattr(result, "error", "") or "")
    if error:
        flags.append(f"invalid: {error}")
    s = steepness_flag(float(getattr(result, "steepness", math.nan)))
    if s:
        flags.append(s)
    n = int(getattr(result, "critical_pairs", 0) or 0)
    if n:
        share = float(getattr(result, "critical_energy", 0.0) or 0.0)
        flags.append(f"{n} critical-layer pair(s) omitted from the kernels "
                     f"({100 * share:.2g}% of the pair energy)")
    return "; ".join(flags)
