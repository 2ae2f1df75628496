import csv

import numpy as np
import pytest

from smartx.evaluation.report import paired_bootstrap, summarise, write_report
from smartx.evaluation.sweep import append_record, read_records


def rec(scene, level, strategy, setting, tp, fp, fn, motions):
    return {
        "key": f"{scene}|{strategy}|{setting}",
        "scene": scene,
        "scene_sha256": scene,
        "level": level,
        "strategy": strategy,
        "setting": setting,
        "status": "ok",
        "tp": tp,
        "fp": fp,
        "fn": fn,
        "motions": motions,
    }


RECORDS = [
    rec("a", "easy", "none", "-", 6, 4, 4, 0),
    rec("b", "hard", "none", "-", 10, 5, 10, 0),
    rec("a", "easy", "smart", "t=0.6", 9, 1, 1, 3),
    rec("b", "hard", "smart", "t=0.6", 16, 2, 4, 5),
    rec("a", "easy", "random", "t=0.6", 7, 3, 3, 4),
    rec("b", "hard", "random", "t=0.6", 11, 4, 9, 4),
    {
        "key": "c|smart|t=0.6",
        "scene": "c",
        "scene_sha256": "c",
        "level": "hard",
        "strategy": "smart",
        "setting": "t=0.6",
        "status": "failed",
        "error": "boom",
    },
]


def test_summary_sums_counts_before_computing_rates():
    rows = {(r.level, r.strategy, r.setting): r for r in summarise(RECORDS)}
    smart = rows[("all", "smart", "t=0.6")]
    # TP 25, FP 3, FN 5 -> P 25/28, R 25/30
    assert (smart.score.tp, smart.score.fp, smart.score.fn) == (25, 3, 5)
    assert np.isclose(smart.score.precision, 25 / 28) and np.isclose(smart.score.recall, 25 / 30)
    assert smart.motions == 4.0 and smart.episodes == 2 and smart.failed == 1
    easy = rows[("easy", "none", "-")]
    assert np.isclose(easy.score.f1, 2 * 0.6 * 0.6 / 1.2)
    assert rows[("random clutters", "smart", "t=0.6")].episodes == 2


def test_report_files_match_hand_computed_numbers(tmp_path):
    write_report(RECORDS, tmp_path, {"fingerprint": "x"})
    rows = list(csv.DictReader(open(tmp_path / "summary.csv")))
    assert {"level", "strategy", "setting", "P", "R", "F1", "motions", "episodes"} <= set(rows[0])
    smart_all = next(r for r in rows if r["level"] == "all" and r["strategy"] == "smart")
    assert float(smart_all["P"]) == pytest.approx(100 * 25 / 28, abs=0.01)
    assert float(smart_all["F1"]) == pytest.approx(100 * 2 * 25 / (2 * 25 + 3 + 5), abs=0.01)
    assert "Table I" in (tmp_path / "summary.md").read_text()
    for png in ("fig6_precision_recall_by_level.png", "tradeoff_random_clutters.png"):
        assert (tmp_path / png).stat().st_size > 1000


def test_paired_bootstrap_interval_brackets_the_point_estimate():
    res = paired_bootstrap(RECORDS, "smart", "random", "t=0.6")
    f1 = lambda tp, fp, fn: 2 * tp / (2 * tp + fp + fn)
    assert res["f1_diff"] == pytest.approx(f1(25, 3, 5) - f1(18, 7, 12))
    assert res["ci95"][0] <= res["f1_diff"] <= res["ci95"][1]
    assert res["ci95"][0] > 0  # smart wins on both scenes, so every resample favours it
    assert paired_bootstrap(RECORDS, "smart", "sce-random", "t=0.6") is None


def test_results_file_ignores_a_torn_last_line(tmp_path):
    path = tmp_path / "results.jsonl"
    append_record(path, RECORDS[0])
    with open(path, "a") as f:
        f.write('{"key": "half')
    assert [r["key"] for r in read_records(path)] == [RECORDS[0]["key"]]


def stepped(scene, strategy, setting, step_counts, truth):
    """A record with per-step counts; the final score is the last step's."""
    from smartx.scoring.metrics import score_counts

    s = score_counts(step_counts[-1], truth)
    r = rec(scene, "easy", strategy, setting, s.tp, s.fp, s.fn, len(step_counts) - 1)
    return {**r, "step_counts": step_counts, "step_truth": [truth] * len(step_counts)}


