"""Per-object error evidence (recognition/evidence.py) on hand-built recognitions whose
features are known: views and labels, class margin, size against the catalogue, same-class
neighbours, mask sizes and the height map's unexplained volume."""

import numpy as np
import pytest
from support import slab

from smartx.catalogue.classes import class_by_name
from smartx.core.errors import SmartxError
from smartx.perception.recognition.evidence import FAR, look_evidence
from smartx.perception.recognition.fusion import RecognisedObject, Recognition
from smartx.perception.segmentation.base import Instances, mask_boxes
from smartx.sim.camera import TopDownGrid

SUGAR = class_by_name("sugar_box").index
PUDDING = class_by_name("pudding_box").index
SOUP = class_by_name("tomato_soup_can").index


def probs(cls: int, p: float, second: int | None = None, q: float = 0.0) -> np.ndarray:
    out = np.full(28, (1 - p - q) / 26)
    out[0] = 0.0
    out[cls] = p
    if second is not None:
        out[second] = q
    return out / out.sum()


def obj(points, cls=SUGAR, members=((0, 0),), labels=None, p=0.9, second=None, q=0.0, score=0.8):
    name = "sugar_box" if cls == SUGAR else "pudding_box"
    labels = labels if labels is not None else tuple(cls for _ in members)
    return RecognisedObject(name, points, score, tuple(members), cls, probs(cls, p, second, q), labels)


def rec(*objects) -> Recognition:
    return Recognition(tuple(objects), {})


def test_views_labels_and_class_margin():
    o = obj(
        slab(0, 0, 0.17, 0.09, 0.05),
        members=((0, 0), (1, 2), (1, 3), (4, 0)),
        labels=(SUGAR, SUGAR, PUDDING, SUGAR),
        p=0.6,
        second=PUDDING,
        q=0.3,
    )
    (e,) = look_evidence(rec(o)).objects
    assert e.views == 3 and e.members == 4
    assert e.label_agreement == pytest.approx(0.75)
    assert e.runner_up == PUDDING
    assert e.margin == pytest.approx(o.class_probs[SUGAR] - o.class_probs[PUDDING])
    assert e.agreement == pytest.approx(o.class_probs[SUGAR])


def test_size_against_its_class_and_the_runner_up():
    # A flat sugar box fits its class; two of them side by side (a fragment merge) do not.
    one = look_evidence(rec(obj(slab(0, 0, 0.17, 0.09, 0.05), second=SOUP, q=0.05))).objects[0]
    assert one.fits and one.excess < 0 and 0.8 < one.size_ratio <= 1.05
    assert one.runner_up == SOUP and not one.fits_runner_up  # a 10 cm can is not 17 cm long
    # ... but a pudding box (13.8 x 12.9 x 3.9 cm, with the tolerance) holds it
    assert (
        look_evidence(rec(obj(slab(0, 0, 0.17, 0.09, 0.05), second=PUDDING, q=0.05)))
        .objects[0]
        .fits_runner_up
    )
    two = look_evidence(rec(obj(slab(0, 0, 0.17, 0.19, 0.05)))).objects[0]
    assert not two.fits and two.excess > 0.02 and two.size_ratio > 1.5
    assert two.area_ratio > 1.8 * one.area_ratio


def test_same_class_neighbours_and_whether_they_fit_as_one():
    # Two halves of one sugar box 1 cm apart (a split), a second box far away.
    a = obj(slab(-0.045, 0, 0.08, 0.09, 0.05), members=((0, 0),))
    b = obj(slab(0.045, 0, 0.08, 0.09, 0.05), members=((1, 0),))
    c = obj(slab(0.3, 0.2, 0.17, 0.09, 0.05), members=((0, 1),))
    ea, eb, ec = look_evidence(rec(a, b, c)).objects
    assert ea.same_class_near == 1 and eb.same_class_near == 1 and ec.same_class_near == 0
    assert ea.same_class_gap == pytest.approx(eb.same_class_gap)
    assert 0.005 < ea.same_class_gap < 0.015
    assert ea.union_fits and eb.union_fits
    assert ec.same_class_gap > 0.1 and not ec.union_fits
    assert ea.runner_up_gap == FAR  # no object of its runner-up class
    # Two whole boxes touching: neighbours, but together too large for one.
    d = obj(slab(0, 0.3, 0.17, 0.09, 0.05))
    e = obj(slab(0, 0.395, 0.17, 0.09, 0.05))
    ed, _ = look_evidence(rec(d, e)).objects
    assert ed.same_class_near == 1 and not ed.union_fits


