"""Error breakdown: which kind of mistake each wrong count is (SCORING ONLY).

The count metric says how many objects of a class were too many or too few; this module
says why. It reads the simulator's instance ids (``View.seg``) under each recognised
object's member masks, so it must never be called on the recognition path: it runs after
recognition, beside the ground-truth counts.

Each recognised object gets the true object holding most of its member pixels (its
*owner*) and that owner's share of them. Then:

- *phantom*: no true object holds ``PHANTOM_SHARE`` of its pixels (table, a mush of
  several objects, a hallucination);
- for each true object, of the recognised objects it owns one is its *match* (one of
  the right class if any, else the one holding most of its pixels): *correct* when the
  classes agree, *confusion* when not; every other one is a *duplicate* (the true
  object counted again: a second view that did not join, or a split mask);
- a true object that owns nothing is a *fragment merge* when it went into a non-phantom
  recognised object owned by another (one of that object's member masks is mostly it,
  or it holds ``MERGED_SHARE`` of the object's pixels): two true objects counted as
  one; else *missed* when some view shows at least ``HIDDEN_PIXELS`` of it, else *hidden*:
  no view saw enough of it to find, so only a push that uncovers it can help (a missed
  object was in sight and recognition lost it).

The kinds are per object, the count metric per class, so they do not add up to FP and
FN exactly (a duplicate sugar box offsets a missed one in the counts): roughly,
FP = duplicate + phantom + confusion and FN = missed + hidden + fragment merge + confusion.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from smartx.perception.segmentation.base import Instances
from smartx.sim.scene import View

HIDDEN_PIXELS = 150  # eval-seg's min_area: with fewer pixels in every view an object is not there to find
PHANTOM_SHARE = 0.3  # the owner's share of the pixels under which an object is nobody's
MERGED_SHARE = 0.2  # share of an object's pixels that a second true object needs to count as merged into it
KINDS = ("correct", "duplicate", "confusion", "fragment_merge", "phantom", "missed", "hidden")
ERROR_KINDS = KINDS[1:]


@dataclass(frozen=True)
class ObjectVerdict:
    """One recognised object's kind: ``owner`` is a true object id (-1: none)."""

    kind: str  # correct | duplicate | confusion | phantom
    class_name: str
    owner: int
    owner_class: str | None
    share: float  # the owner's share of the object's member pixels
    members: tuple[tuple[int, int], ...]


@dataclass(frozen=True)
class Breakdown:
    counts: dict[str, int]  # every kind of KINDS -> number (objects or true objects)
    objects: tuple[ObjectVerdict, ...]  # per recognised object, in the recognition's order
    merged: tuple[int, ...]  # true object ids counted inside another's object
    missed: tuple[int, ...]  # true object ids nothing was recognised on, in sight of some view
    hidden: tuple[
        int, ...
    ] = ()  # true object ids nothing was recognised on, under HIDDEN_PIXELS in every view

    def to_dict(self) -> dict[str, int]:
        return dict(self.counts)


def member_pixels(
    views: Sequence[View], instances_per_view: Sequence[Instances]
) -> dict[tuple[int, int], dict[int, int]]:
    """(view, instance) -> {true object id (-1: background): pixels under its mask}."""
    out: dict[tuple[int, int], dict[int, int]] = {}
    for v, (view, inst) in enumerate(zip(views, instances_per_view)):
        h, w = view.seg.shape
        for i in range(len(inst)):
            x0, y0, x1, y1 = (int(c) for c in inst.boxes[i])
            x0, y0, x1, y1 = max(0, x0), max(0, y0), min(w, x1), min(h, y1)
            ids = view.seg[y0:y1, x0:x1][inst.masks[i, y0:y1, x0:x1]]
            keys, counts = np.unique(ids, return_counts=True)
            out[(v, i)] = dict(zip(keys.tolist(), counts.tolist()))
    return out


def visible_pixels(views: Sequence[View]) -> dict[int, float]:
    """True object id -> its pixels in the view that shows most of it, as a 640x480 view's
    (a smaller rig's views count in proportion)."""
    out: dict[int, float] = {}
    for view in views:
        counts = np.bincount(view.seg[view.seg >= 0].ravel())  # ids are small: a pass, not a sort
        scale = 640 * 480 / view.seg.size
        for k in np.flatnonzero(counts).tolist():
            out[k] = max(out.get(k, 0.0), float(counts[k]) * scale)
    return out


