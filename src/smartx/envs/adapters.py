"""A strategy as a policy on ``smartx/PushExplore-v0`` (no gymnasium needed).

``StrategyPolicy("smart")`` acts on the environment's spaces like any policy; the other way
round, ``smartx.decision.policy.PolicyStrategy`` runs a policy wherever a strategy runs.
"""

from __future__ import annotations

import numpy as np

from smartx.core.errors import SmartxError
from smartx.decision.actions import action_of
from smartx.decision.config import StrategyConfig
from smartx.decision.strategies.base import Decision, StepContext, Strategy
from smartx.decision.strategies.registry import create_strategy


class StrategyPolicy:
    """A strategy as a policy on ``smartx/PushExplore-v0`` made with ``full_info=True``. It
    decides from ``info["perception"]`` (what the views say; no ground truth), ``info["pushes"]``
    and ``info["blocked"]`` (the starts the env refused), with its own generator seeded by
    ``seed`` (as an episode's)."""

    def __init__(
        self, strategy: str | Strategy = "smart", config: StrategyConfig | None = None, seed: int = 0
    ) -> None:
        self.config = config or StrategyConfig(seed=seed)
        self.strategy = create_strategy(strategy, self.config) if isinstance(strategy, str) else strategy
        self.rng = np.random.default_rng(seed)
        self.last: Decision | None = None  # the decision behind the last action, for pictures and logs

    def __call__(self, observation: dict, info: dict) -> np.ndarray:
        if "perception" not in info:
            raise SmartxError("StrategyPolicy decides from the env's full info: make it with full_info=True")
        p = info["perception"]
        pushes = tuple(info.get("pushes", ()))
        ctx = StepContext(
            p.observation,
            p.instances,
            p.recognition,
            p.uncertainty,
            p.height_map,
            p.grid,
            p.workspace,
            len(pushes),
            pushes,
            self.rng,
            info.get("blocked"),
        )
        self.last = self.strategy.decide(ctx)
        return action_of(self.last.push, p.grid)
