"""Per-object error evidence: what a look says about which of its objects are likely wrong.

For every fused object of a ``Recognition``, features that the error breakdown (scoring)
shows to go with duplicates, fragment merges and phantoms: how many views saw it and
whether their labels agree, the margin of its class vote, its points' extents against the
catalogue's extents for its class and its runner-up class, its same-class neighbours
(how near, and whether the two together still fit one object of the class), the runner-up
class among its neighbours (one object that two views labelled differently), and the
sizes of its member masks. Per look, the height-map volume that no object's footprint
covers: a hint of missed or hidden objects.

Made from the views alone (never ``View.seg``): ``research/error_evidence.py`` calibrates
and measures it against the breakdown's labels. New and opt-in: nothing in the pipeline
reads it yet.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import cv2
import numpy as np
from scipy.spatial import cKDTree  # pyright: ignore[reportAttributeAccessIssue]  (compiled, no stub)

from smartx.catalogue.classes import NUM_CLASSES
from smartx.core.errors import SmartxError
from smartx.perception.recognition.fusion import (
    RecognisedObject,
    Recognition,
    RecognitionConfig,
    class_extents,
    extents,
    fits_class,
    voxel_downsample,
)
from smartx.sim.camera import TopDownGrid

GAP_VOXEL = 0.01  # metres: the points' voxel when measuring the gaps between objects
NEIGHBOUR_GAP = 0.03  # metres between nearest points: a neighbour close enough to be the same object
FAR = 1.0  # metres: the distance given when there is no such neighbour
FULL_VIEW = 640 * 480  # mask sizes are given as a 640x480 view's, whatever the rig
OCCUPIED = 0.01  # metres: a height-map cell higher than this holds something (the baselines' rule)
FOOTPRINT = 0.012  # metres: an object's footprint is its points' cells grown by this (sparse voxels)
MIN_BLOB = 0.0004  # m^2: unexplained blobs smaller than this (2 x 2 cm) are edges and shadows


@dataclass(frozen=True)
class ObjectEvidence:
    """Error evidence of one recognised object (lengths in metres, ratios unitless)."""

    views: int  # distinct views that saw it
    members: int  # partitions (view masks) fused into it
    label_agreement: float  # share of its members whose own label is its voted class
    agreement: float  # fused probability of its class
    margin: float  # that probability minus the runner-up class's
    runner_up: int  # the runner-up class index (1..27)
    score: float  # its best member's detection score
    points: int  # voxels
    size_ratio: float  # the largest of its sorted extents over its class's sorted extents
    area_ratio: float  # (longest x second extent) over its class's
    fits: bool  # its points can be one object of its class (fusion.fits_class)
    fits_runner_up: bool  # ... of the runner-up class
    excess: float  # metres by which its worst extent overruns its class's limit (<= 0: fits)
    same_class_near: int  # same-class objects within NEIGHBOUR_GAP (nearest points)
    same_class_gap: float  # nearest points' distance to the nearest same-class object (FAR: none)
    union_fits: bool  # that object is within NEIGHBOUR_GAP and the two together fit one of the class
    runner_up_gap: float  # nearest points' distance to an object of its runner-up class (FAR: none)
    any_gap: float  # ... to any other object
    mask_pixels: float  # its largest member mask, in pixels of a 640x480 view
    mask_spread: float  # its smallest member mask over its largest (1: one mask)
    unexplained_near: float  # m^2 of unexplained height-map cells in its footprint's box grown by 4 cm

    def to_dict(self) -> dict[str, float | int | bool]:
        return {k: getattr(self, k) for k in self.__dataclass_fields__}


@dataclass(frozen=True)
class LookEvidence:
    """One look's objects' evidence, and what the height map holds that no object explains."""

    objects: tuple[ObjectEvidence, ...]  # in the recognition's order
    unexplained_area: float  # m^2 of occupied cells outside every recognised object's footprint
    unexplained_volume: float  # m^3 under those cells
    unexplained_blobs: int  # connected unexplained regions of at least MIN_BLOB
    largest_blob: float  # m^2
    unconfirmed: int  # fused objects not counted (one view, weak or contradicted)

    def to_dict(self) -> dict[str, float | int]:
        return {k: getattr(self, k) for k in self.__dataclass_fields__ if k != "objects"}


def _footprint(points: np.ndarray, grid: TopDownGrid) -> tuple[np.ndarray, np.ndarray]:
    """(rows, cols) of the grid cells under ``points`` (inside the grid)."""
    rows, cols, inside = grid.cells(points[:, :2].astype(np.float64))
    return rows[inside], cols[inside]


def _near_area(
    rows: np.ndarray, cols: np.ndarray, free: np.ndarray, radius: float, grid: TopDownGrid
) -> float:
    """m^2 of ``free`` cells in the box of the cells (rows, cols) grown by ``radius``: a
    box, not a disc, so a look's objects cost microseconds, not a dilation each."""
    if len(rows) == 0:
        return 0.0
    m = round(radius / grid.resolution)
    r0, c0 = max(0, rows.min() - m), max(0, cols.min() - m)
    return float(free[r0 : rows.max() + m + 1, c0 : cols.max() + m + 1].sum() * grid.resolution**2)


