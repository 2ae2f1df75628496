"""Typed records write what the dict records wrote: ``golden/`` holds an episode.json and the
Explorer's step records made before the records were typed (same scene, config and pushes);
today's must hold every key and value of those, with ``schema_version`` the one key added
(timings and the smartx version excepted). Records read back equal themselves, and a push
reads back to the bit."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
from support import RIG, SPEC

from smartx.catalogue.classes import resolve_catalogue
from smartx.core.errors import SmartxError
from smartx.core.version import __version__
from smartx.episode.explorer import Explorer
from smartx.episode.loop import EpisodeConfig, run_episode
from smartx.episode.records import EpisodeRecord, StepRecord
from smartx.sim.scene import Push

GOLDEN = Path(__file__).parent / "golden"


def _cfg(**kw) -> EpisodeConfig:
    return EpisodeConfig(
        strategy="smart", threshold=0.0, max_steps=2, segmenter="oracle", seed=4, rig=RIG, **kw
    )


@pytest.fixture(scope="module")
def proxies():
    return resolve_catalogue(None, "proxy")


@pytest.fixture(scope="module")
def written(proxies, tmp_path_factory):
    """One episode run with pictures: (the returned dict, episode.json's text)."""
    out = tmp_path_factory.mktemp("episode")
    ep = run_episode(SPEC, _cfg(pictures=True), out=out, catalogue=proxies)
    return ep, (out / "episode.json").read_text()


def _without(d: dict, *keys: str) -> dict:
    return {k: v for k, v in d.items() if k not in keys}


def _same_as_golden(new: dict, old: dict, config: EpisodeConfig | None = None) -> None:
    """``new`` holds ``old``'s keys and values plus schema_version (timings aside)."""
    assert set(new) == set(old) | {"schema_version"} and new["schema_version"] == 1
    if config is not None:
        assert new["config"] == json.loads(json.dumps(config.to_dict()))  # the config another helper may grow
        assert new["smartx_version"] == __version__
    skip = ("schema_version", "timings", "seconds", "smartx_version", "config", "steps")
    assert _without(new, *skip) == _without(old, *skip)


def _skip_on_another_renderer(renderer: str, golden: str) -> None:
    if renderer != golden:  # other pixels, other numbers: the golden was made with this renderer
        pytest.skip(f"the golden records were rendered with {golden}, this machine renders with {renderer}")


def test_episode_json_holds_every_key_and_value_it_held_before(written):
    ep, text = written
    old = json.loads((GOLDEN / "episode.json").read_text())
    _skip_on_another_renderer(ep["renderer"], old["renderer"])
    new = json.loads(text)
    _same_as_golden(new, old, _cfg(pictures=True))
    assert len(new["steps"]) == len(old["steps"]) == 3
    for s_new, s_old in zip(new["steps"], old["steps"]):
        _same_as_golden(s_new, s_old)
        assert set(s_new["timings"]) == set(s_old["timings"])
    assert new["steps"][0]["picture"] == "step_00.png"
    assert json.loads(json.dumps(ep)) == new  # the returned dict is the file


def test_given_and_refused_pushes_are_recorded_as_before(proxies):
    old = json.loads((GOLDEN / "given_steps.json").read_text())
    with Explorer(SPEC, _cfg(pictures=False), catalogue=proxies) as ex:
        ex.reset()
        assert ex.scene is not None
        _skip_on_another_renderer(ex.scene.renderer, "egl")
        records = [ex.step(Push((0.0, 0.42), math.pi / 2, 0.3)), ex.step(Push((-0.2, 0.0), 0.0, 0.1))]
        records.append(ex.step(None))
    assert records[0].push is None and records[0].failed_pushes[0]["push"]["end"] == [0.0, 0.72]
    for record, s_old in zip(records, old, strict=True):
        s_new = record.to_dict()
        assert list(s_new) == [*s_old, "schema_version"]  # the key order too (the gym's info)
        _same_as_golden(s_new, s_old)
    assert records[1].pushed == Push((-0.2, 0.0), 0.0, 0.1) and records[2].pushed is None


def test_an_episode_record_reads_back_equal_and_writes_back_the_same_bytes(written):
    ep, text = written
    record = EpisodeRecord.from_json(text)
    assert record.to_json() == text
    assert EpisodeRecord.from_json(record.to_json()) == record
    assert EpisodeRecord.from_dict(ep) == record
    assert all(isinstance(s, StepRecord) for s in record.steps) and record.score.f1 == ep["score"]["f1"]


def test_a_step_record_reads_back_equal(written):
    for step in written[0]["steps"]:
        record = StepRecord.from_dict(step)
        assert StepRecord.from_json(record.to_json()) == record and record.to_dict() == step


def test_records_without_a_schema_version_are_the_first_one(written):
    data = json.loads(written[1])
    data.pop("schema_version")
    for s in data["steps"]:
        s.pop("schema_version")
    record = EpisodeRecord.from_dict(data)
    assert record.schema_version == 1 and all(s.schema_version == 1 for s in record.steps)


@pytest.mark.parametrize(
    "change, says",
    [
        (lambda d: d.update(schema_version=2), "episode.json: schema_version 2 is newer than this smartx"),
        (lambda d: d["steps"][1].update(schema_version=9), r"steps\[1\]: schema_version 9 is newer"),
        (lambda d: d.update(schema_version="1"), "schema_version must be a positive integer"),
        (lambda d: d.pop("score"), "episode.json: no 'score'"),
        (lambda d: d["scene"].pop("sha256"), "scene: no 'sha256'"),
    ],
)
def test_a_record_this_smartx_cannot_read_is_a_one_line_error(written, change, says):
    data = json.loads(written[1])
    change(data)
    with pytest.raises(SmartxError, match=says) as e:
        EpisodeRecord.from_json(json.dumps(data))
    assert "\n" not in str(e.value)
    with pytest.raises(SmartxError, match="not valid JSON"):
        EpisodeRecord.from_json("{")


# ---- one Push serialiser ---------------------------------------------------------------

PUSHES = [
    Push((0.04700000000000004, 0.020999999999999963), 1.7748143063874453, 0.1),
    Push((np.float64(-0.123456789), np.float64(0.3)), np.float64(-2.5), 0.14, 0.0123456789),
    Push((0.31, -0.2), 3 * math.pi / 2, 0.2),
]
# what explorer._push_dict (episode.json) and propose.push_dict (smartx recognise) wrote
EXACT = """\
{"start": [0.04700000000000004, 0.020999999999999963], "angle": 1.7748143063874453, "distance": 0.1, "height": 0.015, "end": [0.02674, 0.11893]}
{"start": [-0.123456789, 0.3], "angle": -2.5, "distance": 0.14, "height": 0.0123456789, "end": [-0.23562, 0.21621]}
{"start": [0.31, -0.2], "angle": 4.71238898038469, "distance": 0.2, "height": 0.015, "end": [0.31, -0.4]}
"""  # noqa: E501
ROUNDED = """\
{"start": [0.047, 0.021], "direction": [-0.202606, 0.97926], "angle": 1.774814, "distance": 0.1, "end": [0.02674, 0.11893], "height": 0.015}
{"start": [-0.12346, 0.3], "direction": [-0.801144, -0.598472], "angle": -2.5, "distance": 0.14, "end": [-0.23562, 0.21621], "height": 0.01235}
{"start": [0.31, -0.2], "direction": [-0.0, -1.0], "angle": 4.712389, "distance": 0.2, "end": [0.31, -0.4], "height": 0.015}
"""  # noqa: E501


def test_a_push_writes_the_bytes_both_old_serialisers_wrote():
    assert "".join(json.dumps(p.to_dict()) + "\n" for p in PUSHES) == EXACT
    assert "".join(json.dumps(p.to_dict(rounded=True)) + "\n" for p in PUSHES) == ROUNDED


def test_a_push_reads_back_to_the_bit():
    for push in PUSHES:
        back = Push.from_dict(json.loads(json.dumps(push.to_dict())))
        assert back == push and back.end == push.end
        assert all(type(v) is float for v in (*back.start, back.angle, back.distance, back.height))
    assert Push.from_dict({"start": [0, 1], "angle": 0, "distance": 0.1}).height == Push((0, 0), 0, 0).height


@pytest.mark.parametrize("bad", [{}, {"start": [0.0], "angle": 0.0, "distance": 0.1}, {"start": "ab"}, []])
def test_a_dict_that_is_no_push_is_a_one_line_error(bad):
    with pytest.raises(SmartxError, match="^push: not a push"):
        Push.from_dict(bad)
