"""Uncertainty maps (eqs. 2-5) on synthetic overhead views of a flat slab."""

import math

import numpy as np
import pytest

from smartx.core.errors import SmartxError
from smartx.perception.recognition.uncertainty import (
    UncertaintyConfig,
    best_square,
    box_mean,
    pixel_classes,
    pixel_entropy,
    uncertainty_map,
)
from smartx.perception.segmentation.base import Instances
from smartx.sim.camera import TopDownGrid, intrinsics_for, look_at
from smartx.sim.scene import View

GRID = TopDownGrid()
CAM_Z = 0.55
SLAB_Z = 0.05  # everything the camera sees is a flat surface this high


def overhead_view(
    width: int = 160, height: int = 120, name: str = "overhead", depth: float | None = None
) -> View:
    intr = intrinsics_for(width, height, 70.0)
    T = look_at(np.array([0.0, 0.0, CAM_Z]), np.zeros(3), np.array([0.0, -1.0, 0.0]))
    d = np.full((height, width), CAM_Z - SLAB_Z if depth is None else depth, np.float32)
    return View(
        name, np.zeros((height, width, 3), np.uint8), d, np.full((height, width), -1, np.int32), intr, T
    )


def pixel_cell(view: View, u: int, v: int) -> tuple[int, int]:
    """The grid cell under pixel (u, v), worked out by hand for the straight-down camera
    (image x = world +x, image down = world -y)."""
    k, d = view.intrinsics, CAM_Z - SLAB_Z
    x, y = (u - k.cx) / k.fx * d, -(v - k.cy) / k.fy * d
    return int(math.floor((GRID.size_y / 2 - y) / GRID.resolution)), int(
        math.floor((x + GRID.size_x / 2) / GRID.resolution)
    )


def instances(h: int, w: int, specs: list[dict]) -> Instances:
    """specs: box (x0, y0, x1, y1), probs (28,), fg (value inside the box), score, mask (bool HxW or None = box)."""
    n = len(specs)
    masks = np.zeros((n, h, w), bool)
    fg = np.zeros((n, h, w), np.float32)
    for i, s in enumerate(specs):
        x0, y0, x1, y1 = s["box"]
        m = np.zeros((h, w), bool)
        m[y0:y1, x0:x1] = True
        masks[i] = s.get("mask", m)
        fg[i, y0:y1, x0:x1] = s.get("fg", 1.0)
    return Instances(
        masks,
        np.stack([s["probs"] for s in specs]).astype(np.float32),
        np.array([s.get("score", 0.9) for s in specs], np.float32),
        np.array([s["box"] for s in specs], np.int32),
        fg,
    )


def onehot(c: int, p: float = 1.0) -> np.ndarray:
    out = np.zeros(28)
    out[c] = p
    out[0] = 1.0 - p
    return out


def test_pixel_entropy_matches_hand_computation():
    a = np.zeros(28)
    a[1] = a[2] = 0.5  # class entropy ln 2
    b = onehot(3, 0.8)  # 0.8 class 3, 0.2 background
    inst = instances(
        20,
        30,
        [
            {"box": (0, 0, 10, 10), "probs": a, "fg": 0.5},  # binary entropy ln 2
            {"box": (5, 5, 20, 15), "probs": b, "fg": 0.9},
        ],
    )
    u = pixel_entropy(inst, (20, 30))
    h_a = math.log(2) + math.log(2)
    h_b = -(0.8 * math.log(0.8) + 0.2 * math.log(0.2)) - (0.9 * math.log(0.9) + 0.1 * math.log(0.1))
    assert u[2, 2] == pytest.approx(h_a, rel=1e-5)  # inside box a only
    assert u[12, 15] == pytest.approx(h_b, rel=1e-5)  # inside box b only
    assert u[7, 7] == pytest.approx(h_a + h_b, rel=1e-5)  # both boxes contain it: the terms add
    assert u[18, 25] == 0.0
    # A certain instance with a crisp mask contributes nothing.
    crisp = instances(20, 30, [{"box": (0, 0, 10, 10), "probs": onehot(4), "fg": 1.0}])
    assert pixel_entropy(crisp, (20, 30)).max() == 0.0