def _grow(mask: np.ndarray, radius: float, grid: TopDownGrid) -> np.ndarray:
    r = max(1, round(radius / grid.resolution))
    kernel = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * r + 1, 2 * r + 1))
    return cv2.dilate(mask.astype(np.uint8), kernel) > 0


def unexplained(
    recognition: Recognition, height_map: np.ndarray, grid: TopDownGrid
) -> tuple[np.ndarray, np.ndarray]:
    """(occupied cells no recognised object's footprint covers, the footprints' union) as
    boolean maps of ``grid``."""
    covered = np.zeros(grid.shape, bool)
    for o in recognition.objects:
        covered[_footprint(o.points, grid)] = True
    covered = _grow(covered, FOOTPRINT, grid)
    return (height_map > OCCUPIED) & ~covered, covered


def _mask_sizes(obj: RecognisedObject, instances: Sequence | None) -> tuple[float, float]:
    if instances is None:
        return 0.0, 1.0
    sizes = []
    for v, i in obj.members:
        inst = instances[v]
        x0, y0, x1, y1 = (int(c) for c in inst.boxes[i])  # the mask lies inside its box
        sizes.append(float(inst.masks[i, y0:y1, x0:x1].sum()) * FULL_VIEW / inst.masks[i].size)
    return max(sizes), (min(sizes) / max(sizes) if max(sizes) > 0 else 1.0)


def _gaps(objs: Sequence[RecognisedObject]) -> np.ndarray:
    """(n, n) nearest points' distances between objects, on their points down-sampled to
    GAP_VOXEL (a fifth of the queries, within a voxel of the exact distance), up to
    2 x NEIGHBOUR_GAP; beyond, their boxes' gap (a lower bound): far only needs to be far."""
    pts = [voxel_downsample(o.points, GAP_VOXEL) for o in objs]
    lo = np.array([p.min(axis=0) if len(p) else np.zeros(3) for p in pts]).reshape(-1, 3)
    hi = np.array([p.max(axis=0) if len(p) else np.zeros(3) for p in pts]).reshape(-1, 3)
    out = np.linalg.norm(np.maximum(0.0, np.maximum(lo[:, None] - hi[None], lo[None] - hi[:, None])), axis=2)
    reach = 2 * NEIGHBOUR_GAP
    near = np.triu(out < reach, 1)
    for j in np.flatnonzero(near.any(axis=0)):
        # Only the points of j's partners within reach of j's box can be nearest to j
        # (exact, and few): all of them in one query of j's tree, each partner's minimum.
        partners = np.flatnonzero(near[:, j])
        a = np.concatenate([pts[i] for i in partners])
        owner = np.repeat(np.arange(len(partners)), [len(pts[i]) for i in partners])
        inside = np.all((a >= lo[j] - reach) & (a <= hi[j] + reach), axis=1)
        d = np.full(len(partners), np.inf)
        if inside.any():
            tree = cKDTree(pts[j], balanced_tree=False, compact_nodes=False)  # built once, queried once
            dist = tree.query(a[inside], k=1, distance_upper_bound=reach)[0]
            np.minimum.at(d, owner[inside], dist)
        for k, i in enumerate(partners):
            out[i, j] = out[j, i] = d[k] if np.isfinite(d[k]) else max(out[i, j], reach)
    return out


