"""Scenes with names: an optional SceneSpec ``name`` that labels the per-scene table
and figure of a report; unnamed scenes keep their files and hashes."""

from __future__ import annotations

import csv
import io
import json

import pytest

from smartx.core.errors import SmartxError
from smartx.evaluation.per_scene import per_scene, scene_labels
from smartx.evaluation.report import write_report
from smartx.sim.scene import ObjectSpec, SceneSpec, scene_schema

OBJECTS = (ObjectSpec("mug", (0.0, 0.0, 0.041), (0.0, 0.0, 0.0, 1.0)),)


def test_a_name_round_trips_and_does_not_change_the_identity():
    plain = SceneSpec(objects=OBJECTS, level="easy", seed=3)
    named = SceneSpec(objects=OBJECTS, level="easy", seed=3, name="kitchen pile 1")
    assert "name" not in json.loads(plain.to_json())  # unnamed files are what they were
    assert json.loads(named.to_json())["name"] == "kitchen pile 1"
    assert SceneSpec.from_json(named.to_json()) == named
    assert SceneSpec.from_json(plain.to_json()).name is None
    assert named.sha256() == plain.sha256()  # a label: renaming keeps episode seeds and result keys
    assert SceneSpec(objects=OBJECTS, level="easy", seed=4).sha256() != plain.sha256()
    assert "name" in scene_schema()["properties"]


@pytest.mark.parametrize(
    "name, says",
    [("", "non-empty"), ("two\nlines", "does not match"), ("x" * 81, "too long"), (7, "is not of type")],
)
def test_bad_names_are_refused_naming_the_field(name, says):
    data = json.loads(SceneSpec(objects=OBJECTS).to_json())
    data["name"] = name
    with pytest.raises(SmartxError) as e:
        SceneSpec.from_json(json.dumps(data), source="s.json")
    assert str(e.value).startswith("s.json: name:") and says in str(e.value)


def _rec(sha, path, strategy, tp, fp, fn, name=None, level="hard"):
    return {
        "key": f"{sha}|{strategy}|t=2",
        "scene": path,
        "scene_sha256": sha,
        "scene_name": name,
        "level": level,
        "strategy": strategy,
        "setting": "t=2",
        "status": "ok",
        "tp": tp,
        "fp": fp,
        "fn": fn,
        "motions": 2 if strategy != "none" else 0,
        "ground_truth": {"mug": tp + fn},
    }


RECORDS = [
    _rec("aaa111", "scenes/hard/scene_0000.json", "smart", 8, 1, 1, name="kitchen pile"),
    _rec("aaa111", "scenes/hard/scene_0000.json", "none", 6, 2, 3, name="kitchen pile"),
    _rec("bbb222", "scenes/hard/scene_0001.json", "smart", 5, 0, 5),
    _rec("ccc333", "imported/a.json", "smart", 4, 1, 0, name="twin", level="custom"),
    _rec("ddd444", "imported/b.json", "smart", 3, 0, 0, name="twin", level="custom"),
]


def test_labels_are_names_else_files_and_stay_unique():
    labels = scene_labels(RECORDS)
    assert labels["aaa111"] == "kitchen pile"
    assert labels["bbb222"] == "hard/scene_0001"
    assert labels["ccc333"] == "twin (ccc333)" and labels["ddd444"] == "twin (ddd444)"
    rows = per_scene(RECORDS)
    assert [r.label for r in rows] == ["hard/scene_0001", "kitchen pile", "twin (ccc333)", "twin (ddd444)"]
    kitchen = next(r for r in rows if r.label == "kitchen pile")
    assert kitchen.f1[("smart", "t=2")] == pytest.approx(16 / 18) and kitchen.objects == 9


def test_report_has_a_per_scene_table_and_figure_labelled_by_name(tmp_path):
    write_report(RECORDS, tmp_path, {})
    table = list(csv.DictReader(io.StringIO((tmp_path / "per_scene.csv").read_text())))
    assert [r["scene"] for r in table] == [
        "hard/scene_0001",
        "kitchen pile",
        "twin (ccc333)",
        "twin (ddd444)",
    ]
    kitchen = table[1]
    assert (
        kitchen["F1 smart (t=2)"] == f"{100 * 16 / 18:.1f}"
        and kitchen["F1 none (t=2)"] == f"{100 * 12 / 17:.1f}"
    )  # 2TP / (2TP + FP + FN)
    md = (tmp_path / "summary.md").read_text()
    assert "### Per scene" in md and "| kitchen pile | hard | 9 |" in md
    assert (tmp_path / "per_scene_f1.png").stat().st_size > 5_000


def test_challenging_figure_names_its_scenes(tmp_path, monkeypatch):
    """Fig. 8's x axis: the scenes' labels, not positions 1.0, 1.5, 2.0 ..."""
    import matplotlib.axes

    ticks = []
    real = matplotlib.axes.Axes.set_xticks

    def spy(self, positions, labels=None, **kw):
        ticks.append(list(labels) if labels is not None else None)
        return real(self, positions, labels, **kw)

    monkeypatch.setattr(matplotlib.axes.Axes, "set_xticks", spy)
    chal = [dict(r, level="challenging") for r in RECORDS[:3]] + [
        dict(_rec("eee555", "x/c.json", "random", 4, 0, 1), level="challenging")
    ]
    write_report(chal, tmp_path, {})
    assert ["hard/scene_0001", "kitchen pile", "x/c"] in ticks


@pytest.mark.slow
def test_evaluate_records_carry_the_scene_name(tmp_path):
    from smartx.episode.loop import EpisodeConfig
    from smartx.evaluation.results import read_records
    from smartx.evaluation.sweep import SweepPlan, run_sweep

    scenes = tmp_path / "scenes"
    scenes.mkdir()
    (scenes / "a.json").write_text(SceneSpec(objects=OBJECTS, level="easy", seed=0, name="one mug").to_json())
    (scenes / "b.json").write_text(
        SceneSpec(
            objects=(ObjectSpec("mug", (0.1, 0.0, 0.041), (0.0, 0.0, 0.0, 1.0)),), level="easy", seed=1
        ).to_json()
    )
    base = EpisodeConfig(segmenter="oracle", max_steps=0, pictures=False)
    run_sweep(scenes, tmp_path / "out", SweepPlan(strategies=("none",)), base, None, objects="proxy")
    records = read_records(tmp_path / "out" / "results.jsonl")
    assert {r["scene"].rsplit("/", 1)[-1]: r["scene_name"] for r in records} == {
        "a.json": "one mug",
        "b.json": None,
    }
    write_report(records, tmp_path / "out", {})  # what evaluate does after the sweep
    md = (tmp_path / "out" / "summary.md").read_text()
    assert "| one mug | easy |" in md and "| scenes/b | easy |" in md