def test_grid_sums_and_normalisations():
    view = overhead_view()
    inst = instances(120, 160, [{"box": (40, 30, 100, 90), "probs": onehot(3, 0.7), "fg": 0.5}])
    u = pixel_entropy(inst, (120, 160))
    row, col = pixel_cell(view, 70, 60)  # deep inside the box
    um = uncertainty_map([view, view], [inst, inst], GRID)
    # Eq. 2: every pixel's entropy lands in some cell, summed over both views.
    assert um.seg_raw.sum() == pytest.approx(2 * u.sum(), rel=1e-4)
    assert um.seg_raw[row, col] in (pytest.approx(2 * u[60, 70]), pytest.approx(0.0))
    # Default "mean": the cell carries its pixels' entropy, whatever their number.
    assert um.normalisation == "mean"
    assert um.seg[row, col] == pytest.approx(u[60, 70], rel=1e-5)
    assert um.seg.max() == pytest.approx(u.max(), rel=1e-5)
    assert np.allclose(um.total, um.seg + 0.1 * um.obj) and um.obj[row, col] == 1
    # A view that sees nothing there halves it (the mean is over views).
    half = uncertainty_map([view, view], [inst, Instances.empty(120, 160)], GRID)
    assert half.seg[row, col] == pytest.approx(u[60, 70] / 2, rel=1e-5)
    # "footprint": the area-weighted sum over views, divided by their number.
    fp = uncertainty_map([view, view], [inst, inst], GRID, UncertaintyConfig(normalise="footprint"))
    k = view.intrinsics
    footprint = (CAM_Z - SLAB_Z) ** 2 / (k.fx * k.fy * GRID.resolution**2)
    assert fp.seg.sum() == pytest.approx(u.sum() * footprint, rel=1e-4)
    raw = uncertainty_map([view], [inst], GRID, UncertaintyConfig(normalise="none"))
    assert np.array_equal(raw.seg, raw.seg_raw)
    with pytest.raises(SmartxError):
        UncertaintyConfig(normalise="max")


@pytest.mark.parametrize("mode", ["mean", "footprint"])
def test_normalised_peak_does_not_depend_on_resolution(mode):
    # Once pixels are finer than the 2 mm cells (640x480 and up at this range) the
    # gripper-window peak means the same at any resolution; the raw sum does not.
    u = -(0.7 * math.log(0.7) + 0.3 * math.log(0.3)) + math.log(2)
    peaks, raws = [], []
    for w, h in [(640, 480), (1280, 960)]:
        view = overhead_view(w, h)
        s = w // 160
        inst = instances(
            h, w, [{"box": (40 * s, 30 * s, 100 * s, 90 * s), "probs": onehot(3, 0.7), "fg": 0.5}]
        )
        um = uncertainty_map([view], [inst], GRID, UncertaintyConfig(normalise=mode))
        peaks.append(um.peak(12))
        assert um.peak(12) == pytest.approx(u + 0.1, rel=0.08)  # U_seg ~ u, plus lambda * one class
        raws.append(box_mean(um.seg_raw, 12).max())
    assert max(peaks) / min(peaks) < 1.08
    assert 3.5 < raws[1] / raws[0] < 4.5  # the raw sum grows with the pixel count


def test_steep_surfaces_do_not_pile_up_on_the_mean_scale():
    # A side camera sees a wall: many pixels land in few cells. The mean keeps the
    # pixels' entropy; the footprint integral and the raw sum pile it up.
    intr = intrinsics_for(320, 240, 70.0)
    T = look_at(np.array([0.0, -0.4, 0.3]), np.array([0.0, 0.0, 0.05]), np.array([0.0, 0.0, -1.0]))
    # Every pixel sees the plane y = 0 (a wall): depth from the ray's length to it.
    uu, vv = np.meshgrid(np.arange(320), np.arange(240))
    rays = (
        np.stack([(uu - intr.cx) / intr.fx, (vv - intr.cy) / intr.fy, np.ones_like(uu, float)], -1)
        @ T[:3, :3].T
    )
    depth = (-T[1, 3] / rays[..., 1]).astype(np.float32)
    view = View("side", np.zeros((240, 320, 3), np.uint8), depth, np.full((240, 320), -1, np.int32), intr, T)
    inst = instances(240, 320, [{"box": (0, 0, 320, 240), "probs": onehot(3, 0.7), "fg": 0.5}])
    u = float(pixel_entropy(inst, (240, 320)).max())
    mean = uncertainty_map([view], [inst], GRID)
    foot = uncertainty_map([view], [inst], GRID, UncertaintyConfig(normalise="footprint"))
    assert mean.seg.max() == pytest.approx(u, rel=1e-5)
    assert foot.seg.max() > 5 * u


def test_disagreement_counts_distinct_classes_across_views():
    v1, v2 = overhead_view(name="a"), overhead_view(name="b")
    one = instances(120, 160, [{"box": (20, 20, 80, 80), "probs": onehot(3)}])
    two = instances(
        120,
        160,
        [
            {"box": (60, 20, 120, 80), "probs": onehot(5), "score": 0.9},
            # Lower-scoring instance under the first: its class 7 must not count where they overlap.
            {"box": (60, 20, 140, 80), "probs": onehot(7), "score": 0.5},
        ],
    )
    assert pixel_classes(two, (120, 160))[50, 70] == 5
    assert pixel_classes(two, (120, 160))[50, 130] == 7
    um = uncertainty_map([v1, v2], [one, two], GRID)
    assert um.obj[pixel_cell(v1, 70, 50)] == 2  # class 3 from view a, class 5 from view b
    assert um.obj[pixel_cell(v1, 40, 50)] == 1  # only view a sees an object here
    assert um.obj[pixel_cell(v1, 100, 50)] == 1  # view b: class 5 over class 7
    assert um.obj[pixel_cell(v1, 130, 50)] == 1  # view b: class 7 alone
    assert um.obj[pixel_cell(v1, 40, 100)] == 0
    # Agreeing views count one class, not two.
    same = uncertainty_map([v1, v2], [one, one], GRID)
    assert same.obj.max() == 1
    assert um.obj.max() == 2


