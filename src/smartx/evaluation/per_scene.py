"""Results scene by scene, each scene labelled by its name.

A scene's label is its SceneSpec ``name`` (imported or hand-built clutters), else its
file's folder and stem (``hard/scene_0003``); two scenes with one label get their hash's
first characters too. Tables and figures use these labels, never positions in a list.
"""

from __future__ import annotations

import csv
import io
from collections import defaultdict
from dataclasses import dataclass
from pathlib import Path, PurePath

from smartx.evaluation.results import final_unknown
from smartx.scoring.metrics import CountScore
from smartx.sim.generate import LEVELS

LEVEL_ORDER = [*LEVELS, "custom"]


@dataclass(frozen=True)
class SceneResult:
    label: str
    level: str
    sha256: str
    objects: int  # on the table at the start (ground truth)
    f1: dict[tuple[str, str], float]  # (strategy, setting) -> F1 of its episode (the mean when several)
    motions: dict[tuple[str, str], float]
    unknown: dict[tuple[str, str], float]  # what the last look called unknown (open set; 0 closed set)


def path_label(path: str) -> str:
    p = PurePath(path)
    return f"{p.parent.name}/{p.stem}" if p.parent.name else p.stem


def scene_labels(records: list[dict]) -> dict[str, str]:
    """scene sha256 -> label, unique across the records."""
    first: dict[str, str] = {}
    for r in records:
        first.setdefault(r["scene_sha256"], r.get("scene_name") or path_label(r["scene"]))
    taken = defaultdict(list)
    for sha, label in first.items():
        taken[label].append(sha)
    return {
        sha: (label if len(taken[label]) == 1 else f"{label} ({sha[:6]})") for sha, label in first.items()
    }


def per_scene(records: list[dict]) -> list[SceneResult]:
    ok = [r for r in records if r.get("status") == "ok"]
    labels = scene_labels(ok)
    by_scene: dict[str, list[dict]] = defaultdict(list)
    for r in ok:
        by_scene[r["scene_sha256"]].append(r)
    rows = []
    for sha, recs in by_scene.items():
        f1s, motions, unknown = defaultdict(list), defaultdict(list), defaultdict(list)
        for r in recs:
            f1s[(r["strategy"], r["setting"])].append(CountScore(r["tp"], r["fp"], r["fn"]).f1)
            motions[(r["strategy"], r["setting"])].append(r["motions"])
            unknown[(r["strategy"], r["setting"])].append(final_unknown(r))
        truth = recs[0].get("step_truth", [recs[0].get("ground_truth", {})])[0]
        rows.append(
            SceneResult(
                labels[sha],
                recs[0]["level"],
                sha,
                int(sum(truth.values())),
                {k: sum(v) / len(v) for k, v in f1s.items()},
                {k: sum(v) / len(v) for k, v in motions.items()},
                {k: sum(v) / len(v) for k, v in unknown.items()},
            )
        )
    order = {lv: i for i, lv in enumerate(LEVEL_ORDER)}
    return sorted(rows, key=lambda s: (order.get(s.level, len(order)), s.level, s.label))


def methods(rows: list[SceneResult], strategy_order: list[str]) -> list[tuple[str, str]]:
    keys = {k for s in rows for k in s.f1}
    rank = {s: i for i, s in enumerate(strategy_order)}
    return sorted(keys, key=lambda k: (k[1], rank.get(k[0], len(rank)), k[0]))


def per_scene_csv(rows: list[SceneResult], strategy_order: list[str]) -> str:
    cols = methods(rows, strategy_order)
    open_set = _open_set(rows)
    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow(
        [
            "scene",
            "level",
            "sha256",
            "objects",
            *(f"F1 {s} ({t})" for s, t in cols),
            *(f"motions {s} ({t})" for s, t in cols),
            *(f"unknown {s} ({t})" for s, t in cols if open_set),
        ]
    )
    for s in rows:
        f1 = [f"{100 * s.f1[k]:.1f}" if k in s.f1 else "" for k in cols]
        mo = [f"{s.motions[k]:.2f}" if k in s.motions else "" for k in cols]
        un = [f"{s.unknown[k]:.2f}" if k in s.unknown else "" for k in cols if open_set]
        w.writerow([s.label, s.level, s.sha256, s.objects, *f1, *mo, *un])
    return buf.getvalue()


def _open_set(rows: list[SceneResult]) -> bool:
    """Whether some episode's last look called something unknown: then the tables show it."""
    return any(v for s in rows for v in s.unknown.values())


def per_scene_md(rows: list[SceneResult], strategy_order: list[str], names: dict[str, str]) -> list[str]:
    if not rows:
        return []
    cols = methods(rows, strategy_order)
    open_set = _open_set(rows)
    head = " | ".join(f"{names.get(s, s)} ({t})" for s, t in cols)
    lines = [
        "### Per scene: F1 (%) and #motions" + ("; unknown" if open_set else ""),
        "",
        f"| scene | level | objects | {head} |",
        "|---|---|---|" + "---|" * len(cols),
    ]
    for s in rows:
        cells = [
            f"{100 * s.f1[k]:.1f} ({s.motions[k]:g}{f'; {s.unknown[k]:g}' if open_set else ''})"
            if k in s.f1
            else ""
            for k in cols
        ]
        lines.append(f"| {_md_escape(s.label)} | {s.level} | {s.objects} | {' | '.join(cells)} |")
    return lines + [""]


def _md_escape(text: str) -> str:
    return text.replace("|", "\\|")


def per_scene_figure(
    rows: list[SceneResult], path: Path, strategy_order: list[str], names: dict[str, str], save
) -> Path | None:
    """F1 of every method at every scene, the scenes named along the x axis."""
    if not rows:
        return None
    import matplotlib.pyplot as plt
    import numpy as np

    cols = methods(rows, strategy_order)
    fig, ax = plt.subplots(figsize=(max(6.0, 0.45 * len(rows) + 2), 4.5))
    x = np.arange(len(rows))
    markers = "os^vD<>pP*"
    for k, key in enumerate(cols):
        vals = [100 * s.f1[key] if key in s.f1 else np.nan for s in rows]
        ax.plot(
            x, vals, markers[k % len(markers)], label=f"{names.get(key[0], key[0])} ({key[1]})", alpha=0.8
        )
    ax.set_xticks(x, [s.label for s in rows], rotation=60, ha="right", fontsize=7)
    ax.set_xlim(-0.5, len(rows) - 0.5)
    ax.set_ylim(0, 105)
    ax.set_ylabel("F1 (%)")
    ax.set_title("F1 per scene")
    ax.grid(axis="y", alpha=0.3)
    ax.legend(fontsize=7, loc="lower left")
    fig.tight_layout()
    return save(fig, path)
