"""Push strategies behind one protocol; found by name through the ``smartx.strategies``
entry points (none, random, sce-random, smart, smart-paper, and the candidate rules
smart-stack and smart-memory)."""

from smartx.decision.config import StrategyConfig
from smartx.decision.strategies.base import Decision, StepContext, Strategy
from smartx.decision.strategies.registry import create_strategy

__all__ = ["Decision", "StepContext", "Strategy", "StrategyConfig", "create_strategy"]
