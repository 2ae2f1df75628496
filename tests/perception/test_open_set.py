"""The open-set rule (``RecognitionConfig.open_set``): an object no catalogue class explains,
one whose views disagree on its class, whose views give "other" a fair chance, or one larger
than its class, is ``unknown``, not counted; off (0) it changes nothing."""

import numpy as np
import pytest
from test_fusion import SUGAR, V2, box, part

from smartx.catalogue.classes import OTHER_INDEX, class_by_name
from smartx.core.errors import SmartxError
from smartx.perception.recognition.fusion import Partition, RecognitionConfig, merge, voxel_downsample
from smartx.perception.recognition.open_set import OPEN_SET, OPEN_SET_OTHER

OPEN = RecognitionConfig(open_set=OPEN_SET, open_set_other=OPEN_SET_OTHER)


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
    f = box(0.0, 0.0, *SUGAR)
    parts = [  # three views, six classes: none gets a fifth of the fused probability
        part(f["top"], "sugar_box", 0, p=0.45, second="mustard_bottle"),
        part(np.concatenate([f["top"], f["+y"]]), "cracker_box", 1, p=0.45, second="gelatin_box"),
        part(np.concatenate([f["top"], f["-y"]]), "pudding_box", 2, p=0.45, second="tomato_soup_can"),
    ]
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


def _with_other(points, view: int, p_other: float) -> Partition:
    """A view of a segmenter with "other" (29 classes) that calls it a sugar box, giving
    ``p_other`` to "other"."""
    probs = np.full(OTHER_INDEX + 1, 0.01 / 26)
    probs[0] = 0.0
    probs[OTHER_INDEX] = p_other
    probs[class_by_name("sugar_box").index] = 0.99 - p_other
    return Partition(voxel_downsample(points, V2.voxel), probs / probs.sum(), 0.9, view, 0)


def test_an_object_some_views_took_for_other_is_unknown_in_the_open_set():
    f = box(0.0, 0.0, *SUGAR)
    top, side = f["top"], np.concatenate([f["top"], f["+y"]])
    doubted = [_with_other(top, 0, 0.45), _with_other(side, 1, 0.02)]  # fused "other" ~0.24
    assert merge(doubted, RecognitionConfig()).counts == {"sugar_box": 1}  # outvoted: counted
    rec = merge(doubted, OPEN)
    assert rec.counts == {} and [o.nearest_class for o in rec.unknown] == ["sugar_box"]
    sure = [_with_other(top, 0, 0.05), _with_other(side, 1, 0.02)]  # fused "other" ~0.035
    assert merge(sure, OPEN).counts == {"sugar_box": 1}
    assert merge(doubted, RecognitionConfig(open_set=OPEN_SET)).counts == {"sugar_box": 1}  # 1: off


@pytest.mark.parametrize("bad", [-0.1, 1.0])
def test_the_threshold_is_checked(bad):
    with pytest.raises(SmartxError, match="open_set must be in"):
        RecognitionConfig(open_set=bad)


@pytest.mark.parametrize("bad", [0.0, 1.5])
def test_the_other_threshold_is_checked(bad):
    with pytest.raises(SmartxError, match="open_set_other must be in"):
        RecognitionConfig(open_set_other=bad)
