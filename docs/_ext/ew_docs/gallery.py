"""The gallery's run of each example: its quick arguments, and the PNG files it writes.

The examples are command-line scripts that write their figures as PNG files into
an output folder.  sphinx-gallery runs each with the arguments of
:data:`ARGUMENTS` (its quick mode, so that the whole gallery builds in a few
minutes; the full runs are the commands in each example's docstring), its output
folder under ``docs/_build/gallery-output/<example>``, and :func:`png_scraper`
shows the figures written there after each code block.

``ESTUARYWAVES_GALLERY=full`` runs every example with its own defaults instead.
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path
from typing import Any

from sphinx_gallery.scrapers import figure_rst

__all__ = ["ARGUMENTS", "output_folder", "reset_argv", "png_scraper"]

#: Arguments of each example in the gallery (``{output}``: its output folder).
ARGUMENTS: dict[str, list[str]] = {
    "campaign_walkthrough": ["--output", "{output}", "--realisations", "8"],
    "columbia_river_reconstruction": ["--quick", "--output", "{output}"],
    "directional_convergence": ["--quick", "--output", "{output}"],
    "model_currents": ["--quick", "--output", "{output}"],
    "rogue_probability_checks": ["--quick"],
    "short_crested_resolution": ["--quick", "--output", "{output}", "--states", "1"],
    "strong_opposing_current": ["--quick", "--output", "{output}"],
}

_seen: dict[str, set[Path]] = {}


def output_folder(src_file: str | os.PathLike[str]) -> Path:
    """The output folder of the example ``src_file`` during the build."""
    docs = Path(__file__).resolve().parents[2]
    return docs / "_build" / "gallery-output" / Path(src_file).stem


def reset_argv(gallery_conf: dict[str, Any], script_vars: dict[str, Any]) -> list[str]:
    """The command-line arguments of the example (sphinx-gallery's ``reset_argv``)."""
    src = script_vars["src_file"]
    out = output_folder(src)
    shutil.rmtree(out, ignore_errors=True)
    _seen[str(Path(src).resolve())] = set()
    args = ARGUMENTS.get(Path(src).stem, [])
    if os.environ.get("ESTUARYWAVES_GALLERY") == "full":
        args = [a for a in args if a != "--quick"]
        if "--realisations" in args:
            i = args.index("--realisations")
            del args[i:i + 2]
    return [a.format(output=out) for a in args]


def png_scraper(block: Any, block_vars: dict[str, Any], gallery_conf: dict[str, Any]) -> str:
    """The PNG files the example wrote since the last block, as the block's figures."""
    src = str(Path(block_vars["src_file"]).resolve())
    out = output_folder(src)
    seen = _seen.setdefault(src, set())
    new = sorted(p for p in out.rglob("*.png") if p not in seen) if out.is_dir() else []
    images = []
    for png, target in zip(new, block_vars["image_path_iterator"], strict=False):
        shutil.copyfile(png, target)
        seen.add(png)
        images.append(target)
    return figure_rst(images, gallery_conf["src_dir"])
