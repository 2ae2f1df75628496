"""The ``smartx`` command line: thin shells over library functions.

Heavy modules (pybullet, mujoco, torch, cv2, scipy) are imported inside commands so that
``smartx --help`` stays fast; the config dataclasses are imported at load, because every
option's default is its config field's (tests/cli/test_config.py).
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Annotated

import typer

from smartx.cli.options import (
    Backend,
    Cameras,
    ImageSize,
    LevelName,
    Model,
    Objects,
    Renderer,
    RobotRoot,
    Tilt,
    YcbRoot,
    set_verbosity,
)
from smartx.cli.options import console as _console
from smartx.core.checks import check_cache, check_output_dir, check_output_file, check_seed
from smartx.core.errors import SmartxError
from smartx.episode.loop import EpisodeConfig
from smartx.episode.options import IMAGE_SIZE, backend_config, rig_config
from smartx.sim.config import BackendConfig, RigConfig

app = typer.Typer(
    help="Smart Explorer: recognise every object in dense clutter by looking with several RGB-D cameras and pushing where recognition is least certain.",
    no_args_is_help=True,
    add_completion=True,  # --install-completion / --show-completion: commands, options and their choices
    pretty_exceptions_enable=False,
)
assets_app = typer.Typer(help="The object catalogue and the meshes found for it.", no_args_is_help=True)
app.add_typer(assets_app, name="assets")


def _print_version(value: bool) -> None:
    if value:
        from smartx.core.version import __version__

        typer.echo(f"smartx {__version__}")
        raise typer.Exit()


@app.callback()
def _options(
    version: Annotated[
        bool,
        typer.Option("--version", is_eager=True, callback=_print_version, help="Print the version and exit."),
    ] = False,
    quiet: Annotated[
        bool, typer.Option("--quiet", "-q", help="Errors only: no progress, no tables, no warnings.")
    ] = False,
    verbose: Annotated[
        int,
        typer.Option("--verbose", "-v", count=True, help="Log what smartx does on stderr (-vv: debug)."),
    ] = 0,
) -> None:
    """Smart Explorer: recognise every object in dense clutter by looking with several RGB-D cameras and pushing where recognition is least certain."""
    if quiet and verbose:
        raise SmartxError("-q and -v contradict each other; give one")
    set_verbosity(quiet, verbose)


@assets_app.command("check")
def assets_check(ycb_root: YcbRoot = None, objects: Objects = "ycb") -> None:
    """Report which object set is in use and what was found for each of the 27 classes."""
    from rich.table import Table

    from smartx.catalogue.classes import classes, resolve_catalogue

    cat = resolve_catalogue(ycb_root, objects)
    table = Table(title=f"object set: {cat.describe()}")
    for col in ("index", "class", "status", "found"):
        table.add_column(col)
    rows = cat.check()
    for c, (name, status, detail) in zip(classes(), rows):
        table.add_row(str(c.index), name, status, detail)
    _console().print(table)
    damaged = [name for name, status, _ in rows if status == "damaged"]
    if damaged:
        raise SmartxError(f"{len(damaged)} damaged object(s): {', '.join(damaged)}")


@assets_app.command("build")
def assets_build(
    source: Annotated[
        Path, typer.Option("--from", help="A YCB tree in the google_16k layout (<id>_<name>/google_16k/).")
    ],
    out: Annotated[
        Path | None,
        typer.Option("--out", help="Output folder [default: the embedded subset, assets/ycb_subset]."),
    ] = None,
) -> None:
    """Derive the compact YCB subset smartx runs on (meshes, textures, collision pieces, manifest)."""
    from smartx.catalogue.build import build_subset
    from smartx.catalogue.classes import SUBSET, classes

    if not source.is_dir():
        raise SmartxError(f"--from {source} is not a directory")
    if out is not None and out.exists() and not out.is_dir():
        raise SmartxError(f"--out {out} exists and is not a folder")
    target = out or SUBSET
    with _console().status("deriving") as status:
        done = []

        def on_class(name: str) -> None:
            done.append(name)
            status.update(f"derived {len(done)}/{len(classes())}: {name}")

        manifest = build_subset(source, target, on_class)
    size = sum(p.stat().st_size for p in target.rglob("*") if p.is_file())
    _console().print(f"wrote {len(done)} classes to {target} ({size / 1e6:.1f} MB), manifest {manifest}")


@app.command("generate-scenes")
def generate_scenes_cmd(
    level: Annotated[
        LevelName,
        typer.Option(
            help="easy (10 objects), normal (15), hard (20) or challenging (20, arranged for occlusion)."
        ),
    ] = "hard",
    count: Annotated[int, typer.Option(help="Number of scenes.")] = 10,
    seed: Annotated[int, typer.Option(help="Batch seed; scene i gets a seed derived from (seed, i).")] = 0,
    out: Annotated[Path, typer.Option(help="Output folder for scene_NNNN.json.")] = Path("scenes"),
    backend: Backend = EpisodeConfig.backend,
    ycb_root: YcbRoot = None,
    objects: Objects = "ycb",
    overwrite: Annotated[
        bool,
        typer.Option(help="Replace scenes in --out of another level, seed, object set or --distractors."),
    ] = False,
    distractors: Annotated[
        int,
        typer.Option(
            help="Procedural objects outside the catalogue (boxes, cylinders, spheres, tori, convex hulls) dropped in and around each settled clutter and written into the scene file (pybullet; 0 to 12): clutters with unknown objects (docs/guides/real-camera.md)."
        ),
    ] = 0,  # GeneratorSettings.distractors (not imported here: the CLI starts without numpy)
) -> None:
    """Generate dense clutters as SceneSpec JSON files (resumable: this batch's scenes already in --out are kept; another batch's are refused unless --overwrite)."""
    from rich.progress import Progress

    from smartx.catalogue.classes import resolve_catalogue
    from smartx.sim.distractors import BACKENDS
    from smartx.sim.generate import LEVELS, GeneratorSettings, generate_scenes
    from smartx.sim.scene import open_scene

    if level not in LEVELS:
        raise SmartxError(f"--level must be one of {', '.join(LEVELS)}, got {level!r}")
    if count < 1:
        raise SmartxError(f"--count must be at least 1, got {count}")
    settings = GeneratorSettings(distractors=distractors)  # checks the range
    if distractors and backend not in BACKENDS:
        raise SmartxError(
            f"--distractors needs a backend that can add them ({', '.join(BACKENDS)}); --backend {backend} cannot"
        )
    check_seed(seed)
    check_output_dir(out)
    check_cache()
    cat = resolve_catalogue(ycb_root, objects)
    console = _console()
    removed = placed = 0
    with open_scene(backend, backend_config(), cat) as scene, Progress(console=console) as progress:
        task = progress.add_task(f"{level} scenes ({backend}, {cat.object_set})", total=count)

        def done(i, spec):
            nonlocal removed, placed
            removed += len(spec.removed) if spec else 0
            placed += len(spec.distractors) if spec else 0
            progress.advance(task)

        paths = generate_scenes(
            scene,
            out,
            level,
            count,
            seed,
            settings,
            object_set=cat.object_set,
            on_scene=done,
            overwrite=overwrite,
        )
    console.print(
        f"wrote {len(paths)} scenes to {out} (object set: {cat.describe()}; {removed} objects left the workspace and were removed"
        + (f"; {placed} distractors on the table" if distractors else "")
        + ")"
    )


@app.command("render")
def render_cmd(
    scene_file: Annotated[Path, typer.Argument(help="A SceneSpec JSON file.")],
    out: Annotated[Path, typer.Option(help="Folder for the PNGs.")] = Path("views"),
    backend: Backend = EpisodeConfig.backend,
    ycb_root: YcbRoot = None,
    objects: Objects = "ycb",
    renderer: Renderer = BackendConfig.renderer,
    cameras: Cameras = RigConfig.cameras,
    tilt: Tilt = RigConfig.tilt_deg,
    image_size: ImageSize = IMAGE_SIZE,
) -> None:
    """Render every view's RGB, depth and instance ids, and the height map, as PNGs, with frames.json (what smartx recognise reads)."""
    from smartx.sim.scene import SceneSpec
    from smartx.viz.render import render_scene_pngs

    spec = SceneSpec.load(scene_file)
    rig = rig_config(cameras, tilt, image_size)
    check_output_dir(out)
    check_cache()
    written = render_scene_pngs(spec, out, backend, backend_config(renderer=renderer), rig, ycb_root, objects)
    _console().print(f"wrote {len(written)} images to {out}")


