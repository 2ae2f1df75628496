"""Collision and visual shapes of the catalogue's classes, built once per physics client.

Shape ids belong to one client and survive ``removeBody``, so every class is turned into
pybullet shapes the first time it is added and reused after that: adding an object is
then a single ``createMultiBody`` call.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from smartx.catalogue.classes import Catalogue, ObjectGeometry, cache_dir
from smartx.core.files import write_atomic

from .client import pybullet


def object_dynamics() -> dict:
    """Contact parameters for a dense tabletop clutter (``changeDynamics`` keywords).

    No bounce; enough friction that piles hold (0.8: at 0.5 objects dropped on a pile
    slide and roll off, and a 20-object drop spreads over twice the radius); rolling and
    spinning friction so cans and balls come to rest instead of leaving the pile. In a pile, light objects (the 6 g sponge, the 30 g spoon)
    otherwise creep and spin at about 0.01 m/s or rad/s for seconds, so no settle ever
    ends: friction anchors stop the drift, and a body slower than 0.05 (m/s and rad/s)
    for Bullet's 2 s deactivation time goes to sleep until something touches it.
    """
    return dict(
        lateralFriction=0.8,
        spinningFriction=0.01,
        rollingFriction=0.01,
        restitution=0.0,
        linearDamping=0.04,
        angularDamping=0.1,
        frictionAnchor=1,
        activationState=pybullet().ACTIVATION_STATE_ENABLE_SLEEPING,
        sleepThreshold=0.05,
    )


@dataclass(frozen=True)
class ClassShapes:
    mass: float
    collision: int
    visual: int


class ShapeLibrary:
    """Per-client cache: class name -> shape ids."""

    def __init__(self, cid: int, catalogue: Catalogue) -> None:
        self.cid = cid
        self.catalogue = catalogue
        self._shapes: dict[str, ClassShapes] = {}

    def shapes(self, name: str) -> ClassShapes:
        if name not in self._shapes:
            self._shapes[name] = self._build(self.catalogue.geometry(name))
        return self._shapes[name]

    def _build(self, g: ObjectGeometry) -> ClassShapes:
        p, cid = pybullet(), self.cid
        if g.primitive is not None:
            col, vis = _primitive(p, cid, g)
            rgba = g.rgba
        else:
            col = p.createCollisionShape(p.GEOM_MESH, fileName=str(g.collision_file), physicsClientId=cid)
            # The texture comes with the OBJ: pybullet loads the MTL's map_Kd itself, in
            # both renderers. A loadTexture + changeVisualShape on top would decode every
            # 1024x1024 PNG a second time (measured 0.1-0.15 s a class).
            rgba = (1.0, 1.0, 1.0, 1.0) if g.texture else g.rgba  # a texture is not tinted
            vis = p.createVisualShape(
                p.GEOM_MESH, fileName=str(g.visual_mesh), rgbaColor=rgba, physicsClientId=cid
            )
        if col < 0 or vis < 0:
            from smartx.core.errors import SmartxError

            raise SmartxError(
                f"pybullet could not build the shapes of {g.cls.name!r} (meshes in {g.visual_mesh})"
            )
        return ClassShapes(g.cls.mass, col, vis)


def _primitive(p, cid: int, g: ObjectGeometry) -> tuple[int, int]:
    hx, hy, hz = g.half_extents
    if g.primitive == "box":
        kw = dict(halfExtents=[hx, hy, hz])
        return (
            p.createCollisionShape(p.GEOM_BOX, **kw, physicsClientId=cid),
            p.createVisualShape(p.GEOM_BOX, **kw, rgbaColor=g.rgba, physicsClientId=cid),
        )
    if g.primitive == "cylinder":  # pybullet cylinders stand along z, like the proxies
        return (
            p.createCollisionShape(p.GEOM_CYLINDER, radius=g.radius, height=2 * hz, physicsClientId=cid),
            p.createVisualShape(
                p.GEOM_CYLINDER, radius=g.radius, length=2 * hz, rgbaColor=g.rgba, physicsClientId=cid
            ),
        )
    if g.primitive == "sphere":
        return (
            p.createCollisionShape(p.GEOM_SPHERE, radius=g.radius, physicsClientId=cid),
            p.createVisualShape(p.GEOM_SPHERE, radius=g.radius, rgbaColor=g.rgba, physicsClientId=cid),
        )
    raise ValueError(f"unknown proxy shape {g.primitive!r}")


def table_mesh(size_x: float, size_y: float, thickness: float, cell: float = 0.025) -> Path:
    """A box OBJ (top face at z = 0) whose top is a fine grid of triangles.

    The EGL renderer lights per vertex: a two-triangle top shows a diagonal seam and
    one blown-out highlight; a grid shades smoothly. (EGL also cannot draw meshes given
    as vertex lists, hence a file.)
    """
    path = cache_dir() / "pybullet" / f"table_{size_x:.4f}x{size_y:.4f}x{thickness:.4f}_{cell:.4f}.obj"
    if path.exists():
        return path
    nx, ny = max(1, round(size_x / cell)), max(1, round(size_y / cell))
    xs, ys = np.linspace(-size_x / 2, size_x / 2, nx + 1), np.linspace(-size_y / 2, size_y / 2, ny + 1)
    lines = [f"v {x:.5f} {y:.5f} 0" for y in ys for x in xs]
    lines += ["vn 0 0 1"]
    for j in range(ny):
        for i in range(nx):
            a = j * (nx + 1) + i + 1
            b, c, d = a + 1, a + nx + 2, a + nx + 1
            lines += [f"f {a}//1 {b}//1 {c}//1", f"f {a}//1 {c}//1 {d}//1"]
    # The four sides, two triangles each, with outward normals.
    base = len(xs) * len(ys)
    hx, hy, z = size_x / 2, size_y / 2, -thickness
    for k, ((x0, y0), (x1, y1), n) in enumerate(
        (
            ((-hx, -hy), (hx, -hy), "0 -1 0"),
            ((hx, -hy), (hx, hy), "1 0 0"),
            ((hx, hy), (-hx, hy), "0 1 0"),
            ((-hx, hy), (-hx, -hy), "-1 0 0"),
        )
    ):
        lines += [
            f"v {x0:.5f} {y0:.5f} 0",
            f"v {x1:.5f} {y1:.5f} 0",
            f"v {x1:.5f} {y1:.5f} {z:.5f}",
            f"v {x0:.5f} {y0:.5f} {z:.5f}",
            f"vn {n}",
        ]
        v, nn = base + 4 * k + 1, k + 2
        lines += [f"f {v}//{nn} {v + 3}//{nn} {v + 2}//{nn}", f"f {v}//{nn} {v + 2}//{nn} {v + 1}//{nn}"]
    write_atomic(path, "\n".join(lines) + "\n")
    return path
