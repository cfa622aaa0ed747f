"""Helpers of the tests: sample files they build, tables they read back, examples they load."""
