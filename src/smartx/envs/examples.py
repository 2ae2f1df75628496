"""A policy written against the environment's spaces alone: the gym guide's example (docs/guides/gym.md).

``through_peak`` starts 5 cm before the uncertainty map's highest cell (of the full 500x750
map a strategy's policy sees, or the env's smaller ``maps``) and pushes 10 cm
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
    # the cell's centre on a map of any shape over the grid (the env's maps are block maxima)
    rows, cols = u.shape
    x = GRID.centre[0] - GRID.size_x / 2 + (col + 0.5) * GRID.size_x / cols
    y = GRID.centre[1] + GRID.size_y / 2 - (row + 0.5) * GRID.size_y / rows
    angle = math.atan2(y, x) if math.hypot(x, y) > 1e-6 else 0.0
    start = (x - 0.05 * math.cos(angle), y - 0.05 * math.sin(angle))
    return action_of(Push(start=start, angle=angle, distance=0.1))
