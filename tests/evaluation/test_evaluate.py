"""Sweeps: resume after an interruption, matched budgets, the Ray executor."""

import importlib.util

import pytest
from support import two_easy_scenes

from smartx.episode.loop import EpisodeConfig
from smartx.evaluation.sweep import SweepPlan, read_records, run_sweep


@pytest.fixture(autouse=True)
def proxies(monkeypatch):
    monkeypatch.delenv("SMARTX_YCB_ROOT", raising=False)


BASE = EpisodeConfig(segmenter="oracle", max_steps=1, pictures=False)


class Stop(Exception):
    pass


def test_interrupted_sweep_resumes_and_records_each_episode_once(tmp_path):
    scenes = two_easy_scenes(tmp_path / "scenes")
    plan = SweepPlan(strategies=("none", "random"), thresholds=(0.6,), budgets=(1,))
    seen = []

    def stop_after_two(rec):
        if rec is not None:
            seen.append(rec)
        if len(seen) == 2:
            raise Stop  # like Ctrl-C between two episodes

    with pytest.raises(Stop):
        run_sweep(scenes, tmp_path / "out", plan, BASE, None, on_done=stop_after_two, objects="proxy")
    assert len(read_records(tmp_path / "out" / "results.jsonl")) == 2
    records = run_sweep(scenes, tmp_path / "out", plan, BASE, None, objects="proxy")
    keys = [r["key"] for r in records]
    assert len(keys) == 4 and len(set(keys)) == 4  # 2 scenes x (none, random@budget=1)
    assert all(r["status"] == "ok" for r in records)
    assert {r["motions"] for r in records if r["strategy"] == "random"} == {1}
    # every step is on record, so the anytime curves can score any prefix
    assert all(len(r["step_counts"]) == len(r["step_truth"]) == r["motions"] + 1 for r in records)
    assert all(
        r["step_counts"][-1] == r["final_counts"] and r["step_truth"][-1] == r["ground_truth"]
        for r in records
    )
    assert all(r["scene_sha256"] and r["config"]["seed"] == r["seed"] for r in records)


def test_another_config_is_refused_in_the_same_folder(tmp_path):
    from smartx.core.errors import SmartxError

    scenes = two_easy_scenes(tmp_path / "scenes")
    plan = SweepPlan(strategies=("none",))
    run_sweep(scenes, tmp_path / "out", plan, BASE, None, objects="proxy")
    from dataclasses import replace

    with pytest.raises(SmartxError, match="another config"):
        run_sweep(scenes, tmp_path / "out", plan, replace(BASE, lam=0.3), None, objects="proxy")


def test_the_sweep_file_and_resolved_options_are_kept_beside_the_results(tmp_path):
    import json
    from dataclasses import replace

    from smartx.core.errors import SmartxError
    from smartx.evaluation.config import SweepOptions, config_files

    scenes = two_easy_scenes(tmp_path / "scenes")
    out = tmp_path / "out"
    options = SweepOptions(scenes=scenes, strategies=("none",), cameras=(1,), max_steps=1, out=out)
    text = 'strategies = ["none"]\ncameras = [1]\n'
    plan = SweepPlan(strategies=("none",), cameras=(1,))
    run_sweep(scenes, out, plan, BASE, None, objects="proxy", files=config_files(options, text))
    assert (out / "sweep.toml").read_text() == text
    resolved = json.loads((out / "config.json").read_text())
    assert resolved["cameras"] == [1] and resolved["scenes"] == str(scenes) and resolved["schema"] == 1
    # a resumed run under another resolved config is refused and leaves both files as they were
    other = config_files(replace(options, max_steps=2), None)
    with pytest.raises(SmartxError, match="another config"):
        run_sweep(scenes, out, plan, replace(BASE, max_steps=2), None, objects="proxy", files=other)
    assert json.loads((out / "config.json").read_text()) == resolved


