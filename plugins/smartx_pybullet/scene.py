"""``PyBulletScene``: the Scene protocol on one pybullet DIRECT client.

The table is a static box whose top is the plane z = 0 and whose footprint is the
workspace; nothing else is below it, so pixels that miss the table see nothing. Objects
are free rigid bodies framed at their bounding-box centres (the catalogue's frame).
"""

from __future__ import annotations

import math
import tempfile
import weakref
from pathlib import Path
from typing import Any

import numpy as np

from smartx.catalogue.classes import OTHER, Catalogue, class_by_name
from smartx.core.files import write_atomic
from smartx.sim.config import BackendConfig
from smartx.sim.distractors import DISTRACTOR_IDS, Distractor, build_distractor
from smartx.sim.pushing import approach_height, approach_points, check_push, check_robot
from smartx.sim.scene import Lighting, ObjectState, Observation, Push, PushResult, SceneSpec, Workspace

from .assets import ShapeLibrary, object_dynamics, table_mesh
from .client import connect, pybullet, quiet
from .render import Renderer, close_renderer, open_renderer, render_view
from .robots import PARK, WARM_STARTING, FloatingGripper, make_robot

TABLE_THICKNESS = 0.05
TABLE_RGBA = (0.78, 0.74, 0.66, 1.0)
WALL_THICKNESS = 0.01
SETTLE_CHECK_EVERY = 8  # steps between velocity checks
SOLVER_ITERATIONS = 30  # piles hold; 50 (pybullet default) costs 1.6x the time a step
OFF_TABLE_Z = -0.05  # objects below this have fallen off: settling does not wait for them
REST_WINDOWS = 3  # after a push: this many check windows in a row with every body at rest
FLOOR_DEPTH = 0.75  # metres below the table top: a backdrop's floor (set_backdrop), a table's height
FLOOR_SIZE = 4.0  # metres a side: all a hand-placed camera sees around the table


