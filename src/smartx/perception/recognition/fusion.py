"""Recognition: lift each view's instance masks to world points and merge them across views.

Every instance of every view becomes a point-cloud partition (its eroded mask lifted with
that view's depth, minus the table and whatever lies outside the workspace, voxel
down-sampled). Partitions merge into objects iteratively until no object grows; the
result is a count per class. Two fusion rules (``RecognitionConfig.fusion``):

- ``"paper"`` (eq. 1): two objects merge when their predicted classes agree and their
  Chamfer distance is below ``h``. One object that two views label differently, or that
  one view splits in two, is counted twice.
- ``"v2"`` (the default): partitions associate by geometry first, closest pairs first.
  Objects of one class join below ``h``, or below ``overlap_h`` when at least
  ``min_overlap`` of the nearer one's points lie within ``contact`` of the other (a face
  that only one view saw is far from the rest on average, not everywhere); objects whose
  classes differ join below ``h`` only if each also explains the other (both directed
  distances under ``cross_h``: a small object against a large one's side does not).
  Two partitions of one view join only when they carry the same label and that view's
  pieces of the two together fit that class's size (``catalogue`` extents): a split mask,
  not two touching objects.
  Each fused object takes the class of its views' score-weighted class distributions
  (kept as ``RecognisedObject.class_probs``); an object that a single view saw with a
  score under ``min_single_score`` is not counted (``Recognition.unconfirmed``).

  A single view's object above that score is not counted either when another view had a
  clear line to most of its points (``seen_elsewhere``: that view's depth there reaches
  the point) and found nothing there to join it; one hidden from the other views still
  counts. Why v2 (with the paper's rule most duplicates were one object that two views
  labelled differently) and how its settings were chosen with the error breakdown
  (``breakdown.py``): docs/experiments/fusion.md.

Only the segmenter's output and the depth images are used, never ``View.seg``.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from functools import cache
from typing import ClassVar

import cv2
import numpy as np
from scipy.spatial import cKDTree  # pyright: ignore[reportAttributeAccessIssue]  (compiled, no stub)

from smartx.catalogue.classes import NUM_CLASSES, OTHER, OTHER_INDEX, class_by_index
from smartx.core.errors import SmartxError
from smartx.perception.segmentation.base import SCORE_THRESHOLD, Instances
from smartx.sim.camera import pixels_to_world, project
from smartx.sim.scene import View, Workspace

MERGE_H_HELP = (
    "merge threshold h in metres (default 0.018): two partitions (of one class, with --fusion paper) are one object when their "
    "Chamfer distance is below h; Chamfer = the smaller of the two directed mean nearest-neighbour "
    "distances (mean over A of the distance to the nearest point of B, and B to A), unsquared"
)


FUSIONS = ("v2", "paper")
VOTES = ("sum", "log")


@dataclass(frozen=True)
class RecognitionConfig:
    """How masks become points and points become counted objects.

    ``h`` is in metres, on unsquared distances. The Chamfer distance d(A, B) is
    min(mean_a min_b |a - b|, mean_b min_a |a - b|): the partial-view form, because two
    cameras see different faces of one object and only one of the two sets is, on
    average, close to the other (a side view holds the top that the overhead camera saw,
    not the reverse). The paper's h = 0.001 has no units; the authors' code compares 0.005
    with squared distances (about 7 cm RMS, loose enough to merge neighbours).

    The default 0.018 m lies between the distance of two views of one object and that of
    two same-class neighbours (measured on pybullet renders of YCB clutter:
    docs/experiments/fusion.md). Objects narrower than about 2h (markers, spoons) can still
    merge with a touching twin.
    """

    h: float = 0.018  # metres: the merge threshold of eq. 1
    erode_px: int = 2  # strips the boundary pixels whose depth belongs to a neighbour
    voxel: float = 0.005  # metres; equalises point density across views and bounds KD-tree sizes
    table_z: float = 0.005  # metres: points lower than this are the table
    min_points: int = 10  # voxels; fewer is a sliver or a false detection
    min_score: float = SCORE_THRESHOLD  # the paper's 0.35; a no-op when the segmenter already applied it
    max_query: int | None = 256  # points per directed query (strided subset); None: all
    v2_max_query: int | None = (
        64  # the same for v2, which compares every nearby pair, not only same-class ones
    )
    max_rounds: int = 100
    fusion: str = "v2"  # v2 | paper (see the module docstring)
    vote: str = (
        "sum"  # v2's class vote: sum (score-weighted probabilities) | log (score-weighted log-probabilities)
    )
    size_tolerance: float = (
        1.25  # v2: each sorted extent of a fused object may exceed its class's by this factor ...
    )
    size_margin: float = 0.015  # ... plus this many metres (partial views, bled masks, tilted poses)
    min_single_score: float = 0.4  # v2: an object seen by one view only counts from this score up
    cross_h: float = (
        0.08  # v2: metres; objects of different classes join only if both directed distances are below this
    )
    overlap_h: float = 0.035  # v2: metres; same-class objects up to this Chamfer distance join if ...
    min_overlap: float = (
        0.15  # ... this fraction of the nearer one's points lies within ``contact`` of the other
    )
    contact: float = 0.01  # metres
    seen_elsewhere: float = (
        0.7  # v2: ... nor when this fraction of its points lay open to another view's camera (1: off)
    )
    visibility_tol: float = (
        0.01  # metres: a point is open to a view whose depth there reaches this close to it
    )
    open_set: float = 0.0  # a counted object whose agreement is below this, or larger than its
    # class by more than ``open_set_excess``, is ``unknown`` (``Recognition.unknown``); 0: closed set
    open_set_excess: float = 0.2  # metres: the most a sorted extent may exceed its class's (open set)
    # (open set) an object whose fused probability of "other" is at least this is unknown too: the
    # views that took it for something outside the catalogue, outvoted (1: off)
    open_set_other: float = 1.0

    HELP: ClassVar[dict[str, str]] = {
        "h": MERGE_H_HELP,
        "erode_px": "pixels eroded off every instance mask before lifting it to 3-D",
        "voxel": "voxel size in metres for down-sampling each partition's points",
        "table_z": "points lower than this (metres above the table top) are dropped as table",
        "min_points": "partitions with fewer voxels than this after filtering are dropped",
        "min_score": "instances scoring below this are ignored",
        "fusion": "how partitions become objects: v2 (geometry first, then a class vote; the default) or paper (eq. 1: same class and Chamfer < h)",
        "open_set": "an object whose fused class probability is below this, or too large for its class, is counted as unknown (0: off)",
    }

    def __post_init__(self) -> None:
        if not self.h > 0:
            raise SmartxError(f"merge threshold h must be positive (metres), got {self.h}")
        if not self.voxel > 0:
            raise SmartxError(f"voxel size must be positive (metres), got {self.voxel}")
        if self.erode_px < 0 or self.min_points < 1:
            raise SmartxError("erode_px must be >= 0 and min_points >= 1")
        if self.fusion not in FUSIONS:
            raise SmartxError(f"unknown fusion {self.fusion!r}; use one of {', '.join(FUSIONS)}")
        if self.vote not in VOTES:
            raise SmartxError(f"unknown class vote {self.vote!r}; use one of {', '.join(VOTES)}")
        if not (self.size_tolerance >= 1 and self.size_margin >= 0):
            raise SmartxError("size_tolerance must be >= 1 and size_margin >= 0")
        if not (0 < self.seen_elsewhere <= 1 and self.visibility_tol >= 0):
            raise SmartxError("seen_elsewhere must be in (0, 1] and visibility_tol >= 0")
        if not 0 <= self.open_set < 1:
            raise SmartxError(f"open_set must be in [0, 1) (0: closed set), got {self.open_set}")
        if not 0 < self.open_set_other <= 1:
            raise SmartxError(f"open_set_other must be in (0, 1] (1: off), got {self.open_set_other}")


@dataclass(frozen=True, eq=False)
class Partition:
    """One instance of one view lifted to the world: what eq. 1 merges."""

    points: np.ndarray  # (N, 3) float32 world points, voxel down-sampled
    # (28,) the instance's class distribution, column 0 background; (29,) with "other"
    class_probs: np.ndarray
    score: float
    view: int = 0
    index: int = 0  # the instance's index in its view

    @property
    def label(self) -> int:
        """Predicted class 1..27, or 28 (``other``) (background never)."""
        return 1 + int(np.argmax(self.class_probs[1:]))


@dataclass(frozen=True, eq=False)
class RecognisedObject:
    class_name: str
    points: np.ndarray  # (N, 3) float32 world points, voxel down-sampled
    score: float  # the best detection score among its members
    members: tuple[tuple[int, int], ...]  # (view index, instance index) of each merged partition
    class_index: int = 0  # 1..27; 28 (``other``, unknown) from a segmenter trained with distractors
    # (28,) the fused class distribution (sums to 1); (29,) with "other"
    class_probs: np.ndarray | None = None
    labels: tuple[int, ...] = ()  # each member's own predicted class, in ``members`` order

    @property
    def views(self) -> int:
        """Number of distinct views that saw it."""
        return len({v for v, _ in self.members})

    @property
    def agreement(self) -> float:
        """Fused probability of the voted class: 1 when every view agrees and is sure."""
        return 1.0 if self.class_probs is None else float(self.class_probs[self.class_index])

    @property
    def nearest_class(self) -> str:
        """The catalogue class it is most like: its own, or for an ``other`` the likeliest
        catalogue class of its fused distribution."""
        if self.class_index != OTHER_INDEX or self.class_probs is None:
            return self.class_name
        return class_by_index(1 + int(np.argmax(self.class_probs[1:OTHER_INDEX]))).name


@dataclass(frozen=True, eq=False)
class Recognition:
    objects: tuple[RecognisedObject, ...]
    counts: dict[str, int]  # class name -> number of objects, sorted by name
    partitions: int = 0  # partitions that survived filtering, before merging
    dropped: int = 0  # instances dropped (low score, too few points on the table)
    rounds: int = 0  # merge iterations until nothing grew
    unconfirmed: tuple[RecognisedObject, ...] = ()  # fused objects not counted: one view, low score (v2)
    # objects no catalogue class explains: voted "other" (a segmenter trained with it) or the ``open_set`` rule
    unknown: tuple[RecognisedObject, ...] = ()

    @property
    def total(self) -> int:
        return len(self.objects)


@dataclass(eq=False)
class _Part:
    """A partition or a merged object while merging (mutable scratch, never returned)."""

    points: np.ndarray
    cls: int
    vec: np.ndarray  # score-weighted sum of class probability vectors
    score: float
    members: list[tuple[int, int]]
    labels: list[int] = field(default_factory=list)  # each member's own label (v2's same-view guard)
    logv: np.ndarray | None = None  # score-weighted sum of log class probabilities (v2, vote "log")
    pieces: list[np.ndarray] = field(
        default_factory=list
    )  # each member's own points, in ``members`` order (v2)
    lo: np.ndarray = field(init=False)
    hi: np.ndarray = field(init=False)
    _tree: cKDTree | None = field(default=None, init=False)

    def __post_init__(self) -> None:
        self.lo, self.hi = column_bounds(self.points)

    @property
    def tree(self) -> cKDTree:
        if self._tree is None:
            # unbalanced: built a quarter faster; the nearest distances are the same to the bit
            self._tree = cKDTree(self.points, balanced_tree=False)
        return self._tree


def column_bounds(points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``points.min(axis=0), points.max(axis=0)`` of an (N, D) array, one column at a time:
    numpy reduces over a length-3 inner axis about ten times slower than along a column."""
    cols = [points[:, d] for d in range(points.shape[1])]
    return np.array([c.min() for c in cols]), np.array([c.max() for c in cols])


