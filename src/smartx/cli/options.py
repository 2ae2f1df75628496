"""Options shared by several commands, and turning them into config objects."""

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


def rig_config(cameras: int = 5, tilt: float = 30.0, image_size: str = "640x480"):
    from smartx.core.errors import SmartxError
    from smartx.sim.camera import IMAGE_SIZES, RigConfig

    if image_size not in IMAGE_SIZES:
        raise SmartxError(f"--image-size must be one of {', '.join(IMAGE_SIZES)}, got {image_size!r}")
    if not 0 <= tilt < 80:
        raise SmartxError(f"--tilt must be in [0, 80) degrees, got {tilt}")
    w, h = IMAGE_SIZES[image_size]
    return RigConfig(cameras=cameras, tilt_deg=tilt, width=w, height=h)


def backend_config(robot: str = "gripper", renderer: str = "auto", robot_root: Path | None = None):
    import os

    from smartx.core.errors import SmartxError
    from smartx.sim.pushing import check_robot
    from smartx.sim.scene import BackendConfig

    try:
        check_robot(robot)
    except SmartxError as e:
        raise SmartxError(f"--robot: {e}") from None
    root = robot_root or os.environ.get("SMARTX_ROBOT_ROOT")
    return BackendConfig(robot=robot, renderer=renderer, robot_root=Path(root) if root else None)
