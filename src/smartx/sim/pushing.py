"""Rules every push obeys, whichever backend and strategy: the robots there are, what a
robot must do, which pushes a backend accepts, where the tool appears, and how close to
the table's edge a push may drive what lies ahead of it.

The backends call ``check_robot``, ``check_push`` and ``approach_points``; the episode
loop calls ``edge_safe_push`` on every strategy's push and ``remove_fallen`` after it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Protocol, runtime_checkable

import numpy as np

from smartx.core.errors import SmartxError
from smartx.sim.motion import Tool
from smartx.sim.scene import ObjectState, Push, Workspace

if TYPE_CHECKING:
    from smartx.sim.camera import TopDownGrid
    from smartx.sim.scene import Scene

ROBOTS = ("gripper", "ur5")
MAX_PUSH_HEIGHT = 0.5  # m: a fingertip higher than this pushes nothing on the table
APPROACH_RADIUS = 0.04  # the tool appears above the highest surface this close to the push start
APPROACH_RAYS = 7  # per side of the square grid of downward rays that finds that surface
APPROACH_CLEARANCE = 0.04  # and this far above it


def check_robot(name: str) -> None:
    if name not in ROBOTS:
        raise SmartxError(f"unknown robot {name!r}; choose from {', '.join(ROBOTS)}")


@runtime_checkable
class Robot(Tool, Protocol):
    """A backend's pushing robot: the motion's tool, plus where it stands and what it can reach."""

    def mount(self, workspace: Workspace) -> None:
        """Stand beside this table (called whenever the workspace changes)."""

    def plan(self, push: Push, approach: float) -> str:
        """Why the push cannot be done ("" if it can), from the approach height down; changes nothing."""
        ...

    def park(self) -> None:
        """Out of every camera's view."""


def check_push(push: Push, workspace: Workspace) -> str:
    """Why a backend must refuse ``push`` ("" if it may try it): both ends on the table,
    a positive distance, the fingertip between the table and MAX_PUSH_HEIGHT."""
    for label, (x, y) in (("start", push.start), ("end", push.end)):
        if not (math.isfinite(x) and math.isfinite(y)) or not workspace.contains(x, y, 0.0):
            return f"push {label} ({x:.3f}, {y:.3f}) is outside the {workspace.size_x:g} m x {workspace.size_y:g} m workspace"
    if not (push.distance > 0 and math.isfinite(push.distance)):
        return f"push distance must be positive, got {push.distance}"
    if not 0 <= push.height < MAX_PUSH_HEIGHT:
        return f"push height {push.height} m is not between the table and {MAX_PUSH_HEIGHT} m"
    return ""


def approach_points(xy: tuple[float, float]) -> np.ndarray:
    """(APPROACH_RAYS², 2) points around ``xy`` where the backends cast rays down for the
    highest surface under the approaching tool."""
    g = np.linspace(-APPROACH_RADIUS, APPROACH_RADIUS, APPROACH_RAYS)
    dx, dy = np.meshgrid(g, g, indexing="ij")
    return np.stack([xy[0] + dx.ravel(), xy[1] + dy.ravel()], axis=1)


def approach_height(top: float, push: Push) -> float:
    """Fingertip height the tool appears at above the start: clear of what is there."""
    return max(top, push.height) + APPROACH_CLEARANCE


# --- the table's edge ------------------------------------------------------------------


@dataclass(frozen=True)
class EdgeRule:
    """How far pushed objects may be driven towards the edge, judged from the overhead
    height map only (never the ground truth)."""

    margin: float = (
        0.06  # m the predicted front of the pushed objects keeps from the edge (rolling, sideways slip)
    )
    corridor: float = 0.06  # m: width of the strip ahead of the push whose occupied cells count
    occupied_height: float = 0.01  # m: cells higher than this hold objects (the baselines' rule)
    min_distance: float = 0.02  # m: a push shortened below this is refused
    # m what the gripper sets moving may travel beyond it: boxes slide on, cans and balls
    # roll (the cases behind this and ``topple``: docs/experiments/pushing.md)
    slide: float = 0.05
    # degrees: what is pushed may be turned this far to either side of the push (a tilted
    # contact, a body pivoting on another); a pile pushed along an edge went over it
    spread: float = 45.0
    # times the highest surface at the front of what the push reaches (its last
    # ``topple_window``) where that is above ``topple_height``: what stands tall or lies on
    # a pile there may topple or slide off it that much further. Lower fronts are objects
    # lying on the table: ``slide``.
    topple: float = 1.0
    topple_window: float = 0.05
    topple_height: float = 0.1
    # degrees: a push refused straight on is turned about its start by multiples of this,
    # nearest first, up to 180 (0: refuse it). In a big pile every push into it predicts
    # the far side over the edge, and smart, whose retries all aim at one target, stopped
    # early there; from the same start a turned push still stirs what it aimed at.
    turn_step: float = 30.0


