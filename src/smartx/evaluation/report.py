"""Tables and plots from evaluation records: the paper's Tables I-III, Fig. 6 and 8,
the accuracy-efficiency trade-off, per-scene spread and paired bootstrap intervals."""

from __future__ import annotations

import csv
import io
from collections import defaultdict
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from smartx.core.files import write_atomic, write_figure
from smartx.evaluation.results import final_unknown
from smartx.scoring.anytime import (
    RANDOM_LEVELS,
    AnytimePoint,
    ReplayPoint,
    anytime_curves,
    has_steps,
    in_level,
    prefix_score,
    replay_stop_rules,
)
from smartx.scoring.metrics import CountScore
from smartx.sim.generate import LEVELS

LEVEL_ORDER = list(LEVELS)
STRATEGY_ORDER = [
    "none",
    "random",
    "sce-random",
    "smart-paper",
    "smart",
    "smart-stack",
    "smart-memory",
    "smart-evidence",
]
NAMES = {
    "none": "Baseline",
    "random": "Random",
    "sce-random": "SCE+Random",
    "smart-paper": "Smart Explorer (paper's starts)",
    "smart": "Smart Explorer",
    "smart-stack": "Smart Explorer (pull to piles)",
    "smart-memory": "Smart Explorer (futile-push memory)",
    "smart-evidence": "Smart Explorer (aimed at likely errors)",
}


@dataclass(frozen=True)
class SummaryRow:
    level: str
    strategy: str
    setting: str
    score: CountScore
    motions: float
    episodes: int
    failed: int
    f1_mean: float
    f1_std: float
    objects_lost: int = 0  # pushed off the table over these episodes (counted as misses)
    unknown: float = 0.0  # mean over these episodes of what the last look called unknown (never counted)


def _order(key: str, order: list[str]) -> tuple[int, str]:
    return (order.index(key) if key in order else len(order), key)


def summarise(records: list[dict]) -> list[SummaryRow]:
    groups: dict[tuple[str, str, str], list[dict]] = defaultdict(list)
    for r in records:
        groups[(r["level"], r["strategy"], r["setting"])].append(r)
        if r["level"] in RANDOM_LEVELS:
            groups[("random clutters", r["strategy"], r["setting"])].append(r)
        groups[("all", r["strategy"], r["setting"])].append(r)
    rows = []
    for (level, strategy, setting), recs in groups.items():
        ok = [r for r in recs if r["status"] == "ok"]
        score = CountScore(sum(r["tp"] for r in ok), sum(r["fp"] for r in ok), sum(r["fn"] for r in ok))
        f1s = [CountScore(r["tp"], r["fp"], r["fn"]).f1 for r in ok]
        rows.append(
            SummaryRow(
                level,
                strategy,
                setting,
                score,
                float(np.mean([r["motions"] for r in ok])) if ok else 0.0,
                len(ok),
                len(recs) - len(ok),
                float(np.mean(f1s)) if f1s else 0.0,
                float(np.std(f1s)) if f1s else 0.0,
                sum(r.get("objects_lost", 0) for r in ok),
                float(np.mean([final_unknown(r) for r in ok])) if ok else 0.0,
            )
        )
    levels = LEVEL_ORDER + ["random clutters", "all"]
    return sorted(
        rows,
        key=lambda r: (
            _order(r.level, levels),
            r.setting != "-",
            r.setting,
            _order(r.strategy, STRATEGY_ORDER),
        ),
    )


