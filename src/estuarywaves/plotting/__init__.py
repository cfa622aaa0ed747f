"""Figures (matplotlib, object-oriented API, no global state); physics modules never import this.

Every ``plot_*`` function returns a :class:`matplotlib.figure.Figure`; use
:func:`save_figure` to write it atomically.
"""

from estuarywaves.plotting.common import figure_png_bytes, save_figure
from estuarywaves.plotting.profiles import plot_profiles_and_dispersion

__all__ = ["figure_png_bytes", "save_figure", "plot_profiles_and_dispersion"]
