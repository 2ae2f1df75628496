"""The Explorer: ``run_episode`` is a loop over it, ``step(push)`` makes given pushes,
records are typed, and the step's perception and decision are ``propose``'s (proxy objects,
the oracle, small views: seconds)."""

from __future__ import annotations

import math
import time

import numpy as np
import pytest
from support import RIG, SPEC

from smartx.catalogue.classes import resolve_catalogue
from smartx.core.errors import SmartxError
from smartx.core.timer import Timer
from smartx.episode.explorer import Explorer, StepRecord
from smartx.episode.loop import EpisodeConfig, run_episode
from smartx.sim.scene import Push


@pytest.fixture(scope="module")
def proxies():
    return resolve_catalogue(None, "proxy")


def _cfg(**kw) -> EpisodeConfig:
    return EpisodeConfig(
        **{
            "strategy": "smart",
            "threshold": 0.0,
            "max_steps": 2,
            "segmenter": "oracle",
            "seed": 4,
            "pictures": False,
            "rig": RIG,
            **kw,
        }
    )


def _strip(record: dict) -> dict:
    return {k: v for k, v in record.items() if k != "timings"}


def test_run_episode_is_the_explorer_loop(proxies):
    ep = run_episode(SPEC, _cfg(), catalogue=proxies)
    with Explorer(SPEC, _cfg(), catalogue=proxies) as ex:
        ex.reset()
        records = []
        while not records or records[-1].push is not None:
            records.append(ex.step())
        manual = ex.episode()
    assert ex.scene is None  # the context manager closed the simulation
    assert all(isinstance(r, StepRecord) for r in records)
    assert [_strip(s) for s in ep["steps"]] == [_strip(r.to_dict()) for r in records]
    assert {k: v for k, v in ep.items() if k not in ("steps", "seconds")} == {
        k: v for k, v in manual.items() if k not in ("steps", "seconds")
    }
    assert [r.step for r in records] == [0, 1, 2] and ep["pushes"] == 2
    assert set(records[0].timings) == {
        "render",
        "segment",
        "lift_merge",
        "uncertainty",
        "decide",
        "push_settle",
    }


def test_a_given_push_is_made_once_and_none_stops(proxies):
    with Explorer(SPEC, _cfg(), catalogue=proxies) as ex:
        first = ex.reset()
        assert ex.observe() is first  # one render per state
        r0 = ex.step(Push((-0.2, 0.0), 0.0, 0.1))
        assert r0.push is not None and r0.reason == "push given" and r0.step == 0
        assert r0.push["start"] == [-0.2, 0.0] and math.isclose(r0.push["end"][0], -0.1, abs_tol=1e-4)
        assert ex.observe() is not first  # the clutter moved: looked at again
        r1 = ex.step(None)
        assert r1.push is None and r1.step == 1 and r1.reason == "stop asked for"
        assert len(ex.pushes) == 1 and ex.episode()["pushes"] == 1


def test_a_given_push_is_shortened_or_refused_at_the_edge_and_recorded(proxies):
    with Explorer(SPEC, _cfg(), catalogue=proxies) as ex:
        ex.reset()
        refused = ex.step(Push((0.0, 0.42), math.pi / 2, 0.3))  # would end 0.22 m off the table
        assert refused.push is None and refused.step == 0 and "outside" in refused.reason
        assert refused.failed_pushes == [
            {
                "push": {
                    "start": [0.0, 0.42],
                    "angle": math.pi / 2,
                    "distance": 0.3,
                    "height": 0.015,
                    "end": [0.0, 0.72],
                },
                "reason": refused.failed_pushes[0]["reason"],
            }
        ]
        assert not ex.pushes  # nothing moved: the same state, looked at once
        shortened = ex.step(Push((0.0, 0.0), math.pi / 2, 0.6))  # drives the box towards the +y edge
        assert (
            shortened.push is not None
            and shortened.push["distance"] < 0.6
            and "shortened" in shortened.reason
        )


def test_reset_replays_the_episode(proxies):
    with Explorer(SPEC, _cfg(strategy="random", budget=1), catalogue=proxies) as ex:
        runs = []
        for _ in range(2):
            ex.reset()
            runs.append([_strip(ex.step().to_dict()) for _ in range(2)])
    assert runs[0] == runs[1] and runs[0][0]["push"] is not None


