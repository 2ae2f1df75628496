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
    kw.setdefault("full_info", True)
    return gym.make(ENV_ID, scene=SPEC, config=CONFIG, objects="proxy", **kw)


@pytest.fixture
def env():
    e = _make()
    yield e
    e.close()


@pytest.mark.parametrize("obs_mode", ["maps", "rgbd", "state"])
def test_gymnasium_env_checker_passes(obs_mode):
    from gymnasium.utils.env_checker import check_env

    e = _make(obs_mode=obs_mode, full_info=False)
    try:
        check_env(e.unwrapped)
    finally:
        e.close()


def test_maps_are_block_maxima_of_the_full_maps_and_no_ground_truth(env):
    obs, info = env.reset(seed=1)
    look = env.unwrapped._look
    assert set(obs) == {"height", "uncertainty"} and obs["uncertainty"].shape == (50, 75)
    assert env.observation_space.contains(obs)
    full = np.clip(look.uncertainty.total, 0, 100).astype(np.float32)
    assert obs["uncertainty"].max() == full.max() > 0  # a peak survives the 10x10 blocks
    assert obs["uncertainty"][3, 7] == full[30:40, 70:80].max()
    assert info["ground_truth"] == {"cracker_box": 1, "foam_brick": 1, "tomato_soup_can": 1}
    assert info["counts"] == info["perception"].counts


def test_rgbd_and_state_observations():
    e = _make(obs_mode="rgbd", view_shape=(36, 48), full_info=False)
    try:
        obs, _ = e.reset(seed=1)
        assert set(obs) == {"overhead_rgb", "overhead_depth", "side1_rgb", "side1_depth"}
        assert obs["overhead_rgb"].shape == (36, 48, 3) and obs["overhead_rgb"].dtype == np.uint8
        assert obs["side1_depth"].shape == (36, 48) and obs["side1_depth"].max() > 0
        assert "overhead_seg" not in obs  # the ground-truth ids never reach an observation
        assert e.observation_space.contains(obs)
    finally:
        e.close()
    e = _make(obs_mode="state", full_info=True)
    try:
        obs, info = e.reset(seed=1)
        from smartx.envs.push_explore import STATE_EXTRA, state_classes

        names = state_classes()
        vec = obs["state"]
        assert vec.shape == (len(names) + len(STATE_EXTRA),) and e.observation_space.contains(obs)
        assert {n: int(vec[i]) for i, n in enumerate(names) if vec[i]} == info["counts"]
        assert vec[len(names)] == 0 and math.isclose(vec[-2], info["max_uncertainty"], rel_tol=1e-6)
    finally:
        e.close()


def test_bad_options_are_one_line():
    with pytest.raises(SmartxError, match="unknown obs_mode"):
        _make(obs_mode="pixels")
    with pytest.raises(SmartxError, match="map_shape .* must divide the 500x750 grid"):
        _make(map_shape=(64, 64))
    with pytest.raises(SmartxError, match="view_shape must be two positive integers"):
        _make(view_shape=(0, 5))


def test_info_is_flat_numbers_and_the_time_limit_is_registered():
    assert gym.spec(ENV_ID).max_episode_steps == 20
    e = _make(full_info=False)
    try:
        _, info = e.reset(seed=1)
        assert info["pushes_made"] == 0 and not info["pushed"] and info["true_objects"] == 3
        assert all(isinstance(v, int | float | bool) for v in info.values())
        assert "perception" not in info and "ground_truth" not in info
    finally:
        e.close()


def test_make_vec_stacks_info_when_one_env_pushes_and_the_other_does_not():
    """The crash of issue 47: gymnasium's _add_info met None in one env, a dict in the other."""
    envs = gym.make_vec(
        ENV_ID, num_envs=2, vectorization_mode="sync", scene=SPEC, config=CONFIG, objects="proxy"
    )
    try:
        obs, info = envs.reset(seed=4)
        assert obs["uncertainty"].shape == (2, 50, 75)
        off = action_of(Push((0.0, 0.42), math.pi / 2, 0.3))  # ends off the table: refused
        actions = np.stack([action_of(Push((-0.2, 0.0), 0.0, 0.1)), off])
        obs, reward, terminated, truncated, info = envs.step(actions)
        assert list(info["pushed"]) == [True, False] and list(info["refused"]) == [0, 1]
        assert info["pushes_made"].tolist() == [1, 0] and reward[1] == 0.0
    finally:
        envs.close()


def test_render_and_record_video(tmp_path):
    pytest.importorskip("moviepy")
    from gymnasium.wrappers import RecordVideo

    e = RecordVideo(
        _make(render_mode="rgb_array", full_info=False),
        str(tmp_path / "videos"),
        episode_trigger=lambda i: True,
    )
    try:
        e.reset(seed=2)
        frame = e.render()
        assert frame.ndim == 3 and frame.dtype == np.uint8 and frame.shape[2] == 3
        e.step(action_of(Push((0.0, 0.42), math.pi / 2, 0.3)))  # refused: drawn red
        assert e.render().shape == frame.shape  # one size every step: what video writers take
        e.step(action_of(Push((-0.2, 0.0), 0.0, 0.1)))
        e.step(action_of(None))
    finally:
        e.close()
    videos = list((tmp_path / "videos").glob("*.mp4"))
    assert len(videos) == 1 and videos[0].stat().st_size > 1000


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


def test_the_example_policy_reads_maps_of_any_shape():
    from smartx.envs.examples import through_peak
    from smartx.envs.push_explore import _block_max

    u = np.zeros((500, 750), np.float32)
    u[123, 456] = 5.0  # x = -0.75 + 456.5 * 0.002 = 0.163, y = 0.5 - 123.5 * 0.002 = 0.253
    full = push_of(through_peak({"uncertainty": u}, {}))
    small = push_of(through_peak({"uncertainty": _block_max(u, (50, 75))}, {}))
    assert full is not None and small is not None
    assert np.allclose(
        np.array(full.start) + 0.05 * np.array([math.cos(full.angle), math.sin(full.angle)]),
        (0.163, 0.253),
        atol=1e-6,
    )
    assert np.allclose(small.start, full.start, atol=0.015)  # the 2 cm block's centre, not the cell's
