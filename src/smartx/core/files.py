"""Files smartx writes (whole or not at all) and the digest it checks them by.

Every file goes through ``write_atomic``: the bytes are made in memory first, then written to
a new file of a random name in the target's folder, opened with ``O_EXCL`` (so a link planted
at that name is never followed) and renamed over the target. ``append_line`` and
``heal_tail`` are the appended JSON-lines files' (``results.jsonl``, ``log.jsonl``).
"""

from __future__ import annotations

import errno
import hashlib
import json
import os
import secrets
from collections.abc import Callable
from pathlib import Path
from typing import Any

from smartx.core.errors import SmartxError

# The environment ran out of room: the user's to fix, not a bug (the CLI exits 1 with this).
DISK_FULL = (errno.ENOSPC, errno.EDQUOT, errno.EROFS)


class DiskFull(SmartxError):
    """No space (or quota, or a read-only disk) writing a file; what was written before is whole."""

    def __init__(self, path: str | Path, e: OSError) -> None:
        why = "read-only file system" if e.errno == errno.EROFS else "no space left on device"
        super().__init__(f"{why} writing {path}")


def disk_full(e: OSError, path: str | Path) -> OSError | DiskFull:
    """``e`` as a ``DiskFull`` naming ``path`` when it says the disk is full, else ``e``."""
    return DiskFull(path, e) if e.errno in DISK_FULL else e


def write_atomic(path: str | Path, data: str | bytes) -> None:
    """Write ``data`` (text is UTF-8) via a temporary file and rename: a crash never leaves
    half a file. The file gets the mode ``open`` would give it (0o666 less the umask), not
    mkstemp's 0o600."""
    path = Path(path)
    blob = data.encode() if isinstance(data, str) else data
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.parent / f".{path.name}.{secrets.token_hex(8)}.tmp"
    try:
        # O_EXCL | O_NOFOLLOW: a name someone planted (a link) is refused, never written through
        fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_NOFOLLOW, 0o666)
        try:
            with os.fdopen(fd, "wb") as f:
                f.write(blob)
            os.replace(tmp, path)
        except BaseException:
            tmp.unlink(missing_ok=True)
            raise
    except OSError as e:
        raise disk_full(e, path) from None


def png_bytes(image: Any) -> bytes:
    """An RGB (H, W, 3) or single-channel (H, W) array as PNG bytes (OpenCV's encoder)."""
    import cv2
    import numpy as np

    img = image[..., ::-1] if image.ndim == 3 else image  # cv2 encodes BGR
    ok, buf = cv2.imencode(".png", np.ascontiguousarray(img))
    if not ok:
        raise SmartxError(f"cannot encode a {image.dtype} image of shape {image.shape} as PNG")
    return buf.tobytes()


def write_png(path: str | Path, image: Any) -> None:
    write_atomic(path, png_bytes(image))


def write_figure(path: str | Path, fig: Any, dpi: int) -> Path:
    """A matplotlib figure as a PNG, rendered in memory; the figure is closed."""
    import io

    import matplotlib.pyplot as plt

    buf = io.BytesIO()
    try:
        fig.savefig(buf, format="png", dpi=dpi)
    finally:
        plt.close(fig)
    write_atomic(path, buf.getvalue())
    return Path(path)


def append_line(path: str | Path, line: str) -> None:
    """Append one whole line (``line`` has no newline), flushed to disk."""
    try:
        fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_APPEND | os.O_NOFOLLOW, 0o666)
        with os.fdopen(fd, "w") as f:  # one write of a whole line, never through a link
            f.write(line + "\n")
            f.flush()
            os.fsync(f.fileno())
    except OSError as e:
        raise disk_full(e, path) from None


def heal_tail(path: str | Path, whole: Callable[[Any], bool] = lambda rec: isinstance(rec, dict)) -> bool:
    """Mend a last line that has no newline (a writer died mid-line), so the next append
    starts a line of its own instead of joining the fragment: a line that parses as JSON and
    is ``whole`` gets its newline, a fragment is cut. True when it changed the file."""
    path = Path(path)
    if not path.exists():
        return False
    with open(path, "rb+") as f:
        size = f.seek(0, os.SEEK_END)
        if size == 0:
            return False
        f.seek(size - 1)
        if f.read(1) == b"\n":
            return False
        # the start of the torn line: after the last newline, read backwards in blocks
        end, start = size, 0
        while end > 0:
            begin = max(0, end - 65536)
            f.seek(begin)
            cut = f.read(end - begin).rfind(b"\n")
            if cut >= 0:
                start = begin + cut + 1
                break
            end = begin
        f.seek(start)
        try:
            ok = whole(json.loads(f.read()))
        except (ValueError, UnicodeDecodeError, TypeError, RecursionError):
            ok = False
        if ok:
            f.seek(0, os.SEEK_END)
            f.write(b"\n")
        else:
            f.truncate(start)
        f.flush()
        os.fsync(f.fileno())
    return True


def file_sha256(path: str | Path) -> str:
    """The hex sha256 of a file's bytes, read in 1 MiB blocks (archives can be large)."""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()