@app.command("bench")
def bench_cmd(
    backend: Annotated[
        str, typer.Option(help="Comma-separated backends, measured side by side.")
    ] = EpisodeConfig.backend,
    repeats: Annotated[int, typer.Option(help="Runs per measurement; the median is reported.")] = 3,
    robots: Annotated[
        str,
        typer.Option(
            help="Comma-separated robots to time pushes with: gripper, ur5 (its files come from --robot-root, not the package)."
        ),
    ] = "gripper",
    ycb_root: YcbRoot = None,
    objects: Objects = "ycb",
    robot_root: RobotRoot = None,
    json_out: Annotated[Path | None, typer.Option("--json", help="Also write the rows as JSON.")] = None,
    steps: Annotated[
        bool, typer.Option(help="Also time the stages of exploration steps on a hard scene.")
    ] = True,
    segmenter: Annotated[
        str, typer.Option(help="Segmenter for the step timings (auto: the shipped model with YCB objects).")
    ] = EpisodeConfig.segmenter,
    model: Model = None,
    runtime: Annotated[
        str,
        typer.Option(
            help="Comma-separated segmenter runtimes (torch, openvino, auto), timed in turns on the same scenes, each stage's ratio printed."
        ),
    ] = EpisodeConfig.runtime,
    compare: Annotated[
        str | None,
        typer.Option(
            "--compare",
            help="Also time REF (a smartx checkout folder or a git revision), alternating with this one in the same run, and print REF / this.",
        ),
    ] = None,
    rounds: Annotated[int, typer.Option(help="With --compare: bench runs per side, alternating.")] = 2,
) -> None:
    """Time scene generation, rendering, pushing and the exploration step (medians)."""
    from smartx.evaluation.bench import print_table, run_bench

    if repeats < 1:
        raise SmartxError(f"--repeats must be at least 1, got {repeats}")
    if rounds < 1:
        raise SmartxError(f"--rounds must be at least 1, got {rounds}")
    from smartx.perception.segmentation.runtime import check_runtime

    runtimes = tuple(dict.fromkeys(check_runtime(r.strip()) for r in runtime.split(",") if r.strip()))
    if not 1 <= len(runtimes) <= 2:
        raise SmartxError(f"--runtime must name one or two runtimes, got {runtime!r}")
    from smartx.core.plugins import available
    from smartx.sim.pushing import ROBOTS

    backends, robot_names = [b for b in backend.split(",") if b], [r for r in robots.split(",") if r]
    for option, text, names, known in (
        ("--backend", backend, backends, available("backend")),
        ("--robots", robots, robot_names, ROBOTS),
    ):  # before the first measurement, not after seconds of it
        if not names or set(names) - set(known):
            raise SmartxError(f"{option} must be a comma-separated list of {', '.join(known)}, got {text!r}")
    if json_out:
        check_output_file(json_out, "--json")
    check_cache()
    if compare is not None:
        from dataclasses import asdict

        from smartx.evaluation.bench_compare import compare as run_compare
        from smartx.evaluation.bench_compare import print_compare

        args = [
            "--backend",
            backend,
            "--repeats",
            str(repeats),
            "--robots",
            robots,
            "--objects",
            objects,
            "--segmenter",
            segmenter,
            "--steps" if steps else "--no-steps",
        ]
        if len(runtimes) > 1:
            raise SmartxError("--compare times one --runtime on both sides; give one")
        if ",".join(runtimes) != "torch":  # a checkout older than the option knows torch alone
            args += ["--runtime", ",".join(runtimes)]
        for flag, value in (("--ycb-root", ycb_root), ("--robot-root", robot_root), ("--model", model)):
            if value is not None:
                args += [flag, str(Path(value).resolve())]
        cmp_rows, this, ref = run_compare(compare, args, rounds, console=_console())
        print_compare(cmp_rows, this, ref, rounds, _console())
        if json_out:
            import json

            from smartx.core.files import write_atomic

            write_atomic(
                json_out,
                json.dumps(
                    {
                        "this": this.source,
                        "ref": ref.source,
                        "rounds": rounds,
                        "rows": [{**asdict(r), "ratio": r.ratio} for r in cmp_rows],
                    },
                    indent=1,
                )
                + "\n",
            )
        return
    rows = run_bench(
        backends,
        robot_names,
        repeats,
        ycb_root,
        robot_root,
        console=_console(),
        objects=objects,
        steps=steps,
        segmenter=segmenter,
        model=model,
        runtimes=runtimes,
    )
    print_table(rows, _console())
    if json_out:
        import json

        from smartx.core.files import write_atomic

        write_atomic(json_out, json.dumps([r.__dict__ for r in rows], indent=1) + "\n")