def paired_bootstrap(
    records: list[dict],
    a: str,
    b: str,
    setting: str,
    b_setting: str | None = None,
    level: str | None = None,
    n: int = 2000,
    seed: int = 0,
    at: int | None = None,
):
    """95% interval of F1(a) - F1(b) over scenes resampled with replacement (paired by
    scene); ``at``: both cut after at most that many pushes (anytime.prefix_score)."""

    def by_scene(strategy, s):
        return {
            r["scene_sha256"]: r
            for r in records
            if r["strategy"] == strategy
            and r["setting"] == s
            and r["status"] == "ok"
            and in_level(r, level)
            and (at is None or has_steps(r))
        }

    def counts_of(r):
        if at is None:
            return [r["tp"], r["fp"], r["fn"]]
        sc = prefix_score(r, at)
        return [sc.tp, sc.fp, sc.fn]

    ra, rb = by_scene(a, setting), by_scene(b, b_setting or setting)
    common = sorted(set(ra) & set(rb))
    if len(common) < 2:
        return None
    counts = np.array([counts_of(ra[k]) + counts_of(rb[k]) for k in common], dtype=np.float64)
    rng = np.random.default_rng(seed)
    idx = rng.integers(0, len(common), size=(n, len(common)))
    sums = counts[idx].sum(axis=1)  # (n, 6)

    def f1(tp, fp, fn):
        return np.where(2 * tp + fp + fn > 0, 2 * tp / np.maximum(2 * tp + fp + fn, 1e-9), 0.0)

    diff = f1(sums[:, 0], sums[:, 1], sums[:, 2]) - f1(sums[:, 3], sums[:, 4], sums[:, 5])
    total = counts.sum(axis=0)
    point = float(f1(total[0], total[1], total[2]) - f1(total[3], total[4], total[5]))
    lo, hi = np.percentile(diff, [2.5, 97.5])
    res = {
        "a": a,
        "b": b,
        "setting": setting,
        "b_setting": b_setting or setting,
        "level": level or "all",
        "scenes": len(common),
        "f1_diff": point,
        "ci95": [float(lo), float(hi)],
    }
    return res if at is None else {**res, "budget": at}


def _conditions(setting: str) -> tuple[str, ...]:
    """What a setting says about how the scene is seen and recognised (cameras=, fusion=),
    not about the strategy's own knob (t=, budget=): only runs alike in it are paired."""
    return tuple(p for p in setting.split(",") if p != "-" and not p.startswith(("t=", "budget=")))


def _no_push_setting(setting: str) -> str:
    """The no-push baseline's setting beside ``setting``: "-", or its cameras=/fusion= parts."""
    return ",".join(_conditions(setting)) or "-"


def comparisons(records: list[dict]) -> list[dict]:
    settings = sorted({r["setting"] for r in records if r["strategy"] == "smart"})
    out = []
    for level in ("random clutters", "challenging", None):
        for s in settings:
            for other, other_setting in (
                ("random", s),
                ("sce-random", s),
                ("smart-paper", s),
                ("none", _no_push_setting(s)),
            ):
                res = paired_bootstrap(records, "smart", other, s, other_setting, level=level)
                if res:
                    out.append(res)
        out += _fusion_comparisons(records, level)
    return out


def _fusion_comparisons(records: list[dict], level: str | None) -> list[dict]:
    """Each strategy and setting under fusion v2 against its twin under the paper's
    rule (``evaluate --fusion paper,v2``), on the same scenes."""
    pairs = sorted({(r["strategy"], r["setting"]) for r in records})
    out = []
    for strategy, s in pairs:
        if "fusion=" in s:
            continue
        twin = "fusion=paper" if s == "-" else f"{s},fusion=paper"
        if (strategy, twin) in pairs:
            res = paired_bootstrap(records, strategy, strategy, s, twin, level=level)
            if res:
                out.append(res)
    return out


def anytime_comparisons(records: list[dict]) -> list[dict]:
    """Every uncertainty-driven strategy (smart, smart-paper, ...) against every
    fixed-budget run (setting ``budget=N``), both cut after k = 1..N pushes: equal effort
    at every k, from the same episodes; and every other driven strategy against smart of
    the same setting, k = 1 to the most pushes either made (a variant against its base)."""
    with_steps = [r for r in records if has_steps(r) and r["strategy"] != "none"]
    fixed = sorted({(r["strategy"], r["setting"]) for r in with_steps if r["setting"].startswith("budget=")})
    driven = sorted(
        {(r["strategy"], r["setting"]) for r in with_steps if not r["setting"].startswith("budget=")},
        key=lambda kv: (_order(kv[0], STRATEGY_ORDER[::-1]), kv[1]),
    )
    out = []
    for level in ("random clutters", "challenging", None):
        for a, s in driven:
            for other, other_setting in fixed:
                if _conditions(other_setting) != _conditions(s):
                    continue  # another rig or fusion: not a pair
                budget = int(other_setting.split(",")[0].split("=")[1])
                for k in range(1, budget + 1):
                    res = paired_bootstrap(records, a, other, s, other_setting, level=level, at=k)
                    if res:
                        out.append(res)
            if a != "smart" and ("smart", s) in driven:
                most = max(
                    len(r["step_counts"]) - 1
                    for r in with_steps
                    if r["strategy"] in (a, "smart") and r["setting"] == s
                )
                for k in range(1, most + 1):
                    res = paired_bootstrap(records, a, "smart", s, s, level=level, at=k)
                    if res:
                        out.append(res)
    return out