def voxel_downsample(points: np.ndarray, voxel: float) -> np.ndarray:
    """One point per occupied voxel: the mean of the points in it (float32)."""
    if len(points) == 0:
        return np.zeros((0, 3), np.float32)
    # One column at a time: numpy's arithmetic over a length-3 inner axis is several times
    # slower than along a column (see column_bounds).
    cols = [points[:, d] for d in range(3)]
    keys = [np.floor(c / voxel).astype(np.int64) for c in cols]
    lo = [int(k.min()) for k in keys]
    span = [int(k.max()) - low + 1 for k, low in zip(keys, lo)]
    flat = ((keys[0] - lo[0]) * span[1] + (keys[1] - lo[1])) * span[2] + (keys[2] - lo[2])
    n_bins = span[0] * span[1] * span[2]
    out = []
    if n_bins <= 4 * len(points) + 65536:
        # Dense bins beat sorting by far for compact partitions (the usual case); summing
        # straight into them needs no voxel index per point.
        counts = np.bincount(flat, minlength=n_bins)
        occupied = np.flatnonzero(counts)
        counts = counts.take(occupied)
        for c in cols:
            out.append(np.bincount(flat, weights=c, minlength=n_bins).take(occupied) / counts)
    else:
        _, inverse, counts = np.unique(flat, return_inverse=True, return_counts=True)
        for c in cols:
            out.append(np.bincount(inverse, weights=c, minlength=len(counts)) / counts)
    return np.stack(out, axis=1).astype(np.float32)


