"""core.safe_io's JSON reader: every way a file someone else made can fail to be JSON, or be
the wrong JSON, is one SmartxError naming the file."""

from __future__ import annotations

import os

import pytest

from smartx.core.errors import SmartxError
from smartx.core.safe_io import fits, loads_json, read_json, read_json_lines


@pytest.mark.parametrize(
    "data, says",
    [
        (b'{"n": ' + b"9" * 5000 + b"}", "a number too large to read"),
        (b"[" * 100000 + b"]" * 100000, "JSON nested too deeply"),
        (b'{"a": "\xff\xfe"}', "not UTF-8 text"),
        (b"{oops", "not valid JSON"),
        (b"[1, 2]", "expected a JSON object, got a list"),
        (b'"text"', "expected a JSON object, got a string"),
        (b"null", "expected a JSON object, got null"),
        (b"3", "expected a JSON object, got a number"),
    ],
)
def test_every_failure_is_one_line_naming_the_file(tmp_path, data, says):
    path = tmp_path / "f.json"
    path.write_bytes(data)
    with pytest.raises(SmartxError, match=says) as e:
        read_json(path, "test file")
    assert str(e.value).startswith(str(path)) and "\n" not in str(e.value)


def test_a_folder_a_fifo_and_a_missing_file_say_what_they_are(tmp_path):
    (tmp_path / "dir.json").mkdir()
    os.mkfifo(tmp_path / "fifo.json")  # reading it would block: it must not be opened
    for name, says in (
        ("dir.json", "is a folder"),
        ("fifo.json", "not a regular file"),
        ("no.json", "does not exist"),
    ):
        with pytest.raises(SmartxError, match=says):
            read_json(tmp_path / name, "test file")


def test_a_file_over_the_size_cap_is_refused_before_it_is_read(tmp_path):
    (tmp_path / "big.json").write_bytes(b" " * 2000)
    with pytest.raises(SmartxError, match="2000 bytes is too large"):
        read_json(tmp_path / "big.json", "test file", max_bytes=1000)


def test_json_lines_keep_every_good_line_and_skip_torn_or_damaged_ones(tmp_path):
    path = tmp_path / "log.jsonl"
    path.write_bytes(b'{"a": 1}\n{"b": \n[1]\n\xff\xfe\n{"n": ' + b"9" * 5000 + b'}\n{"c": 3}\n{"d"')
    assert [row for _, row in read_json_lines(path)] == [{"a": 1}, {"c": 3}]


def test_fits_follows_the_annotations_json_can_hold():
    assert fits(1, float) and not fits(True, int) and not fits(1.5, int)
    assert fits({"a": 1}, dict[str, int]) and not fits({"a": "x"}, dict[str, int])
    assert fits(None, int | None) and fits([{"a": 1}], list[dict[str, int]]) and not fits([1], list[str])
    assert loads_json("[1]", "x", expect=None) == [1]
