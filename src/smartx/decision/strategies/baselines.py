"""The paper's comparison strategies: no pushing, random pushes, and SCE + random."""

from __future__ import annotations

import math

import numpy as np

from smartx.decision.config import StrategyConfig
from smartx.decision.strategies.base import Decision, StepContext, budget_stop, cell_push, peak_of


class NoPush:
    """The paper's Baseline: recognise from the first observation, never push."""

    name = "none"
    needs_uncertainty = False

    def __init__(self, config: StrategyConfig = StrategyConfig()) -> None:
        self.config = config

    def decide(self, ctx: StepContext) -> Decision:
        return Decision(None, "baseline: no pushing", peak_uncertainty=peak_of(ctx, self.config))


def _occupied(ctx: StepContext, config: StrategyConfig) -> np.ndarray:
    return (ctx.height_map > config.occupied_height) & ctx.free()


class RandomPush:
    """A random start on the occupied part of the table, a random direction."""

    name = "random"
    needs_uncertainty = False

    def __init__(self, config: StrategyConfig = StrategyConfig()) -> None:
        self.config = config

    def decide(self, ctx: StepContext) -> Decision:
        peak = peak_of(ctx, self.config)
        stop = budget_stop(ctx, self.config, peak)
        if stop is not None:
            return Decision(None, stop, peak_uncertainty=peak)
        cells = np.flatnonzero(_occupied(ctx, self.config))
        if len(cells) == 0:
            return Decision(
                None,
                f"no free cell higher than {self.config.occupied_height} m to push",
                peak_uncertainty=peak,
            )
        start = np.unravel_index(int(cells[ctx.rng.integers(len(cells))]), ctx.grid.shape)
        start = (int(start[0]), int(start[1]))
        angle = float(ctx.rng.uniform(0.0, 2.0 * math.pi))
        push = cell_push(ctx, start, angle, self.config.push_distance)
        return Decision(
            push,
            "random start on an occupied cell, random direction",
            start_cell=start,
            peak_uncertainty=peak,
        )


class SceRandomPush:
    """Start where the validity score (eq. 7) is best among occupied cells, random direction."""

    name = "sce-random"
    needs_uncertainty = False

    def __init__(self, config: StrategyConfig = StrategyConfig()) -> None:
        self.config = config

    def decide(self, ctx: StepContext) -> Decision:
        from smartx.decision.strategies.smart import validity  # scipy.ndimage only when used

        cfg = self.config
        peak = peak_of(ctx, cfg)
        stop = budget_stop(ctx, cfg, peak)
        if stop is not None:
            return Decision(None, stop, peak_uncertainty=peak)
        occupied = _occupied(ctx, cfg)
        if not occupied.any():
            return Decision(
                None, f"no free cell higher than {cfg.occupied_height} m to push", peak_uncertainty=peak
            )
        v = validity(ctx.height_map, cfg.gripper_px)
        best = float(v[occupied].max())
        # Many cells tie on a flat object: pick among them so the pushes are not all one corner.
        ties = np.flatnonzero(occupied & (v >= best - cfg.tie_tolerance))
        start = np.unravel_index(int(ties[ctx.rng.integers(len(ties))]), ctx.grid.shape)
        start = (int(start[0]), int(start[1]))
        angle = float(ctx.rng.uniform(0.0, 2.0 * math.pi))
        push = cell_push(ctx, start, angle, cfg.push_distance)
        return Decision(
            push,
            f"lowest-reach occupied cell (V={float(v[start]):.3f} m, {len(ties)} ties), random direction",
            start_cell=start,
            peak_uncertainty=peak,
            scores={"validity": float(v[start])},
        )
