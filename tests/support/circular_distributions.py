"""A fine uniform grid of directions and the wrapped Cauchy distribution on it."""

import numpy as np

TH = np.linspace(0.0, 2.0 * np.pi, 3600, endpoint=False)  # fine uniform grid (0.1°)


def wrapped_cauchy(theta, rho, mu):
    """Wrapped Cauchy pdf; its moments are c_n = ρⁿ e^{inμ} (closed form)."""
    return (1 - rho**2) / (2 * np.pi * (1 + rho**2 - 2 * rho * np.cos(theta - mu)))