def test_the_episode_step_is_propose(proxies):
    """Step 0's counts and push equal ``propose`` on the same observation: one implementation."""
    from smartx.decision.config import StrategyConfig
    from smartx.decision.propose import propose
    from smartx.decision.strategies.registry import create_strategy

    with Explorer(SPEC, _cfg(max_steps=1), catalogue=proxies) as ex:
        look = ex.reset()
        record = ex.step()
    p = propose(
        look.observation,
        SPEC.workspace,
        ex.segmenter,
        create_strategy("smart", StrategyConfig(threshold=0.0, max_steps=1, seed=4)),
        seed=4,
    )
    assert p.counts == record.counts
    assert list(p.push.start) == record.push["start"] and p.push.angle == record.push["angle"]


def test_the_recorded_pushes_replay_the_episode(proxies):
    """episode.json's pushes are the executed ones to the bit: made again on the scene
    file, with fallen bodies removed after each as the episode does, they leave every
    object where the episode left it (rounded to 1e-5, a push sends the clutter elsewhere)."""
    from smartx.sim.pushing import remove_fallen
    from smartx.sim.scene import open_scene

    with Explorer(SPEC, _cfg(strategy="random", budget=3, max_steps=3), catalogue=proxies) as ex:
        ex.reset()
        while not ex.records or ex.records[-1].push is not None:
            ex.step()
        pushes = [r.push for r in ex.records if r.push is not None]
        live = ex.scene.object_states()
    assert len(pushes) == 3
    with open_scene("pybullet", _cfg().backend_config, proxies) as scene:
        scene.load(SPEC)
        for p in pushes:
            assert scene.push(Push(tuple(p["start"]), p["angle"], p["distance"], p["height"])).executed
            remove_fallen(scene, SPEC.workspace)
        assert scene.object_states() == live


def test_explorer_refuses_use_before_reset(proxies):
    ex = Explorer(SPEC, _cfg(), catalogue=proxies)
    with pytest.raises(SmartxError, match="before reset"):
        ex.observe()
    with pytest.raises(SmartxError, match="unknown strategy"):
        Explorer(SPEC, _cfg(strategy="nope"), catalogue=proxies)


def test_timer_sums_a_stage_timed_twice():
    t = Timer("a", "b")
    for _ in range(2):
        with t("a"):
            time.sleep(0.01)
    assert t.seconds["b"] == 0.0 and t.seconds["a"] >= 0.02 and set(t.rounded()) == {"a", "b"}
    assert np.isclose(t.rounded(2)["a"], round(t.seconds["a"], 2))


def test_the_object_map_answers_every_step_and_draws_its_objects(proxies, tmp_path):
    import cv2

    cfg = _cfg(combine="map", max_steps=1, pictures=True)
    with Explorer(SPEC, cfg, catalogue=proxies, out=tmp_path) as ex:
        ex.reset()
        records = [ex.step(), ex.step()]
    assert all("answer" in r.timings for r in records)  # the map's cost, per look
    assert records[0].counts == records[0].look_counts  # one look: the map is that look
    assert sum(records[-1].counts.values()) <= max(sum(r.look_counts.values()) for r in records)
    plain = cv2.imread(str(tmp_path / records[0].picture))
    with Explorer(SPEC, _cfg(max_steps=0, pictures=True), catalogue=proxies, out=tmp_path / "plain") as ex:
        ex.reset()
        other = cv2.imread(str(tmp_path / "plain" / ex.step().picture))
    assert plain.shape[1] > other.shape[1]  # a fourth panel: the map's objects


def test_the_open_set_is_the_calibrated_rule_and_recorded_only_when_on(proxies):
    from smartx.perception.recognition.open_set import OPEN_SET, OPEN_SET_OTHER

    closed = Explorer(SPEC, _cfg(), catalogue=proxies).recognition_config
    assert (closed.open_set, closed.open_set_other) == (0.0, 1.0)
    opened = Explorer(SPEC, _cfg(open_set=True), catalogue=proxies).recognition_config
    assert (opened.open_set, opened.open_set_other) == (OPEN_SET, OPEN_SET_OTHER)
    assert "open_set" not in _cfg().to_dict()  # the keys of every sweep before the option
    assert _cfg(open_set=True).to_dict()["open_set"] is True
