"""Offscreen rendering of a camera rig: RGB, metric depth and object ids.

Each rig camera's OpenCV pose and pinhole intrinsics are written straight into the
OpenGL camera of the ``MjvScene`` (position, forward/up axes and the frustum at the near
plane), so any intrinsics render exactly, not just a centred vertical fov. One colour
pass gives RGB and depth together; a second, flat-shaded pass gives geom ids.
"""

from __future__ import annotations

import contextlib
from collections.abc import Iterator

import mujoco
import numpy as np

from smartx.sim.scene import Intrinsics, Lighting, View

DEFAULT_LIGHTING = Lighting()


@contextlib.contextmanager
def _borrowed(gl) -> Iterator[None]:
    """Make ``gl`` current, then give the thread back the EGL context it had: pybullet's
    EGL renderer in the same process keeps its context current and renders black if a
    neighbour leaves another one current."""
    egl = _egl()
    prev = None
    if egl is not None:
        prev = (
            egl.eglGetCurrentDisplay(),
            egl.eglGetCurrentSurface(egl.EGL_DRAW),
            egl.eglGetCurrentSurface(egl.EGL_READ),
            egl.eglGetCurrentContext(),
        )
    gl.make_current()
    try:
        yield
    finally:
        if egl is not None and prev is not None and prev[3]:  # prev is only set with egl
            egl.eglMakeCurrent(*prev)


def _egl():
    """PyOpenGL's EGL module when mujoco renders through EGL, else None."""
    if getattr(getattr(mujoco, "GLContext", None), "__module__", "").startswith("mujoco.egl"):
        from OpenGL import EGL

        return EGL
    return None


class FrameRenderer:
    """An OpenGL context, MuJoCo render context and scene for one model and image size."""

    def __init__(self, model: mujoco.MjModel, width: int, height: int) -> None:
        # The offscreen buffer must hold the image; the compiled model's size is editable.
        model.vis.global_.offwidth = max(model.vis.global_.offwidth, width)
        model.vis.global_.offheight = max(model.vis.global_.offheight, height)
        self.model, self.width, self.height = model, width, height
        self._gl = mujoco.GLContext(width, height)
        with _borrowed(self._gl):
            self._ctx = mujoco.MjrContext(model, mujoco.mjtFontScale.mjFONTSCALE_100.value)
            mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN.value, self._ctx)
            self._ctx.readDepthMap = mujoco.mjtDepthMap.mjDEPTH_ZEROFAR
        self._scene = mujoco.MjvScene(model, maxgeom=max(1000, 2 * model.ngeom + 100))
        self._option = mujoco.MjvOption()  # geom groups 0-2 visible: collision pieces (3) hidden
        self._rect = mujoco.MjrRect(0, 0, width, height)
        self._rgb = np.empty((height, width, 3), np.uint8)
        self._depth = np.empty((height, width), np.float32)
        self._ids = np.empty((height, width, 3), np.uint8)

    def update(self, data: mujoco.MjData, lighting: Lighting | None) -> None:
        """Take the current geometry; call once, then render any number of cameras."""
        mujoco.mjv_updateScene(
            self.model,
            data,
            self._option,
            None,
            mujoco.MjvCamera(),
            mujoco.mjtCatBit.mjCAT_ALL.value,
            self._scene,
        )
        _apply_lighting(self._scene, lighting or DEFAULT_LIGHTING)

    def render(
        self,
        name: str,
        intr: Intrinsics,
        T_world_cam: np.ndarray,
        geom_to_object: np.ndarray,
        near: float,
        far: float,
    ) -> View:
        """One view; ``geom_to_object`` maps a geom id to an object id or -1."""
        _set_camera(self._scene, intr, T_world_cam, near, far)
        flags = self._scene.flags
        saved = flags.copy()
        with _borrowed(self._gl):
            mujoco.mjr_render(self._rect, self._scene, self._ctx)
            mujoco.mjr_readPixels(self._rgb, self._depth, self._rect, self._ctx)
            flags[mujoco.mjtRndFlag.mjRND_SEGMENT] = True
            flags[mujoco.mjtRndFlag.mjRND_IDCOLOR] = True
            try:
                mujoco.mjr_render(self._rect, self._scene, self._ctx)
                mujoco.mjr_readPixels(self._ids, None, self._rect, self._ctx)
            finally:
                np.copyto(flags, saved)
        rgb = np.flipud(self._rgb).copy()  # OpenGL rows run bottom-up
        depth = _metric_depth(np.flipud(self._depth), near, far)
        geom_ids = self._decode_ids(np.flipud(self._ids))
        seg = np.where(geom_ids >= 0, geom_to_object[np.clip(geom_ids, 0, None)], -1).astype(np.int32)
        depth[geom_ids < -1] = np.inf  # nothing there: not even the table
        return View(name, rgb, depth, seg, intr, np.array(T_world_cam, dtype=np.float64))

    def _decode_ids(self, img: np.ndarray) -> np.ndarray:
        """Geom id per pixel; -1 for non-geom things (e.g. decor), -2 where nothing was drawn."""
        segid = (
            img[..., 0].astype(np.int64)
            | (img[..., 1].astype(np.int64) << 8)
            | (img[..., 2].astype(np.int64) << 16)
        )
        n = self._scene.ngeom
        lut = np.full(n + 1, -1, np.int64)
        lut[0] = -2  # the cleared background
        for g in self._scene.geoms[:n]:
            if g.segid >= 0 and g.objtype == mujoco.mjtObj.mjOBJ_GEOM:
                lut[g.segid + 1] = g.objid
        return lut[np.clip(segid, 0, n)]

    def close(self) -> None:
        if self._gl is None:
            return
        with _borrowed(self._gl):
            self._ctx.free()
        self._gl.free()
        self._gl = None


