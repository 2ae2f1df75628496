"""Options shared by several commands. Each command gives them their defaults from the
configs' fields (the dataclass of each layer); tests/cli/test_config.py checks every
option's default against its field."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

Backend = Annotated[
    str,
    typer.Option(
        "--backend", help="Simulator backend (entry point group smartx.backends): pybullet or mujoco."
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
    str,
    typer.Option(
        "--objects",
        help="ycb (the embedded subset, or --ycb-root meshes) or proxy (procedural boxes, cylinders, spheres).",
    ),
]
Robot = Annotated[
    str, typer.Option("--robot", help="Pushing robot: gripper (floating, 2.4 cm footprint) or ur5.")
]
RobotRoot = Annotated[
    Path | None,
    typer.Option("--robot-root", help="UR5 + Robotiq files (ur5_robotiq85/) [env SMARTX_ROBOT_ROOT]."),
]
Renderer = Annotated[
    str, typer.Option("--renderer", help="auto, or a backend renderer: pybullet egl|tiny, mujoco egl|osmesa.")
]
Cameras = Annotated[int, typer.Option("--cameras", help="1 overhead + up to 4 side cameras (1..5).")]
Tilt = Annotated[
    float,
    typer.Option("--tilt", help="Side-camera tilt from vertical, degrees (authors' code 30; paper text 60)."),
]
ImageSize = Annotated[str, typer.Option("--image-size", help="640x480 or 1440x1024 (the paper's).")]
Runtime = Annotated[
    str,
    typer.Option(
        "--runtime",
        help="Where the unet segmenter's network runs: torch, openvino (pip install 'smartx[fast]'; an INT8 IR exported beside the checkpoint if it passed its gates, else the checkpoint converted) or auto (OpenVINO where it is installed and faster).",
    ),
]