def push_front(
    push: Push,
    height_map: np.ndarray,
    grid: TopDownGrid,
    rule: EdgeRule,
    reach: float,
    seen: np.ndarray | None = None,
) -> np.ndarray:
    """The occupied stations of the corridor ahead of the push, every grid cell up to
    ``reach`` from its start: an (n, 3) array of (station, occupied length from the
    start up to it, the highest surface across the corridor there), in metres along the
    push and above the table. With ``seen`` (cells some view observed), a cell no view
    saw counts as occupied: an object may lie there."""
    res = grid.resolution
    n = max(1, int(reach / res))
    s = (np.arange(n) + 0.5) * res
    (x0, y0), (dx, dy) = push.start, push.direction
    half = rule.corridor / 2
    offsets = np.arange(-half, half + 1e-9, res)
    # sample the corridor's cross-sections: (n, k) points
    px = x0 + s[:, None] * dx - offsets[None, :] * dy
    py = y0 + s[:, None] * dy + offsets[None, :] * dx
    rows, cols, inside = grid.cells(np.stack([px.ravel(), py.ravel()], axis=1))
    heights = np.zeros(rows.shape, np.float64)
    heights[inside] = height_map[rows[inside], cols[inside]]
    high = heights > rule.occupied_height
    if seen is not None:
        high[inside] |= ~seen[rows[inside], cols[inside]]
    occupied = high.reshape(n, -1).any(axis=1)
    cumulative = np.cumsum(occupied) * res
    top = heights.reshape(n, -1).max(axis=1)
    return np.stack([s[occupied], cumulative[occupied], top[occupied]], axis=1)


def predicted_front(
    distance: float,
    occupied: np.ndarray,
    slide: float = 0.0,
    topple: float = 0.0,
    window: float = EdgeRule.topple_window,
    tall: float = EdgeRule.topple_height,
) -> float:
    """Where the farthest pushed object ends up after a push of ``distance``, in the push's
    1-D snowplough picture: the gripper gathers what it meets into a solid block in front
    of it and that block, carried ``slide`` beyond the gripper, pushes what it reaches;
    nothing moves aside. The block's front is ``distance + slide`` plus the occupied
    length up to the farthest object it reaches, plus ``topple`` times the highest
    surface within ``window`` of that object's far side when it is above ``tall`` (what
    falls off the front lands further on; what falls inside the block lands on it); 0
    when the gripper reaches none (alone it drops nothing off the table).
    ``occupied``: rows of (station, occupied length from the start up to it, height)."""
    front, reached = distance, 0
    for station, length, _ in occupied:
        if station > front:  # a gap the block does not close: nothing beyond moves
            break
        front, reached = max(front, distance + slide + length), reached + 1
    if not reached:
        return 0.0
    block = occupied[:reached]
    top = float(block[block[:, 0] >= block[-1, 0] - window, 2].max())
    return front + (topple * top if top > tall else 0.0)


def edge_distance(start: tuple[float, float], direction: tuple[float, float], workspace: Workspace) -> float:
    """How far from ``start`` along ``direction`` the table's edge is."""
    t = math.inf
    for p, d, half in (
        (start[0], direction[0], workspace.size_x / 2),
        (start[1], direction[1], workspace.size_y / 2),
    ):
        if d > 1e-12:
            t = min(t, (half - p) / d)
        elif d < -1e-12:
            t = min(t, (-half - p) / d)
    return max(0.0, t)


def _fan(direction: tuple[float, float], spread_deg: float) -> tuple[tuple[float, float], ...]:
    """The push's direction and the two turned ``spread_deg`` to either side of it."""
    dx, dy = direction
    out = [(dx, dy)]
    if spread_deg > 0:
        c, s = math.cos(math.radians(spread_deg)), math.sin(math.radians(spread_deg))
        out += [(c * dx - s * dy, s * dx + c * dy), (c * dx + s * dy, -s * dx + c * dy)]
    return tuple(out)


