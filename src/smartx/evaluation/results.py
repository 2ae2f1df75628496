"""The results file of a sweep: one JSON line per finished episode, appended, never rewritten.

A record's ``key`` names its scene, strategy, setting and a hash of everything else that
changes the episode; its ``fingerprint`` names the sweep config it belongs to (records of
one fingerprint share a table). A crash mid-write leaves at most a torn last line, which
``heal_tail`` removes before the next append; ``SweepLock`` keeps a second writer out;
``one_per_key`` keeps one record per key however the file came to hold several.
"""

from __future__ import annotations

import errno
import fcntl
import json
import os
from pathlib import Path
from typing import Any

from smartx.core.errors import SmartxError


def read_records(path: Path) -> list[dict[str, Any]]:
    """Every complete record; a torn last line (a crash mid-write) is ignored."""
    if not path.exists():
        return []
    records = []
    for line in path.read_bytes().decode("utf-8", errors="replace").splitlines():
        try:
            rec = json.loads(line)
        except json.JSONDecodeError:
            continue
        if isinstance(rec, dict) and "key" in rec:
            records.append(rec)
    return records


def append_record(path: Path, record: dict[str, Any]) -> None:
    line = json.dumps(record, sort_keys=True) + "\n"
    with open(path, "a") as f:  # one write of a whole line, flushed to disk
        f.write(line)
        f.flush()
        os.fsync(f.fileno())


def heal_tail(path: Path) -> bool:
    """Mend a last line that has no newline (a writer died mid-line), so the next append
    starts a line of its own instead of joining the fragment: a whole record gets its
    newline, a fragment is cut. True when it changed the file."""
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
            whole = "key" in json.loads(f.read())
        except (json.JSONDecodeError, UnicodeDecodeError, TypeError):
            whole = False
        if whole:
            f.seek(0, os.SEEK_END)
            f.write(b"\n")
        else:
            f.truncate(start)
        f.flush()
        os.fsync(f.fileno())
    return True


def one_per_key(records: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """One record per key, in first-seen order: the last ``ok`` one, else the last failed
    one (a failure retried successfully counts once, as its success)."""
    best: dict[str, dict[str, Any]] = {}
    for rec in records:
        old = best.get(rec["key"])
        if old is None or rec.get("status") == "ok" or old.get("status") != "ok":
            best[rec["key"]] = rec
    return list(best.values())


def of_config(records: list[dict[str, Any]], fingerprint: str) -> list[dict[str, Any]]:
    """The records of one sweep config, one per key."""
    return one_per_key([r for r in records if r.get("fingerprint") == fingerprint])


class SweepLock:
    """An exclusive lock on the output folder for one writer; a second is refused at once.

    ``flock`` on the folder itself: nothing is written for it, and the kernel lets go when
    the process dies, however it dies (no stale lock files)."""

    def __init__(self, folder: Path) -> None:
        self.folder = Path(folder)
        self.fd: int | None = None

    def __enter__(self) -> SweepLock:
        self.fd = os.open(self.folder, os.O_RDONLY)
        try:
            fcntl.flock(self.fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError as e:
            os.close(self.fd)
            self.fd = None
            if e.errno in (errno.EWOULDBLOCK, errno.EAGAIN):
                raise SmartxError(
                    f"another smartx evaluate is writing to {self.folder}; wait for it to finish or use another --out"
                ) from None
            raise
        return self

    def __exit__(self, *exc: object) -> None:
        if self.fd is not None:
            os.close(self.fd)  # closing releases the lock
            self.fd = None
