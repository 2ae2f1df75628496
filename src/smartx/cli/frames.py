"""``smartx frames import``: recorded colour/depth pairs as frames folders ``recognise`` reads."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

frames_app = typer.Typer(
    help="Recorded RGB-D frames: import them for smartx recognise.", no_args_is_help=True
)


@frames_app.command("import")
def import_cmd(
    source: Annotated[Path, typer.Argument(help="A folder of NAME-color.png / NAME-depth.png pairs.")],
    out: Annotated[
        Path, typer.Argument(help="New folder: one frames folder (one pair) or one per pair, in name order.")
    ],
    intrinsics: Annotated[
        Path,
        typer.Option(
            help="JSON with fx, fy, cx (or ppx), cy (or ppy), width, height; or K (3x3); or Open3D's intrinsic_matrix."
        ),
    ],
    depth_scale: Annotated[
        float, typer.Option(help="Metres per depth unit (0.001: millimetres, RealSense's default).")
    ] = 0.001,
    size_x: Annotated[
        float | None, typer.Option(help="Workspace length in metres (x, the image's x axis) [default: 1.5].")
    ] = None,
    size_y: Annotated[float | None, typer.Option(help="Workspace width in metres [default: 1.0].")] = None,
) -> None:
    """Import recorded colour/depth pairs: no camera pose needed (recognise fits the table plane)."""
    from rich.console import Console

    from smartx.core.errors import SmartxError
    from smartx.sim.frames import MAX_WORKSPACE
    from smartx.sim.frames_import import import_pairs
    from smartx.sim.scene import Workspace

    workspace = None
    if size_x is not None or size_y is not None:
        default = Workspace()
        sx, sy = size_x or default.size_x, size_y or default.size_y
        if not (0 < sx <= MAX_WORKSPACE and 0 < sy <= MAX_WORKSPACE):
            raise SmartxError(f"--size-x and --size-y must be in (0, {MAX_WORKSPACE:g}] metres")
        workspace = Workspace(sx, sy)
    folders = import_pairs(source, out, intrinsics, depth_scale, workspace)
    Console().print(
        f"wrote {len(folders)} frames folder{'s' if len(folders) > 1 else ''} under {out}"
        f"; next: smartx recognise {folders[0]}"
    )


def register(app: typer.Typer) -> None:
    app.add_typer(frames_app, name="frames")
