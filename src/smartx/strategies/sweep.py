"""Smart Explorer judged by the whole push: of many candidate pushes, the one whose swept
path holds the most uncertainty.

Eq. 6 scores a push by the uncertainty under the gripper where it starts, yet what a push
changes is everything it sweeps. Candidates are random starts on occupied cells in random
directions (what ``random`` draws, ``sweep_candidates`` of them); each is scored by the
mean of U over its corridor: the gripper's path from just behind the start to
``sweep_ahead`` beyond the end, ``2 x sweep_half_width`` wide. Why: from states along smart's
path on 43 calibration clutters, every candidate tried in the simulator and scored
(README, "Push where a push can help"), the corridor's mean uncertainty was the one
quantity of the perception that ranked pushes by the errors left after them.
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import SmartxError
from .base import Decision, StepContext, StrategyConfig, budget_stop, cell_push


def corridor_offsets(grid, distance: float, half_width: float, ahead: float, behind: float = 0.01) -> tuple[np.ndarray, np.ndarray]:
    """Sample points of a push's corridor in its own frame (metres): along, across."""
    step = grid.resolution
    t = np.arange(-behind, distance + ahead + 1e-9, step, dtype=np.float32)
    n = np.arange(-half_width, half_width + 1e-9, step, dtype=np.float32)
    tt, nn = np.meshgrid(t, n, indexing="ij")
    return tt.ravel(), nn.ravel()


def corridor_means(values: np.ndarray, grid, starts: np.ndarray, angles: np.ndarray, offsets: tuple[np.ndarray, np.ndarray]) -> np.ndarray:
    """Mean of ``values`` (rows, cols) over each push's corridor; cells off the grid count 0.
    ``starts``: (N, 2) world xy; ``angles``: (N,) radians from +x towards +y."""
    t, n = offsets
    cos, sin = np.cos(angles)[:, None], np.sin(angles)[:, None]
    x = starts[:, :1] + t[None] * cos - n[None] * sin
    y = starts[:, 1:] + t[None] * sin + n[None] * cos
    rows, cols, inside = grid.cells(np.stack([x.ravel(), y.ravel()], axis=1))
    v = np.zeros(rows.shape, np.float32)
    v[inside] = values[rows[inside], cols[inside]]
    return v.reshape(len(angles), -1).mean(axis=1)


class SmartSweep:
    """Of ``sweep_candidates`` random pushes on occupied cells, the one whose corridor has
    the highest mean uncertainty (ties: the first drawn)."""

    name = "smart-sweep"
    needs_uncertainty = True

    def __init__(self, config: StrategyConfig = StrategyConfig()) -> None:
        self.config = config

    def decide(self, ctx: StepContext) -> Decision:
        cfg = self.config
        if ctx.uncertainty is None:
            raise SmartxError("the smart-sweep strategy needs the uncertainty map")
        u = ctx.uncertainty.total
        peak = ctx.uncertainty.peak(cfg.gripper_px)
        stop = budget_stop(ctx, cfg, peak)
        if stop is not None:
            return Decision(None, stop, peak_uncertainty=peak)
        cells = np.flatnonzero((ctx.height_map > cfg.occupied_height) & ctx.free())
        if len(cells) == 0:
            return Decision(None, f"no free cell higher than {cfg.occupied_height} m to push", peak_uncertainty=peak)
        k = cfg.sweep_candidates
        picks = cells[ctx.rng.integers(len(cells), size=k)]
        angles = ctx.rng.uniform(0.0, 2.0 * math.pi, size=k)
        r, c = np.unravel_index(picks, ctx.grid.shape)
        starts = np.array([ctx.grid.cell_centre(int(a), int(b)) for a, b in zip(r, c)], np.float64)
        offsets = corridor_offsets(ctx.grid, cfg.push_distance, cfg.sweep_half_width, cfg.sweep_ahead)
        scores = corridor_means(u, ctx.grid, starts, angles, offsets)
        best = int(np.argmax(scores))
        start = (int(r[best]), int(c[best]))
        push = cell_push(ctx, start, float(angles[best]), cfg.push_distance)
        return Decision(
            push,
            f"corridor mean U {scores[best]:.3f}, best of {k} (median {float(np.median(scores)):.3f})",
            start_cell=start,
            peak_uncertainty=peak,
            scores={"corridor_mean": float(scores[best]), "candidates": float(k)},
        )
