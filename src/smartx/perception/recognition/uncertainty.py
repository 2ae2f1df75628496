"""Recognition uncertainty on the top-down grid (paper eqs. 2-5).

Per view and pixel, the segmentation entropy u (eq. 3) sums, over every instance whose
box contains the pixel, the entropy of its class distribution and the binary entropy of
its foreground probability there. Each pixel carries u to the grid cell under its world
point (eq. 2). The disagreement U_obj (eq. 4) is the number of distinct foreground
classes predicted for a cell across views, a pixel's class being the label of the
highest-scoring instance whose mask covers it. U = U_seg + lambda * U_obj (eq. 5).

U_obj and fusion. Recognition's default fusion (v2) joins the views of one object
whatever class each gave it and takes a vote, so a cell where views disagree is counted
once but is still where the count is least sure: U_obj keeps counting the classes the
views gave it (eq. 4 unchanged), and the fused object's ``agreement`` says the same per
object. What the vote cannot show is an object that fusion did not count because a
single view saw it, weakly (``Recognition.unconfirmed``): given the recognition, its
cells get one more hypothesis in U_obj ("an object" against "nothing", which the other
views said by not seeing it), so a push can settle it.

Normalisation. Eq. 2 sums raw pixels, so U_seg grows with the square of the image
resolution (a 2 mm cell holds about 1.9 pixels of a 640x480 overhead view at 0.5 m and
about 8 of a 1440x1024 one), and steep surfaces (object sides seen by the side cameras)
pile dozens of pixels into one strip of cells. ``normalise`` picks the scale:

- ``"mean"`` (default): per view, the mean entropy of the pixels whose world points land
  in the cell, over the pixels inside some detection's box (the others carry nothing);
  then the mean over the views, a view with no such pixel there adding 0. That is eq. 2's
  sum over views up to the constant 1/K, with an average per view where eq. 2 counts
  pixels: independent of resolution, of the number of cameras and of how steep the
  surface is. A cell that every view sees inside boxes of entropy u has U_seg = u (nats).
- ``"footprint"``: each pixel weighted by the area it covers at its depth,
  (z / fx)(z / fy), over the cell's area, divided by the number of views: an integral of
  entropy over the visible surface; resolution-independent, but steep faces still pile
  up (peaks 3-10x the "mean" scale next to tall objects).
- ``"none"``: the paper's raw sum.

The raw sum is always kept in ``seg_raw``. Resolution independence holds once pixels are
finer than the cells (640x480 and up at the rig's 0.55 m); gripper-window means of the
footprint scale still alias by a few per cent. Entropies use natural logarithms.

Overlapping boxes add up (eq. 3 sums over boxes) and mask edges keep some foreground
entropy, so even a sure segmenter leaves a floor of U in dense clutter: what a stop
threshold means on the "mean" scale (typical peaks, measured): docs/experiments/uncertainty.md.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.ndimage import uniform_filter
from scipy.special import entr

from smartx.core.errors import SmartxError
from smartx.perception.recognition.fusion import lift_pixels
from smartx.perception.segmentation.base import Instances
from smartx.sim.camera import TopDownGrid
from smartx.sim.scene import View

NORMALISATIONS = ("mean", "footprint", "none")


@dataclass(frozen=True)
class UncertaintyConfig:
    lam: float = 0.1  # the paper's lambda, weight of the multi-view disagreement
    normalise: str = "mean"  # mean | footprint | none (see the module docstring)

    def __post_init__(self) -> None:
        if not (np.isfinite(self.lam) and self.lam >= 0):
            raise SmartxError(f"lambda must be a non-negative number, got {self.lam}")
        if self.normalise not in NORMALISATIONS:
            raise SmartxError(
                f"unknown uncertainty normalisation {self.normalise!r}; use one of {', '.join(NORMALISATIONS)}"
            )


@dataclass(frozen=True, eq=False)
class UncertaintyMap:
    """Grid maps (rows, cols) float32; ``total`` is what strategies read."""

    seg: np.ndarray  # U_seg on the configured scale, as used in ``total``
    obj: np.ndarray  # U_obj: distinct foreground classes per cell
    total: np.ndarray  # U = seg + lam * obj
    seg_raw: np.ndarray  # eq. 2 literally: summed pixel entropies
    pixel_entropy: tuple[np.ndarray, ...]  # per view (H, W): u of eq. 3
    lam: float
    normalisation: str
    grid: TopDownGrid

    @property
    def max(self) -> float:
        return float(self.total.max()) if self.total.size else 0.0

    def window_mean(self, size: int) -> np.ndarray:
        """Mean of ``total`` over the size x size window at every cell (eq. 6)."""
        return box_mean(self.total, size)

    def peak(self, size: int) -> float:
        """Highest gripper-window mean: the stop rule's 'maximum uncertainty'."""
        return float(self.window_mean(size).max()) if self.total.size else 0.0


