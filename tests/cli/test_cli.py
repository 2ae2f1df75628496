"""The commands a user types first: help, assets check, render."""

import subprocess
import sys

import cv2

from smartx.sim.scene import ObjectSpec, SceneSpec


def smartx(*args, env=None, cwd=None):
    return subprocess.run(
        [sys.executable, "-m", "smartx.cli", *args], capture_output=True, text=True, env=env, cwd=cwd
    )


def test_help_lists_the_commands():
    out = smartx("--help").stdout
    for command in (
        "generate-scenes",
        "render",
        "explore",
        "evaluate",
        "make-dataset",
        "train-seg",
        "eval-seg",
        "bench",
        "assets",
        "demo",
        "recognise",
    ):
        assert command in out


def test_assets_check_reports_every_class(ycb):
    out = smartx("assets", "check", "--ycb-root", str(ycb)).stdout
    assert "object set: ycb" in out and out.count(" ok ") == 27


def test_render_writes_pictures_a_person_can_check(tmp_path):
    import os

    env = {k: v for k, v in os.environ.items() if k != "SMARTX_YCB_ROOT"}
    spec = SceneSpec(objects=(ObjectSpec("mug", (0.0, 0.0, 0.041), (0.0, 0.0, 0.0, 1.0)),))
    (tmp_path / "s.json").write_text(spec.to_json())
    res = smartx(
        "render",
        str(tmp_path / "s.json"),
        "--out",
        str(tmp_path / "views"),
        "--cameras",
        "3",
        "--objects",
        "proxy",
        env=env,
    )
    assert res.returncode == 0, res.stderr
    names = sorted(p.name for p in (tmp_path / "views").iterdir())
    # the previews, and the frames smartx recognise reads (frames.json, 16-bit depth in mm)
    assert names == sorted(
        [f"{v}_{k}.png" for v in ("overhead", "side1", "side2") for k in ("rgb", "depth", "ids", "depth_mm")]
        + ["heightmap.png", "overview.png", "frames.json"]
    )
    ids = cv2.imread(str(tmp_path / "views" / "overhead_ids.png"))
    assert ids.reshape(-1, 3).max(axis=0).sum() > 0  # the mug shows in the instance image


def test_eval_seg_refuses_a_bad_class_penalty(tmp_path):
    for args, says in (
        (("--class-penalty", "-1"), "--class-penalty must be 0 or more"),
        (("--segmenter", "oracle", "--class-penalty", "10"), "--class-penalty are for the unet"),
    ):
        res = smartx("eval-seg", "--data", str(tmp_path), *args)
        lines = res.stderr.strip().splitlines()
        assert res.returncode == 2 and len(lines) == 1 and says in lines[0], res.stderr


def test_explore_evaluate_and_train_seg_refuse_bad_new_options(tmp_path):
    spec = SceneSpec(objects=(ObjectSpec("mug", (0.0, 0.0, 0.041), (0.0, 0.0, 0.0, 1.0)),))
    (tmp_path / "s.json").write_text(spec.to_json())
    cases = (
        (
            ("explore", str(tmp_path / "s.json"), "--combine", "max", "--out", str(tmp_path / "ep")),
            "Invalid value for '--combine': 'max' is not one of 'median', 'last', 'evidence', 'map'",
        ),
        (
            ("evaluate", "--scenes", str(tmp_path), "--combine", "mean", "--out", str(tmp_path / "res")),
            "Invalid value for '--combine': 'mean' is not one of",
        ),
        (
            ("train-seg", "--data", str(tmp_path), "--out", str(tmp_path / "run"), "--offset-balance", "2"),
            "--offset-balance must be in [0, 1]",
        ),
        (
            (
                "train-seg",
                "--data",
                str(tmp_path),
                "--data",
                f"{tmp_path}/../{tmp_path.name}",
                "--out",
                str(tmp_path / "run"),
            ),
            "the same folder as --data",
        ),
        (
            ("train-seg", "--data", str(tmp_path), "--out", str(tmp_path / "run"), "--head", "light"),
            "--head light is built for --encoder lite0 only",
        ),
        (
            (
                "train-seg",
                "--data",
                str(tmp_path),
                "--out",
                str(tmp_path / "run"),
                "--encoder",
                "lite0",
                "--head",
                "light",
                "--teacher",
                str(tmp_path / "t.pt"),
            ),
            "--teacher: checkpoint",
        ),
        (
            ("make-dataset", "--out", str(tmp_path / "ds"), "--favour-weight", "3"),
            "--favour-weight needs --favour",
        ),
        (
            ("make-dataset", "--out", str(tmp_path / "ds"), "--favour", "spoon,spork"),
            "--favour: unknown class 'spork'",
        ),
    )
    for args, says in cases:
        res = smartx(*args)
        lines = res.stderr.strip().splitlines()
        assert res.returncode == 2 and len(lines) == 1 and says in lines[0], res.stderr
    assert not any((tmp_path / d).exists() for d in ("ep", "res", "run", "ds"))


def test_cli_start_up_imports_no_heavy_module():
    import subprocess
    import sys

    code = "import sys, smartx.cli.main; heavy = [m for m in ('numpy', 'torch', 'pybullet', 'mujoco', 'cv2', 'scipy') if m in sys.modules]; print(heavy)"
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True
    ).stdout.strip()
    assert out == "[]"
