"""Pictures a person can check a scene with: per-view RGB, depth, ids, and the height map.

The same folder is a frames folder (``frames.py``): ``frames.json`` with every view's
intrinsics and pose, the RGB PNGs and the depth as 16-bit millimetre PNGs, so
``smartx recognise`` reads a rendered scene back as it would a real camera's.
"""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path

import cv2
import numpy as np

from smartx.core.files import write_png
from smartx.sim.camera import CameraRig, TopDownGrid, height_map
from smartx.sim.config import BackendConfig, RigConfig
from smartx.sim.scene import SceneSpec, View


def id_palette(n: int = 256) -> np.ndarray:
    """Distinct, stable colours for object ids (index 0 is background)."""
    rng = np.random.default_rng(12345)
    pal = rng.integers(60, 256, size=(n, 3), dtype=np.uint8)
    pal[0] = 0
    return pal


def colour_ids(seg: np.ndarray) -> np.ndarray:
    pal = id_palette(int(seg.max()) + 2 if seg.size else 2)
    return pal[np.clip(seg + 1, 0, None)]


def colour_depth(depth: np.ndarray) -> np.ndarray:
    finite = np.isfinite(depth)
    out = np.zeros((*depth.shape, 3), np.uint8)
    if finite.any():
        lo, hi = np.percentile(depth[finite], [1, 99])
        norm = np.clip((depth - lo) / max(hi - lo, 1e-6), 0, 1)
        out = cv2.applyColorMap((255 * (1 - norm)).astype(np.uint8), cv2.COLORMAP_TURBO)[..., ::-1].copy()
        out[~finite] = 0
    return out


def colour_heights(hm: np.ndarray, top: float | None = None) -> np.ndarray:
    top = top or max(float(hm.max()), 1e-3)
    img = cv2.applyColorMap((255 * np.clip(hm / top, 0, 1)).astype(np.uint8), cv2.COLORMAP_VIRIDIS)[
        ..., ::-1
    ].copy()
    img[hm <= 0] = 30
    return img


def view_images(view: View) -> dict[str, np.ndarray]:
    return {"rgb": view.rgb, "depth": colour_depth(view.depth), "ids": colour_ids(view.seg)}


COLUMNS = {
    "rgb": "RGB",
    "depth": "depth (red near, blue far)",
    "ids": "object ids (ground truth)",
}


def overview(views: list[View] | tuple[View, ...]) -> np.ndarray:
    """One row per view (its name on it), one column per kind of picture (titled), half size."""
    rows = []
    for v in views:
        tiles = [
            cv2.resize(img, None, fx=0.5, fy=0.5, interpolation=cv2.INTER_AREA)
            for img in view_images(v).values()
        ]
        _label(tiles[0], v.name)
        rows.append(np.concatenate(tiles, axis=1))
    width = rows[0].shape[1] // len(COLUMNS)
    band = np.full((34, rows[0].shape[1], 3), 30, np.uint8)
    for i, title in enumerate(COLUMNS.values()):
        cv2.putText(
            band, title, (i * width + 8, 23), cv2.FONT_HERSHEY_SIMPLEX, 0.6, (255, 255, 255), 1, cv2.LINE_AA
        )
    return np.concatenate([band, *rows], axis=0)


def _label(img: np.ndarray, text: str) -> None:
    """``text`` in the top-left corner, white on a dark box, readable on any picture."""
    (w, h), _ = cv2.getTextSize(text, cv2.FONT_HERSHEY_SIMPLEX, 0.6, 1)
    cv2.rectangle(img, (0, 0), (w + 12, h + 14), (30, 30, 30), -1)
    cv2.putText(img, text, (6, h + 7), cv2.FONT_HERSHEY_SIMPLEX, 0.6, (255, 255, 255), 1, cv2.LINE_AA)


PREVIEWS = (
    "depth",
    "ids",
)  # for people; frames.py writes rgb with the frames (ids are ground truth: recognise never reads them)


def render_scene_pngs(
    spec: SceneSpec,
    out: Path,
    backend: str,
    config: BackendConfig,
    rig_cfg: RigConfig,
    ycb_root=None,
    objects: str = "ycb",
) -> list[Path]:
    """Render ``spec`` and write the frames and preview PNGs into ``out``, all or nothing."""
    from smartx.catalogue.classes import check_scene_objects, resolve_catalogue
    from smartx.sim.frames import write_frames
    from smartx.sim.scene import open_scene

    cat = resolve_catalogue(ycb_root, objects)
    check_scene_objects(cat, spec.object_set, "the scene")
    rig = CameraRig.build(rig_cfg)
    with open_scene(backend, config, cat) as scene:
        scene.load(spec)
        obs = scene.observe(rig)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(dir=out, prefix=".render-"))
    try:
        names = write_frames(obs.views, tmp, spec.workspace)
        for view in obs.views:
            images = view_images(view)
            for kind in PREVIEWS:
                write_png(tmp / f"{view.name}_{kind}.png", images[kind])
                names.append(f"{view.name}_{kind}.png")
        hm = height_map(obs.views, TopDownGrid())
        write_png(tmp / "heightmap.png", colour_heights(hm))
        names.append("heightmap.png")
        write_png(tmp / "overview.png", overview(obs.views))
        names.append("overview.png")
        for n in names:
            (tmp / n).replace(out / n)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return [out / n for n in names]
