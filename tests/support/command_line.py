"""Running the ``estuarywaves`` command line and checking its one-line errors.

:func:`run_cli` runs ``main(argv)`` in this process with its output captured,
:func:`run_cli_process` runs ``python -m estuarywaves.cli`` as a subprocess and
:func:`assert_clean_error` checks an exit status and the one error line;
:func:`campaign_toml` writes a campaign's TOML file and :func:`bad_files` the input
files, most of them bad, of the error cases.
"""

from __future__ import annotations

import contextlib
import gzip
import os
import subprocess
import sys
from dataclasses import dataclass
from io import StringIO
from pathlib import Path

import numpy as np

from estuarywaves.cli.app import main

ROOT = Path(__file__).resolve().parents[2]
SAMPLE = ROOT / "sample_data"
CDIP = SAMPLE / "cdip.036.c1.20200210.180000_first10days.nc"
CMAR = SAMPLE / "2019-01-17_Long_Beach.txt"
GEOMETRY = 'geometry = { instrument_height = 0.5, first_bin_range = 1.0, bin_size = 1.0 }'


@dataclass
class Completed:
    """The exit status and the text a command printed on stdout and stderr."""

    returncode: int
    stdout: str
    stderr: str


def run_cli(*args: object) -> Completed:
    """``estuarywaves ARGS`` through ``main(argv)`` in this process, its output captured."""
    out, err = StringIO(), StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            status = main([str(a) for a in args])
        except SystemExit as exc:
            code = exc.code
            status = code if isinstance(code, int) else (0 if code is None else 1)
    return Completed(int(status), out.getvalue(), err.getvalue())


def run_cli_process(*args: object, timeout: float = 300) -> subprocess.CompletedProcess:
    """``python -m estuarywaves.cli ARGS`` as a subprocess."""
    env = dict(os.environ, PYTHONPATH=str(ROOT / "src"))
    return subprocess.run(
        [sys.executable, "-m", "estuarywaves.cli", *map(str, args)],
        capture_output=True, text=True, env=env, cwd=ROOT, timeout=timeout,
    )


def assert_clean_error(res: Completed | subprocess.CompletedProcess, status: int,
                       *needles: str) -> str:
    """Check the exit status, that no traceback is printed and that stderr has one error
    line holding every needle; return that line."""
    err = res.stderr
    assert res.returncode == status, (res.returncode, err[-2000:])
    assert "Traceback" not in err and "Traceback" not in res.stdout, err[-2000:]
    lines = [ln for ln in err.splitlines() if ": error: " in ln]
    assert len(lines) == 1, err
    for n in needles:
        assert n in lines[0], (n, lines[0])
    return lines[0]


def campaign_toml(tmp: Path, *, spectra: Path = CDIP, adcp: Path = CMAR, geometry: str = GEOMETRY,
                  extra_spectra: str = 'time_offset = "-390days"',
                  simulation: str = "realisations = 2\nmax_ensembles = 1",
                  run: str = "workers = 1", name: str = "c.toml") -> Path:
    """A campaign TOML file in folder ``tmp`` of the given sections, its path."""
    text = f"""
[campaign]
name = "t"
output = "out"
[spectra]
files = ["{spectra}"]
{extra_spectra}
[adcp]
files = ["{adcp}"]
timezone = "UTC-04:00"
{geometry}
[simulation]
{simulation}
[run]
{run}
"""
    path = tmp / name
    path.write_text(text)
    return path


def bad_files(d: Path) -> dict[str, Path]:
    """Input files, most of them bad, written into folder ``d``, by name."""
    out = {}
    out["empty"] = d / "empty.csv"
    out["empty"].write_bytes(b"")
    out["garbage"] = d / "garbage.dat"
    out["garbage"].write_bytes(bytes(range(256)) * 8)
    out["truncated"] = d / "truncated.nc"
    out["truncated"].write_bytes(CDIP.read_bytes()[:3000])
    out["gz_truncated"] = d / "trunc.txt.gz"
    out["gz_truncated"].write_bytes(gzip.compress(b"#YY MM DD hh mm .0200\n" * 50)[:40])
    f = np.round(np.arange(0.05, 0.30001, 0.01), 4)
    e = np.exp(-((f - 0.1) / 0.03) ** 2)
    rows = [f"2020-01-01T00:00:00Z,{fi:.4f},{ei:.6g}" for fi, ei in zip(f, e, strict=True)]
    rows_nan = list(rows)
    for i in (6, 7, 8):  # three bins on the flank of the peak: missing
        rows_nan[i] = rows_nan[i].rsplit(",", 1)[0] + ","
    out["nan_bins"] = d / "nan_bins.csv"
    out["nan_bins"].write_text("time,frequency,density\n" + "\n".join(rows_nan) + "\n")
    out["all_nan"] = d / "all_nan.csv"
    out["all_nan"].write_text("time,frequency,density\n"
                              + "\n".join(r.rsplit(",", 1)[0] + "," for r in rows) + "\n")
    out["bom"] = d / "bom.csv"
    out["bom"].write_bytes(b"\xef\xbb\xbf" + ("time,frequency,density\n"
                                              + "\n".join(rows) + "\n").encode())
    out["full"] = d / "full.csv"
    out["full"].write_text("time,frequency,density\n" + "\n".join(rows) + "\n")
    z = np.linspace(-20.0, 0.0, 11)
    u = 0.3 * (np.exp(z / 4.0) - 1.0)
    out["profile_header"] = d / "profile_header.csv"
    out["profile_header"].write_text("z_m,u_m_s\n" + "\n".join(
        f"{a:g},{b:.6g}" for a, b in zip(z, u, strict=True)) + "\n")
    out["profile_one_column"] = d / "one.csv"
    out["profile_one_column"].write_text("\n".join(f"{a:g}" for a in z) + "\n")
    out["profile_nan"] = d / "nan.csv"
    out["profile_nan"].write_text("-3,0.1\n-2,nan\n-1,0.0\n0,0\n-4,0.2\n")
    out["profile_above"] = d / "above.csv"
    out["profile_above"].write_text("-3,0.1\n-2,0.05\n-1,0.0\n2,0\n")
    out["latin1"] = d / "latin1.toml"
    out["latin1"].write_bytes(b'[campaign]\nname = "Bah\xeda"\n')
    out["a_file"] = d / "a_file"
    out["a_file"].write_text("x")
    out["dir"] = d / "folder"
    out["dir"].mkdir()
    return out