def _set_camera(scene: mujoco.MjvScene, intr: Intrinsics, T: np.ndarray, near: float, far: float) -> None:
    """OpenCV camera (x right, y down, z forward) -> OpenGL camera (looks along -z, y up).

    The frustum at the near plane spans the image's outer pixel edges: pixel u covers
    [u - 0.5, u + 0.5] in the pixel-index convention of ``Intrinsics``."""
    left = -(intr.cx + 0.5) / intr.fx * near
    right = (intr.width - 0.5 - intr.cx) / intr.fx * near
    top = (intr.cy + 0.5) / intr.fy * near
    bottom = -(intr.height - 0.5 - intr.cy) / intr.fy * near
    for cam in scene.camera:  # both eyes identical: MuJoCo renders their average
        cam.pos[:] = T[:3, 3]
        cam.forward[:] = T[:3, 2]
        cam.up[:] = -T[:3, 1]
        cam.frustum_center = (left + right) / 2
        cam.frustum_width = (right - left) / 2  # half width, as MuJoCo stores it
        cam.frustum_bottom = bottom
        cam.frustum_top = top
        cam.frustum_near = near
        cam.frustum_far = far
        cam.orthographic = 0


def _metric_depth(buffer: np.ndarray, near: float, far: float) -> np.ndarray:
    """Reversed-Z depth buffer (1 at the near plane, 0 at the far one) -> distance along
    the optical axis; the inverse of MuJoCo's projection, in float64 for precision."""
    z = buffer.astype(np.float64)
    with np.errstate(divide="ignore"):
        d = near * far / (near + z * (far - near))
    return d.astype(np.float32)


def _apply_lighting(scene: mujoco.MjvScene, lighting: Lighting) -> None:
    """The scene's one directional light from ``lighting`` (direction is towards the light)."""
    d = -np.asarray(lighting.direction, dtype=np.float64)
    d /= np.linalg.norm(d)
    for k in range(scene.nlight):
        light = scene.lights[k]
        light.dir[:] = d
        light.pos[:] = -2.0 * d
        light.ambient[:] = lighting.ambient
        light.diffuse[:] = lighting.diffuse
        light.specular[:] = lighting.specular
