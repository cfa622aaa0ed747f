"""The masks that choose the pairs the adaptive directional kernels solve on the full grid."""

import numpy as np

from estuarywaves.physics.second_order import refinement


def test_refinement_masks():
    order = np.array([2, 0, 1, 3])
    failed = np.zeros((4, 4), dtype=bool)
    failed[order[0], order[3]] = failed[order[3], order[0]] = True
    grown = refinement.failed_checks(failed, order, reach=1)
    assert np.array_equal(grown, grown.T)
    ranks = np.argsort(order)
    rows, cols = np.nonzero(grown)
    # within one sorted component of (0, 3) or of (3, 0)
    assert np.all((np.abs(ranks[rows] - 0) <= 1) & (np.abs(ranks[cols] - 3) <= 1)
                  | (np.abs(ranks[rows] - 3) <= 1) & (np.abs(ranks[cols] - 0) <= 1))
    kept = np.ones((4, 4), dtype=bool)
    s1 = refinement.sample_mask(kept, order, every=3)
    s2 = refinement.sample_mask(kept, order, every=3)
    assert np.array_equal(s1, s2) and np.array_equal(s1, s1.T) and s1.any()
    p, q = refinement.sorted_pairs(s1, order)
    assert np.all(p <= q)