def _register_subsystems() -> None:
    """Commands that live beside their subsystem (each imports only typer and configs at load)."""
    from smartx.cli import assets as fetch_cli
    from smartx.cli import evaluate as evaluate_cli
    from smartx.cli import explore as explore_cli
    from smartx.cli import frames as frames_cli
    from smartx.cli import recognise as recognise_cli
    from smartx.cli import segmentation as segmentation_cli

    for module in (explore_cli, recognise_cli, segmentation_cli, evaluate_cli, frames_cli):
        module.register(app)
    fetch_cli.register(assets_app)  # smartx assets fetch


_register_subsystems()


_signalled: list[int] = []


def _terminate_as_interrupt(signum, frame) -> None:
    """The first SIGTERM or Ctrl-C: a KeyboardInterrupt, so a sweep shuts its workers down
    and keeps what finished. A second one while that shutdown runs: exit at once, without the
    threading traceback Python prints when a signal lands in its exit handlers."""
    import os

    _signalled.append(signum)
    if len(_signalled) > 1:
        os.write(2, b"interrupted again: stopped\n")
        os._exit(128 + signum)
    raise KeyboardInterrupt


def main() -> None:
    import signal

    from typer import Abort, TyperException

    from smartx.core.errors import Interrupted, UserCodeError
    from smartx.core.files import DISK_FULL, DiskFull

    signal.signal(signal.SIGTERM, _terminate_as_interrupt)
    signal.signal(signal.SIGINT, _terminate_as_interrupt)
    try:
        code = app(standalone_mode=False)
        if code == 130:  # typer turns a KeyboardInterrupt inside a command into exit code 130
            print("interrupted", file=sys.stderr)
        if isinstance(code, int) and code:
            sys.exit(code)
    except Interrupted as e:
        print(e, file=sys.stderr)
        sys.exit(130)
    except UserCodeError as e:
        where = _save_traceback(e.__cause__ or e)
        print(f"error: {e} ({where})", file=sys.stderr)
        sys.exit(2)
    except DiskFull as e:  # the environment's, not the input's: what was written is whole
        print(f"error: {e}", file=sys.stderr)
        sys.exit(1)
    except SmartxError as e:
        print(f"error: {e}", file=sys.stderr)
        sys.exit(2)
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        sys.exit(130)
    except SystemExit:
        raise
    except Abort:
        sys.exit(130)
    except TyperException as e:  # usage errors (typer vendors click): its usage message, exit 2
        _show_usage_error(e)
        sys.exit(e.exit_code)
    except OSError as e:
        if e.errno in DISK_FULL:
            print(f"error: {DiskFull(e.filename or 'a file', e)}", file=sys.stderr)
            sys.exit(1)
        if e.filename is None:
            _internal_error(e)
        print(f"error: {e.filename}: {e.strerror or e}", file=sys.stderr)  # the environment: a path, a disk
        sys.exit(2)
    except Exception as e:
        _internal_error(e)


