"""Reading files someone else made without letting them write or read outside their folder.

``resolve_inside`` is for a file name read from a file (a COCO ``file_name``, a manifest
entry): the name must stay under the folder it is relative to. ``safe_extract`` unpacks a
tar or zip archive only after its sha256 matches and only when every member is a plain
file or folder whose name stays inside the target: absolute names, ``..``, links and
devices are refused before anything is written, and the archive lands all at once.
"""

from __future__ import annotations

import os
import re
import shutil
import stat
import tarfile
import tempfile
import zipfile
from pathlib import Path, PureWindowsPath

from smartx.core.errors import SmartxError
from smartx.core.files import file_sha256


def _name_problem(name: object) -> str | None:
    """Why ``name`` may not be joined under a folder, or None when it may."""
    if not isinstance(name, str) or not name:
        return "is not a non-empty file name"
    if "\x00" in name:
        return "contains a NUL byte"
    # Both separators and a drive: a name made on Windows must not escape on Windows either.
    if name.startswith(("/", "\\")) or PureWindowsPath(name).drive:
        return "is an absolute path"
    if ".." in re.split(r"[\\/]", name):
        return "leaves its folder ('..')"
    return None


def resolve_inside(folder: str | Path, name: object, what: str = "file name") -> Path:
    """``folder / name``, refused with a one-line error if ``name`` is absolute, has a ``..``
    or resolves (through a symlink) outside ``folder``. ``what`` names the file and field
    in the message, e.g. ``"data/coco.json: images[3].file_name"``."""
    problem = _name_problem(name)
    root = Path(folder).resolve()
    if problem is None:
        path = (root / str(name)).resolve()
        if path == root or root not in path.parents:
            problem = f"resolves outside {root}"
        else:
            return path
    raise SmartxError(f"{what} {name!r} {problem}; refused")


def safe_extract(archive: str | Path, dest: str | Path, *, sha256: str | None) -> Path:
    """Unpack a tar (any compression) or zip ``archive`` into ``dest`` and return ``dest``.

    ``sha256`` is the digest the archive must have; it is checked before the archive is
    opened. Pass None only for an archive this machine made itself. ``dest`` must be
    missing or empty: members go to a hidden folder beside it, which becomes ``dest`` only
    when every member is out, so a refused or broken archive leaves nothing behind."""
    archive, dest = Path(archive), Path(dest)
    if not archive.is_file():
        raise SmartxError(f"archive {archive} does not exist")
    if sha256 is not None:
        actual = file_sha256(archive)
        if actual != sha256.strip().lower():
            raise SmartxError(
                f"archive {archive} has sha256 {actual}, expected {sha256.strip().lower()}; not extracting"
            )
    if dest.exists() and (not dest.is_dir() or any(dest.iterdir())):
        raise SmartxError(f"{dest} exists and is not an empty folder; not extracting {archive} over it")
    made = [p for p in (dest.parent, *dest.parent.parents) if not p.exists()]
    dest.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{dest.name}.", suffix=".partial", dir=dest.parent))
    os.chmod(tmp, 0o755)  # mkdtemp's 0o700 would become dest's mode
    try:
        if zipfile.is_zipfile(archive):
            _extract_zip(archive, tmp)
        elif tarfile.is_tarfile(archive):
            _extract_tar(archive, tmp)
        else:
            raise SmartxError(f"archive {archive} is neither a tar nor a zip file")
        if dest.exists():
            dest.rmdir()  # empty, checked above
        tmp.replace(dest)
    except BaseException as e:
        shutil.rmtree(tmp, ignore_errors=True)
        for p in made:  # the folders made for it, innermost first
            try:
                p.rmdir()
            except OSError:  # something else was put there meanwhile: keep it
                break
        if isinstance(e, Exception) and not isinstance(e, SmartxError):
            # Decoding untrusted bytes fails in many ways (a truncated download, zlib, lzma,
            # an encrypted zip, a file where a folder should be): each is one line.
            raise SmartxError(
                f"archive {archive} cannot be extracted ({type(e).__name__}: {str(e).splitlines()[0] if str(e) else ''})"
            ) from None
        raise
    return dest


def _refuse(archive: Path, member: str, why: str) -> SmartxError:
    return SmartxError(f"archive {archive}: member {member!r} {why}; not extracting")


def _check_target(archive: Path, tmp: Path, name: str, is_dir: bool) -> Path:
    """Where a member goes; the top folder itself ("./", common in tar files) is allowed."""
    if is_dir and (tmp / name).resolve() == tmp.resolve():
        return tmp.resolve()
    return resolve_inside(tmp, name, f"archive {archive}: member")


def _extract_tar(archive: Path, tmp: Path) -> None:
    with tarfile.open(archive, "r:*") as tf:
        members = tf.getmembers()
        for m in members:  # every member is checked before the first one is written
            problem = _name_problem(m.name)
            if problem:
                raise _refuse(archive, m.name, problem)
            if m.issym() or m.islnk():
                raise _refuse(archive, m.name, f"is a link (to {m.linkname!r})")
            if not (m.isfile() or m.isdir()):
                raise _refuse(archive, m.name, "is a device, fifo or other special file")
            _check_target(archive, tmp, m.name, m.isdir())
        if hasattr(tarfile, "data_filter"):  # Python >= 3.11.4: the standard library checks again
            tf.extractall(tmp, members=members, filter="data")
        else:
            tf.extractall(tmp, members=members)


def _extract_zip(archive: Path, tmp: Path) -> None:
    with zipfile.ZipFile(archive) as zf:
        infos = zf.infolist()
        for info in infos:
            problem = _name_problem(info.filename)
            if problem:
                raise _refuse(archive, info.filename, problem)
            mode = info.external_attr >> 16  # Unix mode, when the archiver recorded one
            kind = stat.S_IFMT(mode)
            if stat.S_ISLNK(mode):
                raise _refuse(archive, info.filename, "is a link")
            if kind and kind not in (stat.S_IFREG, stat.S_IFDIR):
                raise _refuse(archive, info.filename, "is a device, fifo or other special file")
            _check_target(archive, tmp, info.filename, info.is_dir())
        for info in infos:  # written by hand, not extractall: zipfile silently rewrites bad names
            target = _check_target(archive, tmp, info.filename, info.is_dir())
            if info.is_dir():
                target.mkdir(parents=True, exist_ok=True)
                continue
            target.parent.mkdir(parents=True, exist_ok=True)
            with zf.open(info) as src, open(target, "wb") as out:
                shutil.copyfileobj(src, out)
            os.chmod(target, 0o644)
