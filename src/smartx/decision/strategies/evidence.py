"""Smart aimed at likely errors: push through the recognised object
most likely wrong, by the error evidence of the look, instead of where the uncertainty
map peaks; smart's rule when no object is suspect enough.

An object's suspicion is the chance that it is a duplicate, a fragment merge or a
confusion (the noisy-or of the three logistic models that ``research/error_evidence.py``
fitted on the calibration scenes: ``perception/recognition/suspicion.py``). Why these
models and the cut: docs/experiments/aimed-pushes.md.
"""

from __future__ import annotations

import math

import numpy as np

from smartx.core.errors import SmartxError
from smartx.decision.config import StrategyConfig
from smartx.decision.strategies.base import Decision, StepContext, angle_between, budget_stop, cell_push
from smartx.decision.strategies.smart import SmartExplorer
from smartx.perception.recognition.suspicion import error_chance
from smartx.perception.recognition.uncertainty import box_mean

KINDS = ("duplicate", "merge", "confusion")  # the suspicion: any of these (noisy-or)


def suspicion(evidence) -> np.ndarray:
    """Each object's P(duplicate, fragment merge or confusion) from a ``LookEvidence``."""
    return error_chance(evidence, KINDS)


class SmartEvidence(SmartExplorer):
    """Push through the most suspect recognised object: the start where the gripper
    reaches low (smart's I + eta V, among the free cells from which the push crosses the
    object's centre), the direction through that centre, on ``OVERSHOOT`` past it.
    Objects an earlier aimed push of the episode went through (within ``TRIED`` of its
    target) are not aimed at again. Smart's rule when none is at least ``MIN_SUSPICION``
    or no start reaches the object. A candidate rule, not the default."""

    name = "smart-evidence"
    needs_uncertainty = True
    MIN_SUSPICION = 0.6  # set on the calibration scenes (docs/experiments/aimed-pushes.md)
    OVERSHOOT = 0.05  # metres the gripper goes past the object's centre
    TRIED = 0.04  # metres: an object this close to an earlier aimed target counts as tried

    def __init__(self, config: StrategyConfig = StrategyConfig()) -> None:
        super().__init__(config)
        self.aimed: list[tuple[float, float]] = []  # world xy of this episode's aimed targets

    def decide(self, ctx: StepContext) -> Decision:
        if ctx.step == 0 and not ctx.previous_pushes:  # a new episode
            self.aimed = []
        if ctx.uncertainty is None:
            raise SmartxError("the smart-evidence strategy needs the uncertainty map")
        cfg = self.config
        g = cfg.gripper_px
        informativeness = box_mean(ctx.uncertainty.total, g)
        peak = float(informativeness.max()) if informativeness.size else 0.0
        stop = budget_stop(ctx, cfg, peak)
        if stop is not None:
            return Decision(None, stop, peak_uncertainty=peak)
        aimed = self._aim(ctx, informativeness, peak)
        if aimed is not None:
            return aimed
        d = super().decide(ctx)
        return Decision(
            d.push,
            f"smart's rule (no object suspect enough): {d.reason}",
            window=d.window,
            start_cell=d.start_cell,
            target_cell=d.target_cell,
            peak_uncertainty=d.peak_uncertainty,
            scores=d.scores,
            avoided=d.avoided,
        )

    def _aim(self, ctx: StepContext, informativeness: np.ndarray, peak: float) -> Decision | None:
        """The push through the most suspect untried object, or None."""
        rec = ctx.recognition
        if rec is None or not rec.objects:
            return None
        from smartx.perception.recognition.evidence import look_evidence

        ev = look_evidence(rec, instances=ctx.instances or None, height_map=ctx.height_map, grid=ctx.grid)
        p = suspicion(ev)
        centres = [o.points[:, :2].mean(axis=0) for o in rec.objects]
        g = self.config.gripper_px
        for i in np.argsort(-p, kind="stable"):
            if p[i] < self.MIN_SUSPICION:
                return None
            x, y = (float(v) for v in centres[i])
            if any(math.hypot(x - ax, y - ay) < self.TRIED for ax, ay in self.aimed):
                continue
            rows, cols, inside = ctx.grid.cells(np.array([[x, y]]))
            if not inside[0]:
                continue
            target = (int(rows[0]), int(cols[0]))
            reach, box = self._reach(ctx, target, g)
            found = self._best_start(informativeness, ctx.height_map, ctx.free() & reach, box, g)
            if found is None:
                continue
            start, v = found
            gap = math.hypot(start[0] - target[0], start[1] - target[1]) * ctx.grid.resolution
            distance = gap + self.OVERSHOOT
            push = cell_push(ctx, start, angle_between(ctx, start, target), distance)
            self.aimed.append((x, y))
            obj = rec.objects[i]
            return Decision(
                push,
                f"through {obj.class_name} (suspicion {p[i]:.2f}, {obj.views} views, score {obj.score:.2f}) "
                f"{gap:.3f} m away, V={v * self.config.height_unit:.3f} m, distance {distance:.2f} m",
                window=box,
                start_cell=start,
                target_cell=target,
                peak_uncertainty=peak,
                scores={
                    "suspicion": float(p[i]),
                    "informativeness": float(informativeness[start]),
                    "validity": v,
                    "max_height_m": -v * self.config.height_unit,
                },
            )
        return None