def _show_usage_error(e) -> None:
    """A usage error in one line, like every other bad input: what is wrong, and where help is."""
    message = e.format_message() if hasattr(e, "format_message") else str(e)
    message = " ".join(message.replace("Value error, ", "").split())
    if not message:  # `smartx` or a group without a command: the help was the answer
        return
    ctx = getattr(e, "ctx", None)
    where = f" (see {ctx.command_path} --help)" if ctx is not None else ""
    print(f"error: {message}{where}", file=sys.stderr)


TRACEBACKS_KEPT = 20


def _save_traceback(e: BaseException) -> str:
    """Write ``e``'s traceback to a new private file (mkstemp: O_EXCL, mode 0600), keeping this
    user's last ``TRACEBACKS_KEPT``; returns where it went, for the one line."""
    import os
    import tempfile
    import traceback

    text = "".join(traceback.format_exception(e))
    folder = Path(tempfile.gettempdir())
    try:
        mine = [p for p in folder.glob("smartx-traceback-*.txt") if p.lstat().st_uid == os.getuid()]
        for old in sorted(mine, key=lambda p: p.lstat().st_mtime)[: max(0, len(mine) - TRACEBACKS_KEPT + 1)]:
            old.unlink(missing_ok=True)
        fd, path = tempfile.mkstemp(prefix="smartx-traceback-", suffix=".txt")
        with open(fd, "w") as f:
            f.write(text)
        return f"traceback saved to {path}"
    except OSError:
        sys.stderr.write(text)
        return "traceback above"


def _internal_error(e: BaseException) -> None:
    """A bug: one line on the terminal, the whole traceback in a file to attach to a report."""
    first = (str(e).splitlines() or [""])[0]
    where = _save_traceback(e)
    print(f"internal error: {type(e).__name__}: {first} ({where}; please report it)", file=sys.stderr)
    sys.exit(1)
