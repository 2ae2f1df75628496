"""The PyBullet backend's own behaviour: its two renderers, EGL's one scene per process,
lighting, reproducible pushes, the UR5's robot files and its parked pose. What every
backend does alike is checked in test_backend_contract.py."""

import numpy as np
import pytest

from smartx.core.errors import SmartxError
from smartx.sim.camera import CameraRig
from smartx.sim.config import BackendConfig, RigConfig
from smartx.sim.scene import Lighting, ObjectSpec, Push

pytest.importorskip("pybullet")

from test_backend_contract import PROXY, SMALL_RIG, pybullet_ur5_config, resting, spec_of  # noqa: E402

from smartx_pybullet import create_scene  # noqa: E402
from smartx_pybullet.render import EGL_WARM_UP  # noqa: E402


@pytest.fixture(scope="module")
def scene():
    """One proxy scene with the floating gripper for the whole module (load() resets it)."""
    with create_scene(BackendConfig(), PROXY) as s:
        yield s


# --- rendering ---------------------------------------------------------------------


def test_lighting_changes_the_image(scene):
    """Both renderers follow the light's direction; TinyRenderer also its coefficients."""
    rig = CameraRig.build(RigConfig(cameras=2, width=160, height=120))
    spec = spec_of(resting(PROXY, "cracker_box", 0.0, 0.0))
    with create_scene(BackendConfig(renderer="tiny"), PROXY) as tiny:
        for s in (scene, tiny):
            s.load(spec)
            a = s.observe(rig, Lighting(direction=(1.0, 0.0, 0.3))).view("side1").rgb.astype(float)
            b = s.observe(rig, Lighting(direction=(0.0, 1.0, 0.2))).view("side1").rgb.astype(float)
            assert np.abs(a - b).mean() > 3, s.renderer
        bright = tiny.observe(rig, Lighting(ambient=0.9)).views[0].rgb.astype(float).mean()
        dim = tiny.observe(rig, Lighting(ambient=0.2)).views[0].rgb.astype(float).mean()
        assert bright > dim + 20


def test_renderers_agree_on_geometry(scene):
    """The module scene's renderer (EGL where it loads) and TinyRenderer: same depth and ids."""
    spec = spec_of(resting(PROXY, "cracker_box", 0.1, 0.0), resting(PROXY, "bowl", -0.15, 0.1))
    scene.load(spec)
    with create_scene(BackendConfig(renderer="tiny"), PROXY) as tiny:
        tiny.load(spec)
        for a, b in zip(scene.observe(SMALL_RIG).views, tiny.observe(SMALL_RIG).views):
            assert np.mean(a.seg != b.seg) < 0.01
            both = np.isfinite(a.depth) & np.isfinite(b.depth)
            assert np.median(np.abs(a.depth[both] - b.depth[both])) < 1e-3


def test_a_second_open_scene_gets_a_working_renderer(scene):
    """EGL serves one open scene per process: with "auto" the next one renders with tiny."""
    scene.load(spec_of(resting(PROXY, "sugar_box", 0.0, 0.0)))
    with create_scene(BackendConfig(), PROXY) as other:
        other.load(spec_of(resting(PROXY, "sugar_box", 0.2, 0.0)))
        rig = CameraRig.build(RigConfig(cameras=1, width=160, height=120))
        a, b = scene.observe(rig).views[0], other.observe(rig).views[0]
        if scene.renderer == "egl":
            assert other.renderer == "tiny"
            with pytest.raises(SmartxError, match="EGL"):
                create_scene(BackendConfig(renderer="egl"), PROXY)
        ua = np.nonzero(a.seg == 0)[1].mean()
        ub = np.nonzero(b.seg == 0)[1].mean()
        assert ub > ua + 30  # each scene shows its own box (0.2 m to the right: ~45 px)


FIRST_IMAGES = """
import sys, numpy as np
import smartx_pybullet.render as render
render.EGL_WARM_UP = int(sys.argv[1])
from smartx_pybullet import create_scene
from smartx.sim.scene import BackendConfig
from test_backend_contract import PROXY, SMALL_RIG, resting, spec_of
with create_scene(BackendConfig(renderer="egl"), PROXY) as s:
    s.load(spec_of(resting(PROXY, "cracker_box", 0.0, 0.0), resting(PROXY, "mug", 0.12, 0.05)))
    a, b = s.observe(SMALL_RIG), s.observe(SMALL_RIG)
    print(sum(int((x.rgb != y.rgb).any(axis=2).sum()) for x, y in zip(a.views, b.views)))
"""


def test_a_fresh_process_renders_its_first_observation_like_every_later_one():
    """EGL's first two images after the plugin loads differ from later ones; the
    renderer draws two throwaway images, so an episode sees the same first views whether
    it is the first of its process or not. Run in fresh processes (the plugin loads once)."""
    import os
    import subprocess
    import sys
    from pathlib import Path

    here = Path(__file__).parent
    env = {
        **os.environ,
        "PYTHONPATH": os.pathsep.join(
            [str(here), str(here.parents[1] / "plugins"), os.environ.get("PYTHONPATH", "")]
        ),
    }

    def differing_pixels(warm_up: int) -> int:
        run = subprocess.run(
            [sys.executable, "-c", FIRST_IMAGES, str(warm_up)],
            capture_output=True,
            text=True,
            env=env,
            timeout=120,
        )
        if run.returncode != 0 and "EGL" in run.stderr:
            pytest.skip("pybullet's EGL renderer does not load here")
        assert run.returncode == 0, run.stderr[-2000:]
        return int(run.stdout.strip().splitlines()[-1])

    assert differing_pixels(EGL_WARM_UP) == 0
    assert differing_pixels(0) > 0  # the throwaway images are what makes them alike


