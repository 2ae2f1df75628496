"""Recorded RGB-D frames on disk: the folder ``smartx render`` writes and ``smartx recognise`` reads.

A frames folder holds ``frames.json`` and, per view, an RGB image and a depth image::

    {"format": "smartx-frames", "version": 1,
     "workspace": {"size_x": 1.5, "size_y": 1.0},            # optional: the table area that counts
     "views": [{"name": "overhead", "rgb": "overhead_rgb.png", "depth": "overhead_depth_mm.png",
                "intrinsics": {"width": 640, "height": 480, "fx": 342.8, "fy": 342.8, "cx": 319.5, "cy": 239.5},
                "T_world_cam": [[1, 0, 0, 0], [0, -1, 0, 0], [0, 0, -1, 0.55], [0, 0, 0, 1]]}]}

World frame: metres, z up, the table top is the plane z = 0, the workspace centred on the
origin. Camera frame: OpenCV's (x right, y down, z forward); ``T_world_cam`` maps camera
points to world points. Depth is the distance along the optical axis: a 16-bit PNG in
millimetres (0: no reading) or a ``.npy`` of floats in metres (0, NaN or inf: none).
The first view is the one the height map is taken from: put the overhead camera first.

``T_world_cam`` is optional for a folder of one view (a hand-placed camera knows its
intrinsics, not its pose): the table plane is then fitted to the depth (``table_plane.py``)
and the world frame put on it, z up, the origin under the objects; ``Frames.table_fit``
says what was fitted. Several views need every pose: one view's table cannot place another.

Only RGB and depth are read; a frames folder carries no ground truth, so nothing read here
can reach the oracle.
"""

from __future__ import annotations

import json
import math
import re
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TypeGuard

import numpy as np

from smartx.core.errors import SmartxError
from smartx.core.files import write_atomic
from smartx.core.safe_io import read_json
from smartx.sim.scene import Intrinsics, Observation, View, Workspace
from smartx.sim.table_plane import TableFit, fit_table

FRAMES_FILE = "frames.json"
FORMAT = "smartx-frames"
VERSION = 1
MAX_VIEWS = 16
MAX_SIDE = 8192  # pixels: larger than any RGB-D camera, small enough to refuse a bomb early
MAX_VIEW_PIXELS = 4096 * 3072  # one view: the largest RGB-D colour camera's (Azure Kinect)
MAX_LOOK_PIXELS = 4 * MAX_VIEW_PIXELS  # all views of one look: ~2 GB through the pipeline
MAX_WORKSPACE = 10.0  # metres a side: a table, not a field (the top-down grid is 2 mm cells)
MAX_FOCAL = 1e5  # pixels: a 0.4-degree field of view across 640 pixels
MAX_JSON_BYTES = 1 << 20
MAX_IMAGE_BYTES = 256 << 20
NAME = re.compile(r"[A-Za-z0-9_.-]{1,64}")
POSE_TOLERANCE = 1e-3  # rotation orthonormality; files round poses to 1e-9
RENDERER = "frames"  # Observation.renderer of views read from disk


@dataclass(frozen=True, eq=False)
class Frames:
    """The views of one recorded moment and the table area they look at."""

    views: tuple[View, ...]
    workspace: Workspace
    source: Path
    table_fit: TableFit | None = None  # the fitted pose of a view given none

    def observation(self) -> Observation:
        return Observation(self.views, renderer=RENDERER)  # no object_classes: no ground truth


# --- writing ---------------------------------------------------------------------------


def depth_to_mm(depth: np.ndarray) -> np.ndarray:
    """Metres (inf/NaN/<=0: no reading) to uint16 millimetres (0: no reading); what does not
    fit 16 bits (> 65.5 m) is no reading too. The one depth encoding: frames folders and the
    segmenter's dataset PNGs both use it (rendered depth stops at ``RigConfig.far``, 3 m)."""
    mm = np.where(np.isfinite(depth) & (depth > 0), np.round(depth * 1000.0), 0.0)
    mm[mm > 65535] = 0
    return mm.astype(np.uint16)


def mm_to_depth(mm: np.ndarray) -> np.ndarray:
    """``depth_to_mm``'s inverse: integer millimetres to float32 metres, 0 -> inf (no reading)."""
    depth = mm.astype(np.float32) / 1000.0
    depth[mm == 0] = np.inf
    return depth


