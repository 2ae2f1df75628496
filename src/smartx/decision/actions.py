"""The environment's action, a Box(-1, 1, (5,)), and the push it stands for (no gymnasium).

``[x, y, angle, distance, stop]``: the start scaled to the top-down grid (x * 0.75 m,
y * 0.5 m), the angle to [-pi, pi], the distance to [D_MIN, D_MAX]; ``stop > 0`` ends
the episode. Symmetric and normalised, as RL libraries expect.
"""

from __future__ import annotations

import math

import numpy as np

from smartx.sim.camera import TopDownGrid
from smartx.sim.scene import Push

D_MIN, D_MAX = 0.02, 0.3  # push distances, metres (smart pushes 0.1, doubled: 0.2)
SIZE = 5


def push_of(action, grid: TopDownGrid = TopDownGrid()) -> Push | None:
    """The push an action asks for; None: stop."""
    a = np.clip(np.asarray(action, dtype=np.float64).reshape(SIZE), -1.0, 1.0)
    if a[4] > 0:
        return None
    x = grid.centre[0] + a[0] * grid.size_x / 2
    y = grid.centre[1] + a[1] * grid.size_y / 2
    return Push(
        start=(float(x), float(y)),
        angle=float(a[2] * math.pi),
        distance=float(D_MIN + (a[3] + 1) / 2 * (D_MAX - D_MIN)),
    )


def action_of(push: Push | None, grid: TopDownGrid = TopDownGrid()) -> np.ndarray:
    """The action for ``push`` (None: stop), clipped to the space."""
    if push is None:
        return np.array([0, 0, 0, 0, 1], np.float32)
    angle = math.atan2(math.sin(push.angle), math.cos(push.angle))  # wrapped to [-pi, pi]
    a = [
        (push.start[0] - grid.centre[0]) / (grid.size_x / 2),
        (push.start[1] - grid.centre[1]) / (grid.size_y / 2),
        angle / math.pi,
        2 * (push.distance - D_MIN) / (D_MAX - D_MIN) - 1,
        -1.0,
    ]
    return np.clip(np.array(a, np.float32), -1.0, 1.0)
