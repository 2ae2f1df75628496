"""Nothing leaves the table: the edge rule on pushes, fallen bodies removed and
counted, and the episode scored against the clutter it started with."""

from __future__ import annotations

import math

import numpy as np
import pytest

from smartx.catalogue.classes import Catalogue
from smartx.decision.config import StrategyConfig
from smartx.decision.strategies.base import Decision
from smartx.episode.loop import EpisodeConfig, run_episode
from smartx.sim.camera import TopDownGrid
from smartx.sim.pushing import (
    EdgeCheck,
    EdgeRule,
    edge_distance,
    edge_safe_push,
    predicted_front,
    push_front,
    remove_fallen,
    turned_edge_safe_push,
)
from smartx.sim.scene import ObjectSpec, Push, SceneSpec, Workspace, open_scene

GRID = TopDownGrid()
WS = Workspace()
PROXY = Catalogue("proxy")


def box_map(*boxes: tuple[float, float, float, float], height: float = 0.05) -> np.ndarray:
    """A height map with boxes (xmin, ymin, xmax, ymax) of ``height``."""
    hm = np.zeros(GRID.shape, np.float32)
    for x0, y0, x1, y1 in boxes:
        (r0, c0), (r1, c1) = _cell(x0, y1), _cell(x1, y0)
        hm[r0 : r1 + 1, c0 : c1 + 1] = height
    return hm


def _cell(x: float, y: float) -> tuple[int, int]:
    r, c, _ = GRID.cells(np.array([[x, y]]))
    return int(r[0]), int(c[0])


def test_edge_distance_along_each_axis_and_a_diagonal():
    assert edge_distance((0.0, 0.0), (1.0, 0.0), WS) == pytest.approx(0.75)
    assert edge_distance((0.0, 0.3), (0.0, 1.0), WS) == pytest.approx(0.2)
    assert edge_distance((0.0, 0.3), (0.0, -1.0), WS) == pytest.approx(0.8)
    d = (math.sqrt(0.5), math.sqrt(0.5))
    assert edge_distance((0.7, 0.0), d, WS) == pytest.approx(0.05 / d[0])
    assert edge_distance((0.0, 0.0), (1.0, 0.0), Workspace(0.8, 0.6)) == pytest.approx(0.4)


def test_the_snowplough_front_closes_gaps_it_reaches_and_stops_at_the_others():
    occupied = np.array(
        [[0.05, 0.01, 0.04], [0.06, 0.02, 0.04], [0.30, 0.03, 0.04]]
    )  # 2 cm of object 5 cm ahead, 1 cm at 30 cm
    assert predicted_front(0.03, occupied) == 0.0  # stops short of the object: nothing moves
    assert predicted_front(0.1, occupied) == pytest.approx(0.12)  # gathers it in front of the gripper
    assert predicted_front(0.29, occupied) == pytest.approx(0.32)  # and then the one further on


def test_what_the_gripper_sets_moving_slides_on_and_reaches_further():
    occupied = np.array(
        [[0.05, 0.01, 0.03], [0.20, 0.02, 0.03], [0.21, 0.03, 0.12]]
    )  # 1 cm of object 5 cm ahead, another 2 cm at 20 cm, 12 cm tall
    assert predicted_front(0.1, occupied) == pytest.approx(0.11)  # the far one out of reach
    assert predicted_front(0.1, occupied, slide=0.05) == pytest.approx(0.16)
    assert predicted_front(0.15, occupied, slide=0.05) == pytest.approx(0.23)  # carried into the far one
    assert predicted_front(0.04, occupied, slide=0.05) == 0.0  # the gripper itself must touch something
    # what stands tall at the block's front may topple off it by its height; low fronts slide
    assert predicted_front(0.1, occupied, slide=0.05, topple=1.0) == pytest.approx(0.16)
    assert predicted_front(0.15, occupied, slide=0.05, topple=1.0) == pytest.approx(0.23 + 0.12)
    assert predicted_front(0.15, occupied, slide=0.05, topple=1.0, window=0.0) == pytest.approx(0.23 + 0.12)
    assert predicted_front(0.15, occupied, slide=0.05, topple=1.0, tall=0.15) == pytest.approx(0.23)


def test_a_pile_with_a_tall_object_near_the_edge_is_pushed_less_far():
    # Table I hard 8: a cracker box lying on a pile 14 cm up, its far side 23 cm from the
    # -y edge, fell off the pile and over the edge after a 5 cm push into the pile.
    low, high = (
        box_map((-0.03, -0.30, 0.03, -0.15), height=0.03),
        box_map((-0.03, -0.30, 0.03, -0.15), height=0.16),
    )
    push = Push((0.0, -0.10), -math.pi / 2, 0.1)
    assert edge_safe_push(push, low, GRID, WS).push is push
    assert edge_safe_push(push, high, GRID, WS, EdgeRule(topple=0.0)).push is push
    check = edge_safe_push(push, high, GRID, WS)
    assert check.push is None or check.push.distance < 0.1


