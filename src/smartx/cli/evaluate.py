"""``smartx evaluate``: a thin shell over evaluation.config (options -> plan), run_sweep
and report.write_report; it keeps the progress display and the printing."""

from __future__ import annotations

import logging
from pathlib import Path
from typing import Annotated

import typer

from smartx.cli.explore import Combine, MaxSteps, MergeH, Model, OpenSet, Segmenter, StopChanges
from smartx.cli.options import (
    Backend,
    ExecutorName,
    ImageSize,
    Objects,
    Renderer,
    Robot,
    RobotRoot,
    Runtime,
    Tilt,
    YcbRoot,
)
from smartx.core.errors import SmartxError
from smartx.evaluation.config import SweepOptions, list_text

D = SweepOptions  # every default below is this record's field
log = logging.getLogger("smartx.evaluate")


def evaluate(
    ctx: typer.Context,
    scenes: Annotated[
        Path | None, typer.Option(help="Folder of scene files (searched recursively).")
    ] = D.scenes,
    strategies: Annotated[str, typer.Option(help="Comma-separated strategies.")] = list_text(D.strategies),
    thresholds: Annotated[
        str,
        typer.Option(
            help="Comma-separated stop thresholds (one setting each); 0 never stops on uncertainty: with --stop-changes 0 smart runs to --max-steps and the anytime curves cover every budget."
        ),
    ] = list_text(D.thresholds),
    budgets: Annotated[
        str | None,
        typer.Option(
            help="Fixed push budgets for random/sce-random; default: smart's mean pushes at each threshold."
        ),
    ] = None if D.budgets is None else list_text(D.budgets),
    cameras: Annotated[
        str, typer.Option(help="Comma-separated camera counts (Table II ablation).")
    ] = list_text(D.cameras),
    workers: Annotated[int, typer.Option(help="Episodes in parallel (processes).")] = D.workers,
    executor: Annotated[
        ExecutorName, typer.Option(help="local (--workers processes) or ray (a Ray cluster's CPUs).")
    ] = D.executor,
    ray_address: Annotated[
        str | None,
        typer.Option(
            help="Ray cluster address, e.g. auto or ray://head:10001 [env RAY_ADDRESS]; without either, a Ray of our own on this machine."
        ),
    ] = D.ray_address,
    out: Annotated[
        Path, typer.Option(help="Output folder: results.jsonl, summary.csv/.md, plots, config.json.")
    ] = D.out,
    report_only: Annotated[
        bool, typer.Option(help="Only re-render tables and plots from results.jsonl.")
    ] = D.report_only,
    allow_mixed: Annotated[
        bool, typer.Option(help="Allow records of different configs in one results file.")
    ] = D.allow_mixed,
    max_steps: MaxSteps = D.max_steps,
    segmenter: Segmenter = D.segmenter,
    model: Model = D.model,
    runtime: Runtime = D.runtime,
    seed: Annotated[
        int, typer.Option(help="Base seed; each episode's seed derives from it, the scene and the setting.")
    ] = D.seed,
    backend: Backend = D.backend,
    robot: Robot = D.robot,
    robot_root: RobotRoot = D.robot_root,
    renderer: Renderer = D.renderer,
    tilt: Tilt = D.tilt,
    image_size: ImageSize = D.image_size,
    ycb_root: YcbRoot = D.ycb_root,
    objects: Objects = D.objects,
    merge_h: MergeH = D.merge_h,
    stop_changes: StopChanges = D.stop_changes,
    combine: Combine = D.combine,
    open_set: OpenSet = D.open_set,
    fusion: Annotated[
        str,
        typer.Option(
            help="Comma-separated recognition fusion rules run side by side: v2 (the default; geometry first, then a class vote) and/or paper (eq. 1). Settings of a rule other than v2 carry fusion=<rule>."
        ),
    ] = list_text(D.fusion),
    config: Annotated[
        Path | None,
        typer.Option(
            "--config",
            help="A sweep file (TOML) whose keys are these options' names (max_steps or max-steps; lists as arrays); options given here override it. It is copied to --out as sweep.toml, beside config.json (every option's final value).",
        ),
    ] = None,
) -> None:
    """Run every (scene, strategy, setting) episode and report the paper's tables and plots."""
    from smartx.cli.options import console as cli_console
    from smartx.evaluation.config import check_options, config_files, plan_sweep, resolve_options
    from smartx.evaluation.report import write_report
    from smartx.evaluation.sweep import missing_episodes, mixed_machines, report_records

    cli = {k: v for k, v in ctx.params.items() if k != "config"}
    # by name: typer vendors its own click, whose ParameterSource is not click's
    given = {
        k for k in cli if getattr(ctx.get_parameter_source(k), "name", "") in ("COMMANDLINE", "ENVIRONMENT")
    }
    options, sweep_text = resolve_options(cli, given, config)
    check_options(options)
    console = cli_console()
    results = options.out / "results.jsonl"
    if options.report_only and not results.exists():
        raise SmartxError(f"--report-only: {results} does not exist")
    if not options.report_only:
        plan, base = plan_sweep(options)
        _run(options, plan, base, config_files(options, sweep_text), console)
    records, meta = report_records(options.out)
    for warning in (missing_episodes(records, meta), options.report_only and mixed_machines(records)):
        if warning:  # a sweep that ran has warned of mixed machines already
            log.warning(f"{results}: {warning}")
    rows, comps = write_report(records, options.out, meta)
    _print_summary(distinct_rows(rows), comps, console)
    failed = [r for r in records if r["status"] != "ok"]
    console.print(
        f"{len(records)} episodes ({len(failed)} failed); wrote {options.out}/summary.csv, summary.md and plots"
    )
    if failed:
        first = failed[0]
        console.print(
            f"{len(failed)} episodes failed, e.g. {first['scene']} {first['strategy']} {first['setting']}: {first.get('error', '?')} (tracebacks in {results}); fix the cause and rerun the same command: failed episodes run again",
            style="red",
            markup=False,
        )
        raise typer.Exit(1)


