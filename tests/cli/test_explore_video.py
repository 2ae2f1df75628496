"""``smartx explore --video``: the step pictures as a video, or one line and no episode."""

from __future__ import annotations

import cv2
from support import SPEC, run_main


def test_explore_writes_the_episode_as_a_video(tmp_path, monkeypatch):
    scene = tmp_path / "s.json"
    scene.write_text(SPEC.to_json())
    args = ["explore", str(scene), "--objects", "proxy", "--segmenter", "oracle", "--cameras", "2"]
    code, out, err = run_main(
        monkeypatch, *args, "--max-steps", "1", "--threshold", "0", "--out", str(tmp_path / "ep"),
        "--video", str(tmp_path / "ep.mp4"),
    )  # fmt: skip
    assert code == 0, err
    pictures = sorted(p.name for p in (tmp_path / "ep").glob("step_*.png"))
    cap = cv2.VideoCapture(str(tmp_path / "ep.mp4"))
    frames = int(cap.get(cv2.CAP_PROP_FRAME_COUNT))
    ok, first = cap.read()
    cap.release()
    picture = cv2.imread(str(tmp_path / "ep" / pictures[0]))
    assert frames == len(pictures) == 2 and ok and first.shape[1] >= picture.shape[1]
    assert "wrote the video" in out
    code, out, err = run_main(
        monkeypatch,
        *args,
        "--no-pictures",
        "--out",
        str(tmp_path / "ep2"),
        "--video",
        str(tmp_path / "v.mp4"),
    )
    assert code == 2 and "--video is made of the step pictures" in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "ep2").exists() and not (tmp_path / "v.mp4").exists()
