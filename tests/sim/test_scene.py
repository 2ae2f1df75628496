"""SceneSpec files: JSON round trip and hash, one-line errors, seeded poses."""

import numpy as np
import pytest

from smartx.core.errors import SmartxError
from smartx.sim.generate import random_quaternion, scene_seed
from smartx.sim.scene import ObjectSpec, SceneSpec


def test_scene_spec_json_round_trip_and_hash():
    spec = SceneSpec(
        objects=(ObjectSpec("banana", (0.01, 0.02, 0.03), (0.0, 0.0, 0.0, 1.0)),), level="easy", seed=3
    )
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
        (
            '{"schema_version": 1, "objects": [{"class_name": "unicorn", "position": [0,0,0], "quaternion": [0,0,0,1]}]}',
            "unknown object class",
        ),
        (
            '{"schema_version": 1, "objects": [{"class_name": "banana", "position": [0,0], "quaternion": [0,0,0,1]}]}',
            r"objects\[0\]\.position: \[0, 0\] is too short",
        ),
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