TRUTH = {"mug": 2, "bowl": 1}
STEPPED = [
    # smart finds the second mug after one push, then stops
    stepped("a", "smart", "t=0.5", [{"mug": 1}, {"mug": 2}], TRUTH),
    stepped("b", "smart", "t=0.5", [{"bowl": 1}, {"bowl": 1, "mug": 1}], TRUTH),
    # random needs both of its pushes, and over-counts bowls on the way
    stepped("a", "random", "budget=2", [{"mug": 1}, {"mug": 1, "bowl": 2}, {"mug": 2, "bowl": 1}], TRUTH),
    stepped("b", "random", "budget=2", [{"bowl": 1}, {"bowl": 1}, {"bowl": 1}], TRUTH),
]


def test_anytime_curves_score_each_prefix_and_carry_the_last_counts():
    from smartx.scoring.anytime import anytime_curves

    pts = {(p.strategy, p.budget): p for p in anytime_curves(STEPPED, levels=("all",))}
    # smart after 0 pushes: a {mug 1} -> TP 1 FN 2; b {bowl 1} -> TP 1 FN 2
    assert (pts[("smart", 0)].score.tp, pts[("smart", 0)].score.fn) == (2, 4)
    # after 1 push: a TP 2 FN 1, b TP 2 FN 1; smart made no second push, so k=2 is not on its curve
    assert (pts[("smart", 1)].score.tp, pts[("smart", 1)].score.fn) == (4, 2) and ("smart", 2) not in pts
    # random after 1 push: a {mug 1, bowl 2}: TP 2 FP 1 FN 1; b TP 1 FN 2
    r1 = pts[("random", 1)].score
    assert (r1.tp, r1.fp, r1.fn) == (3, 1, 3)
    assert pts[("random", 2)].pushes == 2.0 and pts[("random", 2)].episodes == 2


def test_anytime_comparison_cuts_both_strategies_at_each_budget(tmp_path):
    from smartx.evaluation.report import anytime_comparisons

    comps = {(c["level"], c["budget"]): c for c in anytime_comparisons(STEPPED)}
    f1 = lambda tp, fp, fn: 2 * tp / (2 * tp + fp + fn)
    # k=1: smart TP 4 FP 0 FN 2 against random TP 3 FP 1 FN 3
    assert comps[("all", 1)]["f1_diff"] == pytest.approx(f1(4, 0, 2) - f1(3, 1, 3))
    # k=2: smart keeps its counts after stopping; random TP 4 FP 0 FN 2 too -> no difference
    assert comps[("all", 2)]["f1_diff"] == pytest.approx(0.0)
    write_report(STEPPED, tmp_path, {"fingerprint": "x"})
    assert "Anytime F1" in (tmp_path / "summary.md").read_text()
    rows = list(csv.DictReader(open(tmp_path / "anytime.csv")))
    assert {r["budget"] for r in rows if r["strategy"] == "random"} == {"0", "1", "2"}
    assert (tmp_path / "anytime_random_clutters.png").stat().st_size > 1000


def test_strategies_are_paired_only_under_the_same_cameras_and_fusion():
    from smartx.evaluation.report import anytime_comparisons, comparisons

    two = [{**r, "setting": r["setting"] + ",cameras=2"} for r in STEPPED]
    nopush = [
        stepped(sc, "none", st, [c], TRUTH)
        for sc, st, c in (
            ("a", "-", {"mug": 1}),
            ("b", "-", {"bowl": 1}),
            ("a", "cameras=2", {"mug": 2}),
            ("b", "cameras=2", {}),
        )
    ]
    records = STEPPED + two + nopush
    pairs = {(c["setting"], c["b_setting"]) for c in anytime_comparisons(records)}
    assert pairs == {("t=0.5", "budget=2"), ("t=0.5,cameras=2", "budget=2,cameras=2")}
    against_none = {(c["setting"], c["b_setting"]) for c in comparisons(records) if c["b"] == "none"}
    assert against_none == {("t=0.5", "-"), ("t=0.5,cameras=2", "cameras=2")}


def test_fusion_v2_is_compared_with_its_paper_twin_on_the_same_scenes(tmp_path):
    from smartx.evaluation.report import comparisons

    paper = [
        rec("a", "easy", "none", "fusion=paper", 6, 6, 4, 0),
        rec("b", "hard", "none", "fusion=paper", 10, 9, 10, 0),
    ]
    comps = [
        c for c in comparisons(RECORDS + paper) if c["b_setting"] == "fusion=paper" and c["level"] == "all"
    ]
    assert len(comps) == 1 and (comps[0]["a"], comps[0]["setting"]) == ("none", "-")
    f1 = lambda tp, fp, fn: 2 * tp / (2 * tp + fp + fn)
    # v2 (the records' "-"): TP 16 FP 9 FN 14; paper: TP 16 FP 15 FN 14
    assert comps[0]["f1_diff"] == pytest.approx(f1(16, 9, 14) - f1(16, 15, 14))
    write_report(RECORDS + paper, tmp_path, {"fingerprint": "x"})
    assert "| all | none (-) | none (fusion=paper) |" in (tmp_path / "summary.md").read_text()


