"""Choosing MuJoCo's headless OpenGL backend before ``mujoco`` is imported.

MuJoCo (and PyOpenGL under it) read ``MUJOCO_GL`` / ``PYOPENGL_PLATFORM`` once, at their
first import, so the choice is per process: ``auto`` keeps a ``MUJOCO_GL`` the user set,
else takes EGL unless only OSMesa is installed. With neither library mujoco does not even
import, so that is an error here; a library that is present but cannot open a context
(no device, no driver) fails the first ``observe`` instead.
"""

from __future__ import annotations

import ctypes.util
import os
import sys

from smartx.core.errors import SmartxError

RENDERERS = ("egl", "osmesa")
INSTALL_HINT = {
    "egl": "install libEGL (apt-get install libegl1 libgl1-mesa-dri) and set MUJOCO_GL=egl",
    "osmesa": "install OSMesa (apt-get install libosmesa6) and set MUJOCO_GL=osmesa",
}


def _library_present(name: str) -> bool:
    return ctypes.util.find_library(name) is not None


def resolve(requested: str) -> str:
    """The GL backend this process renders with; sets the environment if mujoco is not
    imported yet, and refuses a request that contradicts an earlier import."""
    env = os.environ.get("MUJOCO_GL", "").strip().lower()
    if requested not in ("auto", *RENDERERS):
        raise SmartxError(f"unknown mujoco renderer {requested!r}; choose auto, egl or osmesa")
    if "mujoco" in sys.modules:
        current = _imported_backend()
        if requested != "auto" and requested != current:
            raise SmartxError(
                f"mujoco was already imported with the {current} OpenGL backend in this process; "
                f"set MUJOCO_GL={requested} before anything imports mujoco"
            )
        return current
    if requested == "auto":
        if env in RENDERERS:
            requested = env
        elif _library_present("OSMesa") and not _library_present("EGL"):
            requested = "osmesa"
        elif _library_present("EGL"):
            requested = "egl"
        else:
            raise SmartxError(
                f"no OpenGL library for mujoco to render with: {INSTALL_HINT['egl']}, or {INSTALL_HINT['osmesa']}"
            )
    library = {"egl": "EGL", "osmesa": "OSMesa"}[requested]
    if not _library_present(library):
        # mujoco itself fails to import (inside PyOpenGL) with a missing backend library.
        raise SmartxError(
            f"mujoco renderer {requested}: lib{library} is not installed; {INSTALL_HINT[requested]}"
        )
    os.environ["MUJOCO_GL"] = requested
    os.environ.setdefault("PYOPENGL_PLATFORM", requested)
    if os.environ["PYOPENGL_PLATFORM"] != requested:
        raise SmartxError(
            f"PYOPENGL_PLATFORM={os.environ['PYOPENGL_PLATFORM']} contradicts MUJOCO_GL={requested}; unset one"
        )
    return requested


def _imported_backend() -> str:
    """The GL backend the imported mujoco bound: egl, osmesa, glfw, or none."""
    import mujoco

    cls = getattr(mujoco, "GLContext", None)
    module = getattr(cls, "__module__", "") or ""
    for name in ("egl", "osmesa", "glfw"):
        if module.startswith(f"mujoco.{name}"):
            return name
    return "none"


def context_error(renderer: str, error: Exception) -> SmartxError:
    """The one-line error for a render context that would not open, with what to install."""
    hint = INSTALL_HINT.get(
        renderer, f"for headless rendering {INSTALL_HINT['egl']} (or osmesa) before anything imports mujoco"
    )
    return SmartxError(
        f"mujoco cannot open an OpenGL context with {renderer} ({type(error).__name__}: {error}); {hint}"
    )
