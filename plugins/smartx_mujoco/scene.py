"""``MujocoScene``: the smartx Scene protocol on MuJoCo.

One ``MjSpec`` holds the table, the objects, the walls and the robot. Structural
changes (add, remove, walls) edit the spec and ``spec.recompile(model, data)``, which
carries the state of every body that stays over to the new model; a 20-object YCB
scene recompiles in 20-60 ms, so nothing is preallocated and a removed object is simply
gone from the model. Objects are bodies named ``obj<id>``: ids survive recompiles.

Time: one smartx step is ``config.time_step`` (1/240 s by default), integrated by MuJoCo
in equal substeps of at most 2.5 ms (two at 240 Hz): at 4.2 ms thin objects (spoons,
scissors, plates) sink into dense piles. ``settle_max_steps`` counts smartx steps.
"""

from __future__ import annotations

import atexit
import functools
import math

import mujoco
import numpy as np

from smartx.core.errors import SmartxError
from smartx.sim.config import BackendConfig
from smartx.sim.motion import run_push
from smartx.sim.pushing import Robot, approach_height, approach_points, check_push, check_robot
from smartx.sim.scene import Lighting, ObjectState, Observation, Push, PushResult, SceneSpec, Workspace

from . import gl
from . import model as M
from .gripper import Gripper, add_gripper
from .render import FrameRenderer

MAX_PHYSICS_DT = 0.0025  # s
RAY_TOP, DOWN = 1.0, np.array([0.0, 0.0, -1.0])  # rays start above any pile, below the parked gripper
AWAKE_STEPS = 60  # settle: this long with every body awake before sleeping is allowed
REST_STEPS = 24  # settle_after_push: still this many steps in a row (0.1 s at 240 Hz)
SLEEP = int(mujoco.mjtEnableBit.mjENBL_SLEEP)
FALLEN_Z = -0.1  # m: an object this far below the table top fell off it


def _close_renderers(renderers: dict) -> None:
    for r in renderers.values():
        r.close()
    renderers.clear()