def _csv_text(rows: list[list]) -> str:
    buf = io.StringIO()
    csv.writer(buf, lineterminator="\n").writerows(rows)
    return buf.getvalue()


def _prf(score: CountScore) -> list[str]:
    """P, R and F1 in percent, as the CSV files write them."""
    return [f"{100 * score.precision:.2f}", f"{100 * score.recall:.2f}", f"{100 * score.f1:.2f}"]


def summary_csv(rows: list[SummaryRow]) -> str:
    out: list[list[str | int]] = [
        [
            "level",
            "strategy",
            "setting",
            "P",
            "R",
            "F1",
            "motions",
            "episodes",
            "failed",
            "F1_scene_mean",
            "F1_scene_std",
            "objects_lost",
        ]
    ]
    unknown = any(r.unknown for r in rows)  # a column where some look said unknown (open set)
    if unknown:
        out[0].append("unknown")
    for r in rows:
        if r.level == "random clutters":
            continue
        out.append(
            [
                r.level,
                r.strategy,
                r.setting,
                *_prf(r.score),
                f"{r.motions:.2f}",
                r.episodes,
                r.failed,
                f"{100 * r.f1_mean:.2f}",
                f"{100 * r.f1_std:.2f}",
                r.objects_lost,
                *([f"{r.unknown:.2f}"] if unknown else []),
            ]
        )
    return _csv_text(out)


def anytime_csv(points: list[AnytimePoint]) -> str:
    out = [["level", "strategy", "setting", "budget", "P", "R", "F1", "pushes", "episodes"]]
    out += [
        [p.level, p.strategy, p.setting, p.budget, *_prf(p.score), f"{p.pushes:.2f}", p.episodes]
        for p in points
    ]
    return _csv_text(out)


def stop_rules_csv(points: list[ReplayPoint]) -> str:
    out = [["level", "statistic", "threshold", "P", "R", "F1", "pushes", "episodes"]]
    out += [
        [p.level, p.statistic, f"{p.threshold:.4g}", *_prf(p.score), f"{p.pushes:.2f}", p.episodes]
        for p in points
    ]
    return _csv_text(out)


@dataclass(frozen=True)
class BreakdownRow:
    level: str
    strategy: str
    setting: str
    counts: dict[str, int]  # breakdown.KINDS -> summed over the episodes' last steps
    episodes: int


def breakdown_rows(records: list[dict]) -> list[BreakdownRow]:
    """Error kinds (breakdown.py) summed per level, strategy and setting, over the records
    that carry them (older records do not)."""
    from smartx.scoring.breakdown import add_counts

    groups: dict[tuple[str, str, str], list[dict]] = defaultdict(list)
    for r in records:
        if r["status"] != "ok" or not r.get("breakdown"):
            continue
        for level in (r["level"], "random clutters" if r["level"] in RANDOM_LEVELS else None, "all"):
            if level:
                groups[(level, r["strategy"], r["setting"])].append(r)
    rows = []
    for (level, strategy, setting), recs in groups.items():
        counts = add_counts(None, None)
        for r in recs:
            counts = add_counts(counts, r["breakdown"])
        rows.append(BreakdownRow(level, strategy, setting, counts, len(recs)))
    levels = LEVEL_ORDER + ["random clutters", "all"]
    return sorted(
        rows,
        key=lambda r: (
            _order(r.level, levels),
            r.setting != "-",
            r.setting,
            _order(r.strategy, STRATEGY_ORDER),
        ),
    )


@dataclass(frozen=True)
class StepBreakdownRow:
    strategy: str
    setting: str
    pushes: int  # the look after this many pushes
    counts: dict[str, int]  # breakdown.KINDS -> summed over the episodes that made that many pushes
    episodes: int


def breakdown_by_push(records: list[dict]) -> list[StepBreakdownRow]:
    """Error kinds of the look after k pushes, summed over all scenes per strategy and
    setting: what pushing changes (hidden objects uncovered, merged ones parted)."""
    from smartx.scoring.breakdown import add_counts

    groups: dict[tuple[str, str, int], list[dict[str, int]]] = defaultdict(list)
    for r in records:
        if r["status"] == "ok":
            for k, b in enumerate(r.get("step_breakdown") or []):
                groups[(r["strategy"], r["setting"], k)].append(b)
    rows = []
    for (strategy, setting, k), looks in groups.items():
        counts = add_counts(None, None)
        for b in looks:
            counts = add_counts(counts, b)
        rows.append(StepBreakdownRow(strategy, setting, k, counts, len(looks)))
    return sorted(
        rows, key=lambda r: (r.setting != "-", r.setting, _order(r.strategy, STRATEGY_ORDER), r.pushes)
    )


