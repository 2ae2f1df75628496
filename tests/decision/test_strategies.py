"""Push strategies: Smart Explorer's window, start, direction, distance and stop rules,
and the seeded baselines."""

import math
from dataclasses import replace

import numpy as np
import pytest

from smartx.core.errors import SmartxError
from smartx.decision.strategies import Decision, StepContext, StrategyConfig, create_strategy
from smartx.decision.strategies.baselines import NoPush, RandomPush, SceRandomPush
from smartx.decision.strategies.smart import (
    SmartExplorer,
    SmartExplorerMemory,
    SmartExplorerPaper,
    SmartExplorerStack,
    validity,
)
from smartx.perception.recognition.uncertainty import UncertaintyMap
from smartx.sim.camera import TopDownGrid
from smartx.sim.scene import Observation, Push, Workspace

GRID = TopDownGrid()
ROWS, COLS = GRID.shape


def umap(total: np.ndarray) -> UncertaintyMap:
    total = total.astype(np.float32)
    zero = np.zeros_like(total)
    return UncertaintyMap(total, zero, total, total, (), 0.1, True, GRID)


def ctx(
    u: np.ndarray | None = None,
    height: np.ndarray | None = None,
    step: int = 0,
    previous=(),
    seed: int = 0,
    blocked=None,
) -> StepContext:
    return StepContext(
        observation=Observation(views=(), renderer="test"),
        instances=(),
        recognition=None,
        uncertainty=None if u is None else umap(u),
        height_map=np.zeros(GRID.shape, np.float32) if height is None else height.astype(np.float32),
        grid=GRID,
        workspace=Workspace(),
        step=step,
        previous_pushes=tuple(previous),
        rng=np.random.default_rng(seed),
        blocked=blocked,
    )


def designed_scene():
    """A broad uncertain patch (wins the 0.4 m search square) whose left half is a tall
    object, and a small sharp peak far away (the most uncertain gripper square)."""
    u = np.zeros(GRID.shape, np.float32)
    h = np.zeros(GRID.shape, np.float32)
    u[100:160, 100:160] = 1.0  # sum 3600
    h[100:160, 100:130] = 0.15  # tall on the left half
    u[400:412, 600:612] = 5.0  # sum 720: loses the square, wins the gripper window
    return u, h


def test_smart_paper_picks_designed_window_start_and_direction():
    u, h = designed_scene()
    d = create_strategy("smart-paper").decide(ctx(u, h))
    r0, c0, r1, c1 = d.window
    assert (r1 - r0, c1 - c0) == (200, 200)
    assert r0 <= 100 and r1 >= 160 and c0 <= 100 and c1 >= 160  # the whole patch is inside
    sr, sc = d.start_cell
    # Inside the patch, off the tall half: a full-uncertainty window (I = 1) over low ground (V = 0).
    assert 106 <= sr <= 154 and 136 <= sc <= 154
    assert d.scores["informativeness"] == pytest.approx(1.0) and d.scores["validity"] == 0.0
    assert d.target_cell == (406, 606)
    (sx, sy), (tx, ty) = GRID.cell_centre(sr, sc), GRID.cell_centre(406, 606)
    assert d.push.angle == pytest.approx(math.atan2(ty - sy, tx - sx))
    assert d.push.start == pytest.approx((sx, sy))
    assert d.push.distance == 0.1
    # The target lies down and to the right in the grid: +x and -y in the world.
    assert d.push.direction[0] > 0 and d.push.direction[1] < 0


def test_validity_weight_trades_height_for_uncertainty():
    u = np.zeros(GRID.shape, np.float32)
    u[200:240, 300:340] = 1.0
    u[200:240, 340:380] = 0.95  # a little less uncertain but on the table
    h = np.zeros(GRID.shape, np.float32)
    h[190:250, 290:340] = 0.2
    low = SmartExplorer(StrategyConfig(eta=0.5)).decide(ctx(u, h))
    assert low.start_cell[1] >= 340 + 6  # its whole gripper window clears the tall block
    greedy = SmartExplorer(StrategyConfig(eta=0.0)).decide(ctx(u, h))
    assert greedy.start_cell[1] < 340


def test_random_direction_when_start_is_the_target_and_seeded():
    u = np.zeros(GRID.shape, np.float32)
    u[240:260, 370:390] = 2.0  # one blob: with the paper's rule start and target coincide
    paper = create_strategy("smart-paper")
    a, b, c = paper.decide(ctx(u, seed=1)), paper.decide(ctx(u, seed=1)), paper.decide(ctx(u, seed=2))
    assert math.dist(a.start_cell, a.target_cell) < 12
    assert "random" in a.reason
    assert a.push.angle == b.push.angle != c.push.angle


