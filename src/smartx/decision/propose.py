"""One look at a clutter: counts per class, the uncertainty map and the next push.

The single implementation of an exploration step's perception and decision halves:
``perceive`` (segment -> lift points -> recognise -> uncertainty map -> height map) and
``choose_push`` (the strategy's decision, made edge-safe, retried where a push is refused).
``explorer.Explorer`` calls both on every step, with the simulator executing the push;
``propose`` calls them on recorded frames (``smartx recognise``), where nothing executes.
So recorded frames of a rendered scene give the counts and the push of ``explore``'s step 0
(``tests/sim/test_frames.py``).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from smartx.core.timer import Timer
from smartx.sim.camera import TopDownGrid, height_and_coverage, height_map, view_points
from smartx.sim.pushing import EdgeRule, turned_edge_safe_push
from smartx.sim.scene import Observation, Push, Workspace

MAX_PUSH_RETRIES = (
    3  # a push the robot cannot execute or the edge refuses: mask its start region and ask again
)


@dataclass(frozen=True, eq=False)
class Perception:
    """What the views say about the clutter (no ground truth): the strategies' input."""

    observation: Observation
    instances: tuple  # per view, segmentation.base.Instances
    points: tuple  # per view, the pixels lifted to world points (shared by every stage)
    recognition: Any  # recognition.Recognition
    uncertainty: Any  # uncertainty.UncertaintyMap
    height_map: np.ndarray  # the first (overhead) view's, paper eq. 7
    grid: TopDownGrid
    workspace: Workspace

    @property
    def counts(self) -> dict[str, int]:
        return dict(sorted(self.recognition.counts.items()))

    def __eq__(self, other: object) -> bool:
        """The same counts and maps (gymnasium's checker compares two runs' infos)."""
        if not isinstance(other, Perception):
            return NotImplemented
        return (
            self.counts == other.counts
            and np.array_equal(self.uncertainty.total, other.uncertainty.total)
            and np.array_equal(self.height_map, other.height_map)
        )

    __hash__ = None  # type: ignore[assignment]


@dataclass(frozen=True, eq=False)
class Choice:
    """The decision after edge safety and retries; ``decision.push`` is the push made (or to
    make, without a simulator), None to stop. ``failures``: (push, reason) refused on the way."""

    decision: Any  # strategies.base.Decision
    failures: tuple[tuple[Push, str], ...] = ()


def perceive(
    obs: Observation,
    workspace: Workspace,
    segmenter,
    recognition_config=None,
    uncertainty_config=None,
    grid: TopDownGrid | None = None,
    timer: Timer | None = None,
    segmented: tuple[tuple, tuple[np.ndarray, ...]] | None = None,
) -> Perception:
    """``segmented``: each view's instances and points made already (``episode/overlap.py``
    makes them while the views render); ``segmenter`` is then not called."""
    from smartx.perception.recognition.fusion import RecognitionConfig, recognise
    from smartx.perception.recognition.uncertainty import UncertaintyConfig, uncertainty_map

    timer = timer or Timer()
    grid = grid or TopDownGrid()
    if segmented is None:
        with timer("segment"):
            instances = tuple(segmenter.segment(obs))
        with timer("lift_merge"):
            points = tuple(view_points(v) for v in obs.views)  # lifted once, shared by both stages
    else:
        instances, points = segmented
    with timer("lift_merge"):
        recognition = recognise(
            obs.views, list(instances), recognition_config or RecognitionConfig(), workspace, list(points)
        )
    with timer("uncertainty"):
        unc = uncertainty_map(
            obs.views,
            list(instances),
            grid,
            uncertainty_config or UncertaintyConfig(),
            list(points),
            recognition,
        )
        hmap = height_map(obs.views[:1], grid, list(points[:1]))
    return Perception(obs, instances, points, recognition, unc, hmap, grid, workspace)


