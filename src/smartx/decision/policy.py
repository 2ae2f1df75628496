"""A policy as a strategy (no gymnasium needed).

A *policy* is a callable ``policy(observation, info) -> action`` on the environment's
spaces (``observations``, ``actions``). ``PolicyStrategy`` lets a policy run wherever a
strategy runs (``explore``, ``evaluate``: ``--strategy policy:MODULE:FUNCTION``); the other
way round, ``smartx.envs.adapters.StrategyPolicy`` lets a strategy act on the environment.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from typing import Any

from smartx.core.errors import SmartxError, UserCodeError
from smartx.decision.actions import push_of
from smartx.decision.config import StrategyConfig
from smartx.decision.observations import observation_of
from smartx.decision.strategies.base import Decision, StepContext, budget_stop, peak_of

POLICY_PREFIX = "policy:"

Policy = Callable[[dict, dict], Any]


class PolicyStrategy:
    """A policy as a strategy. The shared stop rule (threshold, budget, max steps) comes
    first, as for every strategy; then the policy sees the environment's observation and an
    ``info`` with ``perception``, ``pushes``, ``step`` and ``blocked`` (cells refused this step)."""

    needs_uncertainty = True

    def __init__(
        self,
        policy: Policy,
        config: StrategyConfig = StrategyConfig(),
        name: str = "policy",
        maps: bool = True,
    ) -> None:
        self.policy, self.config, self.name, self.maps = policy, config, name, maps

    def decide(self, ctx: StepContext) -> Decision:
        from smartx.decision.propose import Perception

        peak = peak_of(ctx, self.config)
        stop = budget_stop(ctx, self.config, peak)
        if stop:
            return Decision(None, stop, peak_uncertainty=peak)
        unc = None if ctx.uncertainty is None else ctx.uncertainty.total
        obs = observation_of(ctx.observation.views, unc, ctx.height_map, self.maps)
        perception = Perception(
            ctx.observation,
            ctx.instances,
            (),
            ctx.recognition,
            ctx.uncertainty,
            ctx.height_map,
            ctx.grid,
            ctx.workspace,
        )
        info = {
            "perception": perception,
            "pushes": ctx.previous_pushes,
            "step": ctx.step,
            "blocked": ctx.blocked,
        }
        try:
            action = self.policy(obs, info)
        except Exception as e:  # the user's code, not ours: say so, keep its traceback
            first = (str(e).splitlines() or [""])[0]
            raise UserCodeError(f"your policy {self.name} raised {type(e).__name__}: {first}") from e
        push = push_of(action, ctx.grid)
        return Decision(push, f"{self.name}: " + ("stop" if push is None else "push"), peak_uncertainty=peak)


def load_policy(name: str) -> Policy:
    """``policy:MODULE:FUNCTION`` -> the callable (MODULE importable: on ``PYTHONPATH``)."""
    spec = name[len(POLICY_PREFIX) :]
    module, _, attr = spec.partition(":")
    if not module or not attr:
        raise SmartxError(f"strategy {name!r}: a policy is named policy:MODULE:FUNCTION")
    try:
        fn = getattr(importlib.import_module(module), attr)
    except (ImportError, AttributeError) as e:
        raise SmartxError(f"strategy {name!r}: cannot load the policy ({type(e).__name__}: {e})") from None
    if not callable(fn):
        raise SmartxError(f"strategy {name!r}: {spec} is not callable")
    return fn


def policy_strategy(name: str, config: StrategyConfig = StrategyConfig()) -> PolicyStrategy:
    return PolicyStrategy(load_policy(name), config, name=name)
