"""Depths of a densely sampled current profile: 0 to -8 in steps of 0.05."""

import numpy as np

Z_SAMPLES = np.arange(0.0, -8.0 - 1e-9, -0.05)