def breakdown_by_push_csv(rows: list[StepBreakdownRow]) -> str:
    from smartx.scoring.breakdown import KINDS

    out = [["strategy", "setting", "pushes", *KINDS, "episodes"]]
    out += [[r.strategy, r.setting, r.pushes, *(r.counts.get(k, 0) for k in KINDS), r.episodes] for r in rows]
    return _csv_text(out)


def breakdown_csv(rows: list[BreakdownRow]) -> str:
    from smartx.scoring.breakdown import KINDS

    out = [["level", "strategy", "setting", *KINDS, "episodes"]]
    out += [
        [r.level, r.strategy, r.setting, *(r.counts.get(k, 0) for k in KINDS), r.episodes]
        for r in rows
        if r.level != "random clutters"
    ]
    return _csv_text(out)


def _kinds_md(
    title: str,
    columns: list[str],
    rows: list[tuple[list[str], dict[str, int], int]],
    last: str,
    intro: str = "",
) -> list[str]:
    """A markdown table of error kinds (breakdown.KINDS): ``columns`` then the kinds then
    ``last``; each row (its first cells, its counts, the number in ``last``)."""
    from smartx.scoring.breakdown import KINDS

    lines = [f"### {title}", "", *([intro, ""] if intro else [])]
    lines += [
        "| " + " | ".join([*columns, *(k.replace("_", " ") for k in KINDS), last]) + " |",
        "|" + "---|" * (len(columns) + len(KINDS) + 1),
    ]
    lines += [
        "| " + " | ".join([*cells, *(str(counts.get(k, 0)) for k in KINDS), str(n)]) + " |"
        for cells, counts, n in rows
    ]
    return lines + [""]


def _breakdown_md(rows: Sequence[BreakdownRow]) -> list[str]:
    return _kinds_md(
        "Errors by kind at the last step (ground truth, scoring only: breakdown.py)",
        ["level", "method", "setting"],
        [([r.level, NAMES.get(r.strategy, r.strategy), r.setting], r.counts, r.episodes) for r in rows],
        "episodes",
        "Recognised objects that are correct, a duplicate of a true object already counted, a confusion (right object, wrong class) or a phantom (no single object's points); true objects merged into another's object, missed (in sight of some view) or hidden (under 150 pixels of a 640x480 view in every view: only a push can help).",
    )


def _breakdown_by_push_md(rows: Sequence[StepBreakdownRow]) -> list[str]:
    return _kinds_md(
        "Errors by kind after k pushes, all scenes (each look on its own; breakdown_steps.csv, breakdown_steps.png)",
        ["method", "setting", "pushes"],
        [([NAMES.get(r.strategy, r.strategy), r.setting, str(r.pushes)], r.counts, r.episodes) for r in rows],
        "looks",
    )


def _md_table(rows: list[SummaryRow], title: str) -> list[str]:
    unknown = any(r.unknown for r in rows)  # open set: the mean count the last look called unknown
    lines = [
        f"### {title}",
        "",
        "| Method | setting | P (%) | R (%) | F1 (%) | #Motions | episodes | per-scene F1 | objects lost |"
        + (" unknown |" if unknown else ""),
        "|---|---|---|---|---|---|---|---|---|" + ("---|" if unknown else ""),
    ]
    for r in rows:
        motions = "-" if r.strategy == "none" else f"{r.motions:.2f}"
        lines.append(
            f"| {NAMES.get(r.strategy, r.strategy)} | {r.setting} | {100 * r.score.precision:.2f} | {100 * r.score.recall:.2f} | {100 * r.score.f1:.2f} | {motions} | {r.episodes}{f' (+{r.failed} failed)' if r.failed else ''} | {100 * r.f1_mean:.1f} ± {100 * r.f1_std:.1f} | {r.objects_lost} |"
            + (f" {r.unknown:.2f} |" if unknown else "")
        )
    return lines + [""]


