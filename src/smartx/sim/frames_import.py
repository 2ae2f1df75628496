"""``smartx frames import``: a folder of recorded ``*-color.png`` / ``*-depth.png`` pairs
(the layout of most RGB-D recorders and datasets) as frames folders ``recognise`` reads.

Each pair is one look of one camera, posed by nothing: ``recognise`` fits the table plane.
One pair gives one frames folder; several give one frames folder per look, in the order of
their names (a sequence of looks across pushes), named after the pair's prefix.

The intrinsics JSON takes the common layouts: ``fx, fy, cx, cy`` (or RealSense's ``ppx,
ppy``) with ``width, height``; a 3x3 ``K`` / ``camera_matrix`` (rows); or Open3D's
``intrinsic_matrix`` (9 numbers, column-major) with ``width, height``. Depth pixels are
integers times ``depth_scale`` metres (0.001: millimetres, RealSense's default).
"""

from __future__ import annotations

import re
import shutil
import tempfile
from pathlib import Path

import numpy as np

from smartx.core.errors import SmartxError
from smartx.core.safe_io import read_json
from smartx.sim.frames import MAX_SIDE, read_png, write_frames
from smartx.sim.scene import Intrinsics, View, Workspace

COLOR, DEPTH = "-color.png", "-depth.png"
MAX_LOOKS = 10_000
PREFIX = re.compile(r"[A-Za-z0-9_.-]{1,64}")


def read_intrinsics(path: Path) -> Intrinsics:
    """One camera's intrinsics from the common JSON layouts; one-line errors naming the field."""
    doc = read_json(path, "intrinsics file", max_bytes=1 << 20)

    def num(key: str, value) -> float:
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not np.isfinite(value):
            raise SmartxError(f"{path}: {key}: expected a number, got {value!r}")
        return float(value)

    def size(key: str) -> int:
        v = doc.get(key)
        if not isinstance(v, int) or isinstance(v, bool) or not 1 <= v <= MAX_SIDE:
            raise SmartxError(f"{path}: {key}: expected a whole number of pixels in 1..{MAX_SIDE}, got {v!r}")
        return v

    if "intrinsic_matrix" in doc:  # Open3D: column-major
        m = doc["intrinsic_matrix"]
        if not isinstance(m, list) or len(m) != 9:
            raise SmartxError(f"{path}: intrinsic_matrix: expected 9 numbers (Open3D, column-major)")
        fx, fy, cx, cy = (num(f"intrinsic_matrix[{k}]", m[k]) for k in (0, 4, 6, 7))
    elif "K" in doc or "camera_matrix" in doc:
        key = "K" if "K" in doc else "camera_matrix"
        m = doc[key]
        if isinstance(m, dict) and "data" in m:  # OpenCV's FileStorage as JSON
            m = m["data"]
        flat = [v for row in m for v in row] if isinstance(m, list) and m and isinstance(m[0], list) else m
        if not isinstance(flat, list) or len(flat) != 9:
            raise SmartxError(f"{path}: {key}: expected a 3x3 matrix (rows)")
        fx, fy, cx, cy = (num(f"{key}[{k}]", flat[k]) for k in (0, 4, 2, 5))
    else:
        missing = [k for k in ("fx", "fy") if k not in doc] + [
            k for k, alt in (("cx", "ppx"), ("cy", "ppy")) if k not in doc and alt not in doc
        ]
        if missing:
            raise SmartxError(
                f"{path}: missing {', '.join(missing)} (expected fx, fy, cx, cy, width, height; or K; or Open3D's intrinsic_matrix)"
            )
        fx, fy = num("fx", doc["fx"]), num("fy", doc["fy"])
        cx = num("cx", doc["cx"]) if "cx" in doc else num("ppx", doc["ppx"])
        cy = num("cy", doc["cy"]) if "cy" in doc else num("ppy", doc["ppy"])
    width, height = size("width"), size("height")
    if min(fx, fy) < 1:
        raise SmartxError(f"{path}: fx and fy must be at least 1 pixel, got {fx:g} and {fy:g}")
    return Intrinsics(width, height, fx, fy, cx, cy)


