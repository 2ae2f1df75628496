"""Every scene file is checked against the shipped JSON Schema and the
physical checks, and a bad one is a one-line error naming the file and the field."""

import copy
import json
import math

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from smartx.core.errors import SmartxError
from smartx.sim.scene import MAX_OBJECTS, ObjectSpec, SceneSpec, scene_schema

GOOD = json.loads(
    SceneSpec(
        objects=(
            ObjectSpec("mug", (0.0, 0.0, 0.041), (0.0, 0.0, 0.0, 1.0)),
            ObjectSpec("banana", (0.1, -0.05, 0.02), (0.0, 0.0, 0.3826834, 0.9238795)),
        ),
        level="easy",
        seed=3,
    ).to_json()
)


def mutated(change):
    data = copy.deepcopy(GOOD)
    change(data)
    return data


def load(data, name="bad.json"):
    return SceneSpec.from_json(
        json.dumps(data), source=name
    )  # json.dumps writes NaN and Infinity as Python does


def test_the_schema_ships_in_the_package_and_a_written_scene_validates():
    from jsonschema import Draft202012Validator

    schema = scene_schema()
    Draft202012Validator.check_schema(schema)
    assert schema["properties"]["objects"]["maxItems"] == MAX_OBJECTS
    assert load(GOOD).objects[1].class_name == "banana"
    Draft202012Validator(schema).validate(GOOD)


@pytest.mark.parametrize(
    "change, field, says",
    [
        (lambda d: d["objects"][0].update(position=[math.nan, 0.0, 0.04]), "objects[0].position", "finite"),
        (
            lambda d: d["objects"][0].update(position=[0.0, math.inf, 0.04]),
            "objects[0].position[1]",
            "inf is greater than the maximum",
        ),
        (lambda d: d["objects"][1].update(position=[1e308, 0.0, 0.04]), "objects[1].position[0]", "maximum"),
        (
            lambda d: d["objects"][0].update(quaternion=[0.0, 0.0, 0.0, 0.0]),
            "objects[0].quaternion",
            "unit length",
        ),
        (
            lambda d: d["objects"][0].update(quaternion=[0.0, math.nan, 0.0, 1.0]),
            "objects[0].quaternion",
            "finite",
        ),
        (lambda d: d["objects"][0].update(position=[0.0, 0.0, -0.5]), "objects[0].position", "off the table"),
        (lambda d: d["objects"][0].update(position=[0.9, 0.0, 0.04]), "objects[0].position", "off the table"),
        (lambda d: d["workspace"].update(size_x=-1.5), "workspace.size_x", "minimum"),
        (lambda d: d["workspace"].update(size_x="wide"), "workspace.size_x", "not of type"),
        (lambda d: d.update(objects=[]), "objects", "0 objects"),
        (lambda d: d.update(objects=d["objects"] * 250), "objects", "500 objects"),
        (lambda d: d.update(colour="red"), "(top level)", "unknown field 'colour'"),
        (lambda d: d["objects"][0].update(mass=1.0), "objects[0]", "unknown field 'mass'"),
        (lambda d: d.update(level="insane"), "level", "is not one of"),
        (lambda d: d["objects"][0].update(class_name="unicorn"), "objects[0].class_name", "unicorn"),
        (lambda d: d["objects"][0].update(position=[0.0, 0.0]), "objects[0].position", "too short"),
        (lambda d: d.pop("schema_version"), "(top level)", "schema_version"),
    ],
)
def test_a_bad_scene_names_the_file_and_the_field(change, field, says):
    with pytest.raises(SmartxError) as err:
        load(mutated(change))
    assert str(err.value).startswith(f"bad.json: {field}: "), str(err.value)
    assert says in str(err.value) and "\n" not in str(err.value)


def test_binary_unreadable_and_huge_files_are_one_line_errors(tmp_path):
    (tmp_path / "png.json").write_bytes(b"\x89PNG\r\n\x1a\n\x00\xff\xfe")
    (tmp_path / "folder.json").mkdir()
    with open(tmp_path / "huge.json", "wb") as f:
        f.truncate(17 * 2**20)
    for name, says in (
        ("png.json", "not UTF-8"),
        ("folder.json", "is a folder"),
        ("huge.json", "too large"),
        ("missing.json", "does not exist"),
    ):
        with pytest.raises(SmartxError, match=says):
            SceneSpec.load(tmp_path / name)
    with pytest.raises(SmartxError, match="nested too deeply"):
        SceneSpec.from_json("[" * 100000 + "]" * 100000, "deep.json")


# ---- property: malformed and extreme scenes are a SmartxError or a sound SceneSpec ----

numbers = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(-(10**20), 10**20),
    st.sampled_from([0.0, -0.0, 1e-300, 1e308, 0.75, -0.05, 2.0]),
)
junk = st.one_of(
    st.none(),
    st.booleans(),
    numbers,
    st.text(max_size=8),
    st.lists(numbers, max_size=5),
    st.dictionaries(st.text(max_size=5), numbers, max_size=3),
)
paths = st.sampled_from(
    [
        ("objects", 0, "position", 0),
        ("objects", 0, "position", 2),
        ("objects", 1, "quaternion", 3),
        ("objects", 0, "quaternion"),
        ("objects", 1, "class_name"),
        ("workspace", "size_x"),
        ("workspace", "size_y"),
        ("level",),
        ("seed",),
        ("object_set",),
        ("schema_version",),
        ("objects",),
        ("removed",),
        ("generator",),
        ("backend",),
        ("extra",),
        ("objects", 0, "extra"),
    ]
)


def _set(data, path, value):
    node = data
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.tuples(paths, junk), min_size=1, max_size=4))
def test_malformed_and_extreme_scenes_are_refused_in_one_line_or_are_sound(edits):
    data = copy.deepcopy(GOOD)
    for path, value in edits:
        try:
            _set(data, path, value)
        except (TypeError, IndexError, KeyError):
            pass  # an earlier edit replaced the container: the scene is malformed enough
    try:
        spec = SceneSpec.from_json(json.dumps(data), source="h.json")
    except SmartxError as e:
        assert str(e).startswith("h.json: ") and "\n" not in str(e)
        return
    assert 1 <= len(spec.objects) <= MAX_OBJECTS
    for o in spec.objects:
        assert all(math.isfinite(v) for v in (*o.position, *o.quaternion))
        assert spec.workspace.contains(*o.position) and abs(math.hypot(*o.quaternion) - 1) <= 1e-3
    assert (
        SceneSpec.from_json(spec.to_json()).to_json() == spec.to_json()
    )  # what loads, writes back and loads again


def test_an_unreadable_scene_file_is_a_one_line_error(tmp_path, monkeypatch):
    from pathlib import Path

    path = tmp_path / "s.json"
    path.write_text(json.dumps(GOOD))

    def denied(self):
        raise PermissionError(13, "Permission denied", str(self))

    monkeypatch.setattr(Path, "read_bytes", denied)  # chmod 000 does not stop root
    with pytest.raises(SmartxError, match=r"s\.json: cannot be read \(Permission denied\)"):
        SceneSpec.load(path)
