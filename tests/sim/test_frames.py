"""Recorded frames: the format round-trips, ``recognise`` on rendered frames counts
what ``explore`` counts at step 0, and bad frames folders are one-line errors."""

from __future__ import annotations

import json
import os
import shutil
from pathlib import Path

import cv2
import numpy as np
import pytest
from support import cli_code

from smartx.core.errors import SmartxError
from smartx.scoring.metrics import score_counts
from smartx.sim.camera import CameraRig
from smartx.sim.config import RigConfig
from smartx.sim.frames import FRAMES_FILE, depth_to_mm, mm_to_depth, read_frames, write_frames
from smartx.sim.scene import View, Workspace
from smartx.training.dataset import observations

SEED = 5


def _synthetic_views(n: int = 2, size=(64, 48)) -> list[View]:
    rig = CameraRig.build(RigConfig(cameras=n, width=size[0], height=size[1]))
    rng = np.random.default_rng(0)
    views = []
    for cam in rig.cameras:
        depth = rng.uniform(0.3, 0.9, (size[1], size[0])).astype(np.float32)
        depth[0, :5] = np.inf  # no reading
        rgb = rng.integers(0, 256, (size[1], size[0], 3), dtype=np.uint8)
        views.append(
            View(cam.name, rgb, depth, np.zeros(depth.shape, np.int32), cam.intrinsics, cam.T_world_cam)
        )
    return views


def _frames_dir(tmp_path: Path, n: int = 2) -> Path:
    folder = tmp_path / "frames"
    folder.mkdir()
    write_frames(_synthetic_views(n), folder, Workspace(1.2, 0.8))
    return folder


def test_written_frames_read_back(tmp_path):
    views = _synthetic_views(3)
    folder = tmp_path / "f"
    folder.mkdir()
    names = write_frames(views, folder, Workspace(1.2, 0.8))
    assert set(names) == {FRAMES_FILE, *(f"{v.name}_{k}.png" for v in views for k in ("rgb", "depth_mm"))}
    depth_png = cv2.imread(str(folder / f"{views[0].name}_depth_mm.png"), cv2.IMREAD_UNCHANGED)
    assert (
        depth_png.dtype == np.uint16
        and depth_png[0, 0] == 0
        and depth_png[5, 5] == round(float(views[0].depth[5, 5]) * 1000)
    )
    frames = read_frames(folder)
    assert frames.workspace == Workspace(1.2, 0.8)
    assert [v.name for v in frames.views] == [
        v.name for v in views
    ]  # order kept: the first is the overhead view
    for a, b in zip(views, frames.views):
        assert np.array_equal(a.rgb, b.rgb)
        assert a.intrinsics == b.intrinsics
        assert np.allclose(a.T_world_cam, b.T_world_cam, atol=1e-9)
        finite = np.isfinite(a.depth)
        assert np.array_equal(finite, np.isfinite(b.depth))
        assert np.abs(a.depth[finite] - b.depth[finite]).max() <= 0.0005 + 1e-6  # millimetres
        assert b.depth.dtype == np.float32
        assert (b.seg == -1).all()  # no ground truth in recorded frames
    obs = frames.observation()
    assert obs.object_classes == {} and obs.renderer == "frames"


def test_depth_in_metres_from_npy_and_rgba(tmp_path):
    folder = _frames_dir(tmp_path)
    doc = json.loads((folder / FRAMES_FILE).read_text())
    depth = np.full((48, 64), 0.5, np.float64)
    depth[1, 1], depth[2, 2], depth[3, 3] = 0.0, np.nan, np.inf
    np.save(folder / "d.npy", depth)
    rgba = np.zeros((48, 64, 4), np.uint8)
    rgba[..., 2] = 200  # BGRA: red
    cv2.imwrite(str(folder / "c.png"), rgba)
    doc["views"][0].update(depth="d.npy", rgb="c.png")
    (folder / FRAMES_FILE).write_text(json.dumps(doc))
    v = read_frames(folder).views[0]
    assert v.depth[0, 0] == np.float32(0.5) and np.isinf(v.depth[[1, 2, 3], [1, 2, 3]]).all()
    assert v.rgb.shape == (48, 64, 3) and (v.rgb[..., 0] == 200).all() and (v.rgb[..., 1:] == 0).all()


def test_depth_to_mm_marks_what_16_bits_cannot_hold():
    mm = depth_to_mm(np.array([[0.0, -1.0, np.inf, np.nan, 0.0004, 1.2344, 70.0]], np.float32))
    assert mm.tolist() == [[0, 0, 0, 0, 0, 1234, 0]]


