"""Fusion v2 (recognition.py): geometry first, then a class vote, with guards against
joining touching objects; the paper's rule stays selectable. Synthetic partitions only."""

import numpy as np
import pytest

from smartx.catalogue.classes import class_by_name
from smartx.core.errors import SmartxError
from smartx.perception.recognition.fusion import (
    Partition,
    RecognitionConfig,
    extents,
    fits_class,
    merge,
    voxel_downsample,
)

V2 = RecognitionConfig()
PAPER = RecognitionConfig(fusion="paper")
STEP = 0.004


def face(axis: int, value: float, lo: tuple[float, float], hi: tuple[float, float]) -> np.ndarray:
    a = np.arange(lo[0], hi[0] + 1e-9, STEP)
    b = np.arange(lo[1], hi[1] + 1e-9, STEP)
    A, B = np.meshgrid(a, b, indexing="ij")
    cols = [A.ravel(), B.ravel()]
    cols.insert(axis, np.full(A.size, value))
    return np.stack(cols, axis=1).astype(np.float32)


def box(cx: float, cy: float, sx: float, sy: float, sz: float) -> dict[str, np.ndarray]:
    x0, x1, y0, y1 = cx - sx / 2, cx + sx / 2, cy - sy / 2, cy + sy / 2
    return {
        "top": face(2, sz, (x0, y0), (x1, y1)),
        "+x": face(0, x1, (y0, 0.006), (y1, sz)),
        "+y": face(1, y1, (x0, 0.006), (x1, sz)),
        "-y": face(1, y0, (x0, 0.006), (x1, sz)),
    }


def probs(name: str, p: float = 0.9, second: str | None = None) -> np.ndarray:
    out = np.full(28, 0.02 / 26)
    out[0] = 0.0
    out[class_by_name(name).index] = p
    if second:
        out[class_by_name(second).index] = 0.98 - p
    return out / out.sum()


def part(points, name, view, index=0, score=0.9, p=0.9, second=None) -> Partition:
    return Partition(voxel_downsample(points, V2.voxel), probs(name, p, second), score, view, index)


# A sugar box lying flat: 17.6 x 9.4 cm footprint, 5 cm high (its catalogue extents).
SUGAR = (0.176, 0.094, 0.05)


def test_two_views_labelling_one_object_differently_fuse_with_the_voted_class():
    f = box(0.0, 0.0, *SUGAR)
    parts = [
        part(f["top"], "sugar_box", 0, score=0.9),
        part(np.concatenate([f["top"], f["+y"]]), "pudding_box", 1, score=0.6),
        part(np.concatenate([f["top"], f["-y"]]), "sugar_box", 3, score=0.8),
    ]
    rec = merge(parts, V2)
    assert rec.counts == {"sugar_box": 1}
    (obj,) = rec.objects
    assert {v for v, _ in obj.members} == {0, 1, 3}
    # The fused distribution is kept: the score-weighted mean of the three views'.
    expected = sum(p.score * p.class_probs for p in parts)
    assert np.allclose(obj.class_probs, expected / expected.sum())
    assert 0.5 < obj.agreement < 0.9 and obj.labels == (
        class_by_name("sugar_box").index,
        class_by_name("pudding_box").index,
        class_by_name("sugar_box").index,
    )
    # The paper's rule counts the dissenting view as a second object.
    assert merge(parts, PAPER).counts == {"pudding_box": 1, "sugar_box": 1}


def test_the_vote_weighs_each_view_by_its_score():
    f = box(0.0, 0.0, *SUGAR)
    sure = part(f["top"], "pudding_box", 0, score=0.95, p=0.9)
    unsure = part(np.concatenate([f["top"], f["+y"]]), "sugar_box", 1, score=0.4, p=0.5, second="pudding_box")
    assert merge([sure, unsure], V2).counts == {"pudding_box": 1}
    # log-probability voting is selectable and agrees here
    assert merge([sure, unsure], RecognitionConfig(vote="log")).counts == {"pudding_box": 1}


