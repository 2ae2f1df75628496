"""``smartx evaluate``: a thin shell over evaluate.run_sweep and report.write_report."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from smartx.cli.explore import Combine, MaxSteps, MergeH, Model, Segmenter, StopChanges, episode_config
from smartx.cli.options import Backend, ImageSize, Objects, Renderer, Robot, RobotRoot, Tilt, YcbRoot
from smartx.core.errors import SmartxError


def _floats(text: str, option: str) -> tuple[float, ...]:
    try:
        return tuple(float(t) for t in text.split(",") if t.strip())
    except ValueError:
        raise SmartxError(f"{option} must be comma-separated numbers, got {text!r}") from None


def _ints(text: str, option: str) -> tuple[int, ...]:
    try:
        return tuple(int(t) for t in text.split(",") if t.strip())
    except ValueError:
        raise SmartxError(f"{option} must be comma-separated integers, got {text!r}") from None


def evaluate(
    scenes: Annotated[Path | None, typer.Option(help="Folder of scene files (searched recursively).")] = None,
    strategies: Annotated[
        str, typer.Option(help="Comma-separated strategies.")
    ] = "none,random,sce-random,smart",
    thresholds: Annotated[
        str,
        typer.Option(
            help="Comma-separated stop thresholds (one setting each); 0 never stops on uncertainty: with --stop-changes 0 smart runs to --max-steps and the anytime curves cover every budget."
        ),
    ] = "0.6",
    budgets: Annotated[
        str | None,
        typer.Option(
            help="Fixed push budgets for random/sce-random; default: smart's mean pushes at each threshold."
        ),
    ] = None,
    cameras: Annotated[str, typer.Option(help="Comma-separated camera counts (Table II ablation).")] = "5",
    workers: Annotated[int, typer.Option(help="Episodes in parallel (processes).")] = 1,
    executor: Annotated[str, typer.Option(help="local or ray.")] = "local",
    ray_address: Annotated[
        str | None, typer.Option(help="Ray cluster address (default: start a local Ray).")
    ] = None,
    out: Annotated[Path, typer.Option(help="Output folder: results.jsonl, summary.csv/.md, plots.")] = Path(
        "results/main"
    ),
    report_only: Annotated[
        bool, typer.Option(help="Only re-render tables and plots from results.jsonl.")
    ] = False,
    allow_mixed: Annotated[
        bool, typer.Option(help="Allow records of different configs in one results file.")
    ] = False,
    max_steps: MaxSteps = 20,
    segmenter: Segmenter = "auto",
    model: Model = None,
    seed: Annotated[
        int, typer.Option(help="Base seed; each episode's seed derives from it, the scene and the setting.")
    ] = 0,
    backend: Backend = "pybullet",
    robot: Robot = "gripper",
    robot_root: RobotRoot = None,
    renderer: Renderer = "auto",
    tilt: Tilt = 30.0,
    image_size: ImageSize = "640x480",
    ycb_root: YcbRoot = None,
    objects: Objects = "ycb",
    merge_h: MergeH = None,
    stop_changes: StopChanges = None,
    combine: Combine = "median",
    fusion: Annotated[
        str,
        typer.Option(
            help="Comma-separated recognition fusion rules run side by side: v2 (the default; geometry first, then a class vote) and/or paper (eq. 1). Settings of a rule other than v2 carry fusion=<rule>."
        ),
    ] = "v2",
) -> None:
    """Run every (scene, strategy, setting) episode and report the paper's tables and plots."""
    from rich.console import Console
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )

    from smartx.core.checks import check_output_dir, check_seed
    from smartx.core.errors import Interrupted
    from smartx.evaluation.report import write_report
    from smartx.evaluation.sweep import SweepPlan, report_records, run_sweep

    console = Console()
    if executor not in ("local", "ray"):
        raise SmartxError(f"--executor must be local or ray, got {executor!r}")
    if workers < 1:
        raise SmartxError(f"--workers must be at least 1, got {workers}")
    check_seed(seed)
    check_output_dir(out)
    results = out / "results.jsonl"
    if report_only and not results.exists():
        raise SmartxError(f"--report-only: {results} does not exist")
    if not report_only:
        if scenes is None:
            raise SmartxError("--scenes is required (or --report-only)")
        threshold_list = _floats(thresholds, "--thresholds")
        cams = _ints(cameras, "--cameras")
        if not threshold_list or any(not 0 <= t < 100 for t in threshold_list):
            raise SmartxError(
                f"--thresholds must be numbers in [0, 100) (0: run to --max-steps), got {thresholds!r}"
            )
        if any(not 1 <= c <= 5 for c in cams):
            raise SmartxError(f"--cameras must be in 1..5, got {cameras!r}")
        fusions = tuple(dict.fromkeys(f.strip() for f in fusion.split(",") if f.strip()))
        from smartx.perception.recognition.fusion import FUSIONS

        if not fusions or any(f not in FUSIONS for f in fusions):
            raise SmartxError(
                f"--fusion must be a comma-separated list of {', '.join(FUSIONS)}, got {fusion!r}"
            )
        plan = SweepPlan(
            tuple(s for s in strategies.split(",") if s),
            threshold_list,
            cams,
            _ints(budgets, "--budgets") if budgets else None,
            fusions,
        )
        base = episode_config(
            "smart",
            threshold_list[0],
            max_steps,
            None,
            segmenter,
            model,
            seed,
            backend,
            robot,
            robot_root,
            renderer,
            5,
            tilt,
            image_size,
            merge_h,
            pictures=False,
            stop_changes=stop_changes,
            combine=combine,
        )
        columns = (
            TextColumn("[bold]episodes"),
            BarColumn(),
            MofNCompleteColumn(),
            TextColumn("{task.fields[last]}"),
            TimeElapsedColumn(),
            TimeRemainingColumn(),
        )
        with Progress(*columns, console=console) as progress:
            task = progress.add_task("episodes", total=None, last="")

            def done(rec):
                last = "" if rec is None else f"{rec['strategy']} {rec['setting']} {rec['status']}"
                progress.update(task, advance=1, last=last)

            try:
                run_sweep(
                    scenes,
                    out,
                    plan,
                    base,
                    str(ycb_root) if ycb_root else None,
                    workers,
                    executor,
                    ray_address,
                    allow_mixed,
                    on_total=lambda n: progress.update(task, total=n),
                    on_done=done,
                    objects=objects,
                )
            except KeyboardInterrupt:  # Ctrl-C or SIGTERM: finished episodes are on record
                progress.stop()
                raise Interrupted(
                    f"interrupted: finished episodes are kept in {results}; rerun the same command to resume (the episodes in flight run again)"
                ) from None
    records, meta = report_records(out)
    rows, comps = write_report(records, out, meta)
    _print_summary(rows, comps, console)
    failed = [r for r in records if r["status"] != "ok"]
    console.print(
        f"{len(records)} episodes ({len(failed)} failed); wrote {out}/summary.csv, summary.md and plots"
    )
    if failed:
        first = failed[0]
        console.print(
            f"{len(failed)} episodes failed, e.g. {first['scene']} {first['strategy']} {first['setting']}: {first.get('error', '?')} (tracebacks in {results}); fix the cause and rerun the same command: failed episodes run again",
            style="red",
            markup=False,
        )
        raise typer.Exit(1)


