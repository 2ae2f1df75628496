"""An episode as a video: its step pictures, one a second, through OpenCV (no other encoder).

MP4 is MPEG-4 Part 2 (``mp4v``: the codec OpenCV's wheels can write; plays in VLC, mpv and
most desktop players, not in every browser); GIF when the path asks for it or when this
OpenCV cannot write MP4.
"""

from __future__ import annotations

import os
import shutil
import tempfile
from pathlib import Path

import cv2
import numpy as np

from smartx.core.errors import SmartxError
from smartx.core.files import disk_full

SUFFIXES = (".mp4", ".gif")
FPS = 1.0  # a step a second: long enough to read the header and the caption


def write_video(path: str | Path, frames: list[np.ndarray], fps: float = FPS) -> Path:
    """Write the RGB ``frames`` (padded to the largest, black) to ``path``, all or nothing;
    returns the file written: ``path``, or ``path`` with ``.gif`` when MP4 cannot be written."""
    path = Path(path)
    if path.suffix.lower() not in SUFFIXES:
        raise SmartxError(f"--video {path}: the file must end in .mp4 or .gif")
    if not frames:
        raise SmartxError(f"--video {path}: the episode has no pictures to make a video of")
    h = max(f.shape[0] for f in frames)
    w = max(f.shape[1] for f in frames)
    h, w = h + h % 2, w + w % 2  # even sizes: what video codecs take
    padded = [np.pad(f, ((0, h - f.shape[0]), (0, w - f.shape[1]), (0, 0))) for f in frames]
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(dir=path.parent, prefix=".video-"))
    try:
        written = _mp4(tmp / "video.mp4", padded, fps) if path.suffix.lower() == ".mp4" else None
        if written is None:
            path = path.with_suffix(".gif")
            written = _gif(tmp / "video.gif", padded, fps)
        os.replace(written, path)
    except OSError as e:
        raise disk_full(e, path) from None
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return path


def _mp4(path: Path, frames: list[np.ndarray], fps: float) -> Path | None:
    h, w = frames[0].shape[:2]
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter.fourcc(*"mp4v"), fps, (w, h))
    if not writer.isOpened():
        return None  # no MPEG-4 encoder in this OpenCV build: the caller falls back to GIF
    try:
        for f in frames:
            writer.write(np.ascontiguousarray(f[..., ::-1]))  # OpenCV writes BGR
    finally:
        writer.release()
    return path if path.exists() and path.stat().st_size > 0 else None


def _gif(path: Path, frames: list[np.ndarray], fps: float) -> Path:
    animation = cv2.Animation()
    # GIFs are 256 colours: half-size frames keep them small and the text still readable
    animation.frames = [
        np.ascontiguousarray(cv2.resize(f, None, fx=0.5, fy=0.5, interpolation=cv2.INTER_AREA)[..., ::-1])
        for f in frames
    ]
    animation.durations = [int(1000 / fps)] * len(frames)
    animation.loop_count = 0  # loop for ever
    if not cv2.imwriteanimation(str(path), animation):
        raise SmartxError(f"--video {path.name}: OpenCV could not write a GIF")
    return path


def episode_video(folder: str | Path, episode: dict, path: str | Path, fps: float = FPS) -> Path:
    """The step pictures ``episode`` names (written under ``folder``) as a video at ``path``."""
    folder = Path(folder)
    frames = []
    for step in episode["steps"]:
        name = step.get("picture")
        if not name:
            continue
        image = cv2.imread(str(folder / name), cv2.IMREAD_COLOR)
        if image is None:
            raise SmartxError(f"--video: cannot read the step picture {folder / name}")
        frames.append(image[..., ::-1])
    return write_video(path, frames, fps)