def test_bad_scene_files_are_all_named_before_anything_runs(tmp_path):
    from smartx.core.errors import SmartxError

    scenes = two_easy_scenes(tmp_path / "scenes")
    (scenes / "scene_0002.json").write_text("{broken")
    (scenes / "scene_0003.json").write_bytes(b"\x89PNG\r\n\x1a\n\x00\xff")
    with pytest.raises(SmartxError) as err:
        run_sweep(scenes, tmp_path / "out", SweepPlan(strategies=("none",)), BASE, None, objects="proxy")
    assert "2 of 4 scene files are invalid" in str(err.value)
    assert "scene_0002.json: not valid JSON" in str(err.value) and "scene_0003.json" in str(err.value)
    assert not (tmp_path / "out").exists()


@pytest.mark.skipif(
    importlib.util.find_spec("ray") is None, reason="Ray not installed (pip install 'smartx[ray]')"
)
def test_ray_executor_gives_the_same_records_as_local(tmp_path):
    import ray

    scenes = two_easy_scenes(tmp_path / "scenes")
    plan = SweepPlan(strategies=("none", "random"), budgets=(1,))
    local = run_sweep(scenes, tmp_path / "local", plan, BASE, None, objects="proxy")
    ray.init(num_cpus=1, include_dashboard=False, log_to_driver=False, address="local")
    try:
        remote = run_sweep(scenes, tmp_path / "ray", plan, BASE, None, executor="ray", objects="proxy")
    finally:
        ray.shutdown()
    strip = lambda recs: sorted((r["key"], r["tp"], r["fp"], r["fn"], r["motions"], r["seed"]) for r in recs)
    assert strip(local) == strip(remote)


def test_records_name_the_machine_and_another_machine_does_not_resume_into_them(tmp_path, monkeypatch):
    import json

    from smartx.core.errors import SmartxError
    from smartx.core.host import host
    from smartx.evaluation import sweep as evaluate

    scenes = two_easy_scenes(tmp_path / "scenes")
    plan = SweepPlan(strategies=("none",))
    records = run_sweep(scenes, tmp_path / "out", plan, BASE, None, objects="proxy")
    assert all(r["host"] == host() for r in records)
    assert json.loads((tmp_path / "out" / "sweep.json").read_text())["host"] == host()
    monkeypatch.setattr(evaluate, "host", lambda: {**host(), "cpu": "another CPU"})
    with pytest.raises(SmartxError, match="kind of machine"):
        run_sweep(scenes, tmp_path / "out", plan, BASE, None, objects="proxy")


def test_compare_runs_pairs_two_runs_scene_by_scene(tmp_path, capsys, monkeypatch):
    """scripts/compare_runs.py: run B's F1 minus run A's, per strategy, paired by scene."""
    import json
    import sys
    from pathlib import Path

    def write(name, fns):
        recs = [
            {
                "key": f"{i}",
                "strategy": "random",
                "setting": "budget=8",
                "status": "ok",
                "scene_sha256": f"s{i}",
                "level": "hard",
                "tp": 9,
                "fp": 0,
                "fn": fn,
            }
            for i, fn in enumerate(fns)
        ]
        path = tmp_path / f"{name}.jsonl"
        path.write_text("".join(json.dumps(r) + "\n" for r in recs))
        return str(path)

    a, b = write("a", [1, 1, 1]), write("b", [0, 0, 1])  # B finds two more objects
    spec = importlib.util.spec_from_file_location(
        "compare_runs", Path(__file__).parents[2] / "research" / "compare_runs.py"
    )
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    monkeypatch.setattr(sys, "argv", ["compare_runs.py", a, b])
    mod.main()
    out = capsys.readouterr().out
    # summed counts: A 27 TP, 3 FN -> F1 54/57; B 27 TP, 1 FN -> 54/55
    assert "random budget=8, whole episodes: B - A +3.4 F1 points" in out and "over 3 scenes" in out
