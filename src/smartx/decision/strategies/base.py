"""The push-strategy protocol: what a strategy sees each step and what it decides."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Protocol, runtime_checkable

import numpy as np

from smartx.core.errors import SmartxError
from smartx.sim.camera import TopDownGrid
from smartx.sim.scene import Observation, Push, Workspace

if TYPE_CHECKING:  # keeps `import smartx.decision.strategies` free of cv2 and scipy
    from smartx.perception.recognition.fusion import Recognition
    from smartx.perception.recognition.uncertainty import UncertaintyMap
    from smartx.perception.segmentation.base import Instances


@dataclass(frozen=True)
class StrategyConfig:
    """Settings shared by every strategy (distances in metres, windows in grid cells)."""

    # Stop when the peak gripper-window uncertainty falls below this (uncertainty.py: scale).
    # The one default of every layer (EpisodeConfig, the CLI's --threshold, the gym env).
    threshold: float = 0.6
    max_steps: int = 20  # the paper's cap on exploration steps
    budget: int | None = None  # push exactly this many times (ignoring both stop rules); None: they decide
    # Stop once the recognised counts settle: fewer than ``stop_changes`` objects gained or
    # lost, class by class, over the last ``stop_window`` pushes (0: off; one object
    # relabelled counts 2). Recognition's own output, no ground truth; replayed on records
    # as ``count-change-3`` (``looks.count_changes``). Why 7 over a 3-push window:
    # docs/experiments/stop-rules.md.
    stop_changes: int = 7
    stop_window: int = 3
    gripper_px: int = 12  # closed-gripper footprint: 12 cells = 2.4 cm at 2 mm
    window_m: float = 0.4  # side of the search square for start points
    eta: float = 0.5  # validity weight (eq. 8)
    # Eq. 7's heights in units of this many metres. The paper gives no unit; in metres V
    # (a few hundredths) vanishes beside U (~1) and the start lands on the uncertainty
    # peak itself, so every push gets a random direction. In centimetres the start moves
    # to low ground at the pile's edge and the push goes into the uncertain region.
    height_unit: float = 0.01
    push_distance: float = 0.1
    # Smart starts only where the constant push reaches the target. The paper's argmax
    # over the whole 0.4 m square often picks table 0.2-0.26 m from the target, so a
    # 0.1 m push ends short of the region it was aimed at. False: the paper's rule.
    reach_target: bool = True
    double_within: float = 0.05  # consecutive starts closer than this push twice as far
    # Smart's memory of pushes that did not help: after a push, when the highest
    # gripper-window uncertainty within ``futile_radius_m`` of its target fell by less than
    # ``futile_drop`` (a fraction), that region's informativeness is multiplied by
    # ``futile_weight`` for the rest of the episode (0: no memory, the paper's rule).
    futile_drop: float = 0.0
    futile_radius_m: float = 0.06
    futile_weight: float = 0.3
    # Smart's pull towards piles: informativeness times 1 + stack_gain x (the highest
    # surface under the gripper window / stack_height, at most 1). Tall is where objects
    # lie on others and a push can uncover one (0: off, the paper's rule).
    stack_gain: float = 0.0
    stack_height: float = 0.1
    occupied_height: float = 0.01  # baselines: cells higher than this hold objects
    tie_tolerance: float = 0.002  # sce-random: validity within this (metres) of the best counts as a tie
    seed: int = 0  # documents the episode seed; the generator itself arrives in StepContext.rng

    def __post_init__(self) -> None:
        if self.max_steps < 0 or (self.budget is not None and self.budget < 0):
            raise SmartxError("max_steps and budget must be >= 0")
        if self.stop_changes < 0 or self.stop_window < 1:
            raise SmartxError("stop_changes must be >= 0 and stop_window >= 1")
        if not (
            0.0 <= self.futile_drop <= 1.0 and 0.0 <= self.futile_weight <= 1.0 and self.futile_radius_m > 0
        ):
            raise SmartxError(
                "futile_drop and futile_weight must lie in [0, 1] and futile_radius_m be positive"
            )
        if self.stack_gain < 0 or self.stack_height <= 0:
            raise SmartxError("stack_gain must be >= 0 and stack_height positive")
        if self.gripper_px < 1 or self.window_m <= 0 or self.push_distance <= 0 or self.height_unit <= 0:
            raise SmartxError("gripper_px, window_m, push_distance and height_unit must be positive")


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
