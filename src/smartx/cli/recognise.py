"""``smartx recognise FRAMES_DIR...``: counts, the uncertainty picture and the next push from
recorded frames; several folders are looks in order (pushes between them), answered as an
episode answers its looks (``--combine``)."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from typing import Annotated

import typer

from smartx.cli.options import CombineName, Model, Runtime
from smartx.core.errors import SmartxError
from smartx.decision.config import StrategyConfig
from smartx.episode.loop import EpisodeConfig
from smartx.perception.recognition.open_set import OPEN_SET, OPEN_SET_OTHER

OUT_JSON = "recognition.json"
OUT_PICTURE = "uncertainty.png"


def recognise_frames_cmd(
    frames_dirs: Annotated[
        list[Path],
        typer.Argument(
            metavar="FRAMES_DIR...",
            help="A frames folder: frames.json, RGB and depth per view (smartx render writes one; docs/concepts/frames-format.md); several: looks of the same clutter in order, pushed in between (smartx frames import writes a sequence).",
        ),
    ],
    out: Annotated[
        Path, typer.Option(help=f"Folder for {OUT_JSON} (counts, next push) and {OUT_PICTURE}.")
    ] = Path("runs/recognise"),
    strategy: Annotated[
        str,
        typer.Option(
            help="Push strategy (entry point group smartx.strategies): smart, smart-paper, smart-stack, smart-memory, smart-evidence, sce-random, random, none."
        ),
    ] = EpisodeConfig.strategy,
    threshold: Annotated[
        float,
        typer.Option(help="Propose no push when the peak uncertainty is below this (0: always propose one)."),
    ] = 0.0,  # unlike an episode's StrategyConfig.threshold: frames ask for the next push, so one is proposed
    segmenter: Annotated[
        str,
        typer.Option(
            help="auto (the shipped model) or unet; the oracle needs a simulator's ground truth, which frames do not have."
        ),
    ] = EpisodeConfig.segmenter,
    model: Model = None,
    seed: Annotated[
        int, typer.Option(help="Seed of the strategy's random choices (as an episode's --seed).")
    ] = StrategyConfig.seed,
    open_set: Annotated[
        bool,
        typer.Option(
            "--open-set/--closed-set",
            help=f"Count what no catalogue class explains as unknown (agreement under {OPEN_SET}, a probability of other of at least {OPEN_SET_OTHER}, or too large for its class) instead of forcing it into the nearest class.",
        ),
    ] = EpisodeConfig.open_set,
    runtime: Runtime = EpisodeConfig.runtime,
    merge_h: Annotated[
        float | None,
        typer.Option("--merge-h", help="Merge threshold h in metres (recognition's default when not given)."),
    ] = EpisodeConfig.merge_h,
    fusion: Annotated[
        str, typer.Option(help="How partitions become objects: v2 (the default) or paper (eq. 1).")
    ] = EpisodeConfig.fusion,
    combine: Annotated[
        CombineName,
        typer.Option(
            help="With several folders, the answer from their looks: median (each class's lower median count; the default), last (the last look alone) or evidence (objects counted by their chance of not being a duplicate, the mean over the looks); map needs the pushes made, which frames do not record."
        ),
    ] = EpisodeConfig.combine,
) -> None:
    """Recognise every object in recorded RGB-D frames: counts per class, the uncertainty map, the next push."""
    import json

    from rich.table import Table

    from smartx.cli.options import console as cli_console
    from smartx.core.checks import check_output_dir, check_seed
    from smartx.core.plugins import available

    # Every option is checked before the frames are read and anything is written.
    from smartx.decision.strategies.registry import check_strategy

    check_strategy(strategy)  # a registered strategy, or a gym policy (policy:MODULE:FUNCTION)
    if segmenter == "oracle":
        raise SmartxError(
            "--segmenter oracle reads a simulator's ground truth, which recorded frames do not have; use auto or unet"
        )
    if segmenter not in ("auto", *available("segmenter")):
        raise SmartxError(
            f"unknown segmenter {segmenter!r}; available: auto, {', '.join(n for n in available('segmenter') if n != 'oracle')}"
        )
    if not 0 <= threshold < 100:
        raise SmartxError(f"--threshold must be in [0, 100) (0: always propose a push), got {threshold}")
    if model is not None and not model.is_file():
        raise SmartxError(f"--model {model} does not exist")
    if merge_h is not None and not 0 < merge_h < 1:
        raise SmartxError(f"--merge-h must be in (0, 1) metres, got {merge_h}")
    check_seed(seed)
    from smartx.perception.recognition.looks import COMBINES

    if combine not in COMBINES or combine == "map":
        raise SmartxError(
            f"--combine {combine!r}: use median, last or evidence (map needs the pushes made between the looks, which frames folders do not record)"
        )
    from smartx.episode.options import segmenter_runtime

    runtime = segmenter_runtime(runtime, segmenter, model)
    check_output_dir(out)
    from smartx.perception.recognition.fusion import FUSIONS, RecognitionConfig

    if fusion not in FUSIONS:
        raise SmartxError(f"unknown --fusion {fusion!r}; use one of {', '.join(FUSIONS)}")
    rec_cfg = (
        RecognitionConfig(fusion=fusion, open_set=OPEN_SET, open_set_other=OPEN_SET_OTHER)
        if open_set
        else RecognitionConfig(fusion=fusion)
    )
    if merge_h is not None:
        rec_cfg = replace(rec_cfg, h=merge_h)

    from smartx.sim.frames import read_frames

    looks = [read_frames(d) for d in frames_dirs]  # every folder read before anything is segmented or written
    frames_dir, frames = frames_dirs[-1], looks[-1]

    from smartx.catalogue.classes import resolve_catalogue
    from smartx.decision.propose import proposal_dict, propose
    from smartx.decision.strategies.registry import create_strategy
    from smartx.perception.segmentation.registry import open_segmenter

    seg = open_segmenter(segmenter, resolve_catalogue(), model=model, seed=seed, runtime=runtime)
    if seg.uses_ground_truth:  # auto falls back to the oracle when no model is installed
        raise SmartxError(
            f"no trained segmenter to use ({seg.describe().get('chosen_by', seg.name)}); pass --model CHECKPOINT"
        )
    strat = create_strategy(strategy, StrategyConfig(threshold=threshold, seed=seed))
    console = cli_console()
    results = []
    with console.status(f"recognising {sum(len(f.views) for f in looks)} views..."):
        for look in looks:  # the strategy's push is the last look's
            results.append(propose(look.observation(), look.workspace, seg, strat, rec_cfg, seed=seed))
    result = results[-1]
    record = {"frames": str(frames_dir), **proposal_dict(result, seg.describe(), strategy)}
    if len(looks) > 1:
        record.update(_combined(frames_dirs, results, combine, rec_cfg))
    if frames.table_fit is not None:  # no pose given: the world frame is on the fitted table
        record["table_fit"] = frames.table_fit.to_dict()
    _write_outputs(out, frames, result, record)

    title = f"{frames_dir}: {len(frames.views)} views, segmenter {seg.name}"
    if len(looks) > 1:
        title = f"{len(looks)} looks ({combine}), the last {title}"
    table = Table(title=title)
    table.add_column("class")
    table.add_column("count", justify="right")
    for name, n in record["counts"].items():
        table.add_row(name, str(n))
    if open_set or record["unknown"]:
        table.add_row("[dim]unknown[/dim]", f"[dim]{record['unknown']}[/dim]")
    table.caption = (
        f"{record['objects_recognised']} objects; peak uncertainty {record['max_uncertainty']:.3f}"
    )
    console.print(table)
    if frames.table_fit is not None:
        fit = frames.table_fit
        console.print(
            f"no camera pose given: fitted the table plane ({fit.inlier_share:.0%} of the depth on it, "
            f"camera {fit.camera_height:.2f} m above it, tilted {fit.tilt_deg:.0f} degrees)"
        )
    print(
        json.dumps({"push": record["push"], "reason": record["reason"]})
    )  # plain JSON on stdout, for scripts
    console.print(f"wrote {out / OUT_JSON} and {out / OUT_PICTURE}")


def _combined(frames_dirs: list[Path], results: list, rule: str, rec_cfg) -> dict:
    """The answer of several looks (``looks.combine_counts``, as an episode's), with each look's own counts."""
    from smartx.perception.recognition.looks import combine_counts
    from smartx.perception.recognition.suspicion import distinct_counts

    if rule == "evidence":
        per_look = [
            distinct_counts(r.recognition, r.instances, r.height_map, r.grid, rec_cfg)[1] for r in results
        ]
    else:
        per_look = [r.counts for r in results]
    counts = combine_counts(per_look, rule)
    return {
        "counts": counts,
        "objects_recognised": int(sum(counts.values())),
        "combine": rule,
        "looks": [{"frames": str(d), "counts": r.counts} for d, r in zip(frames_dirs, results)],
    }


def _write_outputs(out: Path, frames, result, record: dict) -> None:
    """Both files or neither: everything is encoded in memory before the first is written."""
    import json

    from smartx.core.files import png_bytes, write_atomic
    from smartx.viz.pictures import step_image

    picture = png_bytes(
        step_image(
            frames.observation(),
            result.uncertainty,
            result.grid,
            result.decision,
            executed=result.push is not None,
            counts=record["counts"],
            instances=result.instances,
            recognition=result.recognition,
        )  # green: the push to make
    )
    write_atomic(out / OUT_JSON, json.dumps(record, indent=1, sort_keys=True) + "\n")
    write_atomic(out / OUT_PICTURE, picture)


def register(app: typer.Typer) -> None:
    app.command("recognise")(recognise_frames_cmd)
