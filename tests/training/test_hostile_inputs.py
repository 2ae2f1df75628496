"""A dataset, a checkpoint or a train-seg option from someone else: refused in one line naming
the file and field (exit 2), before anything large is allocated or anything is written."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from support import bomb_png, run_main

from smartx.perception.segmentation.model import ModelConfig, PanopticUNet, make_checkpoint, save_checkpoint
from smartx.training.dataset import ANNOTATIONS, write_synthetic_dataset


@pytest.fixture
def data(tmp_path) -> Path:
    return write_synthetic_dataset(
        tmp_path / "data", scenes=1, seed=0, objects=3, width=64, height=48, min_area=10
    ).parent


def _edit(data: Path, fn) -> None:
    path = data / ANNOTATIONS
    coco = json.loads(path.read_text())
    coco = fn(coco) or coco
    path.write_text(json.dumps(coco))


def _set(*keys, value):
    def fn(coco):
        node = coco
        for k in keys[:-1]:
            node = node[k]
        node[keys[-1]] = value

    return fn


def _drop(*keys):
    def fn(coco):
        node = coco
        for k in keys[:-1]:
            node = node[k]
        del node[keys[-1]]

    return fn


COCO_DAMAGE = [
    (lambda c: [c], "expected a JSON object, got a list"),
    (_drop("categories", 0, "id"), "categories[0]: 'id' is a required property"),
    (
        _set("annotations", 0, "segmentation", value="abc"),
        "annotations[0].segmentation: 'abc' is not of type 'object'",
    ),
    (
        _set("annotations", 0, "category_id", value=99),
        "annotations[0].category_id: 99 is greater than the maximum of 28",
    ),
    (
        _set("annotations", 0, "category_id", value=28),
        "annotations[0].category_id: 28 is not a category here",
    ),
    (_set("images", 0, "width", value=10**9), "images[0].width: 1000000000 is greater than the maximum"),
    (_set("annotations", 0, "image_id", value=12345), "annotations[0].image_id: no image has id 12345"),
    (_set("annotations", 0, "segmentation", "size", value=[4, 4]), "annotations[0].segmentation.size"),
    (_set("images", 0, "id", value="one"), "images[0].id: 'one' is not of type 'integer'"),
    (_set("images", value=[]), "the dataset has no images"),
]


@pytest.mark.parametrize("damage, says", COCO_DAMAGE)
def test_eval_seg_refuses_a_malformed_coco_file_in_one_line(data, tmp_path, monkeypatch, damage, says):
    _edit(data, damage)
    code, out, err = run_main(monkeypatch, "eval-seg", "--data", str(data), "--segmenter", "oracle")
    assert code == 2, err + out
    line = err.strip()
    assert len(line.splitlines()) == 1 and line.startswith("error: ") and str(data / ANNOTATIONS) in line
    assert says in line, line


def test_a_mask_whose_runs_do_not_cover_its_image_is_one_line(data, monkeypatch):
    _edit(data, _set("annotations", 0, "segmentation", "counts", value="PReb8"))  # 9 million pixels' runs
    code, _, err = run_main(monkeypatch, "eval-seg", "--data", str(data), "--segmenter", "oracle")
    assert code == 2 and "segmentation" in err and len(err.strip().splitlines()) == 1, err


def test_a_missing_image_is_one_line_without_opencvs_warning(data, monkeypatch, capfd):
    next((data / "images").glob("*.png")).unlink()
    code, _, err = run_main(monkeypatch, "eval-seg", "--data", str(data), "--segmenter", "oracle")
    assert code == 2 and "does not exist" in err and len(err.strip().splitlines()) == 1, err
    assert "WARN" not in capfd.readouterr().err


def test_a_png_bomb_in_a_dataset_is_refused_before_decoding(data, monkeypatch):
    next((data / "images").glob("*.png")).write_bytes(bomb_png(20000, 20000))
    code, _, err = run_main(monkeypatch, "eval-seg", "--data", str(data), "--segmenter", "oracle")
    assert code == 2 and "is 20000x20000, the intrinsics say 64x48" in err, err


@pytest.mark.parametrize(
    "args, says",
    [
        (["--input-size", "100000x100000"], "--input-size 100000x100000: each side must be in 32..4096"),
        (["--device", "bogus"], "--device must be cpu, cuda or cuda:N, got 'bogus'"),
    ],
)
def test_train_seg_refuses_absurd_options_before_writing(data, tmp_path, monkeypatch, args, says):
    out = tmp_path / "run"
    code, _, err = run_main(monkeypatch, "train-seg", "--data", str(data), "--out", str(out), *args)
    assert code == 2 and says in err and len(err.strip().splitlines()) == 1, err
    assert not out.exists()


def _checkpoint(tmp_path: Path, **changes) -> Path:
    config = ModelConfig(widths=(8, 16, 32), input_width=64, input_height=48)
    ckpt = make_checkpoint(PanopticUNet(config), {"seed": 0})
    ckpt.update(changes)
    path = tmp_path / "model.pt"
    save_checkpoint(ckpt, path)
    return path


@pytest.mark.parametrize(
    "changes, says",
    [
        ({"input_size": [10**6, 10**6]}, "input_size 1000000x1000000: each side must be in 32..4096"),
        ({"input_size": "big"}, "input_size must be [width, height]"),
        ({"metadata": [1, 2]}, "metadata is list, not a dictionary"),
        ({"hyper_params": "x"}, "hyper_params is str, not a dictionary"),
    ],
)
def test_a_data_only_checkpoint_with_absurd_metadata_is_one_line(data, tmp_path, monkeypatch, changes, says):
    path = _checkpoint(tmp_path, **changes)
    code, _, err = run_main(monkeypatch, "eval-seg", "--data", str(data), "--model", str(path))
    assert code == 2 and says in err and len(err.strip().splitlines()) == 1, err


def test_a_plain_pickle_checkpoint_is_refused_without_torchs_warning(data, tmp_path, monkeypatch, recwarn):
    import pickle

    path = tmp_path / "plain.pt"
    path.write_bytes(pickle.dumps({"format_version": 1}))
    code, _, err = run_main(monkeypatch, "eval-seg", "--data", str(data), "--model", str(path))
    assert code == 2 and len(err.strip().splitlines()) == 1, err
    assert not [w for w in recwarn if issubclass(w.category, UserWarning)]
