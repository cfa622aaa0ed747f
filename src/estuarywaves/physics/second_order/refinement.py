r"""Which pairs of an adaptive kernel computation the full vertical grid must solve.

The adaptive directional kernels (``method="adaptive"`` of
:func:`estuarywaves.physics.second_order.directional_kernels`) solve every pair on a
coarse vertical grid first, with the Richardson estimate
``E = 2|A_h − A_{2h}|/15`` of that grid, and keep the coarse value where the
estimate (taken as the largest of its 3 × 3 neighbourhood) is at most
``fraction × tolerance × max|A|``.  This module holds the bookkeeping of that
choice on matrices in the components' order: the pairs to refine, the
deterministic sample of kept pairs that is solved on the full grid as an
a-posteriori check, the neighbourhood of a failed check, and the conversion of a
symmetric mask to the pairs ``(p, q)`` (``p ≤ q`` or ``p < q``) of the sorted
components.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray
from scipy import ndimage

__all__ = ["KEEP_FRACTION", "SAMPLE_EVERY", "CHECK_REACH", "refine_mask", "sample_mask",
           "failed_checks", "sorted_pairs"]

#: the coarse value is kept where its estimate is at most this fraction of the tolerance
KEEP_FRACTION = 0.1
#: one kept pair in this many (in the sorted pair triangle) is checked on the full grid
SAMPLE_EVERY = 127
#: a failed check refines the pairs within this many components (sorted) of it
CHECK_REACH = 2


def refine_mask(estimate: NDArray, omitted: NDArray, threshold: float) -> NDArray[np.bool_]:
    """Pairs whose (neighbourhood) error estimate exceeds ``threshold``, or is not finite.

    Parameters
    ----------
    estimate : ndarray, shape (N, N)
        Error estimate of the coarse values (absolute, units of the kernel).
    omitted : ndarray of bool, shape (N, N)
        Pairs known to be omitted (critical layers); never refined.
    threshold : float
        Largest estimate kept.
    """
    return ~omitted & ~(estimate <= threshold)


def sample_mask(kept: NDArray, order: NDArray, every: int = SAMPLE_EVERY, *,
                strict: bool = False) -> NDArray[np.bool_]:
    """A deterministic sample, one in ``every``, of the ``kept`` pairs of the triangle.

    The pairs are taken in the order of the sorted components (rows of the
    upper triangle, ``q > p`` with ``strict``), so that the sample does not
    depend on how the pairs were blocked or threaded.  Returns a symmetric mask
    in the components' order.
    """
    n = kept.shape[0]
    ks = kept[np.ix_(order, order)]
    tri = np.triu(ks, 1 if strict else 0)
    p, q = np.nonzero(tri)
    pick = np.arange(p.size) % every == every // 2
    out = np.zeros((n, n), dtype=bool)
    out[order[p[pick]], order[q[pick]]] = True
    out[order[q[pick]], order[p[pick]]] = True
    return out


def failed_checks(failed: NDArray, order: NDArray, reach: int = CHECK_REACH) -> NDArray[np.bool_]:
    """The pairs within ``reach`` sorted components of a failed check (symmetric mask)."""
    ix = np.ix_(order, order)
    grown = ndimage.binary_dilation(failed[ix], structure=np.ones((3, 3), dtype=bool),
                                    iterations=reach)
    out = np.zeros_like(failed, dtype=bool)
    out[ix] = grown
    return out | out.T


def sorted_pairs(mask: NDArray, order: NDArray, *, strict: bool = False
                 ) -> tuple[NDArray[np.intp], NDArray[np.intp]]:
    """The pairs ``(p, q)`` of sorted components, ``p ≤ q`` (``p < q`` with ``strict``),
    where the symmetric ``mask`` (components' order) is set, row by row."""
    ms = mask[np.ix_(order, order)]
    p, q = np.nonzero(np.triu(ms, 1 if strict else 0))
    return p, q
