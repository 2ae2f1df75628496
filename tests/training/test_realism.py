"""make-dataset --domain real: hand-placed cameras and a real camera's faults; the default
domain writes today's data bit for bit (hashes of the files main's make-dataset wrote)."""

from __future__ import annotations

import hashlib
import json
import math
from pathlib import Path

import numpy as np
import pytest

from smartx.core.errors import SmartxError
from smartx.sim.config import RigConfig
from smartx.training.realism import HEIGHT, PITCH_DEG, camera_effects, depth_noise, hand_placed_rig

GOLDEN = Path(__file__).parent / "golden" / "dataset_default.json"


def test_hand_placed_cameras_stand_where_a_person_puts_them():
    rng = np.random.default_rng(0)
    for _ in range(50):
        rig = hand_placed_rig(rng, RigConfig())
        (cam,) = rig.cameras
        T = cam.T_world_cam
        assert HEIGHT[0] <= T[2, 3] <= HEIGHT[1]
        pitch = math.degrees(math.asin(-T[2, 2]))  # the optical axis below the horizon
        assert PITCH_DEG[0] - 1e-6 <= pitch <= PITCH_DEG[1] + 1e-6
        # it looks at the clutter: the optical axis meets the table near the centre
        t = -T[2, 3] / T[2, 2]
        assert np.hypot(*(T[:2, 3] + t * T[:2, 2])) < 0.3
        assert rig.config.far > np.linalg.norm(T[:3, 3])


def _scene(h=120, w=160):
    depth = np.full((h, w), 1.03, np.float32)
    depth[40:80, 60:100] = 0.83  # a box in front of a wall
    rgb = np.full((h, w, 3), 128, np.uint8)
    rgb[10:30, 10:40] = 5  # a dark patch
    return depth, rgb


def test_depth_faults_of_a_structured_light_camera():
    depth, rgb = _scene()
    noisy = depth_noise(depth, rgb, 580.0, np.random.default_rng(1))
    holes = ~np.isfinite(noisy)
    assert holes[10:30, 10:40].mean() > 0.5  # dark surfaces return little
    edge = np.zeros_like(holes)
    edge[38:42, 60:100] = edge[78:82, 60:100] = True
    assert holes[edge].mean() > 0.3 and holes[50:70, 70:90].mean() < 0.1  # holes at edges, few inside
    flat = noisy[50:70, 70:90][np.isfinite(noisy[50:70, 70:90])]
    assert 0 < np.abs(flat - 0.83).max() < 0.02  # noisy, but a consumer camera's few millimetres
    steps = np.diff(np.unique(flat))
    assert steps.min() > 1e-4  # quantised: disparity in 1/8 pixel steps
    flying = (noisy > 0.85) & (noisy < 0.99)  # between the box and the wall
    assert flying.any()


def test_quantisation_grows_with_distance():
    rng = np.random.default_rng(2)
    steps = []
    for z in (0.5, 1.0, 2.0):
        d = depth_noise(np.full((60, 80), z, np.float32), np.full((60, 80, 3), 128, np.uint8), 500.0, rng)
        steps.append(np.diff(np.unique(d[np.isfinite(d)])).min())
    assert steps[0] < steps[1] < steps[2]


def test_camera_effects_change_the_picture_reproducibly():
    _, rgb = _scene()
    a = camera_effects(rgb, np.random.default_rng(3))
    b = camera_effects(rgb, np.random.default_rng(3))
    assert np.array_equal(a, b) and not np.array_equal(a, rgb) and a.dtype == np.uint8


def test_real_domain_needs_one_camera():
    from smartx.training.dataset import DatasetConfig

    with pytest.raises(SmartxError, match="one hand-placed camera"):
        DatasetConfig(scenes=1, seed=0, domain="real")
    with pytest.raises(SmartxError, match="unknown --domain"):
        DatasetConfig(scenes=1, seed=0, domain="photo")
    assert "domain" not in DatasetConfig(scenes=1, seed=0).identity()  # old folders resume
    assert DatasetConfig(scenes=1, seed=0, cameras=1, domain="real").identity()["domain"] == "real"