def _directed(src: np.ndarray, tree: cKDTree, max_query: int | None) -> float:
    """Mean distance from the points of ``src`` to their nearest neighbours in ``tree``;
    with ``max_query`` an evenly strided subset of at most that many points stands in
    (deterministic, and the mean of a few hundred distances is already stable)."""
    if max_query is not None and len(src) > max_query:
        src = src[:: -(-len(src) // max_query)]
    return float(tree.query(src, k=1)[0].mean())


def chamfer(
    a: np.ndarray,
    b: np.ndarray,
    tree_a: cKDTree | None = None,
    tree_b: cKDTree | None = None,
    max_query: int | None = None,
) -> float:
    """min of the two directed mean nearest-neighbour distances between point sets, metres."""
    if len(a) == 0 or len(b) == 0:
        return float("inf")
    tree_a = tree_a if tree_a is not None else cKDTree(a)
    tree_b = tree_b if tree_b is not None else cKDTree(b)
    return min(_directed(a, tree_b, max_query), _directed(b, tree_a, max_query))


def _box_bound(src: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> float:
    """Mean distance from ``src`` to a bounding box: a lower bound of the directed
    distance to any set inside it, at a fraction of a KD-tree query's cost."""
    return float(np.linalg.norm(src - np.clip(src, lo, hi), axis=1).mean())


def _closer_than(a: _Part, b: _Part, h: float, max_query: int | None) -> bool:
    """chamfer(a, b) < h, querying the smaller set first: it is the one usually explained
    by the other, and a hit there spares the second query."""
    if len(a.points) > len(b.points):
        a, b = b, a
    for src, dst in ((a, b), (b, a)):
        q = src.points
        if max_query is not None and len(q) > max_query:
            q = q[:: -(-len(q) // max_query)]
        if _box_bound(q, dst.lo, dst.hi) < h and float(dst.tree.query(q, k=1)[0].mean()) < h:
            return True
    return False


def lift_pixels(view: View, v: np.ndarray, u: np.ndarray, z: np.ndarray | None = None) -> np.ndarray:
    """World points (N, 3) float32 of the pixels (rows v, columns u), the same as
    ``camera.view_points`` gives for them (NaN where depth is not finite)."""
    return pixels_to_world(u, v, view.depth[v, u] if z is None else z, view.intrinsics, view.T_world_cam)


def lift_instances(
    view: View,
    instances: Instances,
    config: RecognitionConfig,
    workspace: Workspace,
    points: np.ndarray | None = None,
    view_index: int = 0,
) -> tuple[list[Partition], int]:
    """The partitions of one view and the number of instances dropped (``points``: that
    view's precomputed ``camera.view_points``; otherwise only mask pixels are lifted)."""
    if len(instances) == 0:
        return [], 0
    h, w = view.depth.shape
    kernel = np.ones((3, 3), np.uint8)
    pad = config.erode_px + 1
    parts: list[Partition] = []
    dropped = 0
    for i in range(len(instances)):
        score = float(instances.scores[i])
        if score < config.min_score:
            dropped += 1
            continue
        x0, y0, x1, y1 = (int(v) for v in instances.boxes[i])
        x0, y0, x1, y1 = max(0, x0 - pad), max(0, y0 - pad), min(w, x1 + pad), min(h, y1 + pad)
        if x1 <= x0 or y1 <= y0:
            dropped += 1
            continue
        mask = instances.masks[i, y0:y1, x0:x1]
        if config.erode_px:
            eroded = cv2.erode(mask.view(np.uint8), kernel, iterations=config.erode_px).view(bool)
            # Thin objects would vanish: keep the raw mask rather than lose them.
            if eroded.sum() >= config.min_points:
                mask = eroded
        mv, mu = np.nonzero(mask)
        mv += y0
        mu += x0
        # flat indices, np.take/np.compress and per-column tests: a (row, col) gather, fancy
        # or boolean indexing and a 2-D all(axis=1) each cost several times more
        p = (
            lift_pixels(view, mv, mu)
            if points is None
            else np.take(points.reshape(-1, 3), mv * w + mu, axis=0)
        )
        x, y, z = p[:, 0], p[:, 1], p[:, 2]
        keep = (
            np.isfinite(x)
            & np.isfinite(y)
            & np.isfinite(z)
            & (z > config.table_z)
            & (np.abs(x) <= workspace.size_x / 2)
            & (np.abs(y) <= workspace.size_y / 2)
        )
        p = voxel_downsample(np.compress(keep, p, axis=0), config.voxel)
        if len(p) < config.min_points:
            dropped += 1
            continue
        parts.append(Partition(p, instances.class_probs[i].astype(np.float64), score, view_index, i))
    return parts, dropped


def _merge(parts: Sequence[Partition], config: RecognitionConfig) -> tuple[list[_Part], int]:
    """Paper eq. 1: merge same-class objects closer than h until no object grows."""
    objs = [
        _Part(p.points, p.label, p.score * p.class_probs, p.score, [(p.view, p.index)], [p.label])
        for p in parts
    ]
    dirty = np.ones(len(objs), bool)
    rounds = 0
    h = config.h
    while dirty.any() and rounds < config.max_rounds and len(objs) > 1:
        rounds += 1
        n = len(objs)
        cls = np.array([o.cls for o in objs])
        lo = np.stack([o.lo for o in objs])
        hi = np.stack([o.hi for o in objs])
        # Every nearest-neighbour distance is at least the gap between bounding boxes,
        # so pairs farther apart than h cannot merge and are never queried.
        gap = np.maximum(0.0, np.maximum(lo[:, None] - hi[None], lo[None] - hi[:, None]))
        near = (np.linalg.norm(gap, axis=2) < h) & (cls[:, None] == cls[None])
        near &= dirty[:, None] | dirty[None]  # unchanged pairs were already found too far
        ii, jj = np.nonzero(np.triu(near, 1))
        parent = np.arange(n)

        def root(x: int) -> int:
            return _find(parent, x)  # noqa: B023 (called only in this pass of the loop)

        merged_any = False
        for i, j in zip(ii.tolist(), jj.tolist()):
            ri, rj = root(i), root(j)
            if ri == rj:
                continue
            a, b = objs[i], objs[j]
            if _closer_than(a, b, h, config.max_query):
                parent[max(ri, rj)] = min(ri, rj)
                merged_any = True
        if not merged_any:
            break
        objs, dirty = _regroup(objs, root, config.voxel)
    return objs, rounds


@cache
def class_extents() -> np.ndarray:
    """(29, 3) each class's extents in metres, sorted longest first (row 0 unused); row 28,
    ``other``, the largest of the catalogue's: an unknown object is some household thing."""
    ext = np.zeros((OTHER_INDEX + 1, 3))
    for c in range(1, NUM_CLASSES + 1):
        ext[c] = sorted(class_by_index(c).extents, reverse=True)
    ext[OTHER_INDEX] = ext[1 : NUM_CLASSES + 1].max(axis=0)
    return ext


def extents(points: np.ndarray) -> np.ndarray:
    """Robust extents of a point set, longest first: its 2-98 % spans along its principal
    axes (a pose-free box, so a tilted object measures its own size). Percentiles,
    because a bled mask edge lifts a few points onto the neighbour behind."""
    if len(points) < 4:
        return np.zeros(3)
    x = points.astype(np.float64)
    x = x - x.mean(axis=0)
    _, vecs = np.linalg.eigh(x.T @ x)
    lo, hi = np.percentile(x @ vecs, [2, 98], axis=0)
    return np.sort(hi - lo)[::-1]


def fits_class(points: np.ndarray, cls: int, config: RecognitionConfig) -> bool:
    """Whether ``points`` can be one object of class ``cls``: every sorted extent within
    the class's (sorted) one times the tolerance plus the margin."""
    limit = class_extents()[cls] * config.size_tolerance + config.size_margin
    return bool(np.all(extents(points) <= limit))


def _subset(points: np.ndarray, max_query: int | None) -> np.ndarray:
    if max_query is not None and len(points) > max_query:
        return points[:: -(-len(points) // max_query)]
    return points


def _box_bounds(q: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """``_box_bound`` of one point set against k boxes (k, 3) at once: (k,)."""
    d = q[None] - np.clip(q[None], lo[:, None], hi[:, None])
    return np.sqrt((d * d).sum(axis=2)).mean(axis=1)


def _association(
    a: _Part, b: _Part, config: RecognitionConfig, qa: np.ndarray, qb: np.ndarray, ba: float, bb: float
) -> float:
    """v2's association distance between a and b (``qa``, ``qb``: their query subsets;
    ``ba``, ``bb``: the box bounds of qa against b's box and qb against a's): the Chamfer
    distance, for two objects of one class below h or below ``overlap_h`` when they touch
    enough, for two whose classes differ below h with both directed distances under
    ``cross_h`` (each explains the other, not just the smaller one lying against the
    larger); else inf. The box bounds (lower bounds of each directed distance) settle most
    pairs without a KD-tree query."""
    inf = float("inf")
    if min(ba, bb) >= (max(config.h, config.overlap_h) if a.cls == b.cls else config.h):
        return inf
    if a.cls == b.cls:
        # Beyond h, a same-class pair still joins when much of one lies against the other:
        # a face that only one view saw is far from the rest on average, not everywhere.
        limit = max(config.h, config.overlap_h)
        best, touching = inf, 0.0
        for bound, q, dst in sorted(((ba, qa, b), (bb, qb, a)), key=lambda t: (t[0], len(t[1]))):
            if bound < min(best, limit):
                dist = dst.tree.query(q, k=1)[0]
                if dist.mean() < best:
                    best, touching = float(dist.mean()), float((dist < config.contact).mean())
        if best < config.h or (best < config.overlap_h and touching >= config.min_overlap):
            return best
        return inf
    if max(ba, bb) >= config.cross_h:
        return inf
    d1 = float(b.tree.query(qa, k=1)[0].mean())
    if d1 >= config.cross_h:
        return inf
    d2 = float(a.tree.query(qb, k=1)[0].mean())
    d = min(d1, d2)
    return d if d2 < config.cross_h and d < config.h else inf


def _vote(vec: np.ndarray, logv: np.ndarray | None, vote: str) -> np.ndarray:
    """The fused class distribution (28,) from summed score-weighted probabilities or
    log-probabilities; background (column 0) is kept in it but never wins the vote."""
    if vote == "log" and logv is not None:
        z = np.exp(logv - logv.max())
        return z / z.sum()
    total = vec.sum()
    return vec / total if total > 0 else np.full(len(vec), 1.0 / len(vec))


def _voted(vec: np.ndarray, logv: np.ndarray | None, vote: str) -> int:
    return 1 + int(np.argmax(_vote(vec, logv, vote)[1:]))


def _labels_clash(a: _Part, b: _Part, shared: set[int] | None = None) -> bool:
    """Whether a and b hold partitions of one view with different labels (two objects)."""
    if shared is None:
        shared = {v for v, _ in a.members} & {v for v, _ in b.members}
    return (
        bool(shared)
        and len({lab for (v, _), lab in zip(a.members + b.members, a.labels + b.labels) if v in shared}) > 1
    )


def _joinable(a: _Part, b: _Part, config: RecognitionConfig) -> bool:
    """v2's guard against joining two objects that merely touch: two partitions of one
    view are two objects unless they look like one mask split in two (the segmenter gave
    them the same label, and that view's pieces of the two together fit that class's size)."""
    shared = {v for v, _ in a.members} & {v for v, _ in b.members}
    if not shared:
        return True
    if _labels_clash(a, b, shared):
        return False
    logv = None if a.logv is None or b.logv is None else a.logv + b.logv
    # The shared view's own pieces, not the whole union: another view's bled mask can make
    # an object overrun its class already, and a piece of it should still join.
    own = [p for (v, _), p in zip(a.members + b.members, a.pieces + b.pieces) if v in shared]
    return fits_class(
        np.concatenate(own or [a.points, b.points]), _voted(a.vec + b.vec, logv, config.vote), config
    )


def _find(parent, x: int) -> int:
    """Union-find root of ``x``, halving the path on the way."""
    while parent[x] != x:
        parent[x] = parent[parent[x]]
        x = parent[x]
    return x


def _regroup(
    objs: list[_Part], root, voxel: float, vote: str | None = None
) -> tuple[list[_Part], np.ndarray]:
    """One object per union-find root; the merged ones are marked to be compared again."""
    groups: dict[int, list[int]] = {}
    for k in range(len(objs)):
        groups.setdefault(root(k), []).append(k)
    new_objs, dirty = [], []
    for members in groups.values():
        new_objs.append(
            objs[members[0]] if len(members) == 1 else _combine([objs[k] for k in members], voxel, vote)
        )
        dirty.append(len(members) > 1)
    return new_objs, np.array(dirty)


def _combine(group: list[_Part], voxel: float, vote: str | None = None) -> _Part:
    """One object from a group; its class is the first member's (paper: all agree) or,
    with ``vote``, the group's voted class."""
    pts = voxel_downsample(np.concatenate([g.points for g in group]), voxel)
    vec = np.sum([g.vec for g in group], axis=0)
    logvs = [g.logv for g in group if g.logv is not None]
    logv = np.sum(logvs, axis=0) if len(logvs) == len(group) else None  # None: a member has none
    members = [(m, lab) for g in group for m, lab in zip(g.members, g.labels)]
    pieces = [p for g in group for p in g.pieces]  # empty for the paper's rule
    order = sorted(range(len(members)), key=members.__getitem__)
    cls = group[0].cls if vote is None else _voted(vec, logv, vote)
    return _Part(
        pts,
        cls,
        vec,
        max(g.score for g in group),
        [members[k][0] for k in order],
        [members[k][1] for k in order],
        logv,
        [pieces[k] for k in order] if len(pieces) == len(members) else [],
    )


def _merge_v2(parts: Sequence[Partition], config: RecognitionConfig) -> tuple[list[_Part], int]:
    """Class-agnostic association: the closest associated pairs first, each join checked
    against the guards on the two groups as they stand, until no object grows."""
    eps = 1e-6
    objs = [
        _Part(
            p.points,
            p.label,
            p.score * p.class_probs,
            p.score,
            [(p.view, p.index)],
            [p.label],
            p.score * np.log(p.class_probs + eps),
            [p.points],
        )
        for p in parts
    ]
    dirty = np.ones(len(objs), bool)
    rounds = 0
    h = config.h
    cfg = replace(config, max_query=config.v2_max_query)
    while dirty.any() and rounds < config.max_rounds and len(objs) > 1:
        rounds += 1
        n = len(objs)
        lo = np.stack([o.lo for o in objs])
        hi = np.stack([o.hi for o in objs])
        gap = np.maximum(0.0, np.maximum(lo[:, None] - hi[None], lo[None] - hi[:, None]))
        near = np.linalg.norm(gap, axis=2) < h
        near &= dirty[:, None] | dirty[None]
        np.fill_diagonal(near, False)
        near |= near.T
        # Each object's query subset against every candidate partner's box in one go.
        subsets = [_subset(o.points, cfg.max_query) for o in objs]
        bound = np.full((n, n), np.inf)
        for i in np.flatnonzero(near.any(axis=1)):
            js = np.flatnonzero(near[i])
            bound[i, js] = _box_bounds(subsets[i], lo[js], hi[js])
        # The box bounds settle most pairs (``_association``'s first tests), all at once here.
        cls = np.array([o.cls for o in objs])
        same = cls[:, None] == cls[None]
        low, high = np.minimum(bound, bound.T), np.maximum(bound, bound.T)
        near &= (low < np.where(same, max(h, config.overlap_h), h)) & (same | (high < config.cross_h))
        ii, jj = np.nonzero(np.triu(near, 1))
        pairs = []
        for i, j in zip(ii.tolist(), jj.tolist()):
            if _labels_clash(objs[i], objs[j]):
                continue  # the guard refuses them whatever their distance: spare the queries
            d = _association(objs[i], objs[j], cfg, subsets[i], subsets[j], bound[i, j], bound[j, i])
            if d < float("inf"):
                pairs.append((d, i, j))
        pairs.sort()
        parent = list(range(n))
        state: dict[int, _Part] = {}  # root -> the group as it stands (members, labels, points, votes)

        def root(x: int) -> int:
            return _find(parent, x)  # noqa: B023 (called only in this pass of the loop)

        merged_any = False
        for _, i, j in pairs:
            ri, rj = root(i), root(j)
            if ri == rj:
                continue
            a, b = state.get(ri, objs[ri]), state.get(rj, objs[rj])
            if not _joinable(a, b, config):
                continue
            keep, gone = min(ri, rj), max(ri, rj)
            parent[gone] = keep
            state[keep] = _Part(
                np.concatenate([a.points, b.points]),
                a.cls,
                a.vec + b.vec,
                max(a.score, b.score),
                a.members + b.members,
                a.labels + b.labels,
                None if a.logv is None or b.logv is None else a.logv + b.logv,
                a.pieces + b.pieces,
            )
            state.pop(gone, None)
            merged_any = True
        if not merged_any:
            break
        objs, dirty = _regroup(objs, root, config.voxel, config.vote)
    return objs, rounds


def _open_to(points: np.ndarray, view: View, tol: float) -> tuple[int, int]:
    """(points inside ``view``'s image, points of them its camera had a clear line to):
    its depth there reaches at least to the point (less ``tol``), so nothing hid it. A
    pixel without depth (a sensor's hole) says nothing either way: not open."""
    uv, z = project(points.astype(np.float64), view.intrinsics, view.T_world_cam)
    h, w = view.depth.shape
    with np.errstate(invalid="ignore"):
        u, v = np.round(uv[:, 0]), np.round(uv[:, 1])
        inside = (z > 0) & (u >= 0) & (u < w) & (v >= 0) & (v < h)
    d = view.depth[v[inside].astype(np.int64), u[inside].astype(np.int64)]
    return int(inside.sum()), int((np.isfinite(d) & (d >= z[inside] - tol)).sum())


def _seen_by_another_view(obj: RecognisedObject, views: Sequence[View], config: RecognitionConfig) -> bool:
    """Whether another view than the one that saw ``obj`` had a clear line to at least
    ``seen_elsewhere`` of its points (and 5 of them in its image): that view should have
    found it there, so one view's detection alone is not enough."""
    own = {v for v, _ in obj.members}
    for k, view in enumerate(views):
        if k not in own:
            inside, open_ = _open_to(obj.points, view, config.visibility_tol)
            if inside >= 5 and open_ >= config.seen_elsewhere * inside:
                return True
    return False


def merge(
    partitions: Sequence[Partition],
    config: RecognitionConfig = RecognitionConfig(),
    dropped: int = 0,
    views: Sequence[View] | None = None,
) -> Recognition:
    """Objects and counts per class from partitions (``config.fusion``: v2 or paper eq. 1);
    with the ``views`` they came from, v2 also checks a single view's object against the
    others (``seen_elsewhere``)."""
    if config.fusion == "paper":
        objs, rounds = _merge(partitions, config)
    else:
        objs, rounds = _merge_v2(partitions, config)
    recognised, unconfirmed, unknown = [], [], []
    for o in objs:
        # The fused class distribution; background (column 0) never wins the vote.
        dist = _vote(o.vec, o.logv, config.vote if config.fusion == "v2" else "sum")
        index = 1 + int(np.argmax(dist[1:]))
        name = OTHER if index == OTHER_INDEX else class_by_index(index).name
        r = RecognisedObject(name, o.points, o.score, tuple(o.members), index, dist, tuple(o.labels))
        # One view's weak detection is not enough evidence that an object is there, nor a
        # confident one where another view looked and found nothing to join it (v2).
        weak = (
            config.fusion == "v2"
            and r.views == 1
            and (
                o.score < config.min_single_score
                or (
                    views is not None
                    and config.seen_elsewhere < 1
                    and _seen_by_another_view(r, views, config)
                )
            )
        )
        if weak:
            unconfirmed.append(r)
        elif index == OTHER_INDEX or (config.open_set > 0 and is_unknown(r, config)):
            unknown.append(r)
        else:
            recognised.append(r)
    recognised.sort(key=lambda r: (r.class_name, r.members))
    unconfirmed.sort(key=lambda r: (r.class_name, r.members))
    unknown.sort(key=lambda r: r.members)
    counts: dict[str, int] = {}
    for r in recognised:
        counts[r.class_name] = counts.get(r.class_name, 0) + 1
    return Recognition(
        tuple(recognised),
        dict(sorted(counts.items())),
        len(partitions),
        dropped,
        rounds,
        tuple(unconfirmed),
        tuple(unknown),
    )


def is_unknown(obj: RecognisedObject, config: RecognitionConfig) -> bool:
    """The open-set rule: no catalogue class explains ``obj`` when its views' fused
    probability of the voted class is under ``config.open_set``, their fused probability of
    ``other`` reaches ``config.open_set_other``, or one of its sorted extents exceeds that
    class's by more than ``config.open_set_excess`` (partial views make objects look smaller,
    never larger). Calibrated on rendered clutters with distractors: research/open_set.py,
    docs/guides/real-camera.md."""
    probs = obj.class_probs
    p_other = float(probs[OTHER_INDEX]) if probs is not None and len(probs) > OTHER_INDEX else 0.0
    return (
        obj.agreement < config.open_set
        or p_other >= config.open_set_other
        or size_excess(obj.points, obj.class_index) > config.open_set_excess
    )


def size_excess(points: np.ndarray, cls: int) -> float:
    """Metres by which ``points``' largest sorted extent exceeds class ``cls``'s (negative: smaller)."""
    return float((extents(points) - class_extents()[cls]).max())


def lift(
    views: Sequence[View],
    instances_per_view: Sequence[Instances],
    config: RecognitionConfig = RecognitionConfig(),
    workspace: Workspace = Workspace(),
    points: Sequence[np.ndarray] | None = None,
) -> tuple[list[Partition], int]:
    """Every view's partitions, and how many instances were dropped."""
    if len(views) != len(instances_per_view):
        raise SmartxError(f"{len(views)} views but {len(instances_per_view)} instance sets")
    parts: list[Partition] = []
    dropped = 0
    for k, (view, inst) in enumerate(zip(views, instances_per_view)):
        p, d = lift_instances(view, inst, config, workspace, None if points is None else points[k], k)
        parts += p
        dropped += d
    return parts, dropped


def recognise(
    views: Sequence[View],
    instances_per_view: Sequence[Instances],
    config: RecognitionConfig = RecognitionConfig(),
    workspace: Workspace = Workspace(),
    points: Sequence[np.ndarray] | None = None,
) -> Recognition:
    """Objects and counts per class from every view's instances (``points``: precomputed
    ``camera.view_points`` of each view, if the caller has them anyway)."""
    parts, dropped = lift(views, instances_per_view, config, workspace, points)
    return merge(parts, config, dropped, views)