def find_pairs(source: Path) -> list[tuple[str, Path, Path]]:
    """(prefix, colour, depth) of every complete pair in ``source``, sorted by prefix."""
    if not source.is_dir():
        raise SmartxError(f"{source} is not a folder" if source.exists() else f"{source} does not exist")
    colours = {p.name[: -len(COLOR)]: p for p in source.glob(f"*{COLOR}")}
    depths = {p.name[: -len(DEPTH)]: p for p in source.glob(f"*{DEPTH}")}
    lonely = sorted(set(colours) ^ set(depths))
    if lonely:
        k = lonely[0]
        raise SmartxError(
            f"{source}: {k}{COLOR if k in colours else DEPTH} has no {k}{DEPTH if k in colours else COLOR}"
        )
    if not colours:
        raise SmartxError(f"{source}: no *{COLOR} / *{DEPTH} pairs")
    if len(colours) > MAX_LOOKS:
        raise SmartxError(f"{source}: {len(colours)} pairs, more than {MAX_LOOKS}")
    for k in colours:
        if not PREFIX.fullmatch(k):
            raise SmartxError(
                f"{source}: {k}{COLOR}: the name before {COLOR} must be 1-64 letters, digits, '_', '-' or '.'"
            )
    return [(k, colours[k], depths[k]) for k in sorted(colours)]


def _view(colour: Path, depth: Path, intr: Intrinsics, scale: float) -> View:
    shape = (intr.height, intr.width)
    rgb = read_png(colour, str(colour), shape)
    if rgb.dtype != np.uint8 or rgb.ndim != 3 or rgb.shape[2] not in (3, 4):
        raise SmartxError(f"{colour}: expected 8-bit colour (RGB or RGBA)")
    raw = read_png(depth, str(depth), shape)
    if raw.ndim != 2 or raw.dtype not in (np.uint16, np.uint8):
        raise SmartxError(f"{depth}: expected a single-channel 16-bit depth PNG")
    metres = raw.astype(np.float64) * scale
    metres[raw == 0] = np.inf
    return View(
        "camera",
        np.ascontiguousarray(rgb[..., 2::-1]),
        metres.astype(np.float32),
        np.broadcast_to(np.int32(-1), shape),
        intr,
        np.eye(4),  # not written: recognise fits the table
    )


def import_pairs(
    source: Path, out: Path, intrinsics: Path, depth_scale: float, workspace: Workspace | None = None
) -> list[Path]:
    """Write ``out`` as one frames folder (one pair) or one per look (several), all or
    nothing; returns the frames folders written."""
    if not (0 < depth_scale <= 1):
        raise SmartxError(f"--depth-scale must be in (0, 1] metres per depth unit, got {depth_scale}")
    intr = read_intrinsics(intrinsics)
    pairs = find_pairs(source)
    if out.exists() and any(out.iterdir()):
        raise SmartxError(f"{out} exists and is not empty; choose a new folder")
    out.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(dir=out, prefix=".import-"))
    try:
        folders = []
        for prefix, colour, depth in pairs:
            view = _view(colour, depth, intr, depth_scale)
            folder = tmp if len(pairs) == 1 else tmp / prefix
            folder.mkdir(exist_ok=True)
            if np.isfinite(view.depth).any() and view.depth[np.isfinite(view.depth)].max() > 65.5:
                raise SmartxError(f"{depth}: depths beyond 65 m: is --depth-scale {depth_scale} right?")
            write_frames([view], folder, workspace, poses=False)
            folders.append(folder)
        for entry in list(tmp.iterdir()):
            entry.replace(out / entry.name)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return [out] if len(pairs) == 1 else [out / p for p, _, _ in pairs]
