"""The usual manners of a command line: --version, -q / -v, choices listed and completed,
one-line usage errors, a progress display, nothing on stdout but the command's output, a
clean exit on a second signal, and a report that says what a sweep lacks."""

import os
import signal
import subprocess
import sys
import time
import typing
from pathlib import Path

import pytest
from support import one_object_scene, run_main

from smartx.cli import options


def smartx(*args, env=None, cwd=None, timeout=300):
    return subprocess.run(
        [sys.executable, "-m", "smartx.cli", *args],
        capture_output=True,
        text=True,
        env=env,
        cwd=cwd,
        timeout=timeout,
    )


def test_the_choices_are_the_layers_own():
    from smartx.perception.recognition.fusion import FUSIONS
    from smartx.perception.recognition.looks import COMBINES
    from smartx.perception.segmentation.runtime import RUNTIMES
    from smartx.sim.config import IMAGE_SIZES
    from smartx.sim.generate import LEVELS
    from smartx.sim.pushing import ROBOTS
    from smartx_mujoco.gl import RENDERERS as MUJOCO_RENDERERS
    from smartx_pybullet.render import RENDERERS as PYBULLET_RENDERERS

    args = lambda t: set(typing.get_args(t))
    assert args(options.LevelName) == set(LEVELS)
    assert args(options.RobotName) == set(ROBOTS)
    assert args(options.ImageSizeName) == set(IMAGE_SIZES)
    assert args(options.RuntimeName) == set(RUNTIMES)
    assert args(options.FusionName) == set(FUSIONS)
    assert args(options.CombineName) == set(COMBINES)
    assert args(options.RendererName) == set(PYBULLET_RENDERERS) | set(MUJOCO_RENDERERS)


def test_help_lists_the_choices_and_the_shell_completes_them():
    out = smartx("generate-scenes", "--help", env={**os.environ, "COLUMNS": "200"}).stdout
    assert "easy|normal|hard|challenging" in out and "ycb|proxy" in out
    assert "1<=x<=5" in smartx("render", "--help", env={**os.environ, "COLUMNS": "200"}).stdout
    script = Path(sys.executable).with_name("smartx")  # completion is keyed by the program's name
    env = {**os.environ, "_SMARTX_COMPLETE": "complete_bash", "COMP_CWORD": "3"}
    level = subprocess.run(
        [str(script)],
        env={**env, "COMP_WORDS": "smartx generate-scenes --level "},
        capture_output=True,
        text=True,
    )
    assert level.stdout.split() == ["easy", "normal", "hard", "challenging"], level.stderr
    backend = subprocess.run(
        [str(script)],
        env={**env, "COMP_WORDS": "smartx generate-scenes --backend "},
        capture_output=True,
        text=True,
    )
    assert backend.stdout.split() == ["mujoco", "pybullet"], backend.stderr
    assert "--install-completion" in smartx("--help").stdout


def test_version_and_contradicting_verbosity(monkeypatch):
    from smartx.core.version import __version__

    assert run_main(monkeypatch, "--version")[:2] == (0, f"smartx {__version__}\n")
    code, _, err = run_main(monkeypatch, "-q", "-v", "assets", "check")
    assert code == 2 and err == "error: -q and -v contradict each other; give one\n"


@pytest.mark.slow
def test_quiet_is_silent_verbose_logs_the_steps_and_stdout_holds_no_gl_chatter(tmp_path):
    scene = one_object_scene(tmp_path / "s.json")
    base = ["explore", str(scene), "--objects", "proxy", "--segmenter", "oracle", "--max-steps", "1"]
    base += ["--cameras", "1", "--no-pictures"]
    quiet = smartx("-q", *base, "--out", str(tmp_path / "q"))
    assert quiet.returncode == 0 and quiet.stdout == "" and quiet.stderr == "", quiet.stderr
    assert (tmp_path / "q" / "episode.json").is_file()
    loud = smartx("-v", *base, "--out", str(tmp_path / "v"))
    assert loud.returncode == 0, loud.stderr
    assert "info: step 0: max U" in loud.stderr
    assert "ven =" not in loud.stdout and "Destroy EGL" not in loud.stdout  # the EGL plugin's lines
    assert "wrote" in loud.stdout and "predicted" in loud.stdout


