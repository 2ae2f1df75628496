"""Step pictures say what they show (titles, the step, the counts, a colour bar, a wrapped
caption), the overview is labelled, and episodes become videos (OpenCV: MP4, else GIF)."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from smartx.core.errors import SmartxError
from smartx.decision.strategies.base import Decision
from smartx.sim.camera import TopDownGrid
from smartx.sim.scene import Intrinsics, Observation, Push, View
from smartx.viz import video
from smartx.viz.pictures import PANEL_H, TITLE_H, colour_bar, header_lines, step_image, step_image_height
from smartx.viz.render import overview

GRID = TopDownGrid()


class _Unc:
    def __init__(self, total):
        self.total = total


def _observation() -> Observation:
    rng = np.random.default_rng(0)
    pose = np.diag([1.0, -1.0, -1.0, 1.0])  # OpenCV's camera looking down (z forward = world -z)
    pose[2, 3] = 1.0  # one metre above the table

    def view(name):
        return View(
            name=name,
            rgb=rng.integers(0, 255, (48, 64, 3), dtype=np.uint8),
            depth=np.full((48, 64), 1.0, np.float32),
            seg=np.zeros((48, 64), np.int32),
            intrinsics=Intrinsics(64, 48, 45.0, 45.0, 31.5, 23.5),
            T_world_cam=pose,
        )

    return Observation(views=(view("overhead"), view("side1")), renderer="test")


def _unc():
    u = np.zeros(GRID.shape, np.float32)
    u[200:260, 300:360] = 2.0
    return _Unc(u)


def _rows_with_text(band: np.ndarray) -> int:
    """Rows of ``band`` with white (text) pixels, counted in lines of text."""
    bright = (band.min(axis=2) > 200).any(axis=1)
    return int(np.count_nonzero(np.diff(bright.astype(int)) == 1))


def test_a_step_picture_has_a_header_titles_a_colour_bar_and_a_wrapped_caption():
    obs, unc = _observation(), _unc()
    push = Push((0.0, 0.0), 0.0, 0.1)
    short = step_image(obs, unc, GRID, Decision(push, "towards the peak"), True, step=3, counts={"mug": 2})
    long_reason = "towards the most uncertain square, " * 12
    long = step_image(obs, unc, GRID, Decision(push, long_reason), True, step=3, counts={"mug": 2})
    assert short.shape[1] == long.shape[1] and long.shape[0] > short.shape[0]  # the caption wraps
    header, footer = 68, 34  # two lines of 29 px at 0.7 and one of 24 at 0.55, each band + 10 px
    assert short.shape[0] == header + TITLE_H + PANEL_H + footer == step_image_height()
    assert _rows_with_text(short[:header]) == 2  # the step and its count; the counts per class
    titles = short[header : header + TITLE_H, :300]  # the first panel's title: white on a dark band
    assert titles.mean() < 80 and _rows_with_text(titles) == 1
    assert _rows_with_text(short[-footer:]) == 1
    assert _rows_with_text(long[header + TITLE_H + PANEL_H :]) > 1


def test_the_header_counts_the_answer_and_this_looks_unknowns():
    counts = {"mug": 2, "bowl": 1}
    assert header_lines(3, counts) == ["step 3: 3 objects counted", "1 bowl, 2 mug"]
    assert header_lines(3, counts, unknown=2)[0] == "step 3: 3 objects counted, 2 unknown in this look"
    assert header_lines(None, None, unknown=2) == ["this look", ""]


def test_the_colour_bar_runs_from_dark_to_bright_and_is_labelled():
    bar = colour_bar(2.0)
    assert bar.shape == (PANEL_H, 64, 3)
    ramp = bar[10:-10, 4:20].astype(int).sum(axis=2).mean(axis=1)
    assert ramp[0] > ramp[-1] + 300  # bright at the top (the peak), dark at the bottom (0)
    assert (bar[:, 23:].min(axis=2) > 200).any()  # the labels


def test_the_overview_titles_its_columns_and_names_its_rows():
    obs = _observation()
    sheet = overview(obs.views)
    assert sheet.shape == (34 + 2 * 24, 3 * 32, 3)
    assert (sheet[:34].min(axis=2) > 200).any()  # the column titles


def _frames(n=3):
    return [np.full((61 + 10 * i, 81, 3), 40 * i, np.uint8) for i in range(n)]


def test_a_video_holds_every_frame_and_leaves_nothing_else(tmp_path):
    path = video.write_video(tmp_path / "ep.mp4", _frames())
    assert path == tmp_path / "ep.mp4" and sorted(p.name for p in tmp_path.iterdir()) == ["ep.mp4"]
    cap = cv2.VideoCapture(str(path))
    assert int(cap.get(cv2.CAP_PROP_FRAME_COUNT)) == 3 and int(cap.get(cv2.CAP_PROP_FRAME_HEIGHT)) == 82
    cap.release()
    gif = video.write_video(tmp_path / "ep.gif", _frames())
    ok, animation = cv2.imreadanimation(str(gif))
    assert ok and len(animation.frames) == 3


def test_without_an_mp4_encoder_the_video_is_a_gif(tmp_path, monkeypatch):
    monkeypatch.setattr(video, "_mp4", lambda path, frames, fps: None)
    assert video.write_video(tmp_path / "ep.mp4", _frames()) == tmp_path / "ep.gif"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["ep.gif"]


def test_bad_video_paths_are_one_line(tmp_path):
    with pytest.raises(SmartxError, match=r"must end in \.mp4 or \.gif"):
        video.write_video(tmp_path / "ep.avi", _frames())
    with pytest.raises(SmartxError, match="no pictures"):
        video.write_video(tmp_path / "ep.mp4", [])
    assert not list(tmp_path.iterdir())
