"""The paper's count metric (section IV-B): per class TP = min(pred, true),
FP = max(pred - true, 0), FN = max(true - pred, 0); P, R and F1 from the totals."""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass


@dataclass(frozen=True)
class CountScore:
    tp: int
    fp: int
    fn: int

    @property
    def precision(self) -> float:
        return self.tp / (self.tp + self.fp) if self.tp + self.fp else 0.0

    @property
    def recall(self) -> float:
        return self.tp / (self.tp + self.fn) if self.tp + self.fn else 0.0

    @property
    def f1(self) -> float:
        p, r = self.precision, self.recall
        return 2 * p * r / (p + r) if p + r else 0.0

    def __add__(self, other: CountScore) -> CountScore:
        return CountScore(self.tp + other.tp, self.fp + other.fp, self.fn + other.fn)


def score_counts(predicted: Mapping[str, int], truth: Mapping[str, int]) -> CountScore:
    tp = fp = fn = 0
    for name in set(predicted) | set(truth):
        p, t = int(predicted.get(name, 0)), int(truth.get(name, 0))
        tp += min(p, t)
        fp += max(p - t, 0)
        fn += max(t - p, 0)
    return CountScore(tp, fp, fn)


def total(scores: Iterable[CountScore]) -> CountScore:
    out = CountScore(0, 0, 0)
    for s in scores:
        out = out + s
    return out