def choose_push(
    p: Perception,
    strategy,
    rng: np.random.Generator,
    previous_pushes: tuple[Push, ...] = (),
    execute: Callable[[Push], str | None] | None = None,
    timer: Timer | None = None,
    tries: int = MAX_PUSH_RETRIES + 1,
    previous_counts: tuple[dict[str, int], ...] = (),
    edge_rule: EdgeRule = EdgeRule(),
) -> Choice:
    """Ask ``strategy`` for a push, shortened, turned about its start or refused where it
    would drive what the views show ahead of it over the table's edge (every strategy's
    push alike; never the ground truth). ``execute`` makes the push and returns None, or
    why it could not; a refused push masks its start region and the strategy is asked
    again, at most ``tries`` times.
    ``previous_counts``: the recognised counts before each previous push (the stop rule's);
    ``edge_rule``: a push someone gave (the env's action) is not turned (``turn_step`` 0)."""
    from smartx.decision.strategies.base import StepContext

    timer = timer or Timer()
    blocked = np.zeros(p.grid.shape, bool)
    edge_map = seen = None  # every view's height map: the overhead alone misses the table's edges
    failures: list[tuple[Push, str]] = []
    decision = None
    for _ in range(tries):
        ctx = StepContext(
            observation=p.observation,
            instances=p.instances,
            recognition=p.recognition,
            uncertainty=p.uncertainty,
            height_map=p.height_map,
            grid=p.grid,
            workspace=p.workspace,
            step=len(previous_pushes),
            previous_pushes=tuple(previous_pushes),
            rng=rng,
            blocked=blocked,
            previous_counts=tuple(previous_counts),
        )
        with timer("decide"):
            decision = strategy.decide(ctx)
        if decision.push is None:
            break
        if edge_map is None:
            edge_map, seen = height_and_coverage(p.observation.views, p.grid, list(p.points))
        edge = turned_edge_safe_push(decision.push, edge_map, p.grid, p.workspace, edge_rule, seen)
        if edge.push is not None and edge.push is not decision.push:
            decision = replace(decision, push=edge.push, reason=f"{decision.reason}; {edge.reason}")
        failure = edge.reason if edge.push is None else None
        if failure is None and execute is not None:
            failure = execute(decision.push)
        if failure is None:
            break
        failures.append((decision.push, failure))
        blocked = blocked | disc(p.grid, decision.push.start, 0.03)
    else:
        assert decision is not None, "tries must be at least 1"
        what = "no executable push" if execute is not None else "no push the table's edge allows"
        decision = replace(decision, push=None, reason=f"{what} after {tries} tries")
    return Choice(decision, tuple(failures))


@dataclass(frozen=True, eq=False)
class Proposal:
    counts: dict[str, int]
    recognition: Any  # recognition.Recognition
    uncertainty: Any  # uncertainty.UncertaintyMap
    decision: Any  # strategies.base.Decision
    grid: TopDownGrid
    instances: tuple = ()  # per view, segmentation.base.Instances (the picture outlines them)
    height_map: Any = None  # the overhead view's (the error evidence reads it)

    @property
    def push(self) -> Push | None:
        return self.decision.push


def propose(
    obs: Observation,
    workspace: Workspace,
    segmenter,
    strategy,
    recognition_config=None,
    uncertainty_config=None,
    seed: int = 0,
    previous_pushes: tuple[Push, ...] = (),
) -> Proposal:
    """Segment ``obs``, recognise, map uncertainty and ask ``strategy`` for a push that
    the table's edge allows; the generator is seeded as an episode seeds it, so the
    decision is the episode's first."""
    p = perceive(obs, workspace, segmenter, recognition_config, uncertainty_config)
    choice = choose_push(p, strategy, np.random.default_rng(seed), tuple(previous_pushes))
    return Proposal(
        p.counts, p.recognition, p.uncertainty, choice.decision, p.grid, p.instances, p.height_map
    )


def disc(grid: TopDownGrid, xy: tuple[float, float], radius: float) -> np.ndarray:
    rows, cols = grid.shape
    r, c, _ = grid.cells(np.array([xy]))
    rr, cc = np.ogrid[:rows, :cols]
    return (rr - r[0]) ** 2 + (cc - c[0]) ** 2 <= (radius / grid.resolution) ** 2


def proposal_dict(p: Proposal, segmenter_description: dict, strategy: str) -> dict[str, Any]:
    d = p.decision
    return {
        "counts": p.counts,
        "objects_recognised": int(sum(p.counts.values())),
        "unconfirmed": len(p.recognition.unconfirmed),
        "unknown": len(p.recognition.unknown),  # beside the counts: objects no catalogue class explains
        "objects": [
            {
                "class": "unknown" if unknown else o.class_name,
                **({"nearest_class": o.nearest_class} if unknown else {}),
                "views": o.views,
                "agreement": round(o.agreement, 3),
                "score": round(float(o.score), 3),
            }
            for unknown, objects in ((False, p.recognition.objects), (True, p.recognition.unknown))
            for o in objects
        ],
        "max_uncertainty": float(
            d.peak_uncertainty if d.peak_uncertainty is not None else p.uncertainty.total.max()
        ),
        "max_cell_uncertainty": float(p.uncertainty.total.max()),
        "strategy": strategy,
        "push": d.push.to_dict(rounded=True) if d.push is not None else None,
        "reason": d.reason,
        "frame": "table: metres, x and y on the table top (z = 0), origin at the workspace centre",
        "segmenter": segmenter_description,
    }
