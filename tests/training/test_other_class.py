"""Objects outside the catalogue: make-dataset --distractors labels them "other" (28), a
segmenter trained on such data grows an "other" class (train-seg --init CHECKPOINT), and what it
calls "other" is reported as unknown, never counted as a catalogue class."""

from __future__ import annotations

import json

import numpy as np
import pytest

from smartx.catalogue.classes import NUM_CLASSES, OTHER, OTHER_INDEX, class_names
from smartx.core.errors import SmartxError
from smartx.perception.segmentation.model import (
    ModelConfig,
    PanopticUNet,
    make_checkpoint,
    model_from_checkpoint,
    read_checkpoint,
    save_checkpoint,
)
from smartx.training.train import load_init

SMALL = ModelConfig(widths=(8, 16, 32), input_width=64, input_height=48)


@pytest.mark.slow
def test_distractors_are_annotated_other_apart_from_the_catalogue_and_resume(tmp_path):
    from smartx.training.dataset import load_coco, make_dataset, observations
    from smartx.training.eval_seg import evaluate_segmenter

    kw = dict(seed=5, levels=("normal",), cameras=2, width=160, height=120, progress=False, distractors=3)
    a, b = tmp_path / "a", tmp_path / "b"
    make_dataset(a, scenes=1, **kw)
    make_dataset(a, scenes=2, **kw)  # resumed
    make_dataset(b, scenes=2, **kw)
    ca, cb = load_coco(a)[0], load_coco(b)[0]
    assert ca["annotations"] == cb["annotations"]
    assert ca["categories"][-1] == {"id": OTHER_INDEX, "name": OTHER, "supercategory": "distractor"}
    others = [x for x in ca["annotations"] if x["category_id"] == OTHER_INDEX]
    assert others and all(x["object_id"] >= 100_000 for x in others)
    assert json.loads((a / "manifest.json").read_text())["config"]["distractors"] == 3
    for _, obs in observations(a):  # ground truth: distractors apart from the catalogue's objects
        assert obs.distractors and not set(obs.distractors) & set(obs.object_classes)
        assert OTHER not in obs.object_classes.values()

    class Nothing:  # a segmenter that finds nothing: every true object is a miss
        name, uses_ground_truth = "nothing", False

        def segment(self, observation):
            from smartx.perception.segmentation.base import Instances

            return [Instances.empty(*v.depth.shape) for v in observation.views]

    result = evaluate_segmenter(Nothing(), a)
    known = [x for x in ca["annotations"] if not x["iscrowd"] and x["category_id"] <= NUM_CLASSES]
    assert result["count_other_true"] == sum(not x["iscrowd"] for x in others) > 0
    assert result["count_fn"] == len(known) and result["count_other_found"] == 0


def test_distractors_out_of_range_are_refused():
    from smartx.training.dataset import DatasetConfig

    with pytest.raises(SmartxError, match="--distractors must be in 0..12"):
        DatasetConfig(scenes=1, seed=0, distractors=13)


def test_a_checkpoint_grows_an_other_class_when_fine_tuned_on_distractors(tmp_path):
    import torch

    torch.manual_seed(0)
    old = make_checkpoint(PanopticUNet(SMALL), {"seed": 0})
    assert old["class_names"][-1] != OTHER
    model = PanopticUNet(ModelConfig(**{**SMALL.__dict__, "num_classes": OTHER_INDEX + 1}))
    load_init(model, old, "old.pt")
    grown = [k for k, v in old["state_dict"].items() if v.shape != model.state_dict()[k].shape]
    assert grown  # the semantic head's last convolution: weight and bias
    for key in grown:
        was, now = old["state_dict"][key], model.state_dict()[key]
        assert torch.equal(now[:-1], was) and torch.allclose(now[-1], was[1:].mean(0))
    path = tmp_path / "other.pt"
    save_checkpoint(make_checkpoint(model, {"seed": 0}), path)
    ckpt = read_checkpoint(path)
    assert ckpt["class_names"][-1] == OTHER
    assert model_from_checkpoint(ckpt).config.num_classes == OTHER_INDEX + 1
    with pytest.raises(SmartxError, match="weight"):  # another architecture does not fit
        load_init(
            PanopticUNet(ModelConfig(widths=(8, 16, 64), input_width=64, input_height=48)), old, "old.pt"
        )


