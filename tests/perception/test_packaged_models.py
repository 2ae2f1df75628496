"""The checkpoints that ship with smartx, and --model NAME."""

from __future__ import annotations

from pathlib import Path

from smartx.catalogue.classes import OTHER
from smartx.cli.options import packaged_model
from smartx.perception.segmentation.model import UNetSegmenter, read_checkpoint
from smartx.perception.segmentation.registry import REAL_MODEL, SHIPPED_MODEL


def test_the_real_camera_model_has_an_other_class_the_shipped_one_not():
    assert read_checkpoint(REAL_MODEL)["class_names"][-1] == OTHER
    assert read_checkpoint(SHIPPED_MODEL)["class_names"][-1] != OTHER
    assert UNetSegmenter(REAL_MODEL).describe()["other_class"] is True


def test_model_names_a_packaged_checkpoint_unless_a_file_has_that_name(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert packaged_model(Path("real")) == REAL_MODEL and packaged_model(Path("shipped")) == SHIPPED_MODEL
    (tmp_path / "real").write_bytes(b"")
    assert packaged_model(Path("real")) == Path("real")
    assert packaged_model(None) is None
