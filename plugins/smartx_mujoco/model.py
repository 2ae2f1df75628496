"""Building the scene's ``MjSpec``: options, table, light, objects and walls.

An object is a free body at its bounding-box centre (the catalogue's object frame) with
a textured visual mesh that does not collide and one convex mesh per collision piece
(MuJoCo collides every mesh as its convex hull), or a single primitive for proxies.
Meshes, textures and materials are per class and shared by its instances.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np
from scipy.spatial import ConvexHull, QhullError

from smartx.core.errors import SmartxError
from smartx.sim.scene import Workspace

TABLE_THICKNESS = 0.05  # the table is the workspace's footprint, top at z = 0
TABLE_RGBA = (0.78, 0.74, 0.68, 1.0)
WALL_THICKNESS = 0.02
# Sliding, torsional and rolling friction matching the pybullet backend's (0.8, and its
# 0.01 rolling/spinning mapped to MuJoCo's length units): condim 6 so cans and balls
# stop rolling instead of leaving the pile.
FRICTION = (0.8, 0.005, 0.0025)
CONDIM = 6
# Contacts twice as stiff as MuJoCo's default: at the default 20 ms time constant thin
# objects (markers, spatulas) rock on the edges of their hulls and never come to rest.
CONTACT_SOLREF = (0.01, 1.0)
OBJECT_GROUP, COLLISION_GROUP = 2, 3  # rendered by default / hidden
MIN_PIECE_VOLUME = 1e-9  # m^3: qhull and MuJoCo reject flatter pieces


def body_name(object_id: int) -> str:
    return f"obj{object_id}"


def xyzw_to_wxyz(q) -> list[float]:
    x, y, z, w = q
    return [w, x, y, z]


def wxyz_to_xyzw(q) -> tuple[float, float, float, float]:
    w, x, y, z = (float(v) for v in q)
    return (x, y, z, w)


def new_spec(time_step: float, workspace: Workspace = Workspace()) -> mujoco.MjSpec:
    """Options tuned for a dense pile: elliptic friction cones with a high impratio stop
    the slow creep of stacked objects; multi-point convex contacts keep flat faces flat."""
    spec = mujoco.MjSpec()
    spec.modelname = "smartx"
    opt = spec.option
    opt.timestep = time_step
    opt.cone = mujoco.mjtCone.mjCONE_ELLIPTIC
    opt.impratio = 10.0
    opt.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    opt.iterations = 50
    opt.ls_iterations = 20
    spec.compiler.degree = False
    spec.default.geom.friction = list(FRICTION)
    spec.default.geom.solref = list(CONTACT_SOLREF)
    spec.default.geom.condim = CONDIM
    spec.stat.extent = 2.0  # fixes the clipping planes (vis.map.znear/zfar are fractions of it)
    spec.stat.center = [0.0, 0.0, 0.0]
    spec.visual.map.znear = 0.005
    spec.visual.map.zfar = 5.0
    spec.visual.headlight.active = 0
    # No multisampling: blended edge pixels would carry made-up object ids. No shadows:
    # they triple the render time on a software GL and pybullet renders none either.
    spec.visual.quality.offsamples = 0
    spec.visual.global_.offwidth = 640
    spec.visual.global_.offheight = 480

    table = spec.worldbody.add_geom()
    table.name = "table"
    table.type = mujoco.mjtGeom.mjGEOM_BOX
    table.size = [workspace.size_x / 2, workspace.size_y / 2, TABLE_THICKNESS / 2]
    table.pos = [0.0, 0.0, -TABLE_THICKNESS / 2]
    table.rgba = list(TABLE_RGBA)

    light = spec.worldbody.add_light()
    light.name = "sun"
    light.type = mujoco.mjtLightType.mjLIGHT_DIRECTIONAL
    light.pos = [0.0, 0.0, 2.0]
    light.dir = [0.0, 0.0, -1.0]
    light.castshadow = False
    return spec


@dataclass
class ClassAssets:
    """Names of one class's meshes and material in the spec (shared by its instances)."""

    visual: str | None  # mesh name, or None for a proxy primitive
    material: str | None
    pieces: list[tuple[str, float]]  # (mesh name, volume)
    source: dict[str, Path]  # mesh name -> file it came from (for error messages)