def test_a_checkpoint_with_more_classes_than_the_catalogue_and_other_is_refused(tmp_path):
    ckpt = make_checkpoint(PanopticUNet(SMALL), {"seed": 0})
    ckpt["class_names"] = [*ckpt["class_names"], OTHER, "spare"]
    save_checkpoint(ckpt, tmp_path / "m.pt")
    with pytest.raises(SmartxError, match="30 classes"):
        read_checkpoint(tmp_path / "m.pt")


def test_what_a_segmenter_calls_other_is_unknown_never_counted():
    from smartx.perception.recognition.fusion import Partition, RecognitionConfig, merge

    def part(x: float, cls: int, view: int) -> Partition:
        probs = np.full(OTHER_INDEX + 1, 0.01)
        probs[cls] = 1 - 0.01 * OTHER_INDEX
        g = np.mgrid[0:4, 0:4, 0:3].reshape(3, -1).T * 0.01
        return Partition((g + [x, 0.0, 0.0]).astype(np.float32), probs, 0.9, view, 0)

    parts = [part(0.0, OTHER_INDEX, 0), part(0.0, OTHER_INDEX, 1), part(0.3, 3, 0), part(0.3, 3, 1)]
    rec = merge(parts, RecognitionConfig())
    assert [o.class_name for o in rec.unknown] == [OTHER] and len(rec.unknown[0].members) == 2
    assert rec.unknown[0].nearest_class in class_names()
    assert [o.class_index for o in rec.objects] == [3] and OTHER not in rec.counts


def test_two_pieces_of_one_view_called_other_meet_the_size_guard_not_an_index_error():
    """v2's guard against joining two pieces of one view weighs their union against their
    voted class's size; "other" has the catalogue's largest."""
    from smartx.perception.recognition.fusion import Partition, RecognitionConfig, class_extents, merge

    assert class_extents().shape == (OTHER_INDEX + 1, 3) and class_extents()[OTHER_INDEX].min() > 0
    probs = np.full(OTHER_INDEX + 1, 0.01)
    probs[OTHER_INDEX] = 1 - 0.01 * OTHER_INDEX
    g = (np.mgrid[0:4, 0:4, 0:3].reshape(3, -1).T * 0.01).astype(np.float32)
    parts = [Partition(g, probs, 0.9, 0, 0), Partition(g + [0.045, 0, 0], probs, 0.9, 0, 1)]
    parts += [Partition(g + [0.02, 0, 0], probs, 0.9, 1, 0)]  # another view sees both as one
    rec = merge(parts, RecognitionConfig())
    assert len(rec.unknown) == 1 and not rec.objects


def test_a_fine_tune_of_a_checkpoint_with_other_keeps_it_on_data_without_distractors(tmp_path):
    """The shipped segmenter has "other": fine-tuning it on simulated sets alone keeps the class
    (the data has no "other" pixels; the head is not cut to 28)."""
    from smartx.training.config import TrainConfig
    from smartx.training.dataset import SegDataset, TargetConfig, write_synthetic_dataset
    from smartx.training.train import train

    data = tmp_path / "tiny"
    write_synthetic_dataset(data, scenes=2, seed=3, objects=3, width=64, height=48, min_area=10)
    assert SegDataset(data, TargetConfig(64, 48)).num_classes == NUM_CLASSES + 1
    assert SegDataset(data, TargetConfig(64, 48), other=True).class_pixel_counts().shape == (OTHER_INDEX + 1,)
    start = tmp_path / "start.pt"
    config = TrainConfig(epochs=1, batch_size=2, widths=SMALL.widths, input_width=64, input_height=48)
    model = PanopticUNet(ModelConfig(**{**SMALL.__dict__, "num_classes": OTHER_INDEX + 1}))
    save_checkpoint(make_checkpoint(model, {"seed": 0}), start)
    done = train(
        data, tmp_path / "run", config=TrainConfig(**{**config.__dict__, "init": str(start)}), progress=False
    )
    assert read_checkpoint(done)["class_names"][-1] == OTHER
