"""The pushing robots: a floating closed gripper (default) and a UR5 with a Robotiq 2F-85.

Both implement ``smartx.sim.pushing.Robot``, run ``smartx.sim.motion.run_push`` (the motion
every backend shares) and are parked out of every camera's view between pushes. The
scene sets ``table`` (the table's body) before ``mount``.

"Fingertip" means the lowest point of the closed fingers.
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from smartx.core.errors import SmartxError
from smartx.sim.config import BackendConfig
from smartx.sim.motion import LIFT, run_push
from smartx.sim.scene import Push, Workspace

from .client import pybullet, quiet

WARM_STARTING = 0.85  # Bullet's default solver warm-starting factor (the scene sets it too)


def make_robot(config: BackendConfig, cid: int) -> FloatingGripper | UR5:
    if config.robot == "gripper":
        return FloatingGripper(cid)
    return UR5(cid, ur5_urdf(config))


# --- floating gripper ---------------------------------------------------------------

GRIPPER_HALF = 0.012  # 2.4 cm square footprint (the paper's gripper size)
FINGER_HEIGHT = 0.06
WRIST_HEIGHT = 0.14
GRIPPER_MASS = 0.5
GRIPPER_FORCE = 60.0  # N: enough to push a pile, too little to force through objects
PARK = (0.0, 0.0, -20.0)  # under the table (hidden by it) and beyond any camera's far plane


class FloatingGripper:
    """A closed two-finger gripper on a force-limited fixed constraint; its frame is the fingertip centre."""

    def __init__(self, cid: int) -> None:
        p = pybullet()
        self.cid = cid
        g, f, w = GRIPPER_HALF, FINGER_HEIGHT, WRIST_HEIGHT
        # Two closed fingers side by side, and a wrist column above them.
        halves = [[g / 2, g, f / 2], [g / 2, g, f / 2], [g, g, w / 2]]
        frames = [[-g / 2, 0, f / 2], [g / 2, 0, f / 2], [0, 0, f + w / 2]]
        self._col = p.createCollisionShapeArray(
            [p.GEOM_BOX] * 3, halfExtents=halves, collisionFramePositions=frames, physicsClientId=cid
        )
        self._vis = p.createVisualShapeArray(
            [p.GEOM_BOX] * 3,
            halfExtents=halves,
            visualFramePositions=frames,
            rgbaColors=[[0.25, 0.25, 0.28, 1], [0.25, 0.25, 0.28, 1], [0.5, 0.5, 0.55, 1]],
            physicsClientId=cid,
        )
        self._build()

    def renew(self) -> None:
        """A new body and constraint in place of the old: Bullet carries state in them from
        push to push (measured: the same clutter and push ending 0.05 mm apart depending on
        how many episodes the process had run, alternating), so each episode gets a fresh
        gripper, as the first one had."""
        p = pybullet()
        p.removeConstraint(self.constraint, physicsClientId=self.cid)
        p.removeBody(self.body, physicsClientId=self.cid)
        self._build()

    def _build(self) -> None:
        p, cid = pybullet(), self.cid
        self.body = p.createMultiBody(
            GRIPPER_MASS, self._col, self._vis, basePosition=PARK, physicsClientId=cid
        )
        p.changeDynamics(self.body, -1, lateralFriction=0.5, restitution=0.0, physicsClientId=cid)
        self.constraint = p.createConstraint(
            self.body, -1, -1, -1, p.JOINT_FIXED, [0, 0, 0], [0, 0, 0], PARK, physicsClientId=cid
        )
        self.park()

    table = -1

    def mount(self, workspace: Workspace) -> None:
        pass  # floating: nothing to mount

    def park(self) -> None:
        self.teleport(np.array(PARK), 0.0)

    def plan(self, push: Push, approach: float) -> str:
        return ""  # floating: every start in the workspace is reachable

    def execute(self, push: Push, approach: float, dt: float, step: Callable[[], None]) -> None:
        run_push(self, push, approach, dt, step)

    def teleport(self, tip: np.ndarray, yaw: float) -> None:
        p = pybullet()
        orn = p.getQuaternionFromEuler([0, 0, yaw])
        p.resetBasePositionAndOrientation(self.body, tip.tolist(), orn, physicsClientId=self.cid)
        p.resetBaseVelocity(self.body, [0, 0, 0], [0, 0, 0], physicsClientId=self.cid)
        self.command(tip, yaw)

    def command(self, tip: np.ndarray, yaw: float) -> None:
        p = pybullet()
        orn = p.getQuaternionFromEuler([0, 0, yaw])
        p.changeConstraint(
            self.constraint,
            tip.tolist(),
            jointChildFrameOrientation=orn,
            maxForce=GRIPPER_FORCE,
            physicsClientId=self.cid,
        )

    def tip(self) -> np.ndarray:
        return np.array(pybullet().getBasePositionAndOrientation(self.body, physicsClientId=self.cid)[0])

    def pressing(self) -> bool:
        return False  # force-limited (GRIPPER_FORCE): resting on an object, it lags behind its target


# --- UR5 + Robotiq 2F-85 --------------------------------------------------------------

URDF = Path("urdf") / "ur5_robotiq_85.urdf"
# Pushing, the base stands beside the table's -y edge, 8 cm out, flush with the top.
# A robot there is in plain sight of the side camera across the table (at the paper's
# 60 degree tilt, side cameras see past the horizon), and no arm pose hides the base, so
# parked, the whole robot waits where the gripper does: under the table, beyond every
# camera's far plane. Like the transit, the move to and from that spot is not simulated.
UR5_BASE_OUT = 0.08
UR5_PARK_BASE = (0.0, 0.0, -20.0)
UR5_READY = (math.pi / 2, -1.2, 1.6, -1.97, -1.57, 0.0)  # elbow up over the table: IK seed
ARM_JOINTS = (
    "shoulder_pan_joint",
    "shoulder_lift_joint",
    "elbow_joint",
    "wrist_1_joint",
    "wrist_2_joint",
    "wrist_3_joint",
)
ARM_FORCES = (150.0, 150.0, 150.0, 28.0, 28.0, 28.0)  # the URDF's effort limits
# pybullet ignores <mimic>: every finger joint is driven to the closed pose itself.
FINGERS = {
    "finger_joint": 1.0,
    "left_inner_knuckle_joint": 1.0,
    "right_outer_knuckle_joint": 1.0,
    "right_inner_knuckle_joint": 1.0,
    "left_inner_finger_joint": -1.0,
    "right_inner_finger_joint": -1.0,
}
CLOSED = 0.8  # finger_joint fully closed: the pads 1.5 mm apart
IK_TOLERANCE = 0.01  # m: a push whose path IK misses by more is unreachable
PATH_CHECK = 0.01  # m between checked points of the planned path


def ur5_urdf(config: BackendConfig) -> Path:
    root = config.robot_root or os.environ.get("SMARTX_ROBOT_ROOT")
    if not root:
        raise SmartxError(
            "the ur5 robot needs its URDF: pass --robot-root or set SMARTX_ROBOT_ROOT to the ur5_robotiq85 folder"
        )
    root = Path(root).expanduser()
    for folder in (root, root / "ur5_robotiq85"):  # the folder itself, or one that holds it
        if (folder / URDF).is_file():
            return folder / URDF
    raise SmartxError(
        f"no {URDF} under {root} (--robot-root / SMARTX_ROBOT_ROOT must name the ur5_robotiq85 folder)"
    )


def _down(yaw: float) -> tuple[float, ...]:
    """ee_link orientation: the tool axis (ee_link +x) pointing down, turned by ``yaw``; the
    fingers close along ee_link +y, across the ``yaw`` direction."""
    p = pybullet()
    return p.multiplyTransforms(
        [0, 0, 0],
        p.getQuaternionFromEuler([0, 0, yaw]),
        [0, 0, 0],
        p.getQuaternionFromEuler([0, math.pi / 2, 0]),
    )[1]


@dataclass(frozen=True)
class _Joints:
    arm: tuple[int, ...]
    fingers: tuple[int, ...]
    finger_targets: tuple[float, ...]
    ee: int
    gripper: tuple[int, ...]  # links past ee_link: the Robotiq's base, fingers and pads
    movable: tuple[int, ...]  # every non-fixed joint, in IK output order


class UR5:
    def __init__(self, cid: int, urdf: Path) -> None:
        p = pybullet()
        self.cid = cid
        with quiet():  # "No inertial data for link ee_link" is harmless
            self.body = p.loadURDF(str(urdf), UR5_PARK_BASE, useFixedBase=True, physicsClientId=cid)
        if self.body < 0:
            raise SmartxError(f"pybullet could not load {urdf}")
        self.j = self._joints()
        self.base = (0.0, -Workspace().size_y / 2 - UR5_BASE_OUT, 0.0)
        self.tool_length = self._tool_length()
        self.park()

    def _joints(self) -> _Joints:
        p = pybullet()
        index, movable = {}, []
        for j in range(p.getNumJoints(self.body, physicsClientId=self.cid)):
            info = p.getJointInfo(self.body, j, physicsClientId=self.cid)
            index[info[1].decode()] = j
            index["link:" + info[12].decode()] = j
            if info[2] != p.JOINT_FIXED:
                movable.append(j)
        missing = [n for n in (*ARM_JOINTS, *FINGERS, "link:ee_link") if n not in index]
        if missing:
            raise SmartxError(f"the UR5 URDF lacks {', '.join(missing)}")
        return _Joints(
            arm=tuple(index[n] for n in ARM_JOINTS),
            fingers=tuple(index[n] for n in FINGERS),
            finger_targets=tuple(m * CLOSED for m in FINGERS.values()),
            ee=index["link:ee_link"],
            gripper=tuple(
                range(index["link:ee_link"] + 1, p.getNumJoints(self.body, physicsClientId=self.cid))
            ),
            movable=tuple(movable),
        )

    def _set(self, joints, values) -> None:
        p = pybullet()
        for j, q in zip(joints, values):
            p.resetJointState(self.body, j, q, 0.0, physicsClientId=self.cid)

    def _hold(self, arm_targets) -> None:
        p = pybullet()
        p.setJointMotorControlArray(
            self.body,
            self.j.arm,
            p.POSITION_CONTROL,
            targetPositions=list(arm_targets),
            forces=ARM_FORCES,
            positionGains=[1.0] * 6,
            physicsClientId=self.cid,
        )
        p.setJointMotorControlArray(
            self.body,
            self.j.fingers,
            p.POSITION_CONTROL,
            targetPositions=list(self.j.finger_targets),
            forces=[50.0] * len(self.j.fingers),
            physicsClientId=self.cid,
        )

    def _tool_length(self) -> float:
        """ee_link origin to the lowest point of the closed fingers, measured on the model
        with the tool pointing straight down (the README's 0.144 m is the pads' centre)."""
        p = pybullet()
        self._set(self.j.fingers, self.j.finger_targets)
        self._set(self.j.arm, UR5_READY)
        base = np.array(p.getBasePositionAndOrientation(self.body, physicsClientId=self.cid)[0])
        for _ in range(3):  # flange 0.5 m above the base, 0.3 m out: well within reach
            self._set(self.j.arm, self._ik_flange(base + [0.0, 0.3, 0.5], 0.0))
        ee, R = self._ee()
        assert R[2, 0] < -0.999, "tool not pointing down while measuring it"
        # A static slab 0.5 m below the flange; the nearest finger point gives the length.
        slab = p.createMultiBody(
            0,
            p.createCollisionShape(p.GEOM_BOX, halfExtents=[1, 1, 0.01], physicsClientId=self.cid),
            basePosition=[ee[0], ee[1], ee[2] - 0.51],
            physicsClientId=self.cid,
        )
        gap = min(
            c[8]
            for j in self.j.gripper
            for c in p.getClosestPoints(self.body, slab, 1.0, linkIndexA=j, physicsClientId=self.cid)
        )
        p.removeBody(slab, physicsClientId=self.cid)
        return 0.5 - gap

    # --- kinematics

    def _ee(self) -> tuple[np.ndarray, np.ndarray]:
        st = pybullet().getLinkState(
            self.body, self.j.ee, computeForwardKinematics=True, physicsClientId=self.cid
        )
        R = np.array(pybullet().getMatrixFromQuaternion(st[5])).reshape(3, 3)
        return np.array(st[4]), R

    def tip(self) -> np.ndarray:
        pos, R = self._ee()
        return pos + self.tool_length * R[:, 0]

    def pressing(self) -> bool:
        return False  # force-limited joint motors (ARM_FORCES): the lag test finds what it rests on

    def _ik(self, tip: np.ndarray, yaw: float) -> list[float]:
        return self._ik_flange(tip + [0, 0, self.tool_length], yaw)

    def _ik_flange(self, flange: np.ndarray, yaw: float) -> list[float]:
        """Arm joints putting ee_link at ``flange`` with the tool pointing down (from the current joints)."""
        p = pybullet()
        sol = p.calculateInverseKinematics(
            self.body,
            self.j.ee,
            flange.tolist(),
            _down(yaw),
            maxNumIterations=100,
            residualThreshold=1e-5,
            physicsClientId=self.cid,
        )
        by_joint = dict(zip(self.j.movable, sol))
        return [by_joint[j] for j in self.j.arm]

    def _reach(self, tip: np.ndarray, yaw: float) -> float:
        """Solve IK from the current joints, move there kinematically, return the miss (m)."""
        for _ in range(3):  # pybullet's IK converges in a few restarts from its own answer
            self._set(self.j.arm, self._ik(tip, yaw))
        return float(np.linalg.norm(self.tip() - tip))

    # --- the Robot interface

    table = -1  # the table's body, for the arm's collision check

    def mount(self, workspace: Workspace) -> None:
        """Push from beside a (new) table."""
        self.base = (0.0, -workspace.size_y / 2 - UR5_BASE_OUT, 0.0)

    def park(self) -> None:
        p = pybullet()
        self._place(UR5_PARK_BASE)
        self._set(self.j.arm, UR5_READY)
        self._set(self.j.fingers, self.j.finger_targets)
        self._hold(UR5_READY)
        # Asleep (after Bullet's 2 s), the parked arm costs nothing a step (0.15 ms awake).
        p.changeDynamics(
            self.body, -1, activationState=p.ACTIVATION_STATE_ENABLE_SLEEPING, physicsClientId=self.cid
        )

    def _wake(self) -> None:
        p = pybullet()
        awake = p.ACTIVATION_STATE_WAKE_UP | p.ACTIVATION_STATE_DISABLE_SLEEPING
        p.changeDynamics(self.body, -1, activationState=awake, physicsClientId=self.cid)

    def _place(self, base) -> None:
        p = pybullet()
        self._wake()
        p.resetBasePositionAndOrientation(self.body, list(base), [0, 0, 0, 1], physicsClientId=self.cid)

    def plan(self, push: Push, approach: float) -> str:
        """Why the push cannot be done ("" if it can), checked kinematically along the
        path every PATH_CHECK: IK within IK_TOLERANCE, the arm clear of the table, and
        nothing in the way at the approach pose. The robot ends parked either way."""
        yaw = _finger_yaw(push.angle)
        (x, y), (ex, ey) = push.start, push.end
        h = push.height
        corners = [
            np.array([x, y, approach]),
            np.array([x, y, h]),
            np.array([ex, ey, h]),
            np.array([ex, ey, h + LIFT]),
        ]
        self._place(self.base)
        self._set(self.j.arm, UR5_READY)
        try:
            for k, q in enumerate(_samples(corners, PATH_CHECK)):
                miss = self._reach(q, yaw)
                if miss > IK_TOLERANCE:
                    return f"the UR5 cannot reach ({q[0]:.3f}, {q[1]:.3f}, {q[2]:.3f}) with the fingers down (IK misses by {miss * 100:.1f} cm)"
                if k == 0 and self._touching(None):
                    return "the UR5 would collide with the scene at the approach pose above the push start"
                if self._touching(self.table, arm_only=True):
                    return f"the UR5's arm would hit the table reaching ({q[0]:.3f}, {q[1]:.3f}, {q[2]:.3f})"
            return ""
        finally:
            self.park()

    def _touching(self, other: int | None, arm_only: bool = False) -> bool:
        """Does the robot overlap ``other`` (None: any other body)? ``arm_only``: the finger
        links do not count (they may touch the table when pushing at height 0)."""
        p = pybullet()
        p.performCollisionDetection(physicsClientId=self.cid)
        kw = {} if other is None else {"bodyB": other}
        for c in p.getContactPoints(bodyA=self.body, physicsClientId=self.cid, **kw):
            if c[2] != self.body and c[8] < 0 and not (arm_only and c[3] in self.j.gripper[1:]):
                return True
        return False

    def execute(self, push: Push, approach: float, dt: float, step: Callable[[], None]) -> None:
        self._forget_motor_history(step)
        self._place(self.base)
        self._set(self.j.arm, UR5_READY)
        run_push(self, push, approach, dt, step)

    def _forget_motor_history(self, step: Callable[[], None]) -> None:
        """Bullet warm-starts every joint motor from its last impulse, so a push depended
        on all the arm had done before (measured: 2-10 mm apart after one push in a
        clutter). One step, parked, with the motors off and warm starting off zeroes those
        impulses: the same scene and push then give the same result in any session."""
        p = pybullet()
        self._wake()  # an arm asleep would skip the step
        p.setJointMotorControlArray(
            self.body,
            self.j.movable,
            p.VELOCITY_CONTROL,
            forces=[0.0] * len(self.j.movable),
            physicsClientId=self.cid,
        )
        p.setPhysicsEngineParameter(warmStartingFactor=0.0, physicsClientId=self.cid)
        step()
        p.setPhysicsEngineParameter(warmStartingFactor=WARM_STARTING, physicsClientId=self.cid)
        self.park()

    def teleport(self, tip: np.ndarray, yaw: float) -> None:
        self._reach(tip, _finger_yaw(yaw))
        self._hold([pybullet().getJointState(self.body, j, physicsClientId=self.cid)[0] for j in self.j.arm])

    def command(self, tip: np.ndarray, yaw: float) -> None:
        self._hold(self._ik(tip, _finger_yaw(yaw)))


def _samples(corners: list[np.ndarray], spacing: float):
    """Points along a polyline, at most ``spacing`` apart, corners included."""
    yield corners[0]
    for a, b in zip(corners[:-1], corners[1:]):
        n = max(1, math.ceil(float(np.linalg.norm(b - a)) / spacing))
        for k in range(1, n + 1):
            yield a + (b - a) * (k / n)


def _finger_yaw(angle: float) -> float:
    """ee yaw for a push along ``angle``: the fingers close across the push direction, so
    the linkages stick out sideways and the narrow closed fingers lead. The gripper is
    symmetric under half a turn: keep the yaw in [-pi/2, pi/2), the last wrist joint near
    the middle of its range."""
    return (angle + math.pi / 2) % math.pi - math.pi / 2
