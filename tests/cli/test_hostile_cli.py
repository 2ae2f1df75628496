"""Options and inputs a hostile or careless user gives the CLI: one line, the right exit code,
the right party named, nothing written, and at most the last 20 traceback files kept."""

from __future__ import annotations

import json
import tempfile

import pytest
from support import one_object_scene, run_main

from smartx.core.errors import SmartxError
from smartx.sim.scene import SceneSpec


def test_a_policy_that_raises_is_the_users_error_with_its_traceback_kept(tmp_path, monkeypatch):
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path / "tmp"))
    (tmp_path / "tmp").mkdir()
    scene = one_object_scene(tmp_path / "s.json")
    args = [
        "explore",
        str(scene),
        "--strategy",
        "policy:os:system",
        "--segmenter",
        "oracle",
        "--threshold",
        "0",
    ]
    code, _, err = run_main(
        monkeypatch, *args, "--objects", "proxy", "--no-pictures", "--out", str(tmp_path / "r")
    )
    assert code == 2, err
    line = err.strip()
    assert len(line.splitlines()) == 1 and "your policy policy:os:system raised TypeError" in line, err
    assert "internal error" not in line and "please report" not in line
    saved = list((tmp_path / "tmp").glob("smartx-traceback-*.txt"))
    assert len(saved) == 1 and "self.policy(obs, info)" in saved[0].read_text()


def test_at_most_the_last_20_traceback_files_are_kept(tmp_path, monkeypatch):

    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))
    for i in range(30):
        (tmp_path / f"smartx-traceback-old{i:02d}.txt").write_text("old\n")

    def boom(*a, **k):
        raise RuntimeError("a bug")

    monkeypatch.setattr("smartx.cli.main.check_cache", boom)
    code, _, err = run_main(monkeypatch, "generate-scenes", "--count", "1", "--out", str(tmp_path / "s"))
    assert code == 1 and "internal error: RuntimeError: a bug" in err, err
    kept = sorted(p.name for p in tmp_path.glob("smartx-traceback-*.txt"))
    assert (
        len(kept) == 20 and "smartx-traceback-old29.txt" in kept and "smartx-traceback-old00.txt" not in kept
    )


@pytest.mark.parametrize(
    "args, says",
    [
        (["--backend", ","], "--backend must be a comma-separated list of"),
        (["--robots", "nope"], "--robots must be a comma-separated list of gripper, ur5, got 'nope'"),
    ],
)
def test_bench_refuses_an_empty_or_unknown_list_before_measuring(tmp_path, monkeypatch, args, says):
    import smartx.evaluation.bench as bench

    monkeypatch.setattr(bench, "run_bench", lambda *a, **k: pytest.fail("measured before checking"))
    code, _, err = run_main(monkeypatch, "bench", *args, "--json", str(tmp_path / "b.json"))
    assert code == 2 and says in err and len(err.strip().splitlines()) == 1, err
    assert not (tmp_path / "b.json").exists()


def _scene(objects) -> str:
    return json.dumps({**json.loads(SceneSpec(objects=()).to_json()), "objects": objects})


MUG = {"class_name": "mug", "position": [0.0, 0.0, 0.041], "quaternion": [0.0, 0.0, 0.0, 1.0]}


@pytest.mark.parametrize(
    "objects",
    [
        [MUG, MUG],  # the same object twice at one pose
        [MUG, {**MUG, "class_name": "banana"}, {**MUG, "class_name": "foam_brick"}],  # all at one point
    ],
)
def test_objects_that_start_inside_each_other_are_refused(tmp_path, monkeypatch, objects):
    with pytest.raises(SmartxError, match=r"objects\[0\] and objects\[1\] .* inside each other"):
        SceneSpec.from_json(_scene(objects), "s.json")
    path = tmp_path / "s.json"
    path.write_text(_scene(objects))
    out = tmp_path / "run"
    code, _, err = run_main(monkeypatch, "explore", str(path), "--objects", "proxy", "--out", str(out))
    assert code == 2 and "inside each other" in err and not out.exists(), err


def test_objects_side_by_side_are_fine():
    apart = {**MUG, "position": [0.2, 0.0, 0.041]}
    assert len(SceneSpec.from_json(_scene([MUG, apart])).objects) == 2
