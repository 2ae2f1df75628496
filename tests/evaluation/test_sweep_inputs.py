"""evaluate checks every option before its first write, and reads its own files (sweep.json,
results.jsonl) as untrusted: a damaged one is one line naming the file and field."""

from __future__ import annotations

import json
import os
import sys

import pytest
from support import one_object_scene, run_main


def _args(tmp_path, *extra):
    scenes = tmp_path / "scenes"
    if not scenes.exists():
        scenes.mkdir()
        one_object_scene(scenes / "s.json")
    return (
        "evaluate", "--scenes", str(scenes), "--strategies", "none,random", "--max-steps", "2",
        "--segmenter", "oracle", "--objects", "proxy", "--cameras", "1", "--out", str(tmp_path / "ev"), *extra,
    )  # fmt: skip


@pytest.mark.parametrize(
    "extra, says",
    [
        (("--budgets", "-1"), "--budgets must be in 0..2 (--max-steps), got -1"),
        (("--budgets", "1000000000"), "--budgets must be in 0..2 (--max-steps), got 1000000000"),
        (("--workers", "100000"), "--workers must be in 1.."),
    ],
)
def test_a_bad_option_is_refused_before_sweep_json_is_written(tmp_path, monkeypatch, extra, says):
    code, _, err = run_main(monkeypatch, *_args(tmp_path, *extra))
    assert code == 2 and says in err and len(err.strip().splitlines()) == 1, err
    assert not (tmp_path / "ev").exists()


def test_executor_ray_without_ray_is_refused_before_anything_is_written(tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "ray", None)  # as if Ray were not installed
    code, _, err = run_main(monkeypatch, *_args(tmp_path, "--executor", "ray"))
    assert code == 2 and "needs Ray" in err, err
    assert not (tmp_path / "ev").exists()


def test_the_workers_cap_follows_the_core_count(tmp_path, monkeypatch):
    cap = 4 * (os.cpu_count() or 1)
    code, _, err = run_main(monkeypatch, *_args(tmp_path, "--workers", str(cap + 1)))
    assert code == 2 and f"--workers must be in 1..{cap}" in err, err


@pytest.fixture(scope="module")
def swept(tmp_path_factory):
    import pytest as _pytest

    root = tmp_path_factory.mktemp("swept")
    mp = _pytest.MonkeyPatch()
    try:
        code, _, err = run_main(mp, *_args(root, "--budgets", "1"))
    finally:
        mp.undo()
    assert code == 0, err
    return root / "ev"


def _copy(swept, tmp_path):
    import shutil

    out = tmp_path / "ev"
    shutil.copytree(swept, out)
    return out


@pytest.mark.slow
@pytest.mark.parametrize(
    "damage, says",
    [
        (lambda p: p.write_text("[1, 2]"), "sweep.json: expected a JSON object, got a list"),
        (lambda p: p.write_bytes(b"\xff\xfe{}"), "sweep.json: not UTF-8 text"),
        (lambda p: p.write_text('{"fingerprint": ' + "9" * 5000 + "}"), "sweep.json: a number too large"),
        (lambda p: p.write_text("[" * 100000 + "]" * 100000), "sweep.json: JSON nested too deeply"),
        (lambda p: p.write_text('{"fingerprint": [1]}'), "sweep.json: fingerprint"),
    ],
)
def test_a_damaged_sweep_json_is_one_line(swept, tmp_path, monkeypatch, damage, says):
    out = _copy(swept, tmp_path)
    damage(out / "sweep.json")
    before = {p.name: p.stat().st_mtime_ns for p in out.iterdir()}
    code, _, err = run_main(monkeypatch, "evaluate", "--report-only", "--out", str(out))
    assert code == 2 and says in err and len(err.strip().splitlines()) == 1, err
    assert {p.name: p.stat().st_mtime_ns for p in out.iterdir()} == before


@pytest.mark.slow
def test_a_results_record_with_only_its_key_and_fingerprint_is_reported_not_a_crash(
    swept, tmp_path, monkeypatch
):
    out = _copy(swept, tmp_path)
    rows = [json.loads(line) for line in (out / "results.jsonl").read_text().splitlines()]
    with open(out / "results.jsonl", "a") as f:
        f.write(json.dumps({"key": "x", "fingerprint": rows[0]["fingerprint"]}) + "\n")
    code, _, err = run_main(monkeypatch, "evaluate", "--report-only", "--out", str(out))
    assert code == 2 and "results.jsonl line" in err and len(err.strip().splitlines()) == 1, err
    assert "status" in err


@pytest.mark.slow
def test_the_budget_label_is_the_budget_that_ran(swept):
    rows = [json.loads(line) for line in (swept / "results.jsonl").read_text().splitlines()]
    assert {r["setting"] for r in rows if r["strategy"] == "random"} == {"budget=1,cameras=1"}
