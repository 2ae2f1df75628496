"""Rendering a camera rig with pybullet: renderer choice, GL matrices, metric depth, ids.

Renderers: ``egl`` is pybullet's eglRenderer plugin (hardware OpenGL through EGL; Mesa's
llvmpipe works headless), ``tiny`` its software TinyRenderer, ``auto`` EGL when the
plugin loads, else tiny.

Lighting, as measured with pybullet 3.2.7 (mean image change when each is varied):
- TinyRenderer honours ``lightDirection`` and the ambient/diffuse/specular coefficients.
- The EGL plugin honours ``lightDirection`` only: ambient, diffuse and specular (like
  ``lightColor``, ``lightDistance`` and ``shadow``) change nothing, so only
  ``Lighting.direction`` varies its images. It draws soft shadows of its own.
"""

from __future__ import annotations

import importlib.util
from dataclasses import dataclass

import numpy as np

from smartx.core.errors import SmartxError
from smartx.sim.scene import Intrinsics, Lighting, View

from .client import pybullet, quiet

RENDERERS = ("auto", "egl", "tiny")
# The eglRenderer plugin breaks when a second physics client loads it: the first client's
# images come out wrong from then on, even after the second closes (measured, pybullet
# 3.2.7). So one scene per process holds EGL; "auto" gives the others TinyRenderer.
_egl_holder: list[int] = []  # the client id that has the plugin loaded, if any
EGL_WARM_UP = 2  # throwaway images after the plugin loads (see open_renderer)
# OpenCV camera (x right, y down, z forward) -> OpenGL camera (x right, y up, z backward).
CV_TO_GL = np.diag([1.0, -1.0, -1.0, 1.0])


@dataclass(frozen=True)
class Renderer:
    name: str  # egl | tiny
    flag: int  # pybullet's ER_* constant
    plugin: int  # eglRenderer plugin id, -1 for tiny


def open_renderer(cid: int, requested: str) -> Renderer:
    p = pybullet()
    if requested not in RENDERERS:
        raise SmartxError(f"unknown pybullet renderer {requested!r}; choose from {', '.join(RENDERERS)}")
    if requested == "egl" and _egl_holder:
        raise SmartxError(
            "pybullet's EGL renderer serves one open scene per process and another scene holds it; close that one or use --renderer tiny"
        )
    if requested in ("auto", "egl") and not _egl_holder:
        plugin = _load_egl(cid)
        if plugin >= 0:
            _egl_holder.append(cid)
            # The plugin's first two images after it loads come out different from every
            # later one of the same scene (measured: 20,000 pixels of a 640x480 view, up to
            # 112 levels), so a process's first observation differed from the same one
            # later. Two throwaway images make every observation the same.
            with quiet():  # the plugin makes its GL context on the first image: "ven = Mesa/X.org" on fd 1
                for _ in range(EGL_WARM_UP):
                    p.getCameraImage(8, 8, renderer=p.ER_BULLET_HARDWARE_OPENGL, physicsClientId=cid)
            return Renderer("egl", p.ER_BULLET_HARDWARE_OPENGL, plugin)
        if requested == "egl":
            raise SmartxError(
                "pybullet's EGL renderer did not load: install an EGL driver (e.g. apt install libegl1 libgl1-mesa-dri) "
                "or use --renderer tiny"
            )
    return Renderer("tiny", p.ER_TINY_RENDERER, -1)


def _load_egl(cid: int) -> int:
    spec = importlib.util.find_spec("eglRenderer")  # ships inside the pybullet wheel
    if spec is None or not spec.origin:
        return -1
    with quiet():
        return pybullet().loadPlugin(spec.origin, "_eglRendererPlugin", physicsClientId=cid)


def close_renderer(cid: int, renderer: Renderer) -> None:
    if renderer.plugin >= 0:
        with quiet():
            pybullet().unloadPlugin(renderer.plugin, physicsClientId=cid)
        _egl_holder.remove(cid)


def gl_projection(intr: Intrinsics, near: float, far: float) -> list[float]:
    """Column-major GL projection for pinhole intrinsics (pixel-index convention).

    The principal-point terms vanish for the rig's cx = (W-1)/2, cy = (H-1)/2 (a
    symmetric frustum) and keep other intrinsics exact.
    """
    w, h = intr.width, intr.height
    P = np.zeros((4, 4))
    P[0, 0] = 2 * intr.fx / w
    P[0, 2] = 1 - 2 * (intr.cx + 0.5) / w
    P[1, 1] = 2 * intr.fy / h
    P[1, 2] = 2 * (intr.cy + 0.5) / h - 1
    P[2, 2] = -(far + near) / (far - near)
    P[2, 3] = -2 * far * near / (far - near)
    P[3, 2] = -1
    return P.T.reshape(-1).tolist()


def gl_view(T_world_cam: np.ndarray) -> list[float]:
    """Column-major GL view matrix (world -> GL camera) of an OpenCV world-from-camera pose."""
    V = CV_TO_GL @ np.linalg.inv(T_world_cam)
    return V.T.reshape(-1).tolist()


def linear_depth(buffer: np.ndarray, near: float, far: float) -> np.ndarray:
    """Metric z along the optical axis from a [0, 1] GL depth buffer; inf where nothing."""
    d = np.asarray(buffer, dtype=np.float32)
    with np.errstate(divide="ignore"):
        z = np.float32(far * near) / (np.float32(far) - np.float32(far - near) * d)
    z[d >= np.float32(1.0 - 1e-7)] = np.inf  # the far plane: no surface there
    return z


def render_view(
    cid: int, renderer: Renderer, camera, near: float, far: float, lighting: Lighting, ids: np.ndarray
) -> View:
    """One camera's View. ``ids[uid + 1]`` is the object id of body ``uid`` (-1: not an
    object), ``ids[0]`` = -1 for the background, for every body uid in the client."""
    p = pybullet()
    intr = camera.intrinsics
    h, w = intr.height, intr.width
    _, _, rgba, depth_buffer, seg = p.getCameraImage(
        w,
        h,
        viewMatrix=gl_view(camera.T_world_cam),
        projectionMatrix=gl_projection(intr, near, far),
        lightDirection=list(lighting.direction),
        lightAmbientCoeff=lighting.ambient,
        lightDiffuseCoeff=lighting.diffuse,
        lightSpecularCoeff=lighting.specular,
        renderer=renderer.flag,
        physicsClientId=cid,
    )
    rgb = np.asarray(rgba, dtype=np.uint8).reshape(h, w, 4)[:, :, :3]
    seg = np.asarray(seg, dtype=np.int32).reshape(h, w)
    return View(
        name=camera.name,
        rgb=np.ascontiguousarray(rgb),
        depth=linear_depth(np.reshape(depth_buffer, (h, w)), near, far),
        seg=ids.take(seg + 1),
        intrinsics=intr,
        T_world_cam=np.array(camera.T_world_cam, dtype=np.float64, copy=True),
    )
