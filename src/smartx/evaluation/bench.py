"""``smartx bench``: medians of the operations users wait for, side by side per backend;
``--compare REF`` times another checkout in the same run, alternating with this one."""

from __future__ import annotations

import resource
import statistics
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from smartx.catalogue.classes import resolve_catalogue
from smartx.core.errors import SmartxError
from smartx.sim.camera import CameraRig
from smartx.sim.config import BackendConfig, RigConfig
from smartx.sim.generate import generate_scene
from smartx.sim.scene import Push, open_scene


@dataclass(frozen=True)
class BenchRow:
    what: str
    backend: str
    median_s: float
    runs: int
    target_s: float | None = None
    unit: str = "s"  # "s", "MB", or "share" (a fraction of the runs)
    runtime: str = ""  # the segmenter's (runtime.py), on the rows it changes

    @property
    def verdict(self) -> str:
        if self.target_s is None:
            return ""
        return "ok" if self.median_s <= self.target_s else "SLOW"


# Pushes for the settling statistics: the same ones every run, on every generated scene.
SETTLE_PUSHES = (
    Push(start=(-0.12, 0.0), angle=0.0, distance=0.1),
    Push(start=(0.0, -0.12), angle=1.5708, distance=0.1),
    Push(start=(0.1, 0.05), angle=3.0, distance=0.1),
)


def peak_rss_mb() -> float:
    """Peak resident memory of this process so far (Linux reports KiB)."""
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def _median(fn: Callable[[int], object], repeats: int) -> float:
    times = []
    for i in range(repeats):
        t = time.perf_counter()
        fn(i)
        times.append(time.perf_counter() - t)
    return statistics.median(times)


def scene_rows(
    backend: str,
    robots: list[str],
    repeats: int,
    ycb_root: Path | None,
    robot_root: Path | None,
    objects: str = "ycb",
) -> list[BenchRow]:
    cat = resolve_catalogue(ycb_root, objects)
    rows = []
    rig = CameraRig.build(RigConfig())
    with open_scene(backend, BackendConfig(), cat) as scene:
        specs = []

        def gen(i):
            specs.append(generate_scene(scene, "hard", 1000 + i, object_set=cat.object_set))

        rows.append(
            BenchRow(
                f"generate a hard scene ({cat.object_set})", backend, _median(gen, repeats), repeats, 10.0
            )
        )
        scene.load(specs[0])
        scene.observe(rig)  # warm-up: first render compiles shaders / uploads textures
        rows.append(
            BenchRow(
                "observe 5 views 640x480 (rgb+depth+ids)",
                backend,
                _median(lambda i: scene.observe(rig), repeats),
                repeats,
                1.0,
            )
        )
    for robot in robots:
        with open_scene(backend, BackendConfig(robot=robot, robot_root=robot_root), cat) as scene:
            rows += push_rows(scene, specs, robot, backend)
    return rows


def push_rows(scene, specs, robot: str, backend: str) -> list[BenchRow]:
    """SETTLE_PUSHES on every generated scene: how long an executed push with its
    settling takes (the push alone: loading the scene before it is not timed), how long
    settling ran in simulated time, and how often it stopped at the cap instead of at rest."""
    cap, steps, seconds = scene.config.settle_max_steps, [], []
    for spec in specs:
        for p in SETTLE_PUSHES:
            scene.load(spec)
            t = time.perf_counter()
            result = scene.push(p)
            if result.executed:  # a refused push (the UR5 cannot reach every start) is not timed
                seconds.append(time.perf_counter() - t)
                steps.append(result.settle_steps)
    if not steps:
        raise RuntimeError(f"bench: the {robot} executed none of the pushes")
    dt = scene.config.time_step
    return [
        BenchRow(
            f"one push + settle ({robot})",
            backend,
            statistics.median(seconds),
            len(seconds),
            0.35 if robot == "gripper" else 1.0,
        ),
        BenchRow(
            f"settle after a push, simulated ({robot})", backend, statistics.median(steps) * dt, len(steps)
        ),
        BenchRow(
            f"settle after a push reached the cap ({robot})",
            backend,
            sum(s >= cap for s in steps) / len(steps),
            len(steps),
            unit="share",
        ),
    ]


BENCH_SCENE_SEEDS = (2024, 2025, 2026)


