"""Sweeps with the oracle: fair pairs (equal no-push scores across strategies) and the
paper's fusion beside v2 in one run, with the error breakdown in the records and report."""

import pytest

from smartx.episode.loop import EpisodeConfig
from smartx.evaluation.report import write_report
from smartx.evaluation.sweep import SweepPlan, run_sweep
from smartx.sim.scene import ObjectSpec, SceneSpec


@pytest.fixture
def scenes(tmp_path, monkeypatch):
    monkeypatch.delenv("SMARTX_YCB_ROOT", raising=False)
    folder = tmp_path / "scenes"
    folder.mkdir()
    spec = SceneSpec(
        objects=(
            ObjectSpec("sugar_box", (0.0, 0.0, 0.025), (0.7071068, 0.0, 0.0, 0.7071068)),
            ObjectSpec("softball", (0.1, 0.05, 0.048), (0.0, 0.0, 0.0, 1.0)),
            ObjectSpec("tomato_soup_can", (-0.08, 0.06, 0.051), (0.0, 0.0, 0.0, 1.0)),
            ObjectSpec("foam_brick", (0.05, -0.1, 0.026), (0.0, 0.0, 0.0, 1.0)),
        ),
        level="easy",
        seed=0,
    )
    (folder / "scene_0000.json").write_text(spec.to_json())
    return folder


def test_strategies_start_from_the_same_no_push_recognition(scenes, tmp_path):
    base = EpisodeConfig(segmenter="oracle", max_steps=1, pictures=False, seed=5)
    plan = SweepPlan(strategies=("none", "random", "smart"), thresholds=(0.01,), budgets=(1,))
    records = run_sweep(scenes, tmp_path / "out", plan, base, None, objects="proxy")
    assert len({r["seed"] for r in records}) == 3  # each episode its own seed (pushes differ) ...
    assert {r["config"]["noise_seed"] for r in records} == {5}  # ... but one oracle noise
    first = [(r["step_counts"][0], r["step_breakdown"][0]) for r in records]
    assert all(f == first[0] for f in first), first
    assert all(r["motions"] == 1 for r in records if r["strategy"] != "none")
    # The reason: one view, one oracle output, whichever episode asks. Seeded by each
    # episode's own seed (as before), the same view's scores differ.
    import numpy as np

    from smartx.catalogue.classes import resolve_catalogue
    from smartx.perception.segmentation.oracle import OracleSegmenter
    from smartx.sim.camera import CameraRig
    from smartx.sim.config import BackendConfig, RigConfig
    from smartx.sim.scene import open_scene

    with open_scene("pybullet", BackendConfig(), resolve_catalogue(None, "proxy")) as scene:
        scene.load(SceneSpec.load(next(scenes.glob("*.json"))))
        obs = scene.observe(CameraRig.build(RigConfig(width=160, height=120)))
    scores = lambda seed: np.concatenate([i.scores for i in OracleSegmenter(seed=seed).segment(obs)])  # noqa: E731
    fair = [
        scores(EpisodeConfig(**{k: r["config"][k] for k in ("seed", "noise_seed")}).segmenter_seed)
        for r in records
    ]
    assert all(np.array_equal(f, fair[0]) for f in fair)
    unfair = [scores(r["seed"]) for r in records]
    assert not all(np.array_equal(u, unfair[0]) for u in unfair)


def test_paper_and_v2_fusion_side_by_side_with_the_breakdown(scenes, tmp_path):
    base = EpisodeConfig(segmenter="oracle", max_steps=0, pictures=False)
    plan = SweepPlan(strategies=("none",), fusions=("paper", "v2"))
    records = run_sweep(scenes, tmp_path / "out", plan, base, None, objects="proxy")
    assert sorted(r["setting"] for r in records) == ["-", "fusion=paper"]
    assert {r["config"]["fusion"] for r in records} == {"paper", "v2"}
    for r in records:
        b = r["breakdown"]
        assert set(b) == {
            "correct",
            "duplicate",
            "confusion",
            "fragment_merge",
            "phantom",
            "missed",
            "hidden",
        }
        assert (
            b["correct"] + b["confusion"] + b["fragment_merge"] + b["missed"] + b["hidden"] == 4
        )  # every true object once
        assert r["step_breakdown"] == [b]
    write_report(records, tmp_path / "out", {})
    md = (tmp_path / "out" / "summary.md").read_text()
    assert "Errors by kind" in md and "| fusion=paper |" in md
    assert (
        (tmp_path / "out" / "breakdown.csv")
        .read_text()
        .startswith("level,strategy,setting,correct,duplicate")
    )