def write_frames(
    views: tuple[View, ...] | list[View],
    folder: Path,
    workspace: Workspace | None = Workspace(),
    poses: bool = True,
) -> list[str]:
    """Write every view's RGB and depth and ``frames.json`` into ``folder`` (which the caller
    makes atomic: ``render`` writes into a temporary folder); returns the names written.
    ``poses=False`` leaves ``T_world_cam`` out (one view: recognise fits the table);
    ``workspace=None`` leaves the workspace out (the default's)."""
    from smartx.core.files import write_png

    names, entries = [], []
    for view in views:
        rgb_name, depth_name = f"{view.name}_rgb.png", f"{view.name}_depth_mm.png"
        write_png(folder / rgb_name, view.rgb)
        write_png(folder / depth_name, depth_to_mm(view.depth))
        i = view.intrinsics
        entry = {
            "name": view.name,
            "rgb": rgb_name,
            "depth": depth_name,
            "intrinsics": {
                "width": i.width,
                "height": i.height,
                "fx": i.fx,
                "fy": i.fy,
                "cx": i.cx,
                "cy": i.cy,
            },
        }
        if poses:
            entry["T_world_cam"] = [
                [round(float(v), 9) + 0.0 for v in row] for row in np.asarray(view.T_world_cam)
            ]  # + 0.0: no "-0.0"
        entries.append(entry)
        names += [rgb_name, depth_name]
    doc: dict = {"format": FORMAT, "version": VERSION}
    if workspace is not None:
        doc["workspace"] = {"size_x": workspace.size_x, "size_y": workspace.size_y}
    doc["views"] = entries
    text = re.sub(
        r"\[[^\[\]{}]*\]", lambda m: json.dumps(json.loads(m.group(0))), json.dumps(doc, indent=1)
    )  # a matrix row on one line
    write_atomic(folder / FRAMES_FILE, text + "\n")
    return [*names, FRAMES_FILE]


# --- reading ---------------------------------------------------------------------------


def read_frames(folder: str | Path) -> Frames:
    """Read and check a frames folder. Every problem is one ``SmartxError`` naming the file
    and the field; names in ``frames.json`` must stay inside ``folder``."""
    folder = Path(folder)
    if not folder.is_dir():
        raise SmartxError(
            f"frames folder {folder} does not exist" if not folder.exists() else f"{folder} is not a folder"
        )
    path = folder / FRAMES_FILE
    if not path.exists():
        raise SmartxError(f"{folder} has no {FRAMES_FILE} (its format: docs/concepts/frames-format.md)")
    doc = read_json(path, "frames file", max_bytes=MAX_JSON_BYTES)
    if doc.get("format") != FORMAT:
        raise SmartxError(f"{path}: format: expected {FORMAT!r}, got {doc.get('format')!r}")
    version = doc.get("version")
    if not _is_int(version) or not 1 <= version <= VERSION:
        raise SmartxError(f"{path}: version: this smartx reads version {VERSION}, got {version!r}")
    unknown = sorted(set(doc) - {"format", "version", "workspace", "views"})
    if unknown:
        raise SmartxError(f"{path}: unknown field(s) {', '.join(map(repr, unknown))}")
    workspace = _workspace(doc.get("workspace", {}), path)
    entries = doc.get("views")
    if not isinstance(entries, list) or not 1 <= len(entries) <= MAX_VIEWS:
        raise SmartxError(f"{path}: views: expected a list of 1 to {MAX_VIEWS} views")
    # Every entry and the sizes it claims are checked before an image is opened.
    metas, seen = [], set()
    for k, entry in enumerate(entries):
        meta = _view_meta(folder, path, f"views[{k}]", entry)
        if meta[0] in seen:
            raise SmartxError(f"{path}: views[{k}].name: {meta[0]!r} appears twice")
        seen.add(meta[0])
        metas.append(meta)
    pixels = sum(intr.width * intr.height for _, intr, *_ in metas)
    if pixels > MAX_LOOK_PIXELS:
        raise SmartxError(
            f"{path}: views: {pixels} pixels in all, more than one look may hold ({MAX_LOOK_PIXELS})"
        )
    unposed = [k for k, meta in enumerate(metas) if meta[2] is None]
    if unposed and len(metas) > 1:
        raise SmartxError(
            f"{path}: views[{unposed[0]}].T_world_cam: missing; a frames folder of several views needs every view's pose "
            "(only a single view's can be fitted to the table)"
        )
    views = [_view(folder, path, f"views[{k}]", meta) for k, meta in enumerate(metas)]
    fit = None
    if unposed:
        fit = fit_table(views[0].depth, views[0].intrinsics, f"{path}: views[0].depth")
        views[0] = replace(views[0], T_world_cam=fit.T_world_cam)
    return Frames(tuple(views), workspace, folder, fit)


