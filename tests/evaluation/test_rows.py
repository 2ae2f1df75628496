"""A results row is a ``SweepRow`` built from the typed episode record: it holds every key
and value ``run_job`` wrote when it copied them by hand (``golden/row.json``, made then from
the same scene and config), with ``schema_version`` the one key added; rows read back equal;
results files from before versions (no ``schema_version``) still read and resume, and a row
newer than this smartx is a one-line error naming the file and line."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from support import RIG, SPEC, one_object_scene

from smartx.core.errors import SmartxError
from smartx.core.host import host
from smartx.core.version import __version__
from smartx.episode.loop import EpisodeConfig
from smartx.evaluation.results import SweepRow, append_record, read_records
from smartx.evaluation.sweep import Job, run_job

GOLDEN = Path(__file__).parent / "golden"
CONFIG = EpisodeConfig(
    strategy="smart", threshold=0.0, max_steps=2, segmenter="oracle", seed=4, pictures=False, rig=RIG
)
ID = ("key", "fingerprint", "config_hash", "scene", "scene_sha256", "level", "strategy", "setting")


def _job(scene: Path) -> Job:
    return Job(str(scene), SPEC.sha256(), SPEC.level, "smart", "t=0", CONFIG, None, "proxy", "c0ffee", "f00d")


@pytest.fixture(scope="module")
def row(tmp_path_factory):
    scene = tmp_path_factory.mktemp("scene") / "scene.json"
    scene.write_text(SPEC.to_json())
    return run_job(_job(scene)), scene


def test_a_row_holds_every_key_and_value_run_job_copied_by_hand(row):
    new, scene = row
    old = json.loads((GOLDEN / "row.json").read_text())
    if new["renderer"] != old["renderer"]:
        pytest.skip(
            f"the golden row was rendered with {old['renderer']}, this machine uses {new['renderer']}"
        )
    assert new["status"] == "ok", new.get("error")
    assert set(new) == set(old) | {"schema_version"} and new["schema_version"] == 1
    assert new["scene"] == str(scene) and old["scene"] == "SCENE"
    assert new["config"] == json.loads(json.dumps(CONFIG.to_dict()))
    assert new["smartx_version"] == __version__ and new["host"] == host()
    skip = ("schema_version", "scene", "config", "smartx_version", "host", "seconds")
    assert {k: v for k, v in new.items() if k not in skip} == {k: v for k, v in old.items() if k not in skip}
    assert new["key"] == f"{SPEC.sha256()}|smart|t=0|c0ffee" and new["motions"] == len(new["step_counts"]) - 1


def test_a_row_reads_back_equal_and_writes_the_same_line(row):
    d = row[0]
    typed = SweepRow.from_dict(d)
    assert typed.status == "ok" and typed.finished is not None and typed.finished.tp == d["tp"]
    assert typed.to_dict() == d
    assert SweepRow.from_json(typed.to_json()) == typed
    assert typed.to_json() == json.dumps(d, sort_keys=True)  # the line append_record writes


def test_a_failed_row_has_the_error_and_nothing_of_a_result(tmp_path):
    d = run_job(_job(tmp_path / "missing.json"))
    assert list(d) == [*ID, "status", "error", "traceback", "schema_version"]
    assert d["status"] == "failed" and "does not exist" in d["error"] and "Traceback" in d["traceback"]
    typed = SweepRow.from_dict(d)
    assert typed.finished is None and typed.failure is not None and typed.failure.error == d["error"]
    assert SweepRow.from_json(typed.to_json()) == typed and typed.to_dict() == d


def test_a_line_without_schema_version_is_the_first_version(row, tmp_path):
    old = {k: v for k, v in row[0].items() if k not in ("schema_version", "step_look_counts")}
    results = tmp_path / "results.jsonl"
    results.write_text(json.dumps(old, sort_keys=True) + "\n")
    assert read_records(results) == [old]  # read as written, nothing added
    typed = SweepRow.from_dict(old)
    assert typed.schema_version == 1 and typed.finished is not None
    assert typed.finished.step_look_counts is None  # a field added since: None


def test_a_row_newer_than_this_smartx_is_a_one_line_error_naming_file_and_line(row, tmp_path):
    results = tmp_path / "results.jsonl"
    append_record(results, SweepRow.from_dict(row[0]))
    append_record(results, {**row[0], "schema_version": 2})
    with pytest.raises(SmartxError) as e:
        read_records(results)
    assert str(e.value) == (
        f"{results} line 2: schema_version 2 is newer than this smartx reads (1); upgrade smartx"
    )
    with pytest.raises(SmartxError, match="no 'status'"):
        SweepRow.from_dict({k: v for k, v in row[0].items() if k != "status"})


def test_a_sweep_resumes_from_a_results_file_written_before_versions(tmp_path):
    from smartx.evaluation.sweep import SweepPlan, run_sweep

    scenes = tmp_path / "scenes"
    scenes.mkdir()
    one_object_scene(scenes / "scene_0000.json")
    base = EpisodeConfig(segmenter="oracle", max_steps=1, pictures=False)
    plan = SweepPlan(strategies=("none",), cameras=(1,), budgets=(1,))
    out = tmp_path / "ev"
    first = run_sweep(scenes, out, plan, base, None, objects="proxy")
    results = out / "results.jsonl"
    old = [{k: v for k, v in r.items() if k != "schema_version"} for r in read_records(results)]
    results.write_text("".join(json.dumps(r, sort_keys=True) + "\n" for r in old))
    ran = []
    again = run_sweep(scenes, out, plan, base, None, objects="proxy", on_done=ran.append)
    assert len(first) == 1 and ran == [None] and again == old  # recorded: nothing ran again
