"""The options shared by the commands: the sea's components and the frame options."""

from __future__ import annotations

import numpy as np
import pytest

from support.command_line import assert_clean_error, run_cli


def test_many_components_refine_the_grid_instead_of_failing() -> None:
    import argparse

    from estuarywaves.cli.options import sea_from_args

    args = argparse.Namespace(omega_p=1.0, hs=0.56, gamma=3.3, components=1000)
    _, _, w, energy = sea_from_args(args)
    assert w.size == 1000 and np.all(np.diff(w) > 0)
    assert np.allclose(energy, energy[0])


@pytest.mark.parametrize(
    ("args", "status", "needle"),
    [
        (("kernels", "--frame", "moored"), 2, "--frame"),
        (("simulate", "--surface-current", "nan"), 2, "option --surface-current"),
        (("kernels", "--g", "9.81", "--omega-p", "0.785", "--profile", "uniform",
          "--surface-current", "-40", "--frame", "earth", "--components", "16"), 1,
         "option --surface-current -40: only"),
    ],
)
def test_frame_options(args, status, needle) -> None:
    """A bad frame is a usage error; a sea blocked whole by the current a data error."""
    assert_clean_error(run_cli(*args), status, needle)
