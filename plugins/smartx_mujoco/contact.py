"""How hard a robot bears down on objects: MuJoCo's contacts are soft in proportion to a
body's mass, so a tool driven by a stiff weld or strong servos can press a light object
deep into the table without lagging behind its target, and when it moves on the object
shoots away (a pear: 2 cm down, then 0.2-1.2 m off). The push's descent stops once this
force passes ``PRESS_FORCE`` (``smartx.sim.motion``'s ``Tool.pressing``), where pybullet's
force-limited tools rest on the object and lag behind.
"""

from __future__ import annotations

import mujoco
import numpy as np

PRESS_FORCE = 2.0  # N upwards on the tool from objects: resting on one, not touching it


def upward_force(model: mujoco.MjModel, data: mujoco.MjData, tool: np.ndarray, objects: np.ndarray) -> float:
    """The vertical part of the normal forces, in the last step, between geoms in the
    ``tool`` mask and geoms in the ``objects`` mask (both over model geoms)."""
    force, up = np.zeros(6), 0.0
    for i in range(data.ncon):
        g1, g2 = data.contact.geom[i]
        if (tool[g1] and objects[g2]) or (tool[g2] and objects[g1]):
            mujoco.mj_contactForce(model, data, i, force)
            up += abs(force[0] * data.contact.frame[i][2])  # normal force times the normal's z
    return up


def pressing(model: mujoco.MjModel, data: mujoco.MjData, tool: np.ndarray, objects: np.ndarray) -> bool:
    return upward_force(model, data, tool, objects) > PRESS_FORCE
