"""Recognition: cross-view merging (eq. 1) on hand-built point sets and on ray-cast views."""

import numpy as np
import pytest

from smartx.catalogue.classes import class_by_name
from smartx.core.errors import SmartxError
from smartx.perception.recognition.fusion import (
    Partition,
    RecognitionConfig,
    chamfer,
    column_bounds,
    lift,
    merge,
    recognise,
    voxel_downsample,
)
from smartx.perception.segmentation.base import Instances, mask_boxes
from smartx.sim.camera import CameraRig
from smartx.sim.config import RigConfig
from smartx.sim.scene import View

CFG = RecognitionConfig()
STEP = 0.004  # surface sampling, a little finer than the 5 mm voxels


def face(axis: int, value: float, lo: tuple[float, float], hi: tuple[float, float]) -> np.ndarray:
    """Points on the axis-aligned rectangle {p[axis] = value} spanning lo..hi in the other two axes."""
    a = np.arange(lo[0], hi[0] + 1e-9, STEP)
    b = np.arange(lo[1], hi[1] + 1e-9, STEP)
    A, B = np.meshgrid(a, b, indexing="ij")
    cols = [A.ravel(), B.ravel()]
    cols.insert(axis, np.full(A.size, value))
    return np.stack(cols, axis=1).astype(np.float32)


def box_faces(cx: float, cy: float, sx: float, sy: float, sz: float) -> dict[str, np.ndarray]:
    x0, x1, y0, y1 = cx - sx / 2, cx + sx / 2, cy - sy / 2, cy + sy / 2
    return {
        "top": face(2, sz, (x0, y0), (x1, y1)),
        "+x": face(0, x1, (y0, 0.006), (y1, sz)),
        "-x": face(0, x0, (y0, 0.006), (y1, sz)),
        "+y": face(1, y1, (x0, 0.006), (x1, sz)),
        "-y": face(1, y0, (x0, 0.006), (x1, sz)),
    }


def probs(name: str) -> np.ndarray:
    p = np.full(28, 0.1 / 27)
    p[0] = 0.0
    p[class_by_name(name).index] = 0.9
    return p / p.sum()


def part(points: np.ndarray, name: str, view: int, index: int = 0, score: float = 0.9) -> Partition:
    return Partition(voxel_downsample(points, CFG.voxel), probs(name), score, view, index)


def test_two_views_of_one_object_merge():
    f = box_faces(0.0, 0.0, 0.08, 0.06, 0.05)
    overhead = part(f["top"], "sugar_box", 0)
    side = part(np.concatenate([f["top"], f["+x"]]), "sugar_box", 1)
    rec = merge([overhead, side], CFG)
    assert rec.counts == {"sugar_box": 1}
    assert rec.objects[0].members == ((0, 0), (1, 0))


def test_partly_occluded_views_of_one_object_merge():
    # The side camera sees the +x face and only the near half of the top (the rest is
    # hidden behind a neighbour); the overhead camera sees the whole top. Neither set is
    # close to the other everywhere: this is what a too-small h splits.
    f = box_faces(0.0, 0.0, 0.06, 0.06, 0.05)
    near_half = f["top"][f["top"][:, 0] > 0]
    overhead = part(f["top"], "foam_brick", 0)
    side = part(np.concatenate([near_half, f["+x"]]), "foam_brick", 2)
    d = chamfer(overhead.points, side.points)
    assert 0.005 < d < CFG.h
    assert merge([overhead, side], CFG).counts == {"foam_brick": 1}
    assert merge([overhead, side], RecognitionConfig(h=0.005, fusion="paper")).counts == {"foam_brick": 2}
    # v2 still joins them at that h: most of the side view lies against the overhead one
    assert merge([overhead, side], RecognitionConfig(h=0.005)).counts == {"foam_brick": 1}


@pytest.mark.parametrize("gap", [0.0, 0.01])
def test_same_class_neighbours_stay_two(gap):
    # Two 6 x 6 x 4 cm boxes side by side, each seen from above and from the +y side.
    a = box_faces(-0.03 - gap / 2, 0.0, 0.06, 0.06, 0.04)
    b = box_faces(0.03 + gap / 2, 0.0, 0.06, 0.06, 0.04)
    parts = [
        part(a["top"], "foam_brick", 0, 0),
        part(b["top"], "foam_brick", 0, 1),
        part(np.concatenate([a["top"], a["+y"]]), "foam_brick", 1, 0),
        part(np.concatenate([b["top"], b["+y"]]), "foam_brick", 1, 1),
    ]
    rec = merge(parts, CFG)
    assert rec.counts == {"foam_brick": 2}
    assert sorted(o.members for o in rec.objects) == [((0, 0), (1, 0)), ((0, 1), (1, 1))]


def test_paper_rule_never_merges_different_classes():
    f = box_faces(0.0, 0.0, 0.08, 0.06, 0.05)
    rec = merge(
        [part(f["top"], "sugar_box", 0), part(f["top"], "pudding_box", 1)], RecognitionConfig(fusion="paper")
    )
    assert rec.counts == {"pudding_box": 1, "sugar_box": 1}