def _with_precision(meta: dict, records: list[dict]) -> dict:
    """``meta`` with what the episodes' segmenters ran in, e.g. ``int8+fp32 (openvino)``: the host's
    bf16 flag says what torch would pick, not what an OpenVINO IR or ``SMARTX_BF16=0`` ran."""
    ran = sorted(
        {
            f"{seg['precision']}" + (f" ({seg['runtime']})" if seg.get("runtime", "torch") != "torch" else "")
            for r in records
            if isinstance(seg := r.get("segmenter"), dict) and seg.get("precision")
        }
    )
    return {**meta, "segmenter_precision": ", ".join(ran)} if ran else meta


def summary_md(
    rows: list[SummaryRow],
    comps: list[dict],
    meta: dict,
    curves: Sequence[AnytimePoint] = (),
    anytime_comps: Sequence[dict] = (),
    errors: Sequence[BreakdownRow] = (),
    step_errors: Sequence[StepBreakdownRow] = (),
) -> str:
    from smartx.core.host import describe

    ran = meta.get("segmenter_precision")
    on = f", measured on {describe(meta['host'], ran)}" if meta.get("host") else ""
    lines = [
        "# smartx evaluation",
        "",
        f"config fingerprint `{meta.get('fingerprint', '?')}`, object set {meta.get('object_set', '?')}, smartx {meta.get('smartx_version', '?')}{on}",
        "",
    ]
    cam_rows = [r for r in rows if "cameras=" in r.setting or (r.setting != "-" and r.strategy == "smart")]
    for level, title in (
        ("random clutters", "Table I: random clutters (easy, normal, hard)"),
        ("challenging", "Table III: challenging clutters"),
        ("all", "All scenes"),
    ):
        sel = [r for r in rows if r.level == level and "cameras=" not in r.setting]
        if sel:
            lines += _md_table(sel, title)
    cams = [r for r in rows if r.level == "all" and r.strategy == "smart" and ("cameras=" in r.setting)]
    if cams:
        full = [
            r for r in cam_rows if r.level == "all" and r.strategy == "smart" and "cameras=" not in r.setting
        ]
        lines += _md_table(
            sorted(cams, key=lambda r: r.setting) + full,
            "Table II: camera settings (1 overhead + k-1 side views)",
        )
    if errors:
        lines += _breakdown_md(errors)
    if any(r.pushes for r in step_errors):  # only where some episode pushed
        lines += _breakdown_by_push_md(step_errors)
    if comps:
        lines += [
            "### Paired bootstrap (scenes resampled, 2000 draws): F1 difference, 95% interval",
            "",
            "| level | method (setting) | vs | F1 diff (points) | 95% CI | scenes |",
            "|---|---|---|---|---|---|",
        ]
        for c in comps:
            lines.append(
                f"| {c['level']} | {c['a']} ({c['setting']}) | {c['b']} ({c['b_setting']}) | {100 * c['f1_diff']:+.2f} | [{100 * c['ci95'][0]:+.2f}, {100 * c['ci95'][1]:+.2f}] | {c['scenes']} |"
            )
        lines.append("")
    if curves:
        lines += _anytime_md(curves, anytime_comps)
    return "\n".join(lines) + "\n"


def _anytime_md(curves: Sequence[AnytimePoint], comps: Sequence[dict]) -> list[str]:
    """F1 (%) after at most k pushes, a column per k; then smart minus each fixed-budget baseline."""
    lines = ["### Anytime F1 (%): every episode cut after at most k pushes (anytime.csv)", ""]
    longest = max(p.budget for p in curves)
    lines += [
        "| level | method | setting | " + " | ".join(f"k={k}" for k in range(longest + 1)) + " |",
        "|---|---|---|" + "---|" * (longest + 1),
    ]
    series: dict[tuple[str, str, str], dict[int, float]] = defaultdict(dict)
    for p in curves:
        series[(p.level, p.strategy, p.setting)][p.budget] = 100 * p.score.f1
    for (level, strategy, setting), f1 in sorted(
        series.items(), key=lambda kv: (kv[0][0], _order(kv[0][1], STRATEGY_ORDER), kv[0][2])
    ):
        cells = [f"{f1[k]:.1f}" if k in f1 else "" for k in range(longest + 1)]
        lines.append(f"| {level} | {NAMES.get(strategy, strategy)} | {setting} | " + " | ".join(cells) + " |")
    lines.append("")
    if comps:
        lines += [
            "A strategy minus a fixed-budget baseline (or a variant of smart minus smart), both cut after at most k pushes (paired bootstrap, 95% interval):",
            "",
            "| level | method | vs | k | F1 diff (points) | 95% CI | scenes |",
            "|---|---|---|---|---|---|---|",
        ]
        for c in comps:
            lines.append(
                f"| {c['level']} | {c['a']} ({c['setting']}) | {c['b']} ({c['b_setting']}) | {c['budget']} | {100 * c['f1_diff']:+.2f} | [{100 * c['ci95'][0]:+.2f}, {100 * c['ci95'][1]:+.2f}] | {c['scenes']} |"
            )
        lines.append("")
    return lines