# --- pushing -----------------------------------------------------------------------


def test_the_same_push_on_the_same_scene_gives_the_same_result(scene):
    spec = spec_of(
        *(
            resting(PROXY, n, x, y)
            for n, (x, y) in zip(
                ["sugar_box", "tomato_soup_can", "foam_brick"], [(0.0, 0.0), (0.07, 0.01), (0.12, -0.03)]
            )
        )
    )
    push = Push(start=(-0.1, 0.0), angle=0.1, distance=0.15)
    results = []
    for _ in range(2):
        scene.load(spec)
        scene.push(push)
        results.append(scene.object_states())
    assert results[0] == results[1]


def test_a_clutter_simulates_alike_whatever_the_process_loaded_before(scene):
    """Bullet keeps state in bodies and in its broadphase, and hands out freed ids last
    first; ``load`` makes every body anew with the same ids, so one clutter and push end
    the same in a fresh scene and after other clutters (every other load differed before)."""
    spec = spec_of(
        ObjectSpec("cracker_box", (0.0, 0.0, 0.036), (0.7071068, 0.0, 0.0, 0.7071068)),
        ObjectSpec("tomato_soup_can", (0.06, 0.07, 0.051), (0.0, 0.0, 0.0, 1.0)),
        ObjectSpec("foam_brick", (0.05, -0.1, 0.026), (0.0, 0.0, 0.0, 1.0)),
    )
    other = spec_of(
        *(
            resting(PROXY, n, x, y)
            for n, (x, y) in zip(
                ["mug", "banana", "sugar_box", "bowl"], [(0.1, 0.1), (-0.1, 0.1), (0.0, 0.0), (0.2, -0.1)]
            )
        )
    )
    push = Push(start=(0.017, -0.057), angle=3.212765766999291, distance=0.1)
    with create_scene(BackendConfig(), PROXY) as fresh:
        fresh.load(spec)
        fresh.push(push)
        expected = fresh.object_states()
    ids = None
    for before in (other, spec, spec):
        scene.load(before)
        scene.push(Push(start=(-0.2, 0.0), angle=0.0, distance=0.15))
        scene.load(spec)
        ids = ids or dict(scene._bodies)
        assert dict(scene._bodies) == ids  # the same body ids every time
        scene.push(push)
        assert scene.object_states() == expected


# --- the UR5 -----------------------------------------------------------------------


def test_ur5_without_robot_files_is_a_clear_error(monkeypatch, tmp_path):
    monkeypatch.delenv("SMARTX_ROBOT_ROOT", raising=False)
    with pytest.raises(SmartxError, match="--robot-root"):
        create_scene(BackendConfig(robot="ur5", renderer="tiny"), PROXY)
    with pytest.raises(SmartxError, match="SMARTX_ROBOT_ROOT"):
        create_scene(BackendConfig(robot="ur5", renderer="tiny", robot_root=tmp_path), PROXY)


@pytest.fixture(scope="module")
def ur5_scene():
    with create_scene(pybullet_ur5_config(), PROXY) as s:  # skips without the robot files
        yield s


@pytest.mark.slow
@pytest.mark.parametrize("tilt", [30.0, 60.0])
def test_parked_ur5_shows_in_no_pixel(ur5_scene, tilt):
    """Same objects, rendered with the parked UR5 and with the floating gripper (parked
    far below the table): identical depth and ids, before and after a push."""
    rig = CameraRig.build(RigConfig(tilt_deg=tilt, width=320, height=240))
    spec = spec_of(resting(PROXY, "sugar_box", 0.0, 0.0), resting(PROXY, "master_chef_can", 0.25, -0.2))
    with create_scene(BackendConfig(renderer="tiny"), PROXY) as reference:
        for pushed in (False, True):
            ur5_scene.load(spec)
            if pushed:
                assert ur5_scene.push(Push(start=(-0.1, 0.0), angle=0.0, distance=0.05)).executed
            reference.load(
                spec_of(
                    *(
                        ObjectSpec(st.class_name, st.position, st.quaternion)
                        for st in ur5_scene.object_states()
                    )
                )
            )
            for a, b in zip(ur5_scene.observe(rig).views, reference.observe(rig).views):
                assert np.array_equal(a.seg, b.seg), a.name
                assert np.array_equal(np.isfinite(a.depth), np.isfinite(b.depth)), a.name
                fin = np.isfinite(a.depth)
                assert np.abs(a.depth[fin] - b.depth[fin]).max() < 1e-4, a.name


def test_the_table_mesh_in_the_cache_gets_the_mode_open_would_give(tmp_path, monkeypatch):
    import os

    from smartx_pybullet.assets import table_mesh

    monkeypatch.setenv("SMARTX_CACHE", str(tmp_path))
    old = os.umask(0o022)
    try:
        path = table_mesh(0.31, 0.23, 0.02)  # a size no other test caches
    finally:
        os.umask(old)
    assert path.is_relative_to(tmp_path) and path.read_text().startswith("v ")
    assert path.stat().st_mode & 0o777 == 0o644  # not mkstemp's 0o600
    assert not list(path.parent.glob("*.tmp"))
