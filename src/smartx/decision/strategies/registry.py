"""Strategies by name: the ``smartx.strategies`` entry points, or a policy named ``policy:MODULE:FUNCTION``."""

from __future__ import annotations

from smartx.core.errors import SmartxError
from smartx.decision.config import StrategyConfig
from smartx.decision.strategies.base import Strategy


def create_strategy(name: str, config: StrategyConfig = StrategyConfig()) -> Strategy:
    """The strategy registered as ``name`` in ``smartx.strategies``, or a policy named
    ``policy:MODULE:FUNCTION`` (``decision.policy.PolicyStrategy``); unknown names raise SmartxError."""
    if name.startswith("policy:"):
        from smartx.decision.policy import policy_strategy

        return policy_strategy(name, config)
    from smartx.core.plugins import load

    return load("strategy", name)(config)


def check_strategy(name: str) -> None:
    """A one-line error unless ``name`` is a registered strategy or a loadable policy."""
    from smartx.core.plugins import available

    if name.startswith("policy:"):
        from smartx.decision.policy import load_policy

        load_policy(name)
    elif name not in available("strategy"):
        raise SmartxError(
            f"unknown strategy {name!r}; available: {', '.join(available('strategy'))}, or policy:MODULE:FUNCTION"
        )
