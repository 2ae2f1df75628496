"""Seconds per stage of a step, one timer for every stage (records keep them rounded)."""

from __future__ import annotations

import time
from collections.abc import Iterator
from contextlib import contextmanager


class Timer:
    """``with timer("segment"): ...`` adds the block's wall time to that stage; a stage timed
    twice in one step (a decision retried after a failed push) sums. ``stages`` start at 0 so
    a record names them even when they did not run (no push: ``push_settle`` 0)."""

    def __init__(self, *stages: str) -> None:
        self.seconds: dict[str, float] = dict.fromkeys(stages, 0.0)

    @contextmanager
    def __call__(self, stage: str) -> Iterator[None]:
        t = time.perf_counter()
        try:
            yield
        finally:
            self.seconds[stage] = self.seconds.get(stage, 0.0) + time.perf_counter() - t

    def rounded(self, digits: int = 4) -> dict[str, float]:
        return {k: round(v, digits) for k, v in self.seconds.items()}
