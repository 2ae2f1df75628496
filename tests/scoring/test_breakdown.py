"""The error breakdown (scoring only): constructed duplicates, confusions, fragment merges,
phantoms, misses and hidden objects are named as such."""

import numpy as np

from smartx.perception.segmentation.base import Instances, mask_boxes
from smartx.scoring.breakdown import KINDS, add_counts, breakdown, member_pixels, visible_pixels
from smartx.sim.scene import Intrinsics, View

TRUTH = {0: "sugar_box", 1: "bowl", 2: "mug", 3: "plate", 4: "banana"}


def test_each_kind_is_named():
    pixels = {
        (0, 0): {0: 400, -1: 20},  # sugar box, overhead
        (1, 0): {0: 300},  # sugar box, a side view: joined with the overhead one
        (2, 0): {0: 250, 1: 10},  # sugar box again, a view that did not join: a duplicate
        (0, 1): {1: 500},  # the bowl, called a mug: a confusion
        (0, 2): {2: 300, -1: 30},  # the mug ...
        (1, 1): {3: 200, 2: 20},  # ... joined with a view of the plate: the plate is merged into it
        (3, 0): {-1: 300, 4: 30},  # mostly table: a phantom
    }
    objects = [
        ("sugar_box", [(0, 0), (1, 0)]),
        ("sugar_box", [(2, 0)]),
        ("mug", [(0, 1)]),
        ("mug", [(0, 2), (1, 1)]),
        ("banana", [(3, 0)]),
    ]
    b = breakdown(objects, pixels, TRUTH)
    assert [v.kind for v in b.objects] == ["correct", "duplicate", "confusion", "correct", "phantom"]
    assert b.counts == {
        "correct": 2,
        "duplicate": 1,
        "confusion": 1,
        "fragment_merge": 1,
        "phantom": 1,
        "missed": 1,
        "hidden": 0,
    }
    assert b.merged == (3,) and b.missed == (4,)  # the banana only shows in a phantom's pixels
    assert b.objects[2].owner == 1 and b.objects[2].owner_class == "bowl" and b.objects[4].owner == -1
    assert list(b.to_dict()) == list(KINDS)


def test_the_right_class_is_the_match_and_a_wrong_second_object_a_duplicate():
    pixels = {(0, 0): {1: 100}, (1, 0): {1: 400}}
    b = breakdown([("mug", [(1, 0)]), ("bowl", [(0, 0)])], pixels, {1: "bowl"})
    assert [v.kind for v in b.objects] == ["duplicate", "correct"]
    b = breakdown([("mug", [(1, 0)]), ("plate", [(0, 0)])], pixels, {1: "bowl"})
    assert [v.kind for v in b.objects] == ["confusion", "duplicate"]  # neither is right: the larger matches


def test_objects_off_the_table_are_not_owners():
    b = breakdown([("bowl", [(0, 0)])], {(0, 0): {7: 300}}, {1: "bowl"})
    assert b.counts["phantom"] == 1 and b.counts["missed"] == 1


def test_an_object_no_view_shows_is_hidden_not_missed():
    truth = {1: "bowl", 2: "mug", 3: "spoon"}
    pixels = {(0, 0): {1: 500}}
    b = breakdown([("bowl", [(0, 0)])], pixels, truth, visible={1: 900, 2: 150, 3: 149.5})
    assert b.missed == (2,) and b.hidden == (3,)  # 150 pixels in the best view are in sight
    assert b.counts["missed"] == 1 and b.counts["hidden"] == 1 and b.counts["correct"] == 1
    b = breakdown([("bowl", [(0, 0)])], pixels, truth)  # no visibility given: every one missed
    assert b.missed == (2, 3) and b.counts["hidden"] == 0


def test_visible_pixels_takes_the_best_view_at_640x480():
    def view(seg):
        h, w = seg.shape
        return View(
            "v",
            np.zeros((h, w, 3), np.uint8),
            np.ones((h, w), np.float32),
            seg,
            Intrinsics(w, h, 5.0, 5.0, w / 2, h / 2),
            np.eye(4),
        )

    big = np.full((480, 640), -1, np.int32)
    big[:10, :20] = 4  # 200 pixels
    big[20:22, :10] = 6  # 20
    small = np.full((240, 320), -1, np.int32)
    small[:5, :5] = 4  # 25 pixels of a quarter-size view: 100 at 640x480
    small[10:20, :10] = 6  # 100: 400
    assert visible_pixels([view(big), view(small)]) == {4: 200.0, 6: 400.0}


def test_member_pixels_reads_the_ids_under_each_mask():
    seg = np.full((6, 8), -1, np.int32)
    seg[1:4, 1:4] = 5
    seg[2:5, 5:8] = 9
    view = View(
        "overhead",
        np.zeros((6, 8, 3), np.uint8),
        np.ones((6, 8), np.float32),
        seg,
        Intrinsics(8, 6, 5.0, 5.0, 4.0, 3.0),
        np.eye(4),
    )
    masks = np.zeros((2, 6, 8), bool)
    masks[0, 1:4, 1:5] = True  # object 5's 9 pixels and a column of 3 background ones
    masks[1, 2:5, 6:8] = True
    inst = Instances(
        masks,
        np.zeros((2, 28), np.float32),
        np.ones(2, np.float32),
        mask_boxes(masks),
        masks.astype(np.float32),
    )
    px = member_pixels([view], [inst])
    assert px[(0, 0)] == {5: 9, -1: 3}
    assert px[(0, 1)] == {9: 6}


def test_counts_add_up_kind_by_kind():
    assert add_counts({"duplicate": 2, "missed": 1}, {"duplicate": 1}) == {
        "correct": 0,
        "duplicate": 3,
        "confusion": 0,
        "fragment_merge": 0,
        "phantom": 0,
        "missed": 1,
        "hidden": 0,
    }
