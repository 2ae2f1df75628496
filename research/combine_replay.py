"""Score rules that combine an episode's looks into its answer, replayed from evaluation records.

Records keep what each look recognised (``step_look_counts``; records made before looks were
combined have it as ``step_counts``), so every rule is scored on the same looks, scene by scene,
without simulating again. Prints F1 (%) after k pushes per strategy and rule, its mean over
k = 1..K, smart - random per k, and each rule - the first one named, per strategy (paired
bootstrap over scenes, 95 %). Ground truth is used
for scoring only. ``median`` and ``last`` are ``smartx.perception.recognition.looks``'s; the others are the candidates
it was chosen from (README, "One answer from every look").

    python research/combine_replay.py results/cal8/results.jsonl --pushes 8
    python research/combine_replay.py results/cal8/results.jsonl --rules last,median --stop median   # and the stop rule
"""

from __future__ import annotations

import argparse
import json
from collections import Counter

import numpy as np

from smartx.perception.recognition.looks import combine_counts, per_class
from smartx.scoring.anytime import look_counts
from smartx.scoring.metrics import score_counts


def _mode_latest(values):
    freq = Counter(values)
    top = max(freq.values())
    return next(v for v in reversed(values) if freq[v] == top)


RULES = {
    "last": lambda looks: combine_counts(looks, "last"),
    "median": lambda looks: combine_counts(looks, "median"),  # the lower median: smartx's default
    "upper-median": lambda looks: per_class(looks, lambda v: sorted(v)[len(v) // 2]),
    "mean": lambda looks: per_class(looks, lambda v: np.floor(np.mean(v) + 0.5)),
    "mode": lambda looks: per_class(looks, _mode_latest),  # ties to the latest look
    # the median over recent looks only: for strategies whose looks keep improving
    **{
        f"median-last{w}": (lambda w: lambda looks: combine_counts(looks[-w:], "median"))(w)
        for w in (3, 5, 7, 9)
    },
    "median-later-half": lambda looks: combine_counts(looks[len(looks) // 2 :], "median"),
}


def _diff(a: dict, b: dict, k: int, idx, f1) -> str:
    common = sorted(set(a) & set(b))
    A, B = np.stack([a[s] for s in common]), np.stack([b[s] for s in common])
    d = f1(A[idx, k].sum(1)) - f1(B[idx, k].sum(1))
    lo, hi = np.percentile(d, [2.5, 97.5])
    return f"{f1(A[:, k].sum(0)) - f1(B[:, k].sum(0)):+.1f} [{lo:+.1f}, {hi:+.1f}]"


def table(records: list[dict], rules: list[str], pushes: int, seed: int = 0) -> str:
    scores = {}  # (strategy, rule) -> {scene: (k+1, 3) tp fp fn}
    for r in records:
        looks, truth = look_counts(r), r["ground_truth"]
        for rule in rules:
            rows = []
            for k in range(pushes + 1):
                s = score_counts(RULES[rule](looks[: min(k, len(looks) - 1) + 1]), truth)
                rows.append((s.tp, s.fp, s.fn))
            scores.setdefault((r["strategy"], rule), {})[r["scene_sha256"]] = np.array(rows, float)

    def f1(m):
        return 200 * m[..., 0] / np.maximum(2 * m[..., 0] + m[..., 1] + m[..., 2], 1e-9)

    rng = np.random.default_rng(seed)
    strategies = sorted({s for s, _ in scores})
    lines = [
        "| rule | strategy | " + " | ".join(str(k) for k in range(pushes + 1)) + f" | mean 1-{pushes} |",
        "|---" * (pushes + 4) + "|",
    ]
    for rule in rules:
        for strategy in strategies:
            m = np.stack(list(scores[(strategy, rule)].values())).sum(0)
            curve = f1(m)
            lines.append(
                f"| {rule} | {strategy} | "
                + " | ".join(f"{v:.1f}" for v in curve)
                + f" | {curve[1:].mean():.2f} |"
            )
        scenes = len(scores[(strategies[0], rule)])
        idx = rng.integers(0, scenes, (2000, scenes))
        if {"smart", "random"} <= set(strategies):
            cells = [
                _diff(scores[("smart", rule)], scores[("random", rule)], k, idx, f1)
                for k in range(1, pushes + 1)
            ]
            lines.append(f"| {rule} | smart - random | | " + " | ".join(cells) + " | |")
        if rule != rules[0]:
            for strategy in strategies:
                cells = [
                    _diff(scores[(strategy, rule)], scores[(strategy, rules[0])], k, idx, f1)
                    for k in range(1, pushes + 1)
                ]
                lines.append(f"| {rule} - {rules[0]} | {strategy} | | " + " | ".join(cells) + " | |")
    return "\n".join(lines)


def stop_table(records: list[dict], rule: str, window: int, thresholds: list[float]) -> str:
    """smart's counts stop rule replayed (fewer than t objects changed over ``window`` pushes),
    watching each look's counts or the combined ones, scored by ``rule``'s answer, against
    the fixed-budget curve of the same episodes (interpolated at the rule's mean pushes)."""
    from smartx.scoring.anytime import count_changes, stop_step
    from smartx.scoring.metrics import total

    smart = [r for r in records if r["strategy"] == "smart"]
    if not smart:
        return "(no smart episodes)"
    answers = [[RULES[rule](look_counts(r)[: k + 1]) for k in range(len(look_counts(r)))] for r in smart]

    def f1(steps):
        return (
            100 * total(score_counts(answers[i][k], smart[i]["ground_truth"]) for i, k in enumerate(steps)).f1
        )

    longest = max(len(a) for a in answers) - 1
    fixed = [f1([min(k, len(a) - 1) for a in answers]) for k in range(longest + 1)]
    lines = [f"fixed budget ({rule}): " + " ".join(f"{v:.1f}" for v in fixed)]
    for watched, series in (
        ("each look's counts", [look_counts(r) for r in smart]),
        ("the combined counts", answers),
    ):
        cells = []
        for t in thresholds:
            steps = [stop_step(count_changes(c, window), t) for c in series]
            mean = float(np.mean(steps))
            lo = int(mean)
            curve = fixed[lo] + (fixed[min(lo + 1, longest)] - fixed[lo]) * (mean - lo)
            cells.append(f"t={t:g}: {mean:.2f} pushes, F1 {f1(steps):.1f} ({f1(steps) - curve:+.1f})")
        lines.append(f"stop on {watched}, window {window}: " + "; ".join(cells))
    return "\n".join(lines)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results", help="an evaluate run's results.jsonl (episodes with steps)")
    ap.add_argument("--pushes", type=int, default=8, help="score after 0..this many pushes")
    ap.add_argument("--rules", default=",".join(RULES), help=f"comma-separated, of {', '.join(RULES)}")
    ap.add_argument(
        "--stop", metavar="RULE", help="also replay smart's counts stop rule, scored by this combine rule"
    )
    ap.add_argument(
        "--window", type=int, default=3, help="the stop rule's window, pushes (smartx's default 3)"
    )
    args = ap.parse_args()
    rules = [r for r in args.rules.split(",") if r]
    unknown = [r for r in rules if r not in RULES]
    if unknown:
        raise SystemExit(f"error: --rules: unknown {', '.join(unknown)}; use {', '.join(RULES)}")
    records = [json.loads(line) for line in open(args.results)]
    records = [r for r in records if r.get("status") == "ok" and r.get("step_counts")]
    if not records:
        raise SystemExit(f"error: {args.results} holds no episode with steps")
    print(table(records, rules, args.pushes))
    if args.stop:
        if args.stop not in RULES:
            raise SystemExit(f"error: --stop: unknown rule {args.stop}; use {', '.join(RULES)}")
        print(stop_table(records, args.stop, args.window, [1, 2, 3, 4, 5, 6, 7, 8, 10]))


if __name__ == "__main__":
    main()
