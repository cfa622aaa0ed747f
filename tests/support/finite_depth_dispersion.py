"""Finite-depth wavenumbers without current by root finding, and relative differences."""

import numpy as np
from scipy.optimize import brentq

G1 = 1.0


def k_no_current(omega, h, g=G1):
    return np.array([brentq(lambda k, w=w: g * k * np.tanh(k * h) - w**2, 1e-12, 1e6,
                            xtol=1e-300, rtol=1e-15) for w in np.atleast_1d(omega)])


def rel(a, b):
    return np.abs(np.asarray(a) / np.asarray(b) - 1.0)
