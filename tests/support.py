"""What several test folders share: tiny scenes and rigs, and running ``smartx`` in-process."""

import sys

import numpy as np

from smartx.perception.recognition.fusion import voxel_downsample
from smartx.sim.config import RigConfig
from smartx.sim.scene import ObjectSpec, SceneSpec

# three proxy objects, two small views: an episode in seconds
SPEC = SceneSpec(
    objects=(
        ObjectSpec("cracker_box", (0.0, 0.0, 0.036), (0.7071068, 0.0, 0.0, 0.7071068)),
        ObjectSpec("tomato_soup_can", (0.06, 0.07, 0.051), (0.0, 0.0, 0.0, 1.0)),
        ObjectSpec("foam_brick", (0.05, -0.1, 0.026), (0.0, 0.0, 0.0, 1.0)),
    ),
    level="custom",
)
RIG = RigConfig(cameras=2, width=160, height=120)


def one_object_scene(path, x=0.0, level="easy", seed=0):
    spec = SceneSpec(
        objects=(ObjectSpec("mug", (x, 0.0, 0.041), (0.0, 0.0, 0.0, 1.0)),), level=level, seed=seed
    )
    path.write_text(spec.to_json())
    return path


def run_main(monkeypatch, *args):
    """``smartx ARGS`` in this process: (exit code, stdout, stderr)."""
    import contextlib
    import io
    import signal

    from smartx.cli import main as cli

    monkeypatch.setattr(sys, "argv", ["smartx", *args])
    out, err = io.StringIO(), io.StringIO()
    old = {s: signal.getsignal(s) for s in (signal.SIGTERM, signal.SIGINT)}
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            try:
                cli.main()
                code = 0
            except SystemExit as e:
                code = e.code
    finally:
        for s, handler in old.items():
            signal.signal(s, handler)
        cli._signalled.clear()
    return code, out.getvalue(), err.getvalue()


def slab(cx: float, cy: float, sx: float, sy: float, sz: float) -> np.ndarray:
    """A solid box's points on a 4 mm lattice, voxel down-sampled as fusion's are."""
    g = [np.arange(c - s / 2, c + s / 2 + 1e-9, 0.004) for c, s in ((cx, sx), (cy, sy))]
    z = np.arange(0.006, sz + 1e-9, 0.004)
    X, Y, Z = np.meshgrid(*g, z, indexing="ij")
    return voxel_downsample(np.stack([X.ravel(), Y.ravel(), Z.ravel()], axis=1).astype(np.float32), 0.005)


def bomb_png(width: int, height: int) -> bytes:
    import struct
    import zlib

    """A valid 8-bit RGB PNG of width x height zeros: a few MB that decode to gigabytes."""

    def chunk(kind: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    row = b"\0" * (1 + 3 * width)
    z = zlib.compressobj(9)
    body = b"".join(z.compress(row) for _ in range(height)) + z.flush()
    ihdr = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", body) + chunk(b"IEND", b"")


def tiny_frames(tmp_path, n: int = 1, size=(64, 48)):
    """A frames folder of ``n`` blank views: what ``smartx recognise`` reads."""
    from smartx.sim.camera import CameraRig
    from smartx.sim.frames import write_frames
    from smartx.sim.scene import View, Workspace

    folder = tmp_path / "frames"
    folder.mkdir()
    rig = CameraRig.build(RigConfig(cameras=n, width=size[0], height=size[1]))
    views = [
        View(
            c.name,
            np.zeros((size[1], size[0], 3), np.uint8),
            np.full((size[1], size[0]), 0.5, np.float32),
            np.zeros((size[1], size[0]), np.int32),
            c.intrinsics,
            c.T_world_cam,
        )
        for c in rig.cameras
    ]
    write_frames(views, folder, Workspace(1.2, 0.8))
    return folder


def cli_code(args) -> int:
    """``smartx ARGS`` in this process, its output left to the terminal (pytest's capture):
    the exit code."""
    from smartx.cli.main import main

    old = sys.argv
    try:
        sys.argv = ["smartx", *map(str, args)]
        main()
    except SystemExit as e:
        return e.code or 0
    finally:
        sys.argv = old
    return 0


def two_easy_scenes(folder):
    """Two easy scene files in ``folder`` (made here): a sugar box and a softball, 5 cm apart
    between the scenes."""
    folder.mkdir(parents=True)
    for i, x in enumerate((0.0, 0.05)):
        spec = SceneSpec(
            objects=(
                ObjectSpec("sugar_box", (x, 0.0, 0.025), (0.7071068, 0.0, 0.0, 0.7071068)),
                ObjectSpec("softball", (x + 0.1, 0.05, 0.048), (0.0, 0.0, 0.0, 1.0)),
            ),
            level="easy",
            seed=i,
        )
        (folder / f"scene_{i:04d}.json").write_text(spec.to_json())
    return folder


def with_distractors(spec=SPEC, shapes=("box", "sphere", "torus")):
    """``spec`` with distractors resting on the table at its corners, apart from the clutter
    (they hide no object): one per shape, recipes drawn from seed 0."""
    from dataclasses import replace

    from smartx.sim.distractors import build_distractor, draw_recipe
    from smartx.sim.scene import DistractorSpec

    rng = np.random.default_rng(0)
    corners = ((0.3, 0.25), (-0.3, 0.25), (0.3, -0.25), (-0.3, -0.25))
    items = []
    for shape, (x, y) in zip(shapes, corners):
        recipe = draw_recipe(rng, shape)
        z = -float(build_distractor(recipe).vertices[:, 2].min())  # resting on the table
        items.append(DistractorSpec(recipe.shape, recipe.dims, recipe.rgba, (x, y, z), (0.0, 0.0, 0.0, 1.0)))
    return replace(spec, distractors=tuple(items))
