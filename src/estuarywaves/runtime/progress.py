"""Progress bars on stderr with the time left (:mod:`tqdm`), for tasks and for records.

One class serves both ways a computation reports progress:

* counting: ``bar = ProgressBar("fits", total=n)``, then ``bar.update()`` per
  finished task (:func:`estuarywaves.runtime.scaleout.map_tasks`);
* a ``progress(done, total)`` callback, as the ensembles and kernels call it:
  ``bar = ProgressBar("ensemble", numbered=True)``, passed as ``progress=bar``; a call with
  ``done`` smaller than the previous one starts a new bar (the next ensemble).

On a terminal the bar is redrawn twice a second; otherwise it is written at
most every 30 s, so that logs stay short.  ``enabled=False`` draws nothing.
"""

from __future__ import annotations

import sys

__all__ = ["ProgressBar"]


class ProgressBar:
    """A :mod:`tqdm` bar on stderr; see the module docstring.

    Parameters
    ----------
    label : str
        Bar description; numbered ``label (1)``, ``label (2)``, … with ``numbered``.
    enabled : bool
        ``False`` draws nothing (``--quiet``).
    unit : str
        What is counted.
    numbered : bool
        Number the bars of successive callbacks.
    total : int, optional
        Tasks to count with :meth:`update`; the bar starts at once.
    """

    def __init__(self, label: str = "records", enabled: bool = True, *, unit: str = "record",
                 numbered: bool = False, total: int | None = None) -> None:
        self.label = label
        self.enabled = enabled
        self.unit = unit
        self.numbered = numbered
        self._bar = None
        self._count = 0
        self.total = None if total is None else max(int(total), 0)
        if self.total is not None:
            self._start(self.total, enabled=enabled and self.total > 0)

    def _start(self, total: int, *, enabled: bool) -> None:
        from tqdm import tqdm

        self.close()
        self._count += 1
        desc = f"{self.label} ({self._count})" if self.numbered else self.label
        tty = bool(getattr(sys.stderr, "isatty", lambda: False)())
        self._bar = tqdm(total=total, desc=desc, unit=self.unit, file=sys.stderr,
                         disable=not enabled, leave=True, mininterval=0.5 if tty else 30.0,
                         dynamic_ncols=tty)

    @property
    def done(self) -> int:
        """Steps completed on the current bar."""
        return 0 if self._bar is None else int(self._bar.n)

    def update(self, n: int = 1) -> None:
        """Count ``n`` more finished tasks of the ``total`` given at construction."""
        if self._bar is None:
            return
        total = self.total if self.total is not None else self._bar.total
        self._bar.update(min(n, total - self.done))
        if self.done >= total:
            self.close()

    def __call__(self, done: int, total: int) -> None:
        """The ``progress(done, total)`` callback."""
        if self._bar is None or done < self._bar.n:
            self._start(total, enabled=self.enabled)
        self._bar.update(done - self._bar.n)
        if done >= total:
            self.close()

    def close(self) -> None:
        """End the current bar (idempotent)."""
        if self._bar is not None:
            self._bar.close()
            self._bar = None