def window_bounds(n: int, size: int) -> tuple[np.ndarray, np.ndarray]:
    """[lo, hi) of the size-long window around each index 0..n-1, clipped to [0, n)."""
    lo = np.arange(n) - size // 2
    return np.clip(lo, 0, n), np.clip(lo + size, 0, n)


def integral(a: np.ndarray) -> np.ndarray:
    s = np.zeros((a.shape[0] + 1, a.shape[1] + 1), np.float64)
    np.cumsum(np.cumsum(a, axis=0, dtype=np.float64), axis=1, out=s[1:, 1:])
    return s


def box_mean(a: np.ndarray, size: int) -> np.ndarray:
    """Mean over the size x size window [i - size//2, i - size//2 + size) around each cell;
    windows are clipped at the border and divided by the cells they keep (N_ij of eq. 6),
    so edges are not diluted."""
    if a.size == 0:
        return np.zeros(a.shape, np.float32)
    # A separable running mean (zeros outside), rescaled to the clipped window's size.
    mean = uniform_filter(a.astype(np.float32, copy=False), size=size, mode="constant", cval=0.0)
    r0, r1 = window_bounds(a.shape[0], size)
    c0, c1 = window_bounds(a.shape[1], size)
    scale = np.float32(size * size) / ((r1 - r0)[:, None] * (c1 - c0)[None, :]).astype(np.float32)
    return np.maximum(mean * scale, 0.0)  # running sums can round a hair below zero


def best_square(a: np.ndarray, size: int) -> tuple[int, int, int, int]:
    """(row0, col0, row1, col1) of the size x size square, inside the grid, of highest mean."""
    rows, cols = a.shape
    sr, sc = min(size, rows), min(size, cols)
    s = integral(a)
    sums = s[sr:, sc:] - s[:-sr, sc:] - s[sr:, :-sc] + s[:-sr, :-sc]
    r, c = np.unravel_index(int(np.argmax(sums)), sums.shape)
    return int(r), int(c), int(r) + sr, int(c) + sc


def pixel_entropy(instances: Instances, shape: tuple[int, int]) -> np.ndarray:
    """Eq. 3 for one view: per pixel, the sum over the instances whose box contains it of
    class entropy plus foreground/background entropy (nats)."""
    h, w = shape
    u = np.zeros((h, w), np.float32)
    if len(instances) == 0:
        return u
    probs = np.clip(np.nan_to_num(instances.class_probs.astype(np.float64), nan=0.0), 0.0, 1.0)
    sums = probs.sum(axis=1, keepdims=True)
    probs = np.divide(probs, sums, out=np.zeros_like(probs), where=sums > 0)
    class_h = entr(probs).sum(axis=1)
    for t in range(len(instances)):
        x0, y0, x1, y1 = (int(v) for v in instances.boxes[t])
        x0, y0, x1, y1 = max(0, x0), max(0, y0), min(w, x1), min(h, y1)
        if x1 <= x0 or y1 <= y0:
            continue
        f = np.clip(instances.fg_probs[t, y0:y1, x0:x1], 0.0, 1.0)
        # entr(f) + entr(1 - f) + class_h, summed in place
        e = entr(f)
        e += entr(1.0 - f)
        e += np.float32(class_h[t])
        nan = np.isnan(f)  # the only way to NaN here: f is clipped to [0, 1]
        if nan.any():  # NaN fg: a coin toss
            e[nan] = np.float32(np.log(2) + class_h[t])
        u[y0:y1, x0:x1] += e
    return u


def pixel_classes(instances: Instances, shape: tuple[int, int]) -> np.ndarray:
    """(H, W) int: label of the highest-scoring instance whose mask covers the pixel, 0 if
    none. Masks are read inside their boxes (the Instances contract: boxes are tight)."""
    cls = np.zeros(shape, np.int64)
    if len(instances) == 0:
        return cls
    labels = instances.labels
    h, w = shape
    for t in np.argsort(instances.scores, kind="stable"):  # ascending: the best paints last
        x0, y0, x1, y1 = (int(v) for v in instances.boxes[t])
        x0, y0, x1, y1 = max(0, x0), max(0, y0), min(w, x1), min(h, y1)
        if x1 > x0 and y1 > y0:
            crop = cls[y0:y1, x0:x1]
            crop[instances.masks[t, y0:y1, x0:x1]] = labels[t]
    return cls


