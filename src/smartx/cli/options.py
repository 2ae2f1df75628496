"""Options shared by several commands. Each command gives them their defaults from the
configs' fields (the dataclass of each layer); tests/cli/test_config.py checks every
option's default against its field. Fixed sets of values are ``Literal`` types, so
``--help`` lists them and the shell completes them; tests/cli/test_manners.py checks that
each matches the tuple its layer validates against (imported here, they would make
``smartx --help`` slow)."""

from __future__ import annotations

import logging
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Literal

import typer

if TYPE_CHECKING:  # to pyright, plain str: every default is its config's str field
    LevelName = ObjectSet = RobotName = RendererName = ImageSizeName = RuntimeName = str
    FusionName = CombineName = ExecutorName = str
else:
    LevelName = Literal["easy", "normal", "hard", "challenging"]  # sim.generate.LEVELS
    ObjectSet = Literal["ycb", "proxy"]
    RobotName = Literal["gripper", "ur5"]  # sim.pushing.ROBOTS
    RendererName = Literal["auto", "egl", "tiny", "osmesa"]  # pybullet egl|tiny, mujoco egl|osmesa
    ImageSizeName = Literal["640x480", "1440x1024"]  # sim.config.IMAGE_SIZES
    RuntimeName = Literal["auto", "torch", "openvino"]  # perception.segmentation.runtime.RUNTIMES
    FusionName = Literal["v2", "paper"]  # perception.recognition.fusion.FUSIONS
    CombineName = Literal["median", "last", "evidence", "map"]  # perception.recognition.looks.COMBINES
    ExecutorName = Literal["local", "ray"]


def _entry_points(group: str):
    def complete(incomplete: str) -> list[str]:
        from importlib.metadata import entry_points

        return sorted(e.name for e in entry_points(group=group) if e.name.startswith(incomplete))

    return complete


Backend = Annotated[
    str,
    typer.Option(
        "--backend",
        help="Simulator backend (entry point group smartx.backends): pybullet or mujoco.",
        autocompletion=_entry_points("smartx.backends"),
    ),
]
YcbRoot = Annotated[
    Path | None,
    typer.Option(
        "--ycb-root",
        help="Full YCB meshes in the google_16k layout [env SMARTX_YCB_ROOT]; without one, the embedded subset (assets/ycb_subset).",
    ),
]
Objects = Annotated[
    ObjectSet,
    typer.Option(
        "--objects",
        help="ycb (the embedded subset, or --ycb-root meshes) or proxy (procedural boxes, cylinders, spheres).",
    ),
]
Robot = Annotated[
    RobotName, typer.Option("--robot", help="Pushing robot: gripper (floating, 2.4 cm footprint) or ur5.")
]
RobotRoot = Annotated[
    Path | None,
    typer.Option("--robot-root", help="UR5 + Robotiq files (ur5_robotiq85/) [env SMARTX_ROBOT_ROOT]."),
]
Renderer = Annotated[
    RendererName,
    typer.Option("--renderer", help="auto, or a backend renderer: pybullet egl|tiny, mujoco egl|osmesa."),
]
Cameras = Annotated[int, typer.Option("--cameras", min=1, max=5, help="1 overhead + up to 4 side cameras.")]
Tilt = Annotated[
    float,
    typer.Option("--tilt", help="Side-camera tilt from vertical, degrees (authors' code 30; paper text 60)."),
]
ImageSize = Annotated[ImageSizeName, typer.Option("--image-size", help="The paper's is 1440x1024.")]
Runtime = Annotated[
    RuntimeName,
    typer.Option(
        "--runtime",
        help="Where the unet segmenter's network runs: torch, openvino (the INT8 IR exported beside the checkpoint where it passed its gates and the CPU has VNNI, else the checkpoint converted, fp32) or auto (OpenVINO where it is the faster: with such an IR, or on a CPU without native bf16).",
    ),
]

# ---- output: -q / -v ---------------------------------------------------------------------

_quiet: list[bool] = [False]  # set once by the root callback (smartx -q ...)


class _Lower(logging.Formatter):
    """``warning: ...``, like the ``error: ...`` lines."""

    def formatMessage(self, record: logging.LogRecord) -> str:
        return super().formatMessage(record).replace(record.levelname, record.levelname.lower(), 1)


def packaged_model(value: Path | None) -> Path | None:
    """``--model shipped``: a checkpoint that ships with smartx, by name
    (``registry.PACKAGED_MODELS``); a file of that name in the working folder wins."""
    from smartx.perception.segmentation.registry import PACKAGED_MODELS

    if value is not None and not value.exists() and str(value) in PACKAGED_MODELS:
        return PACKAGED_MODELS[str(value)]
    return value


Model = Annotated[
    Path | None,
    typer.Option(
        help="Segmenter checkpoint for the unet, or shipped (the packaged one, the default).",
        callback=packaged_model,
    ),
]


def set_verbosity(quiet: bool, verbose: int) -> None:
    """``-q``: errors only (no progress, no tables); ``-v``: smartx's INFO log lines on
    stderr, ``-vv`` DEBUG. Warnings show by default."""
    _quiet[0] = quiet
    level = logging.ERROR if quiet else (logging.WARNING, logging.INFO)[min(verbose, 1)]
    if verbose >= 2:
        level = logging.DEBUG
    log = logging.getLogger("smartx")
    log.setLevel(level)
    for old in list(log.handlers):  # one handler, on this call's stderr (tests swap it)
        log.removeHandler(old)
    handler = logging.StreamHandler(sys.stderr)  # stdout stays the command's output
    handler.setFormatter(_Lower("%(levelname)s: %(message)s"))
    log.addHandler(handler)


def console():
    """The Rich console every command prints through (silent under ``-q``)."""
    from rich.console import Console

    return Console(quiet=_quiet[0])
