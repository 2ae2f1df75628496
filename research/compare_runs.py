"""Two evaluation runs over the same scenes, strategy by strategy: F1 of run B minus run A
after k pushes, paired by scene (bootstrap, 95 %). For a change of code or settings that
should not change exploration, or should improve it: run the same `smartx evaluate`
command before and after, then

    python research/compare_runs.py results/before/results.jsonl results/after/results.jsonl --budgets 0,2,4,8

Scenes are matched by their hash, so both runs must have explored the same scene files.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from smartx.evaluation.report import paired_bootstrap
from smartx.evaluation.results import one_per_key, read_records


def tagged(records: list[dict], tag: str) -> list[dict]:
    """Records with each strategy renamed ``<strategy>@<tag>``, so two runs can be paired
    by ``paired_bootstrap`` like two strategies of one run."""
    return [{**r, "strategy": f"{r['strategy']}@{tag}"} for r in records]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("a", help="run A's results.jsonl (before)")
    ap.add_argument("b", help="run B's results.jsonl (after)")
    ap.add_argument(
        "--budgets",
        default="",
        help="comma-separated push budgets to cut both at (default: the whole episodes)",
    )
    args = ap.parse_args()
    a, b = (one_per_key(read_records(Path(p))) for p in (args.a, args.b))
    budgets = [int(k) for k in args.budgets.split(",") if k] or [None]
    pairs = sorted({(r["strategy"], r["setting"]) for r in a} & {(r["strategy"], r["setting"]) for r in b})
    if not pairs:
        raise SystemExit("error: the two runs share no strategy and setting")
    both = tagged(a, "A") + tagged(b, "B")
    for strategy, setting in pairs:
        for k in budgets:
            res = paired_bootstrap(both, f"{strategy}@B", f"{strategy}@A", setting, at=k)
            when = "whole episodes" if k is None else f"after {k} pushes"
            if res is None:
                print(f"{strategy} {setting}, {when}: fewer than 2 scenes in both runs")
                continue
            lo, hi = res["ci95"]
            print(
                f"{strategy} {setting}, {when}: B - A {100 * res['f1_diff']:+.1f} F1 points [{100 * lo:+.1f}, {100 * hi:+.1f}] over {res['scenes']} scenes"
            )


if __name__ == "__main__":
    main()
