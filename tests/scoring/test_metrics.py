"""The paper's count metric."""

import numpy as np

from smartx.scoring.metrics import score_counts


def test_count_metric_over_and_under_counting():
    s = score_counts({"mug": 3, "bowl": 1}, {"mug": 2, "bowl": 2, "spoon": 1})
    assert (s.tp, s.fp, s.fn) == (3, 1, 2)
    assert np.isclose(s.precision, 3 / 4) and np.isclose(s.recall, 3 / 5)
    assert np.isclose(s.f1, 2 * 0.75 * 0.6 / 1.35)
    assert score_counts({}, {}).f1 == 0.0