def test_ground_no_view_saw_counts_as_occupied():
    # An object 6 cm long whose far end no view saw, 14 cm from the +y edge: its unseen end
    # may reach the edge, so a push that reaches it stops short (Table I hard 8's cracker box).
    hm = box_map((-0.03, 0.30, 0.03, 0.36), height=0.02)
    seen = np.ones(GRID.shape, bool)
    seen[: _cell(0.0, 0.36)[0], :] = False  # nothing beyond y = 0.36 was seen
    push = Push((0.0, 0.20), math.pi / 2, 0.1)
    assert edge_safe_push(push, hm, GRID, WS).push is push
    check = edge_safe_push(push, hm, GRID, WS, seen=seen)
    assert check.push is None or check.push.distance < 0.1
    # far from what nobody saw it changes nothing
    assert edge_safe_push(Push((0.0, -0.2), -math.pi / 2, 0.1), hm, GRID, WS, seen=seen).push.distance == 0.1


def test_coverage_fills_the_gaps_between_pixels_not_the_table_beyond_the_views():
    from smartx.sim.camera import height_and_coverage, height_map
    from smartx.training.dataset import synthetic_observation

    obs = synthetic_observation(np.random.default_rng(0), objects=3, cameras=1)
    hm, seen = height_and_coverage(obs.views, GRID)
    assert seen.shape == GRID.shape and 0.05 < seen.mean() < 0.95
    r, c, _ = GRID.cells(np.array([[0.0, 0.0], [0.74, 0.49]]))
    assert seen[r[0], c[0]] and not seen[r[1], c[1]]  # under the camera; the table's far corner
    assert np.array_equal(hm, height_map(obs.views, GRID))


def test_a_push_in_the_open_or_away_from_the_edge_is_left_as_it_is():
    hm = box_map((-0.05, -0.05, 0.05, 0.05))
    for push in (Push((-0.1, 0.0), 0.0, 0.1), Push((0.0, 0.35), -math.pi / 2, 0.2)):
        check = edge_safe_push(push, hm, GRID, WS)
        assert check.push is push and check.reason == ""


def test_a_push_that_would_drive_an_object_over_the_edge_is_shortened_to_keep_it_on():
    hm = box_map((-0.03, 0.36, 0.03, 0.42))  # 6 cm of object, its far side 8 cm from the +y edge
    push = Push((0.0, 0.30), math.pi / 2, 0.19)
    check = edge_safe_push(push, hm, GRID, WS)
    assert (
        check.push is not None and 0.02 <= check.push.distance < push.distance and "shortened" in check.reason
    )
    rule = EdgeRule()
    occupied = push_front(check.push, hm, GRID, rule, 0.3)
    front = 0.30 + predicted_front(check.push.distance, occupied)
    assert front <= WS.size_y / 2 - rule.margin + 1e-9
    assert (check.push.start, check.push.angle) == (push.start, push.angle)


def test_a_refused_push_is_turned_about_its_start_by_the_smallest_turn_the_edge_allows():
    # A long pile running from the start to 8 cm from the +y edge: straight on, the push
    # would drive its far end over; turned a quarter, it pushes across the pile instead.
    hm = box_map((-0.05, 0.0, 0.05, 0.42))
    push = Push((0.0, 0.05), math.pi / 2, 0.1)
    assert edge_safe_push(push, hm, GRID, WS).push is None
    check = turned_edge_safe_push(push, hm, GRID, WS)
    assert check.push is not None and check.push.start == push.start and check.push.height == push.height
    turn = math.degrees(math.remainder(check.push.angle - push.angle, 2 * math.pi))
    assert (
        turn == pytest.approx(round(turn))
        and round(turn) % 30 == 0
        and 0 < abs(turn) <= 180
        and "turned" in check.reason
    )
    assert edge_safe_push(check.push, hm, GRID, WS).push is not None  # what it returns, the plain rule allows
    for smaller in range(30, round(abs(turn)), 30):  # and no smaller turn to either side was allowed
        for sign in (1, -1):
            assert (
                edge_safe_push(
                    Push(push.start, push.angle + math.radians(sign * smaller), 0.1), hm, GRID, WS
                ).push
                is None
            )
    assert (
        turned_edge_safe_push(push, hm, GRID, WS, EdgeRule(turn_step=0)).push is None
    )  # 0: refused as before
    free = Push((-0.1, -0.2), 0.0, 0.1)  # a push the edge allows is never turned
    assert turned_edge_safe_push(free, hm, GRID, WS).push is free


def test_a_push_with_nothing_safe_left_is_refused_and_the_rule_reads_the_workspace():
    hm = box_map((-0.03, 0.31, 0.03, 0.44))  # already at the margin
    check = edge_safe_push(Push((0.0, 0.29), math.pi / 2, 0.1), hm, GRID, WS)
    assert check.push is None and "edge" in check.reason
    # a push far from the default table's edge comes near a narrower table's
    hm = box_map((0.15, -0.03, 0.2, 0.03))
    push = Push((0.1, 0.0), 0.0, 0.1)
    assert edge_safe_push(push, hm, GRID, WS).push is push
    assert edge_safe_push(push, hm, GRID, Workspace(0.6, 0.6)).push.distance < 0.09  # its edge is 0.3 m out
    assert (
        edge_safe_push(push, hm, GRID, Workspace(0.5, 0.5)).push.distance <= 0.05
    )  # stops short of the object