def _is_int(v) -> TypeGuard[int]:
    return isinstance(v, int) and not isinstance(v, bool)


def _number(v, where: str, positive: bool = False, most: float | None = None) -> float:
    if (
        isinstance(v, bool)
        or not isinstance(v, (int, float))
        or not math.isfinite(v)
        or (positive and v <= 0)
    ):
        raise SmartxError(f"{where}: expected a finite{' positive' if positive else ''} number, got {v!r}")
    if most is not None and v > most:
        raise SmartxError(f"{where}: expected at most {most:g}, got {v!r}")
    return float(v)


def _workspace(data, path: Path) -> Workspace:
    if not isinstance(data, dict) or set(data) - {"size_x", "size_y"}:
        raise SmartxError(f'{path}: workspace: expected {{"size_x": metres, "size_y": metres}}')
    default = Workspace()
    return Workspace(
        *(
            _number(
                data.get(k, getattr(default, k)), f"{path}: workspace.{k}", positive=True, most=MAX_WORKSPACE
            )
            for k in ("size_x", "size_y")
        )
    )


def _view_meta(
    folder: Path, path: Path, where: str, entry
) -> tuple[str, Intrinsics, np.ndarray | None, Path, Path]:
    """A view's name, intrinsics, pose (None: to fit) and image files, checked; no image is opened."""
    from smartx.core.safe_io import resolve_inside

    at = f"{path}: {where}"
    if not isinstance(entry, dict):
        raise SmartxError(f"{at}: expected an object")
    missing = [k for k in ("name", "rgb", "depth", "intrinsics") if k not in entry]
    if missing:
        raise SmartxError(f"{at}: missing {', '.join(missing)}")
    unknown = sorted(set(entry) - {"name", "rgb", "depth", "intrinsics", "T_world_cam"})
    if unknown:
        raise SmartxError(f"{at}: unknown field(s) {', '.join(map(repr, unknown))}")
    name = entry["name"]
    if not isinstance(name, str) or not NAME.fullmatch(name):
        raise SmartxError(f"{at}.name: expected 1-64 letters, digits, '_', '-' or '.', got {name!r}")
    intr = _intrinsics(entry["intrinsics"], f"{at}.intrinsics")
    pose = _pose(entry["T_world_cam"], f"{at}.T_world_cam") if "T_world_cam" in entry else None
    rgb = resolve_inside(folder, entry["rgb"], f"{at}.rgb")
    return name, intr, pose, rgb, resolve_inside(folder, entry["depth"], f"{at}.depth")


def _view(
    folder: Path, path: Path, where: str, meta: tuple[str, Intrinsics, np.ndarray | None, Path, Path]
) -> View:
    name, intr, pose, rgb_file, depth_file = meta
    at = f"{path}: {where}"
    shape = (intr.height, intr.width)
    rgb = _read_rgb(rgb_file, f"{at}.rgb", shape)
    depth = _read_depth(depth_file, f"{at}.depth", shape)
    # Recorded frames have no instance ids: a constant "unknown" image stands in for View.seg,
    # and the oracle (the only reader of it) is refused before it could see one.
    seg = np.broadcast_to(np.int32(-1), shape)
    return View(name, rgb, depth, seg, intr, np.eye(4) if pose is None else pose)  # None: fitted next


def _intrinsics(data, at: str) -> Intrinsics:
    keys = ("width", "height", "fx", "fy", "cx", "cy")
    if not isinstance(data, dict) or set(data) != set(keys):
        raise SmartxError(f"{at}: expected exactly {', '.join(keys)}")
    for k in ("width", "height"):
        if not _is_int(data[k]) or not 1 <= data[k] <= MAX_SIDE:
            raise SmartxError(
                f"{at}.{k}: expected a whole number of pixels in 1..{MAX_SIDE}, got {data[k]!r}"
            )
    if data["width"] * data["height"] > MAX_VIEW_PIXELS:
        raise SmartxError(
            f"{at}: {data['width']}x{data['height']} is more pixels than one view may have ({MAX_VIEW_PIXELS})"
        )
    fx, fy = (_number(data[k], f"{at}.{k}", positive=True, most=MAX_FOCAL) for k in ("fx", "fy"))
    if min(fx, fy) < 1:
        raise SmartxError(f"{at}: fx and fy must be at least 1 pixel, got {fx:g} and {fy:g}")
    # the principal point lies on the image or near it (a crop moves it off, not by a frame)
    cx, cy = (_number(data[k], f"{at}.{k}") for k in ("cx", "cy"))
    for k, v, side in (("cx", cx, data["width"]), ("cy", cy, data["height"])):
        if not -side <= v <= 2 * side:
            raise SmartxError(f"{at}.{k}: expected a pixel position in [-{side}, {2 * side}], got {v:g}")
    return Intrinsics(data["width"], data["height"], fx, fy, cx, cy)


