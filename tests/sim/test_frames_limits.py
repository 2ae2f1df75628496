"""A frames folder's images are sized from their headers before a pixel is decoded: a PNG
bomb, or views adding up to more than one look may hold, is refused in one line, at once."""

from __future__ import annotations

import json
import time
from pathlib import Path

import numpy as np
import pytest
from support import bomb_png, tiny_frames

from smartx.core.errors import SmartxError
from smartx.core.files import write_png
from smartx.sim.frames import FRAMES_FILE, MAX_LOOK_PIXELS, MAX_VIEW_PIXELS, read_frames


def _doc(folder: Path) -> dict:
    return json.loads((folder / FRAMES_FILE).read_text())


def test_a_png_bomb_is_refused_from_its_header_before_it_is_decoded(tmp_path):
    folder = tiny_frames(tmp_path)
    (folder / "overhead_rgb.png").write_bytes(bomb_png(30000, 30000))  # ~2.6 MB, 2.7 GB decoded
    start = time.perf_counter()
    with pytest.raises(SmartxError, match=r"is 30000x30000, the intrinsics say 64x48"):
        read_frames(folder)
    assert time.perf_counter() - start < 2.0  # decoding it takes tens of seconds


def test_a_bomb_the_intrinsics_agree_with_is_refused_by_the_per_view_cap(tmp_path):
    folder = tiny_frames(tmp_path)
    doc = _doc(folder)
    doc["views"][0]["intrinsics"].update(width=8192, height=8192, cx=4096, cy=4096)
    (folder / FRAMES_FILE).write_text(json.dumps(doc))
    with pytest.raises(SmartxError, match=r"views\[0\]\.intrinsics: 8192x8192 is more pixels than one view"):
        read_frames(folder)


def test_views_adding_up_to_more_than_one_look_are_refused_before_any_image_is_read(tmp_path, monkeypatch):
    folder = tiny_frames(tmp_path, n=5)
    doc = _doc(folder)
    for v in doc["views"]:
        v["intrinsics"].update(width=4096, height=3072, cx=2048, cy=1536)
    (folder / FRAMES_FILE).write_text(json.dumps(doc))
    import smartx.sim.frames as F

    monkeypatch.setattr(F, "read_png", lambda *a: pytest.fail("an image was opened"))
    with pytest.raises(SmartxError, match="more than one look may hold"):
        read_frames(folder)
    assert 5 * 4096 * 3072 > MAX_LOOK_PIXELS >= 4 * MAX_VIEW_PIXELS


def test_an_npy_depth_of_the_wrong_shape_is_refused_from_its_header(tmp_path):
    folder = tiny_frames(tmp_path)
    np.save(folder / "d.npy", np.zeros((2, 3), np.float32))
    doc = _doc(folder)
    doc["views"][0]["depth"] = "d.npy"
    (folder / FRAMES_FILE).write_text(json.dumps(doc))
    with pytest.raises(SmartxError, match=r"d.npy is 3x2, the intrinsics say 64x48"):
        read_frames(folder)


@pytest.mark.parametrize(
    "field, value, says",
    [
        (("workspace", "size_x"), 1e9, "workspace.size_x: expected at most 10"),
        (("views", 0, "intrinsics", "fx"), 1e-300, "fx and fy must be at least 1 pixel"),
        (("views", 0, "intrinsics", "fy"), 1e300, "intrinsics.fy: expected at most"),
        (("views", 0, "intrinsics", "cx"), 1e12, "intrinsics.cx: expected a pixel position"),
    ],
)
def test_frames_json_numbers_have_upper_bounds(tmp_path, field, value, says):
    folder = tiny_frames(tmp_path)
    doc = _doc(folder)
    node = doc
    for k in field[:-1]:
        node = node[k]
    node[field[-1]] = value
    (folder / FRAMES_FILE).write_text(json.dumps(doc))
    with pytest.raises(SmartxError, match=says):
        read_frames(folder)


@pytest.mark.parametrize("kind", ["folder", "fifo"])
def test_a_folder_or_fifo_where_a_png_should_be_says_what_it_is(tmp_path, kind):
    import os

    folder = tiny_frames(tmp_path)
    (folder / "overhead_rgb.png").unlink()
    if kind == "folder":
        (folder / "overhead_rgb.png").mkdir()
    else:
        os.mkfifo(folder / "overhead_rgb.png")
    with pytest.raises(SmartxError, match="is a folder" if kind == "folder" else "not a regular file"):
        read_frames(folder)


def test_write_png_and_the_reader_agree(tmp_path):
    write_png(tmp_path / "a.png", np.zeros((3, 5, 3), np.uint8))
    from smartx.core.safe_io import image_size

    assert image_size((tmp_path / "a.png").read_bytes(), "a.png") == (5, 3)
