"""Issue #16: what happens around the value checks — usage errors, crashes, results that
must never be mixed, lost or duplicated, interrupted and concurrent sweeps, paths."""

import json
import os
import subprocess
import sys

import pytest

from smartx.scene import ObjectSpec, SceneSpec


def smartx(*args, cwd=None, env=None):
    full = {k: v for k, v in os.environ.items() if k != "SMARTX_YCB_ROOT"}  # proxies: fast, no meshes
    full.update(env or {})
    return subprocess.run([sys.executable, "-m", "smartx.cli", *args], capture_output=True, text=True, cwd=cwd, env=full)


def one_object_scene(path, x=0.0, level="easy", seed=0):
    spec = SceneSpec(objects=(ObjectSpec("mug", (x, 0.0, 0.041), (0.0, 0.0, 0.0, 1.0)),), level=level, seed=seed)
    path.write_text(spec.to_json())
    return path


def assert_no_traceback(res):
    assert "Traceback" not in res.stderr and "Traceback" not in res.stdout, res.stderr


# ---- 1. usage errors and crashes ------------------------------------------------------


@pytest.mark.parametrize(
    "args, says",
    [
        (("explore", "{scene}", "--max-steps", "abc"), "Usage:"),
        (("explore", "{scene}", "--no-such-flag"), "Usage:"),
        (("explore",), "Usage:"),
        (("evaluate", "--workers", "two"), "Usage:"),
        (("generate-scenes", "--count"), "requires an argument"),  # typer shows no usage line here
    ],
)
def test_usage_errors_print_the_usage_and_exit_2(tmp_path, args, says):
    scene = one_object_scene(tmp_path / "s.json")
    res = smartx(*(a.format(scene=scene) for a in args), cwd=tmp_path)
    assert res.returncode == 2, res.stderr
    assert_no_traceback(res)
    assert says in res.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.json"]  # nothing written


def test_an_unreadable_scene_file_is_a_one_line_error(tmp_path):
    folder = tmp_path / "a_folder.json"
    folder.mkdir()
    res = smartx("explore", str(folder), "--out", str(tmp_path / "run"))
    assert res.returncode == 2 and res.stderr.startswith("error: ") and res.stderr.count("\n") == 1, res.stderr
    assert not (tmp_path / "run").exists()


def test_an_unexpected_exception_is_one_line_and_its_traceback_is_saved(tmp_path, monkeypatch, capsys):
    from smartx import cli

    def boom(*a, **k):
        raise RuntimeError("something nobody expected")

    monkeypatch.setattr(cli, "app", boom)
    import tempfile

    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))
    with pytest.raises(SystemExit) as exit_:
        cli.main()
    err = capsys.readouterr().err
    assert exit_.value.code == 1
    assert err.startswith("internal error: RuntimeError: something nobody expected") and err.count("\n") == 1, err
    saved = err.split("traceback saved to ")[1].split(";")[0]
    assert "Traceback" in open(saved).read() and "boom" in open(saved).read()


# ---- in-process helpers for sweeps ------------------------------------------------------


@pytest.fixture(autouse=True)
def _proxies(monkeypatch):
    monkeypatch.delenv("SMARTX_YCB_ROOT", raising=False)


def scenes_folder(folder, n=2):
    folder.mkdir()
    for i in range(n):
        one_object_scene(folder / f"scene_{i:04d}.json", x=0.1 * i, seed=i)
    return folder


def sweep(scenes, out, seed=0, max_steps=1, strategies=("none", "random"), **kw):
    from smartx.episode import EpisodeConfig
    from smartx.evaluate import SweepPlan, run_sweep

    base = EpisodeConfig(segmenter="oracle", max_steps=max_steps, pictures=False, seed=seed)
    plan = SweepPlan(strategies=strategies, cameras=(1,), budgets=(1,))
    return run_sweep(scenes, out, plan, base, None, objects="proxy", **kw)


def run_main(monkeypatch, *args):
    """``smartx ARGS`` in this process: (exit code, stdout, stderr)."""
    import contextlib
    import io
    import signal

    from smartx import cli

    monkeypatch.setattr(sys, "argv", ["smartx", *args])
    out, err = io.StringIO(), io.StringIO()
    old = signal.getsignal(signal.SIGTERM)
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            try:
                cli.main()
                code = 0
            except SystemExit as e:
                code = e.code
    finally:
        signal.signal(signal.SIGTERM, old)
    return code, out.getvalue(), err.getvalue()


# ---- 2. results are never reused under another config ----------------------------------