def _pair(m: Sequence[int]) -> tuple[int, int]:
    """A (view, instance) member as the tuple ``member_pixels`` keys by (it may come as a list)."""
    return (m[0], m[1])


def breakdown(
    objects: Sequence[tuple[str, Sequence[tuple[int, int]]]],
    pixels: Mapping[tuple[int, int], Mapping[int, int]],
    truth: Mapping[int, str],
    visible: Mapping[int, float] | None = None,
) -> Breakdown:
    """The kinds of ``objects`` ((class name, members) per recognised object) against
    ``truth`` (true object id -> class name: the objects on the table now); ``visible``
    (``visible_pixels``) tells hidden objects from missed ones (None: every one missed)."""
    per_obj: list[dict[int, int]] = []
    for _, members in objects:
        acc: dict[int, int] = {}
        for m in members:
            for k, n in pixels.get(_pair(m), {}).items():
                acc[k] = acc.get(k, 0) + n
        per_obj.append(acc)
    owners, shares = [], []
    for acc in per_obj:
        total = sum(acc.values())
        cand = [(n, k) for k, n in acc.items() if k in truth]
        n, k = max(cand) if cand else (0, -1)
        share = n / total if total else 0.0
        owners.append(k if share >= PHANTOM_SHARE else -1)
        shares.append(share)
    kinds = ["phantom"] * len(objects)
    owned: dict[int, list[int]] = {}
    for j, k in enumerate(owners):
        if k >= 0:
            owned.setdefault(k, []).append(j)
    for k, js in owned.items():
        right = [j for j in js if objects[j][0] == truth[k]]
        pool = right or js
        match = max(pool, key=lambda j: (per_obj[j].get(k, 0), -j))
        for j in js:
            kinds[j] = ("correct" if right else "confusion") if j == match else "duplicate"
    merged, missed, hidden = [], [], []
    absorbed = set()  # true objects that are the majority of some member mask of a counted object
    for j, (_, members) in enumerate(objects):
        if owners[j] < 0:
            continue
        for m in members:
            under = pixels.get(_pair(m), {})
            total = sum(under.values())
            top = max(((n, k) for k, n in under.items() if k in truth), default=(0, -1))
            if total and top[0] / total >= 0.5:
                absorbed.add(top[1])
    for k in sorted(truth):
        if k in owned:
            continue
        held = [
            per_obj[j].get(k, 0) / max(1, sum(per_obj[j].values()))
            for j in range(len(objects))
            if owners[j] >= 0
        ]
        if k in absorbed or (held and max(held) >= MERGED_SHARE):
            merged.append(k)
        else:
            (hidden if visible is not None and visible.get(k, 0) < HIDDEN_PIXELS else missed).append(k)
    counts = {kind: 0 for kind in KINDS}
    for kind in kinds:
        counts[kind] += 1
    counts["fragment_merge"] = len(merged)
    counts["missed"] = len(missed)
    counts["hidden"] = len(hidden)
    verdicts = tuple(
        ObjectVerdict(
            kinds[j],
            objects[j][0],
            owners[j],
            truth.get(owners[j]),
            round(shares[j], 3),
            tuple(_pair(m) for m in objects[j][1]),
        )
        for j in range(len(objects))
    )
    return Breakdown(counts, verdicts, tuple(merged), tuple(missed), tuple(hidden))


def recognition_breakdown(
    recognition, views: Sequence[View], instances_per_view: Sequence[Instances], truth: Mapping[int, str]
) -> Breakdown:
    """``breakdown`` of a ``recognition.Recognition`` on the views it came from."""
    objs = [(o.class_name, o.members) for o in recognition.objects]
    return breakdown(objs, member_pixels(views, instances_per_view), truth, visible_pixels(views))


def truth_objects(scene, workspace=None) -> dict[int, str]:
    """True object id -> class name of the objects on the table now (GROUND TRUTH)."""
    return {
        s.id: s.class_name
        for s in scene.object_states()
        if workspace is None or workspace.contains(*s.position)
    }


def add_counts(a: Mapping[str, int] | None, b: Mapping[str, int] | None) -> dict[str, int]:
    """Kind-wise sum of two breakdown count dicts (None: nothing)."""
    out = {kind: 0 for kind in KINDS}
    for d in (a or {}, b or {}):
        for k, n in d.items():
            out[k] = out.get(k, 0) + int(n)
    return out
