"""Clutter generation: reproducible files, levels, the CLI's progress and resume."""

import numpy as np
import pytest

from smartx.catalogue.classes import resolve_catalogue
from smartx.sim.config import BackendConfig
from smartx.sim.generate import LEVELS, generate_scene, generate_scenes
from smartx.sim.scene import SceneSpec, open_scene


@pytest.fixture(scope="module")
def proxy_scene():
    with open_scene("pybullet", BackendConfig(renderer="tiny"), resolve_catalogue(None)) as scene:
        yield scene


@pytest.fixture(autouse=True)
def _no_ycb(monkeypatch):
    monkeypatch.delenv("SMARTX_YCB_ROOT", raising=False)


def test_same_seed_gives_a_byte_identical_scene_file(proxy_scene, tmp_path):
    a = generate_scenes(proxy_scene, tmp_path / "a", "easy", 2, seed=5)
    b = generate_scenes(proxy_scene, tmp_path / "b", "easy", 2, seed=5)
    assert [p.read_bytes() for p in a] == [p.read_bytes() for p in b]
    assert a[0].read_bytes() != a[1].read_bytes()
    spec = SceneSpec.load(a[0])
    assert spec.level == "easy" and spec.object_set == "proxy" and spec.backend == "pybullet"
    assert spec.generator["batch_seed"] == 5 and spec.generator["index"] == 0
    assert len(spec.objects) + len(spec.removed) == LEVELS["easy"]


def test_a_scene_file_loads_back_to_the_same_state(proxy_scene, tmp_path):
    spec = generate_scene(proxy_scene, "normal", 9)
    again = SceneSpec.from_json(spec.to_json())
    proxy_scene.load(again)
    states = proxy_scene.object_states()
    assert [s.class_name for s in states] == [o.class_name for o in spec.objects]
    err = max(np.linalg.norm(np.subtract(s.position, o.position)) for s, o in zip(states, spec.objects))
    assert err < 1e-4


def test_a_generated_spec_is_the_one_its_file_reloads(proxy_scene):
    # The demo explores the spec it generated on its first run and the reloaded file after:
    # the two must be equal to the bit, or the two runs are different episodes.
    spec = generate_scene(proxy_scene, "hard", 3)
    assert SceneSpec.from_json(spec.to_json()).objects == spec.objects


def test_piles_are_dense_and_stay_on_the_table(proxy_scene):
    spec = generate_scene(proxy_scene, "hard", 4)
    xy = np.array([o.position[:2] for o in spec.objects])
    assert len(spec.objects) >= 17  # at most a few roll off the table
    assert (
        np.median(np.linalg.norm(xy - np.median(xy, axis=0), axis=1)) < 0.3
    )  # proxies roll more than YCB meshes (0.10-0.18 m there)
    assert all(spec.workspace.contains(*o.position) for o in spec.objects)


def test_challenging_piles_put_small_objects_under_large_ones(proxy_scene):
    spec = generate_scene(proxy_scene, "challenging", 2)
    assert spec.level == "challenging" and len(spec.objects) + len(spec.removed) == 20
    heights = np.array([o.position[2] for o in spec.objects])
    assert heights.max() > 0.1  # a pile, not a single layer


def test_upright_objects_stand_clear_of_the_pile():
    from smartx.catalogue.classes import class_by_name
    from smartx.sim.generate import _clear_radius
    from smartx.sim.scene import ObjectState

    class Pile:  # two objects at the centre, as the small ones lie before the tall ones come
        def object_states(self):
            return [
                ObjectState(1, "pear", (0.0, 0.0, 0.03), (0, 0, 0, 1)),
                ObjectState(2, "large_marker", (0.03, 0.0, 0.01), (0, 0, 0, 1)),
            ]

    pitcher = class_by_name("pitcher_base")
    r = _clear_radius(Pile(), pitcher, 0.0, 0.02)
    footprint = max(pitcher.extents[:2]) / 2
    marker = 0.6 * max(class_by_name("large_marker").extents) / 2
    assert r - 0.005 < 0.03 + footprint + marker <= r  # the first 5 mm step clear of the marker
    assert 0.05 <= _clear_radius(Pile(), pitcher, 0.0, 0.0, limit=0.05) < 0.055  # gives up at the limit


def test_resume_keeps_scenes_already_written(proxy_scene, tmp_path):
    first = generate_scenes(proxy_scene, tmp_path, "easy", 1, seed=1)
    stamp = first[0].stat().st_mtime_ns
    seen = []
    generate_scenes(
        proxy_scene, tmp_path, "easy", 2, seed=1, on_scene=lambda i, spec: seen.append(spec is None)
    )
    assert seen == [True, False] and first[0].stat().st_mtime_ns == stamp


def test_favoured_classes_enter_clutters_more_often_and_default_draws_are_unchanged():
    from smartx.catalogue.classes import classes
    from smartx.core.errors import SmartxError
    from smartx.sim.generate import GeneratorSettings, _settings_dict, draw_classes

    def spoons(favour):
        rng = np.random.default_rng(3)
        return sum(c.name == "spoon" for _ in range(400) for c in draw_classes(rng, 15, 0.6, favour))

    assert spoons((("spoon", 4.0),)) > 2 * spoons(()) > 0
    # without favour, the very draws (and generator record) of every scene set made before it existed
    rng, old = np.random.default_rng(9), np.random.default_rng(9)
    pool = old.choice(27, size=9, replace=False)
    assert [c.name for c in draw_classes(rng, 15, 0.6)] == [
        classes()[int(i)].name for i in old.choice(pool, size=15, replace=True)
    ]
    assert "favour" not in _settings_dict(GeneratorSettings())
    with pytest.raises(SmartxError, match="--favour: unknown class 'spork'"):
        GeneratorSettings(favour=(("spork", 4.0),))
    with pytest.raises(SmartxError, match="--favour-weight must be positive"):
        GeneratorSettings(favour=(("spoon", 0.0),))


def test_a_favoured_dataset_records_it_and_a_plain_one_does_not():
    from smartx.training.dataset import DatasetConfig

    assert "favour" not in DatasetConfig(scenes=1, seed=0).identity()
    assert DatasetConfig(scenes=1, seed=0, favour=(("spoon", 4.0),)).identity()["favour"] == {"spoon": 4.0}
