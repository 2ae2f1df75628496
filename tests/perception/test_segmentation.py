"""Segmentation: COCO datasets, the U-Net's grouping and checkpoints, training, the
oracle's noise model, evaluation, and the one-line errors for bad input."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import torch

from smartx.catalogue.classes import NUM_CLASSES, class_names
from smartx.core.errors import SmartxError
from smartx.perception.segmentation.base import SCORE_THRESHOLD, Instances
from smartx.perception.segmentation.model import (
    FORMAT_VERSION,
    OFFSET_SCALE,
    ModelConfig,
    PanopticUNet,
    PostConfig,
    UNetSegmenter,
    instances_from_outputs,
    make_checkpoint,
    read_checkpoint,
    save_checkpoint,
)
from smartx.perception.segmentation.oracle import OracleSegmenter
from smartx.sim.scene import Observation
from smartx.training.dataset import (
    ANNOTATIONS,
    CocoWriter,
    SegDataset,
    TargetConfig,
    load_coco,
    make_targets,
    observations,
    synthetic_observation,
    write_synthetic_dataset,
)
from smartx.training.eval_seg import evaluate_segmenter
from smartx.training.train import TrainConfig, train

# One thread: on a small shared CPU two threads spin at barriers and run ~10x slower.
torch.set_num_threads(1)

TINY = ModelConfig(widths=(8, 16, 32), input_width=64, input_height=48)


@pytest.fixture(scope="module")
def tiny_data(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("seg") / "tiny"
    write_synthetic_dataset(out, scenes=4, seed=3, objects=5, width=128, height=96, min_area=40)
    return out


class GroundTruth:
    """A noiseless ground-truth segmenter: what perfect predictions score."""

    name = "ground-truth"
    uses_ground_truth = True

    def segment(self, obs: Observation) -> list[Instances]:
        out = []
        names = class_names()
        for v in obs.views:
            ids = sorted(int(i) for i in np.unique(v.seg) if i >= 0)
            masks = np.stack([v.seg == i for i in ids]) if ids else np.zeros((0, *v.seg.shape), bool)
            probs = np.zeros((len(ids), NUM_CLASSES + 1), np.float32)
            for r, i in enumerate(ids):
                probs[r, names.index(obs.object_classes[i]) + 1] = 1.0
            from smartx.perception.segmentation.base import mask_boxes

            out.append(
                Instances(
                    masks, probs, np.ones(len(ids), np.float32), mask_boxes(masks), masks.astype(np.float32)
                )
            )
        return out

    def describe(self) -> dict:
        return {"name": self.name}


# ---------------------------------------------------------------- COCO datasets


def test_coco_json_round_trips_through_pycocotools(tiny_data):
    from pycocotools.coco import COCO

    coco = COCO(str(tiny_data / ANNOTATIONS))
    assert [c["name"] for c in coco.loadCats(coco.getCatIds())] == list(class_names())
    assert len(coco.getImgIds()) == 8
    # The masks decode back to exactly the ground-truth ids they were written from.
    original = synthetic_observation(np.random.default_rng(3), 5, 128, 96)
    images, rebuilt = next(observations(tiny_data))
    assert [im["scene"] for im in images] == [0, 0]
    for a, b in zip(original.views, rebuilt.views):
        assert np.array_equal(a.seg, b.seg) and np.array_equal(a.rgb, b.rgb)
        assert np.allclose(a.depth, b.depth, atol=1e-3)
    data, _ = load_coco(tiny_data)
    first = data["images"][0]
    anns = coco.loadAnns(coco.getAnnIds(imgIds=[first["id"]], iscrowd=None))
    assert anns and all(a["area"] == coco.annToMask(a).sum() for a in anns)
    x, y, w, h = anns[0]["bbox"]
    m = coco.annToMask(anns[0])
    ys, xs = np.nonzero(m)
    assert (x, y, w, h) == (xs.min(), ys.min(), xs.max() - xs.min() + 1, ys.max() - ys.min() + 1)
    assert {a["iscrowd"] for a in data["annotations"]} <= {0, 1}


def test_small_instances_become_crowd_not_dropped(tmp_path):
    obs = synthetic_observation(np.random.default_rng(0), objects=3, width=64, height=48, cameras=1)
    seg = obs.views[0].seg.copy()
    seg[:2, :2] = 99  # a 4-pixel sliver of an extra object
    view = replace(obs.views[0], seg=seg)
    w = CocoWriter(tmp_path)
    w.add_view(1, "v", view, {**obs.object_classes, 99: "banana"}, min_area=10)
    w.save()
    anns = json.loads((tmp_path / ANNOTATIONS).read_text())["annotations"]
    sliver = [a for a in anns if a["object_id"] == 99]
    assert len(sliver) == 1 and sliver[0]["iscrowd"] == 1 and sliver[0]["area"] == 4


def test_targets_point_every_pixel_at_its_centre():
    ids = np.full((40, 50), -1, np.int64)
    ids[5:15, 5:25] = 0
    ids[20:38, 30:48] = 1
    t = make_targets(ids, np.array([3, 7]), np.array([False, False]), TargetConfig(50, 40, stride=1))
    assert t["semantic"][10, 10] == 3 and t["semantic"][30, 40] == 7 and t["semantic"][0, 0] == 0
    assert t["center"].max() == pytest.approx(1.0)
    # pixel + offset lands on the (rounded) centre of mass for every instance pixel
    yy, xx = np.nonzero(ids == 1)
    cx = xx + t["offset"][0][yy, xx] * OFFSET_SCALE
    cy = yy + t["offset"][1][yy, xx] * OFFSET_SCALE
    assert np.allclose(cx, round(xx.mean())) and np.allclose(cy, round(yy.mean()))


def test_offset_balance_gives_a_thin_object_more_say_per_pixel():
    ids = np.full((100, 100), -1, np.int64)
    ids[2:32, 2:32] = 0  # 900 pixels
    ids[50:52, 5:45] = 1  # a 2 x 40 sliver: 80 pixels
    classes, crowd = np.array([3, 7]), np.array([False, False])
    plain = make_targets(ids, classes, crowd, TargetConfig(100, 100, stride=1))["offset_weight"][0]
    assert set(np.unique(plain[ids >= 0])) == {1.0}  # per pixel: the big one has 11 times the say
    for power in (0.5, 1.0):
        w = make_targets(ids, classes, crowd, TargetConfig(100, 100, stride=1, offset_balance=power))[
            "offset_weight"
        ][0]
        assert w[ids < 0].max() == 0.0
        # (small_area 0.004 x 10,000 pixels / the instance's area) ** power, within 1/4..4
        assert np.allclose(w[ids == 1], (40 / 80) ** power) and np.allclose(
            w[ids == 0], max(0.25, (40 / 900) ** power)
        )
        assert w[ids == 0].sum() / w[ids == 1].sum() < 0.6 * 900 / 80


def test_inside_centres_move_a_spoons_centre_into_its_bowl():
    """``centre="inside"``: a spoon's centre of mass lies on its handle; its centre moves
    to the deepest pixel, the bowl's middle, and every offset points there. A box keeps
    its centre of mass within a pixel. ``train-seg --centre`` refuses other words."""
    ids = np.full((40, 60), -1, np.int64)
    yy, xx = np.mgrid[0:40, 0:60]
    ids[(yy - 20) ** 2 + (xx - 45) ** 2 <= 36] = 0  # the bowl: radius 6 around (45, 20)
    ids[19:22, 5:40] = 0  # the handle
    ids[2:12, 2:14] = 1  # a box
    classes, crowd = np.array([3, 7]), np.array([False, False])
    peaks = {
        c: {
            tuple(p)
            for p in np.argwhere(
                make_targets(ids, classes, crowd, TargetConfig(60, 40, stride=1, centre=c))["center"][0]
                == 1.0
            )
        }
        for c in ("mass", "inside")
    }
    assert (20, 34) in peaks["mass"] and (20, 45) in peaks["inside"]  # (row, column)
    box = lambda c: next(p for p in peaks[c] if p[0] < 15)
    assert max(abs(a - b) for a, b in zip(box("mass"), box("inside"))) <= 1
    t = make_targets(ids, classes, crowd, TargetConfig(60, 40, stride=1, centre="inside"))
    ys, xs = np.nonzero(ids == 0)
    assert np.allclose(xs + t["offset"][0][ys, xs] * OFFSET_SCALE, 45) and np.allclose(
        ys + t["offset"][1][ys, xs] * OFFSET_SCALE, 20
    )
    from smartx.training.train import TrainConfig

    with pytest.raises(SmartxError, match="--centre must be mass or inside"):
        TrainConfig(centre="middle")


def test_dataset_samples_have_training_shapes(tiny_data):
    ds = SegDataset(tiny_data, TargetConfig(64, 48, stride=2))
    s = ds[0]
    assert s["image"].shape == (3, 48, 64) and s["image"].dtype == torch.uint8
    assert (
        s["semantic"].shape == (24, 32)
        and s["center"].shape == (1, 24, 32)
        and s["offset"].shape == (2, 24, 32)
    )
    out = PanopticUNet(TINY)(torch.zeros(2, 3, 48, 64))
    assert out["semantic"].shape == (2, NUM_CLASSES + 1, 24, 32) and out["offset"].shape == (2, 2, 24, 32)


def test_crops_are_seeded_windows_of_the_full_sample(tiny_data):
    full = SegDataset(tiny_data, TargetConfig(64, 48, stride=2))
    crop = SegDataset(tiny_data, TargetConfig(64, 48, stride=2), crop=(32, 16))
    a, b = crop[0], crop[0]
    assert (
        a["image"].shape == (3, 16, 32) and a["semantic"].shape == (8, 16) and a["offset"].shape == (2, 8, 16)
    )
    assert torch.equal(a["image"], b["image"])  # the window is seeded by (seed, epoch, sample)
    image = full[0]["image"]
    windows = [
        (y, x)
        for y in range(48 - 16 + 1)
        for x in range(64 - 32 + 1)
        if torch.equal(image[:, y : y + 16, x : x + 32], a["image"])
    ]
    assert windows, "a crop is a window of the view at network resolution"
    first = [crop[i]["image"] for i in range(4)]
    crop.set_epoch(1)  # a new epoch, new windows
    assert any(not torch.equal(crop[i]["image"], first[i]) for i in range(4))
    with pytest.raises(SmartxError, match="--crop 96x16 must fit inside"):
        SegDataset(tiny_data, TargetConfig(64, 48, stride=2), crop=(96, 16))
    with pytest.raises(SmartxError, match="--crop 72x30 must fit inside --input-size 64x48"):
        TrainConfig(widths=TINY.widths, input_width=64, input_height=48, crop=(72, 30))
    with pytest.raises(SmartxError, match="--crop: input size 36x32 must be divisible by 8"):
        TrainConfig(widths=TINY.widths, input_width=64, input_height=48, crop=(36, 32))


def test_training_on_crops_runs_and_validates_on_whole_views(tiny_data, tmp_path):
    cfg = TrainConfig(
        epochs=2,
        batch_size=4,
        widths=TINY.widths,
        input_width=64,
        input_height=48,
        log_every=1,
        crop=(32, 32),
    )
    path = train(tiny_data, tmp_path / "run", val=tiny_data, config=cfg, progress=False)
    ckpt = read_checkpoint(path)
    assert tuple(ckpt["metadata"]["config"]["crop"]) == (32, 32)
    assert tuple(ckpt["input_size"]) == (64, 48)  # the network runs on whole views
    rows = [json.loads(l) for l in (tmp_path / "run" / "log.jsonl").read_text().splitlines()]
    assert [r["epoch"] for r in rows if r["kind"] == "epoch" and "val_ap50" in r] == [1, 2]


# ---------------------------------------------------------------- model and post-processing


def _semantic(h: int, w: int, regions) -> torch.Tensor:
    """Class probabilities: background everywhere but ``regions`` (class, rows, columns)."""
    sem = torch.full((NUM_CLASSES + 1, h, w), 0.001)
    sem[0] = 1.0
    for c, rows, cols in regions:
        sem[:, rows, cols] = 0.001
        sem[c, rows, cols] = 1.0
    return sem / sem.sum(0, keepdim=True)


def _blob_outputs():
    """Network outputs for two objects: class 4 on the left, class 9 on the right."""
    h, w = 48, 64
    sem = _semantic(h, w, [(4, slice(10, 30), slice(5, 25)), (9, slice(15, 40), slice(35, 60))])
    center = torch.zeros(1, h, w)
    center[0, 20, 15] = 0.9
    center[0, 27, 47] = 0.8
    yy, xx = torch.meshgrid(torch.arange(h).float(), torch.arange(w).float(), indexing="ij")
    left = xx < 30
    off = torch.stack([torch.where(left, 15 - xx, 47 - xx), torch.where(left, 20 - yy, 27 - yy)])
    return sem, center, off


def test_grouping_gives_one_instance_per_centre_at_full_size():
    sem, center, off = _blob_outputs()
    inst = instances_from_outputs(sem, center, off, (96, 128), PostConfig())
    assert len(inst) == 2
    assert inst.masks.shape == (2, 96, 128) and inst.fg_probs.shape == (2, 96, 128)
    assert sorted(inst.labels.tolist()) == [4, 9]
    assert np.allclose(inst.class_probs.sum(1), 1.0, atol=1e-5)
    assert (inst.scores >= SCORE_THRESHOLD).all() and (inst.scores <= 1).all()
    assert sorted(inst.masks.reshape(2, -1).sum(1).tolist()) == [4 * 20 * 20, 4 * 25 * 25]
    for m, fg, (x0, y0, x1, y1) in zip(inst.masks, inst.fg_probs, inst.boxes):
        outside = np.ones_like(fg, bool)
        outside[y0:y1, x0:x1] = False
        assert (fg[outside] == 0).all() and fg[m].min() > 0.5 and fg[m].mean() > 0.9


def test_score_threshold_drops_weak_centres():
    sem, center, off = _blob_outputs()
    center[0, 27, 47] = 0.3  # weak second peak: score 0.3 x confidence < 0.35
    inst = instances_from_outputs(sem, center, off, (48, 64), PostConfig(score_mode="product"))
    assert inst.labels.tolist() == [4]
    # the default geometric score sqrt(0.3 x ~1) = 0.55 keeps it; a 0.1 peak is no centre at all
    assert sorted(instances_from_outputs(sem, center, off, (48, 64)).labels.tolist()) == [4, 9]
    center[0, 27, 47] = 0.1
    assert instances_from_outputs(sem, center, off, (48, 64)).labels.tolist() == [4]


def test_class_penalty_keeps_a_thin_object_beside_a_big_one():
    """A thin class-9 strip whose offsets point at the big class-4 object beside it (the
    blur a stride-2 offset head gives a few-pixel-wide object) keeps its own centre once a
    vote to a centre of a class the pixel doubts counts farther; class-agnostic grouping
    (0) gives the strip to its neighbour."""
    h, w = 48, 64
    sem = _semantic(
        h, w, [(4, slice(10, 30), slice(5, 25)), (9, slice(10, 30), slice(25, 28))]
    )  # the strip touches the box's right side
    center = torch.zeros(1, h, w)
    center[0, 20, 15] = 0.9
    center[0, 20, 26] = 0.6
    yy, xx = torch.meshgrid(torch.arange(h).float(), torch.arange(w).float(), indexing="ij")
    off = torch.stack([15 - xx, 20 - yy])  # every vote lands on the box's centre
    blind = instances_from_outputs(sem, center, off, (h, w), PostConfig(class_penalty=0.0))
    assert blind.labels.tolist() == [4]  # the strip's centre got no pixels
    inst = instances_from_outputs(sem, center, off, (h, w), PostConfig())
    assert sorted(inst.labels.tolist()) == [4, 9]
    strip = inst.masks[inst.labels.tolist().index(9)]
    assert strip.sum() == 20 * 3 and strip[10:30, 25:28].all()
    with pytest.raises(SmartxError, match="class_penalty"):
        PostConfig(class_penalty=-1.0)


def _checkpoint(tmp_path: Path, **changes) -> Path:
    ckpt = make_checkpoint(PanopticUNet(TINY), {"test": True})
    ckpt.update(changes)
    path = tmp_path / "model.pt"
    save_checkpoint(ckpt, path)
    return path


def test_untrained_model_output_is_well_formed(tmp_path):
    seg = UNetSegmenter(_checkpoint(tmp_path))
    rgb = np.random.default_rng(0).integers(0, 255, (120, 160, 3), dtype=np.uint8)
    (inst,) = seg.predict([rgb])
    assert inst.masks.shape[1:] == (120, 160) and inst.class_probs.shape[1] == NUM_CLASSES + 1
    d = seg.describe()
    assert d["uses_ground_truth"] is False and d["format_version"] == FORMAT_VERSION


@pytest.mark.parametrize(
    "changes, message",
    [
        ({"format_version": FORMAT_VERSION + 1}, "format version"),
        ({"architecture": "yolact"}, "architecture"),
        ({"class_names": ["background", "a", "b"]}, "3 classes"),
    ],
)
def test_foreign_checkpoints_are_one_line_errors(tmp_path, changes, message):
    with pytest.raises(SmartxError, match=message) as e:
        read_checkpoint(_checkpoint(tmp_path, **changes))
    assert "\n" not in str(e.value)


def test_missing_or_garbage_checkpoint(tmp_path):
    with pytest.raises(SmartxError, match="does not exist"):
        UNetSegmenter(tmp_path / "nope.pt")
    (tmp_path / "junk.pt").write_text("not torch")
    with pytest.raises(SmartxError, match="not a readable"):
        UNetSegmenter(tmp_path / "junk.pt")


@pytest.mark.parametrize(
    "bad", [np.zeros((48, 64), np.uint8), np.zeros((48, 64, 4), np.uint8), np.zeros((48, 64, 3), np.float32)]
)
def test_wrong_image_shape_or_dtype(tmp_path, bad):
    seg = UNetSegmenter(_checkpoint(tmp_path))
    with pytest.raises(SmartxError, match="rgb must be"):
        seg.predict([bad])


# ---------------------------------------------------------------- training


def test_a_few_training_steps_reduce_the_loss(tiny_data, tmp_path):
    cfg = TrainConfig(
        epochs=6,
        batch_size=4,
        lr=5e-3,
        widths=TINY.widths,
        input_width=64,
        input_height=48,
        log_every=1,
        warmup=0.1,
    )
    path = train(tiny_data, tmp_path / "run", val=tiny_data, config=cfg, progress=False)
    rows = [json.loads(l) for l in (tmp_path / "run" / "log.jsonl").read_text().splitlines()]
    steps = [r["loss"] for r in rows if r["kind"] == "step"]
    assert len(steps) == 12
    assert np.mean(steps[-3:]) < 0.7 * np.mean(steps[:3])
    epochs = [r for r in rows if r["kind"] == "epoch"]
    assert len(epochs) == 6 and all("val_ap50" in r for r in epochs)
    assert (tmp_path / "run" / "loss.png").stat().st_size > 1000
    ckpt = read_checkpoint(path)
    assert ckpt["metadata"]["seed"] == 0 and ckpt["metadata"]["steps"] > 0 and "optimizer" not in ckpt
    # resume continues from the saved step; an existing run without --resume is refused
    with pytest.raises(SmartxError, match="--resume"):
        train(tiny_data, tmp_path / "run", config=cfg, progress=False)
    train(tiny_data, tmp_path / "run", config=replace(cfg, epochs=7), resume=True, progress=False)
    last = read_checkpoint(tmp_path / "run" / "checkpoint.pt")
    assert last["train_state"]["epoch"] == 7 and last["train_state"]["step"] == 14


def test_best_is_chosen_on_the_views_every_epoch_was_scored_on(tiny_data, tmp_path):
    cfg = TrainConfig(
        epochs=2, batch_size=4, widths=TINY.widths, input_width=64, input_height=48, val_images=2
    )
    train(tiny_data, tmp_path / "run", val=tiny_data, config=cfg, progress=False)
    rows = [json.loads(l) for l in (tmp_path / "run" / "log.jsonl").read_text().splitlines()]
    first, final = [r for r in rows if r["kind"] == "epoch"]
    # the last validation reports every view but selects on the same two as the first
    assert first["val_images"] == 2 and final["val_images"] > 2
    assert "val_ap50_selection" in final and "val_ap50_selection" not in first
    best = read_checkpoint(tmp_path / "run" / "checkpoint.pt")["train_state"]["best_ap50"]
    assert best == max(first["val_ap50"], final["val_ap50_selection"])


def test_a_run_interrupted_mid_epoch_resumes_where_it_stopped(tiny_data, tmp_path, monkeypatch):
    import torch

    import smartx.training.train as T

    cfg = TrainConfig(
        epochs=2, batch_size=2, widths=TINY.widths, input_width=64, input_height=48, log_every=1
    )
    straight = read_checkpoint(train(tiny_data, tmp_path / "a", config=cfg, progress=False))
    real, calls = T.losses, []

    def interrupt_third(*args):
        calls.append(1)
        if len(calls) == 3:
            raise KeyboardInterrupt
        return real(*args)

    monkeypatch.setattr(T, "losses", interrupt_third)
    with pytest.raises(KeyboardInterrupt):
        train(tiny_data, tmp_path / "b", config=cfg, progress=False)
    assert (
        read_checkpoint(tmp_path / "b" / "checkpoint.pt")["train_state"]["batch"] == 2
    )  # two batches of epoch 0 done
    monkeypatch.setattr(T, "losses", real)
    resumed = read_checkpoint(train(tiny_data, tmp_path / "b", config=cfg, resume=True, progress=False))
    # the same batches in the same order, each once: the same losses and the same weights
    # (BatchNorm's running statistics aside: the interrupted batch's forward had moved them)
    log = lambda run: [
        (r["step"], r["loss"])
        for r in map(json.loads, (tmp_path / run / "log.jsonl").read_text().splitlines())
        if r["kind"] == "step"
    ]
    assert log("b") == log("a") and resumed["train_state"]["step"] == straight["train_state"]["step"] == len(
        log("a")
    )
    weights = [
        k
        for k in straight["state_dict"]
        if not k.endswith(("running_mean", "running_var", "num_batches_tracked"))
    ]
    assert weights and all(torch.equal(resumed["state_dict"][k], straight["state_dict"][k]) for k in weights)


@pytest.mark.slow
def test_trained_checkpoint_finds_objects_in_a_rendered_scene(tmp_path):
    """Render a 3-object clutter in the simulator, overfit a tiny net on its views,
    and check the shipped inference path finds objects in a view."""
    from smartx.catalogue.classes import resolve_catalogue
    from smartx.sim.camera import CameraRig
    from smartx.sim.config import BackendConfig, RigConfig
    from smartx.sim.scene import ObjectSpec, SceneSpec, open_scene

    spec = SceneSpec(
        objects=(
            ObjectSpec("cracker_box", (-0.08, 0.0, 0.036), (0.7071068, 0.0, 0.0, 0.7071068)),
            ObjectSpec("tomato_soup_can", (0.06, 0.05, 0.051), (0.0, 0.0, 0.0, 1.0)),
            ObjectSpec("softball", (0.07, -0.07, 0.048), (0.0, 0.0, 0.0, 1.0)),
        )
    )
    rig = CameraRig.build(RigConfig(cameras=3, width=128, height=96))
    with open_scene("pybullet", BackendConfig(), resolve_catalogue(None)) as scene:
        scene.load(spec)
        obs = scene.observe(rig)
    writer = CocoWriter(tmp_path / "data")
    for k, v in enumerate(obs.views):
        assert len(np.unique(v.seg[v.seg >= 0])) >= 2
        for copy in range(4):  # augmentation makes each copy a different sample
            writer.add_view(
                4 * k + copy + 1, f"{v.name}_{copy}", v, obs.object_classes, min_area=20, scene=copy, render=0
            )
    writer.save()
    cfg = TrainConfig(
        epochs=40,
        batch_size=4,
        lr=1e-2,
        widths=(8, 16, 32),
        input_width=128,
        input_height=96,
        log_every=50,
        warmup=0.05,
    )
    path = train(tmp_path / "data", tmp_path / "run", config=cfg, progress=False)
    seg = UNetSegmenter(path, score_threshold=0.2)
    inst = seg.segment(obs)
    assert len(inst) == 3 and sum(len(i) for i in inst) >= 3
    assert all(i.masks.shape[1:] == (96, 128) for i in inst)


# ---------------------------------------------------------------- oracle


def test_oracle_noise_is_seeded():
    obs = synthetic_observation(np.random.default_rng(5), objects=10, width=160, height=120, cameras=3)
    a, b = OracleSegmenter(seed=1).segment(obs), OracleSegmenter(seed=1).segment(obs)
    c = OracleSegmenter(seed=2).segment(obs)
    for x, y in zip(a, b):
        assert (
            np.array_equal(x.masks, y.masks)
            and np.array_equal(x.class_probs, y.class_probs)
            and np.array_equal(x.fg_probs, y.fg_probs)
        )
    assert any(len(x) != len(z) or not np.array_equal(x.fg_probs, z.fg_probs) for x, z in zip(a, c))
    for inst in a:
        assert np.allclose(inst.class_probs.sum(1), 1.0, atol=1e-5)
        assert (inst.scores >= SCORE_THRESHOLD).all()
        for m, fg in zip(inst.masks, inst.fg_probs):
            assert fg[m].min() > 0.5 and fg[~m].max() <= 0.5


def test_oracle_misses_hidden_objects_and_blurs_edges():
    obs = synthetic_observation(np.random.default_rng(6), objects=4, width=160, height=120, cameras=2)
    v = obs.views[0]
    seg = v.seg.copy()
    seg[seg == 0] = -1
    seg[60:63, 80:83] = 0  # object 0 shrinks to 9 visible pixels in this view
    obs = Observation((replace(v, seg=seg), obs.views[1]), obs.renderer, obs.object_classes)
    found = 0
    for s in range(20):
        inst = OracleSegmenter(seed=s).segment(obs)[0]
        found += any((m & (seg == 0)).sum() > 4 for m in inst.masks)
        soft = inst.fg_probs[(inst.fg_probs > 0.05) & (inst.fg_probs < 0.95)]
        assert len(soft) > 0  # uncertain pixels exist near edges
    assert found == 0
    assert (
        OracleSegmenter().uses_ground_truth and "noise model" in OracleSegmenter().describe()["description"]
    )


# ---------------------------------------------------------------- evaluation


def test_perfect_predictions_score_one(tiny_data):
    res = evaluate_segmenter(GroundTruth(), tiny_data)
    assert res["ap50"] == pytest.approx(1.0) and res["ap"] == pytest.approx(1.0)
    assert res["count_f1"] == pytest.approx(1.0) or res["count_fp"] > 0  # crowd instances count as extra
    assert set(res["per_class"]) <= set(class_names()) and res["images"] == 8


def test_wrong_labels_show_in_the_confusion_table_and_not_in_class_agnostic_ap(tiny_data):
    """Every object found with its mask but called a mug, and the first of each view
    missed: AP50 collapses, class-agnostic AP50 does not, and the confusion table says why."""

    class AllMugs(GroundTruth):
        def segment(self, obs):
            out = []
            for inst in super().segment(obs):
                probs = np.zeros_like(inst.class_probs)
                probs[:, class_names().index("mug") + 1] = 1.0
                out.append(
                    Instances(inst.masks, probs, inst.scores, inst.boxes, inst.fg_probs).select(
                        np.arange(1, len(inst))
                    )
                )
            return out

    res = evaluate_segmenter(AllMugs(), tiny_data)
    assert res["ap50"] < 0.3 and res["ap50_agnostic"] > 0.7
    found = sum(n for row in res["confusion"].values() for d, n in row.items() if d != "missed")
    assert found > 0 and all(d in ("mug", "missed") for row in res["confusion"].values() for d in row)
    assert (
        sum(row.get("missed", 0) for row in res["confusion"].values()) >= res["images"]
    )  # one dropped a view at least


def test_depth_noise_reaches_the_segmenter_seeded_and_leaves_missing_depth_missing(tiny_data):
    """``depth_noise_mm`` perturbs every view's finite depth by about that much, the same
    for the same seed, and never fills in a pixel with no depth."""

    class Recorder(GroundTruth):
        def __init__(self):
            self.depths = []

        def segment(self, obs):
            self.depths += [v.depth.copy() for v in obs.views]
            return super().segment(obs)

    clean, noisy, again = Recorder(), Recorder(), Recorder()
    evaluate_segmenter(clean, tiny_data, max_images=2)
    res = evaluate_segmenter(noisy, tiny_data, max_images=2, depth_noise_mm=2.0, noise_seed=1)
    evaluate_segmenter(again, tiny_data, max_images=2, depth_noise_mm=2.0, noise_seed=1)
    assert res["depth_noise_mm"] == 2.0 and res["ap50"] == pytest.approx(1.0)  # the masks do not read depth
    for a, b, c in zip(clean.depths, noisy.depths, again.depths):
        seen = np.isfinite(a)
        assert seen.any() and np.array_equal(seen, np.isfinite(b))
        assert np.std(b[seen] - a[seen]) == pytest.approx(0.002, rel=0.1)
        assert np.array_equal(b, c)
    with pytest.raises(SmartxError, match="--depth-noise-mm"):
        evaluate_segmenter(clean, tiny_data, depth_noise_mm=-1.0)


def test_height_noise_augmentation_changes_the_height_channel_only():
    from smartx.training.dataset import AugmentConfig, augment

    rgb = np.random.default_rng(0).integers(0, 255, (48, 64, 3), np.uint8)
    ids = np.zeros((48, 64), np.int64)
    height = np.ones((48, 64), np.float32)
    plain = augment(rgb, ids, np.random.default_rng(5), AugmentConfig(zoom=0.0), height)
    noisy = augment(rgb, ids, np.random.default_rng(5), AugmentConfig(zoom=0.0, height_noise_mm=3.0), height)
    assert np.array_equal(plain[0], noisy[0]) and np.array_equal(plain[1], noisy[1])
    diff = noisy[2] - plain[2]
    assert 0 < np.std(diff) < 0.03  # at most 3 mm: 0.03 height units of 0.1 m
    with pytest.raises(SmartxError, match="needs --depth"):
        TrainConfig(depth_noise_mm=1.0)


def test_oracle_scores_below_perfect(tiny_data):
    res = evaluate_segmenter(OracleSegmenter(seed=0), tiny_data)
    assert 0.3 < res["ap50"] <= 1.0 and 0 <= res["ap"] <= res["ap50"] and res["uses_ground_truth"]


# ---------------------------------------------------------------- bad inputs


def test_folder_without_coco_json(tmp_path):
    with pytest.raises(SmartxError, match="no annotations.json"):
        SegDataset(tmp_path)
    with pytest.raises(SmartxError, match="does not exist"):
        evaluate_segmenter(OracleSegmenter(), tmp_path / "missing")


def test_empty_dataset(tmp_path):
    CocoWriter(tmp_path).save()
    with pytest.raises(SmartxError, match="no images"):
        SegDataset(tmp_path)
    with pytest.raises(SmartxError, match="no images"):
        train(tmp_path, tmp_path / "run", config=TrainConfig(epochs=1), progress=False)


def test_unknown_segmenter_options():
    from smartx.perception.segmentation.model import create as create_unet
    from smartx.perception.segmentation.oracle import create as create_oracle

    with pytest.raises(SmartxError, match="unknown oracle"):
        create_oracle(seed=1, noise=0)
    with pytest.raises(SmartxError, match="unknown unet"):
        create_unet(checkpoint="x.pt", colour=True)


# ---------------------------------------------------------------- simulator datasets


@pytest.mark.slow
def test_make_dataset_is_deterministic_and_resumes(tmp_path):
    from smartx.training.dataset import make_dataset

    kw = dict(seed=7, levels=("easy",), cameras=2, width=160, height=120, progress=False)
    a = tmp_path / "a"
    make_dataset(a, scenes=1, **kw)
    first = (a / "images" / "s00000_r0_overhead.png").stat().st_mtime_ns
    make_dataset(a, scenes=2, **kw)  # resumes: scene 0 is kept, scene 1 is added
    assert (a / "images" / "s00000_r0_overhead.png").stat().st_mtime_ns == first
    b = tmp_path / "b"
    make_dataset(b, scenes=2, **kw)
    ja, jb = (json.loads((d / ANNOTATIONS).read_text()) for d in (a, b))
    assert len(ja["images"]) == 4 and ja["images"] == jb["images"] and ja["annotations"] == jb["annotations"]
    assert all(a_["category_id"] in range(1, NUM_CLASSES + 1) for a_ in ja["annotations"])
    manifest = json.loads((a / "manifest.json").read_text())
    assert set(manifest["scenes"]) == {"0", "1"} and manifest["config"]["seed"] == 7
    with pytest.raises(SmartxError, match="other settings"):
        make_dataset(a, scenes=2, **{**kw, "seed": 8})


def test_missed_objects_tells_each_fate_apart():
    """scripts/missed_objects.py: the fate of a spoon under instances found, split,
    merged into a bigger one, labelled otherwise, or not seen at all."""
    import importlib.util

    spec = importlib.util.spec_from_file_location(
        "missed_objects", Path(__file__).parents[2] / "research" / "missed_objects.py"
    )
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    truth = np.zeros((20, 40), bool)
    truth[5:10, 5:35] = True  # a thin 5x30 object
    left, right, big = (np.zeros_like(truth) for _ in range(3))
    left[5:10, 5:19], right[5:10, 19:33], big[0:20, 0:40] = True, True, True
    score = np.array([0.9, 0.9])
    assert mod.fate(truth, "spoon", truth[None], ["spoon"], score[:1], 0.5) == "found"
    assert mod.fate(truth, "spoon", truth[None], ["spoon"], np.array([0.1]), 0.5) == "low score"
    assert mod.fate(truth, "spoon", truth[None], ["fork"], score[:1], 0.5) == "wrong class"
    assert mod.fate(truth, "spoon", np.stack([left, right]), ["spoon", "spoon"], score, 0.5) == "split"
    assert mod.fate(truth, "spoon", big[None], ["bowl"], score[:1], 0.5) == "merged"
    assert mod.fate(truth, "spoon", np.zeros((0, 20, 40), bool), [], score[:0], 0.5) == "background"