def _run(options, plan, base, files: dict[str, str], console) -> None:
    """The sweep, with a progress bar; Ctrl-C keeps the finished episodes."""
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )

    from smartx.core.errors import Interrupted
    from smartx.evaluation.sweep import run_sweep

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
                options.scenes,
                options.out,
                plan,
                base,
                str(options.ycb_root) if options.ycb_root else None,
                options.workers,
                options.executor,
                options.ray_address,
                options.allow_mixed,
                on_total=lambda n: progress.update(task, total=n),
                on_done=done,
                objects=options.objects,
                files=files,
            )
        except KeyboardInterrupt:  # Ctrl-C or SIGTERM: finished episodes are on record
            progress.stop()
            raise Interrupted(
                f"interrupted: finished episodes are kept in {options.out / 'results.jsonl'}; rerun the same command to resume (the episodes in flight run again)"
            ) from None


def distinct_rows(rows: list) -> list:
    """The summary rows less the aggregates that repeat another row: "random clutters" and
    "all" of a one-level sweep are that level's row again, "random clutters" of a sweep without
    challenging scenes is "all" again."""
    from smartx.evaluation.report import RANDOM_LEVELS

    levels = {r.level for r in rows} - {"random clutters", "all"}
    covers = {"random clutters": levels & set(RANDOM_LEVELS), "all": levels}
    keep = []
    for r in rows:
        if r.level == "all" and len(levels) == 1:
            continue
        if r.level == "random clutters" and (len(covers[r.level]) == 1 or covers[r.level] == levels):
            continue
        keep.append(r)
    return keep


def _print_summary(rows, comps, console) -> None:
    from rich.table import Table

    from smartx.evaluation.report import NAMES

    unknown = any(r.unknown for r in rows)  # open set: the mean count the last look called unknown
    table = Table(
        title="P / R / F1 (%) from summed TP, FP, FN; mean #motions" + ("; mean unknown" if unknown else "")
    )
    for col in ("level", "method", "setting", "P", "R", "F1", "motions", "episodes") + (
        ("unknown",) if unknown else ()
    ):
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
            *([f"{r.unknown:.2f}"] if unknown else []),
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