def _pose(data, at: str) -> np.ndarray:
    if not (
        isinstance(data, list) and len(data) == 4 and all(isinstance(r, list) and len(r) == 4 for r in data)
    ):
        raise SmartxError(f"{at}: expected a 4x4 matrix (a list of 4 rows of 4 numbers)")
    T = np.array([[_number(v, f"{at}[{i}][{j}]") for j, v in enumerate(row)] for i, row in enumerate(data)])
    if np.abs(T[3] - (0, 0, 0, 1)).max() > 1e-9:
        raise SmartxError(f"{at}: the last row must be [0, 0, 0, 1], got {T[3].tolist()}")
    R = T[:3, :3]
    if np.abs(R.T @ R - np.eye(3)).max() > POSE_TOLERANCE or np.linalg.det(R) < 0:
        raise SmartxError(f"{at}: the upper-left 3x3 is not a rotation (orthonormal, determinant +1)")
    return T


def image_bytes(file: Path, at: str, shape: tuple[int, int]) -> bytes:
    """A PNG's or NPY's bytes once its header says it is ``shape`` (height, width): a bomb
    (a few MB that decode to gigabytes) is refused before a pixel is decoded."""
    from smartx.core.safe_io import image_size, regular_file

    regular_file(file, f"{at}:")
    size = file.stat().st_size
    if size > MAX_IMAGE_BYTES:
        raise SmartxError(f"{at}: {file} is {size} bytes, more than {MAX_IMAGE_BYTES}")
    data = file.read_bytes()
    width, height = image_size(data, f"{at}: {file}")
    if (height, width) != shape:
        raise SmartxError(f"{at}: {file} is {width}x{height}, the intrinsics say {shape[1]}x{shape[0]}")
    return data


def read_png(file: Path, at: str, shape: tuple[int, int]) -> np.ndarray:
    """A PNG of ``shape`` as OpenCV decodes it, unchanged (BGR(A) or one channel)."""
    import cv2

    data = np.frombuffer(image_bytes(file, at, shape), np.uint8)
    img = cv2.imdecode(data, cv2.IMREAD_UNCHANGED)
    if img is None:
        raise SmartxError(f"{at}: {file} is not an image OpenCV can read")
    return img


def _read_rgb(file: Path, at: str, shape: tuple[int, int]) -> np.ndarray:
    img = read_png(file, at, shape)
    if img.dtype != np.uint8 or img.ndim != 3 or img.shape[2] not in (3, 4):
        raise SmartxError(
            f"{at}: {file} must be 8-bit colour (RGB or RGBA), got {img.dtype} with {1 if img.ndim == 2 else img.shape[2]} channel(s)"
        )
    return np.ascontiguousarray(img[..., 2::-1])  # OpenCV's BGR(A) -> RGB


def _read_depth(file: Path, at: str, shape: tuple[int, int]) -> np.ndarray:
    if file.suffix.lower() == ".npy":
        import io

        data = image_bytes(file, at, shape)
        try:
            depth = np.load(io.BytesIO(data), allow_pickle=False)  # data only: a pickled object is refused
        except (ValueError, OSError, EOFError) as e:
            raise SmartxError(
                f"{at}: {file} is not a numpy array file ({str(e).splitlines()[0][:120]})"
            ) from None
        if depth.ndim != 2 or depth.dtype.kind != "f":
            raise SmartxError(
                f"{at}: {file} must hold a 2-D array of floats in metres, got {depth.dtype} with shape {depth.shape}"
            )
        depth = depth.astype(np.float32)
        valid = np.isfinite(depth) & (depth > 0)
        return np.where(valid, depth, np.float32(np.inf)).astype(np.float32)  # smartx's "nothing here"
    img = read_png(file, at, shape)
    if img.ndim != 2 or img.dtype != np.uint16:
        raise SmartxError(
            f"{at}: {file} must be a single-channel 16-bit PNG in millimetres, got {img.dtype} with {1 if img.ndim == 2 else img.shape[2]} channel(s)"
        )
    return mm_to_depth(img)