def test_another_seed_is_refused_not_reported_as_this_one(tmp_path):
    from smartx.errors import SmartxError
    from smartx.results import read_records

    scenes = scenes_folder(tmp_path / "scenes")
    first = sweep(scenes, tmp_path / "ev", seed=0)
    assert len(first) == 4
    with pytest.raises(SmartxError, match="another config"):
        sweep(scenes, tmp_path / "ev", seed=5)
    (tmp_path / "ev" / "sweep.json").unlink()  # the records themselves say which config made them
    with pytest.raises(SmartxError, match="another config"):
        sweep(scenes, tmp_path / "ev", seed=5)
    with pytest.raises(SmartxError, match="another config"):
        sweep(scenes, tmp_path / "ev", seed=0, max_steps=2)
    assert len(read_records(tmp_path / "ev" / "results.jsonl")) == 4  # refusals wrote nothing

    mixed = sweep(scenes, tmp_path / "ev", seed=5, allow_mixed=True)  # runs its own episodes
    assert len(mixed) == 4 and {r["key"] for r in mixed}.isdisjoint({r["key"] for r in first})
    assert len(read_records(tmp_path / "ev" / "results.jsonl")) == 8
    again = sweep(scenes, tmp_path / "ev", seed=0, allow_mixed=True)  # nothing to run: seed 0's own records
    assert sorted(r["key"] for r in again) == sorted(r["key"] for r in first)
    assert len(read_records(tmp_path / "ev" / "results.jsonl")) == 8


def test_the_key_holds_everything_that_changes_an_episode():
    from dataclasses import replace

    from smartx.episode import EpisodeConfig
    from smartx.evaluate import SceneRef, Stamp, make_jobs

    ref = [SceneRef("s.json", "abc", "easy")]
    base = EpisodeConfig(segmenter="oracle", max_steps=1)
    key = lambda cfg, stamp=Stamp("proxy", None, "f"): make_jobs(ref, ["smart"], [(0.6, 5, None)], cfg, None, "proxy", stamp)[0].key
    variants = [replace(base, seed=1), replace(base, max_steps=2), replace(base, lam=0.2), replace(base, backend="mujoco"), replace(base, segmenter="unet")]
    keys = {key(base), key(base, Stamp("ycb", None, "f")), key(base, Stamp("proxy", "model2", "f"))} | {key(v) for v in variants}
    assert len(keys) == 3 + len(variants)
    assert key(replace(base, pictures=True)) == key(base)  # pictures are not part of an evaluation episode
    # `none` does not read the threshold: one episode per scene, whatever the thresholds
    none = make_jobs(ref, ["none"], [(0.6, 5, None), (1.8, 5, None), (2.0, 3, None)], base, None, "proxy", Stamp("proxy", None, "f"))
    assert sorted(j.setting for j in none) == ["-", "cameras=3"]


# ---- 3. failures are not hidden ---------------------------------------------------------


def test_a_failed_episode_keeps_its_traceback_and_runs_again_on_rerun(tmp_path, monkeypatch):
    import smartx.episode

    scenes = scenes_folder(tmp_path / "scenes")
    real = smartx.episode.run_episode

    def flaky(spec, config, **kw):
        if config.strategy == "random" and spec.objects[0].position[0] == 0.0:
            raise RuntimeError("simulated crash")
        return real(spec, config, **kw)

    monkeypatch.setattr(smartx.episode, "run_episode", flaky)
    records = sweep(scenes, tmp_path / "ev")
    failed = [r for r in records if r["status"] == "failed"]
    assert len(failed) == 1 and "simulated crash" in failed[0]["error"]
    assert "Traceback" in failed[0]["traceback"] and "flaky" in failed[0]["traceback"]

    monkeypatch.setattr(smartx.episode, "run_episode", real)  # the cause fixed
    ran = []
    records = sweep(scenes, tmp_path / "ev", on_done=lambda r: ran.append(r))
    assert [r["status"] for r in ran if r is not None] == ["ok"]  # only the failed one ran again
    assert len(records) == 4 and all(r["status"] == "ok" for r in records)


@pytest.mark.parametrize(
    "option, says",
    [
        (("--backend", "foo"), "unknown backend 'foo'"),
        (("--segmenter", "unet", "--model", "{notes}"), "notes.txt"),
        (("--renderer", "foo"), "renderer"),
        (("--seed", "-1"), "--seed must be in"),
        (("--strategies", "none,bogus"), "unknown strategies: bogus"),
    ],
)
def test_a_wrong_config_is_one_error_before_anything_is_written(tmp_path, monkeypatch, option, says):
    scenes = scenes_folder(tmp_path / "scenes")
    (tmp_path / "notes.txt").write_text("not a checkpoint\n")
    option = tuple(o.format(notes=tmp_path / "notes.txt") for o in option)
    args = ("evaluate", "--scenes", str(scenes), "--strategies", "none", "--max-steps", "1", "--segmenter", "oracle", "--objects", "proxy", "--out", str(tmp_path / "ev"), *option)
    code, out, err = run_main(monkeypatch, *args)
    assert code == 2, err
    assert err.startswith("error: ") and says in err and "Traceback" not in err, err
    assert not (tmp_path / "ev").exists()


def test_evaluate_exits_1_when_an_episode_failed(tmp_path, monkeypatch):
    import smartx.episode

    scenes = scenes_folder(tmp_path / "scenes", n=1)

    def broken(spec, config, **kw):
        raise RuntimeError("simulated crash")

    monkeypatch.setattr(smartx.episode, "run_episode", broken)
    args = ("evaluate", "--scenes", str(scenes), "--strategies", "none", "--cameras", "1", "--max-steps", "1", "--segmenter", "oracle", "--objects", "proxy", "--out", str(tmp_path / "ev"))
    code, out, err = run_main(monkeypatch, *args)
    assert code == 1
    assert "1 episodes failed" in out and "simulated crash" in out and "rerun" in out