def plots(
    records: list[dict],
    rows: list[SummaryRow],
    out: Path,
    curves: Sequence[AnytimePoint] = (),
    replays: Sequence[ReplayPoint] = (),
) -> list[Path]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    written = []
    levels = [lv for lv in LEVEL_ORDER if any(r.level == lv for r in rows)]
    strategies = [s for s in STRATEGY_ORDER if any(r.strategy == s for r in rows)]
    if levels:
        written += _precision_recall_by_level(rows, levels, strategies, out, plt)
    written += _challenging_per_scene(records, out, plt)
    written += _tradeoff_plots(rows, strategies, out, plt)
    if curves:
        written += _anytime_plots(curves, out, plt)
    if replays:
        written += _stop_rule_plots(curves, replays, out, plt)
    return written


def _precision_recall_by_level(
    rows: list[SummaryRow], levels: list[str], strategies: list[str], out: Path, plt
) -> list[Path]:
    """Fig. 6: precision and recall by level, one bar group per strategy (first setting of each)."""
    setting_of = {s: sorted({r.setting for r in rows if r.strategy == s})[0] for s in strategies}
    fig, axes = plt.subplots(1, 2, figsize=(11, 4), sharey=True)
    width = 0.8 / max(1, len(strategies))
    for ax, metric in zip(axes, ("precision", "recall")):
        for k, s in enumerate(strategies):
            vals = [
                next(
                    (
                        getattr(r.score, metric)
                        for r in rows
                        if r.level == lv and r.strategy == s and r.setting == setting_of[s]
                    ),
                    np.nan,
                )
                for lv in levels
            ]
            ax.bar(
                np.arange(len(levels)) + k * width,
                np.array(vals) * 100,
                width,
                label=f"{NAMES.get(s, s)} ({setting_of[s]})",
            )
        ax.set_xticks(np.arange(len(levels)) + width * (len(strategies) - 1) / 2, levels)
        ax.set_title(metric.capitalize())
        ax.set_ylim(0, 100)
        ax.grid(axis="y", alpha=0.3)
    axes[0].set_ylabel("%")
    axes[1].legend(fontsize=8, loc="lower right")
    fig.tight_layout()
    return [_save(fig, out / "fig6_precision_recall_by_level.png")]


def _challenging_per_scene(records: list[dict], out: Path, plt) -> list[Path]:
    """Fig. 8: per-scene precision and recall on the challenging set, the no-push mean dashed."""
    chal = [r for r in records if r["level"] == "challenging" and r["status"] == "ok"]
    if not chal:
        return []
    from smartx.evaluation.per_scene import scene_labels

    labels = scene_labels(chal)
    scenes = sorted(
        {r["scene"] for r in chal},
        key=lambda sc: labels[next(r["scene_sha256"] for r in chal if r["scene"] == sc)],
    )
    smart_setting = sorted({r["setting"] for r in chal if r["strategy"] == "smart"} or ["-"])[0]
    fig, axes = plt.subplots(1, 2, figsize=(11, 4), sharey=True)
    for ax, metric in zip(axes, ("precision", "recall")):
        for s, setting, style in (("smart", smart_setting, "o-"), ("random", smart_setting, "s-")):
            vals = [
                next(
                    (
                        getattr(CountScore(r["tp"], r["fp"], r["fn"]), metric)
                        for r in chal
                        if r["scene"] == sc and r["strategy"] == s and r["setting"] == setting
                    ),
                    np.nan,
                )
                for sc in scenes
            ]
            if not np.all(np.isnan(vals)):
                ax.plot(
                    range(1, len(scenes) + 1),
                    np.array(vals) * 100,
                    style,
                    label=f"{NAMES[s]} ({setting})",
                )
        base = [
            getattr(CountScore(r["tp"], r["fp"], r["fn"]), metric) for r in chal if r["strategy"] == "none"
        ]
        if base:
            ax.axhline(100 * np.mean(base), ls="--", color="gray", label="no push (mean)")
        ax.set_title(f"{metric.capitalize()}, challenging scenes")
        names = [labels[next(r["scene_sha256"] for r in chal if r["scene"] == sc)] for sc in scenes]
        ax.set_xticks(
            range(1, len(scenes) + 1), names, rotation=60, ha="right", fontsize=7
        )  # scenes by name, not by position
        ax.set_ylim(0, 105)
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("%")
    axes[1].legend(fontsize=8)
    fig.tight_layout()
    return [_save(fig, out / "fig8_challenging_per_scene.png")]