def test_distance_doubles_for_consecutive_close_starts():
    u, h = designed_scene()
    first = SmartExplorer().decide(ctx(u, h))
    x, y = first.push.start
    near = Push((x + 0.03, y), 0.0, 0.1)
    far = Push((x + 0.08, y), 0.0, 0.1)
    assert SmartExplorer().decide(ctx(u, h, step=1, previous=[near])).push.distance == pytest.approx(0.2)
    assert SmartExplorer().decide(ctx(u, h, step=1, previous=[far])).push.distance == pytest.approx(0.1)
    # Only the previous push counts, not older ones.
    assert SmartExplorer().decide(ctx(u, h, step=2, previous=[near, far])).push.distance == pytest.approx(0.1)
    cfg = StrategyConfig(push_distance=0.05, double_within=0.1)
    assert SmartExplorer(cfg).decide(ctx(u, h, step=1, previous=[far])).push.distance == pytest.approx(0.1)


def test_stop_rules():
    u, h = designed_scene()  # peak window mean 5.0
    go = SmartExplorer(StrategyConfig(threshold=4.9)).decide(ctx(u, h))
    assert not go.stop and go.peak_uncertainty == pytest.approx(5.0)
    stop = SmartExplorer(StrategyConfig(threshold=5.1)).decide(ctx(u, h))
    assert stop.stop and "threshold" in stop.reason and stop.push is None
    assert SmartExplorer().decide(ctx(u, h, step=19)).push is not None
    capped = SmartExplorer().decide(ctx(u, h, step=20))
    assert capped.stop and "max_steps" in capped.reason
    quiet = SmartExplorer().decide(ctx(np.zeros(GRID.shape)))
    assert quiet.stop
    budget = SmartExplorer(StrategyConfig(budget=3, threshold=100.0))
    assert budget.decide(ctx(u, h, step=2)).push is not None  # budget ignores the threshold
    assert budget.decide(ctx(u, h, step=3)).stop
    with pytest.raises(SmartxError):
        SmartExplorer().decide(ctx(None, h))


def test_blocked_cells_are_never_starts():
    u, h = designed_scene()
    first = SmartExplorer().decide(ctx(u, h))
    blocked = np.zeros(GRID.shape, bool)
    r, c = first.start_cell
    blocked[r - 20 : r + 20, c - 20 : c + 20] = True
    again = SmartExplorer().decide(ctx(u, h, blocked=blocked))
    assert not blocked[again.start_cell] and again.start_cell != first.start_cell
    everything = SmartExplorer().decide(ctx(u, h, blocked=np.ones(GRID.shape, bool)))
    assert everything.stop and "blocked" in everything.reason


def test_smart_starts_within_reach_of_the_target():
    u, h = designed_scene()
    d = SmartExplorer().decide(ctx(u, h))
    assert d.target_cell == (406, 606)
    gap = math.dist(d.start_cell, d.target_cell) * GRID.resolution
    assert 12 * GRID.resolution <= gap <= d.push.distance  # the push passes over the target
    r0, c0, r1, c1 = d.window  # the pictures show the reach's box, not the paper's square
    assert (r1 - r0, c1 - c0) == (101, 101) and r0 <= 406 < r1 and c0 <= 606 < c1
    (sx, sy), (tx, ty) = GRID.cell_centre(*d.start_cell), GRID.cell_centre(406, 606)
    assert d.push.angle == pytest.approx(math.atan2(ty - sy, tx - sx))
    # Low ground wins inside the reach: a tall block on one side of the peak pushes the start off it.
    tall = h.copy()
    tall[340:470, 540:606] = 0.15
    d = SmartExplorer().decide(ctx(u, tall))
    assert d.start_cell[1] > 606 and d.scores["validity"] == 0.0
    # The paper's rule, literally: the start stays in the broad patch, far beyond a push's reach.
    paper = create_strategy("smart-paper").decide(ctx(u, h))
    assert math.dist(paper.start_cell, paper.target_cell) * GRID.resolution > 0.5


def table_with_objects():
    h = np.zeros(GRID.shape, np.float32)
    h[200:260, 300:360] = 0.08  # a can
    h[280:300, 420:480] = 0.02  # a flat object: the lowest reach
    return h


def test_random_push_is_seeded_on_occupied_cells_and_stops_after_budget():
    h = table_with_objects()
    s = RandomPush(StrategyConfig(budget=3))

    def run(seed):
        rng_ctx = ctx(height=h, seed=seed)
        out = []
        for step in range(5):
            d = s.decide(replace(rng_ctx, step=step))
            out.append(d)
        return out

    a, b, c = run(7), run(7), run(8)
    assert [d.stop for d in a] == [False, False, False, True, True]
    assert [d.push for d in a[:3]] == [d.push for d in b[:3]]
    assert [d.push for d in a[:3]] != [d.push for d in c[:3]]
    for d in a[:3]:
        assert h[d.start_cell] > 0.01
    assert (
        RandomPush(StrategyConfig(budget=3)).decide(ctx(height=np.zeros(GRID.shape))).stop
    )  # nothing to push


