"""The open-set rule (``RecognitionConfig.open_set``): an object no catalogue class explains,
one whose views disagree on its class or one larger than its class, is ``unknown``, not
counted; off (0) it changes nothing."""

import numpy as np
import pytest
from test_fusion import SUGAR, box, part

from smartx.core.errors import SmartxError
from smartx.perception.recognition.fusion import RecognitionConfig, merge
from smartx.perception.recognition.open_set import OPEN_SET

OPEN = RecognitionConfig(open_set=OPEN_SET)


def _parts(p_top: float, second: str | None = None, size=SUGAR):
    f = box(0.0, 0.0, *size)
    return [
        part(f["top"], "sugar_box", 0, p=p_top, second=second),
        part(np.concatenate([f["top"], f["+y"]]), "sugar_box", 1, p=p_top, second=second),
    ]


def test_a_sure_object_of_its_size_is_counted_either_way():
    parts = _parts(0.9)
    for config in (RecognitionConfig(), OPEN):
        rec = merge(parts, config)
        assert rec.counts == {"sugar_box": 1} and rec.unknown == ()


def test_an_object_its_views_cannot_place_is_unknown_in_the_open_set():
    parts = _parts(0.4, second="pudding_box")  # 0.4 sugar box, 0.58 pudding box ... per view
    parts[1] = part(parts[1].points, "cracker_box", 1, p=0.45, second="mustard_bottle")
    closed = merge(parts, RecognitionConfig())
    assert sum(closed.counts.values()) == 1 and closed.unknown == ()  # forced into a class
    rec = merge(parts, OPEN)
    assert rec.counts == {} and len(rec.unknown) == 1
    assert rec.unknown[0].agreement < OPEN_SET


def test_an_object_larger_than_its_class_is_unknown_in_the_open_set():
    parts = _parts(0.9, size=(0.45, 0.35, 0.15))  # a "sugar box" the size of a shoe box
    assert merge(parts, RecognitionConfig()).counts == {"sugar_box": 1}
    rec = merge(parts, OPEN)
    assert rec.counts == {} and [o.class_name for o in rec.unknown] == ["sugar_box"]  # its nearest class


@pytest.mark.parametrize("bad", [-0.1, 1.0])
def test_the_threshold_is_checked(bad):
    with pytest.raises(SmartxError, match="open_set must be in"):
        RecognitionConfig(open_set=bad)