def _print_summary(rows, comps, console) -> None:
    from rich.table import Table

    from smartx.evaluation.report import NAMES

    table = Table(title="P / R / F1 (%) from summed TP, FP, FN; mean #motions")
    for col in ("level", "method", "setting", "P", "R", "F1", "motions", "episodes"):
        table.add_column(col)
    for r in rows:
        table.add_row(
            r.level,
            NAMES.get(r.strategy, r.strategy),
            r.setting,
            f"{100 * r.score.precision:.1f}",
            f"{100 * r.score.recall:.1f}",
            f"{100 * r.score.f1:.1f}",
            "-" if r.strategy == "none" else f"{r.motions:.2f}",
            str(r.episodes) + (f" ({r.failed} failed)" if r.failed else ""),
        )
    console.print(table)
    longest = {}  # anytime comparisons: the console shows each pair at its full budget; summary.md has every k
    for c in comps:
        if "budget" in c:
            key = (c["level"], c["a"], c["setting"], c["b"], c["b_setting"])
            longest[key] = max(longest.get(key, 0), c["budget"])
    for c in comps:
        if c["level"] == "all" and c.get("budget", 0) == longest.get(
            (c["level"], c["a"], c["setting"], c["b"], c["b_setting"]), 0
        ):
            cut = f", both cut after {c['budget']} pushes" if "budget" in c else ""
            console.print(
                f"{c['a']} {c['setting']} - {c['b']} {c['b_setting']}{cut}: F1 {100 * c['f1_diff']:+.2f} points, 95% CI [{100 * c['ci95'][0]:+.2f}, {100 * c['ci95'][1]:+.2f}] over {c['scenes']} scenes"
            )


def register(app: typer.Typer) -> None:
    app.command("evaluate")(evaluate)
