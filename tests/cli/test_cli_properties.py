"""Property-based: malformed and extreme CLI options and scene files end in
success or a one-line error with exit code 2 — never a traceback, never exit 1 — and a
refused command writes nothing."""

import copy
import json
import math
import tempfile
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from support import one_object_scene, run_main

from smartx.sim.scene import ObjectSpec, SceneSpec

pytestmark = pytest.mark.slow

FAST = settings(
    max_examples=25,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)


def _listing(root: Path) -> list[str]:
    return sorted(str(p.relative_to(root)) for p in root.rglob("*"))


def _check(monkeypatch, root: Path, args: list[str], out: Path) -> None:
    before = _listing(root)
    code, stdout, err = run_main(monkeypatch, *args)
    assert "Traceback" not in err + stdout and "internal error" not in err, err
    assert code in (0, 2), (args, code, err, stdout[-2000:])
    if code == 2:
        assert _listing(root) == before, args  # refused: nothing written
        assert "error" in err.lower(), err
    else:
        assert out.is_dir()


# options for `evaluate`: the valid choices are cheap (one scene, one camera, no pushes or one)
evaluate_options = st.fixed_dictionaries(
    {
        "--strategies": st.sampled_from(["none", "none,random", "bogus", "", ",", "none,none"]),
        "--thresholds": st.sampled_from(
            ["0.6", "0", "99.9", "-1", "100", "nan", "inf", "1e308", "", "a,b", "0.6,,2"]
        ),
        "--budgets": st.sampled_from([None, "1", "0", "-1", "x", ""]),
        "--cameras": st.sampled_from(["1", "0", "6", "x", "1,1", "-1"]),
        "--max-steps": st.sampled_from(["0", "1", "-1", "201", "abc", "1.5", "99999999999999999999"]),
        "--seed": st.sampled_from(["0", "4294967295", "4294967296", "-1", "x", "1e3"]),
        "--workers": st.sampled_from(["1", "0", "-2", "two"]),
        "--executor": st.sampled_from(["local", "spark"]),
        "--backend": st.sampled_from(["pybullet", "foo", ""]),
        "--segmenter": st.sampled_from(["oracle", "nope"]),
        "--tilt": st.sampled_from(["30", "79.9", "80", "-1", "nan"]),
        "--image-size": st.sampled_from(["640x480", "10x10", "640"]),
        "--merge-h": st.sampled_from([None, "0.01", "0", "-1", "nan", "inf"]),
    }
)


@FAST
@given(options=evaluate_options)
def test_evaluate_options_succeed_or_are_refused_in_one_line(tmp_path_factory, monkeypatch, options):
    monkeypatch.delenv("SMARTX_YCB_ROOT", raising=False)
    root = Path(tempfile.mkdtemp(dir=tmp_path_factory.getbasetemp()))
    (root / "scenes").mkdir()
    one_object_scene(root / "scenes" / "s.json")
    out = root / "ev"
    args = ["evaluate", "--scenes", str(root / "scenes"), "--objects", "proxy", "--out", str(out)]
    for k, v in options.items():
        if v is not None:
            args += [k, v]
    _check(monkeypatch, root, args, out)


GOOD = json.loads(
    SceneSpec(
        objects=(ObjectSpec("mug", (0.0, 0.0, 0.041), (0.0, 0.0, 0.0, 1.0)),), level="easy", seed=0
    ).to_json()
)
scene_edits = st.lists(
    st.tuples(
        st.sampled_from(
            [
                ("objects", 0, "position", 2),
                ("objects", 0, "quaternion", 0),
                ("objects", 0, "class_name"),
                ("workspace", "size_x"),
                ("level",),
                ("objects",),
                ("extra",),
                ("seed",),
            ]
        ),
        st.one_of(
            st.floats(),
            st.integers(-(10**30), 10**30),
            st.text(max_size=6),
            st.none(),
            st.lists(st.floats(), max_size=4),
        ),
    ),
    max_size=2,
)
explore_options = st.fixed_dictionaries(
    {
        "--strategy": st.sampled_from(["none", "random", "foo"]),
        "--threshold": st.sampled_from(["0.6", "-1", "nan", "inf", "x"]),
        "--max-steps": st.sampled_from(["0", "-1", "201", "x"]),
        "--budget": st.sampled_from([None, "0", "-1", "x"]),
        "--cameras": st.sampled_from(["1", "0", "6", "x"]),
        "--seed": st.sampled_from(["0", "-1", "4294967296"]),
    }
)


@FAST
@given(edits=scene_edits, raw=st.one_of(st.none(), st.binary(max_size=64)), options=explore_options)
def test_explore_on_malformed_scenes_and_options_succeeds_or_is_refused_in_one_line(
    tmp_path_factory, monkeypatch, edits, raw, options
):
    monkeypatch.delenv("SMARTX_YCB_ROOT", raising=False)
    root = Path(tempfile.mkdtemp(dir=tmp_path_factory.getbasetemp()))
    data = copy.deepcopy(GOOD)
    for path, value in edits:
        try:
            node = data
            for key in path[:-1]:
                node = node[key]
            node[path[-1]] = value
        except (TypeError, IndexError, KeyError):
            pass  # an earlier edit replaced the container: malformed enough
    scene = root / "s.json"
    scene.write_bytes(raw if raw is not None else json.dumps(data).encode())
    out = root / "run"
    args = [
        "explore",
        str(scene),
        "--segmenter",
        "oracle",
        "--objects",
        "proxy",
        "--no-pictures",
        "--out",
        str(out),
    ]
    for k, v in options.items():
        if v is not None:
            args += [k, v]
    _check(monkeypatch, root, args, out)
    if (out / "episode.json").exists():
        assert all(math.isfinite(v) for o in json.loads(scene.read_text())["objects"] for v in o["position"])
