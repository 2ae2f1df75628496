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
    step: int | None = None,
    counts: dict[str, int] | None = None,
    instances=None,
    recognition=None,
) -> np.ndarray:
    """The step's picture as one RGB image: a header (the step, the counts), the titled panels
    (overhead view | uncertainty with its colour bar | top-down view with the push) and the
    decision's reason, wrapped, below. With ``objects`` and ``weights`` (each one's chance of
    not being a duplicate, as the answer counts it), a fourth panel of the objects, ``answer`` its title;
    with ``instances`` and ``recognition``, the first view's recognised objects outlined (``objects.py``)."""
    from smartx.viz.objects import outline_objects

    overhead = obs.views[0].rgb
    scale = PANEL_H / overhead.shape[0]
    if instances is not None and recognition is not None:
        panel1 = outline_objects(obs.views[0], 0, instances, recognition, scale)
    else:
        panel1 = cv2.resize(overhead, (int(overhead.shape[1] * scale), PANEL_H), interpolation=cv2.INTER_AREA)
    # Cells are tiny (2 mm): blur a little so the map reads at a glance; the peak stays printed.
    u = unc.total
    blurred = cv2.GaussianBlur(np.nan_to_num(u).astype(np.float32), (0, 0), 2.0)
    top = max(float(blurred.max()), 1e-6)
    panel2 = heat(blurred, top)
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
    peak = (
        decision.peak_uncertainty if decision.peak_uncertainty is not None else float(np.nan_to_num(u).max())
    )
    push_words = "no push" if push is None else ("push (green)" if executed else "push refused (red)")
    panels = [
        _titled(panel1, "overhead camera"),
        _titled(
            np.concatenate([panel2, colour_bar(top)], axis=1),
            f"uncertainty (bar: blurred 4 mm), peak {peak:.2f}",
        ),
        _titled(panel3, f"top-down view, {push_words}"),
    ]
    if objects is not None and weights is not None:
        panel4 = map_panel(top_down_rgb(obs, grid), grid, objects, weights, push)
        panels.append(_titled(panel4, answer or "objects (green: counted, red: duplicates)"))
    sep = np.full((panels[0].shape[0], 6, 3), 255, np.uint8)
    body = np.concatenate([x for p in panels for x in (p, sep)][:-1], axis=1)
    unknown = len(getattr(recognition, "unknown", ()))
    header = _text_band(header_lines(step, counts, unknown), body.shape[1], HEADER_SIZE)
    footer = _text_band([decision.reason or ""], body.shape[1], CAPTION_SIZE)
    return np.concatenate([header, body, footer], axis=0)


def header_lines(step: int | None, counts: dict[str, int] | None, unknown: int = 0) -> list[str]:
    """A step picture's header: the step and how many objects it counts (and how many of this
    look's no catalogue class explains), then the counts per class; two lines at least."""
    head = f"step {step}" if step is not None else "this look"
    if counts is not None:
        head += f": {sum(counts.values())} objects counted"
        if unknown:
            head += f", {unknown} unknown in this look"
    return [head, ", ".join(f"{n} {c}" for c, n in sorted(counts.items())) if counts else ""]


FONT = cv2.FONT_HERSHEY_SIMPLEX
TITLE_H = 30
HEADER_SIZE, CAPTION_SIZE = 0.7, 0.55  # font scales of the header and the caption


def band_height(lines: int, size: float) -> int:
    """The height of a text band of ``lines`` lines at font scale ``size``."""
    return (int(34 * size) + 6) * lines + 10


def step_image_height(header_lines: int = 2, caption_lines: int = 1) -> int:
    """A step picture's height for that many lines of header and caption."""
    return (
        band_height(header_lines, HEADER_SIZE) + TITLE_H + PANEL_H + band_height(caption_lines, CAPTION_SIZE)
    )


def _titled(panel: np.ndarray, title: str) -> np.ndarray:
    """``panel`` under a dark band with ``title`` in it (cut to the panel's width)."""
    band = np.full((TITLE_H, panel.shape[1], 3), 30, np.uint8)
    fits = max(4, int(panel.shape[1] / 10.5))  # characters of FONT at 0.55 in the panel's width
    text = title if len(title) <= fits else title[: fits - 3] + "..."
    cv2.putText(band, text, (8, 21), FONT, 0.55, (255, 255, 255), 1, cv2.LINE_AA)
    return np.concatenate([band, panel], axis=0)


def _text_band(paragraphs: list[str], width: int, size: float) -> np.ndarray:
    """White lines on black, each paragraph wrapped to ``width`` pixels (an empty one: a blank
    line, so bands of the same paragraphs keep their height)."""
    import textwrap

    per_line = max(10, int(width / (19 * size)))  # FONT's mean character width is about 19 px at 1.0
    lines = [line for p in paragraphs for line in (textwrap.wrap(p, per_line) or [""])]  # "": a blank line
    step = int(34 * size) + 6
    band = np.zeros((band_height(len(lines), size), width, 3), np.uint8)
    for i, line in enumerate(lines):
        cv2.putText(band, line, (8, step * (i + 1)), FONT, size, (255, 255, 255), 1, cv2.LINE_AA)
    return band


def colour_bar(top: float, height: int = PANEL_H, width: int = 64) -> np.ndarray:
    """The heat map's scale, 0 at the bottom and ``top`` at the top, labelled."""
    bar = np.zeros((height, width, 3), np.uint8)
    ramp = heat(np.linspace(top, 0.0, height - 20)[:, None].repeat(16, axis=1), top)
    bar[10:-10, 4:20] = ramp
    for frac in (0.0, 0.5, 1.0):
        y = int(10 + (1 - frac) * (height - 21))
        cv2.putText(bar, f"{frac * top:.2g}", (23, y + 5), FONT, 0.42, (255, 255, 255), 1, cv2.LINE_AA)
    return bar