def step_rows(
    backend: str,
    repeats: int,
    ycb_root: Path | None,
    segmenter: str = "auto",
    model: Path | None = None,
    objects: str = "ycb",
    runtimes: tuple[str, ...] = ("torch",),
) -> list[BenchRow]:
    """Per-stage medians of exploration steps on a hard scene (smart strategy, 5 views), per
    segmenter runtime: their episodes alternate, so a busy machine slows each alike."""
    from smartx.episode.loop import EpisodeConfig, run_episode
    from smartx.perception.segmentation.registry import open_segmenter

    cat = resolve_catalogue(ycb_root, objects)
    segs = {rt: open_segmenter(segmenter, cat, model=model, runtime=rt) for rt in runtimes}
    # A threshold no map reaches and no stop rule: every episode runs the full number of steps.
    cfg = EpisodeConfig(
        strategy="smart",
        threshold=1e-6,
        stop_changes=0,
        max_steps=max(2, repeats),
        backend=backend,
        combine="map",  # the answer changes no push: the object map's cost is timed with the rest
        pictures=False,
    )
    steps: dict[str, list] = {rt: [] for rt in runtimes}
    # Smart may find no executable push on a scene (every candidate refused): take the next one.
    for seed in BENCH_SCENE_SEEDS:
        with open_scene(backend, BackendConfig(), cat) as scene:
            spec = generate_scene(scene, "hard", seed, object_set=cat.object_set)
        for _ in range(2 if len(runtimes) > 1 else 1):
            for rt, seg in segs.items():
                episode = run_episode(spec, cfg, catalogue=cat, segmenter=seg)
                steps[rt] += [s for s in episode["steps"] if s.get("push")]  # the stop step pushes nothing
        if all(steps.values()):
            break
        steps = {rt: [] for rt in runtimes}
    if not all(steps.values()):
        raise SmartxError(
            f"bench: smart found no executable push on the hard scenes of seeds {', '.join(map(str, BENCH_SCENE_SEEDS))}"
        )
    rows = []
    for rt, seg in segs.items():
        rows += _stage_rows(backend, steps[rt], seg.describe()["name"], cfg.rig.cameras, _label(rt, seg))
    rows += fixed_look_rows(backend, spec, cat, segs, CameraRig.build(cfg.rig), 2 * repeats)
    return rows


def _stage_rows(backend: str, steps: list, name: str, views: int, runtime: str) -> list[BenchRow]:
    rows = []
    for stage, label, target in (
        ("render", "step: render 5 views", None),
        ("segment", f"step: segment 5 views ({name})", None),
        ("lift_merge", "step: lift + merge", None),
        ("uncertainty", "step: uncertainty + height map", None),
        ("answer", "step: object map (error evidence + links)", 0.03),
        ("decide", "step: decide (smart)", 0.05),
        ("push_settle", "step: push + settle", 2.0),
    ):
        rows.append(
            BenchRow(
                label,
                backend,
                statistics.median(s["timings"][stage] for s in steps),
                len(steps),
                target,
                runtime=runtime,
            )
        )
    perception = [
        s["timings"]["lift_merge"] + s["timings"]["uncertainty"] + s["timings"]["decide"] for s in steps
    ]
    rows.append(
        BenchRow(
            "step: lift + merge + uncertainty + decide",
            backend,
            statistics.median(perception),
            len(steps),
            0.5,
            runtime=runtime,
        )
    )
    rows.append(
        BenchRow(
            "step: the whole step",
            backend,
            statistics.median(sum(s["timings"].values()) for s in steps),
            len(steps),
            runtime=runtime,
        )
    )
    per_view = [s["timings"]["segment"] / views for s in steps]
    rows.append(
        BenchRow(
            f"segment one 640x480 view ({name})",
            backend,
            statistics.median(per_view),
            len(steps),
            0.06 if name != "oracle" else None,
            runtime=runtime,
        )
    )
    return rows


def _label(runtime: str, segmenter) -> str:
    """A runtime as the table shows it, with the precision it ran in (``openvino int8+fp32``)."""
    precision = segmenter.describe().get("precision")
    return f"{runtime} {precision}" if isinstance(precision, str) else runtime