def test_depth_in_millimetres_round_trips_to_the_nearest_millimetre_and_none_stays_none():
    depth = np.array([[0.0, np.inf, 0.05, 0.5556, 2.9999, 65.535]], np.float32)
    back = mm_to_depth(depth_to_mm(depth))
    assert back.dtype == np.float32 and np.isinf(back[0, :2]).all()
    assert np.abs(back[0, 2:] - depth[0, 2:]).max() <= 0.0005


def test_segmenter_datasets_store_depth_as_frames_folders_do(tmp_path):
    from smartx.training.dataset import synthetic_observation, write_synthetic_dataset

    write_synthetic_dataset(tmp_path / "d", scenes=1, seed=2, objects=3, width=64, height=48, min_area=10)
    original = synthetic_observation(np.random.default_rng(2), 3, 64, 48)  # the dataset's scene 0
    images, read_back = next(observations(tmp_path / "d"))
    for im, view, back in zip(images, original.views, read_back.views):
        png = cv2.imread(str(tmp_path / "d" / im["depth_file"]), cv2.IMREAD_UNCHANGED)
        assert png.dtype == np.uint16 and (png > 0).any()
        assert np.array_equal(png, depth_to_mm(view.depth))
        assert np.array_equal(back.depth, mm_to_depth(png))


def _edit(folder: Path, fn) -> None:
    doc = json.loads((folder / FRAMES_FILE).read_text())
    fn(doc)
    (folder / FRAMES_FILE).write_text(json.dumps(doc))


def _symlink_out(folder: Path) -> None:
    outside = folder.parent / "outside.png"
    shutil.copy(folder / "overhead_rgb.png", outside)
    os.symlink(outside, folder / "link.png")
    _edit(folder, lambda d: d["views"][0].update(rgb="link.png"))


def _eight_bit_depth(folder: Path) -> None:
    cv2.imwrite(str(folder / "d8.png"), np.full((48, 64), 100, np.uint8))
    _edit(folder, lambda d: d["views"][0].update(depth="d8.png"))


def _small_rgb(folder: Path) -> None:
    cv2.imwrite(str(folder / "small.png"), np.zeros((10, 10, 3), np.uint8))
    _edit(folder, lambda d: d["views"][1].update(rgb="small.png"))


def _pickled_npy(folder: Path) -> None:
    np.save(folder / "p.npy", np.array([{"x": 1}], dtype=object), allow_pickle=True)
    _edit(folder, lambda d: d["views"][0].update(depth="p.npy"))


def _set(path, value):
    def fn(doc):
        target = doc
        for key in path[:-1]:
            target = target[key]
        target[path[-1]] = value

    return lambda folder: _edit(folder, fn)


BAD = [
    (lambda f: (f / FRAMES_FILE).unlink(), "has no frames.json"),
    (lambda f: (f / FRAMES_FILE).write_text("{oops"), "not valid JSON"),
    (_set(["format"], "something-else"), "format"),
    (_set(["version"], 7), "version"),
    (_set(["colour"], 1), "unknown field"),
    (_set(["views"], []), "views"),
    (_set(["views", 0, "rgb"], "../outside.png"), "views[0].rgb '../outside.png' leaves its folder"),
    (_set(["views", 0, "depth"], "/etc/passwd"), "views[0].depth '/etc/passwd' is an absolute path"),
    (_symlink_out, "views[0].rgb 'link.png' resolves outside"),
    (_set(["views", 1, "rgb"], "missing.png"), "views[1].rgb"),
    (_small_rgb, "is 10x10, the intrinsics say 64x48"),
    (_eight_bit_depth, "16-bit PNG in millimetres"),
    (_pickled_npy, "views[0].depth"),
    (_set(["views", 0, "intrinsics", "fx"], -3), "views[0].intrinsics.fx"),
    (_set(["views", 0, "intrinsics", "width"], 1e9), "views[0].intrinsics.width"),
    (
        _set(["views", 0, "T_world_cam", 0, 0], 2.0),
        "views[0].T_world_cam: the upper-left 3x3 is not a rotation",
    ),
    (_set(["views", 0, "T_world_cam", 3], [0, 0, 1, 1]), "last row"),
    (_set(["views", 0, "T_world_cam"], [[1, 0, 0]]), "4x4"),
    (
        lambda f: _edit(f, lambda d: d["views"][1].pop("T_world_cam")),
        "views[1].T_world_cam: missing; a frames folder of several views needs every view's pose",
    ),
    (_set(["views", 1, "name"], "overhead"), "appears twice"),
    (_set(["views", 0, "name"], "a/b"), "views[0].name"),
    (_set(["workspace", "size_x"], "wide"), "workspace.size_x"),
]


