"""End to end on the proxy object set with the oracle segmenter (seconds)."""

import json

import pytest

from smartx.catalogue.classes import resolve_catalogue
from smartx.core.errors import SmartxError
from smartx.episode.loop import EpisodeConfig, run_episode
from smartx.sim.scene import ObjectSpec, SceneSpec

SPEC = SceneSpec(
    objects=(
        ObjectSpec("cracker_box", (0.0, 0.0, 0.036), (0.7071068, 0.0, 0.0, 0.7071068)),
        ObjectSpec("tomato_soup_can", (0.06, 0.07, 0.051), (0.0, 0.0, 0.0, 1.0)),
        ObjectSpec("tomato_soup_can", (-0.09, 0.05, 0.051), (0.0, 0.0, 0.0, 1.0)),
        ObjectSpec("foam_brick", (0.05, -0.1, 0.026), (0.0, 0.0, 0.0, 1.0)),
    ),
    level="custom",
)


@pytest.fixture
def proxies():
    return resolve_catalogue(None, "proxy")


def test_episode_writes_a_complete_record_and_pictures(tmp_path, proxies):
    cfg = EpisodeConfig(strategy="smart", threshold=0.05, max_steps=2, segmenter="oracle", seed=3)
    ep = run_episode(SPEC, cfg, out=tmp_path, catalogue=proxies)
    on_disk = json.loads((tmp_path / "episode.json").read_text())
    assert on_disk["final_counts"] == ep["final_counts"]
    assert on_disk["ground_truth"] == {"cracker_box": 1, "foam_brick": 1, "tomato_soup_can": 2}
    assert on_disk["segmenter"]["name"] == "oracle" and on_disk["segmenter"]["uses_ground_truth"]
    assert on_disk["config"]["seed"] == 3 and on_disk["backend"] == "pybullet" and on_disk["renderer"]
    steps = on_disk["steps"]
    assert len(steps) == 3 and on_disk["pushes"] == 2  # the threshold is never reached: the step cap stops it
    assert steps[-1]["push"] is None and all(s["push"] for s in steps[:-1])
    for s in steps:
        assert {"render", "segment", "lift_merge", "uncertainty", "decide", "push_settle"} <= set(
            s["timings"]
        )
        assert s["max_uncertainty"] >= 0 and (tmp_path / s["picture"]).stat().st_size > 10_000
    assert ep["score"]["f1"] > 0.5  # the oracle sees four well-separated objects


def test_none_strategy_observes_once(proxies):
    ep = run_episode(
        SPEC, EpisodeConfig(strategy="none", segmenter="oracle", pictures=False), catalogue=proxies
    )
    assert ep["pushes"] == 0 and len(ep["steps"]) == 1


def test_same_seed_same_episode(proxies):
    cfg = EpisodeConfig(strategy="random", budget=1, segmenter="oracle", seed=11, pictures=False)
    a, b = (run_episode(SPEC, cfg, catalogue=proxies) for _ in range(2))
    assert [s["push"] for s in a["steps"]] == [s["push"] for s in b["steps"]]
    assert a["final_counts"] == b["final_counts"]


@pytest.mark.parametrize("kwargs", [{"threshold": -1.0}, {"max_steps": -2}, {"budget": -1}])
def test_bad_episode_settings(kwargs):
    with pytest.raises(SmartxError):
        EpisodeConfig(**kwargs)


def _run(args, tmp_path):
    import sys

    from smartx.cli.main import main

    old = sys.argv
    try:
        sys.argv = ["smartx", *args]
        with pytest.raises(SystemExit) as e:
            main()
    finally:
        sys.argv = old
    return e.value.code


@pytest.mark.parametrize(
    "args, message",
    [
        (["explore", "missing.json"], "does not exist"),
        (["explore", "{scene}", "--strategy", "clever"], "unknown strategy"),
        (["explore", "{scene}", "--segmenter", "psychic"], "unknown segmenter"),
        (["explore", "{scene}", "--threshold", "-1"], "--threshold"),
        (["explore", "{newer}"], "newer than this smartx"),
        (["generate-scenes", "--level", "extreme", "--out", "{out}"], "--level"),
        (["generate-scenes", "--count", "-3", "--out", "{out}"], "--count"),
        (["generate-scenes", "--backend", "gazebo", "--out", "{out}"], "unknown backend"),
        (["render", "{bad}", "--out", "{out}"], "not valid JSON"),
        (["evaluate", "--scenes", "{empty}", "--out", "{out}"], "holds no scene files"),
        (
            ["evaluate", "--scenes", "{dir}", "--strategies", "smart,clever", "--out", "{out}"],
            "unknown strategies",
        ),
    ],
)
def test_bad_cli_input_is_one_line_and_exit_2(args, message, tmp_path, capsys, monkeypatch):
    monkeypatch.delenv("SMARTX_YCB_ROOT", raising=False)
    (tmp_path / "scene.json").write_text(SPEC.to_json())
    (tmp_path / "newer.json").write_text(SPEC.to_json().replace('"schema_version": 1', '"schema_version": 9'))
    (tmp_path / "bad.json").write_text("{oops")
    (tmp_path / "empty").mkdir()
    (tmp_path / "dir").mkdir()
    (tmp_path / "dir" / "scene.json").write_text(SPEC.to_json())
    subs = {
        "{scene}": tmp_path / "scene.json",
        "{newer}": tmp_path / "newer.json",
        "{bad}": tmp_path / "bad.json",
        "{out}": tmp_path / "out",
        "{empty}": tmp_path / "empty",
        "{dir}": tmp_path / "dir",
    }
    args = [str(subs.get(a, a)) for a in args]
    monkeypatch.chdir(tmp_path)
    assert _run(args, tmp_path) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("error:") and message in err and len(err.splitlines()) == 1
    assert not (tmp_path / "out").exists() or not any((tmp_path / "out").rglob("*.json*"))


def test_an_oracle_episode_runs_end_to_end_on_mujoco(tmp_path, proxies):
    cfg = EpisodeConfig(
        strategy="smart", threshold=0.05, max_steps=1, segmenter="oracle", backend="mujoco", seed=1
    )
    ep = run_episode(SPEC, cfg, out=tmp_path, catalogue=proxies)
    assert ep["backend"] == "mujoco" and ep["renderer"] in ("egl", "osmesa")
    assert ep["pushes"] == 1 and len(ep["steps"]) == 2
    assert ep["ground_truth"] == {"cracker_box": 1, "foam_brick": 1, "tomato_soup_can": 2}
    assert ep["score"]["f1"] > 0.5 and (tmp_path / "step_01.png").exists()


def test_auto_segmenter_falls_back_to_the_oracle_for_proxies_and_says_so(proxies):
    ep = run_episode(
        SPEC, EpisodeConfig(strategy="none", segmenter="auto", pictures=False), catalogue=proxies
    )
    assert ep["segmenter"]["name"] == "oracle" and "proxy" in ep["segmenter"]["chosen_by"]
