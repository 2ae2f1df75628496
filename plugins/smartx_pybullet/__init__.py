"""The reference simulator backend: PyBullet (p.DIRECT, one physics client per scene).

Registered as the ``smartx.backends`` entry point ``pybullet``. Importing this package
is cheap; pybullet itself is imported when a scene is created.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from smartx.catalogue.classes import Catalogue
    from smartx.sim.config import BackendConfig

    from .scene import PyBulletScene

__all__ = ["create_scene"]


def create_scene(config: BackendConfig, catalogue: Catalogue) -> PyBulletScene:
    """A new PyBullet scene: an empty table, the configured renderer and robot."""
    from .scene import PyBulletScene

    return PyBulletScene(config, catalogue)