def test_a_variant_of_smart_is_compared_with_smart_at_every_budget(tmp_path):
    from smartx.evaluation.report import anytime_comparisons

    variant = [
        stepped("a", "smart-stack", "t=0.5", [{"mug": 1}, {"mug": 1}, {"mug": 2, "bowl": 1}], TRUTH),
        stepped("b", "smart-stack", "t=0.5", [{"bowl": 1}, {"bowl": 1, "mug": 2}], TRUTH),
    ]
    comps = {
        (c["b"], c["budget"]): c
        for c in anytime_comparisons(STEPPED + variant)
        if c["a"] == "smart-stack" and c["level"] == "all"
    }
    f1 = lambda tp, fp, fn: 2 * tp / (2 * tp + fp + fn)
    # k=1: the variant TP 4 FP 0 FN 2 (a mug 1; b bowl 1, mug 2) against smart TP 4 FP 0 FN 2 -> 0
    assert comps[("smart", 1)]["f1_diff"] == pytest.approx(0.0)
    # k=2: the variant's a finds everything (TP 3), smart's a stays at TP 2; b the same (TP 3 vs 2)
    assert comps[("smart", 2)]["f1_diff"] == pytest.approx(f1(6, 0, 0) - f1(4, 0, 2))
    assert ("smart", 3) not in comps  # neither made a third push
    write_report(STEPPED + variant, tmp_path, {"fingerprint": "x"})
    assert "| smart-stack (t=0.5) | smart (t=0.5) | 2 |" in (tmp_path / "summary.md").read_text()


def test_stop_rules_replayed_stop_at_the_first_step_under_the_threshold():
    from smartx.scoring.anytime import replay_stop_rules, stop_step

    assert (
        stop_step([2.5, 1.9, 2.2], 2.0) == 1
        and stop_step([2.5, 2.1], 2.0) == 1
        and stop_step([1.0], 2.0) == 0
    )
    a = {
        **stepped("a", "smart", "t=0.01", [{"mug": 1}, {"mug": 2}, {"mug": 2, "bowl": 1}], TRUTH),
        "max_uncertainty": [3.0, 2.0, 1.0],
        "config": {"threshold": 0.01},
    }
    b = {
        **stepped("b", "smart", "t=0.01", [{"bowl": 1}, {"bowl": 1}, {"bowl": 1, "mug": 2}], TRUTH),
        "max_uncertainty": [1.5, 1.2, 1.1],
        "config": {"threshold": 0.01},
    }
    # an episode its own threshold stopped early is not a whole trajectory: left out
    c = {
        **stepped("c", "smart", "t=1.5", [{"mug": 2}], TRUTH),
        "max_uncertainty": [1.4],
        "config": {"threshold": 1.5},
    }
    pts = {
        p.threshold: p
        for p in replay_stop_rules([a, b, c], levels=("all",), quantiles=8)
        if p.statistic == "peak"
    }
    assert all(p.episodes == 2 for p in pts.values())
    # at t = 2.0 (strictly under), a stops at step 2 ({mug 2, bowl 1}: TP 3) and b at step 0 ({bowl 1}: TP 1 FN 2)
    p = pts[2.0]
    assert (p.score.tp, p.score.fp, p.score.fn, p.pushes) == (4, 0, 2, 1.0)
    # at t = 1.5, b runs one push further and still has one bowl
    p = pts[1.5]
    assert (p.score.tp, p.score.fn, p.pushes) == (4, 2, 1.5)


def test_count_change_rule_stops_once_the_recognised_counts_settle():
    from smartx.scoring.anytime import count_changes, replay_stop_rules

    steps = [
        {"mug": 1},
        {"mug": 2},
        {"mug": 2, "bowl": 1},
        {"mug": 2, "bowl": 1},
        {"bowl": 1, "mug": 2},
        {"mug": 1, "bowl": 1},
    ]
    assert count_changes(steps, 1) == [float("inf"), 1.0, 1.0, 0.0, 0.0, 1.0]
    assert count_changes(steps, 2) == [float("inf"), float("inf"), 2.0, 1.0, 0.0, 1.0]
    a = {
        **stepped("a", "smart", "t=0.01", steps[:5], TRUTH),
        "max_uncertainty": [3.0, 2.0, 1.0, 1.0, 1.0],
        "config": {"threshold": 0.01},
    }
    pts = {p.threshold: p for p in replay_stop_rules([a], levels=("all",)) if p.statistic == "count-change-2"}
    # stop when no object changed over the last two pushes: after push 4
    assert pts[1.0].pushes == 4.0


