"""Episodes on clutters with distractors (objects outside the catalogue): scoring ignores
them, the oracle labels the ones it sees ``other`` so recognition reports them as unknown
(never a catalogue class), a detection counted on one is a phantom, pushes move them, and
evaluate's rows and tables carry the unknown count (proxy objects, the oracle, small views)."""

from __future__ import annotations

import csv
from dataclasses import replace

import numpy as np
import pytest
from support import RIG, SPEC, with_distractors

from smartx.catalogue.classes import OTHER_INDEX, resolve_catalogue
from smartx.core.errors import SmartxError
from smartx.episode.explorer import Explorer
from smartx.episode.loop import EpisodeConfig, run_episode
from smartx.perception.segmentation.oracle import OracleSegmenter
from smartx.scoring.breakdown import breakdown
from smartx.sim.camera import CameraRig
from smartx.sim.config import BackendConfig
from smartx.sim.scene import Push, open_scene


@pytest.fixture(scope="module")
def proxies():
    return resolve_catalogue(None, "proxy")


@pytest.fixture(autouse=True)
def _no_ycb(monkeypatch):
    monkeypatch.delenv("SMARTX_YCB_ROOT", raising=False)


def _cfg(**kw) -> EpisodeConfig:
    return EpisodeConfig(
        **{
            "strategy": "none",
            "max_steps": 0,
            "segmenter": "oracle",
            "seed": 4,
            "pictures": False,
            "rig": RIG,
            "backend_config": BackendConfig(renderer="tiny"),
            **kw,
        }
    )


def test_an_oracle_look_scores_as_without_distractors_and_reports_them_unknown(proxies):
    plain = run_episode(SPEC, _cfg(), catalogue=proxies)
    mixed = run_episode(with_distractors(), _cfg(), catalogue=proxies)
    assert mixed["ground_truth"] == plain["ground_truth"] == SPEC.ground_truth_counts()
    assert mixed["score"] == plain["score"] and plain["score"]["f1"] == 1.0
    assert mixed["final_counts"] == plain["final_counts"]
    assert mixed["breakdown"] == plain["breakdown"] and mixed["breakdown"]["phantom"] == 0
    assert mixed["steps"][0]["unknown"] >= 1  # the corners in sight
    assert "unknown" not in plain["steps"][0]  # closed-set records stay as they were


def test_the_oracle_never_gives_a_distractor_a_catalogue_class(proxies):
    spec = with_distractors()
    with open_scene("pybullet", BackendConfig(renderer="tiny"), proxies) as scene:
        scene.load(spec)
        obs = scene.observe(CameraRig.build(RIG))
        plain = replace(obs, distractors=())  # their pixels, unlabelled: the oracle's old view
    found = 0
    for seed in range(5):
        for view, inst in zip(obs.views, OracleSegmenter(seed).segment(obs)):
            assert inst.class_probs.shape[1] == OTHER_INDEX + 1
            for mask, label in zip(inst.masks, inst.labels):
                on_distractor = np.isin(view.seg[mask], obs.distractors).mean() > 0.5
                assert (label == OTHER_INDEX) == on_distractor
                found += on_distractor
        assert all(i.class_probs.shape[1] == OTHER_INDEX for i in OracleSegmenter(seed).segment(plain))
    assert found


def test_a_push_moves_a_distractor_and_one_off_the_table_leaves(proxies):
    from smartx.sim.distractors import build_distractor
    from smartx.sim.pushing import remove_fallen

    spec = with_distractors()
    with Explorer(spec, _cfg(max_steps=1), catalogue=proxies) as ex:
        ex.reset()
        scene = ex.scene
        assert scene is not None
        x, y, _ = spec.distractors[1].position  # the sphere at (-0.3, 0.25): push it along +y
        record = ex.step(Push((x, y - 0.15), np.pi / 2, 0.15))
        assert record.push is not None, record.reason
        sphere = scene.distractor_states()[1]
        assert np.linalg.norm(np.subtract(sphere.position, spec.distractors[1].position)) > 0.005
        ep = ex.episode()
        assert ep["ground_truth"] == SPEC.ground_truth_counts() and ep["objects_lost"] == 0
        # one dropped beside the table falls, freezes and leaves; the others keep their ids
        extra = scene.add_distractor(build_distractor(spec.distractors[0].recipe()), (0.0, 0.8, 0.1))
        scene.settle_after_push()
        assert remove_fallen(scene, spec.workspace) == ()  # no object fell: nothing to score
        assert [s.id for s in scene.distractor_states()] == [100_000, 100_001, 100_002] and extra == 100_003


