"""generate-scenes keeps this batch's scenes and refuses to replace another batch's."""

from __future__ import annotations

import json

import pytest
from support import run_main

pytestmark = pytest.mark.slow


def _gen(monkeypatch, out, *args):
    return run_main(
        monkeypatch, "generate-scenes", "--count", "2", "--objects", "proxy", "--out", str(out), *args
    )


def _files(out):
    return {p.name: p.read_bytes() for p in sorted(out.glob("*.json"))}


@pytest.mark.parametrize(
    "args, says",
    [
        (["--level", "hard"], "level easy, seed"),
        (["--level", "easy", "--seed", "1"], "another batch's scene"),
    ],
)
def test_another_level_or_seed_is_refused_unless_overwrite(tmp_path, monkeypatch, args, says):
    out = tmp_path / "scenes"
    code, _, err = _gen(monkeypatch, out, "--level", "easy")
    assert code == 0, err
    before = _files(out)
    code, _, err = _gen(monkeypatch, out, *args)
    assert code == 2 and says in err and "--overwrite" in err and len(err.strip().splitlines()) == 1, err
    assert _files(out) == before
    code, _, err = _gen(monkeypatch, out, *args, "--overwrite")
    assert code == 0, err
    level = args[1]
    assert all(json.loads(b)["level"] == level for b in _files(out).values())


def test_the_same_batch_is_kept_and_a_damaged_file_is_refused(tmp_path, monkeypatch):
    out = tmp_path / "scenes"
    assert _gen(monkeypatch, out, "--level", "easy")[0] == 0
    before = _files(out)
    assert _gen(monkeypatch, out, "--level", "easy")[0] == 0
    assert _files(out) == before
    (out / "scene_0001.json").write_text("{torn")
    code, _, err = _gen(monkeypatch, out, "--level", "easy")
    assert code == 2 and "scene_0001.json" in err and "--overwrite" in err, err
    assert (out / "scene_0001.json").read_text() == "{torn"