@pytest.mark.parametrize("gap", [0.0, 0.005])
def test_two_touching_objects_of_one_class_stay_two(gap):
    w = SUGAR[1]
    a = box(-(w + gap) / 2, 0.0, SUGAR[0], w, SUGAR[2])
    b = box((w + gap) / 2, 0.0, SUGAR[0], w, SUGAR[2])
    parts = [
        part(a["top"], "sugar_box", 0, 0),
        part(b["top"], "sugar_box", 0, 1),
        part(np.concatenate([a["top"], a["-y"]]), "sugar_box", 1, 0),
        part(np.concatenate([b["top"], b["+y"]]), "sugar_box", 2, 0),
    ]
    rec = merge(parts, V2)
    assert rec.counts == {"sugar_box": 2}
    assert sorted(o.members for o in rec.objects) == [((0, 0), (1, 0)), ((0, 1), (2, 0))]


def test_a_view_that_sees_two_touching_twins_as_one_does_not_join_them():
    # A side view's mask covers both boxes; the overhead view has them apart. Both join
    # the side mask geometrically, but together with both overhead masks they are twice a
    # sugar box wide: the size guard keeps the second one out.
    w = SUGAR[1]
    a, b = box(-w / 2, 0.0, SUGAR[0], w, SUGAR[2]), box(w / 2, 0.0, SUGAR[0], w, SUGAR[2])
    both = np.concatenate([a["top"], b["top"], a["-y"]])
    parts = [
        part(a["top"], "sugar_box", 0, 0),
        part(b["top"], "sugar_box", 0, 1),
        part(both, "sugar_box", 1, 0),
    ]
    assert not fits_class(np.concatenate([a["top"], b["top"]]), class_by_name("sugar_box").index, V2)
    assert merge(parts, V2).counts == {"sugar_box": 2}
    assert merge(parts, RecognitionConfig(size_tolerance=10)).counts == {"sugar_box": 1}  # without the guard


def test_one_object_split_in_two_masks_by_one_view_counts_once():
    f = box(0.0, 0.0, *SUGAR)
    top = f["top"]
    left, right = top[top[:, 0] < 0], top[top[:, 0] >= 0]
    parts = [
        part(left, "sugar_box", 0, 0, score=0.7),
        part(right, "sugar_box", 0, 1, score=0.6),
        part(np.concatenate([top, f["+y"]]), "sugar_box", 2, 0),
    ]
    rec = merge(parts, V2)
    assert rec.counts == {"sugar_box": 1}
    assert rec.objects[0].members == ((0, 0), (0, 1), (2, 0))


def test_two_masks_of_one_view_with_different_labels_stay_two_objects():
    # One view saying "two different things here" is evidence of two objects, not one.
    f = box(0.0, 0.0, *SUGAR)
    top = f["top"]
    left, right = top[top[:, 0] < 0], top[top[:, 0] >= 0]
    parts = [
        part(left, "sugar_box", 0, 0),
        part(right, "pudding_box", 0, 1),
        part(np.concatenate([top, f["+y"]]), "sugar_box", 2, 0),
    ]
    assert merge(parts, V2).total == 2


def test_a_split_mask_joins_an_object_that_a_bled_mask_made_too_large():
    # View 1's mask bled onto the neighbour behind the box, so the object it starts is
    # wider than any sugar box; view 0 split the top in two. The size guard reads view 0's
    # pieces (together one box top), not the bled union, so the halves still join.
    f = box(0.0, 0.0, *SUGAR)
    top = f["top"]
    left, right = top[top[:, 0] < 0], top[top[:, 0] >= 0]
    bleed = face(2, 0.03, (-0.08, SUGAR[1] / 2 + 0.004), (0.08, SUGAR[1] / 2 + 0.07))
    bled = np.concatenate([top, f["+y"], bleed])
    assert not fits_class(voxel_downsample(bled, V2.voxel), class_by_name("sugar_box").index, V2)
    parts = [part(left, "sugar_box", 0, 0), part(right, "sugar_box", 0, 1), part(bled, "sugar_box", 1, 0)]
    rec = merge(parts, V2)
    assert rec.counts == {"sugar_box": 1}
    assert rec.objects[0].members == ((0, 0), (0, 1), (1, 0))