def test_merge_is_transitive_across_three_views():
    # Opposite side views of a tall box share only its top; the overhead view links them.
    f = box_faces(0.0, 0.0, 0.06, 0.06, 0.12)
    east = part(np.concatenate([f["top"], f["+x"]]), "wood_block", 1)
    west = part(np.concatenate([f["top"], f["-x"]]), "wood_block", 3)
    overhead = part(f["top"], "wood_block", 0)
    assert chamfer(east.points, west.points) > CFG.h  # not mergeable directly by the paper's rule
    assert merge([east, west], RecognitionConfig(fusion="paper")).counts == {"wood_block": 2}
    assert merge([east, west], CFG).counts == {"wood_block": 1}  # v2: they share the top face
    rec = merge([east, west, overhead], CFG)
    assert rec.counts == {"wood_block": 1}
    assert {v for v, _ in rec.objects[0].members} == {0, 1, 3}


def test_chamfer_definition_and_units():
    a = face(2, 0.05, (0.0, 0.0), (0.04, 0.04))
    b = a + np.float32([0.0, 0.0, 0.01])  # the same square 1 cm higher
    assert chamfer(a, b) == pytest.approx(0.01, abs=1e-6)
    # A subset is explained by its superset: the smaller directed distance counts.
    assert chamfer(a[: len(a) // 2], a) == pytest.approx(0.0, abs=1e-9)
    assert chamfer(a, np.zeros((0, 3), np.float32)) == float("inf")


def test_voxel_downsample_means_per_voxel():
    pts = np.array([[0.001, 0.001, 0.001], [0.003, 0.003, 0.003], [0.011, 0.0, 0.0]], np.float32)
    out = voxel_downsample(pts, 0.005)
    assert len(out) == 2
    assert np.allclose(sorted(out[:, 0]), [0.002, 0.011], atol=1e-6)
    assert voxel_downsample(np.zeros((0, 3), np.float32), 0.005).shape == (0, 3)


def test_voxel_downsample_gives_each_voxels_mean_on_dense_and_sparse_bins():
    rng = np.random.default_rng(3)
    compact = rng.uniform(0.0, 0.05, (2000, 3)).astype(np.float32)  # a partition's size: dense bins
    apart = np.concatenate([compact[:60], compact[:60] + np.float32(5.0)])  # 1e9 bins: the sorting path
    for pts in (compact, apart):
        keys = np.floor(pts / 0.005).astype(np.int64)
        voxels, inverse = np.unique(keys, axis=0, return_inverse=True)  # rows in lexicographic order
        means = np.stack(
            [pts[inverse.ravel() == k].astype(np.float64).mean(axis=0) for k in range(len(voxels))]
        )
        assert np.allclose(voxel_downsample(pts, 0.005), means, atol=1e-7)


def test_column_bounds_are_the_per_axis_min_and_max():
    pts = np.random.default_rng(4).normal(size=(500, 3)).astype(np.float32)
    lo, hi = column_bounds(pts)
    assert (
        np.array_equal(lo, pts.min(axis=0)) and np.array_equal(hi, pts.max(axis=0)) and lo.dtype == np.float32
    )


def test_config_rejects_nonsense():
    with pytest.raises(SmartxError, match="metres"):
        RecognitionConfig(h=0)
    assert "metres" in RecognitionConfig.HELP["h"]


# --- ray-cast views: the whole path from masks and depth ------------------------------------


def raycast(boxes: list[tuple[float, float, float, float, float]], width: int = 320, height: int = 240):
    """Depth (metric, along the optical axis) and object ids for axis-aligned boxes
    (cx, cy, sx, sy, sz) on the table, seen by the default five-camera rig."""
    rig = CameraRig.build(RigConfig(width=width, height=height))
    views = []
    for cam in rig.cameras:
        k = cam.intrinsics
        u, v = np.meshgrid(np.arange(width), np.arange(height))
        d_cam = np.stack([(u - k.cx) / k.fx, (v - k.cy) / k.fy, np.ones_like(u, float)], -1)
        d = d_cam @ cam.T_world_cam[:3, :3].T  # t along d is the optical-axis depth
        eye = cam.T_world_cam[:3, 3]
        with np.errstate(divide="ignore", invalid="ignore"):
            depth = np.where(d[..., 2] < 0, -eye[2] / d[..., 2], np.inf)
            seg = np.full((height, width), -1, np.int32)
            for i, (cx, cy, sx, sy, sz) in enumerate(boxes):
                lo, hi = np.array([cx - sx / 2, cy - sy / 2, 0.0]), np.array([cx + sx / 2, cy + sy / 2, sz])
                t1, t2 = (lo - eye) / d, (hi - eye) / d
                tmin, tmax = np.minimum(t1, t2).max(-1), np.maximum(t1, t2).min(-1)
                hit = (tmax >= tmin) & (tmin > 0) & (tmin < depth)
                depth = np.where(hit, tmin, depth)
                seg[hit] = i
        views.append(
            View(
                cam.name,
                np.zeros((height, width, 3), np.uint8),
                depth.astype(np.float32),
                seg,
                k,
                cam.T_world_cam,
            )
        )
    return views


def oracle_instances(views: list[View], names: list[str]) -> list[Instances]:
    out = []
    for v in views:
        ids = [i for i in np.unique(v.seg) if i >= 0]
        masks = np.stack([v.seg == i for i in ids])
        out.append(
            Instances(
                masks,
                np.stack([probs(names[i]) for i in ids]).astype(np.float32),
                np.full(len(ids), 0.9, np.float32),
                mask_boxes(masks),
                masks.astype(np.float32),
            )
        )
    return out


def test_rendered_scene_counts_touching_twins_apart():
    # Two sugar boxes lying 5 mm apart, a pudding box nearby, all seen by five cameras.
    boxes = [
        (-0.03, 0.0, 0.05, 0.094, 0.035),
        (0.025, 0.0, 0.05, 0.094, 0.035),
        (0.0, 0.11, 0.13, 0.12, 0.04),
    ]
    names = ["sugar_box", "sugar_box", "pudding_box"]
    views = raycast(boxes)
    inst = oracle_instances(views, names)
    rec = recognise(views, inst)
    assert rec.counts == {"pudding_box": 1, "sugar_box": 2}
    assert rec.partitions == sum(len(i) for i in inst)
    # Each recognised object gathers one true object's partitions from several views.
    for o in rec.objects:
        owners = {int(np.bincount(views[v].seg[inst[v].masks[i]]).argmax()) for v, i in o.members}
        assert len(owners) == 1 and len({v for v, _ in o.members}) >= 3


def test_recognition_never_reads_ground_truth():
    boxes = [(0.0, 0.0, 0.06, 0.06, 0.05)]
    views = raycast(boxes, 160, 120)
    inst = oracle_instances(views, ["wood_block"])
    blind = [View(v.name, v.rgb, v.depth, np.zeros_like(v.seg), v.intrinsics, v.T_world_cam) for v in views]
    assert (
        recognise(blind, inst, RecognitionConfig(erode_px=1)).counts
        == recognise(views, inst, RecognitionConfig(erode_px=1)).counts
        == {"wood_block": 1}
    )


def test_table_low_scores_and_empty_views_are_dropped():
    views = raycast([(0.0, 0.0, 0.06, 0.06, 0.05)], 160, 120)
    v = views[0]
    table = (v.seg < 0) & np.isfinite(v.depth)
    table[:, v.depth.shape[1] // 2 :] = False  # a 'detection' covering only table
    masks = np.stack([table, v.seg == 0])
    inst = Instances(
        masks,
        np.stack([probs("bowl"), probs("wood_block")]).astype(np.float32),
        np.array([0.9, 0.2], np.float32),
        mask_boxes(masks),
        masks.astype(np.float32),
    )
    parts, dropped = lift([v], [inst], CFG)
    assert parts == [] and dropped == 2  # table points removed; 0.2 is under the 0.35 threshold
    rec = recognise([v, views[1]], [Instances.empty(120, 160), Instances.empty(120, 160)])
    assert rec.counts == {} and rec.objects == ()
    with pytest.raises(SmartxError):
        recognise([v], [])


class _TrapView(View):
    """A view whose ground-truth ids raise when anything reads them."""

    def __getattribute__(self, name):
        if name == "seg":
            raise AssertionError("the recognition path read View.seg (ground truth)")
        return super().__getattribute__(name)


def _trapped(view: View) -> View:
    v = View(view.name, view.rgb, view.depth, view.seg, view.intrinsics, view.T_world_cam)
    object.__setattr__(v, "__class__", _TrapView)
    return v


@pytest.mark.parametrize("fusion", ["v2", "paper"])
def test_recognition_and_uncertainty_never_touch_view_seg(fusion):
    from smartx.perception.recognition.uncertainty import uncertainty_map
    from smartx.scoring.breakdown import recognition_breakdown

    boxes = [
        (-0.03, 0.0, 0.05, 0.094, 0.035),
        (0.025, 0.0, 0.05, 0.094, 0.035),
        (0.0, 0.11, 0.13, 0.12, 0.04),
    ]
    views = raycast(boxes, 160, 120)
    inst = oracle_instances(views, ["sugar_box", "sugar_box", "pudding_box"])
    trapped = [_trapped(v) for v in views]
    with pytest.raises(AssertionError, match="View.seg"):
        _ = trapped[0].seg  # the trap works
    rec = recognise(trapped, inst, RecognitionConfig(fusion=fusion, erode_px=1))
    assert rec.counts == {"pudding_box": 1, "sugar_box": 2}
    uncertainty_map(trapped, inst, recognition=rec)
    # Scoring reads the ids, so it refuses the trapped views and works on the real ones.
    with pytest.raises(AssertionError, match="View.seg"):
        recognition_breakdown(rec, trapped, inst, {0: "sugar_box", 1: "sugar_box", 2: "pudding_box"})
    assert (
        recognition_breakdown(rec, views, inst, {0: "sugar_box", 1: "sugar_box", 2: "pudding_box"}).counts[
            "correct"
        ]
        == 3
    )
