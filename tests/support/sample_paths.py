"""The sample data files shipped with the repository."""

from pathlib import Path

SAMPLE = Path(__file__).resolve().parents[2] / "sample_data"