def uncertainty_map(
    views: Sequence[View],
    instances_per_view: Sequence[Instances],
    grid: TopDownGrid = TopDownGrid(),
    config: UncertaintyConfig = UncertaintyConfig(),
    points: Sequence[np.ndarray] | None = None,
    recognition=None,
) -> UncertaintyMap:
    """U_seg, U_obj and U on ``grid`` (``points``: precomputed ``camera.view_points``;
    ``recognition``: its unconfirmed objects add a hypothesis to U_obj, see above)."""
    if len(views) != len(instances_per_view):
        raise SmartxError(f"{len(views)} views but {len(instances_per_view)} instance sets")
    rows, cols = grid.shape
    n_cells = rows * cols
    mode = config.normalise
    seg_raw = np.zeros(n_cells, np.float64)
    seg_scaled = np.zeros(n_cells, np.float64)
    cell_area = grid.resolution**2
    cell_class: list[tuple[np.ndarray, np.ndarray]] = []
    entropies = []
    for k, (view, inst) in enumerate(zip(views, instances_per_view)):
        shape = view.depth.shape
        u = pixel_entropy(inst, shape)
        entropies.append(u)
        if len(inst) == 0:
            continue  # contributes zeros on every scale
        cls = pixel_classes(inst, shape)
        # Only pixels with depth inside some box or mask carry anything: lift just those
        # (flat pixel indices and np.take/np.compress: several times faster than (row, col),
        # fancy or boolean indexing).
        idx = np.flatnonzero(((u > 0) | (cls > 0)) & np.isfinite(view.depth))
        if len(idx) == 0:
            continue
        z = np.take(view.depth, idx).astype(np.float32)
        p = (
            lift_pixels(view, *np.divmod(idx, shape[1]), z)
            if points is None
            else np.take(points[k].reshape(-1, 3), idx, axis=0)
        )
        cell = grid.flat_cells(p[:, :2])
        inside = cell >= 0
        cell = np.compress(inside, cell)
        ua = np.compress(inside, np.take(u, idx)).astype(np.float64)
        view_sum = np.bincount(cell, weights=ua, minlength=n_cells)
        seg_raw += view_sum
        if mode == "mean":
            hits = np.bincount(cell, minlength=n_cells)
            touched = np.flatnonzero(hits)  # a few percent of the grid: divide only there
            seg_scaled[touched] += view_sum[touched] / hits[touched]
        elif mode == "footprint":
            zi = np.compress(inside, z).astype(np.float64)
            area = zi * zi / (view.intrinsics.fx * view.intrinsics.fy * cell_area)
            seg_scaled += np.bincount(cell, weights=ua * area, minlength=n_cells)
        ca = np.compress(inside, np.take(cls, idx))
        fg = ca > 0
        cell_class.append((cell[fg], ca[fg]))

    obj = np.zeros(n_cells, np.float32)
    if cell_class:
        cells = np.concatenate([c for c, _ in cell_class])
        labels = np.concatenate([lab for _, lab in cell_class])
        if len(cells):
            # One bit per class (1..27) per cell; the count of distinct classes is the popcount.
            bits = np.zeros(n_cells, np.uint32)
            np.bitwise_or.at(bits, cells, np.left_shift(np.uint32(1), labels.astype(np.uint32)))
            obj = np.bitwise_count(bits).astype(np.float32)

    seg = seg_raw if mode == "none" else seg_scaled / max(1, len(views))
    seg = seg.reshape(rows, cols).astype(np.float32)
    obj = obj.reshape(rows, cols)
    if recognition is not None and recognition.unconfirmed:
        obj = obj + unconfirmed_cells(recognition.unconfirmed, grid)
    total = seg + np.float32(config.lam) * obj
    return UncertaintyMap(
        seg=seg,
        obj=obj,
        total=total,
        seg_raw=seg_raw.reshape(rows, cols).astype(np.float32),
        pixel_entropy=tuple(entropies),
        lam=config.lam,
        normalisation=mode,
        grid=grid,
    )


def unconfirmed_cells(objects, grid: TopDownGrid) -> np.ndarray:
    """(rows, cols) float32: 1 on the cells under any of ``objects``' points, the 5 mm
    voxels spread over the 2 mm cells they cover."""
    from scipy.ndimage import binary_dilation

    rows, cols = grid.shape
    hit = np.zeros((rows, cols), bool)
    for o in objects:
        r, c, inside = grid.cells(o.points[:, :2])
        hit[r[inside], c[inside]] = True
    rs, cs = np.flatnonzero(hit.any(axis=1)), np.flatnonzero(hit.any(axis=0))
    if len(rs):  # dilated inside the hits' box and a cell around it: nothing changes outside
        r0, r1, c0, c1 = max(rs[0] - 1, 0), rs[-1] + 2, max(cs[0] - 1, 0), cs[-1] + 2
        hit[r0:r1, c0:c1] = binary_dilation(hit[r0:r1, c0:c1], np.ones((3, 3), bool))
    return hit.astype(np.float32)
