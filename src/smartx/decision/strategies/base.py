"""The push-strategy protocol: what a strategy sees each step and what it decides."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Protocol, runtime_checkable

import numpy as np

from smartx.core.errors import SmartxError
from smartx.decision.config import StrategyConfig
from smartx.sim.camera import TopDownGrid
from smartx.sim.scene import Observation, Push, Workspace

if TYPE_CHECKING:  # keeps `import smartx.decision.strategies` free of cv2 and scipy
    from smartx.perception.recognition.fusion import Recognition
    from smartx.perception.recognition.uncertainty import UncertaintyMap
    from smartx.perception.segmentation.base import Instances


@dataclass(frozen=True, eq=False)
class StepContext:
    """Everything known at one decision. ``step`` counts the pushes executed so far in the
    episode (retries after a failed push keep it); ``previous_pushes`` are those pushes,
    oldest first, and ``previous_counts`` the recognised counts of the looks before each;
    ``blocked`` marks the cells around the starts that failed this step."""

    observation: Observation
    instances: tuple[Instances, ...]  # per view, as the segmenter returned them
    recognition: Recognition | None
    uncertainty: UncertaintyMap | None
    height_map: np.ndarray  # (rows, cols) metres above the table
    grid: TopDownGrid
    workspace: Workspace
    step: int
    previous_pushes: tuple[Push, ...]
    rng: np.random.Generator  # seeded once per episode: all randomness comes from here
    blocked: np.ndarray | None = None  # (rows, cols) bool: cells excluded after failed pushes
    previous_counts: tuple[dict[str, int], ...] = ()  # recognition's counts before each previous push

    def free(self) -> np.ndarray:
        """Cells a push may start from."""
        if self.blocked is None:
            return np.ones(self.grid.shape, bool)
        if self.blocked.shape != self.grid.shape:
            raise SmartxError(f"blocked mask has shape {self.blocked.shape}, grid is {self.grid.shape}")
        return ~self.blocked


@dataclass(frozen=True)
class Decision:
    """A push, or None to stop, with why, and the cells the pictures draw."""

    push: Push | None
    reason: str
    window: tuple[int, int, int, int] | None = (
        None  # where starts were searched (row0, col0, row1, col1), exclusive
    )
    start_cell: tuple[int, int] | None = None
    target_cell: tuple[int, int] | None = None
    peak_uncertainty: float | None = None  # the value the stop rule compared
    scores: dict[str, float] = field(default_factory=dict)  # informativeness, validity, ... at the start
    avoided: tuple[
        tuple[int, int, int], ...
    ] = ()  # (row, col, radius) in cells: regions down-weighted (smart's memory)

    @property
    def stop(self) -> bool:
        return self.push is None


@runtime_checkable
class Strategy(Protocol):
    name: str
    needs_uncertainty: bool  # False: the episode may pass uncertainty=None
    config: StrategyConfig

    def decide(self, ctx: StepContext) -> Decision: ...


def budget_stop(ctx: StepContext, config: StrategyConfig, peak: float | None = None) -> str | None:
    """The shared stop rules: a fixed budget when one is set, else max_steps, the
    uncertainty threshold (``peak``: the precomputed peak window mean) and settled counts
    (``stop_changes``). Returns the reason to stop, or None to go on."""
    limit = config.max_steps if config.budget is None else min(config.budget, config.max_steps)
    if ctx.step >= limit:
        what = "budget" if config.budget is not None and config.budget <= config.max_steps else "max_steps"
        return f"{what} reached ({ctx.step} pushes)"
    if config.budget is None and ctx.uncertainty is not None:
        if peak is None:
            peak = ctx.uncertainty.peak(config.gripper_px)
        if peak < config.threshold:
            return f"peak uncertainty {peak:.3f} < threshold {config.threshold}"
    if config.budget is None and config.stop_changes > 0 and ctx.recognition is not None:
        from smartx.perception.recognition.looks import count_changes

        changed = count_changes([*ctx.previous_counts, ctx.recognition.counts], config.stop_window)[-1]
        if changed < config.stop_changes:
            return f"counts settled: {changed:.0f} objects changed over the last {config.stop_window} pushes (< {config.stop_changes})"
    return None


def peak_of(ctx: StepContext, config: StrategyConfig) -> float | None:
    """The peak gripper-window uncertainty, when the episode computed the map."""
    return None if ctx.uncertainty is None else ctx.uncertainty.peak(config.gripper_px)


def cell_push(ctx: StepContext, cell: tuple[int, int], angle: float, distance: float) -> Push:
    x, y = ctx.grid.cell_centre(*cell)
    return Push(start=(float(x), float(y)), angle=float(angle), distance=float(distance))


def angle_between(ctx: StepContext, a: tuple[int, int], b: tuple[int, int]) -> float:
    """World angle (radians from +x towards +y) from cell a to cell b (rows run towards -y)."""
    xa, ya = ctx.grid.cell_centre(*a)
    xb, yb = ctx.grid.cell_centre(*b)
    return float(np.arctan2(yb - ya, xb - xa))
