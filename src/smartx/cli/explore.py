"""``smartx explore`` and ``smartx demo``: one exploration episode, shown as a table."""

from __future__ import annotations

import contextlib
import logging
from pathlib import Path
from typing import Annotated

import typer

from smartx.cli.options import (
    Backend,
    Cameras,
    CombineName,
    FusionName,
    ImageSize,
    Model,
    Objects,
    Renderer,
    Robot,
    RobotRoot,
    Runtime,
    Tilt,
    YcbRoot,
)
from smartx.decision.config import StrategyConfig
from smartx.episode.loop import EpisodeConfig
from smartx.episode.options import IMAGE_SIZE
from smartx.sim.config import BackendConfig, RigConfig

log = logging.getLogger("smartx.explore")

Strategy = Annotated[
    str,
    typer.Option(
        help="Push strategy (entry point group smartx.strategies): smart, smart-paper, smart-stack, smart-memory, smart-evidence, none, random, sce-random; or a gym policy, policy:MODULE:FUNCTION."
    ),
]
Threshold = Annotated[
    float,
    typer.Option(
        help="Stop when the maximum recognition uncertainty falls below this (0: only --max-steps stops)."
    ),
]
MaxSteps = Annotated[int, typer.Option(help="At most this many pushes (paper: 20).")]


def _segmenters(incomplete: str) -> list[str]:
    from importlib.metadata import entry_points

    names = ["auto", *sorted(e.name for e in entry_points(group="smartx.segmenters"))]
    return [n for n in names if n.startswith(incomplete)]


Segmenter = Annotated[
    str,
    typer.Option(
        help="auto (shipped model with YCB objects, oracle with proxies), unet, or oracle (ground truth + noise: an upper bound, not a result).",
        autocompletion=_segmenters,
    ),
]
MergeH = Annotated[
    float | None,
    typer.Option(
        "--merge-h",
        help="Merge threshold h of paper eq. 1: the mean nearest-neighbour (Chamfer) distance in metres under which two partitions (of one class, with --fusion paper) are one object.",
    ),
]
Fusion = Annotated[
    FusionName,
    typer.Option(
        help="How partitions become objects: v2 (geometry first, then a class vote; the default) or paper (eq. 1: same class and Chamfer < h)."
    ),
]
Combine = Annotated[
    CombineName,
    typer.Option(
        help="The answer after each look: median (each class's lower median count over every look so far; the default), last (the last look alone, as the paper), evidence (objects counted by their chance of not being a duplicate) or map (an object map: the median object by object, with those chances); evidence and map are calibrated for the 5-camera pybullet rig."
    ),
]
OpenSet = Annotated[
    bool,
    typer.Option(
        "--open-set/--closed-set",
        help="Count what no catalogue class explains as unknown (the calibrated open-set rule, as recognise --open-set); closed set: only what the segmenter itself calls other.",
    ),
]
StopChanges = Annotated[
    int,
    typer.Option(
        help=f"Stop once fewer than this many objects changed in the recognised counts over the last {StrategyConfig.stop_window} pushes (0: off)."
    ),
]


def show_episode(episode: dict, console) -> None:
    from rich.table import Table

    pred, truth = episode["final_counts"], episode["ground_truth"]
    table = Table(
        title=f"{episode['strategy']}: {episode['pushes']} pushes, segmenter {episode['segmenter']['name']}"
    )
    for col in ("class", "predicted", "true", ""):
        table.add_column(col, justify="right" if col in ("predicted", "true") else "left")
    for name in sorted(set(pred) | set(truth)):
        p, t = pred.get(name, 0), truth.get(name, 0)
        table.add_row(name, str(p), str(t), "" if p == t else ("over" if p > t else "under"))
    s = episode["score"]
    looks = 1 + sum(st.get("push") is not None for st in episode["steps"][:-1])
    combine = episode.get("config", {}).get("combine", "last")
    how = (
        "the last look"
        if combine == "last" or looks == 1
        else f"each class's lower median over {looks} looks"
        if combine == "median"
        else f"the object map of {looks} looks"
    )
    unknown = episode["steps"][-1].get("unknown", 0)  # open set: found, explained by no class, not counted
    table.caption = (
        f"P {100 * s['precision']:.1f}  R {100 * s['recall']:.1f}  F1 {100 * s['f1']:.1f}   (TP {s['tp']}, FP {s['fp']}, FN {s['fn']}); predicted: {how}"
        + (f"; {unknown} unknown in the last look (not counted)" if unknown else "")
    )
    console.print(table)
    if episode.get("breakdown"):
        show_breakdown(episode, console)


