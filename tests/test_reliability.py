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