def test_a_pile_pushed_along_a_near_edge_may_turn_over_it():
    # Objects 13 cm from the +y edge, pushed along it (-x, Table I's edge/ch 2 mustard bottle):
    # straight on the edge is 0.6 m away, turned 45 degrees towards +y it is 0.18 m.
    hm = box_map((-0.2, 0.30, -0.01, 0.37))
    push = Push((0.0, 0.34), math.pi, 0.1)
    assert edge_safe_push(push, hm, GRID, WS, EdgeRule(spread=0.0)).push is push
    check = edge_safe_push(push, hm, GRID, WS)
    assert check.push is None and "within 45 degrees" in check.reason
    # the same pile in the middle of the table is pushed as asked
    assert (
        edge_safe_push(
            Push((0.0, 0.04), math.pi, 0.1), box_map((-0.2, 0.0, -0.01, 0.07)), GRID, WS
        ).push.distance
        == 0.1
    )


def test_objects_beside_the_corridor_do_not_count():
    hm = box_map((-0.03, 0.36, 0.03, 0.45))
    push = Push((0.1, 0.30), math.pi / 2, 0.19)  # 7 cm to the side of the object
    assert edge_safe_push(push, hm, GRID, WS).push is push


def test_fallen_bodies_are_removed_and_returned():
    with open_scene("pybullet", catalogue=PROXY) as scene:
        scene.load(SceneSpec(objects=(ObjectSpec("sugar_box", (0.0, 0.0, 0.09), (0, 0, 0, 1)),)))
        scene.add_object("foam_brick", (0.0, 0.53, 0.03), (0, 0, 0, 1))  # over the +y edge
        scene.step(240)
        (fallen,) = remove_fallen(scene, WS)
        assert fallen.class_name == "foam_brick" and fallen.id == 1
        assert [s.id for s in scene.object_states()] == [0]
        assert remove_fallen(scene, WS) == ()


# --- in an episode -------------------------------------------------------------------

SPEC = SceneSpec(
    objects=(
        ObjectSpec("cracker_box", (0.0, 0.0, 0.036), (0.7071068, 0.0, 0.0, 0.7071068)),
        ObjectSpec("foam_brick", (0.0, 0.40, 0.026), (0.0, 0.0, 0.0, 1.0)),
    ),
)


class EdgePusher:
    """Pushes the brick towards the +y edge once, as far as the workspace lets the gripper go."""

    name = "edge-pusher"
    needs_uncertainty = False

    def __init__(self, config: StrategyConfig = StrategyConfig()) -> None:
        self.config = config

    def decide(self, ctx) -> Decision:
        if ctx.step >= 1:
            return Decision(None, "done")
        return Decision(Push((0.0, 0.30), math.pi / 2, 0.19), "towards the edge")


@pytest.fixture
def edge_pusher(monkeypatch):
    import smartx.decision.strategies.registry as registry

    monkeypatch.setattr(registry, "create_strategy", lambda name, config: EdgePusher(config))


def _episode():
    return run_episode(
        SPEC,
        EpisodeConfig(strategy="edge-pusher", max_steps=2, segmenter="oracle", pictures=False),
        catalogue=PROXY,
    )


def test_without_the_edge_rule_a_lost_object_is_counted_and_scored_as_a_miss(edge_pusher, monkeypatch):
    import smartx.decision.propose

    monkeypatch.setattr(
        smartx.decision.propose, "turned_edge_safe_push", lambda push, *a, **k: EdgeCheck(push, "")
    )
    ep = _episode()
    assert ep["pushes"] == 1 and ep["objects_lost"] == 1
    assert ep["lost_objects"][0]["class"] == "foam_brick" and ep["lost_objects"][0]["step"] == 0
    assert ep["ground_truth"] == {"cracker_box": 1, "foam_brick": 1}  # the clutter it started with
    assert ep["ground_truth_on_table"] == {"cracker_box": 1}
    assert [st["ground_truth"] for st in ep["steps"]] == [ep["ground_truth"]] * 2
    assert [st["objects_lost"] for st in ep["steps"]] == [0, 1]
    assert "foam_brick" not in ep["final_counts"] and ep["score"]["fn"] >= 1


def test_with_the_edge_rule_the_push_is_shortened_and_nothing_is_lost(edge_pusher):
    ep = _episode()
    assert ep["objects_lost"] == 0 and ep["ground_truth_on_table"] == ep["ground_truth"]
    push = ep["steps"][0]["push"]
    assert push is not None and push["distance"] < 0.19 and "shortened" in ep["steps"][0]["reason"]
