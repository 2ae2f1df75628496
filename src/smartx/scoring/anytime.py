"""Anytime scores: what an episode would have scored had it been cut after k pushes.

Evaluation records carry every step's counts and that step's ground truth
(``step_counts``, ``step_truth``), so one episode run with a budget of N pushes also
scores budgets 0..N. An episode that stopped before k pushes keeps its last counts: cut
at k, it would have stopped there too. Pairing two strategies' prefixes scene by scene
compares them at exactly equal effort, for every k, from one sweep.
"""

from __future__ import annotations

from collections import defaultdict
from dataclasses import dataclass

from smartx.perception.recognition.looks import count_changes
from smartx.scoring.metrics import CountScore, score_counts, total
from smartx.sim.generate import RANDOM_LEVELS


def has_steps(record: dict) -> bool:
    return (
        record.get("status") == "ok"
        and bool(record.get("step_counts"))
        and len(record["step_counts"]) == len(record.get("step_truth", ()))
    )


def look_counts(record: dict) -> list[dict[str, int]]:
    """Each look's own counts (``step_look_counts``); records made before looks were
    combined have only ``step_counts``, which were those."""
    return record.get("step_look_counts") or record["step_counts"]


def prefix_score(record: dict, pushes: int) -> CountScore:
    """The record's score after at most ``pushes`` pushes (step ``pushes``, or its last)."""
    i = min(pushes, len(record["step_counts"]) - 1)
    return score_counts(record["step_counts"][i], record["step_truth"][i])


def in_level(record: dict, level: str | None) -> bool:
    """``level`` None or "all": every record; "random clutters": easy, normal and hard."""
    if level in (None, "all"):
        return True
    if level == "random clutters":
        return record["level"] in RANDOM_LEVELS
    return record["level"] == level


@dataclass(frozen=True)
class AnytimePoint:
    level: str
    strategy: str
    setting: str
    budget: int  # the cut: at most this many pushes
    score: CountScore  # summed over the episodes
    pushes: float  # mean pushes actually made by the cut
    episodes: int


def anytime_curves(
    records: list[dict], levels: tuple[str, ...] = ("random clutters", "challenging", "all")
) -> list[AnytimePoint]:
    """F1 after 0..N pushes for every (level, strategy, setting) whose records carry steps;
    N is the most pushes any of its episodes made."""
    groups: dict[tuple[str, str], list[dict]] = defaultdict(list)
    for r in records:
        if has_steps(r):
            groups[(r["strategy"], r["setting"])].append(r)
    points = []
    for (strategy, setting), recs in sorted(groups.items()):
        longest = max(len(r["step_counts"]) for r in recs) - 1
        for level in levels:
            sel = [r for r in recs if in_level(r, level)]
            if not sel:
                continue
            for k in range(longest + 1):
                score = total(prefix_score(r, k) for r in sel)
                pushes = sum(min(k, len(r["step_counts"]) - 1) for r in sel) / len(sel)
                points.append(AnytimePoint(level, strategy, setting, k, score, pushes, len(sel)))
    return points


# ---- stop rules replayed on recorded episodes ------------------------------------------

# statistic name -> how to read its per-step values from a record
STOP_STATISTICS = {
    "peak": lambda r: r.get("max_uncertainty"),  # the stop rule smart uses: highest gripper-window mean
    "total": lambda r: r.get("step_uncertainty", {}).get("uncertainty_total"),
    "mean-occupied": lambda r: r.get("step_uncertainty", {}).get("uncertainty_mean_occupied"),
    # the counts settled: fewer than t objects changed over the last k pushes
    # (on each look's own counts, as the live rule)
    **{f"count-change-{k}": (lambda r, k=k: count_changes(look_counts(r), k)) for k in (1, 2, 3)},
}


def stop_step(values: list[float], threshold: float) -> int:
    """The first step whose statistic is under ``threshold``, or the last step: where an
    episode with that stop rule would have ended (its earlier steps are the same)."""
    for i, v in enumerate(values):
        if v < threshold:
            return i
    return len(values) - 1


@dataclass(frozen=True)
class ReplayPoint:
    level: str
    statistic: str
    threshold: float
    score: CountScore
    pushes: float  # mean pushes made before the rule stopped
    episodes: int


def replay_stop_rules(
    records: list[dict],
    strategy: str = "smart",
    levels: tuple[str, ...] = ("random clutters", "challenging", "all"),
    quantiles: int = 12,
) -> list[ReplayPoint]:
    """F1 and mean pushes of ``strategy``'s recorded episodes had they stopped by each
    statistic at each threshold (thresholds: quantiles of the statistic's recorded values).

    Only episodes whose own stop rules never fired are replayed (their threshold under
    every step's peak, ``stop_changes`` 0: they ended at the push cap, a spent budget or
    an unreachable push, which a replayed rule meets as well), so every rule sees whole
    trajectories. The thresholds come from the values themselves:
    the rules are scored across their range, not tuned to these scenes."""
    recs = [
        r
        for r in records
        if r["strategy"] == strategy
        and has_steps(r)
        and r.get("max_uncertainty")
        and r.get("config", {}).get("threshold", 0.0) < min(r["max_uncertainty"])
        and not r.get("config", {}).get("stop_changes", 0)  # the counts rule off: it did not cut the episode
    ]
    points = []
    for name, read in STOP_STATISTICS.items():
        usable = [r for r in recs if read(r) is not None and len(read(r)) == len(r["step_counts"])]
        if not usable:
            continue
        pooled = sorted(v for r in usable for v in read(r))
        cuts = sorted(
            {
                pooled[min(len(pooled) - 1, int(q * len(pooled) / (quantiles + 1)))]
                for q in range(1, quantiles + 1)
            }
        )
        for level in levels:
            sel = [r for r in usable if in_level(r, level)]
            if not sel:
                continue
            for t in cuts:
                stops = [stop_step(read(r), t) for r in sel]
                score = total(
                    score_counts(r["step_counts"][k], r["step_truth"][k]) for r, k in zip(sel, stops)
                )
                points.append(ReplayPoint(level, name, float(t), score, sum(stops) / len(stops), len(sel)))
    return points