def test_a_weak_object_seen_by_one_view_is_not_counted_but_kept():
    f = box(0.0, 0.0, *SUGAR)
    g = box(0.3, 0.0, *SUGAR)
    parts = [
        part(f["top"], "sugar_box", 0, score=0.9),
        part(np.concatenate([f["top"], f["+y"]]), "sugar_box", 1, score=0.5),
        part(g["top"], "sugar_box", 0, 1, score=0.38),
    ]
    rec = merge(parts, RecognitionConfig())  # the default: 0.4
    assert rec.counts == {"sugar_box": 1}
    assert [o.members for o in rec.unconfirmed] == [((0, 1),)]
    assert merge(parts, RecognitionConfig(min_single_score=0.0)).counts == {
        "sugar_box": 2
    }  # 0 counts every detection
    assert merge(parts, PAPER).counts == {"sugar_box": 2} and merge(parts, PAPER).unconfirmed == ()


def test_one_view_object_where_another_view_looked_and_found_nothing_is_not_counted():
    """A confident detection that only one view made counts when the other views could
    not see that spot (something in front of it), not when one had a clear line to it and
    found nothing there to join it (the duplicate or phantom of one view)."""
    from smartx.sim.camera import CameraRig
    from smartx.sim.config import RigConfig
    from smartx.sim.scene import View

    rig = CameraRig.build(RigConfig(cameras=2, width=160, height=120))
    parts = [part(box(0.0, 0.0, *SUGAR)["top"], "sugar_box", 0, score=0.9)]

    def views(depth_of_view_1: float) -> list[View]:
        out = []
        for k, cam in enumerate(rig.cameras):
            depth = np.full((120, 160), 10.0 if k == 0 else depth_of_view_1, np.float32)
            out.append(
                View(
                    cam.name,
                    np.zeros((120, 160, 3), np.uint8),
                    depth,
                    np.full((120, 160), -1, np.int32),
                    cam.intrinsics,
                    cam.T_world_cam,
                )
            )
        return out

    open_, hidden = views(10.0), views(0.1)  # view 1 sees the table far behind it / an occluder 10 cm away
    assert merge(parts, V2, views=open_).counts == {} and len(merge(parts, V2, views=open_).unconfirmed) == 1
    assert merge(parts, V2, views=hidden).counts == {"sugar_box": 1}
    assert merge(parts, V2).counts == {"sugar_box": 1}  # without the views there is nothing to check
    assert merge(parts, RecognitionConfig(seen_elsewhere=1.0), views=open_).counts == {
        "sugar_box": 1
    }  # 1: off
    assert merge(parts, PAPER, views=open_).counts == {"sugar_box": 1}


def test_different_classes_next_to_each_other_stay_apart():
    # A pudding box against the sugar box's side: close, but neither explains the other.
    s = box(0.0, 0.0, *SUGAR)
    p = box(0.0, SUGAR[1] / 2 + 0.07, 0.14, 0.13, 0.039)
    parts = [
        part(s["top"], "sugar_box", 0, 0),
        part(p["top"], "pudding_box", 0, 1),
        part(np.concatenate([s["top"], s["+y"]]), "sugar_box", 1, 0),
        part(np.concatenate([p["top"], p["-y"]]), "pudding_box", 2, 0),
    ]
    assert merge(parts, V2).counts == {"pudding_box": 1, "sugar_box": 1}


def test_extents_are_pose_free():
    f = box(0.0, 0.0, *SUGAR)
    pts = np.concatenate([f["top"], f["+x"], f["+y"]])
    a = 0.7
    rot = np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]], np.float32)
    e0, e1 = extents(pts), extents(pts @ rot.T)
    assert np.allclose(e0, e1, atol=0.01)
    assert e0[0] == pytest.approx(SUGAR[0], abs=0.012) and e0[1] == pytest.approx(SUGAR[1], abs=0.012)


def test_fusion_and_vote_are_checked():
    with pytest.raises(SmartxError, match="fusion"):
        RecognitionConfig(fusion="best")
    with pytest.raises(SmartxError, match="vote"):
        RecognitionConfig(vote="max")
