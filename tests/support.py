"""What several test folders share: tiny scenes and rigs, and running ``smartx`` in-process."""

import sys

from smartx.sim.camera import RigConfig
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
    old = signal.getsignal(signal.SIGTERM)
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            try:
                cli.main()
                code = 0
            except SystemExit as e:
                code = e.code
    finally:
        signal.signal(signal.SIGTERM, old)
    return code, out.getvalue(), err.getvalue()