class MujocoScene:
    backend = "mujoco"

    def __init__(self, config: BackendConfig, catalogue, renderer: str) -> None:
        check_robot(config.robot)
        if config.time_step <= 0 or config.settle_max_steps < 0:
            raise SmartxError("time_step must be positive and settle_max_steps non-negative")
        self.config, self.catalogue, self.renderer = config, catalogue, renderer
        # One smartx step is config.time_step; MuJoCo integrates it in equal substeps.
        self._substeps = max(1, math.ceil(config.time_step / MAX_PHYSICS_DT - 1e-9))
        self._robot = None
        if config.robot == "ur5":
            from .ur5 import UR5

            self._robot = UR5()  # raises the install hint when the assets are missing
        self._renderers: dict[tuple[int, int], FrameRenderer] = {}
        self._at_exit = functools.partial(_close_renderers, self._renderers)
        self._reset(SceneSpec(objects=()))
        self._compile()

    # --- building --------------------------------------------------------------

    def _reset(self, spec: SceneSpec) -> None:
        self.workspace: Workspace = spec.workspace
        self._spec = M.new_spec(self.config.time_step / self._substeps, spec.workspace)
        if self._robot is None:
            add_gripper(self._spec)
        else:
            self._robot.mount(
                spec.workspace
            )  # before it is built in: the base stands under this table's edge
            self._robot.add_to(self._spec)
        self._assets: dict[str, M.ClassAssets | None] = {}
        self._classes: dict[int, str] = {}  # live object id -> class
        self._next_id = 0
        self.model = self.data = None

    def _add_body(self, class_name: str, position, quaternion) -> int:
        geom = self.catalogue.geometry(class_name)
        if class_name not in self._assets:
            self._assets[class_name] = None if geom.primitive else M.add_class_assets(self._spec, geom)
        oid = self._next_id
        M.add_object_body(self._spec, oid, geom, self._assets[class_name], position, quaternion)
        self._classes[oid] = class_name
        self._next_id += 1
        return oid

    def _compile(self) -> None:
        try:
            if self.model is None:
                self.model = self._spec.compile()
                self.data = mujoco.MjData(self.model)
            else:
                self.model, self.data = self._spec.recompile(self.model, self.data)
        except ValueError as e:
            raise SmartxError(self._explain_compile_error(str(e))) from None
        self._index()
        self._close_renderers()  # a render context holds the old model's meshes
        mujoco.mj_forward(self.model, self.data)

    def _explain_compile_error(self, message: str) -> str:
        for assets in self._assets.values():
            for name, path in assets.source.items() if assets else ():
                if f"'{name}'" in message or f" {name}" in message:
                    return f"mujoco cannot compile {path} ({name}): {message.strip()}"
        return f"mujoco could not compile the scene: {message.strip()}"

    def _index(self) -> None:
        """Per live object: qpos and dof addresses; geom id -> object id for the id images."""
        m = self.model
        assert m is not None  # _compile has just built it
        self._qadr, self._dadr = {}, {}
        geom_to_object = np.full(m.ngeom, -1, np.int32)
        for oid in self._classes:
            bid = m.body(M.body_name(oid)).id
            jid = m.body_jntadr[bid]
            self._qadr[oid], self._dadr[oid] = m.jnt_qposadr[jid], m.jnt_dofadr[jid]
            geom_to_object[m.geom_bodyid == bid] = oid
        self._geom_to_object = geom_to_object
        self._dofs = (
            np.concatenate([np.arange(a, a + 6) for a in self._dadr.values()])
            if self._dadr
            else np.zeros(0, int)
        )
        self._zadr = np.array([a + 2 for a in self._qadr.values()], dtype=int)
        self._tool = (
            Gripper(m, self.data, geom_to_object)
            if self._robot is None
            else self._robot.bind(m, self.data, self.config.time_step, geom_to_object)
        )

    # --- Scene protocol ----------------------------------------------------------

    def load(self, spec: SceneSpec) -> None:
        if spec.distractors:  # procedural meshes: pybullet builds them (add_distractor), this backend not
            raise SmartxError(
                f"the mujoco backend cannot load a scene with distractors ({len(spec.distractors)} "
                "objects outside the catalogue); use --backend pybullet"
            )
        self._reset(spec)
        for o in spec.objects:
            self._add_body(o.class_name, o.position, o.quaternion)
        self._compile()

    def add_object(self, class_name, position, quaternion) -> int:
        oid = self._add_body(class_name, position, quaternion)
        self._compile()
        return oid

    def set_walls(self, region, height: float = 0.3) -> None:
        M.set_walls(self._spec, region, height)
        self._compile()

    def step(self, steps: int) -> None:
        mujoco.mj_step(self.model, self.data, int(steps) * self._substeps)

    def settle(self) -> int:
        """Step until every object on or above the table is still, or the step cap.

        After ``AWAKE_STEPS`` MuJoCo's island sleeping is switched on with the settle
        velocity as its tolerance: MuJoCo weighs angular speed by the body's size, so an
        object that only jitters on the facets of its hull (a few hundredths of a rad/s,
        well under 1 cm/s at its surface) falls asleep with zero velocity instead of
        keeping the whole pile awake to the cap. Objects that fell off the table are
        not waited for. Sleeping ends with the call: every body is awake afterwards.
        """
        return self._settle(rest_steps=1)

    def settle_after_push(self) -> int:
        """Settling after a push: ``settle``'s rule (sleeping after AWAKE_STEPS, fallen
        objects not waited for), but every object must stay still for REST_STEPS steps
        in a row, not one: a box the gripper left leaning rocks back and is still for an
        instant at the top (it moved 8 mm after ``settle`` had stopped). ``settle`` stays
        as it is for scene generation, so scenes stay byte-identical for a seed.
        """
        return self._settle(REST_STEPS)

    def _settle(self, rest_steps: int) -> int:
        """Step until every object has been still for ``rest_steps`` steps in a row, or the cap."""
        limit, cap, steps, still = self.config.settle_velocity, self.config.settle_max_steps, 0, 0
        assert self.model is not None  # compiled in __init__ and on every load
        opt = self.model.opt
        try:
            while steps < cap:
                if steps == AWAKE_STEPS:
                    opt.sleep_tolerance = limit
                    opt.enableflags |= SLEEP
                self.step(1)
                steps += 1
                still = still + 1 if self._still(limit) else 0
                if still >= rest_steps:
                    break
        finally:
            opt.enableflags &= ~SLEEP
        return steps

    def _still(self, limit: float) -> bool:
        """Every object still on or above the table slower than ``limit``, linearly and angularly."""
        if not len(self._dofs):
            return True
        assert self.data is not None  # compiled in __init__ and on every load
        v = self.data.qvel[self._dofs].reshape(-1, 2, 3)
        on_table = self.data.qpos[self._zadr] > FALLEN_Z
        return bool((np.linalg.norm(v[on_table], axis=2) < limit).all())

    def remove_objects(self, ids: list[int]) -> None:
        ids = [i for i in ids if i in self._classes]
        if not ids:
            return
        for oid in ids:
            self._spec.delete(self._spec.body(M.body_name(oid)))
            del self._classes[oid]
        self._compile()

    def object_states(self) -> tuple[ObjectState, ...]:
        states = []
        assert self.data is not None  # compiled in __init__ and on every load
        for oid, name in self._classes.items():
            q = self.data.qpos[self._qadr[oid] : self._qadr[oid] + 7]
            position = (float(q[0]), float(q[1]), float(q[2]))
            states.append(ObjectState(oid, name, position, M.wxyz_to_xyzw(q[3:])))
        return tuple(states)

    def observe(self, rig, lighting: Lighting | None = None) -> Observation:
        mujoco.mj_kinematics(self.model, self.data)
        mujoco.mj_camlight(self.model, self.data)
        near, far = rig.config.near, rig.config.far
        views, updated = [], set()
        for cam in rig.cameras:
            size = (cam.intrinsics.width, cam.intrinsics.height)
            r = self._renderer(size)
            if size not in updated:
                r.update(self.data, lighting)
                updated.add(size)
            views.append(r.render(cam.name, cam.intrinsics, cam.T_world_cam, self._geom_to_object, near, far))
        return Observation(tuple(views), self.renderer, dict(self._classes))

    def _renderer(self, size: tuple[int, int]) -> FrameRenderer:
        if size not in self._renderers:
            try:
                self._renderers[size] = FrameRenderer(self.model, *size)
            except Exception as e:  # no display/driver: ImportError, OSError, mujoco.FatalError, GL errors
                raise gl.context_error(self.renderer, e) from None
            # Free the contexts at exit even without close(). Registered after the first
            # context, hence after mujoco's exit hook that terminates the EGL display, so
            # it runs before that hook (atexit runs last-in, first-out).
            atexit.unregister(self._at_exit)
            atexit.register(self._at_exit)
        return self._renderers[size]

    @property
    def robot(self) -> Robot:
        return self._tool

    def push(self, push: Push) -> PushResult:
        reason = check_push(push, self.workspace)
        if reason:
            return PushResult(False, reason)
        approach = approach_height(self._top_near(push.start), push)
        tool = self._tool
        reason = tool.plan(push, approach)
        if reason:
            return PushResult(False, reason)
        if self._robot is not None:
            tool.teleport(np.array([*push.start, approach]), push.angle)
            if self._robot.touching_objects(self._geom_to_object):  # the bound ur5 is the tool
                tool.park()
                mujoco.mj_forward(self.model, self.data)
                return PushResult(
                    False,
                    f"the ur5's approach pose above ({push.start[0]:.3f}, {push.start[1]:.3f}) runs into the clutter",
                )
        run_push(tool, push, approach, self.config.time_step, lambda: self.step(1))
        tool.park()
        return PushResult(True, settle_steps=self.settle_after_push())

    def _top_near(self, xy) -> float:
        """Highest object surface near ``xy`` (``pushing.approach_points``): rays cast
        down from above any pile."""
        m, d = self.model, self.data
        geomid = np.zeros(1, np.int32)
        top = 0.0
        for x, y in approach_points(xy):
            dist = mujoco.mj_ray(m, d, np.array([x, y, RAY_TOP]), DOWN, None, 1, -1, geomid)
            if dist >= 0 and self._geom_to_object[geomid[0]] >= 0:
                top = max(top, RAY_TOP - dist)
        return top

    def close(self) -> None:
        self._close_renderers()
        atexit.unregister(self._at_exit)

    def _close_renderers(self) -> None:
        _close_renderers(self._renderers)

    def __enter__(self) -> MujocoScene:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