@pytest.mark.slow
def test_the_default_domain_writes_todays_data_bit_for_bit(tmp_path):
    from smartx.training.dataset import make_dataset

    out = tmp_path / "sim"
    make_dataset(
        out,
        scenes=2,
        seed=7,
        levels=("easy", "normal"),
        cameras=2,
        width=160,
        height=120,
        renders_per_scene=2,
        progress=False,
    )
    if json.loads((out / "manifest.json").read_text())["renderer"] != "egl":
        pytest.skip("the golden hashes are of EGL renders")
    files = {
        str(p.relative_to(out)): hashlib.sha256(p.read_bytes()).hexdigest()
        for p in sorted(out.rglob("*"))
        if p.is_file() and p.name != "manifest.json"
    }
    assert files == json.loads(GOLDEN.read_text())


@pytest.mark.slow
def test_real_domain_dataset_is_single_view_and_resumes(tmp_path):
    from smartx.training.dataset import load_coco, make_dataset

    kw = dict(
        seed=3,
        levels=("easy",),
        cameras=1,
        width=160,
        height=120,
        renders_per_scene=2,
        progress=False,
        domain="real",
    )
    a, b = tmp_path / "a", tmp_path / "b"
    make_dataset(a, scenes=1, **kw)
    make_dataset(a, scenes=2, **kw)  # resumed
    make_dataset(b, scenes=2, **kw)
    ca, cb = load_coco(a)[0], load_coco(b)[0]
    assert len(ca["images"]) == 4 and ca["images"] == cb["images"] and ca["annotations"] == cb["annotations"]
    assert {im["file_name"].rsplit("_", 1)[-1] for im in ca["images"]} == {"hand.png"}
    for name in ("images/s00001_r1_hand.png", "depth/s00001_r1_hand.png"):
        assert (a / name).read_bytes() == (b / name).read_bytes()


@pytest.mark.slow
def test_the_real_recipe_starts_and_resumes(tmp_path):
    """recipes/real.toml on a tiny real-domain set: one epoch, then --resume continues it."""
    import subprocess
    import sys

    from smartx.training.dataset import make_dataset

    for name, seed in (("train_real_a", 4101), ("val_real", 4201)):
        make_dataset(
            tmp_path / name,
            scenes=2,
            seed=seed,
            levels=("easy",),
            cameras=1,
            renders_per_scene=2,
            progress=False,
            domain="real",
        )
    recipe = Path(__file__).resolve().parents[2] / "recipes" / "real.toml"
    small = [
        "--data",
        "train_real_a",
        "--val",
        "val_real",
        "--out",
        "run",
        "--input-size",
        "192x160",
        "--crop",
        "128x96",
        "--threads",
        "1",
        "--val-images",
        "2",
        "--batch-size",
        "2",
        "--init",
        "random",
    ]
    for epochs, extra in ((1, []), (2, ["--resume"])):
        res = subprocess.run(
            [
                sys.executable,
                "-m",
                "smartx.cli",
                "train-seg",
                "--config",
                str(recipe),
                *small,
                "--epochs",
                str(epochs),
                *extra,
            ],
            capture_output=True,
            text=True,
            cwd=tmp_path,
        )
        assert res.returncode == 0, res.stderr[-2000:]
    epochs = [json.loads(line) for line in (tmp_path / "run" / "log.jsonl").read_text().splitlines()]
    steps = [e["step"] for e in epochs if e["kind"] == "epoch"]
    assert len(steps) == 2 and steps[1] == 2 * steps[0]  # the second epoch went on from the first
    assert (tmp_path / "run" / "best.pt").exists()


@pytest.mark.slow
def test_a_random_backdrop_changes_the_pictures_not_the_truth_and_resumes(tmp_path):
    from smartx.training.dataset import load_coco, make_dataset

    kw = dict(seed=3, levels=("easy",), cameras=1, width=160, height=120, progress=False, domain="real")
    plain, a, b = tmp_path / "plain", tmp_path / "a", tmp_path / "b"
    make_dataset(plain, scenes=2, **kw)
    make_dataset(a, scenes=1, backdrop="random", **kw)
    make_dataset(a, scenes=2, backdrop="random", **kw)  # resumed
    make_dataset(b, scenes=2, backdrop="random", **kw)
    assert load_coco(a)[0]["annotations"] == load_coco(plain)[0]["annotations"]
    name = "images/s00001_r0_hand.png"
    assert (a / name).read_bytes() == (b / name).read_bytes() != (plain / name).read_bytes()
    assert json.loads((a / "manifest.json").read_text())["config"]["backdrop"] == "random"
