"""What happens around the value checks — usage errors, crashes, results that
must never be mixed, lost or duplicated, interrupted and concurrent sweeps, paths."""

import json
import os
import subprocess
import sys

import pytest
from support import one_object_scene, run_main


def smartx(*args, cwd=None, env=None):
    full = {k: v for k, v in os.environ.items() if k != "SMARTX_YCB_ROOT"}  # proxies: fast, no meshes
    full.update(env or {})
    return subprocess.run(
        [sys.executable, "-m", "smartx.cli", *args], capture_output=True, text=True, cwd=cwd, env=full
    )


def assert_no_traceback(res):
    assert "Traceback" not in res.stderr and "Traceback" not in res.stdout, res.stderr


# ---- 1. usage errors and crashes ------------------------------------------------------


@pytest.mark.parametrize(
    "args, says",
    [
        (("explore", "{scene}", "--max-steps", "abc"), "'--max-steps'"),
        (("explore", "{scene}", "--no-such-flag"), "No such option: --no-such-flag"),
        (("explore",), "Missing argument 'scene_file'"),
        (("evaluate", "--workers", "two"), "'--workers'"),
        (("generate-scenes", "--count"), "requires an argument"),
        (
            ("generate-scenes", "--level", "medium"),
            "'medium' is not one of 'easy', 'normal', 'hard', 'challenging'",
        ),
        (("render", "{scene}", "--cameras", "9"), "'--cameras'"),
    ],
)
def test_usage_errors_are_one_line_and_exit_2(tmp_path, args, says):
    scene = one_object_scene(tmp_path / "s.json")
    res = smartx(*(a.format(scene=scene) for a in args), cwd=tmp_path)
    assert res.returncode == 2, res.stderr
    assert_no_traceback(res)
    assert res.stderr.startswith("error: ") and res.stderr.count("\n") == 1 and says in res.stderr, res.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.json"]  # nothing written


def test_a_negative_stop_changes_is_a_one_line_error_naming_it(tmp_path):
    scene = one_object_scene(tmp_path / "s.json")
    res = smartx("explore", str(scene), "--stop-changes", "-1", "--out", str(tmp_path / "run"))
    assert (
        res.returncode == 2 and res.stderr.startswith("error: --stop-changes") and res.stderr.count("\n") == 1
    ), res.stderr
    assert not (tmp_path / "run").exists()


def test_an_unreadable_scene_file_is_a_one_line_error(tmp_path):
    folder = tmp_path / "a_folder.json"
    folder.mkdir()
    res = smartx("explore", str(folder), "--out", str(tmp_path / "run"))
    assert res.returncode == 2 and res.stderr.startswith("error: ") and res.stderr.count("\n") == 1, (
        res.stderr
    )
    assert not (tmp_path / "run").exists()


def test_an_unexpected_exception_is_one_line_and_its_traceback_is_saved(tmp_path, monkeypatch, capsys):
    from smartx.cli import main as cli

    def boom(*a, **k):
        raise RuntimeError("something nobody expected")

    monkeypatch.setattr(cli, "app", boom)
    import tempfile

    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))
    with pytest.raises(SystemExit) as exit_:
        cli.main()
    err = capsys.readouterr().err
    assert exit_.value.code == 1
    assert (
        err.startswith("internal error: RuntimeError: something nobody expected") and err.count("\n") == 1
    ), err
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
    from smartx.episode.loop import EpisodeConfig
    from smartx.evaluation.sweep import SweepPlan, run_sweep

    base = EpisodeConfig(segmenter="oracle", max_steps=max_steps, pictures=False, seed=seed)
    plan = SweepPlan(strategies=strategies, cameras=(1,), budgets=(1,))
    return run_sweep(scenes, out, plan, base, None, objects="proxy", **kw)


# ---- 2. results are never reused under another config ----------------------------------


