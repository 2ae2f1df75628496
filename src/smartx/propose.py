"""One look at a clutter: counts per class, the uncertainty map and the next push.

This is one exploration step without a simulator: the same segmenter, recognition,
uncertainty map, height map, strategy and edge-safety calls ``episode.run_episode``
makes on its first step, so recorded frames of a rendered scene give the counts and the
push that ``explore`` gives at step 0. ``tests/test_frames.py`` holds the two equal
(``.npy`` depth: exactly); a change to the episode's step belongs here too.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from .camera import TopDownGrid, height_map, view_points
from .scene import Observation, Push, Workspace


@dataclass(frozen=True, eq=False)
class Proposal:
    counts: dict[str, int]
    recognition: Any  # recognition.Recognition
    uncertainty: Any  # uncertainty.UncertaintyMap
    decision: Any  # strategies.base.Decision
    grid: TopDownGrid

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
    from .episode import MAX_PUSH_RETRIES, _disc
    from .pushing import edge_safe_push
    from .recognition import RecognitionConfig, recognise
    from .strategies.base import StepContext
    from .uncertainty import UncertaintyConfig, uncertainty_map

    grid = TopDownGrid()
    instances = segmenter.segment(obs)
    points = [view_points(v) for v in obs.views]  # lifted once, shared by both stages (as the episode does)
    recognition = recognise(obs.views, instances, recognition_config or RecognitionConfig(), workspace, points)
    unc = uncertainty_map(obs.views, instances, grid, uncertainty_config or UncertaintyConfig(), points, recognition)
    hmap = height_map(obs.views[:1], grid, points[:1])  # the first (overhead) view's height map, paper eq. 7
    rng = np.random.default_rng(seed)
    blocked = np.zeros(grid.shape, bool)
    edge_map = None  # every view's height map, for the edge check (as the episode)
    decision = None
    for _ in range(MAX_PUSH_RETRIES + 1):
        ctx = StepContext(
            observation=obs,
            instances=tuple(instances),
            recognition=recognition,
            uncertainty=unc,
            height_map=hmap,
            grid=grid,
            workspace=workspace,
            step=len(previous_pushes),
            previous_pushes=tuple(previous_pushes),
            rng=rng,
            blocked=blocked,
        )
        decision = strategy.decide(ctx)
        if decision.push is None:
            break
        if edge_map is None:
            edge_map = height_map(obs.views, grid, points)
        edge = edge_safe_push(decision.push, edge_map, grid, workspace)
        if edge.push is None:  # it would drive objects off the table: mask its start, ask again
            blocked = blocked | _disc(grid, decision.push.start, 0.03)
            continue
        if edge.push is not decision.push:
            decision = replace(decision, push=edge.push, reason=f"{decision.reason}; {edge.reason}")
        break
    else:
        decision = replace(decision, push=None, reason=f"no push the table's edge allows after {MAX_PUSH_RETRIES + 1} tries")
    return Proposal(dict(sorted(recognition.counts.items())), recognition, unc, decision, grid)


def push_dict(push: Push | None) -> dict[str, Any] | None:
    """A push in the table frame (metres, radians from +x towards +y), as JSON."""
    if push is None:
        return None
    return {
        "start": [round(v, 5) for v in push.start],
        "direction": [round(v, 6) for v in push.direction],
        "angle": round(push.angle, 6),
        "distance": round(push.distance, 5),
        "end": [round(v, 5) for v in push.end],
        "height": round(push.height, 5),
    }


def proposal_dict(p: Proposal, segmenter_description: dict, strategy: str) -> dict[str, Any]:
    d = p.decision
    return {
        "counts": p.counts,
        "objects_recognised": int(sum(p.counts.values())),
        "unconfirmed": len(p.recognition.unconfirmed),
        "objects": [{"class": o.class_name, "views": o.views, "agreement": round(o.agreement, 3), "score": round(float(o.score), 3)} for o in p.recognition.objects],
        "max_uncertainty": float(d.peak_uncertainty if d.peak_uncertainty is not None else p.uncertainty.total.max()),
        "max_cell_uncertainty": float(p.uncertainty.total.max()),
        "strategy": strategy,
        "push": push_dict(d.push),
        "reason": d.reason,
        "frame": "table: metres, x and y on the table top (z = 0), origin at the workspace centre",
        "segmenter": segmenter_description,
    }