def show_breakdown(episode: dict, console) -> None:
    """The last step's error kinds (ground truth, scoring only) and the objects behind them."""
    from rich.table import Table

    from smartx.scoring.breakdown import KINDS

    b = episode["breakdown"]
    fusion = episode.get("config", {}).get("fusion", "?")
    table = Table(title=f"errors by kind, last look (fusion {fusion}; ground truth, scoring only)")
    for kind in KINDS:
        table.add_column(kind.replace("_", " "), justify="right")
    table.add_row(*(str(b.get(kind, 0)) for kind in KINDS))
    wrong = [o for o in episode["steps"][-1].get("objects", []) if o["kind"] != "correct"]
    if wrong:
        table.caption = "; ".join(
            f"{o['kind']}: {o['class']}"
            + (f" (is {o['true_class']})" if o["kind"] == "confusion" else "")
            + f", {o['views']} view{'s' * (o['views'] != 1)}"
            for o in wrong
        )
    console.print(table)


@contextlib.contextmanager
def episode_progress(console, max_steps: int, what: str):
    """A progress bar over the episode's looks (the first look, then at most ``max_steps``
    pushes); yields ``run_episode``'s ``on_step``. Each step is also an INFO log line (-v)."""
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    columns = (TextColumn("[bold]{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn())
    with Progress(*columns, TextColumn("{task.fields[last]}"), console=console, transient=True) as progress:
        task = progress.add_task(what, total=max_steps + 1, last="first look...")

        def on_step(i: int, r: dict) -> None:
            short = f"step {i}: max U {r['max_uncertainty']:.3f}, {r['objects_recognised']} objects"
            log.info(f"{short}, {r['reason']}")  # the reason is a sentence: too long for the bar
            progress.update(task, completed=i + 1, last=short)

        yield on_step


def explore(
    scene_file: Annotated[Path, typer.Argument(help="A SceneSpec JSON file (smartx generate-scenes).")],
    strategy: Strategy = EpisodeConfig.strategy,
    threshold: Threshold = EpisodeConfig.threshold,
    max_steps: MaxSteps = EpisodeConfig.max_steps,
    budget: Annotated[
        int | None, typer.Option(help="Fixed number of pushes (random, sce-random).")
    ] = EpisodeConfig.budget,
    segmenter: Segmenter = EpisodeConfig.segmenter,
    model: Model = None,
    runtime: Runtime = EpisodeConfig.runtime,
    seed: Annotated[
        int, typer.Option(help="Episode seed (random directions, baselines, oracle noise).")
    ] = EpisodeConfig.seed,
    out: Annotated[Path, typer.Option(help="Folder for episode.json and the step pictures.")] = Path(
        "runs/episode"
    ),
    backend: Backend = EpisodeConfig.backend,
    robot: Robot = BackendConfig.robot,
    robot_root: RobotRoot = None,
    renderer: Renderer = BackendConfig.renderer,
    cameras: Cameras = RigConfig.cameras,
    tilt: Tilt = RigConfig.tilt_deg,
    image_size: ImageSize = IMAGE_SIZE,
    ycb_root: YcbRoot = None,
    objects: Objects = "ycb",
    merge_h: MergeH = EpisodeConfig.merge_h,
    fusion: Fusion = EpisodeConfig.fusion,
    combine: Combine = EpisodeConfig.combine,
    open_set: OpenSet = EpisodeConfig.open_set,
    stop_changes: StopChanges = EpisodeConfig.stop_changes,
    pictures: Annotated[bool, typer.Option(help="Write one picture per step.")] = EpisodeConfig.pictures,
    video: Annotated[
        Path | None,
        typer.Option(
            help="Also write the episode as a video, a step a second: PATH.mp4 (MPEG-4), or PATH.gif (written instead of an MP4 where OpenCV has no MPEG-4 encoder). Needs the step pictures."
        ),
    ] = None,
) -> None:
    """Explore one clutter: observe, segment, recognise, push where uncertainty is highest, repeat."""
    from smartx.catalogue.classes import resolve_catalogue
    from smartx.cli.options import console as cli_console
    from smartx.episode.loop import run_episode
    from smartx.episode.options import episode_config
    from smartx.sim.scene import SceneSpec

    spec = SceneSpec.load(scene_file)
    cfg = episode_config(
        strategy=strategy,
        threshold=threshold,
        max_steps=max_steps,
        budget=budget,
        segmenter=segmenter,
        model=model,
        runtime=runtime,
        seed=seed,
        backend=backend,
        robot=robot,
        robot_root=robot_root,
        renderer=renderer,
        cameras=cameras,
        tilt=tilt,
        image_size=image_size,
        merge_h=merge_h,
        pictures=pictures,
        fusion=fusion,
        stop_changes=stop_changes,
        combine=combine,
        open_set=open_set,
    )
    from smartx.core.checks import check_cache, check_output_dir
    from smartx.core.errors import SmartxError

    if video is not None and not pictures:
        raise SmartxError("--video is made of the step pictures: drop --no-pictures")
    if video is not None and video.suffix.lower() not in (".mp4", ".gif"):
        raise SmartxError(f"--video {video}: the file must end in .mp4 or .gif")
    check_output_dir(out)
    check_cache()
    cat = resolve_catalogue(ycb_root, objects)
    console = cli_console()
    with episode_progress(console, cfg.max_steps, "exploring") as on_step:
        episode = run_episode(spec, cfg, out=out, catalogue=cat, on_step=on_step)
    show_episode(episode, console)
    console.print(f"object set: {cat.describe()}; wrote {out / 'episode.json'}")
    if video is not None:
        from smartx.viz.video import episode_video

        console.print(f"wrote the video {episode_video(out, episode, video)}")


def demo(
    out: Annotated[Path, typer.Option(help="Folder for the scene, episode.json and pictures.")] = Path(
        "runs/demo"
    ),
    seed: Annotated[int, typer.Option(help="Scene seed.")] = EpisodeConfig.seed,
    ycb_root: YcbRoot = None,
    objects: Objects = "ycb",
    runtime: Runtime = EpisodeConfig.runtime,
) -> None:
    """The main job on defaults: generate a hard clutter and explore it with Smart Explorer."""
    from smartx.catalogue.classes import resolve_catalogue
    from smartx.cli.options import console as cli_console
    from smartx.core.checks import check_cache, check_output_dir, check_seed
    from smartx.core.files import write_atomic
    from smartx.episode.loop import run_episode
    from smartx.episode.options import episode_config
    from smartx.sim.generate import generate_scene
    from smartx.sim.scene import SceneSpec, open_scene

    check_seed(seed)
    check_output_dir(out)
    check_cache()
    cat = resolve_catalogue(ycb_root, objects)
    console = cli_console()
    scene_path = out / "scene.json"
    if scene_path.exists():
        spec = SceneSpec.load(scene_path)
    else:
        with (
            console.status("generating a hard clutter..."),
            open_scene(EpisodeConfig.backend, BackendConfig(), cat) as scene,
        ):
            spec = generate_scene(scene, "hard", seed, object_set=cat.object_set)
        write_atomic(scene_path, spec.to_json())
    cfg = episode_config(seed=seed, runtime=runtime)  # every other knob at its default, as `smartx explore`'s
    with episode_progress(console, cfg.max_steps, "exploring") as on_step:
        episode = run_episode(spec, cfg, out=out, catalogue=cat, on_step=on_step)
    show_episode(episode, console)
    console.print(
        f"object set: {cat.describe()}; wrote {out}/episode.json and {len(episode['steps'])} step pictures"
    )


def register(app: typer.Typer) -> None:
    app.command("explore")(explore)
    app.command("demo")(demo)
