"""Smart Explorer (paper eqs. 6-8): push where recognition is least certain and the
gripper can reach low, towards the most uncertain spot."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
from scipy.ndimage import maximum_filter

from smartx.core.errors import SmartxError
from smartx.decision.config import StrategyConfig
from smartx.decision.strategies.base import Decision, StepContext, angle_between, budget_stop, cell_push
from smartx.perception.recognition.uncertainty import best_square, box_mean
from smartx.sim.scene import Push


def validity(height_map: np.ndarray, size: int, unit: float = 1.0) -> np.ndarray:
    """Eq. 7: minus the highest surface under the size x size window at each cell, in
    units of ``unit`` metres. Same window alignment as ``uncertainty.box_mean``; outside
    the grid counts as table."""
    return -maximum_filter(height_map.astype(np.float32), size=size, mode="constant", cval=0.0) / np.float32(
        unit
    )


def push_distance(ctx: StepContext, config: StrategyConfig, start: tuple[float, float]) -> float:
    """The constant distance, doubled when this start is close to the previous one:
    pushing the same spot again needs to move it further to change anything."""
    if ctx.previous_pushes:
        px, py = ctx.previous_pushes[-1].start
        if math.hypot(start[0] - px, start[1] - py) < config.double_within:
            return 2.0 * config.push_distance
    return config.push_distance


class PushMemory:
    """Where pushing did not help, in one episode (``StrategyConfig.futile_*``): the
    target of each push smart made, judged at the next look. A region whose uncertainty
    stays after a push is mostly an object the segmenter cannot name however it lies;
    pushing it again changes nothing while stacks elsewhere stay unopened."""

    def __init__(self, config: StrategyConfig) -> None:
        self.config = config
        self.asked: tuple[int, Push, tuple[int, int], float] | None = (
            None  # (step, push, target, informativeness there)
        )
        self.futile: list[tuple[int, int]] = []

    def _radius(self, grid) -> float:
        return self.config.futile_radius_m / grid.resolution

    def weights(self, ctx: StepContext, informativeness: np.ndarray) -> np.ndarray | None:
        """Judge the push made since the last look (when it was ours), then the weight of
        every cell: ``futile_weight`` per futile region it lies in. None: no memory."""
        cfg = self.config
        if cfg.futile_drop <= 0:
            return None
        if ctx.step == 0 and not ctx.previous_pushes:  # a new episode: nothing learnt yet
            self.asked, self.futile = None, []
        rows, cols = informativeness.shape
        r, c = np.ogrid[:rows, :cols]
        radius = self._radius(ctx.grid)

        def disc(centre: tuple[int, int]) -> np.ndarray:
            return (r - centre[0]) ** 2 + (c - centre[1]) ** 2 <= radius * radius

        asked, self.asked = self.asked, None
        made = ctx.previous_pushes[-1] if ctx.previous_pushes else None
        # ours if asked at the previous look and it started where we asked, in our
        # direction (the edge rule may shorten it)
        if (
            asked is not None
            and made is not None
            and asked[0] == ctx.step - 1
            and (made.start, made.angle) == (asked[1].start, asked[1].angle)
        ):
            _, _, target, before = asked
            if float(informativeness[disc(target)].max()) >= (1.0 - cfg.futile_drop) * before:
                self.futile.append(target)
        if not self.futile:
            return None
        w = np.ones((rows, cols), np.float32)
        for target in self.futile:
            w[disc(target)] *= np.float32(cfg.futile_weight)
        return w

    def ask(self, step: int, push, target: tuple[int, int], informativeness: float) -> None:
        self.asked = (step, push, target, informativeness)  # a retry at the same step replaces it

    def avoided(self, grid) -> tuple[tuple[int, int, int], ...]:
        """The futile regions as (row, col, radius) in cells, for ``Decision.avoided``."""
        radius = round(self._radius(grid))
        return tuple((r, c, radius) for r, c in self.futile)


class SmartExplorer:
    name = "smart"
    needs_uncertainty = True

    def __init__(self, config: StrategyConfig = StrategyConfig()) -> None:
        self.config = config
        self.memory = PushMemory(config)

    def decide(self, ctx: StepContext) -> Decision:
        cfg = self.config
        if ctx.uncertainty is None:
            raise SmartxError("the smart strategy needs the uncertainty map")
        u = ctx.uncertainty.total
        g = cfg.gripper_px
        informativeness = box_mean(u, g)  # eq. 6 at every cell of the grid
        peak = float(informativeness.max()) if u.size else 0.0
        weights = self.memory.weights(ctx, informativeness)
        stop = budget_stop(ctx, cfg, peak)
        if stop is not None:
            return Decision(None, stop, peak_uncertainty=peak)
        raw = informativeness
        if cfg.stack_gain > 0:
            tall = np.minimum(-validity(ctx.height_map, g, cfg.stack_height), 1.0)
            weights = (1.0 + np.float32(cfg.stack_gain) * tall) * (1.0 if weights is None else weights)
        if weights is not None:  # the search square and the target follow the weighted map
            u = u * weights
            informativeness = box_mean(u, g)

        # Direction target: the gripper-size square of highest mean uncertainty.
        target = np.unravel_index(int(np.argmax(informativeness)), informativeness.shape)
        target = (int(target[0]), int(target[1]))
        # Start points only inside the 0.4 m square of highest mean uncertainty (section IV).
        win = max(1, round(cfg.window_m / ctx.grid.resolution))
        r0, c0, r1, c1 = best_square(u, win)
        free = ctx.free()
        found, note, searched = None, "", (r0, c0, r1, c1)
        if cfg.reach_target:
            reach, box = self._reach(ctx, target, g)
            found = self._best_start(informativeness, ctx.height_map, free & reach, box, g)
            if found is not None:
                searched = box  # the pictures draw where the start was looked for
            else:
                note = " (no start within reach of the target; square searched)"
        if found is None:
            found = self._best_start(informativeness, ctx.height_map, free, (r0, c0, r1, c1), g)
        if found is None:  # every start in the square is blocked: widen to the whole grid
            rows, cols = u.shape
            found = self._best_start(informativeness, ctx.height_map, free, (0, 0, rows, cols), g)
            note = " (search square blocked; whole grid searched)"
        if found is None:
            return Decision(
                None,
                "every start cell is blocked by failed pushes",
                window=(r0, c0, r1, c1),
                peak_uncertainty=peak,
            )
        start, v = found

        gap = math.hypot(start[0] - target[0], start[1] - target[1])
        if gap < g:  # too close for a direction to mean anything
            angle = float(ctx.rng.uniform(0.0, 2.0 * math.pi))
            how = "random direction (target within a gripper width)"
        else:
            angle = angle_between(ctx, start, target)
            how = f"towards the most uncertain square {gap * ctx.grid.resolution:.3f} m away"
        xy = ctx.grid.cell_centre(*start)
        distance = push_distance(ctx, cfg, xy)
        push = cell_push(ctx, start, angle, distance)
        self.memory.ask(ctx.step, push, target, float(raw[target]))
        if self.memory.futile:
            note += f" ({len(self.memory.futile)} futile regions down-weighted)"
        i = float(informativeness[start])
        return Decision(
            push,
            f"start I={i:.3f} V={v * cfg.height_unit:.3f} m, {how}, distance {distance:.2f} m{note}",
            window=searched,
            start_cell=start,
            target_cell=target,
            peak_uncertainty=peak,
            scores={
                "informativeness": i,
                "validity": v,
                "max_height_m": -v * cfg.height_unit,
                "score": i + cfg.eta * v,
            },
            avoided=self.memory.avoided(ctx.grid),
        )

    def _reach(
        self, ctx: StepContext, target: tuple[int, int], g: int
    ) -> tuple[np.ndarray, tuple[int, int, int, int]]:
        """Cells from which a push of the constant distance passes over the target's
        centre, yet a gripper width away from it so the direction means something; and
        the box around them."""
        rows, cols = ctx.grid.shape
        r, c = np.ogrid[:rows, :cols]
        d2 = (r - target[0]) ** 2 + (c - target[1]) ** 2
        reach = self.config.push_distance / ctx.grid.resolution
        k = math.ceil(reach)
        box = (
            max(0, target[0] - k),
            max(0, target[1] - k),
            min(rows, target[0] + k + 1),
            min(cols, target[1] + k + 1),
        )
        return (d2 >= g * g) & (d2 <= reach * reach), box

    def _best_start(
        self,
        informativeness: np.ndarray,
        height_map: np.ndarray,
        free: np.ndarray,
        box: tuple[int, int, int, int],
        g: int,
    ) -> tuple[tuple[int, int], float] | None:
        """argmax of I + eta V (eq. 8) over the free cells of ``box``, and V there."""
        r0, c0, r1, c1 = box
        rows, cols = height_map.shape
        # Pad the crop by a gripper so windows at its edge see the real heights around them.
        pr0, pc0, pr1, pc1 = max(0, r0 - g), max(0, c0 - g), min(rows, r1 + g), min(cols, c1 + g)
        v = validity(height_map[pr0:pr1, pc0:pc1], g, self.config.height_unit)[
            r0 - pr0 : r1 - pr0, c0 - pc0 : c1 - pc0
        ]
        score = informativeness[r0:r1, c0:c1] + np.float32(self.config.eta) * v
        score = np.where(free[r0:r1, c0:c1], score, -np.inf)
        k = int(np.argmax(score))
        if not np.isfinite(score.flat[k]):
            return None
        r, c = np.unravel_index(k, score.shape)
        return (int(r0 + r), int(c0 + c)), float(v[r, c])


class SmartExplorerPaper(SmartExplorer):
    """The paper's rule taken literally: argmax of I + eta V over the whole search square,
    even where a constant-distance push ends short of the target; no memory of futile
    pushes, no pull towards piles."""

    name = "smart-paper"

    def __init__(self, config: StrategyConfig = StrategyConfig()) -> None:
        super().__init__(replace(config, reach_target=False, futile_drop=0.0, stack_gain=0.0))


class SmartExplorerStack(SmartExplorer):
    """Smart pulled towards piles: informativeness times 1 + gain x the surface height
    under the gripper window (``StrategyConfig.stack_gain``; 1.0 unless the config sets
    one). A candidate rule, not the default: docs/experiments/2026-12-candidate-strategies.md
    has its numbers."""

    name = "smart-stack"

    def __init__(self, config: StrategyConfig = StrategyConfig()) -> None:
        super().__init__(replace(config, stack_gain=config.stack_gain or 1.0))


class SmartExplorerMemory(SmartExplorer):
    """Smart that remembers pushes which did not help (``StrategyConfig.futile_*``;
    unless the config sets them: a region is futile when its uncertainty fell by less
    than a quarter, and weighs 0.3 afterwards). A candidate rule, not the default."""

    name = "smart-memory"

    def __init__(self, config: StrategyConfig = StrategyConfig()) -> None:
        super().__init__(replace(config, futile_drop=config.futile_drop or 0.25))
