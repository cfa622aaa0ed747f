"""Helpers shared by the figure modules: rendering and atomic saving."""

from __future__ import annotations

import io
import os
from pathlib import Path
from typing import TYPE_CHECKING

from estuarywaves.runtime.atomic import atomic_write_bytes

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["figure_png_bytes", "save_figure", "atomic_write_bytes"]


def figure_png_bytes(fig: Figure, dpi: int = 120) -> bytes:
    """Render ``fig`` as PNG bytes."""
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi, bbox_inches="tight")
    return buf.getvalue()


def save_figure(fig: Figure, path: str | os.PathLike[str], dpi: int = 120) -> Path:
    """Save ``fig`` as PNG at ``path`` atomically (see :func:`atomic_write_bytes`)."""
    return atomic_write_bytes(path, figure_png_bytes(fig, dpi=dpi))