def test_a_runner_up_class_neighbour_is_found():
    # One object two views labelled differently: two objects, each the other's runner-up.
    a = obj(slab(0, 0, 0.17, 0.09, 0.05), second=PUDDING, q=0.05)
    b = obj(slab(0, 0.1, 0.17, 0.09, 0.05), cls=PUDDING, second=SUGAR, q=0.05)
    ea, eb = look_evidence(rec(a, b)).objects
    assert ea.runner_up_gap == pytest.approx(eb.runner_up_gap) and ea.runner_up_gap < 0.02
    assert ea.any_gap == pytest.approx(ea.runner_up_gap) and ea.same_class_gap == FAR


def test_mask_sizes_in_a_full_views_pixels():
    masks = np.zeros((2, 240, 320), bool)  # a quarter-size view: each pixel counts 4
    masks[0, 10:20, 10:20] = True  # 100 px
    masks[1, 50:55, 50:60] = True  # 50 px
    inst = Instances(
        masks, np.zeros((2, 28), np.float32), np.ones(2, np.float32), mask_boxes(masks), masks * 1.0
    )
    o = obj(slab(0, 0, 0.17, 0.09, 0.05), members=((0, 0), (0, 1)))
    (e,) = look_evidence(rec(o), instances=[inst]).objects
    assert e.mask_pixels == pytest.approx(400) and e.mask_spread == pytest.approx(0.5)


def test_unexplained_volume_is_what_no_object_covers():
    grid = TopDownGrid()
    hm = np.zeros(grid.shape, np.float32)
    pts = slab(0, 0, 0.17, 0.09, 0.05)
    r, c, _ = grid.cells(pts[:, :2].astype(np.float64))
    hm[r, c] = 0.05  # the recognised box
    r0, c0, _ = grid.cells(np.array([[0.3, 0.2]]))
    hm[r0[0] : r0[0] + 20, c0[0] : c0[0] + 30] = 0.04  # a 4 x 6 cm block nothing was recognised on
    look = look_evidence(rec(obj(pts)), height_map=hm, grid=grid)
    assert look.unexplained_area == pytest.approx(0.04 * 0.06, rel=1e-6)
    assert look.unexplained_volume == pytest.approx(0.04 * 0.06 * 0.04, rel=1e-5)
    assert look.unexplained_blobs == 1 and look.largest_blob == pytest.approx(0.0024)
    assert look.objects[0].unexplained_near == 0.0  # the block is 15 cm away
    # The same block beside the box counts as unexplained volume near it.
    hm2 = np.zeros(grid.shape, np.float32)
    hm2[r, c] = 0.05
    rb, cb, _ = grid.cells(np.array([[0.105, 0.0]]))  # 1.5 cm off the box's +x face
    hm2[rb[0] - 10 : rb[0] + 10, cb[0] : cb[0] + 10] = 0.04
    near = look_evidence(rec(obj(pts)), height_map=hm2, grid=grid)
    assert near.objects[0].unexplained_near > 0 and near.unexplained_blobs == 1
    # Nothing unexplained when the height map holds only the box.
    hm[r0[0] : r0[0] + 20, c0[0] : c0[0] + 30] = 0.0
    assert look_evidence(rec(obj(pts)), height_map=hm, grid=grid).unexplained_area == 0.0


def test_an_empty_look_and_a_wrong_height_map():
    grid = TopDownGrid()
    hm = np.zeros(grid.shape, np.float32)
    hm[100:110, 100:110] = 0.03
    empty = look_evidence(rec(), height_map=hm, grid=grid)
    assert empty.objects == () and empty.unexplained_area == pytest.approx(100 * grid.resolution**2)
    with pytest.raises(SmartxError, match="height map"):
        look_evidence(rec(), height_map=np.zeros((10, 10)), grid=grid)