def test_a_detection_counted_on_a_distractor_is_a_phantom():
    truth = {0: "mug"}
    pixels = {(0, 0): {0: 900}, (0, 1): {100_000: 800, -1: 100}}
    b = breakdown([("mug", [(0, 0)]), ("bowl", [(0, 1)])], pixels, truth)
    assert [v.kind for v in b.objects] == ["correct", "phantom"] and b.counts["phantom"] == 1


def test_a_backend_that_cannot_load_distractors_is_refused_before_it_opens(proxies):
    with pytest.raises(SmartxError, match="which the mujoco backend cannot load"):
        Explorer(with_distractors(), _cfg(backend="mujoco"), catalogue=proxies)


def test_evaluate_reports_the_mean_unknown_count(tmp_path, proxies):
    from smartx.evaluation.report import write_report
    from smartx.evaluation.sweep import SweepPlan, run_sweep

    scenes = tmp_path / "scenes"
    scenes.mkdir()
    (scenes / "plain.json").write_text(SPEC.to_json())
    (scenes / "mixed.json").write_text(with_distractors().to_json())
    base = _cfg()
    records = run_sweep(
        scenes, tmp_path / "out", SweepPlan(strategies=("none",)), base, None, objects="proxy"
    )
    by = {r["scene"].rsplit("/", 1)[-1]: r for r in records}
    assert all(r["status"] == "ok" for r in records), records
    assert "step_unknown" not in by["plain.json"] and by["mixed.json"]["step_unknown"][0] >= 1
    assert by["mixed.json"]["ground_truth"] == by["plain.json"]["ground_truth"]
    unknown = by["mixed.json"]["step_unknown"][-1]
    write_report(records, tmp_path / "out", {"fingerprint": "f"})
    rows = list(csv.DictReader((tmp_path / "out" / "summary.csv").open()))
    (row,) = [r for r in rows if r["level"] == "all"]
    assert float(row["unknown"]) == pytest.approx(unknown / 2, abs=0.005)
    per_scene = {r["scene"]: r for r in csv.DictReader((tmp_path / "out" / "per_scene.csv").open())}
    assert float(per_scene["scenes/mixed"]["unknown none (-)"]) == unknown
    assert float(per_scene["scenes/plain"]["unknown none (-)"]) == 0
    assert "unknown" in (tmp_path / "out" / "summary.md").read_text()


def test_evaluate_refuses_distractor_scenes_on_mujoco_before_running(tmp_path):
    from smartx.evaluation.sweep import SweepPlan, run_sweep

    scenes = tmp_path / "scenes"
    scenes.mkdir()
    (scenes / "mixed.json").write_text(with_distractors().to_json())
    with pytest.raises(SmartxError, match="mixed.json: has 3 distractors"):
        run_sweep(
            scenes,
            tmp_path / "out",
            SweepPlan(strategies=("none",)),
            _cfg(backend="mujoco"),
            None,
            objects="proxy",
        )
    assert not (tmp_path / "out" / "results.jsonl").exists()


def test_explore_says_what_it_called_unknown_and_mujoco_refuses_in_one_line(monkeypatch, tmp_path):
    import json

    from support import run_main

    scene = tmp_path / "mixed.json"
    scene.write_text(with_distractors().to_json())
    common = ("--objects", "proxy", "--segmenter", "oracle", "--cameras", "2", "--max-steps", "0")
    code, out, err = run_main(
        monkeypatch, "explore", str(scene), *common, "--no-pictures", "--out", str(tmp_path / "ep")
    )
    assert code == 0, err
    unknown = json.loads((tmp_path / "ep" / "episode.json").read_text())["steps"][-1]["unknown"]
    assert unknown >= 1 and f"{unknown} unknown in the last look" in " ".join(out.split())
    code, _, err = run_main(
        monkeypatch, "explore", str(scene), *common, "--backend", "mujoco", "--out", str(tmp_path / "mj")
    )
    assert code == 2 and "which the mujoco backend cannot load" in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "mj" / "episode.json").exists()