@pytest.mark.parametrize("damage, message", BAD)
def test_bad_frames_are_one_line_errors_naming_the_field(damage, message, tmp_path, capsys):
    folder = _frames_dir(tmp_path)
    damage(folder)
    with pytest.raises(SmartxError) as e:
        read_frames(folder)
    assert message in str(e.value) and len(str(e.value).splitlines()) == 1
    # the CLI: one line, exit 2, nothing written
    out = tmp_path / "out"
    assert cli_code(["recognise", folder, "--out", out]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("error:") and message in err and len(err.splitlines()) == 1
    assert not out.exists()


@pytest.mark.parametrize(
    "args, message",
    [
        (["--segmenter", "oracle"], "ground truth"),
        (["--segmenter", "psychic"], "unknown segmenter"),
        (["--strategy", "clever"], "unknown strategy"),
        (["--threshold", "-1"], "--threshold"),
        (["--merge-h", "5"], "--merge-h"),
        (["--fusion", "magic"], "--fusion"),
        (["--model", "nowhere.pt"], "--model"),
    ],
)
def test_bad_recognise_options(args, message, tmp_path, capsys):
    folder = _frames_dir(tmp_path)
    out = tmp_path / "out"
    assert cli_code(["recognise", folder, "--out", out, *args]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("error:") and message in err and len(err.splitlines()) == 1
    assert not out.exists()


def test_missing_frames_folder(tmp_path, capsys):
    assert cli_code(["recognise", tmp_path / "nope", "--out", tmp_path / "out"]) == 2
    assert "does not exist" in capsys.readouterr().err


# --- the round trip: render -> recognise == explore at step 0 ---------------------------


@pytest.fixture(scope="module")
def rendered(tmp_path_factory):
    """A normal YCB clutter, its explore step 0 (shipped segmenter, smart), and its frames."""
    from smartx.catalogue.classes import resolve_catalogue
    from smartx.episode.loop import EpisodeConfig, run_episode
    from smartx.perception.segmentation.registry import open_segmenter
    from smartx.sim.config import BackendConfig
    from smartx.sim.generate import generate_scene
    from smartx.sim.scene import open_scene
    from smartx.viz.render import render_scene_pngs

    cat = resolve_catalogue(None, "ycb")
    seg = open_segmenter("auto", cat)
    assert seg.name == "unet"
    with open_scene("pybullet", BackendConfig(), cat) as scene:
        spec = generate_scene(scene, "normal", 2, object_set="ycb")
        scene.load(spec)
        obs = scene.observe(CameraRig.build(RigConfig()))
    episode = run_episode(
        spec,
        EpisodeConfig(strategy="smart", threshold=0, max_steps=1, pictures=False, seed=SEED),
        catalogue=cat,
        segmenter=seg,
    )
    folder = tmp_path_factory.mktemp("rendered") / "views"
    render_scene_pngs(spec, folder, "pybullet", BackendConfig(), RigConfig(), None, "ycb")
    return {"spec": spec, "obs": obs, "step0": episode["steps"][0], "folder": folder, "segmenter": seg}


def _propose(frames, seg):
    from smartx.decision.config import StrategyConfig
    from smartx.decision.propose import propose
    from smartx.decision.strategies.registry import create_strategy

    return propose(
        frames.observation(),
        frames.workspace,
        seg,
        create_strategy("smart", StrategyConfig(threshold=0, seed=SEED)),
        seed=SEED,
    )


@pytest.mark.slow
def test_recognise_on_rendered_frames_counts_what_explore_counts_at_step_0(rendered, tmp_path, capsys):
    folder = tmp_path / "views"
    shutil.copytree(rendered["folder"], folder)
    for ids in folder.glob("*_ids.png"):  # ground truth: recognise must not need it
        ids.unlink()
    step0 = rendered["step0"]
    assert sum(step0["counts"].values()) >= 8 and step0["push"] is not None

    out = tmp_path / "out"
    assert cli_code(["recognise", folder, "--out", out, "--seed", SEED]) == 0
    stdout = capsys.readouterr().out
    record = json.loads((out / "recognition.json").read_text())
    # 16-bit millimetres move every depth by up to 0.5 mm, the RGB-D segmenter's height
    # channel with it: an instance may come or go (exactly equal with lossless depth, below)
    assert score_counts(record["counts"], step0["counts"]).f1 >= 0.85
    assert record["segmenter"]["name"] == "unet" and not record["segmenter"]["uses_ground_truth"]
    assert (out / "uncertainty.png").stat().st_size > 10_000
    printed = json.loads(next(line for line in stdout.splitlines() if line.startswith('{"push"')))
    assert printed["push"] == record["push"]
    # 16-bit millimetres move the lifted points by up to 0.5 mm: the push may turn a little
    push = record["push"]
    assert np.hypot(*np.subtract(push["start"], step0["push"]["start"])) < 0.01
    assert abs(push["angle"] - step0["push"]["angle"]) < 0.15 and push["distance"] == pytest.approx(
        step0["push"]["distance"]
    )
    assert np.hypot(*push["direction"]) == pytest.approx(1.0, abs=1e-5)


@pytest.mark.slow
def test_frames_in_metres_give_explores_push_exactly(rendered, tmp_path):
    """With lossless depth (.npy, metres) the proposal is step 0 itself: the same functions."""
    obs, step0 = rendered["obs"], rendered["step0"]
    folder = tmp_path / "npy"
    _lossless_frames(obs, folder)
    p = _propose(read_frames(folder), rendered["segmenter"])
    assert p.counts == step0["counts"]
    assert list(p.push.start) == step0["push"]["start"]
    assert p.push.angle == step0["push"]["angle"]
    assert p.decision.peak_uncertainty == pytest.approx(step0["max_uncertainty"], abs=1e-6)
    # the whole map, not only its peak: its integral and its highest cell
    assert float(p.uncertainty.total.sum() * p.grid.resolution**2) == pytest.approx(
        step0["uncertainty_total"], rel=1e-9
    )
    assert float(p.uncertainty.total.max()) == pytest.approx(step0["max_cell_uncertainty"], rel=1e-9)
    assert p.decision.reason == step0["reason"]


@pytest.mark.slow
def test_render_writes_the_frames_format(rendered):
    folder, obs = rendered["folder"], rendered["obs"]
    doc = json.loads((folder / FRAMES_FILE).read_text())
    assert [v["name"] for v in doc["views"]] == [v.name for v in obs.views]
    assert doc["workspace"] == {
        "size_x": rendered["spec"].workspace.size_x,
        "size_y": rendered["spec"].workspace.size_y,
    }
    for view, entry in zip(obs.views, doc["views"]):
        i = view.intrinsics
        assert entry["intrinsics"] == {
            "width": i.width,
            "height": i.height,
            "fx": i.fx,
            "fy": i.fy,
            "cx": i.cx,
            "cy": i.cy,
        }
        assert np.allclose(entry["T_world_cam"], view.T_world_cam, atol=1e-9)
        mm = cv2.imread(str(folder / entry["depth"]), cv2.IMREAD_UNCHANGED)
        assert mm.dtype == np.uint16 and np.array_equal(mm, depth_to_mm(view.depth))
        assert np.array_equal(cv2.imread(str(folder / entry["rgb"]))[..., ::-1], view.rgb)
        assert "ids" not in json.dumps(entry)  # the ground truth image is a preview only


# --- without poses: the table plane places the camera ---------------------------------


@pytest.mark.slow
@pytest.mark.parametrize("view", ["overhead", "side1"])
def test_a_view_without_its_pose_counts_what_it_counts_with_the_true_pose(rendered, view, tmp_path):
    """The issue's test: a frames folder without poses gives the counts of the true poses
    (within one object) on a rendered scene, from one camera looking straight down or tilted."""
    one = [v for v in rendered["obs"].views if v.name == view]
    posed, unposed = tmp_path / "posed", tmp_path / "unposed"
    for folder, poses in ((posed, True), (unposed, False)):
        folder.mkdir()
        write_frames(one, folder, rendered["spec"].workspace, poses=poses)
    with_pose, fitted = read_frames(posed), read_frames(unposed)
    assert with_pose.table_fit is None and fitted.table_fit is not None
    true_height = float(one[0].T_world_cam[2, 3])
    assert fitted.table_fit.camera_height == pytest.approx(true_height, abs=0.01)
    a = _propose(with_pose, rendered["segmenter"]).counts
    b = _propose(fitted, rendered["segmenter"]).counts
    assert sum(a.values()) >= 5
    assert sum(abs(a.get(k, 0) - b.get(k, 0)) for k in {*a, *b}) <= 1, (a, b)


@pytest.mark.slow
def test_frames_import_then_recognise_reports_the_fit(rendered, tmp_path, capsys):
    """``smartx frames import`` of colour/depth pairs (RealSense-style JSON, millimetres), one
    look and a sequence of looks; ``recognise`` says what it fitted in recognition.json."""
    view = rendered["obs"].views[0]
    src = tmp_path / "recorded"
    src.mkdir()
    for k in range(2):
        cv2.imwrite(str(src / f"{k:06d}-color.png"), view.rgb[..., ::-1])
        cv2.imwrite(str(src / f"{k:06d}-depth.png"), depth_to_mm(view.depth))
    i = view.intrinsics
    (src / "camera.json").write_text(
        json.dumps({"width": i.width, "height": i.height, "fx": i.fx, "fy": i.fy, "ppx": i.cx, "ppy": i.cy})
    )
    args = ["frames", "import", src, tmp_path / "looks", "--intrinsics", src / "camera.json"]
    assert cli_code(args) == 0
    looks = sorted(p.name for p in (tmp_path / "looks").iterdir())
    assert looks == ["000000", "000001"]
    doc = json.loads((tmp_path / "looks" / "000000" / FRAMES_FILE).read_text())
    assert "T_world_cam" not in doc["views"][0] and "workspace" not in doc
    one = tmp_path / "one"
    (one / "in").mkdir(parents=True)
    for f in ("000000-color.png", "000000-depth.png"):
        shutil.copy(src / f, one / "in" / f)
    assert (
        cli_code(["frames", "import", one / "in", one / "frames", "--intrinsics", src / "camera.json"]) == 0
    )
    assert (one / "frames" / FRAMES_FILE).exists()
    assert (
        cli_code(["frames", "import", one / "in", one / "frames", "--intrinsics", src / "camera.json"]) == 2
    )
    assert "exists and is not empty" in capsys.readouterr().err

    out = tmp_path / "out"
    assert cli_code(["recognise", tmp_path / "looks" / "000000", "--out", out, "--seed", SEED]) == 0
    record = json.loads((out / "recognition.json").read_text())
    fit = record["table_fit"]
    assert fit["camera_height"] == pytest.approx(float(view.T_world_cam[2, 3]), abs=0.01)
    assert 0.2 < fit["inlier_share"] < 1 and fit["tilt_deg"] < 2
    assert sum(record["counts"].values()) >= 5


def _lossless_frames(obs, folder):
    """``obs`` as a frames folder with depth in metres (.npy): recognise sees the episode's pixels."""
    folder.mkdir(parents=True)
    write_frames(obs.views, folder)
    doc = json.loads((folder / FRAMES_FILE).read_text())
    for view, entry in zip(obs.views, doc["views"]):
        np.save(folder / f"{view.name}.npy", view.depth)
        entry["depth"] = f"{view.name}.npy"
    (folder / FRAMES_FILE).write_text(json.dumps(doc))


@pytest.fixture(scope="module")
def hard_spec():
    """A hard clutter, whose looks disagree (the combined answer is not the last look's)."""
    from smartx.catalogue.classes import resolve_catalogue
    from smartx.sim.config import BackendConfig
    from smartx.sim.generate import generate_scene
    from smartx.sim.scene import open_scene

    with open_scene("pybullet", BackendConfig(), resolve_catalogue(None, "ycb")) as scene:
        return generate_scene(scene, "hard", 2024, object_set="ycb")


@pytest.mark.slow
@pytest.mark.parametrize("combine", ["median", "evidence"])
def test_recognise_over_a_sequence_of_looks_answers_as_the_episode_did(
    rendered, hard_spec, combine, tmp_path
):
    """Frames of an episode's looks, pushed in between, given to recognise in order: the
    episode's combined counts after each look, and each look's own."""
    from smartx.episode.explorer import Explorer
    from smartx.episode.loop import EpisodeConfig

    config = EpisodeConfig(
        strategy="smart", threshold=0, max_steps=2, pictures=False, seed=SEED, combine=combine
    )
    folders, records = [], []
    with Explorer(hard_spec, config, segmenter=rendered["segmenter"]) as ex:
        ex.reset()
        while True:
            look = ex.observe()
            folders.append(tmp_path / f"look{len(folders)}")
            _lossless_frames(look.observation, folders[-1])
            records.append(ex.step())
            if records[-1].push is None:
                break
    assert len(folders) == 3 and any(r.counts != r.look_counts for r in records)  # the looks disagree
    for k in (1, 2):
        out = tmp_path / f"out{k}"
        assert cli_code(["recognise", *folders[: k + 1], "--out", out, "--combine", combine]) == 0
        record = json.loads((out / "recognition.json").read_text())
        assert record["combine"] == combine and record["counts"] == records[k].counts
        assert [lk["counts"] for lk in record["looks"]] == [r.look_counts for r in records[: k + 1]]
    assert cli_code(["recognise", *folders, "--out", tmp_path / "map", "--combine", "map"]) == 2
