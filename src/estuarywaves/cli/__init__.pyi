"""The public names of :mod:`estuarywaves.cli`, loaded on first use."""

from .app import SUBCOMMANDS as SUBCOMMANDS
from .app import build_parser as build_parser
from .app import main as main
