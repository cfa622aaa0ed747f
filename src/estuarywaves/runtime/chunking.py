"""Bounded memory for functions vectorised over a frequency array.

:func:`chunked_over` wraps a function whose first argument is an array of
independent points (e.g. angular frequencies) so that long arrays are
processed in blocks of at most ``size`` points and the results joined.  Each
point's result does not depend on the others, so the joined result is the
one an unchunked call would give, with peak memory set by the block size.
"""

from __future__ import annotations

import dataclasses
import functools
from collections.abc import Callable
from typing import Any, TypeVar

import numpy as np

__all__ = ["chunked_over", "join_results"]

F = TypeVar("F", bound=Callable[..., Any])


def join_results(parts: list[Any], shape: tuple[int, ...]) -> Any:
    """Concatenate per-block results (arrays, tuples of arrays or dataclasses of arrays).

    Every array is joined along its flattened first axis and reshaped to ``shape``.
    """
    first = parts[0]
    if isinstance(first, np.ndarray):
        return np.concatenate([np.ravel(p) for p in parts]).reshape(shape)
    if isinstance(first, tuple):
        return tuple(join_results([p[i] for p in parts], shape) for i in range(len(first)))
    if dataclasses.is_dataclass(first) and not isinstance(first, type):
        values = {
            f.name: join_results([getattr(p, f.name) for p in parts], shape)
            for f in dataclasses.fields(first)
        }
        return type(first)(**values)
    raise TypeError(f"cannot join block results of type {type(first).__name__}")


def chunked_over(size: int) -> Callable[[F], F]:
    """Decorator: call ``func(points, *args, **kwargs)`` on blocks of at most ``size`` points.

    Arrays with ``size`` points or fewer go straight through.
    """

    def wrap(func: F) -> F:
        @functools.wraps(func)
        def inner(points: Any, *args: Any, **kwargs: Any) -> Any:
            arr = np.asarray(points)
            if arr.ndim == 0 or arr.size <= size or arr.dtype == object:
                return func(points, *args, **kwargs)
            flat = arr.ravel()
            parts = [func(flat[s:s + size], *args, **kwargs) for s in range(0, flat.size, size)]
            return join_results(parts, arr.shape)

        inner.chunk_size = size  # type: ignore[attr-defined]
        return inner  # type: ignore[return-value]

    return wrap
