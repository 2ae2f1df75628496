"""Checks a command makes before it writes anything: output folders, the cache, seeds.

Each raises a one-line ``SmartxError`` naming the option; none creates or writes a file.
"""

from __future__ import annotations

import os
from pathlib import Path

from smartx.core.errors import SmartxError

MAX_SEED = 2**32 - 1  # numpy's SeedSequence and the episode seeds are 32-bit words


def check_output_dir(path: str | Path, option: str = "--out") -> Path:
    """``path`` is, or can be created as, a writable folder."""
    path = Path(path)
    if path.exists():
        if not path.is_dir():
            raise SmartxError(f"{option} {path} is a file, not a folder")
        if not os.access(path, os.W_OK | os.X_OK):
            raise SmartxError(f"{option} {path} is not writable")
        return path
    parent = path.parent
    while not parent.exists() and parent != parent.parent:
        parent = parent.parent
    if not parent.is_dir():
        raise SmartxError(f"{option} {path} cannot be created: {parent} is a file, not a folder")
    if not os.access(parent, os.W_OK | os.X_OK):
        raise SmartxError(f"{option} {path} cannot be created: {parent} is not writable")
    return path


def check_output_file(path: str | Path, option: str) -> Path:
    """``path`` can be written as a file (its folder exists or can be made)."""
    path = Path(path)
    if path.is_dir():
        raise SmartxError(f"{option} {path} is a folder, not a file")
    if path.exists() and not os.access(path, os.W_OK):
        raise SmartxError(f"{option} {path} is not writable")
    check_output_dir(path.parent, option)
    return path


def cache_root() -> Path:
    """smartx's cache folder: ``SMARTX_CACHE``, else the platform's user cache folder
    (platformdirs: ~/.cache/smartx on Linux, ~/Library/Caches/smartx on macOS)."""
    if os.environ.get("SMARTX_CACHE"):
        return Path(os.environ["SMARTX_CACHE"]).expanduser()
    from platformdirs import user_cache_path

    return user_cache_path("smartx", appauthor=False)


def check_cache() -> None:
    """The mesh cache (``cache_root``) is a writable folder or can be made one: backends
    write derived meshes there on first use."""
    check_output_dir(cache_root(), "SMARTX_CACHE")  # as catalogue.cache_dir


def check_seed(seed: int, option: str = "--seed") -> int:
    if not 0 <= seed <= MAX_SEED:
        raise SmartxError(f"{option} must be in 0..{MAX_SEED}, got {seed}")
    return seed