@dataclass(frozen=True)
class EdgeCheck:
    push: Push | None  # the push to execute (perhaps shortened), None: refused
    reason: str  # "" when the push was left as it was


def edge_safe_push(
    push: Push,
    height_map: np.ndarray,
    grid: TopDownGrid,
    workspace: Workspace,
    rule: EdgeRule = EdgeRule(),
    seen: np.ndarray | None = None,
) -> EdgeCheck:
    """``push`` as far as it can go without driving what lies ahead of it over the edge,
    straight on or turned up to ``rule.spread`` to either side: unchanged, shortened, or
    refused when less than ``rule.min_distance`` would be left. The same for every
    strategy; reads the observed height map, the cells the views saw (``seen``: ground
    nobody saw may hold the end of an object) and the workspace only."""
    limit = (
        min(edge_distance(push.start, d, workspace) for d in _fan(push.direction, rule.spread)) - rule.margin
    )
    occupied = push_front(push, height_map, grid, rule, max(0.0, limit) + push.distance, seen)

    def front(distance: float) -> float:
        return predicted_front(
            distance, occupied, rule.slide, rule.topple, rule.topple_window, rule.topple_height
        )

    if front(push.distance) <= limit:
        return EdgeCheck(push, "")
    # The front grows with the distance: the longest safe push on a grid-cell ladder.
    step = grid.resolution
    best = 0.0
    d = step
    while d < push.distance and front(d) <= limit:
        best = d
        d += step
    if best < rule.min_distance:
        return EdgeCheck(
            None,
            f"would push objects over the table's edge (predicted front {front(push.distance):.3f} m ahead, edge {limit + rule.margin:.3f} m within {rule.spread:.0f} degrees of the push)",
        )
    return EdgeCheck(
        replace(push, distance=round(best, 4)),
        f"shortened from {push.distance:.3f} m to {best:.3f} m: objects ahead near the table's edge",
    )


def turned_edge_safe_push(
    push: Push,
    height_map: np.ndarray,
    grid: TopDownGrid,
    workspace: Workspace,
    rule: EdgeRule = EdgeRule(),
    seen: np.ndarray | None = None,
) -> EdgeCheck:
    """``edge_safe_push``; where it refuses ``push``, the same push turned about its start
    by the smallest multiple of ``rule.turn_step`` (to the left first) that stays on the
    table and that the edge allows, perhaps shortened; refused if no turn is allowed."""
    check = edge_safe_push(push, height_map, grid, workspace, rule, seen)
    if check.push is not None or rule.turn_step <= 0:
        return check
    steps = int(180 // rule.turn_step)
    for k in range(1, steps + 1):
        for sign in (1, -1) if k * rule.turn_step < 180 else (1,):
            turn = sign * k * rule.turn_step
            turned = replace(push, angle=math.remainder(push.angle + math.radians(turn), 2 * math.pi))
            if check_push(turned, workspace):
                continue
            c = edge_safe_push(turned, height_map, grid, workspace, rule, seen)
            if c.push is not None:
                return EdgeCheck(
                    c.push,
                    f"turned {turn:+.0f} degrees: straight on it {check.reason}"
                    + (f"; {c.reason}" if c.reason else ""),
                )
    return check


# --- what fell ---------------------------------------------------------------------------


def remove_fallen(scene: Scene, workspace: Workspace) -> tuple[ObjectState, ...]:
    """Take every object that left the table (below it, or its centre outside the
    workspace) out of the simulation; returns them. Bookkeeping of the simulator, for
    scoring: no strategy sees it. Distractors that left go too (a backend with them:
    ``distractor_states``), unreported: no count holds them."""
    fallen = tuple(s for s in scene.object_states() if not workspace.contains(*s.position))
    if fallen:
        scene.remove_objects([s.id for s in fallen])
    distractors = getattr(scene, "distractor_states", None)
    if distractors is not None:
        gone = [s.id for s in distractors() if not workspace.contains(*s.position)]
        if gone:
            scene.remove_distractors(gone)  # pyright: ignore[reportAttributeAccessIssue]  (with distractor_states)
    return fallen