def _tradeoff_plots(rows: list[SummaryRow], strategies: list[str], out: Path, plt) -> list[Path]:
    """Accuracy-efficiency trade-off: F1 against mean motions, per strategy."""
    written = []
    for level in ("random clutters", "challenging"):
        sel = [r for r in rows if r.level == level and "cameras=" not in r.setting]
        if not sel:
            continue
        fig, ax = plt.subplots(figsize=(6, 4))
        for s in strategies:
            pts = sorted((r.motions, 100 * r.score.f1) for r in sel if r.strategy == s)
            if pts:
                xs, ys = zip(*pts)
                ax.plot(xs, ys, "o--" if s == "none" else "o-", label=NAMES.get(s, s))
        written.append(
            _finish_f1_plot(
                fig,
                ax,
                "mean #motions",
                f"Accuracy-efficiency trade-off ({level})",
                out / f"tradeoff_{level.replace(' ', '_')}.png",
            )
        )
    return written


def _anytime_plots(curves: Sequence[AnytimePoint], out: Path, plt) -> list[Path]:
    written = []
    for level in ("random clutters", "challenging"):
        sel = [p for p in curves if p.level == level]
        if not sel:
            continue
        fig, ax = plt.subplots(figsize=(6.5, 4))
        for key in sorted(
            {(p.strategy, p.setting) for p in sel}, key=lambda kv: (_order(kv[0], STRATEGY_ORDER), kv[1])
        ):
            pts = sorted((p.budget, 100 * p.score.f1) for p in sel if (p.strategy, p.setting) == key)
            xs, ys = zip(*pts)
            ax.plot(xs, ys, "o-", label=f"{NAMES.get(key[0], key[0])} ({key[1]})")
        ax.xaxis.get_major_locator().set_params(integer=True)
        written.append(
            _finish_f1_plot(
                fig,
                ax,
                "pushes allowed (k)",
                f"Anytime F1: episodes cut after k pushes ({level})",
                out / f"anytime_{level.replace(' ', '_')}.png",
            )
        )
    return written


def _stop_rule_plots(
    curves: Sequence[AnytimePoint], replays: Sequence[ReplayPoint], out: Path, plt
) -> list[Path]:
    """Smart's stop rules replayed (F1 against mean pushes as the threshold moves) beside
    the fixed-budget cuts: a rule is worth having where it lies above the cuts."""
    written = []
    for level in ("random clutters", "challenging"):
        sel = [p for p in replays if p.level == level]
        if not sel:
            continue
        fig, ax = plt.subplots(figsize=(6.5, 4))
        for key in sorted(
            {(p.strategy, p.setting) for p in curves if p.level == level},
            key=lambda kv: (_order(kv[0], STRATEGY_ORDER), kv[1]),
        ):
            pts = sorted(
                (p.pushes, 100 * p.score.f1)
                for p in curves
                if p.level == level and (p.strategy, p.setting) == key
            )
            ax.plot(
                *zip(*pts),
                "-",
                color=CUT_COLOURS.get(key[0], "tab:brown"),
                alpha=0.6,
                label=f"{NAMES.get(key[0], key[0])}, cut after k pushes",
            )
        for stat in sorted({p.statistic for p in sel}):
            pts = sorted((p.pushes, 100 * p.score.f1) for p in sel if p.statistic == stat)
            ax.plot(*zip(*pts), "o--", ms=4, label=f"smart, stop when {stat} < t")
        written.append(
            _finish_f1_plot(
                fig,
                ax,
                "mean pushes",
                f"Stop rules replayed on smart's episodes ({level})",
                out / f"stop_rules_{level.replace(' ', '_')}.png",
                legend_size=7,
            )
        )
    return written


