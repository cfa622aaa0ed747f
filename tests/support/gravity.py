"""Gravitational acceleration (m/s²) of the dimensional cases."""

G = 9.81
