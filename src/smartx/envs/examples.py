"""A policy written against the environment's spaces alone: the gym guide's example (docs/guides/gym.md).

``through_peak`` starts 5 cm before the uncertainty map's highest cell and pushes 10 cm
through it, away from the table's centre (the edge rule shortens what would leave the
table); it stops once the peak is under 1.5.
"""

from __future__ import annotations

import math

import numpy as np

from smartx.decision.actions import action_of
from smartx.sim.camera import TopDownGrid
from smartx.sim.scene import Push

GRID = TopDownGrid()


def through_peak(observation: dict, info: dict) -> np.ndarray:
    u = observation["uncertainty"]
    row, col = np.unravel_index(int(np.argmax(u)), u.shape)
    if u[row, col] < 1.5:
        return action_of(None)
    x, y = GRID.cell_centre(int(row), int(col))
    angle = math.atan2(y, x) if math.hypot(x, y) > 1e-6 else 0.0
    start = (x - 0.05 * math.cos(angle), y - 0.05 * math.sin(angle))
    return action_of(Push(start=start, angle=angle, distance=0.1))
