"""Scene files with distractors (objects outside the catalogue): generate-scenes --distractors
writes them reproducibly and leaves files without them byte-identical to before; the schema
names a bad item's field; pybullet reloads them where the file says, no count holds them; a
backend that cannot build them refuses the scene in one line."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from support import SPEC, run_main, with_distractors

from smartx.catalogue.classes import OTHER, resolve_catalogue
from smartx.core.errors import SmartxError
from smartx.sim.camera import CameraRig
from smartx.sim.config import BackendConfig, RigConfig
from smartx.sim.distractors import DIMS_LENGTH, DISTRACTOR_IDS, SHAPES, check_backend
from smartx.sim.generate import LEVELS, GeneratorSettings, generate_scene, generate_scenes
from smartx.sim.scene import SceneSpec, open_scene, scene_schema

GOLDEN = Path(__file__).parent / "golden"


@pytest.fixture(scope="module")
def proxy_scene():
    with open_scene("pybullet", BackendConfig(renderer="tiny"), resolve_catalogue(None, "proxy")) as scene:
        yield scene


@pytest.fixture(autouse=True)
def _no_ycb(monkeypatch):
    monkeypatch.delenv("SMARTX_YCB_ROOT", raising=False)


def test_without_distractors_a_scene_file_is_the_one_main_wrote(proxy_scene, tmp_path):
    # golden/easy_seed7.json: `smartx generate-scenes --level easy --count 1 --seed 7 --objects proxy`
    # on main 92ac9e4, before scene files could hold distractors
    (path,) = generate_scenes(proxy_scene, tmp_path, "easy", 1, seed=7, object_set="proxy")
    assert path.read_bytes() == (GOLDEN / "easy_seed7.json").read_bytes()
    golden = SceneSpec.load(GOLDEN / "easy_seed7.json")
    assert golden.distractors == () and "distractors" not in json.loads(golden.to_json())


def test_distractors_are_written_reproducibly_from_their_own_stream(proxy_scene, tmp_path):
    settings = GeneratorSettings(distractors=4)
    a = generate_scenes(proxy_scene, tmp_path / "a", "easy", 2, seed=7, settings=settings, object_set="proxy")
    b = generate_scenes(proxy_scene, tmp_path / "b", "easy", 2, seed=7, settings=settings, object_set="proxy")
    assert [p.read_bytes() for p in a] == [p.read_bytes() for p in b]
    spec = SceneSpec.load(a[0])
    plain = SceneSpec.load(GOLDEN / "easy_seed7.json")
    off = [r for r in spec.removed if r.class_name == OTHER]
    assert len(spec.distractors) + len(off) == 4 and spec.generator["distractors"] == 4
    assert len(spec.objects) + len(spec.removed) - len(off) == LEVELS["easy"]
    # the same clutter drawn (the distractors then land on it and move it)
    assert sorted(o.class_name for o in spec.objects + spec.removed if o.class_name != OTHER) == sorted(
        o.class_name for o in plain.objects + plain.removed
    )
    assert all(d.shape in SHAPES and spec.workspace.contains(*d.position) for d in spec.distractors)
    assert SceneSpec.from_json(spec.to_json()) == spec


def test_a_generated_spec_with_distractors_is_the_one_its_file_reloads(proxy_scene):
    spec = generate_scene(proxy_scene, "easy", 11, GeneratorSettings(distractors=3), "proxy")
    assert spec.distractors
    again = SceneSpec.from_json(spec.to_json())
    assert again.distractors == spec.distractors and again.objects == spec.objects


def test_pybullet_reloads_distractors_where_the_file_says(proxy_scene, tmp_path):
    path = tmp_path / "scene.json"
    path.write_text(with_distractors().to_json())
    spec = SceneSpec.load(path)
    proxy_scene.load(spec)
    states = proxy_scene.distractor_states()
    assert [s.id for s in states] == [DISTRACTOR_IDS + k for k in range(len(spec.distractors))]
    for s, d in zip(states, spec.distractors):
        assert np.linalg.norm(np.subtract(s.position, d.position)) < 1e-3
        assert abs(abs(float(np.dot(s.quaternion, d.quaternion))) - 1) < 1e-6
    assert [s.class_name for s in proxy_scene.object_states()] == [o.class_name for o in spec.objects]
    obs = proxy_scene.observe(CameraRig.build(RigConfig(cameras=2, width=160, height=120)))
    assert obs.distractors == tuple(s.id for s in states)
    assert set(obs.object_classes) == {0, 1, 2}  # no class for a distractor
    assert any(np.isin(v.seg, obs.distractors).any() for v in obs.views)
    proxy_scene.load(SPEC)  # a scene without them has none
    assert (
        proxy_scene.distractor_states() == ()
        and proxy_scene.observe(CameraRig.build(RigConfig(cameras=1, width=80, height=60))).distractors == ()
    )


def test_a_distractor_added_after_a_removal_gets_an_id_of_its_own(proxy_scene):
    from smartx.sim.distractors import make_distractor

    proxy_scene.load(SPEC)
    rng = np.random.default_rng(0)
    ids = [proxy_scene.add_distractor(make_distractor(rng), (0.1 * k, 0.3, 0.05)) for k in range(3)]
    proxy_scene.remove_distractors([ids[0]])
    new = proxy_scene.add_distractor(make_distractor(rng), (0.0, -0.3, 0.05))
    assert new not in ids and [s.id for s in proxy_scene.distractor_states()] == [*ids[1:], new]
    proxy_scene.load(SPEC)  # a load starts the ids again
    assert proxy_scene.add_distractor(make_distractor(rng), (0.0, 0.3, 0.05)) == DISTRACTOR_IDS
    proxy_scene.load(SPEC)


def test_no_count_holds_distractors_and_the_hash_covers_them():
    spec = with_distractors()
    assert spec.ground_truth_counts() == SPEC.ground_truth_counts()
    assert spec.sha256() != SPEC.sha256()
    moved = replace(spec, distractors=(replace(spec.distractors[0], dims=(0.05, 0.05, 0.05)),))
    assert moved.sha256() != spec.sha256()
    assert replace(spec, distractors=()).sha256() == SPEC.sha256()  # without them: the hash it had


def test_the_schema_and_the_recipes_agree_on_each_shape():
    item = scene_schema()["$defs"]["distractor"]
    lengths = {
        rule["if"]["properties"]["shape"]["const"]: rule["then"]["properties"]["dims"]["minItems"]
        for rule in item["allOf"]
    }
    assert lengths == DIMS_LENGTH and set(item["properties"]["shape"]["enum"]) == set(SHAPES)


GOOD = {
    "shape": "box",
    "dims": [0.05, 0.04, 0.03],
    "rgba": [0.5, 0.5, 0.5, 1.0],
    "position": [0.3, 0.2, 0.015],
    "quaternion": [0.0, 0.0, 0.0, 1.0],
}


@pytest.mark.parametrize(
    "change, says",
    [
        ({"dims": [0.05, 0.04]}, "distractors[0].dims: [0.05, 0.04] is too short"),
        ({"shape": "cone"}, "distractors[0].shape: 'cone' is not one of"),
        ({"dims": [0.05, -0.04, 0.03]}, "distractors[0].dims[1]: -0.04 is less than the minimum"),
        ({"rgba": [2, 0, 0, 1]}, "distractors[0].rgba[0]: 2 is greater than the maximum"),
        ({"rgba": None}, "distractors[0]: 'rgba' is a required property"),
        ({"mass": 1.0}, "distractors[0]: unknown field 'mass'"),
        ({"position": [3.0, 0.0, 0.0]}, "distractors[0].position: (3, 0, 0) is off the table"),
        ({"quaternion": [0.0, 0.0, 0.0, 0.5]}, "distractors[0].quaternion: must have unit length"),
        (
            {"shape": "hull", "dims": [0.01, 0.02, 0.0] * 12},
            "distractors[0].dims: the hull's points lie in a plane",
        ),
    ],
)
def test_a_bad_distractor_is_one_line_naming_its_field(change, says):
    item = {k: v for k, v in {**GOOD, **change}.items() if v is not None}
    data = {**json.loads(SPEC.to_json()), "distractors": [item]}
    with pytest.raises(SmartxError) as e:
        SceneSpec.from_json(json.dumps(data), "s.json")
    assert str(e.value).startswith(f"s.json: {says}") and "\n" not in str(e.value), str(e.value)
    assert SceneSpec.from_json(json.dumps({**data, "distractors": [GOOD]})).distractors[0].shape == "box"


def test_a_backend_that_cannot_build_distractors_refuses_the_scene():
    check_backend(with_distractors(), "pybullet")
    check_backend(SPEC, "mujoco")
    with pytest.raises(
        SmartxError,
        match=r"^s.json: has 3 distractors .* which the mujoco backend cannot load; use --backend pybullet$",
    ):
        check_backend(with_distractors(), "mujoco", "s.json")


@pytest.mark.parametrize("backend", ["mujoco"])  # "mujoco" cases run last (conftest): its GL context
def test_mujoco_refuses_a_spec_with_distractors_in_one_line(backend):
    import importlib.util

    if importlib.util.find_spec("mujoco") is None:
        pytest.skip("mujoco is not installed")
    with open_scene(backend, BackendConfig(), resolve_catalogue(None, "proxy")) as scene:
        with pytest.raises(SmartxError, match="mujoco backend cannot load a scene with distractors") as e:
            scene.load(with_distractors())
        assert "\n" not in str(e.value)
        scene.load(SPEC)  # and loads the same clutter without them
        assert len(scene.object_states()) == 3


def test_generate_scenes_cli_refuses_bad_distractor_options(monkeypatch, tmp_path):
    out = tmp_path / "scenes"
    for args, says in (
        (
            ["--distractors", "2", "--backend", "mujoco"],
            "--distractors needs a backend that can add them (pybullet)",
        ),
        (["--distractors", "13"], "--distractors must be in 0..12, got 13"),
    ):
        code, _, err = run_main(
            monkeypatch, "generate-scenes", "--count", "1", "--objects", "proxy", "--out", str(out), *args
        )
        assert code == 2 and says in err and len(err.strip().splitlines()) == 1, err
        assert not out.exists()


def test_a_batch_with_other_distractors_is_not_kept(proxy_scene, tmp_path):
    generate_scenes(proxy_scene, tmp_path, "easy", 1, seed=7, object_set="proxy")
    with pytest.raises(SmartxError, match="0 distractors.*--distractors 2"):
        generate_scenes(proxy_scene, tmp_path, "easy", 1, 7, GeneratorSettings(distractors=2), "proxy")
