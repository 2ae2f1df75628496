"""The two backends agree: one SceneSpec gives the same objects, pictures and pushes."""

import importlib.util
import math
import os
from pathlib import Path

import numpy as np
import pytest

from smartx.catalogue.classes import Catalogue, resolve_catalogue
from smartx.sim.camera import CameraRig, TopDownGrid, height_map, project
from smartx.sim.config import BackendConfig, RigConfig
from smartx.sim.scene import ObjectSpec, Push, SceneSpec

for module in ("mujoco", "pybullet"):  # find_spec: importing mujoco here would bind its GL backend
    if importlib.util.find_spec(module) is None:
        pytest.skip(f"{module} is not installed", allow_module_level=True)

import smartx_mujoco  # noqa: E402
import smartx_pybullet  # noqa: E402

PROXY = Catalogue("proxy")
RIG = CameraRig.build(RigConfig(width=320, height=240))
SHARED = Path(__file__).resolve().parents[2].parent / "shared"


def ycb_root() -> Path | None:
    root = Path(os.environ.get("SMARTX_YCB_ROOT", SHARED / "ycb"))
    return root if (root / "002_master_chef_can").is_dir() else None


def _pair(cat: Catalogue):
    # pybullet's EGL renderer and mujoco's EGL contexts do not share a process reliably
    # (pybullet renders black once mujoco has rendered first): TinyRenderer here.
    mj = smartx_mujoco.create_scene(BackendConfig(), cat)
    pb = smartx_pybullet.create_scene(BackendConfig(renderer="tiny"), cat)
    return mj, pb


@pytest.fixture(scope="module")
def proxy_pair():
    mj, pb = _pair(PROXY)
    yield mj, pb
    mj.close()
    pb.close()


@pytest.fixture(scope="module")
def ycb_pair():
    root = ycb_root()
    if root is None:
        pytest.skip("no YCB root (set SMARTX_YCB_ROOT)")
    cat = resolve_catalogue(root)
    mj, pb = _pair(cat)
    yield mj, pb, cat
    mj.close()
    pb.close()


def resting(cat: Catalogue, name: str, x: float, y: float, yaw: float = 0.0) -> ObjectSpec:
    hz = cat.geometry(name).half_extents[2]
    return ObjectSpec(name, (x, y, hz + 0.0005), (0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2)))


def clutter(cat: Catalogue) -> SceneSpec:
    names = [
        "cracker_box",
        "master_chef_can",
        "mustard_bottle",
        "bowl",
        "wood_block",
        "sugar_box",
        "mug",
        "softball",
    ]
    spots = [
        (-0.2, -0.12),
        (0.0, -0.15),
        (0.2, -0.12),
        (-0.22, 0.12),
        (0.0, 0.12),
        (0.2, 0.14),
        (-0.05, -0.0),
        (0.12, 0.0),
    ]
    objs = tuple(resting(cat, n, x, y, yaw=0.3 * k) for k, (n, (x, y)) in enumerate(zip(names, spots)))
    return SceneSpec(objects=objs, object_set=cat.object_set)


def _same_objects(mj, pb, spec):
    for s in (mj, pb):
        s.load(spec)
    a, b = mj.object_states(), pb.object_states()
    assert [(s.id, s.class_name) for s in a] == [(s.id, s.class_name) for s in b]
    for sa, sb in zip(a, b):
        assert np.linalg.norm(np.subtract(sa.position, sb.position)) < 1e-3
        assert abs(abs(np.dot(sa.quaternion, sb.quaternion)) - 1) < 1e-6


def _pictures_agree(mj, pb, spec):
    for s in (mj, pb):
        s.load(spec)
    oa, ob = mj.observe(RIG), pb.observe(RIG)
    assert oa.object_classes == ob.object_classes
    ha, hb = height_map(oa.views), height_map(ob.views)
    occupied = (ha > 0.005) & (hb > 0.005)
    assert occupied.sum() > 2000
    assert np.median(np.abs(ha[occupied] - hb[occupied])) < 5e-3
    for va, vb in zip(oa.views, ob.views):
        # known table points project to the same pixel: the same depth there, within 2 mm
        uv, z = project(
            np.array([[-0.3, 0.3, 0.0], [0.35, -0.28, 0.0], [0.0, 0.28, 0.0]]), va.intrinsics, va.T_world_cam
        )
        for (u, v), expected in zip(np.round(uv).astype(int), z):
            if (
                0 <= u < va.intrinsics.width
                and 0 <= v < va.intrinsics.height
                and va.seg[v, u] == -1 == vb.seg[v, u]
            ):
                assert abs(va.depth[v, u] - vb.depth[v, u]) < 2e-3, va.name
                assert abs(va.depth[v, u] - expected) < 3e-3, va.name
        # object ids are where they should be: the two id images mostly agree
        both = (va.seg >= 0) | (vb.seg >= 0)
        assert np.mean(va.seg[both] == vb.seg[both]) > 0.9, va.name


def _push_agrees(mj, pb, cat):
    spec = SceneSpec(
        objects=(resting(cat, "sugar_box", 0.0, 0.0, yaw=0.2), resting(cat, "foam_brick", 0.3, 0.25)),
        object_set=cat.object_set,
    )
    moves = []
    for s in (mj, pb):
        s.load(spec)
        s.settle()
        before = {st.id: np.array(st.position) for st in s.object_states()}
        result = s.push(Push(start=(-0.08, 0.01), angle=0.15, distance=0.12))
        assert result.executed, (s.backend, result.reason)
        after = {st.id: np.array(st.position) for st in s.object_states()}
        moves.append(after[0][:2] - before[0][:2])
        assert np.linalg.norm(after[1] - before[1]) < 2e-3, s.backend
    a, b = moves
    assert np.linalg.norm(a) > 0.02 and np.linalg.norm(b) > 0.02
    angle = math.degrees(math.acos(np.clip(np.dot(a, b) / np.linalg.norm(a) / np.linalg.norm(b), -1, 1)))
    assert angle < 20, (a, b)
    assert abs(np.linalg.norm(a) - np.linalg.norm(b)) < 0.3 * np.linalg.norm(b), (a, b)


def test_the_same_spec_gives_the_same_objects(proxy_pair):
    _same_objects(*proxy_pair, clutter(PROXY))


def test_proxy_pictures_agree(proxy_pair):
    _pictures_agree(*proxy_pair, clutter(PROXY))


def test_a_proxy_push_moves_the_object_the_same_way(proxy_pair):
    _push_agrees(*proxy_pair, PROXY)


@pytest.mark.slow
def test_ycb_pictures_agree(ycb_pair):
    mj, pb, cat = ycb_pair
    _same_objects(mj, pb, clutter(cat))
    _pictures_agree(mj, pb, clutter(cat))


@pytest.mark.slow
def test_a_ycb_push_moves_the_object_the_same_way(ycb_pair):
    _push_agrees(*ycb_pair)


def test_grid_is_shared():
    assert TopDownGrid().shape == (500, 750)
