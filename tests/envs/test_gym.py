"""The gymnasium environment: gymnasium's checker passes, rewards are what they say,
ground truth stays in ``info``, and strategies and policies adapt both ways (proxy objects,
the oracle, two small views: seconds)."""

from __future__ import annotations

import math

import numpy as np
import pytest

gym = pytest.importorskip("gymnasium")

from support import SPEC  # noqa: E402  (three proxy objects)

from smartx.catalogue.classes import resolve_catalogue  # noqa: E402
from smartx.core.errors import SmartxError  # noqa: E402
from smartx.decision.actions import action_of, push_of  # noqa: E402
from smartx.decision.config import StrategyConfig  # noqa: E402
from smartx.decision.policy import PolicyStrategy  # noqa: E402
from smartx.envs import ENV_ID  # noqa: E402
from smartx.envs.adapters import StrategyPolicy  # noqa: E402
from smartx.episode.loop import EpisodeConfig, run_episode  # noqa: E402
from smartx.sim.config import RigConfig  # noqa: E402
from smartx.sim.scene import Push  # noqa: E402

RIG = RigConfig(cameras=2, width=96, height=72)
SEED = 6
CONFIG = EpisodeConfig(
    strategy="smart", threshold=0.0, max_steps=3, segmenter="oracle", seed=SEED, pictures=False, rig=RIG
)


def _make(**kw):
    return gym.make(ENV_ID, scene=SPEC, config=CONFIG, objects="proxy", **kw)


@pytest.fixture
def env():
    e = _make()
    yield e
    e.close()


def test_gymnasium_env_checker_passes():
    from gymnasium.utils.env_checker import check_env

    e = _make()
    try:
        check_env(e.unwrapped)
    finally:
        e.close()


def test_observation_holds_views_and_maps_and_no_ground_truth(env):
    obs, info = env.reset(seed=1)
    assert set(obs) == {"views", "uncertainty", "height"} and set(obs["views"]) == {"overhead", "side1"}
    assert (
        obs["views"]["overhead"]["rgb"].shape == (72, 96, 3)
        and obs["views"]["overhead"]["depth"].dtype == np.float32
    )
    assert obs["uncertainty"].shape == (500, 750) and obs["uncertainty"].max() > 0
    assert env.observation_space.contains(obs)
    assert "seg" not in obs["views"]["overhead"]  # the ground-truth ids never reach an observation
    assert info["ground_truth"] == {"cracker_box": 1, "foam_brick": 1, "tomato_soup_can": 1}
    assert info["counts"] == info["perception"].counts


def test_rewards_are_the_change_they_name(env):
    _, info0 = env.reset(seed=2)
    obs, reward, terminated, truncated, info1 = env.step(action_of(Push((-0.2, 0.0), 0.0, 0.1)))
    assert info1["record"]["push"] is not None and not terminated and not truncated
    assert math.isclose(reward, info1["f1"] - info0["f1"], abs_tol=1e-9)
    u = _make(reward="uncertainty", push_cost=0.5)
    try:
        u.reset(seed=2)
        before = u.unwrapped._look.uncertainty.total.sum() * 0.002**2
        _, r, *_ = u.step(action_of(Push((-0.2, 0.0), 0.0, 0.1)))
        after = u.unwrapped._look.uncertainty.total.sum() * 0.002**2
        assert math.isclose(r, before - after - 0.5, rel_tol=1e-6, abs_tol=1e-9)
    finally:
        u.close()
    _, reward, terminated, truncated, info = env.step(action_of(None))
    assert terminated and reward == 0.0 and info["record"]["reason"] == "stop asked for"
    assert env.unwrapped.episode()["pushes"] == 1


def test_reset_options_scene_file_and_bad_options(env, tmp_path):
    path = tmp_path / "scene.json"
    path.write_text(SPEC.to_json())
    _, info = env.reset(seed=0, options={"scene": str(path)})
    assert sum(info["ground_truth"].values()) == 3
    with pytest.raises(SmartxError, match="one of 'scene' or 'level'"):
        env.reset(options={"scene": str(path), "level": "easy"})
    with pytest.raises(SmartxError, match="unknown level"):
        env.reset(options={"level": "impossible"})


def test_the_step_cap_truncates(env):
    env.reset(seed=3)
    flags = [env.step(action_of(Push((-0.3 + 0.02 * k, 0.2), 0.0, 0.05)))[3] for k in range(3)]
    assert flags == [False, False, True]


