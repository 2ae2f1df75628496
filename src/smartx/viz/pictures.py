"""Step pictures: overhead RGB | uncertainty heat map | top-down view with the push, and
with the object map, the look's objects as the map counts them."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from smartx.core.files import write_png
from smartx.sim.camera import TopDownGrid, view_points
from smartx.sim.scene import Observation

PANEL_H = 500


def top_down_rgb(obs: Observation, grid: TopDownGrid) -> np.ndarray:
    """An orthographic colour image of the table: each cell takes its highest seen point's colour."""
    rows, cols = grid.shape
    best = np.full(rows * cols, -np.inf, np.float32)
    img = np.full((rows * cols, 3), 40, np.uint8)
    for view in obs.views:
        pts = view_points(view).reshape(-1, 3)
        r, c, inside = grid.cells(pts[:, :2])
        idx = (r * cols + c)[inside]
        z = pts[inside, 2]
        colours = view.rgb.reshape(-1, 3)[inside]
        order = np.argsort(z)  # later writes win: the highest point per cell ends up on top
        idx, z, colours = idx[order], z[order], colours[order]
        better = z > best[idx]
        img[idx[better]] = colours[better]
        np.maximum.at(best, idx, z)
    return img.reshape(rows, cols, 3)


def heat(values: np.ndarray, top: float | None = None) -> np.ndarray:
    top = top if top is not None else max(float(values.max()), 1e-6)
    scaled = (255 * np.clip(values / top, 0, 1)).astype(np.uint8)
    return cv2.applyColorMap(scaled, cv2.COLORMAP_INFERNO)[..., ::-1].copy()


def _cell_xy(cell) -> tuple[int, int]:
    r, c = cell
    return (int(round(c)), int(round(r)))


def map_panel(base: np.ndarray, grid: TopDownGrid, objects, weights, push=None) -> np.ndarray:
    """``base`` (a top-down image) cropped to the clutter, with each recognised object's
    outline and label: class, and its chance of being an object of its own; red where the
    map counts it as a duplicate (under 0.5)."""
    hulls = []
    for o in objects:
        r, c, inside = grid.cells(o.points[:, :2].astype(np.float64))
        hulls.append(np.stack([c[inside], r[inside]], axis=1) if inside.any() else None)
    seen = [h for h in hulls if h is not None]
    margin = 30  # cells: 6 cm
    if seen:
        lo = np.maximum(np.concatenate(seen).min(axis=0) - margin, 0)
        hi = np.minimum(np.concatenate(seen).max(axis=0) + margin, [base.shape[1] - 1, base.shape[0] - 1])
    else:
        lo, hi = np.array([0, 0]), np.array([base.shape[1] - 1, base.shape[0] - 1])
    scale = PANEL_H / (hi[1] - lo[1] + 1)
    crop = base[lo[1] : hi[1] + 1, lo[0] : hi[0] + 1]
    img = (cv2.resize(crop, (round(crop.shape[1] * scale), PANEL_H)) * 0.6).astype(np.uint8)

    def to_img(xy: np.ndarray) -> np.ndarray:
        return np.round((xy - lo) * scale).astype(np.int32)

    grow = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (max(3, round(6 * scale)) | 1,) * 2)
    for o, w, h in zip(objects, weights, hulls):
        if h is None:
            continue
        pts = np.clip(to_img(h), 0, [img.shape[1] - 1, img.shape[0] - 1])
        mask = np.zeros(img.shape[:2], np.uint8)
        mask[pts[:, 1], pts[:, 0]] = 1
        # the outline of its points, not their hull: a few stray points stay a speck
        contours, _ = cv2.findContours(cv2.dilate(mask, grow), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
        colour = (60, 230, 60) if w >= 0.5 else (255, 60, 60)
        cv2.drawContours(img, contours, -1, colour, 2, cv2.LINE_AA)
        x, y = np.median(pts, axis=0)
        text = f"{o.class_name[:10]} {w:.2f}"
        cv2.putText(img, text, (int(x) - 30, int(y)), cv2.FONT_HERSHEY_SIMPLEX, 0.4, colour, 1, cv2.LINE_AA)
    if push is not None:
        (r, c, _), (r2, c2, _) = grid.cells(np.array([push.start])), grid.cells(np.array([push.end]))
        (x0, y0), (x1, y1) = to_img(np.array([[c[0], r[0]], [c2[0], r2[0]]]))
        cv2.arrowedLine(img, (int(x0), int(y0)), (int(x1), int(y1)), (80, 200, 255), 3, tipLength=0.2)
    return img


def step_picture(path: Path, *args, **kwargs) -> None:
    """``step_image(*args, **kwargs)`` written to ``path``."""
    write_png(path, step_image(*args, **kwargs))


def step_image(
    obs: Observation,
    unc,
    grid: TopDownGrid,
    decision,
    executed: bool,
    objects=None,
    weights=None,
    answer: str = "",
    instances=None,
    recognition=None,
) -> np.ndarray:
    """The step's picture as one RGB image; with ``objects`` and ``weights`` (each one's chance
    of not being a duplicate, as the answer counts it), a fourth panel of the objects, ``answer`` on it;
    with ``instances`` and ``recognition``, the first view's recognised objects outlined (``objects.py``)."""
    from smartx.viz.objects import caption_band, outline_objects

    overhead = obs.views[0].rgb
    scale = PANEL_H / overhead.shape[0]
    if instances is not None and recognition is not None:
        panel1 = outline_objects(obs.views[0], 0, instances, recognition, scale)
    else:
        panel1 = cv2.resize(overhead, (int(overhead.shape[1] * scale), PANEL_H), interpolation=cv2.INTER_AREA)
    # Cells are tiny (2 mm): blur a little so the map reads at a glance; the max stays printed.
    u = unc.total
    panel2 = heat(cv2.GaussianBlur(u.astype(np.float32), (0, 0), 2.0))
    panel3 = top_down_rgb(obs, grid)
    window = getattr(decision, "window", None)
    if window is not None:
        r0, c0, r1, c1 = window
        for p in (panel2, panel3):
            cv2.rectangle(p, (int(c0), int(r0)), (int(c1), int(r1)), (80, 200, 255), 2)
    for r, c, radius in getattr(decision, "avoided", ()):  # where smart's memory says pushing did not help
        cv2.circle(panel2, (int(c), int(r)), int(radius), (150, 150, 150), 2)
    push = decision.push
    if push is not None:
        (r, c, _), (r2, c2, _) = grid.cells(np.array([push.start])), grid.cells(np.array([push.end]))
        colour = (60, 255, 60) if executed else (255, 60, 60)
        for p in (panel2, panel3):
            cv2.arrowedLine(p, (int(c[0]), int(r[0])), (int(c2[0]), int(r2[0])), colour, 3, tipLength=0.25)
    target = getattr(decision, "target_cell", None)
    if target is not None:
        cv2.circle(panel3, _cell_xy(target), 8, (255, 255, 255), 2)
    peak = decision.peak_uncertainty if decision.peak_uncertainty is not None else float(u.max())
    label = f"peak U {peak:.2f}  " + (decision.reason or "")
    sep = np.full((PANEL_H, 6, 3), 255, np.uint8)
    panels = [panel1, sep, panel2, sep, panel3]
    if objects is not None and weights is not None:
        panels += [sep, map_panel(top_down_rgb(obs, grid), grid, objects, weights, push)]
        label = f"{label}\n{answer}"
    picture = np.concatenate(panels, axis=1)
    return np.concatenate([picture, caption_band(picture.shape[1], label)], axis=0)  # wrapped, not cut
