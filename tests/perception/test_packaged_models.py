"""The checkpoint that ships with smartx, and --model NAME."""

from __future__ import annotations

from pathlib import Path

from smartx.catalogue.classes import OTHER
from smartx.cli.options import packaged_model
from smartx.perception.segmentation.model import UNetSegmenter, read_checkpoint
from smartx.perception.segmentation.registry import SHIPPED_MODEL


def test_the_shipped_model_has_an_other_class():
    assert read_checkpoint(SHIPPED_MODEL)["class_names"][-1] == OTHER
    assert UNetSegmenter(SHIPPED_MODEL).describe()["other_class"] is True


def test_model_names_the_packaged_checkpoint_unless_a_file_has_that_name(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert packaged_model(Path("shipped")) == SHIPPED_MODEL
    (tmp_path / "shipped").write_bytes(b"")
    assert packaged_model(Path("shipped")) == Path("shipped")
    assert packaged_model(None) is None
