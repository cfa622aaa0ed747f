"""A current profile from a small CSV file: two columns ``z`` (m, ≤ 0) and ``U`` (m/s).

The first line may be a header (any text that is not two numbers); lines
starting with ``#`` and blank lines are ignored; fields are separated by
commas (or whitespace).  Every problem is reported with the file, the line
and what was expected.
"""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from estuarywaves.runtime.errors import DataError

__all__ = ["read_profile_csv", "MIN_SAMPLES"]

#: Fewest samples a sampled profile needs.
MIN_SAMPLES = 4


def _fields(text: str) -> list[str]:
    if "," in text:
        return [f.strip() for f in next(csv.reader([text]))]
    return text.split()


def read_profile_csv(path: str | Path) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Read ``z, U`` samples, sorted by increasing ``z``.

    Returns
    -------
    z, u : ndarray
        Depths (m, ≤ 0, strictly increasing) and currents (m/s).

    Raises
    ------
    DataError
        Missing or unreadable file, a directory, fewer than two columns, text
        or NaN in a field, ``z > 0``, repeated depths, fewer than
        :data:`MIN_SAMPLES` rows; the message names the file and line.
    """
    path = Path(path)
    if path.is_dir():
        raise DataError(f"{path}: is a directory, expected a CSV file of z, U")
    if not path.is_file():
        raise DataError(f"{path}: no such file (expected a CSV file of z, U)")
    try:
        text = path.read_bytes().decode("utf-8-sig")
    except UnicodeDecodeError:
        raise DataError(f"{path}: not UTF-8 text; expected a CSV file of z, U") from None
    except OSError as exc:
        raise DataError(f"{path}: cannot be read ({exc.strerror})") from None
    z, u = [], []
    first = True
    for n, line in enumerate(text.splitlines(), start=1):
        s = line.strip()
        if not s or s.startswith("#"):
            continue
        fields = _fields(s)
        try:
            values = [float(f) for f in fields[:2]]
        except ValueError:
            if first:  # a header line
                first = False
                continue
            raise DataError(f"{path}, line {n}: expected two numbers z, U, got {s!r}") from None
        first = False
        if len(fields) < 2:
            raise DataError(f"{path}, line {n}: expected two columns z, U, got one ({s!r})")
        if not all(math.isfinite(v) for v in values):
            raise DataError(f"{path}, line {n}: z and U must be finite numbers, got {s!r}")
        if values[0] > 0:
            raise DataError(f"{path}, line {n}: z = {values[0]:g} m is above the surface; "
                            "expected z <= 0 (upward, 0 at the still surface)")
        z.append(values[0])
        u.append(values[1])
    if len(z) < MIN_SAMPLES:
        raise DataError(f"{path}: {len(z)} sample(s) of z, U; a profile needs at least "
                        f"{MIN_SAMPLES}")
    za, ua = np.asarray(z), np.asarray(u)
    order = np.argsort(za, kind="stable")
    za, ua = za[order], ua[order]
    if np.any(np.diff(za) == 0):
        dup = float(za[np.flatnonzero(np.diff(za) == 0)[0]])
        raise DataError(f"{path}: depth z = {dup:g} m appears twice; expected distinct depths")
    return za, ua
