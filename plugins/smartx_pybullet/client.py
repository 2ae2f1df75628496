"""Importing pybullet and opening physics clients without its chatter on stdout.

pybullet's C code prints its build time on import, EGL driver details when the renderer
plugin loads and warnings when a URDF lacks inertia. The CLI's output must stay clean,
so these calls run with file descriptors 1 and 2 pointed at /dev/null.
"""

from __future__ import annotations

import ctypes
import importlib
import os
import sys
from collections.abc import Iterator
from contextlib import contextmanager

_libc = ctypes.CDLL(None)


@contextmanager
def quiet() -> Iterator[None]:
    """Silence C-level stdout/stderr (flushing C buffers so nothing leaks out later)."""
    sys.stdout.flush()
    sys.stderr.flush()
    saved = [os.dup(1), os.dup(2)]
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 1)
        os.dup2(devnull, 2)
        yield
    finally:
        _libc.fflush(None)  # text still in C's buffers goes to /dev/null, not the terminal
        os.dup2(saved[0], 1)
        os.dup2(saved[1], 2)
        for fd in (*saved, devnull):
            os.close(fd)


def pybullet():
    """The pybullet module, imported quietly."""
    module = sys.modules.get("pybullet")
    if module is None:
        with quiet():
            module = importlib.import_module("pybullet")
    return module


def connect() -> int:
    """A fresh headless physics client; never the global default client."""
    p = pybullet()
    with quiet():
        cid = p.connect(p.DIRECT)
    if cid < 0:
        from smartx.core.errors import SmartxError

        raise SmartxError("pybullet could not open a physics client (p.DIRECT)")
    return cid
