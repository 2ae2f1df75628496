"""The push motion every backend's robots share, so a push means the same everywhere.

The tool appears above ``push.start`` (transit through free space changes nothing in the
scene, so it is not simulated), descends to the fingertip height, stopping on top of an
object if one is in the way, moves in a straight line parallel to the table, and lifts.
A backend supplies the tool (teleport, command a fingertip target, read the fingertip)
and one physics step.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Protocol

import numpy as np

from smartx.sim.scene import Push

# m/s: fast, to keep a push's simulated steps few; the outcome over the Table I sweep is
# the same within noise as at half these speeds (docs/experiments/pushing.md).
DESCEND_SPEED = 0.4
PUSH_SPEED = 0.25
LIFT_SPEED = 0.8
LIFT = 0.05  # how far the tool rises after the push, clear of what it pushed, before parking
BLOCKED = 0.01  # m: fingertip this far above its target while descending = resting on something
CATCH_UP_STEPS = 12  # steps at the bottom for the tool to reach its target before pushing


class Tool(Protocol):
    """What the push motion needs from a robot. ``yaw`` is the push direction."""

    def teleport(self, tip: np.ndarray, yaw: float) -> None: ...

    def command(self, tip: np.ndarray, yaw: float) -> None: ...

    def tip(self) -> np.ndarray: ...

    def pressing(self) -> bool:
        """Whether the fingertips bear down on an object harder than a touch. A
        force-limited tool lags behind its target instead (the descent's lag test)."""
        ...


def run_push(tool: Tool, push: Push, approach: float, dt: float, step: Callable[[], None]) -> None:
    """Descend at the start, push along a straight line, lift: every step simulated."""
    (x, y), (dx, dy) = push.start, push.direction
    yaw = push.angle
    tool.teleport(np.array([x, y, approach]), yaw)
    z = _descend(tool, (x, y), approach, push.height, dt, yaw, step)
    start, end = np.array([x, y, z]), np.array([x + dx * push.distance, y + dy * push.distance, z])
    line(tool, start, end, PUSH_SPEED, dt, yaw, step)
    line(tool, end, end + [0.0, 0.0, LIFT], LIFT_SPEED, dt, yaw, step)


def _descend(tool: Tool, xy, z0: float, z1: float, dt: float, yaw: float, step) -> float:
    """Lower the fingertip from z0 to z1; returns the height it stopped at."""
    n = max(1, math.ceil((z0 - z1) / (DESCEND_SPEED * dt)))
    for k in range(1, n + 1):
        target = z0 + (z1 - z0) * k / n
        tool.command(np.array([xy[0], xy[1], target]), yaw)
        step()
        actual = float(tool.tip()[2])
        if actual - target > BLOCKED or tool.pressing():  # resting on an object: push from where it stands
            tool.command(np.array([xy[0], xy[1], actual]), yaw)
            return actual
    for _ in range(CATCH_UP_STEPS):
        tool.command(np.array([xy[0], xy[1], z1]), yaw)  # a target at rest (no velocity lead)
        step()
    return z1


def line(tool: Tool, a: np.ndarray, b: np.ndarray, speed: float, dt: float, yaw: float, step) -> None:
    n = max(1, math.ceil(float(np.linalg.norm(b - a)) / (speed * dt)))
    for k in range(1, n + 1):
        tool.command(a + (b - a) * (k / n), yaw)
        step()
