"""The floating closed gripper: a mocap target and a welded finger column that pushes.

Its shape is the pybullet backend's: a 2.4 cm x 2.4 cm column (the paper's closed
gripper footprint), 6 cm of fingers under a 14 cm wrist. It is not the mocap body itself
but a free body welded to it: a blocked push bends the soft weld instead of driving
through objects with unbounded force.

The weld does not yield to a light object under the column: the descent stops on it by
``pressing`` (``contact.py``).
"""

from __future__ import annotations

import math

import mujoco
import numpy as np

from . import contact

HALF_FOOTPRINT = 0.012
HEIGHT = 0.20  # fingers and wrist: taller than anything it pushes into
MASS = 0.5
PARK = (0.0, 0.0, 1.6)  # above every camera: out of all views (the cameras look down)
RGBA = (0.25, 0.25, 0.28, 1.0)


def add_gripper(spec: mujoco.MjSpec) -> None:
    target = spec.worldbody.add_body()
    target.name = "gripper_target"
    target.mocap = True
    target.pos = list(PARK)
    body = spec.worldbody.add_body()
    body.name = "gripper"
    body.pos = list(PARK)
    body.gravcomp = 1.0
    body.add_freejoint().name = "gripper_free"
    g = body.add_geom()
    g.name = "gripper_fingers"
    g.type = mujoco.mjtGeom.mjGEOM_BOX
    g.size = [HALF_FOOTPRINT, HALF_FOOTPRINT, HEIGHT / 2]
    g.pos = [0.0, 0.0, HEIGHT / 2]  # body origin at the fingertips
    g.mass = MASS
    g.rgba = list(RGBA)
    g.castshadow = False
    weld = spec.add_equality()
    weld.name = "gripper_weld"
    weld.type = mujoco.mjtEq.mjEQ_WELD
    weld.objtype = mujoco.mjtObj.mjOBJ_BODY
    weld.name1, weld.name2 = "gripper", "gripper_target"
    # anchor 0, relative pose from the (identical) compile-time poses, torque scale 1;
    # the spec's default data is a joint equality's polynomial and would offset the anchor.
    weld.data = [0.0] * 10 + [1.0, 0.0]
    weld.solref = [0.01, 1.0]  # stiff: lags 2-3 mm at push speed, yields when blocked


class Gripper:
    """The floating gripper in a compiled model, a ``smartx.sim.pushing.Robot``."""

    def __init__(self, model: mujoco.MjModel, data: mujoco.MjData, geom_to_object: np.ndarray) -> None:
        self.model, self.data = model, data
        self._fingers = np.arange(model.ngeom) == model.geom("gripper_fingers").id
        self._objects = geom_to_object >= 0
        self._mocap = model.body_mocapid[model.body("gripper_target").id]
        joint = model.joint("gripper_free")
        self._qpos = model.jnt_qposadr[joint.id]
        self._dof = model.jnt_dofadr[joint.id]

    def teleport(self, tip, yaw: float) -> None:
        """Target and column at ``tip`` at rest: no weld transient."""
        d, quat = self.data, _yaw_quat(yaw)
        d.mocap_pos[self._mocap] = tip
        d.mocap_quat[self._mocap] = quat
        d.qpos[self._qpos : self._qpos + 3] = tip
        d.qpos[self._qpos + 3 : self._qpos + 7] = quat
        d.qvel[self._dof : self._dof + 6] = 0

    def command(self, tip, yaw: float) -> None:
        self.data.mocap_pos[self._mocap] = tip
        self.data.mocap_quat[self._mocap] = _yaw_quat(yaw)

    def tip(self) -> np.ndarray:
        return self.data.qpos[self._qpos : self._qpos + 3].copy()

    def park(self) -> None:
        self.teleport(np.array(PARK), 0.0)

    def pressing(self) -> bool:
        return contact.pressing(self.model, self.data, self._fingers, self._objects)

    def mount(self, workspace) -> None:
        pass  # floating: nothing to mount

    def plan(self, push, approach: float) -> str:
        return ""  # floating: every start in the workspace is reachable


def _yaw_quat(yaw: float) -> np.ndarray:
    return np.array([math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)])  # MuJoCo's (w, x, y, z)