def test_refused_pushes_mask_their_start_and_truncate(env):
    env.reset(seed=3)
    off = action_of(Push((0.0, 0.42), math.pi / 2, 0.3))  # ends off the table: refused
    flags = []
    for _ in range(4):
        _, reward, terminated, truncated, info = env.step(off)
        flags.append(truncated)
        assert reward == 0.0 and not terminated and info["record"]["push"] is None and not info["pushes"]
    assert flags == [False, False, False, True]  # as many refusals as an episode's step tries
    row, col, _ = env.unwrapped.grid.cells(np.array([[0.0, 0.42]]))
    assert info["blocked"][row[0], col[0]] and info["blocked"].sum() < 2000  # the start's region only


def test_action_encoding_round_trips():
    p = Push((0.31, -0.2), -2.5, 0.14)
    q = push_of(action_of(p))
    assert (
        np.allclose(q.start, p.start, atol=1e-6)
        and math.isclose(q.angle, p.angle, abs_tol=1e-6)
        and math.isclose(q.distance, p.distance, abs_tol=1e-6)
    )
    assert push_of(action_of(None)) is None
    assert math.isclose(
        push_of(action_of(Push((0, 0), 3 * math.pi / 2, 0.1))).angle, -math.pi / 2, abs_tol=1e-6
    )  # wrapped


def test_a_strategy_as_policy_pushes_as_the_episode_does(env):
    ep = run_episode(SPEC, replace_cfg(max_steps=2), catalogue=resolve_catalogue(None, "proxy"))
    policy = StrategyPolicy("smart", StrategyConfig(threshold=0.0, max_steps=2, seed=SEED), seed=SEED)
    obs, info = env.reset(seed=0)
    pushes, counts = [], [info["counts"]]
    for _ in range(3):
        obs, _, terminated, truncated, info = env.step(policy(obs, info))
        counts.append(info["counts"])
        if info["record"]["push"] is None:
            break
        pushes.append(info["record"]["push"])
        # the env makes the push the strategy decided, up to the float32 action
        decided = policy.last.push
        assert np.allclose(info["record"]["push"]["start"], decided.start, atol=1e-5) and math.isclose(
            info["record"]["push"]["angle"], decided.angle, abs_tol=1e-5
        )
    # The first push is the episode's. Later ones are not comparable: the float32 action
    # is 1e-8 m off, and a clutter's pushes are chaotic (1e-8 m moves an object by mm).
    expected = [s["push"] for s in ep["steps"] if s["push"]]
    assert (
        same_push(pushes[0], expected[0])
        and counts[0] == ep["steps"][0]["counts"]
        and len(pushes) == len(expected)
    )


def same_push(a: dict, b: dict) -> bool:
    """Recorded pushes equal up to a float32 action (records hold the executed push exactly)."""
    return all(np.allclose(a[k], b[k], atol=1e-6) for k in ("start", "angle", "distance", "height", "end"))


def replace_cfg(**kw) -> EpisodeConfig:
    from dataclasses import replace

    return replace(CONFIG, **kw)


def test_a_policy_runs_as_a_strategy_in_episodes(monkeypatch):
    cat = resolve_catalogue(None, "proxy")
    ep = run_episode(
        SPEC, replace_cfg(strategy="policy:smartx.envs.examples:through_peak", max_steps=2), catalogue=cat
    )
    assert ep["strategy"] == "policy:smartx.envs.examples:through_peak" and len(ep["steps"]) >= 1
    # a strategy wrapped twice (strategy -> policy -> strategy) decides as itself
    wrapped = PolicyStrategy(
        StrategyPolicy("smart", StrategyConfig(threshold=0.0, max_steps=1, seed=SEED), seed=SEED),
        StrategyConfig(threshold=0.0, max_steps=1),
    )
    import smartx.decision.strategies.registry as registry

    with monkeypatch.context() as m:
        m.setattr(registry, "create_strategy", lambda name, config: wrapped)
        via = run_episode(SPEC, replace_cfg(max_steps=1), catalogue=cat)
    direct = run_episode(SPEC, replace_cfg(max_steps=1), catalogue=cat)
    assert same_push(via["steps"][0]["push"], direct["steps"][0]["push"]) and via["pushes"] == 1


def test_a_policy_that_does_not_load_is_one_line(tmp_path):
    from smartx.decision.strategies.registry import check_strategy

    with pytest.raises(SmartxError, match="cannot load the policy"):
        check_strategy("policy:no_such_module_xyz:act")
    with pytest.raises(SmartxError, match="policy:MODULE:FUNCTION"):
        check_strategy("policy:justamodule")
    check_strategy("policy:smartx.envs.examples:through_peak")
