"""What the command line shows: one-line errors and warnings, progress, help with defaults.

* :func:`run_guarded` runs a subcommand and turns the package's errors
  (every :class:`~estuarywaves.runtime.errors.EstuaryWavesError`) into one line
  on stderr and an exit status: 2 for usage errors, 1 for data, configuration
  and runtime errors, 130 for an interrupt.  With ``debug`` the traceback is
  printed first.
* :func:`user_warnings` shows each warning as one line ``warning: ...``
  (without Python's file and source-line echo) and keeps them, so a command
  can record them in its notes and provenance.
* :class:`HelpFormatter` shows every option's default in ``--help``.
"""

from __future__ import annotations

import argparse
import contextlib
import sys
import traceback
import warnings
from collections.abc import Callable, Iterator
from typing import TextIO

from estuarywaves.campaign.warning_summary import group_warnings
from estuarywaves.runtime.errors import EstuaryWavesError, EstuaryWavesWarning, UsageError

__all__ = [
    "Builder",
    "Runner",
    "WarningLog",
    "user_warnings",
    "run_guarded",
    "HelpFormatter",
    "EXIT_INTERRUPTED",
]

#: Exit status after Ctrl-C (128 + SIGINT).
EXIT_INTERRUPTED = 130

class WarningLog:
    """Warnings shown during a command: the first of each kind as it comes, then a count.

    A warning is shown as it is raised when it says something of a kind not
    yet shown (:func:`estuarywaves.campaign.warning_summary.group_warnings`: its
    clauses without their numbers); at the end :meth:`repeats` gives one line
    per kind that was raised more than once, with the count, the worst case
    and its sea state.

    Attributes
    ----------
    messages : list of str
        Every distinct warning text, in order.
    """

    def __init__(self, stream: TextIO | None = None) -> None:
        self.stream = stream
        self.messages: list[str] = []
        self._kinds: set[str] = set()

    def show(self, message: Warning | str, category: type[Warning], filename: str, lineno: int,
             file: TextIO | None = None, line: str | None = None) -> None:
        """Replacement for :func:`warnings.showwarning`."""
        text = " ".join(str(message).split())
        if text in self.messages:
            return
        self.messages.append(text)
        kinds = {g.kind for g in group_warnings([text])}
        if not kinds <= self._kinds:
            self._kinds |= kinds
            stream = self.stream or sys.stderr
            print(f"warning: {text}", file=stream, flush=True)

    def repeats(self) -> list[str]:
        """One line per kind raised more than once: the count, the worst case, its sea state."""
        out = []
        for g in group_warnings(self.messages):
            if g.count > 1:
                where = f" (sea state {g.sea_state})" if g.sea_state else ""
                out.append(f"{g.count} warnings of the kind '{g.kind}'; the worst: "
                           f"{g.worst}{where}")
        return out


@contextlib.contextmanager
def user_warnings(stream: TextIO | None = None) -> Iterator[WarningLog]:
    """Show warnings as one line each and collect them (see :class:`WarningLog`).

    Library deprecation notices and NumPy floating-point ``RuntimeWarning``\\ s
    are not shown: they are about code, not about the user's data.
    """
    log = WarningLog(stream)
    with warnings.catch_warnings():
        warnings.simplefilter("always")
        for cat in (DeprecationWarning, PendingDeprecationWarning, FutureWarning, RuntimeWarning,
                    ResourceWarning):
            warnings.filterwarnings("ignore", category=cat)
        warnings.filterwarnings("always", category=EstuaryWavesWarning)
        warnings.showwarning = log.show
        yield log
    for line in log.repeats():
        print(f"warning: {line}", file=stream or sys.stderr)


def _one_line(text: str) -> str:
    return " ".join(str(text).split())


def run_guarded(
    func: Callable[[], int], prog: str, *, debug: bool = False, stream: TextIO | None = None
) -> int:
    """Run ``func()`` and map its errors to one line on stderr and an exit status.

    Parameters
    ----------
    func : callable
        Returns the exit status.
    prog : str
        Prefix of the message (``"estuarywaves analyze"``).
    debug : bool
        Print the traceback before the message.
    """
    err = stream or sys.stderr

    def fail(message: str, status: int) -> int:
        if debug:
            traceback.print_exc(file=err)
        print(f"{prog}: error: {_one_line(message)}", file=err, flush=True)
        return status

    try:
        return int(func())
    except UsageError as exc:
        return fail(str(exc), exc.exit_code)
    except EstuaryWavesError as exc:
        return fail(str(exc), getattr(exc, "exit_code", 1))
    except KeyboardInterrupt:
        return fail("interrupted; the output folder was left as it was", EXIT_INTERRUPTED)
    except MemoryError:
        return fail("ran out of memory; reduce the request (or see the estimate above)", 1)
    except OSError as exc:
        where = f"{exc.filename}: " if exc.filename else ""
        return fail(f"{where}{exc.strerror or exc}", 1)
    except ValueError as exc:
        return fail(str(exc), 1)
    except Exception as exc:  # the last line of defence of the command line
        return fail(f"internal error ({type(exc).__name__}: {exc}); rerun with --debug for the "
                    "traceback and report it", 1)


class HelpFormatter(argparse.HelpFormatter):
    """``--help`` that states each option's default (unless its text already does)."""

    def _get_help_string(self, action: argparse.Action) -> str:
        text = action.help or ""
        if "default" in text or action.default is argparse.SUPPRESS or not action.option_strings:
            return text
        if isinstance(action, argparse._StoreTrueAction | argparse._StoreFalseAction):
            return text + " (default: off)" if action.default is False else text
        if action.default is None:
            return text
        return text + " (default: %(default)s)"


#: A subcommand's runner: ``runner(args, warnings) -> exit status``.
Runner = Callable[[argparse.Namespace, WarningLog], int]

#: What builds a subcommand: it adds the options to its parser and returns its runner.
Builder = Callable[[argparse.ArgumentParser], Runner]
