"""FINUFFT plans at a tolerance the installed library can reach.

FINUFFT bounds the relative error it can achieve by the round-off of the
transform ("cond#-limited"): for a type-1 transform of ``N`` modes about
``N · 7.8e-17`` in double precision, for a type-3 transform a floor set by the
product of the frequency and time spans.  Releases before 2.6 accepted a
smaller tolerance with a warning (status 1, "performed as accurately as it
can"); 2.6 and later raise ``RuntimeError("FINUFFT eps tolerance too small to
achieve")`` and print the floor on the C library's standard error.

:func:`reachable_plan` asks for the requested tolerance and, when the library
refuses it (by either of the two behaviours), asks again at the floor it
reports (read from its standard error; doubled where no number can be read),
until the library accepts.  The tolerance the plan was made with is returned,
so that the synthesis states the error bound it implies; a tolerance is never
silently lowered below what the library can do, and never raised above
:data:`LARGEST_TOLERANCE`.
"""

from __future__ import annotations

import contextlib
import os
import re
import sys
import tempfile
import warnings

import numpy as np
from numpy.typing import NDArray

__all__ = ["LARGEST_TOLERANCE", "TOLERANCE_MARGIN", "reachable_plan", "refused"]

#: Largest tolerance a refused request may be raised to; above it the plan fails.
LARGEST_TOLERANCE = 1e-9
#: Factor above the library's reported floor at which the request is repeated.
TOLERANCE_MARGIN = 1.05

_REPORTED_FLOOR = re.compile(r"achievable error\s*([0-9]*\.?[0-9]+(?:[eE][-+]?[0-9]+)?)")


def refused(message: str) -> bool:
    """Whether a FINUFFT error or warning message is its "tolerance too small" refusal."""
    return "tolerance too small" in message.lower()


@contextlib.contextmanager
def _captured_stderr():
    """The C library's standard error (file descriptor 2) of the block, as ``list[str]``.

    Text written by Python is flushed first and is not captured; where the
    descriptor cannot be redirected nothing is captured.
    """
    out: list[str] = []
    try:
        sys.stderr.flush()
        saved = os.dup(2)
    except (OSError, AttributeError, ValueError):
        yield out
        return
    with tempfile.TemporaryFile(mode="w+b") as tmp:
        os.dup2(tmp.fileno(), 2)
        try:
            yield out
        finally:
            os.dup2(saved, 2)
            os.close(saved)
            tmp.seek(0)
            out.append(tmp.read().decode("utf-8", "replace"))


def _try_plan(nufft_type: int, modes, eps: float, x: NDArray, s: NDArray | None):
    """``(plan, None)`` or ``(None, reported floor or nan)`` when the library refuses ``eps``."""
    import finufft

    with _captured_stderr() as text, warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            plan = finufft.Plan(nufft_type, modes, eps=eps, isign=-1, nthreads=1)
            if s is None:
                plan.setpts(x)
            else:
                plan.setpts(x, s=s)
            failure = None
        except RuntimeError as exc:
            if not refused(str(exc)):
                raise
            plan, failure = None, exc
    printed = "".join(text)
    others = [w for w in caught if not refused(str(w.message))]
    for w in others:
        warnings.warn_explicit(w.message, w.category, w.filename, w.lineno)
    if failure is None and len(others) == len(caught):
        if printed:
            sys.stderr.write(printed)
        return plan, None
    match = _REPORTED_FLOOR.search(printed)
    return None, float(match.group(1)) if match else float("nan")


def reachable_plan(
    nufft_type: int,
    modes,
    tol: float,
    x: NDArray[np.float64],
    s: NDArray[np.float64] | None = None,
):
    """A FINUFFT plan with its points set, at ``tol`` or at the library's floor above it.

    Parameters
    ----------
    nufft_type : {1, 3}
        Transform type.
    modes : tuple of int or int
        Number of modes ``(N,)`` (type 1) or the dimension, 1 (type 3).
    tol : float
        Requested relative tolerance.
    x : ndarray, shape (M,)
        Non-uniform points (type 1, in ``[−π, π)``) or source frequencies (type 3).
    s : ndarray, shape (Nt,), optional
        Target points of a type-3 transform.

    Returns
    -------
    plan : finufft.Plan
        ``isign = −1``, one thread.
    used : float
        The tolerance the plan was made with, ``>= tol``; the transform's
        error is bounded by about ``used · Σ|strengths|``.

    Raises
    ------
    RuntimeError
        If the library refuses every tolerance up to :data:`LARGEST_TOLERANCE`.
    """
    eps = float(tol)
    while True:
        plan, floor = _try_plan(nufft_type, modes, eps, x, s)
        if plan is not None:
            return plan, eps
        nxt = TOLERANCE_MARGIN * floor if np.isfinite(floor) and floor > eps else 2.0 * eps
        if nxt > LARGEST_TOLERANCE:
            raise RuntimeError(
                f"FINUFFT refuses every tolerance from {tol:.3g} to {LARGEST_TOLERANCE:.0e} for "
                f"a type-{nufft_type} transform of {modes} modes on {np.size(x)} points"
            )
        eps = nxt