def add_class_assets(spec: mujoco.MjSpec, geom) -> ClassAssets:
    """Meshes, texture and material of one catalogue class (YCB set)."""
    name = geom.cls.name
    source: dict[str, Path] = {}
    vis = spec.add_mesh()
    vis.name = f"{name}_visual"
    vis.file = str(geom.visual_mesh)
    # Decimated visual meshes are not watertight: their shell inertia is always defined
    # (and unused: visual geoms carry no mass).
    vis.inertia = mujoco.mjtMeshInertia.mjMESH_INERTIA_SHELL
    source[vis.name] = Path(geom.visual_mesh)
    material = None
    if geom.texture is not None:
        tex = spec.add_texture()
        tex.name = f"{name}_texture"
        tex.type = mujoco.mjtTexture.mjTEXTURE_2D
        tex.file = str(geom.texture)
        mat = spec.add_material()
        mat.name = material = f"{name}_material"
        mat.textures[mujoco.mjtTextureRole.mjTEXROLE_RGB] = tex.name
        mat.specular = 0.1
        mat.shininess = 0.2
        source[tex.name] = Path(geom.texture)
    pieces = []
    for k, verts in enumerate(geom.collision_pieces()):
        volume = _hull_volume(verts)
        if volume < MIN_PIECE_VOLUME:
            continue  # a sliver: contributes nothing to collisions or mass
        mesh = spec.add_mesh()
        mesh.name = f"{name}_piece{k}"
        mesh.uservert = np.asarray(verts, dtype=np.float32).ravel().tolist()
        pieces.append((mesh.name, volume))
        source[mesh.name] = Path(geom.collision_file)
    if not pieces:
        raise SmartxError(f"{geom.collision_file}: no collision piece of {name} has a volume")
    return ClassAssets(vis.name, material, pieces, source)


def _hull_volume(verts: np.ndarray) -> float:
    try:
        return float(ConvexHull(np.asarray(verts, dtype=np.float64)).volume)
    except (QhullError, ValueError):
        return 0.0


def add_object_body(
    spec: mujoco.MjSpec, object_id: int, geom, assets: ClassAssets | None, pos, quat_xyzw
) -> None:
    """A free body at the bounding-box centre carrying the catalogue mass."""
    body = spec.worldbody.add_body()
    body.name = body_name(object_id)
    body.pos = list(pos)
    body.quat = xyzw_to_wxyz(quat_xyzw)
    body.add_freejoint().name = f"{body.name}_free"
    mass = geom.cls.mass
    if assets is None:
        _add_primitive(body, geom, mass)
        return
    vis = body.add_geom()
    vis.name = f"{body.name}_visual"
    vis.type = mujoco.mjtGeom.mjGEOM_MESH
    vis.meshname = assets.visual
    vis.contype = vis.conaffinity = 0
    vis.group = OBJECT_GROUP
    vis.mass = 0.0
    vis.density = 0.0
    if assets.material:
        vis.material = assets.material
    else:
        vis.rgba = list(geom.rgba)
    total = sum(v for _, v in assets.pieces)
    for k, (mesh, volume) in enumerate(assets.pieces):
        g = body.add_geom()
        g.name = f"{body.name}_c{k}"
        g.type = mujoco.mjtGeom.mjGEOM_MESH
        g.meshname = mesh
        g.group = COLLISION_GROUP
        g.mass = mass * volume / total  # the catalogue mass, spread by volume
        g.rgba = list(geom.rgba)


def _add_primitive(body, geom, mass: float) -> None:
    g = body.add_geom()
    g.name = f"{body.name}_shape"
    g.group = OBJECT_GROUP
    g.rgba = list(geom.rgba)
    g.mass = mass
    hx, hy, hz = geom.half_extents
    if geom.primitive == "box":
        g.type = mujoco.mjtGeom.mjGEOM_BOX
        g.size = [hx, hy, hz]
    elif geom.primitive == "cylinder":
        g.type = mujoco.mjtGeom.mjGEOM_CYLINDER
        g.size = [geom.radius, hz, 0.0]
    elif geom.primitive == "sphere":
        g.type = mujoco.mjtGeom.mjGEOM_SPHERE
        g.size = [geom.radius, 0.0, 0.0]
    else:
        raise SmartxError(f"proxy shape {geom.primitive!r} of {geom.cls.name} is not box, cylinder or sphere")


def set_walls(spec: mujoco.MjSpec, region, height: float) -> None:
    """Replace the temporary walls: four static boxes just outside ``region``."""
    for g in list(spec.worldbody.geoms):
        if g.name.startswith("wall"):
            spec.delete(g)
    if region is None:
        return
    xmin, ymin, xmax, ymax = region
    t = WALL_THICKNESS / 2
    cx, cy, hx, hy, hz = (
        (xmin + xmax) / 2,
        (ymin + ymax) / 2,
        (xmax - xmin) / 2,
        (ymax - ymin) / 2,
        height / 2,
    )
    boxes = [
        ((xmin - t, cy), (t, hy + 2 * t)),
        ((xmax + t, cy), (t, hy + 2 * t)),
        ((cx, ymin - t), (hx + 2 * t, t)),
        ((cx, ymax + t), (hx + 2 * t, t)),
    ]
    for k, ((x, y), (sx, sy)) in enumerate(boxes):
        g = spec.worldbody.add_geom()
        g.name = f"wall{k}"
        g.type = mujoco.mjtGeom.mjGEOM_BOX
        g.size = [sx, sy, hz]
        g.pos = [x, y, hz]
        g.rgba = [0.6, 0.6, 0.65, 1.0]  # opaque: a translucent geom writes no depth