@pytest.mark.slow
def test_a_second_signal_ends_the_shutdown_without_a_traceback(tmp_path):
    scenes = tmp_path / "scenes"
    scenes.mkdir()
    for i in range(4):
        one_object_scene(scenes / f"s{i}.json", x=0.01 * i, seed=i)
    cmd = [sys.executable, "-m", "smartx.cli", "evaluate", "--scenes", str(scenes), "--strategies", "none"]
    cmd += ["--objects", "proxy", "--segmenter", "oracle", "--workers", "2", "--out", str(tmp_path / "out")]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 120
    while not (tmp_path / "out" / "sweep.json").exists() and time.time() < deadline:
        time.sleep(0.1)  # the sweep has started its workers
    time.sleep(1.0)
    proc.send_signal(signal.SIGTERM)
    time.sleep(0.05)
    proc.send_signal(signal.SIGTERM)  # while the first one's shutdown runs
    _, err = proc.communicate(timeout=120)
    # 130: the first one's shutdown won; 143: the second ended it; -15: the second came after
    # Python's finalisation gave SIGTERM back to the system (nothing left to run)
    assert proc.returncode in (130, 128 + signal.SIGTERM, -signal.SIGTERM), err
    assert "Traceback" not in err and "Exception ignored" not in err, err
    assert err.strip().splitlines()[-1].startswith(("interrupted", "interrupted again")), err


def _sweep(tmp_path, monkeypatch, n=2):
    scenes = tmp_path / "scenes"
    scenes.mkdir()
    for i in range(n):
        one_object_scene(scenes / f"s{i}.json", x=0.02 * i, level="easy", seed=i)
    args = ["evaluate", "--scenes", str(scenes), "--strategies", "none", "--objects", "proxy"]
    args += ["--segmenter", "oracle", "--cameras", "1", "--out", str(tmp_path / "out")]
    code, out, err = run_main(monkeypatch, *args)
    assert code == 0, err
    return tmp_path / "out"


@pytest.mark.slow
def test_report_only_warns_of_missing_episodes_and_shows_no_repeated_rows(tmp_path, monkeypatch):
    out = _sweep(tmp_path, monkeypatch)
    code, stdout, err = run_main(monkeypatch, "evaluate", "--report-only", "--out", str(out))
    assert code == 0 and "warning" not in err, err
    levels = [line.split("│")[1].strip() for line in stdout.splitlines() if line.count("│") > 5]
    assert levels == ["easy"], stdout  # "random clutters" and "all" would repeat it
    results = out / "results.jsonl"
    lines = results.read_text().splitlines()
    results.write_text(lines[0] + "\n")  # one scene's episode lost
    code, _, err = run_main(monkeypatch, "evaluate", "--report-only", "--out", str(out))
    assert code == 0 and err.count("warning:") == 1, err
    assert "the sweep is incomplete: 1 of 2 episodes have no record" in err


def test_distinct_rows_drop_only_the_aggregates_that_repeat_a_row():
    from types import SimpleNamespace as Row

    from smartx.cli.evaluate import distinct_rows

    levels = lambda rows: [r.level for r in distinct_rows([Row(level=lv) for lv in rows])]
    assert levels(["hard", "random clutters", "all"]) == ["hard"]
    assert levels(["easy", "hard", "random clutters", "all"]) == ["easy", "hard", "all"]
    assert levels(["hard", "challenging", "random clutters", "all"]) == ["hard", "challenging", "all"]
    both = ["easy", "hard", "challenging", "random clutters", "all"]
    assert levels(both) == both