CUT_COLOURS = {"smart": "black", "random": "gray"}  # stop-rule plots: the cuts stay in the background


def _finish_f1_plot(fig, ax, xlabel: str, title: str, path: Path, legend_size: int = 8) -> Path:
    ax.set_xlabel(xlabel)
    ax.set_ylabel("F1 (%)")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=legend_size)
    fig.tight_layout()
    return _save(fig, path)


def breakdown_by_push_figure(rows: list[StepBreakdownRow], path: Path) -> Path:
    """Stacked bars: each kind of error in the look after k pushes, summed over the n
    episodes that made k pushes (n on each bar), one panel per strategy and setting that
    pushed (``breakdown_by_push``)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from smartx.scoring.breakdown import ERROR_KINDS

    groups = [
        g
        for g in dict.fromkeys((r.strategy, r.setting) for r in rows)
        if any(r.pushes for r in rows if (r.strategy, r.setting) == g)
    ]
    fig, axes = plt.subplots(
        1, len(groups), figsize=(3.6 * len(groups) + 1.4, 3.8), sharey=True, squeeze=False
    )
    for ax, (strategy, setting) in zip(axes[0], groups):
        sel = sorted(
            (r for r in rows if (r.strategy, r.setting) == (strategy, setting)), key=lambda r: r.pushes
        )
        ks = [r.pushes for r in sel]
        bottom = np.zeros(len(sel))
        for kind in ERROR_KINDS:
            vals = np.array([r.counts.get(kind, 0) for r in sel], float)
            ax.bar(ks, vals, 0.8, bottom=bottom, label=kind.replace("_", " "))
            bottom += vals
        for k, total, r in zip(ks, bottom, sel):  # episodes stop at different k: say how many are in each bar
            ax.annotate(
                f"n={r.episodes}",
                (k, total),
                ha="center",
                va="bottom",
                fontsize=6,
                xytext=(0, 1),
                textcoords="offset points",
            )
        ax.margins(y=0.08)
        ax.set_title(f"{NAMES.get(strategy, strategy)} ({setting})", fontsize=9)
        ax.set_xlabel("pushes (k)")
        ax.set_xticks(ks)
        ax.grid(axis="y", alpha=0.3)
    axes[0][0].set_ylabel("errors in the look after k pushes\n(summed over the n episodes that reached k)")
    axes[0][-1].legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    fig.tight_layout()
    return _save(fig, path)


def _save(fig, path: Path) -> Path:
    return write_figure(path, fig, dpi=110)


def write_report(records: list[dict], out: Path, meta: dict) -> tuple[list[SummaryRow], list[dict]]:
    import json

    rows = summarise(records)
    comps = comparisons(records)
    curves = anytime_curves(records)
    anytime_comps = anytime_comparisons(records)
    write_atomic(out / "summary.csv", summary_csv(rows))
    errors = breakdown_rows(records)
    step_errors = breakdown_by_push(records)
    from smartx.evaluation.per_scene import per_scene, per_scene_csv, per_scene_figure, per_scene_md

    scenes = per_scene(records)  # labelled by SceneSpec name, else by file
    write_atomic(
        out / "summary.md",
        summary_md(rows, comps, _with_precision(meta, records), curves, anytime_comps, errors, step_errors)
        + "\n".join(["", *per_scene_md(scenes, STRATEGY_ORDER, NAMES)]),
    )
    if scenes:
        write_atomic(out / "per_scene.csv", per_scene_csv(scenes, STRATEGY_ORDER))
        per_scene_figure(scenes, out / "per_scene_f1.png", STRATEGY_ORDER, NAMES, _save)
    if errors:
        write_atomic(out / "breakdown.csv", breakdown_csv(errors))
    if any(r.pushes for r in step_errors):
        write_atomic(out / "breakdown_steps.csv", breakdown_by_push_csv(step_errors))
        breakdown_by_push_figure(step_errors, out / "breakdown_steps.png")
    write_atomic(out / "comparisons.json", json.dumps(comps + anytime_comps, indent=1) + "\n")
    replays = replay_stop_rules(records)
    if curves:
        write_atomic(out / "anytime.csv", anytime_csv(curves))
    if replays:
        write_atomic(out / "stop_rules.csv", stop_rules_csv(replays))
    plots(records, rows, out, curves, replays)
    return rows, comps + anytime_comps
