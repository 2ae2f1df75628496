"""The object map: an episode's answer kept object by object through the pushes.

Combining looks class by class (``looks.py``'s median) lets the errors of different objects
pile up: one object doubled in the first look, another in the second and a third in the
third make each look's count one too high, and so their median. The map instead links the
recognised objects of consecutive looks into *groups* and takes the median per group:

- objects of consecutive looks that share voxels link (an object no push disturbed is where
  it was); an undisturbed one left without a link (it split, joined a neighbour or changed
  class) takes its best overlap;
- the objects a disturbance touched (cells whose height changed, and the push's swept
  corridor) pair class by class, nearest centres first: which of two pushed bowls is which
  does not change a count. One left over joins its nearest counterpart, so its other looks
  outvote it or confirm it.

A group's count of a class is the lower median over the looks since the group appeared (0
in a look that saw none of it) of its objects' weights (each one's chance of being an
object of its own, 1 by default); the answer sums the groups, rounded. Recognition's
output only: the height maps and the pushes made, never the simulator's truth. On Table I
it does not beat the class median: docs/experiments/2026-12-object-map.md.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import cv2
import numpy as np
from scipy.optimize import linear_sum_assignment

from smartx.perception.recognition.fusion import RecognisedObject
from smartx.perception.recognition.looks import lower_median
from smartx.sim.camera import TopDownGrid
from smartx.sim.scene import Push


@dataclass(frozen=True)
class MapConfig:
    """How looks link (lengths in metres)."""

    changed_height: float = 0.01  # a cell whose height moved by more than this changed
    reach: float = 0.015  # changed cells this close are one disturbance; objects this close to one touch it
    corridor: float = 0.04  # width of the strip the gripper sweeps, counted as changed
    disturbed_share: float = 0.25  # an object with this share of its cells changed was disturbed
    voxel: float = 0.01  # undisturbed objects of consecutive looks are compared on voxels of this size
    overlap: float = 0.5  # ... and link when they share this share of the smaller one's voxels
    weak_overlap: float = 0.2  # an object left without a link takes its best overlap from this share


@dataclass
class _Look:
    classes: list[str]
    footprints: list[np.ndarray]  # each object's voxels as sorted int keys (``ObjectMap._footprint``)
    cells: list[tuple[np.ndarray, np.ndarray]]  # (rows, cols) of each object's points on the top-down grid
    centres: np.ndarray  # (n, 3) each object's mean point
    height_map: np.ndarray
    nodes: list[int] = field(default_factory=list)


class ObjectMap:
    """Looks added one at a time (``add``); ``counts()`` is the answer after the latest."""

    def __init__(self, grid: TopDownGrid | None = None, config: MapConfig = MapConfig()) -> None:
        self.grid = grid or TopDownGrid()
        self.config = config
        self._last: _Look | None = None  # linking reads the previous look only
        self._looks = 0
        self._parent: list[int] = []
        self._node_look: list[int] = []
        self._node_class: list[str] = []
        self._node_weight: list[float] = []
        self.disturbed: list[int] = []  # per look, how many of its objects a push disturbed

    # ---- union-find over the objects of every look --------------------------------------

    def _find(self, x: int) -> int:
        while self._parent[x] != x:
            self._parent[x] = self._parent[self._parent[x]]
            x = self._parent[x]
        return x

    def _join(self, a: int, b: int) -> None:
        ra, rb = self._find(a), self._find(b)
        if ra != rb:
            self._parent[max(ra, rb)] = min(ra, rb)

    # ---- adding a look -------------------------------------------------------------------

    def add(
        self,
        objects: Sequence[RecognisedObject],
        height_map: np.ndarray,
        push: Push | None = None,
        weights: Sequence[float] | np.ndarray | None = None,
    ) -> dict[str, int]:
        """Link a look (its objects, its height map, the push made since the previous look);
        ``weights``: each object's chance of being a distinct object (1: certain)."""
        look = _Look(
            classes=[o.class_name for o in objects],
            footprints=[self._footprint(o.points) for o in objects],
            cells=[self._cells(o.points) for o in objects],
            centres=np.array([o.points.mean(axis=0) for o in objects]).reshape(-1, 3),
            height_map=height_map,
        )
        for c, w in zip(look.classes, weights if weights is not None else [1.0] * len(objects)):
            look.nodes.append(len(self._parent))
            self._parent.append(len(self._parent))
            self._node_look.append(self._looks)
            self._node_class.append(c)
            self._node_weight.append(float(w))
        if self._last is not None:
            self._link(self._last, look, push)
        else:
            self.disturbed.append(0)
        self._last, self._looks = look, self._looks + 1
        return self.counts()

    def _link(self, prev: _Look, look: _Look, push: Push | None) -> None:
        changed, labels = self._disturbances(prev.height_map, look.height_map, push)
        prev_hit = [self._touched(changed, labels, c) for c in prev.cells]
        now_hit = [self._touched(changed, labels, c) for c in look.cells]
        self.disturbed.append(sum(bool(h) for h in now_hit))
        for lab in set().union(*prev_hit, *now_hit):
            self._link_moved(
                prev,
                look,
                [i for i, h in enumerate(prev_hit) if lab in h],
                [j for j, h in enumerate(now_hit) if lab in h],
            )
        # objects sharing voxels link, disturbed or not (a pushed object may stay put and one
        # beside a push come into view); an undisturbed one left without a link (it split,
        # joined a neighbour or changed its class) links to its best overlap
        keep_p = [i for i in range(len(prev.nodes)) if len(prev.footprints[i])]
        keep_n = [j for j in range(len(look.nodes)) if len(look.footprints[j])]
        if not keep_p or not keep_n:
            return
        share = np.zeros((len(keep_p), len(keep_n)))
        for a, i in enumerate(keep_p):
            for b, j in enumerate(keep_n):
                fp, pfp = look.footprints[j], prev.footprints[i]
                share[a, b] = len(np.intersect1d(fp, pfp, assume_unique=True)) / min(len(fp), len(pfp))
        links = share >= self.config.overlap
        for a in np.flatnonzero(~links.any(axis=1)):
            b = int(np.argmax(share[a]))
            links[a, b] = share[a, b] >= self.config.weak_overlap and not prev_hit[keep_p[a]]
        for b in np.flatnonzero(~links.any(axis=0)):
            a = int(np.argmax(share[:, b]))
            links[a, b] = share[a, b] >= self.config.weak_overlap and not now_hit[keep_n[b]]
        for a, b in zip(*np.nonzero(links)):
            self._join(prev.nodes[keep_p[a]], look.nodes[keep_n[b]])

    def _link_moved(self, prev: _Look, look: _Look, before: list[int], after: list[int]) -> None:
        """Link the objects one disturbance touched: class by class, nearest centres paired
        (which of two pushed bowls is which does not change a count); an object left over
        (it appeared, vanished, split or changed class) joins its nearest counterpart, the
        same class first, so its looks outvote it or confirm it."""
        if not before or not after:
            return
        left_p, left_n = set(before), set(after)
        for c in {prev.classes[i] for i in before} & {look.classes[j] for j in after}:
            a = [i for i in before if prev.classes[i] == c]
            b = [j for j in after if look.classes[j] == c]
            d = np.linalg.norm(prev.centres[a][:, None] - look.centres[b][None], axis=2)
            for r, k in zip(*linear_sum_assignment(d)):
                self._join(prev.nodes[a[r]], look.nodes[b[k]])
                left_p.discard(a[r])
                left_n.discard(b[k])
        for j in left_n:
            i = self._nearest(look.classes[j], look.centres[j], prev, before)
            self._join(prev.nodes[i], look.nodes[j])
        for i in left_p:
            j = self._nearest(prev.classes[i], prev.centres[i], look, after)
            self._join(prev.nodes[i], look.nodes[j])

    @staticmethod
    def _nearest(name: str, centre: np.ndarray, other: _Look, among: list[int]) -> int:
        same = [k for k in among if other.classes[k] == name] or among
        return same[int(np.argmin(np.linalg.norm(other.centres[same] - centre, axis=1)))]

    def _disturbances(
        self, before: np.ndarray, after: np.ndarray, push: Push | None
    ) -> tuple[np.ndarray, np.ndarray]:
        """The cells that changed between two height maps (with the push's corridor), and
        their connected regions once grown by ``reach`` (int labels, 0: none)."""
        cfg, res = self.config, self.grid.resolution
        changed = (np.abs(after - before) > cfg.changed_height).astype(np.uint8)
        changed = cv2.morphologyEx(changed, cv2.MORPH_OPEN, np.ones((3, 3), np.uint8))  # speckle
        if push is not None:
            ends = np.array([push.start, push.end], float)
            rows, cols, _ = self.grid.cells(ends)
            width = max(1, round(cfg.corridor / res))
            cv2.line(changed, (int(cols[0]), int(rows[0])), (int(cols[1]), int(rows[1])), 1, width)
        k = 2 * round(cfg.reach / res) + 1
        grown = cv2.dilate(changed, cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (k, k)))
        _, labels = cv2.connectedComponents(grown, connectivity=8)
        return changed.astype(bool), labels

    def _touched(
        self, changed: np.ndarray, labels: np.ndarray, cells: tuple[np.ndarray, np.ndarray]
    ) -> set[int]:
        """The disturbances of an object with at least ``disturbed_share`` of its cells changed."""
        rows, cols = cells
        if not len(rows):
            return set()
        hit = changed[rows, cols]
        if hit.sum() < self.config.disturbed_share * len(rows):
            return set()
        return {int(v) for v in np.unique(labels[rows[hit], cols[hit]])}

    def _cells(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        rows, cols, inside = self.grid.cells(points[:, :2].astype(np.float64))
        return rows[inside], cols[inside]

    def _footprint(self, points: np.ndarray) -> np.ndarray:
        """An object's voxels as sorted int keys: in 3-D, so objects stacked on each other
        (one footprint inside another's from above) stay apart."""
        v = np.floor(points / self.config.voxel).astype(np.int64) + 2**15
        return np.unique((v[:, 0] << 32) | (v[:, 1] << 16) | v[:, 2])

    # ---- the answer ----------------------------------------------------------------------

    def groups(self) -> dict[int, list[int]]:
        """Group root -> its nodes (objects of any look), in order."""
        out: dict[int, list[int]] = {}
        for n in range(len(self._parent)):
            out.setdefault(self._find(n), []).append(n)
        return out

    def counts(self) -> dict[str, int]:
        """Per class, the sum over groups of each group's lower median weight since it appeared, rounded."""
        now = self._looks
        total: dict[str, float] = {}
        for nodes in self.groups().values():
            first = min(self._node_look[n] for n in nodes)
            per: dict[str, list[float]] = {}
            for n in nodes:
                series = per.setdefault(self._node_class[n], [0.0] * (now - first))
                series[self._node_look[n] - first] += self._node_weight[n]
            for c, series in per.items():
                total[c] = total.get(c, 0.0) + lower_median(series)
        rounded = {c: int(np.floor(v + 0.5)) for c, v in sorted(total.items())}
        return {c: k for c, k in rounded.items() if k > 0}
