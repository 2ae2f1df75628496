"""Lazy lookup of pluggable parts through entry-point groups.

Backends, segmenters and strategies are registered under ``smartx.backends``,
``smartx.segmenters`` and ``smartx.strategies``; nothing is imported until asked for,
so ``smartx --help`` never pays for pybullet, mujoco or torch.
"""

from __future__ import annotations

from importlib.metadata import entry_points
from typing import Any

from smartx.core.errors import SmartxError

GROUPS = {"backend": "smartx.backends", "segmenter": "smartx.segmenters", "strategy": "smartx.strategies"}


def available(kind: str) -> list[str]:
    return sorted(ep.name for ep in entry_points(group=GROUPS[kind]))


def load(kind: str, name: str) -> Any:
    """The object registered as ``name`` in the ``kind`` group, or a one-line error."""
    matches = [ep for ep in entry_points(group=GROUPS[kind]) if ep.name == name]
    if not matches:
        raise SmartxError(f"unknown {kind} {name!r}; available: {', '.join(available(kind)) or 'none'}")
    return matches[0].load()