def test_another_seed_is_refused_not_reported_as_this_one(tmp_path):
    from smartx.core.errors import SmartxError
    from smartx.evaluation.results import read_records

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

    from smartx.episode.loop import EpisodeConfig
    from smartx.evaluation.sweep import SceneRef, Stamp, make_jobs

    ref = [SceneRef("s.json", "abc", "easy")]
    base = EpisodeConfig(segmenter="oracle", max_steps=1)
    key = lambda cfg, stamp=Stamp("proxy", None, "f"): (
        make_jobs(ref, ["smart"], [(0.6, 5, None)], cfg, None, "proxy", stamp)[0].key
    )
    variants = [
        replace(base, seed=1),
        replace(base, max_steps=2),
        replace(base, lam=0.2),
        replace(base, backend="mujoco"),
        replace(base, segmenter="unet"),
    ]
    keys = {key(base), key(base, Stamp("ycb", None, "f")), key(base, Stamp("proxy", "model2", "f"))} | {
        key(v) for v in variants
    }
    assert len(keys) == 3 + len(variants)
    assert key(replace(base, pictures=True)) == key(base)  # pictures are not part of an evaluation episode
    # `none` does not read the threshold: one episode per scene, whatever the thresholds
    none = make_jobs(
        ref,
        ["none"],
        [(0.6, 5, None), (1.8, 5, None), (2.0, 3, None)],
        base,
        None,
        "proxy",
        Stamp("proxy", None, "f"),
    )
    assert sorted(j.setting for j in none) == ["-", "cameras=3"]


# ---- 3. failures are not hidden ---------------------------------------------------------


def test_a_failed_episode_keeps_its_traceback_and_runs_again_on_rerun(tmp_path, monkeypatch):
    import smartx.episode.loop

    scenes = scenes_folder(tmp_path / "scenes")
    real = smartx.episode.loop.run_episode

    def flaky(spec, config, **kw):
        if config.strategy == "random" and spec.objects[0].position[0] == 0.0:
            raise RuntimeError("simulated crash")
        return real(spec, config, **kw)

    monkeypatch.setattr(smartx.episode.loop, "run_episode", flaky)
    records = sweep(scenes, tmp_path / "ev")
    failed = [r for r in records if r["status"] == "failed"]
    assert len(failed) == 1 and "simulated crash" in failed[0]["error"]
    assert "Traceback" in failed[0]["traceback"] and "flaky" in failed[0]["traceback"]

    monkeypatch.setattr(smartx.episode.loop, "run_episode", real)  # the cause fixed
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
    args = (
        "evaluate",
        "--scenes",
        str(scenes),
        "--strategies",
        "none",
        "--max-steps",
        "1",
        "--segmenter",
        "oracle",
        "--objects",
        "proxy",
        "--out",
        str(tmp_path / "ev"),
        *option,
    )
    code, out, err = run_main(monkeypatch, *args)
    assert code == 2, err
    assert err.startswith("error: ") and says in err and "Traceback" not in err, err
    assert not (tmp_path / "ev").exists()


def test_evaluate_exits_1_when_an_episode_failed(tmp_path, monkeypatch):
    import smartx.episode.loop

    scenes = scenes_folder(tmp_path / "scenes", n=1)

    def broken(spec, config, **kw):
        raise RuntimeError("simulated crash")

    monkeypatch.setattr(smartx.episode.loop, "run_episode", broken)
    args = (
        "evaluate",
        "--scenes",
        str(scenes),
        "--strategies",
        "none",
        "--cameras",
        "1",
        "--max-steps",
        "1",
        "--segmenter",
        "oracle",
        "--objects",
        "proxy",
        "--out",
        str(tmp_path / "ev"),
    )
    code, out, err = run_main(monkeypatch, *args)
    assert code == 1
    assert "1 episodes failed" in out and "simulated crash" in out and "rerun" in out


# ---- 4. a torn last line ----------------------------------------------------------------