def test_sce_random_starts_at_lowest_occupied_reach_varied_by_seed():
    h = table_with_objects()
    s = SceRandomPush(StrategyConfig(budget=2))
    starts = set()
    for seed in range(4):
        d = s.decide(ctx(height=h, seed=seed))
        r, c = d.start_cell
        assert 280 <= r < 300 and 420 <= c < 480  # on the flat object, never the can
        assert d.scores["validity"] == pytest.approx(-0.02)
        starts.add(d.start_cell)
    assert len(starts) > 1  # ties broken at random, not always one corner
    assert s.decide(ctx(height=h, seed=0)).push == s.decide(ctx(height=h, seed=0)).push
    assert s.decide(ctx(height=h, step=2)).stop
    blocked = np.zeros(GRID.shape, bool)
    blocked[280:300, 420:480] = True
    d = s.decide(ctx(height=h, blocked=blocked))
    assert 200 <= d.start_cell[0] < 260  # the flat object is blocked: the can is what is left


def test_no_push_and_the_registry():
    assert NoPush().decide(ctx(height=table_with_objects())).stop
    for name, cls in [
        ("none", NoPush),
        ("random", RandomPush),
        ("sce-random", SceRandomPush),
        ("smart", SmartExplorer),
        ("smart-paper", SmartExplorerPaper),
        ("smart-stack", SmartExplorerStack),
        ("smart-memory", SmartExplorerMemory),
    ]:
        s = create_strategy(name, StrategyConfig(threshold=0.4))
        assert isinstance(s, cls) and s.name == name and s.config.threshold == 0.4
    with pytest.raises(SmartxError, match="unknown strategy"):
        create_strategy("greedy")


def test_validity_window_matches_informativeness_window():
    h = np.zeros((50, 50), np.float32)
    h[20, 20] = 0.1
    v = validity(h, 12)
    # Window of cell i spans [i - 6, i + 6): the spike is seen from cells 15..26.
    assert v[15, 15] == v[26, 26] == pytest.approx(-0.1)
    assert v[14, 20] == 0.0 and v[27, 20] == 0.0
    assert isinstance(Decision(None, "x").stop, bool)


def test_baselines_without_budget_follow_the_threshold():
    h = table_with_objects()
    u = np.zeros(GRID.shape, np.float32)
    u[200:260, 300:360] = 1.0
    for cls in (RandomPush, SceRandomPush):
        s = cls(StrategyConfig(threshold=0.5))
        go = s.decide(ctx(u, h))
        assert not go.stop and go.peak_uncertainty == pytest.approx(1.0)
        assert s.decide(ctx(u * 0.4, h)).stop
        assert s.decide(ctx(None, h, step=19)).push is not None  # no map: only max_steps stops
        assert s.decide(ctx(None, h, step=20)).stop


class _Counts:
    """The part of a Recognition the stop rule reads."""

    def __init__(self, counts):
        self.counts = counts


def test_counts_settled_stop_rule_stops_where_its_replay_says():
    from smartx.scoring.anytime import count_changes, stop_step

    u, h = designed_scene()
    looks = [
        {"mug": 3},
        {"mug": 2, "bowl": 1},
        {"mug": 2, "bowl": 1},
        {"mug": 2, "bowl": 2},
        {"mug": 2, "bowl": 2},
    ]
    # objects changed per push: 2, 0, 1, 0; over the last two pushes: -, -, 2, 1, 1
    expected = stop_step(count_changes(looks, 2), 2)
    assert expected == 3
    push = Push((0.0, 0.0), 0.0, 0.1)

    def at(k, cfg):
        c = replace(
            ctx(u, h, step=k, previous=[push] * k),
            recognition=_Counts(looks[k]),
            previous_counts=tuple(looks[:k]),
        )
        return SmartExplorer(cfg).decide(c)

    rule = StrategyConfig(
        stop_changes=2, stop_window=2
    )  # fewer than 2 objects changed over the last 2 pushes
    assert [at(k, rule).stop for k in range(4)] == [False, False, False, True]
    assert "counts settled: 1 objects changed over the last 2 pushes" in at(3, rule).reason
    assert not at(3, StrategyConfig(stop_changes=0)).stop  # 0: off
    assert (StrategyConfig().stop_changes, StrategyConfig().stop_window) == (
        7,
        3,
    )  # the default: fewer than 7 over 3
    assert (
        at(3, StrategyConfig()).stop and not at(2, StrategyConfig()).stop
    )  # 3 changed over pushes 1-3; no window yet at 2
    assert not at(
        3, StrategyConfig(stop_changes=2, stop_window=2, budget=8)
    ).stop  # a fixed budget ignores it
    with pytest.raises(SmartxError, match="stop_changes"):
        StrategyConfig(stop_changes=-1)


