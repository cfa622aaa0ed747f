"""Independent reference implementations for the tests; they never import estuarywaves."""