def test_never_nan():
    view = overhead_view()
    empty = Instances.empty(120, 160)
    uniform = instances(120, 160, [{"box": (0, 0, 160, 120), "probs": np.full(28, 1 / 28), "fg": 0.5}])
    nan_probs = instances(120, 160, [{"box": (10, 10, 50, 50), "probs": np.full(28, np.nan), "fg": 0.5}])
    blind = overhead_view(depth=np.inf)
    cases = [
        ([view], [empty]),
        ([], []),
        ([view], [uniform]),
        ([blind], [uniform]),  # nothing has depth: nothing reaches the grid
        ([view, blind], [nan_probs, uniform]),
    ]
    for views, insts in cases:
        um = uncertainty_map(views, insts, GRID)
        for m in (um.seg, um.obj, um.total, um.seg_raw):
            assert np.isfinite(m).all()
        assert np.isfinite(um.peak(12)) and np.isfinite(um.max)
    assert uncertainty_map([blind], [uniform], GRID).max == 0.0
    # Uniform class probabilities give the largest class entropy, ln 28, plus ln 2.
    assert pixel_entropy(uniform, (120, 160)).max() == pytest.approx(math.log(28) + math.log(2), rel=1e-5)


def test_box_mean_and_best_square():
    a = np.zeros((50, 60), np.float32)
    a[10:14, 20:24] = 2.0
    m = box_mean(a, 4)
    assert m[12, 22] == pytest.approx(2.0)  # window [10, 14) x [20, 24): fully inside the patch
    assert m[0, 0] == 0.0 and (m >= 0).all()
    # At the corner the window is clipped and divided by the cells it keeps.
    corner = np.zeros((10, 10), np.float32)
    corner[0, 0] = 4.0
    assert box_mean(corner, 4)[0, 0] == pytest.approx(1.0)
    assert best_square(a, 4) == (10, 20, 14, 24)
    assert box_mean(np.ones((7, 9), np.float32), 12) == pytest.approx(np.ones((7, 9)))


def test_views_that_disagree_fuse_into_one_object_and_stay_uncertain():
    # Two views see the same slab; one calls it class 3, the other class 5. Fusion v2
    # counts one object with a split vote; U_obj still marks its cells with 2 classes.
    from smartx.perception.recognition.fusion import RecognitionConfig, recognise

    a, b = overhead_view(name="a"), overhead_view(name="b")
    three = instances(120, 160, [{"box": (40, 30, 100, 90), "probs": onehot(3, 0.8), "score": 0.9}])
    five = instances(120, 160, [{"box": (40, 30, 100, 90), "probs": onehot(5, 0.8), "score": 0.7}])
    rec = recognise([a, b], [three, five])
    assert rec.total == 1 and rec.objects[0].class_index == 3 and rec.objects[0].agreement < 0.6
    assert recognise([a, b], [three, five], RecognitionConfig(fusion="paper")).total == 2
    um = uncertainty_map([a, b], [three, five], GRID, recognition=rec)
    assert um.obj[pixel_cell(a, 70, 60)] == 2
    agree = uncertainty_map([a, b], [three, three], GRID, recognition=recognise([a, b], [three, three]))
    assert agree.obj[pixel_cell(a, 70, 60)] == 1


def test_an_object_one_weak_view_saw_adds_a_hypothesis():
    from smartx.perception.recognition.fusion import RecognitionConfig, recognise

    a, b = overhead_view(name="a"), overhead_view(name="b")
    weak = instances(120, 160, [{"box": (40, 30, 100, 90), "probs": onehot(3, 0.8), "score": 0.38}])
    none = Instances.empty(120, 160)
    rec = recognise([a, b], [weak, none], RecognitionConfig(min_single_score=0.4))
    assert rec.total == 0 and len(rec.unconfirmed) == 1  # not counted on one weak view
    plain = uncertainty_map([a, b], [weak, none], GRID)
    um = uncertainty_map([a, b], [weak, none], GRID, recognition=rec)
    cell = pixel_cell(a, 70, 60)
    assert plain.obj[cell] == 1 and um.obj[cell] == 2
    assert um.total[cell] == pytest.approx(plain.total[cell] + um.lam)
    assert um.obj[pixel_cell(a, 140, 110)] == plain.obj[pixel_cell(a, 140, 110)] == 0  # nothing elsewhere
