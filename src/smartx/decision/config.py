"""Settings every strategy shares. Light to import: the CLI and EpisodeConfig read its defaults."""

from __future__ import annotations

from dataclasses import dataclass

from smartx.core.errors import SmartxError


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
