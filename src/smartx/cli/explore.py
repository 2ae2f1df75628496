"""``smartx explore`` and ``smartx demo``: one exploration episode, shown as a table."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from smartx.cli.options import (
    Backend,
    Cameras,
    ImageSize,
    Objects,
    Renderer,
    Robot,
    RobotRoot,
    Tilt,
    YcbRoot,
    backend_config,
    rig_config,
)
from smartx.core.errors import SmartxError

Strategy = Annotated[
    str,
    typer.Option(
        help="Push strategy (entry point group smartx.strategies): smart, smart-paper, smart-stack, smart-memory, none, random, sce-random; or a gym policy, policy:MODULE:FUNCTION."
    ),
]
Threshold = Annotated[
    float,
    typer.Option(
        help="Stop when the maximum recognition uncertainty falls below this (0: only --max-steps stops)."
    ),
]
MaxSteps = Annotated[int, typer.Option(help="At most this many pushes (paper: 20).")]
Segmenter = Annotated[
    str,
    typer.Option(
        help="auto (shipped model with YCB objects, oracle with proxies), unet, or oracle (ground truth + noise: an upper bound, not a result)."
    ),
]
Model = Annotated[
    Path | None,
    typer.Option(help="Segmenter checkpoint for --segmenter unet (default: assets/models/segmenter.pt)."),
]
MergeH = Annotated[
    float | None,
    typer.Option(
        "--merge-h",
        help="Merge threshold h of paper eq. 1: the mean nearest-neighbour (Chamfer) distance in metres under which two partitions (of one class, with --fusion paper) are one object.",
    ),
]
Fusion = Annotated[
    str,
    typer.Option(
        help="How partitions become objects: v2 (geometry first, then a class vote; the default) or paper (eq. 1: same class and Chamfer < h)."
    ),
]
Combine = Annotated[
    str,
    typer.Option(
        help="The answer after each look: median (each class's lower median count over every look so far; the default) or last (the last look alone, as the paper)."
    ),
]
StopChanges = Annotated[
    int | None,
    # the numbers are StrategyConfig's (stop_window, stop_changes), written out: importing it costs `smartx --help` 0.18 s
    typer.Option(
        help="Stop once fewer than this many objects changed in the recognised counts over the last 3 pushes (0: off; default: 7)."
    ),
]


def episode_config(
    strategy,
    threshold,
    max_steps,
    budget,
    segmenter,
    model,
    seed,
    backend,
    robot,
    robot_root,
    renderer,
    cameras,
    tilt,
    image_size,
    merge_h,
    pictures=True,
    fusion="v2",
    stop_changes=None,
    combine="median",
):
    from smartx.core.plugins import available
    from smartx.decision.strategies.registry import check_strategy
    from smartx.episode.loop import EpisodeConfig

    check_strategy(strategy)
    if segmenter not in ("auto", *available("segmenter")):
        raise SmartxError(
            f"unknown segmenter {segmenter!r}; available: auto, {', '.join(available('segmenter'))}"
        )
    if backend not in available("backend"):  # before any output folder is made (#16)
        raise SmartxError(f"unknown backend {backend!r}; available: {', '.join(available('backend'))}")
    from smartx.core.checks import check_seed

    check_seed(seed)
    if model is not None and not Path(model).is_file():
        raise SmartxError(f"--model {model} does not exist")
    if merge_h is not None and not 0 < merge_h < 1:  # also refuses nan and inf
        raise SmartxError(f"--merge-h must be in (0, 1) metres, got {merge_h}")
    return EpisodeConfig(
        strategy=strategy,
        threshold=threshold,
        max_steps=max_steps,
        budget=budget,
        segmenter=segmenter,
        model=str(model) if model else None,
        seed=seed,
        backend=backend,
        backend_config=backend_config(robot, renderer, robot_root),
        rig=rig_config(cameras, tilt, image_size),
        merge_h=merge_h,
        pictures=pictures,
        fusion=fusion,
        combine=combine,
        stop_changes=EpisodeConfig.stop_changes if stop_changes is None else stop_changes,
    )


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
        f"each class's lower median over {looks} looks"
        if combine == "median" and looks > 1
        else "the last look"
    )
    table.caption = f"P {100 * s['precision']:.1f}  R {100 * s['recall']:.1f}  F1 {100 * s['f1']:.1f}   (TP {s['tp']}, FP {s['fp']}, FN {s['fn']}); predicted: {how}"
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


def explore(
    scene_file: Annotated[Path, typer.Argument(help="A SceneSpec JSON file (smartx generate-scenes).")],
    strategy: Strategy = "smart",
    threshold: Threshold = 0.6,
    max_steps: MaxSteps = 20,
    budget: Annotated[int | None, typer.Option(help="Fixed number of pushes (random, sce-random).")] = None,
    segmenter: Segmenter = "auto",
    model: Model = None,
    seed: Annotated[int, typer.Option(help="Episode seed (random directions, baselines, oracle noise).")] = 0,
    out: Annotated[Path, typer.Option(help="Folder for episode.json and the step pictures.")] = Path(
        "runs/episode"
    ),
    backend: Backend = "pybullet",
    robot: Robot = "gripper",
    robot_root: RobotRoot = None,
    renderer: Renderer = "auto",
    cameras: Cameras = 5,
    tilt: Tilt = 30.0,
    image_size: ImageSize = "640x480",
    ycb_root: YcbRoot = None,
    objects: Objects = "ycb",
    merge_h: MergeH = None,
    fusion: Fusion = "v2",
    combine: Combine = "median",
    stop_changes: StopChanges = None,
    pictures: Annotated[bool, typer.Option(help="Write one picture per step.")] = True,
) -> None:
    """Explore one clutter: observe, segment, recognise, push where uncertainty is highest, repeat."""
    from rich.console import Console

    from smartx.catalogue.classes import resolve_catalogue
    from smartx.episode.loop import run_episode
    from smartx.sim.scene import SceneSpec

    spec = SceneSpec.load(scene_file)
    cfg = episode_config(
        strategy,
        threshold,
        max_steps,
        budget,
        segmenter,
        model,
        seed,
        backend,
        robot,
        robot_root,
        renderer,
        cameras,
        tilt,
        image_size,
        merge_h,
        pictures,
        fusion,
        stop_changes,
        combine,
    )
    from smartx.core.checks import check_cache, check_output_dir

    check_output_dir(out)
    check_cache()
    cat = resolve_catalogue(ycb_root, objects)
    console = Console()
    with console.status("exploring...") as status:
        episode = run_episode(
            spec,
            cfg,
            out=out,
            catalogue=cat,
            on_step=lambda i, r: status.update(
                f"step {i}: max U {r['max_uncertainty']:.3f}, {r['objects_recognised']} objects, {r['reason']}"
            ),
        )
    show_episode(episode, console)
    console.print(f"object set: {cat.describe()}; wrote {out / 'episode.json'}")


def demo(
    out: Annotated[Path, typer.Option(help="Folder for the scene, episode.json and pictures.")] = Path(
        "runs/demo"
    ),
    seed: Annotated[int, typer.Option(help="Scene seed.")] = 0,
    ycb_root: YcbRoot = None,
    objects: Objects = "ycb",
) -> None:
    """The main job on defaults: generate a hard clutter and explore it with Smart Explorer."""
    from rich.console import Console

    from smartx.catalogue.classes import resolve_catalogue
    from smartx.core.checks import check_cache, check_output_dir, check_seed
    from smartx.core.files import write_atomic
    from smartx.episode.loop import run_episode
    from smartx.sim.generate import generate_scene
    from smartx.sim.scene import BackendConfig, SceneSpec, open_scene

    check_seed(seed)
    check_output_dir(out)
    check_cache()
    cat = resolve_catalogue(ycb_root, objects)
    console = Console()
    scene_path = out / "scene.json"
    if scene_path.exists():
        spec = SceneSpec.load(scene_path)
    else:
        with (
            console.status("generating a hard clutter..."),
            open_scene("pybullet", BackendConfig(), cat) as scene,
        ):
            spec = generate_scene(scene, "hard", seed, object_set=cat.object_set)
        write_atomic(scene_path, spec.to_json())
    cfg = episode_config(
        "smart",
        0.6,
        20,
        None,
        "auto",
        None,
        seed,
        "pybullet",
        "gripper",
        None,
        "auto",
        5,
        30.0,
        "640x480",
        None,
    )
    with console.status("exploring...") as status:
        episode = run_episode(
            spec,
            cfg,
            out=out,
            catalogue=cat,
            on_step=lambda i, r: status.update(f"step {i}: max U {r['max_uncertainty']:.3f}"),
        )
    show_episode(episode, console)
    console.print(
        f"object set: {cat.describe()}; wrote {out}/episode.json and {len(episode['steps'])} step pictures"
    )


def register(app: typer.Typer) -> None:
    app.command("explore")(explore)
    app.command("demo")(demo)