def look_evidence(
    recognition: Recognition,
    *,
    instances: Sequence | None = None,
    height_map: np.ndarray | None = None,
    grid: TopDownGrid | None = None,
    config: RecognitionConfig = RecognitionConfig(),
) -> LookEvidence:
    """Every object's ``ObjectEvidence`` and the look's unexplained volume. ``instances``
    (per view, the segmenter's) give the mask sizes (0 without); ``height_map`` on ``grid``
    the unexplained volume (0 without)."""
    objs = recognition.objects
    ext_table = class_extents()
    grid = grid or TopDownGrid()
    if height_map is not None:
        if height_map.shape != grid.shape:
            raise SmartxError(f"height map {height_map.shape} is not the grid's {grid.shape}")
        free, _ = unexplained(recognition, height_map, grid)
        cell = grid.resolution**2
        rows, cols = np.flatnonzero(free.any(axis=1)), np.flatnonzero(free.any(axis=0))
        window = free[rows[0] : rows[-1] + 1, cols[0] : cols[-1] + 1] if len(rows) else free[:1, :1]
        n, _, stats, _ = cv2.connectedComponentsWithStats(window.astype(np.uint8), connectivity=8)
        areas = stats[1:, cv2.CC_STAT_AREA] * cell
        area, volume = float(free.sum() * cell), float(height_map[free].sum() * cell)
        blobs, largest = int((areas >= MIN_BLOB).sum()), float(areas.max()) if n > 1 else 0.0
    else:
        free, area, volume, blobs, largest = None, 0.0, 0.0, 0, 0.0
    gaps_all = _gaps(objs)
    out = []
    for i, o in enumerate(objs):
        probs = o.class_probs if o.class_probs is not None else np.eye(len(ext_table))[o.class_index]
        probs = probs[: NUM_CLASSES + 1]  # the runner-up among the catalogue's classes, not "other"
        order = np.argsort(probs[1:])[::-1] + 1
        runner = int(order[1]) if order[0] == o.class_index else int(order[0])
        e = extents(o.points)
        ce = ext_table[o.class_index]
        limit = ce * config.size_tolerance + config.size_margin
        gaps = [(float(gaps_all[i, j]), j) for j in range(len(objs)) if j != i]
        same = sorted((g, j) for g, j in gaps if objs[j].class_index == o.class_index)
        near_same = [g for g, _ in same if g < NEIGHBOUR_GAP]
        union = bool(near_same) and fits_class(
            np.concatenate([o.points, objs[same[0][1]].points]), o.class_index, config
        )
        runner_gaps = [g for g, j in gaps if objs[j].class_index == runner]
        biggest, spread = _mask_sizes(o, instances)
        near_free = (
            0.0 if free is None else _near_area(*_footprint(o.points, grid), free, FOOTPRINT + 0.03, grid)
        )
        out.append(
            ObjectEvidence(
                views=o.views,
                members=len(o.members),
                label_agreement=(
                    float(np.mean([lab == o.class_index for lab in o.labels])) if o.labels else 1.0
                ),
                agreement=o.agreement,
                margin=float(probs[o.class_index] - probs[runner]),
                runner_up=runner,
                score=float(o.score),
                points=len(o.points),
                size_ratio=float(np.max(e / ce)),
                area_ratio=float(e[0] * e[1] / (ce[0] * ce[1])),
                fits=bool(np.all(e <= limit)),
                fits_runner_up=bool(
                    np.all(e <= ext_table[runner] * config.size_tolerance + config.size_margin)
                ),
                excess=float(np.max(e - limit)),
                same_class_near=len(near_same),
                same_class_gap=same[0][0] if same else FAR,
                union_fits=union,
                runner_up_gap=min(runner_gaps) if runner_gaps else FAR,
                any_gap=min(g for g, _ in gaps) if gaps else FAR,
                mask_pixels=biggest,
                mask_spread=spread,
                unexplained_near=near_free,
            )
        )
    return LookEvidence(tuple(out), area, volume, blobs, largest, len(recognition.unconfirmed))
