"""An episode's answer from all its looks, not only the last.

Pushing changes how the clutter lies, not what it holds (the edge rule keeps every object
on the table), so every look is a fresh, noisy count of the same objects: a duplicate or
a miss in one look is often gone in the next and back in another. Each class's count over
the looks so far, reduced by its lower median, keeps what most looks agree on (measured
against the last look alone: docs/experiments/combining-looks.md).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence

COMBINES = (
    "median",
    "last",
    "evidence",
    "map",
)  # median: the lower median of each class's counts over the looks; last: the last look's;
# evidence: the mean of counts in which each object counts by its chance of not being a
# duplicate (suspicion.distinct_chance); map: object by object (object_map.py, with those chances)
BY_CHANCE = ("evidence", "map")  # the rules that read each object's distinct chance
# Chance counts run low (a right object keeps only its chance of not being a duplicate), so the
# evidence answer rounds up from .35: the middle of the flat best range (.1-.2 added) on the
# calibration episodes, cross-validated (docs/experiments/2026-12-object-map.md).
EVIDENCE_ROUND_UP_FROM = 0.35


def combine_counts(looks: Sequence[Mapping[str, float]], rule: str = "median") -> dict[str, int]:
    """The counts ``rule`` makes of ``looks`` (oldest first; for ``evidence``, the looks'
    counts with each object counted by its chance of not being a duplicate): recognition's
    output only."""
    if rule not in COMBINES or rule == "map":
        raise ValueError(f"unknown combine rule {rule!r} for counts; use {', '.join(COMBINES[:3])}")
    if not looks:
        return {}
    if rule == "last":
        return {c: int(n) for c, n in looks[-1].items()}
    if rule == "evidence":
        return per_class(looks, lambda v: math.floor(sum(v) / len(v) + 1.0 - EVIDENCE_ROUND_UP_FROM))
    return per_class(looks, lower_median)


def chance_counts(classes: Sequence[str], chances: Sequence[float]) -> dict[str, float]:
    """A look's counts with each object counted by its chance of being an object of its own."""
    out: dict[str, float] = {}
    for c, p in zip(classes, chances):
        out[c] = out.get(c, 0.0) + float(p)
    return out


def lower_median(values: Sequence[float]) -> float:
    """Of two looks, the smaller count."""
    return sorted(values)[(len(values) - 1) // 2]


def per_class(looks: Sequence[Mapping[str, float]], reduce: Callable[[list[float]], float]) -> dict[str, int]:
    """Each class's counts over ``looks`` (0 where a look has none) reduced to one; classes
    that reduce to 0 are left out, as recognition leaves them out of a look's counts."""
    combined = {}
    for name in sorted(set().union(*looks)):
        n = int(reduce([look.get(name, 0) for look in looks]))
        if n > 0:
            combined[name] = n
    return combined


def count_changes(step_counts: list[dict[str, int]], window: int) -> list[float]:
    """Per step, how many objects the recognised counts gained or lost, class by class,
    over the last ``window`` pushes (the sum of the step-to-step changes); inf before
    ``window`` pushes were made. Recognition's own output: no ground truth."""
    diffs = [0.0]
    for a, b in zip(step_counts, step_counts[1:]):
        diffs.append(float(sum(abs(a.get(c, 0) - b.get(c, 0)) for c in set(a) | set(b))))
    return [
        float("inf") if i < window else sum(diffs[i - window + 1 : i + 1]) for i in range(len(step_counts))
    ]
