"""The MuJoCo simulator backend (entry point ``smartx.backends: mujoco``).

Importing this package is cheap: mujoco is imported when a scene is created, after the
headless OpenGL backend has been chosen (MuJoCo reads ``MUJOCO_GL`` at import).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from smartx.catalogue.classes import Catalogue
    from smartx.sim.config import BackendConfig

    from .scene import MujocoScene

__all__ = ["create_scene"]


def create_scene(config: BackendConfig, catalogue: Catalogue) -> MujocoScene:
    """A new MuJoCo scene: an empty table and the configured robot. The GL backend is
    chosen now; a context opens at the first ``observe`` (simulating needs none)."""
    from . import gl

    renderer = gl.resolve(config.renderer)
    try:
        import mujoco  # noqa: F401  (binds the GL backend chosen above)
    except Exception as e:  # PyOpenGL fails with AttributeError/ImportError on a broken GL
        raise gl.context_error(renderer, e) from None
    from .scene import MujocoScene

    return MujocoScene(config, catalogue, renderer)
