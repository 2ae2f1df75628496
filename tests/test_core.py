import numpy as np
import pytest

from smartx.sim.camera import CameraRig, RigConfig, TopDownGrid, project, unproject
from smartx.catalogue.classes import NUM_CLASSES, SUBSET, classes, resolve_catalogue
from smartx.core.errors import SmartxError
from smartx.scoring.metrics import score_counts
from smartx.sim.scene import ObjectSpec, SceneSpec
from smartx.sim.generate import random_quaternion, scene_seed


def test_catalogue_has_27_classes_indexed_1_to_27():
    cs = classes()
    assert len(cs) == NUM_CLASSES == 27
    assert [c.index for c in cs] == list(range(1, 28))
    assert len({c.name for c in cs}) == 27
    assert all(c.mass > 0 and all(e > 0 for e in c.extents) for c in cs)


def test_no_ycb_root_means_the_embedded_subset(monkeypatch):
    monkeypatch.delenv("SMARTX_YCB_ROOT", raising=False)
    cat = resolve_catalogue(None)
    assert cat.object_set == "ycb" and cat.ycb_root is None and "embedded" in cat.describe()
    g = cat.geometry("master_chef_can")
    assert g.visual_mesh.is_file() and g.texture.is_file() and len(g.collision_pieces()) >= 1
    assert g.visual_mesh.is_relative_to(SUBSET)


def test_proxies_only_when_asked_for(monkeypatch):
    monkeypatch.delenv("SMARTX_YCB_ROOT", raising=False)
    cat = resolve_catalogue(None, "proxy")
    assert cat.object_set == "proxy"
    with pytest.raises(SmartxError, match="--objects must be one of"):
        resolve_catalogue(None, "lego")
    g = cat.geometry("master_chef_can")
    assert g.primitive == "cylinder" and g.visual_mesh is None


def test_ycb_root_without_meshes_is_a_clear_error(tmp_path):
    with pytest.raises(SmartxError, match="no google_16k/textured.obj"):
        resolve_catalogue(tmp_path)


@pytest.mark.parametrize("cfg", [RigConfig(), RigConfig(tilt_deg=60, width=1440, height=1024)])
def test_project_unproject_round_trip(cfg):
    rig = CameraRig.build(cfg)
    rng = np.random.default_rng(0)
    for cam in rig.cameras:
        depth = rng.uniform(0.3, 0.8, (cfg.height, cfg.width)).astype(np.float32)
        pts = unproject(depth, cam.intrinsics, cam.T_world_cam).reshape(-1, 3)
        uv, z = project(pts.astype(np.float64), cam.intrinsics, cam.T_world_cam)
        u, v = np.meshgrid(np.arange(cfg.width), np.arange(cfg.height))
        assert np.abs(uv[:, 0] - u.ravel()).max() < 1e-2
        assert np.abs(uv[:, 1] - v.ravel()).max() < 1e-2
        assert np.allclose(z, depth.ravel(), atol=1e-4)


def test_rig_looks_at_the_target_from_the_configured_tilt():
    rig = CameraRig.build(RigConfig(tilt_deg=30, distance=0.5))
    assert [c.name for c in rig.cameras] == ["overhead", "side1", "side2", "side3", "side4"]
    for cam in rig.cameras:
        uv, z = project(np.zeros((1, 3)), cam.intrinsics, cam.T_world_cam)
        assert np.allclose(uv[0], [cam.intrinsics.cx, cam.intrinsics.cy]) and np.isclose(z[0], 0.5)
    for cam in rig.cameras[1:]:
        axis = cam.T_world_cam[:3, 2]
        assert np.isclose(np.degrees(np.arccos(-axis[2])), 30, atol=1e-6)
    # the overhead image has world +x to the right and +y up
    uv, _ = project(np.array([[0.1, 0, 0], [0, 0.1, 0]]), rig.cameras[0].intrinsics, rig.cameras[0].T_world_cam)
    assert uv[0, 0] > rig.cameras[0].intrinsics.cx and uv[1, 1] < rig.cameras[0].intrinsics.cy


def test_grid_is_the_papers_750_by_500_and_cells_round_trip():
    grid = TopDownGrid()
    assert grid.shape == (500, 750)
    x, y = grid.cell_centre(10, 20)
    r, c, inside = grid.cells(np.array([[x, y], [5.0, 0.0]]))
    assert (r[0], c[0]) == (10, 20) and inside.tolist() == [True, False]


def test_scene_spec_json_round_trip_and_hash():
    spec = SceneSpec(objects=(ObjectSpec("banana", (0.01, 0.02, 0.03), (0.0, 0.0, 0.0, 1.0)),), level="easy", seed=3)
    again = SceneSpec.from_json(spec.to_json())
    assert again == spec and again.sha256() == spec.sha256()
    assert spec.ground_truth_counts() == {"banana": 1}


@pytest.mark.parametrize(
    "text, message",
    [
        ("{", "not valid JSON"),
        ("[]", "expected a JSON object"),
        ('{"objects": []}', "schema_version"),
        ('{"schema_version": 99, "objects": []}', "newer than this smartx"),
        ('{"schema_version": 1, "objects": [{"class_name": "unicorn", "position": [0,0,0], "quaternion": [0,0,0,1]}]}', "unknown object class"),
        ('{"schema_version": 1, "objects": [{"class_name": "banana", "position": [0,0], "quaternion": [0,0,0,1]}]}', r"objects\[0\]\.position: \[0, 0\] is too short"),
    ],
)
def test_bad_scene_files_are_one_line_errors(text, message):
    with pytest.raises(SmartxError, match=message) as e:
        SceneSpec.from_json(text, source="x.json")
    assert "\n" not in str(e.value)


def test_random_quaternions_are_unit_and_seeded():
    a = [random_quaternion(np.random.default_rng(5)) for _ in range(2)]
    assert a[0] == a[1] and np.isclose(np.linalg.norm(a[0]), 1)
    assert scene_seed(7, 0) == scene_seed(7, 0) != scene_seed(7, 1)


def test_count_metric_over_and_under_counting():
    s = score_counts({"mug": 3, "bowl": 1}, {"mug": 2, "bowl": 2, "spoon": 1})
    assert (s.tp, s.fp, s.fn) == (3, 1, 2)
    assert np.isclose(s.precision, 3 / 4) and np.isclose(s.recall, 3 / 5)
    assert np.isclose(s.f1, 2 * 0.75 * 0.6 / 1.35)
    assert score_counts({}, {}).f1 == 0.0


def test_cli_start_up_imports_no_heavy_module():
    import subprocess
    import sys

    code = "import sys, smartx.cli; heavy = [m for m in ('torch', 'pybullet', 'mujoco', 'cv2', 'scipy') if m in sys.modules]; print(heavy)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.strip()
    assert out == "[]"