def test_errors_by_kind_are_summed_per_strategy_after_each_push(tmp_path):
    from smartx.evaluation.report import breakdown_by_push

    def stepped(scene, strategy, steps):
        r = rec(scene, "hard", strategy, "t=0", 1, 0, 0, len(steps) - 1)
        return {**r, "breakdown": steps[-1], "step_breakdown": steps}

    records = [
        stepped("a", "smart", [{"correct": 3, "hidden": 2}, {"correct": 4, "hidden": 1}, {"correct": 5}]),
        stepped("b", "smart", [{"correct": 2, "missed": 1, "hidden": 1}, {"correct": 3, "missed": 1}]),
        stepped("a", "random", [{"correct": 3, "hidden": 2}, {"correct": 3, "hidden": 2, "duplicate": 1}]),
    ]
    rows = {(r.strategy, r.pushes): r for r in breakdown_by_push(records)}
    assert rows[("smart", 0)].counts["hidden"] == 3 and rows[("smart", 0)].episodes == 2
    assert rows[("smart", 1)].counts == {**rows[("smart", 1)].counts, "correct": 7, "hidden": 1, "missed": 1}
    assert (
        rows[("smart", 2)].episodes == 1 and rows[("smart", 2)].counts["correct"] == 5
    )  # b stopped after one push
    assert rows[("random", 1)].counts["duplicate"] == 1 and ("random", 2) not in rows
    write_report(records, tmp_path, {"fingerprint": "x"})
    table = list(csv.DictReader(open(tmp_path / "breakdown_steps.csv")))
    assert [(r["strategy"], r["pushes"], r["hidden"]) for r in table] == [
        ("random", "0", "2"),
        ("random", "1", "2"),
        ("smart", "0", "3"),
        ("smart", "1", "1"),
        ("smart", "2", "0"),
    ]
    assert "Errors by kind after k pushes" in (tmp_path / "summary.md").read_text()
    assert (tmp_path / "breakdown_steps.png").stat().st_size > 1000


def test_the_breakdown_figure_says_how_many_episodes_each_bar_sums(monkeypatch, tmp_path):
    import smartx.evaluation.report as report
    from smartx.evaluation.report import StepBreakdownRow, breakdown_by_push_figure

    figures = []
    monkeypatch.setattr(report, "_save", lambda fig, path: figures.append(fig) or path)
    rows = [StepBreakdownRow("smart", "-", k, {"hidden": 3 - k}, n) for k, n in enumerate((4, 3, 1))]
    breakdown_by_push_figure(rows, tmp_path / "b.png")
    (ax,) = [a for a in figures[0].axes if a.patches]
    assert [t.get_text() for t in ax.texts] == ["n=4", "n=3", "n=1"]


def test_reports_order_and_group_the_levels_the_generator_knows():
    from smartx.evaluation import per_scene, report
    from smartx.scoring.anytime import in_level
    from smartx.sim.generate import LEVELS, RANDOM_LEVELS
    from smartx.training.dataset import ALL_LEVELS

    assert report.LEVEL_ORDER == list(LEVELS) == list(ALL_LEVELS) == per_scene.LEVEL_ORDER[:-1]
    assert RANDOM_LEVELS == ("easy", "normal", "hard")  # challenging is arranged, not dropped at random
    assert [lv for lv in LEVELS if in_level({"level": lv}, "random clutters")] == list(RANDOM_LEVELS)


def test_the_summary_says_what_the_segmenter_ran_in_not_what_the_host_could(tmp_path):
    """A BF16 host running OpenVINO's INT8 IR: the header names the records' precision."""
    ran = [dict(r, segmenter={"precision": "int8+fp32", "runtime": "openvino"}) for r in RECORDS]
    meta = {"fingerprint": "x", "host": {"cpu": "Some CPU", "bf16": True}}
    write_report(ran, tmp_path, meta)
    assert "measured on Some CPU, int8+fp32 (openvino) segmenter" in (tmp_path / "summary.md").read_text()
    write_report(RECORDS, tmp_path, meta)  # records without a precision: the host's rule
    assert "measured on Some CPU, bf16 segmenter" in (tmp_path / "summary.md").read_text()