def fixed_look_rows(backend: str, spec, cat, segs: dict, rig, repeats: int) -> list[BenchRow]:
    """Each segmenter alone on one look at the scene as generated, the same input every
    time, the runtimes taking turns: under ``--compare`` with two segmenters the steps'
    views differ once their pushes do, these do not."""
    with open_scene(backend, BackendConfig(), cat) as scene:
        scene.load(spec)
        look = scene.observe(rig)
    times: dict[str, list[float]] = {rt: [] for rt in segs}
    for seg in segs.values():
        seg.segment(look)  # warm-up: the first call sets up kernels for the input size
    for _ in range(repeats):
        for rt, seg in segs.items():
            t = time.perf_counter()
            seg.segment(look)
            times[rt].append((time.perf_counter() - t) / len(look.views))
    rows = []
    for rt, seg in segs.items():
        name = seg.describe()["name"]
        rows.append(
            BenchRow(
                f"segment one 640x480 view, one fixed look ({name})",
                backend,
                statistics.median(times[rt]),
                repeats,
                0.06 if name != "oracle" else None,
                runtime=_label(rt, seg),
            )
        )
    return rows


def run_bench(
    backends: list[str],
    robots: list[str],
    repeats: int,
    ycb_root=None,
    robot_root=None,
    console=None,
    steps: bool = True,
    segmenter: str = "auto",
    model: Path | None = None,
    objects: str = "ycb",
    runtimes: tuple[str, ...] = ("torch",),
) -> list[BenchRow]:
    rows: list[BenchRow] = []
    # pybullet first: its EGL plugin renders black once MuJoCo's EGL context ran in the process
    for backend in sorted(backends, key=lambda b: b != "pybullet"):
        if console:
            console.print(f"[dim]timing {backend}...[/dim]")
        rows += scene_rows(backend, robots, repeats, ycb_root, robot_root, objects)
        if steps:
            rows += step_rows(backend, repeats, ycb_root, segmenter, model, objects, runtimes)
    # One bench process does what one evaluate worker does (scene, renderer, segmenter, episode).
    rows.append(
        BenchRow(
            "peak RSS of the process (one worker's work)",
            ",".join(sorted(backends)),
            peak_rss_mb(),
            1,
            2048.0,
            unit="MB",
        )
    )
    return rows


def _fmt(value: float, unit: str) -> str:
    return f"{value:.0f} MB" if unit == "MB" else f"{value:.0%}" if unit == "share" else f"{value:.3f}"


def print_table(rows: list[BenchRow], console) -> None:
    from rich.table import Table

    from smartx.core.host import cpu_flags, cpu_name

    table = Table(title=f"smartx bench (medians, seconds) on {cpu_name()}")
    for col in ("what", "backend", "runtime", "median", "target", "", "runs"):
        table.add_column(col)
    for r in rows:
        target = "" if r.target_s is None else f"< {_fmt(r.target_s, r.unit)}"
        table.add_row(r.what, r.backend, r.runtime, _fmt(r.median_s, r.unit), target, r.verdict, str(r.runs))
    console.print(table)
    flags = sorted(cpu_flags() & SPEED_FLAGS)
    console.print(f"CPU flags: {' '.join(flags) or 'none of ' + ', '.join(sorted(SPEED_FLAGS))}")
    backends = sorted({r.backend for r in rows if "," not in r.backend})
    if len(backends) == 2:
        _ratios(rows, backends, lambda r: r.backend, console)
    runtimes = list(dict.fromkeys(r.runtime for r in rows if r.runtime))
    if len(runtimes) == 2:
        for backend in backends:
            _ratios([r for r in rows if r.backend == backend], runtimes, lambda r: r.runtime, console)


SPEED_FLAGS = frozenset({"avx2", "avx512f", "avx512_vnni", "avx_vnni", "avx512_bf16", "amx_bf16", "amx_int8"})


def _ratios(rows: list[BenchRow], sides: list[str], side, console) -> None:
    """``what: a/b = ratio`` for every row measured on both sides."""
    a, b = sides
    for what in dict.fromkeys(r.what for r in rows):
        pair = {side(r): r.median_s for r in rows if r.what == what}
        if len(pair) == 2 and pair[b] > 0:
            console.print(f"{what}: {a}/{b} = {pair[a] / pair[b]:.2f}x")