def test_a_torn_last_line_is_healed_before_the_next_record(tmp_path):
    from smartx.evaluation.results import read_records

    scenes = scenes_folder(tmp_path / "scenes")
    whole = sweep(scenes, tmp_path / "ev")
    results = tmp_path / "ev" / "results.jsonl"
    text = results.read_bytes()
    last = text.rstrip(b"\n").rfind(b"\n") + 1
    results.write_bytes(text[: last + (len(text) - last) // 2])  # killed mid-write
    again = sweep(scenes, tmp_path / "ev")
    lines = results.read_bytes().splitlines()
    assert all(json.loads(line) for line in lines) and results.read_bytes().endswith(b"\n")
    assert len(lines) == 4 and sorted(r["key"] for r in again) == sorted(r["key"] for r in whole)
    assert len(read_records(results)) == 4


def test_a_whole_last_record_without_its_newline_is_kept(tmp_path):
    from smartx.evaluation.results import append_record, heal_tail, read_records

    path = tmp_path / "results.jsonl"
    append_record(path, {"key": "a", "status": "ok"})
    path.write_bytes(path.read_bytes() + b'{"key": "b", "status": "ok"}')
    assert heal_tail(path) and not heal_tail(path)
    append_record(path, {"key": "c", "status": "ok"})
    assert [r["key"] for r in read_records(path)] == ["a", "b", "c"]


@pytest.mark.parametrize("umask", [0o022, 0o077])
def test_atomic_writes_get_the_mode_open_would_give_not_mkstemps(tmp_path, umask):
    from smartx.core.files import write_atomic

    old = os.umask(umask)
    try:
        write_atomic(tmp_path / "summary.md", "# results\n")
        (tmp_path / "plain.md").write_text("# results\n")
    finally:
        os.umask(old)
    assert (tmp_path / "summary.md").read_text() == "# results\n"
    assert (
        (tmp_path / "summary.md").stat().st_mode & 0o777
        == (tmp_path / "plain.md").stat().st_mode & 0o777
        == 0o666 & ~umask
    )


# ---- 5. one writer at a time; reports count each key once -------------------------------


def test_a_second_writer_is_refused_and_writes_nothing(tmp_path, monkeypatch):
    from smartx.evaluation.results import SweepLock

    scenes = scenes_folder(tmp_path / "scenes", n=1)
    (tmp_path / "ev").mkdir()
    with SweepLock(tmp_path / "ev"):  # another `smartx evaluate` holds the folder
        args = (
            "evaluate",
            "--scenes",
            str(scenes),
            "--strategies",
            "none",
            "--cameras",
            "1",
            "--max-steps",
            "1",
            "--segmenter",
            "oracle",
            "--objects",
            "proxy",
            "--out",
            str(tmp_path / "ev"),
        )
        code, out, err = run_main(monkeypatch, *args)
    assert code == 2 and "another smartx evaluate is writing to" in err, err
    assert list((tmp_path / "ev").iterdir()) == []
    code, out, err = run_main(monkeypatch, *args)  # the lock went with its holder
    assert code == 0, err


def test_duplicated_records_are_reported_once(tmp_path):
    from smartx.evaluation.results import read_records
    from smartx.evaluation.sweep import report_records

    scenes = scenes_folder(tmp_path / "scenes")
    records = sweep(scenes, tmp_path / "ev")
    results = tmp_path / "ev" / "results.jsonl"
    results.write_bytes(results.read_bytes() * 2)  # what two unlocked writers used to leave
    assert len(read_records(results)) == 8
    reported, meta = report_records(tmp_path / "ev")
    assert sorted(r["key"] for r in reported) == sorted(r["key"] for r in records)
    assert meta["fingerprint"] == records[0]["fingerprint"]


# ---- 6. Ctrl-C with workers -------------------------------------------------------------


def test_ctrl_c_with_two_workers_stops_cleanly_keeps_finished_records_and_says_how_to_resume(
    tmp_path, monkeypatch
):
    import smartx.evaluation.sweep
    from smartx.evaluation.results import read_records

    scenes = scenes_folder(tmp_path / "scenes")
    real = smartx.evaluation.sweep.append_record

    def then_ctrl_c(path, record):
        real(path, record)
        raise KeyboardInterrupt  # Ctrl-C right after the first episode is on record

    monkeypatch.setattr(smartx.evaluation.sweep, "append_record", then_ctrl_c)
    args = (
        "evaluate",
        "--scenes",
        str(scenes),
        "--strategies",
        "none,random",
        "--budgets",
        "1",
        "--cameras",
        "1",
        "--max-steps",
        "1",
        "--segmenter",
        "oracle",
        "--objects",
        "proxy",
        "--workers",
        "2",
        "--out",
        str(tmp_path / "ev"),
    )
    code, out, err = run_main(monkeypatch, *args)
    assert code == 130, err
    assert (
        "rerun the same command to resume" in err and "Traceback" not in err and "AttributeError" not in err
    ), err
    assert len(read_records(tmp_path / "ev" / "results.jsonl")) == 1
    monkeypatch.setattr(smartx.evaluation.sweep, "append_record", real)
    code, out, err = run_main(monkeypatch, *args)
    assert code == 0, err
    assert len(read_records(tmp_path / "ev" / "results.jsonl")) == 4


# ---- 8. paths ---------------------------------------------------------------------------


def _scene_cmds(tmp_path, out):
    scene = one_object_scene(tmp_path / "s.json")
    return [
        (
            "explore",
            str(scene),
            "--max-steps",
            "0",
            "--segmenter",
            "oracle",
            "--objects",
            "proxy",
            "--out",
            str(out),
        ),
        (
            "evaluate",
            "--scenes",
            str(tmp_path / "scenes"),
            "--strategies",
            "none",
            "--segmenter",
            "oracle",
            "--objects",
            "proxy",
            "--out",
            str(out),
        ),
        ("generate-scenes", "--level", "easy", "--count", "1", "--objects", "proxy", "--out", str(out)),
        ("render", str(scene), "--objects", "proxy", "--out", str(out)),
    ]


def _listing(root):
    return sorted(str(p.relative_to(root)) for p in root.rglob("*"))


@pytest.mark.parametrize(
    "case", ["out is a file", "out under a file", "read-only out", "cache is a file", "read-only cache"]
)
def test_bad_output_paths_are_one_line_errors_and_nothing_is_written(tmp_path, monkeypatch, case):
    scenes_folder(tmp_path / "scenes", n=1)
    (tmp_path / "afile").write_text("x")
    out = {"out is a file": tmp_path / "afile", "out under a file": tmp_path / "afile" / "sub"}.get(
        case, tmp_path / "out"
    )
    if case == "cache is a file":
        monkeypatch.setenv("SMARTX_CACHE", str(tmp_path / "afile"))
    readonly = {"read-only out": tmp_path / "ro", "read-only cache": tmp_path / "cache"}.get(case)
    if readonly is not None:  # chmod does not stop root: say the folder is read-only the way the kernel would
        readonly.mkdir()
        out = out if case == "read-only cache" else readonly / "out"
        if case == "read-only cache":
            monkeypatch.setenv("SMARTX_CACHE", str(readonly))
        real_access = os.access
        monkeypatch.setattr(
            os,
            "access",
            lambda p, mode, **kw: False if str(p).startswith(str(readonly)) else real_access(p, mode, **kw),
        )
    commands = _scene_cmds(tmp_path, out)
    before = _listing(tmp_path)
    for args in commands:
        code, stdout, err = run_main(monkeypatch, *args)
        assert code == 2, (args, err)
        assert (
            err.startswith("error: ") and err.count("\n") == 1 and ("--out" in err or "SMARTX_CACHE" in err)
        ), (args, err)
        assert _listing(tmp_path) == before, args


@pytest.mark.parametrize("command", ["explore", "generate-scenes", "evaluate", "demo"])
def test_a_negative_seed_is_refused(tmp_path, monkeypatch, command):
    scene = one_object_scene(tmp_path / "s.json")
    scenes_folder(tmp_path / "scenes", n=1)
    args = {
        "explore": ("explore", str(scene)),
        "generate-scenes": ("generate-scenes",),
        "evaluate": ("evaluate", "--scenes", str(tmp_path / "scenes")),
        "demo": ("demo",),
    }[command]
    before = _listing(tmp_path)
    code, out, err = run_main(
        monkeypatch, *args, "--seed", "-1", "--objects", "proxy", "--out", str(tmp_path / "out")
    )
    assert code == 2 and "--seed must be in" in err, err
    assert _listing(tmp_path) == before


def test_explore_with_an_unknown_backend_leaves_no_folder(tmp_path, monkeypatch):
    scene = one_object_scene(tmp_path / "s.json")
    code, out, err = run_main(
        monkeypatch,
        "explore",
        str(scene),
        "--backend",
        "foo",
        "--objects",
        "proxy",
        "--out",
        str(tmp_path / "run"),
    )
    assert code == 2 and "unknown backend 'foo'" in err
    assert not (tmp_path / "run").exists()