class PyBulletScene:
    backend = "pybullet"

    def __init__(self, config: BackendConfig, catalogue: Catalogue) -> None:
        check_robot(config.robot)
        self.config = config
        self.catalogue = catalogue
        self._p = pybullet()
        self.cid = connect()
        try:
            self._renderer = open_renderer(self.cid, config.renderer)
        except BaseException:
            _release(self.cid, None)
            raise
        # Closes the client even if the scene is dropped unclosed (and quietly at exit).
        self._finalizer = weakref.finalize(self, _release, self.cid, self._renderer)
        self.renderer = self._renderer.name
        try:
            self._setup_physics()
            self._shapes = ShapeLibrary(self.cid, catalogue)
            self._dynamics = object_dynamics()
            self._workspace: Workspace | None = None
            self._table = -1
            self._table_shapes: dict[Workspace, tuple[int, int]] = {}
            self._walls: list[int] = []
            self._bodies: dict[int, int] = {}  # object id -> body uid
            self._classes: dict[int, str] = {}  # object id -> class name
            self._radius: dict[int, float] = {}  # object id -> half its longest side (m)
            self._frozen: set[int] = set()  # objects off the table, no longer simulated
            self._distractors: dict[int, int] = {}  # distractor id -> body uid (not catalogue objects)
            self._next_distractor = DISTRACTOR_IDS
            self._mesh_dir: tempfile.TemporaryDirectory | None = None  # files the renderer reads
            self._meshes_made = 0
            self._floor = -1  # the backdrop's floor body (set_backdrop), -1: none
            self._next_id = 0
            self.robot = make_robot(config, self.cid)
            p = self._p
            self._high = max(
                p.getBodyUniqueId(i, physicsClientId=self.cid)
                for i in range(p.getNumBodies(physicsClientId=self.cid))
            )  # highest body id used
            self._build_table(Workspace())  # after the robot: it is mounted beside the table
        except BaseException:
            self.close()
            raise

    # --- set-up -----------------------------------------------------------------

    def _setup_physics(self) -> None:
        p = self._p
        p.setGravity(0, 0, -9.81, physicsClientId=self.cid)
        p.setPhysicsEngineParameter(
            fixedTimeStep=self.config.time_step,
            numSolverIterations=SOLVER_ITERATIONS,
            deterministicOverlappingPairs=1,  # same spec, same pushes -> same result
            warmStartingFactor=WARM_STARTING,
            physicsClientId=self.cid,
        )

    def _build_table(self, ws: Workspace, anew: bool = False) -> None:
        if ws == self._workspace and not anew:
            return
        p = self._p
        if self._table >= 0:
            p.removeBody(self._table, physicsClientId=self.cid)
        if ws not in self._table_shapes:  # shapes outlive bodies: made once per table size
            half = [ws.size_x / 2, ws.size_y / 2, TABLE_THICKNESS / 2]
            col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=self.cid)
            mesh = table_mesh(ws.size_x, ws.size_y, TABLE_THICKNESS)
            vis = p.createVisualShape(
                p.GEOM_MESH,
                fileName=str(mesh),
                rgbaColor=TABLE_RGBA,
                visualFramePosition=[0, 0, TABLE_THICKNESS / 2],
                physicsClientId=self.cid,
            )
            self._table_shapes[ws] = (col, vis)
        col, vis = self._table_shapes[ws]
        self._table = p.createMultiBody(
            0, col, vis, basePosition=[0, 0, -TABLE_THICKNESS / 2], physicsClientId=self.cid
        )
        self._high = max(self._high, self._table)
        p.changeDynamics(self._table, -1, lateralFriction=0.5, restitution=0.0, physicsClientId=self.cid)
        self._workspace = ws
        self.robot.table = self._table
        self.robot.mount(ws)

    @property
    def workspace(self) -> Workspace:
        assert self._workspace is not None
        return self._workspace

    # --- objects ----------------------------------------------------------------

    def load(self, spec: SceneSpec) -> None:
        """Every body anew: Bullet's broadphase and its bodies keep state from what the
        client simulated before, so the same clutter loaded after another one simulated
        differently from a fresh process (measured: one push ending 0.05 mm apart, every
        other episode of an evaluate worker). Table, gripper and objects are made again,
        with the same ids, so a load starts where a fresh client would."""
        self.remove_objects(list(self._bodies))
        self.remove_distractors(list(self._distractors))
        self._remove_floor()  # the table, made anew below, takes its own colour again
        self.set_walls(None)
        self._build_table(spec.workspace, anew=True)
        if isinstance(self.robot, FloatingGripper):  # the one robot that carries state to renew
            self.robot.renew()
        self.robot.park()
        self._lowest_ids_first()
        self._next_id, self._next_distractor = 0, DISTRACTOR_IDS
        for o in spec.objects:
            self.add_object(o.class_name, o.position, o.quaternion)
        for d in spec.distractors:
            self.add_distractor(build_distractor(d.recipe()), d.position, d.quaternion)

    def add_object(
        self,
        class_name: str,
        position: tuple[float, float, float],
        quaternion: tuple[float, float, float, float],
    ) -> int:
        p = self._p
        s = self._shapes.shapes(class_name)
        uid = p.createMultiBody(
            baseMass=s.mass,
            baseCollisionShapeIndex=s.collision,
            baseVisualShapeIndex=s.visual,
            basePosition=list(position),
            baseOrientation=list(quaternion),
            useMaximalCoordinates=True,  # a free rigid body: faster and steadier in piles than a multibody
            physicsClientId=self.cid,
        )
        p.changeDynamics(uid, -1, **self._dynamics, physicsClientId=self.cid)
        self._high = max(self._high, uid)
        oid = self._next_id
        self._next_id += 1
        self._bodies[oid] = uid
        self._classes[oid] = class_name
        self._radius[oid] = max(class_by_name(class_name).extents) / 2
        return oid

    def add_distractor(
        self,
        distractor: Distractor,
        position: tuple[float, float, float],
        quaternion: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 1.0),
    ) -> int:
        """Drop a body that is in no catalogue (``sim/distractors.py``); its id, from
        ``DISTRACTOR_IDS`` up, marks its pixels in the views' ids and ``Observation.distractors``.
        Not an object: ``object_states`` and the ground-truth counts leave it out, and ``settle``
        waits for it only when asked; pushes move it and wait for it like any body."""
        p = self._p
        did = self._next_distractor  # never a removed one's: ids name bodies in the views
        self._next_distractor += 1
        # The EGL renderer draws meshes from files only, and keeps each file's mesh by its
        # name: a new name for every distractor this scene ever makes.
        self._meshes_made += 1
        obj = self._files() / f"d{self._meshes_made}.obj"
        write_atomic(
            obj,
            "".join(f"v {x:.6f} {y:.6f} {z:.6f}\n" for x, y, z in distractor.vertices)
            + "".join(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in distractor.faces),
        )
        col = p.createCollisionShape(
            p.GEOM_MESH, vertices=distractor.vertices.tolist(), physicsClientId=self.cid
        )
        vis = p.createVisualShape(
            p.GEOM_MESH, fileName=str(obj), rgbaColor=list(distractor.rgba), physicsClientId=self.cid
        )
        uid = p.createMultiBody(
            baseMass=distractor.mass,
            baseCollisionShapeIndex=col,
            baseVisualShapeIndex=vis,
            basePosition=list(position),
            baseOrientation=list(quaternion),
            useMaximalCoordinates=True,
            physicsClientId=self.cid,
        )
        p.changeDynamics(uid, -1, **self._dynamics, physicsClientId=self.cid)
        self._high = max(self._high, uid)
        self._distractors[did] = uid
        self._radius[did] = distractor.half_height
        return did

    def distractor_states(self) -> tuple[ObjectState, ...]:
        """Every distractor still in the scene (class ``other``), by id."""
        p = self._p
        out = []
        for did, uid in sorted(self._distractors.items()):
            pos, orn = p.getBasePositionAndOrientation(uid, physicsClientId=self.cid)
            out.append(ObjectState(did, OTHER, tuple(pos), tuple(orn)))  # type: ignore[arg-type]
        return tuple(out)

    def remove_distractors(self, ids: list[int]) -> None:
        """Remove these distractors (ids not in the scene are ignored); the others keep their ids."""
        self._remove(self._distractors, ids)

    def set_backdrop(
        self, table_rgba: tuple[float, ...] | None, floor_rgba: tuple[float, ...] | None
    ) -> None:
        """For training views: the table top's colour (None: its own) and a floor of this colour
        ``FLOOR_DEPTH`` below the table top, ``FLOOR_SIZE`` a side (None: no floor, the background
        is empty as always). Colours, not textures: with the EGL plugin a loaded texture's id
        names one of the objects' own textures once they are loaded. Nothing here simulates."""
        p = self._p
        if self._table >= 0:
            rgba = list(table_rgba) if table_rgba is not None else list(TABLE_RGBA)
            p.changeVisualShape(self._table, -1, rgbaColor=rgba, physicsClientId=self.cid)
        self._remove_floor()
        if floor_rgba is None:
            return
        vis = p.createVisualShape(
            p.GEOM_MESH,
            fileName=str(self._floor_mesh()),
            rgbaColor=list(floor_rgba),
            physicsClientId=self.cid,
        )
        self._floor = p.createMultiBody(
            0, -1, vis, basePosition=[0, 0, -FLOOR_DEPTH], physicsClientId=self.cid
        )
        self._high = max(self._high, self._floor)

    def _floor_mesh(self) -> Path:
        """A square of FLOOR_SIZE at z = 0, a grid of 25 cm cells (the EGL renderer lights per
        vertex: a two-triangle floor would be one smear of light)."""
        path = self._files() / "floor.obj"
        if not path.exists():
            n, h = round(FLOOR_SIZE / 0.25), FLOOR_SIZE / 2
            t = np.linspace(0, 1, n + 1)
            lines = [f"v {-h + 2 * h * u:.4f} {-h + 2 * h * v:.4f} 0" for v in t for u in t] + ["vn 0 0 1"]
            for j in range(n):
                for i in range(n):
                    a = j * (n + 1) + i + 1
                    b, c, d = a + 1, a + n + 2, a + n + 1
                    lines += [f"f {a}//1 {b}//1 {c}//1", f"f {a}//1 {c}//1 {d}//1"]
            write_atomic(path, "\n".join(lines) + "\n")
        return path

    def _remove_floor(self) -> None:
        if self._floor >= 0:
            self._p.removeBody(self._floor, physicsClientId=self.cid)
            self._floor = -1

    def _files(self) -> Path:
        """This scene's folder for the files the EGL renderer must read (its meshes)."""
        if self._mesh_dir is None:
            self._mesh_dir = tempfile.TemporaryDirectory(prefix="smartx-pybullet-")
        return Path(self._mesh_dir.name)

    def _lowest_ids_first(self) -> None:
        """Bullet hands out the body id freed last first, and its solver visits bodies in id
        order. Holding every free id and freeing them highest first makes the ids handed out
        next the lowest free ones, in order, whatever was loaded before."""
        p, held = self._p, []
        while not held or held[-1] <= self._high:  # until an id never used: every free one is held
            held.append(p.createMultiBody(0, basePosition=PARK, physicsClientId=self.cid))
        for uid in sorted(held, reverse=True):
            p.removeBody(uid, physicsClientId=self.cid)

    def remove_objects(self, ids: list[int]) -> None:
        """Remove these objects; ids that are not in the scene are ignored."""
        self._remove(self._bodies, ids)

    def _remove(self, bodies: dict[int, int], ids: list[int]) -> None:
        """Remove the bodies of ``bodies`` (objects' or distractors') with these ids, and what
        the scene keeps of them; the rest wake, since what held them up may be gone."""
        for i in ids:
            uid = bodies.pop(i, None)
            if uid is not None:
                self._p.removeBody(uid, physicsClientId=self.cid)
                self._classes.pop(i, None)  # distractors have none
                del self._radius[i]
                self._frozen.discard(i)
        self._wake_all()

    def _wake_all(self) -> None:
        for uid in (*self._bodies.values(), *self._distractors.values()):
            self._p.changeDynamics(
                uid, -1, activationState=self._p.ACTIVATION_STATE_WAKE_UP, physicsClientId=self.cid
            )

    def object_states(self) -> tuple[ObjectState, ...]:
        p = self._p
        out = []
        for oid, uid in sorted(self._bodies.items()):
            pos, orn = p.getBasePositionAndOrientation(uid, physicsClientId=self.cid)
            out.append(ObjectState(oid, self._classes[oid], tuple(pos), tuple(orn)))  # type: ignore[arg-type]
        return tuple(out)

    def set_walls(self, region: tuple[float, float, float, float] | None, height: float = 0.3) -> None:
        p = self._p
        for uid in self._walls:
            p.removeBody(uid, physicsClientId=self.cid)
        if self._walls:
            self._wake_all()  # Bullet leaves sleeping bodies floating where a removed wall held them
        self._walls = []
        if region is None:
            return
        x0, y0, x1, y1 = region
        t = WALL_THICKNESS
        cx, cy, sx, sy = (x0 + x1) / 2, (y0 + y1) / 2, (x1 - x0) / 2, (y1 - y0) / 2
        # Inner faces on the region's edges; the x walls run past the corners to close them.
        for (px, py), (hx, hy) in (
            ((x0 - t / 2, cy), (t / 2, sy + t)),
            ((x1 + t / 2, cy), (t / 2, sy + t)),
            ((cx, y0 - t / 2), (sx, t / 2)),
            ((cx, y1 + t / 2), (sx, t / 2)),
        ):
            half = [hx, hy, height / 2]
            col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=self.cid)
            vis = p.createVisualShape(
                p.GEOM_BOX, halfExtents=half, rgbaColor=[0.6, 0.6, 0.65, 1], physicsClientId=self.cid
            )
            uid = p.createMultiBody(0, col, vis, basePosition=[px, py, height / 2], physicsClientId=self.cid)
            self._high = max(self._high, uid)
            p.changeDynamics(uid, -1, lateralFriction=0.3, restitution=0.0, physicsClientId=self.cid)
            self._walls.append(uid)

    # --- simulation -------------------------------------------------------------

    def step(self, steps: int) -> None:
        for _ in range(int(steps)):
            self._p.stepSimulation(physicsClientId=self.cid)

    def settle(self, distractors: bool = False) -> int:
        """Step until every object on the table moves slower than ``settle_velocity`` (m/s
        and rad/s), twice in a row (a body at the top of a bounce is still for an instant);
        ``distractors``: every distractor too (``generate-scenes --distractors``; datasets
        were made without them waited for).

        Speeds are displacements over each check window of SETTLE_CHECK_EVERY steps, not
        the solver's instantaneous velocities: bodies resting in a pile jitter at a few
        cm/s from one step to the next while going nowhere (measured: 0.1 mm in 200 steps).
        """
        return self._settle(_max_speed, 2, distractors=distractors)

    def settle_after_push(self) -> int:
        """Step until every point of every object on the table moves slower than
        ``settle_velocity`` for REST_WINDOWS check windows in a row, or the step cap.

        Unlike ``settle`` (scene generation's rule, kept as it was so scenes stay
        byte-identical), a body's rotation counts as the speed it gives the body's
        surface (rad/s times half its longest side): resting bodies rock on the facets
        of their convex hulls at a few hundredths of a rad/s, well under 1 mm/s at
        their surface, which kept ``settle`` running to its cap after almost every
        push. Bodies that left the table are frozen out of the simulation at once.
        """
        return self._settle(
            lambda before, after, dt: _max_surface_speed(before, after, dt, self._radius),
            REST_WINDOWS,
            freeze=True,
            distractors=True,
        )

    def _settle(self, speed, rest_windows: int, freeze: bool = False, distractors: bool = False) -> int:
        """Step in check windows of SETTLE_CHECK_EVERY steps until ``speed(before, after,
        dt)`` stays under ``settle_velocity`` for ``rest_windows`` windows in a row, or the
        cap; ``freeze``: fallen bodies leave the simulation before each look; ``distractors``:
        their speeds count too."""
        cap, taken, still = self.config.settle_max_steps, 0, 0
        if freeze:
            self._freeze_fallen()
        before = self._poses(distractors)
        while taken < cap:
            n = min(SETTLE_CHECK_EVERY, cap - taken)
            self.step(n)
            taken += n
            if freeze:
                self._freeze_fallen()
            after = self._poses(distractors)
            still = (
                still + 1
                if speed(before, after, n * self.config.time_step) < self.config.settle_velocity
                else 0
            )
            if still >= rest_windows:
                break
            before = after
        return taken

    def _freeze_fallen(self) -> None:
        """Bodies that left the table (below it, or centre outside the workspace under
        its top) become static and collide with nothing: not simulated any more, their
        pose kept for ``pushing.remove_fallen`` to find and report."""
        p, ws = self._p, self.workspace
        for oid, uid in (*self._bodies.items(), *self._distractors.items()):
            if oid in self._frozen:
                continue
            (x, y, z), _ = p.getBasePositionAndOrientation(uid, physicsClientId=self.cid)
            if z < OFF_TABLE_Z or (z < 0 and not ws.contains(x, y, 0.0)):
                p.resetBaseVelocity(uid, [0, 0, 0], [0, 0, 0], physicsClientId=self.cid)
                p.setCollisionFilterGroupMask(uid, -1, 0, 0, physicsClientId=self.cid)
                p.changeDynamics(uid, -1, mass=0.0, physicsClientId=self.cid)
                self._frozen.add(oid)

    def _poses(self, distractors: bool = False) -> dict[int, tuple]:
        """Poses of the objects (and ``distractors``) still on the table (fallen ones are not waited for)."""
        p = self._p
        bodies = (*self._bodies.items(), *(self._distractors.items() if distractors else ()))
        poses = {oid: p.getBasePositionAndOrientation(uid, physicsClientId=self.cid) for oid, uid in bodies}
        return {
            oid: pose for oid, pose in poses.items() if pose[0][2] > OFF_TABLE_Z and oid not in self._frozen
        }

    # --- sensing and acting -----------------------------------------------------

    def observe(self, rig: Any, lighting: Lighting | None = None) -> Observation:
        lighting = lighting or Lighting()
        p = self._p
        uids = [
            p.getBodyUniqueId(i, physicsClientId=self.cid)
            for i in range(p.getNumBodies(physicsClientId=self.cid))
        ]
        ids = np.full(max(uids, default=0) + 2, -1, dtype=np.int32)  # ids[uid + 1]: object id of a body
        for oid, uid in (*self._bodies.items(), *self._distractors.items()):
            ids[uid + 1] = oid
        near, far = rig.config.near, rig.config.far
        with quiet():  # the EGL plugin reports the GL vendor while rendering
            views = tuple(
                render_view(self.cid, self._renderer, cam, near, far, lighting, ids) for cam in rig.cameras
            )
        return Observation(
            views=views,
            renderer=self.renderer,
            object_classes=dict(sorted(self._classes.items())),
            distractors=tuple(sorted(self._distractors)),
        )

    def push(self, push: Push) -> PushResult:
        reason = check_push(push, self.workspace)
        if reason:
            return PushResult(False, reason)
        # Appear just above what is under the start; if the robot would collide there (the
        # UR5's finger linkages reach out sideways), above everything.
        for top in (self._top_near(push.start), self._top()):
            approach = approach_height(top, push)
            reason = self.robot.plan(push, approach)
            if not reason:
                break
        if reason:
            return PushResult(False, reason)
        self.robot.execute(
            push, approach, self.config.time_step, lambda: self._p.stepSimulation(physicsClientId=self.cid)
        )
        self.robot.park()
        return PushResult(True, settle_steps=self.settle_after_push())

    def _top(self) -> float:
        p = self._p
        bodies = (*self._bodies.values(), *self._distractors.values())
        return max((p.getAABB(uid, physicsClientId=self.cid)[1][2] for uid in bodies), default=0.0)

    def _top_near(self, xy: tuple[float, float]) -> float:
        """Highest surface near ``xy`` (``pushing.approach_points``: rays cast downwards)."""
        starts = [[x, y, 5.0] for x, y in approach_points(xy)]
        ends = [[s[0], s[1], -0.01] for s in starts]
        hits = self._p.rayTestBatch(starts, ends, physicsClientId=self.cid)
        return max([h[3][2] for h in hits if h[0] >= 0] + [0.0])

    # --- lifetime ---------------------------------------------------------------

    def close(self) -> None:
        self._finalizer()  # runs once; later calls do nothing

    def __enter__(self) -> PyBulletScene:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _release(cid: int, renderer: Renderer | None) -> None:
    with quiet():  # "Destroy EGL OpenGL window."
        if renderer is not None:
            close_renderer(cid, renderer)
        pybullet().disconnect(physicsClientId=cid)


def _moves(before: dict[int, tuple], after: dict[int, tuple]):
    """(object id, metres its centre moved, radians it turned) for each object in both."""
    for oid, (p1, q1) in after.items():
        if oid in before:
            p0, q0 = before[oid]
            yield (
                oid,
                float(np.linalg.norm(np.subtract(p1, p0))),
                2 * math.acos(min(1.0, abs(float(np.dot(q0, q1))))),
            )


def _max_speed(before: dict[int, tuple], after: dict[int, tuple], dt: float) -> float:
    """Largest linear (m/s) or angular (rad/s) mean speed between two sets of poses."""
    return max((max(d / dt, a / dt) for _, d, a in _moves(before, after)), default=0.0)


def _max_surface_speed(
    before: dict[int, tuple], after: dict[int, tuple], dt: float, radius: dict[int, float]
) -> float:
    """Largest mean speed (m/s) of any object's surface between two sets of poses: its
    centre's speed plus its rotation times half its longest side."""
    return max(((d + a * radius[oid]) / dt for oid, d, a in _moves(before, after)), default=0.0)