def test_the_stop_changes_help_states_the_window():
    # the default itself is the option's (tests/cli/test_config.py checks it is StrategyConfig's)
    from smartx.cli.explore import StopChanges

    text = StopChanges.__metadata__[0].help
    assert f"over the last {StrategyConfig.stop_window} pushes" in text


def two_peaks():
    """Two uncertain objects: the one at (200, 200) a little more uncertain than (400, 500)."""
    u = np.zeros(GRID.shape, np.float32)
    u[194:206, 194:206] = 2.0
    u[394:406, 494:506] = 1.8
    return u


MEMORY = StrategyConfig(futile_drop=0.25, futile_radius_m=0.06, futile_weight=0.3)


def test_a_push_that_left_its_target_as_uncertain_turns_smart_elsewhere():
    smart = SmartExplorer(MEMORY)
    first = smart.decide(ctx(two_peaks()))
    assert first.target_cell == (200, 200)
    # the push was made and the object there is as uncertain as before: futile
    second = smart.decide(ctx(two_peaks(), step=1, previous=[first.push]))
    assert second.target_cell == (400, 500) and smart.memory.futile == [(200, 200)]
    assert "1 futile regions down-weighted" in second.reason
    assert second.avoided == ((200, 200, 30),)  # drawn in the step picture: 6 cm at 2 mm cells
    # the paper's rule (no memory) pushes the same object again
    plain = SmartExplorer(StrategyConfig())
    again = plain.decide(ctx(two_peaks(), step=1, previous=[plain.decide(ctx(two_peaks())).push]))
    assert again.target_cell == (200, 200)


def test_a_push_that_helped_is_not_remembered_and_other_pushes_are_not_judged():
    smart = SmartExplorer(MEMORY)
    first = smart.decide(ctx(two_peaks()))
    better = two_peaks()
    better[194:206, 194:206] = 1.2  # fell by 40 %, more than futile_drop
    better[394:406, 494:506] = 1.0
    assert smart.decide(ctx(better, step=1, previous=[first.push])).target_cell == (200, 200)
    assert smart.memory.futile == []
    # a push that is not the one smart asked for (a given push) teaches nothing
    smart = SmartExplorer(MEMORY)
    smart.decide(ctx(two_peaks()))
    given = Push(start=(0.1, 0.1), angle=0.0, distance=0.1)
    assert smart.decide(ctx(two_peaks(), step=1, previous=[given])).target_cell == (200, 200)
    # a shortened push (the edge rule keeps start and direction) is still ours
    smart = SmartExplorer(MEMORY)
    first = smart.decide(ctx(two_peaks()))
    short = replace(first.push, distance=0.04)
    assert smart.decide(ctx(two_peaks(), step=1, previous=[short])).target_cell == (400, 500)


def test_memory_starts_empty_in_each_episode():
    smart = SmartExplorer(MEMORY)
    first = smart.decide(ctx(two_peaks()))
    smart.decide(ctx(two_peaks(), step=1, previous=[first.push]))
    assert smart.memory.futile
    assert smart.decide(ctx(two_peaks())).target_cell == (200, 200)  # step 0 again: a new episode
    assert smart.memory.futile == []
    with pytest.raises(SmartxError, match="futile"):
        StrategyConfig(futile_drop=1.5)


def test_stack_gain_turns_smart_towards_the_pile():
    u = two_peaks()  # (200, 200) a little more uncertain, on the table
    h = np.zeros(GRID.shape, np.float32)
    h[380:420, 480:520] = 0.12  # (400, 500) on top of a pile
    assert SmartExplorer(StrategyConfig()).decide(ctx(u, h)).target_cell == (200, 200)
    d = SmartExplorer(StrategyConfig(stack_gain=1.0)).decide(ctx(u, h))
    assert d.target_cell == (400, 500)


def test_the_candidate_rules_have_names_and_the_paper_rule_has_neither():
    u = two_peaks()
    h = np.zeros(GRID.shape, np.float32)
    h[380:420, 480:520] = 0.12
    stack = create_strategy("smart-stack")
    assert stack.config.stack_gain == 1.0 and stack.decide(ctx(u, h)).target_cell == (400, 500)
    assert (
        create_strategy("smart-stack", StrategyConfig(stack_gain=2.0)).config.stack_gain == 2.0
    )  # a config's own gain wins
    memory = create_strategy("smart-memory")
    first = memory.decide(ctx(u))
    assert memory.decide(ctx(u, step=1, previous=[first.push])).target_cell == (400, 500)
    paper = create_strategy("smart-paper", StrategyConfig(stack_gain=1.0, futile_drop=0.25))
    assert paper.config.stack_gain == 0.0 and paper.config.futile_drop == 0.0
