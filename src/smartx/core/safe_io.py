"""Reading files someone else made without letting them write or read outside their folder.

``resolve_inside`` is for a file name read from a file (a COCO ``file_name``, a manifest
entry): the name must stay under the folder it is relative to. ``safe_extract`` unpacks a
tar or zip archive only after its sha256 matches and only when every member is a plain
file or folder whose name stays inside the target: absolute names, ``..``, links and
devices are refused before anything is written, and the archive lands all at once.
``extract_listed`` unpacks only the members a manifest names, each within its size.
``read_json`` / ``loads_json`` are the one JSON reader of files someone else made: bytes
that are not UTF-8, numbers Python refuses to parse, nesting that exhausts the stack and
a wrong top-level type are each one line naming the file. ``image_size`` reads a PNG's or
an NPY's header, so an image's size is checked before a byte of it is decoded.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import stat
import tarfile
import tempfile
import zipfile
from pathlib import Path, PureWindowsPath
from typing import Any

from smartx.core.errors import SmartxError
from smartx.core.files import file_sha256

MAX_JSON_BYTES = 64 << 20  # more than any file smartx writes (a 20,000-image COCO file is ~40 MB)
MAX_MEMBER_BYTES = 8 << 30  # an unlisted archive's member: a bomb stops here, not at a full disk
_KINDS = {dict: "a JSON object", list: "a JSON list"}


def regular_file(path: str | Path, what: str) -> Path:
    """``path`` if it is a regular file; a one-line error saying what it is instead."""
    path = Path(path)
    if not path.exists():
        raise SmartxError(f"{what} {path} does not exist")
    if not path.is_file():
        kind = "a folder" if path.is_dir() else "not a regular file (a FIFO, device or socket)"
        raise SmartxError(f"{what} {path} is {kind}")
    return path


def loads_json(data: str | bytes, source: str, expect: type | None = dict) -> Any:
    """Parse untrusted JSON; every way it can fail is one ``SmartxError`` naming ``source``."""
    try:
        text = data.decode("utf-8") if isinstance(data, bytes) else data
        value = json.loads(text)
    except UnicodeDecodeError:
        raise SmartxError(f"{source}: not UTF-8 text") from None
    except json.JSONDecodeError as e:
        raise SmartxError(f"{source}: not valid JSON ({e.msg} at line {e.lineno})") from None
    except ValueError as e:  # an integer of more digits than Python converts (4,300)
        raise SmartxError(f"{source}: a number too large to read ({str(e).split(';')[0]})") from None
    except RecursionError:
        raise SmartxError(f"{source}: JSON nested too deeply") from None
    if expect is not None and not isinstance(value, expect):
        raise SmartxError(
            f"{source}: expected {_KINDS.get(expect, expect.__name__)}, got {_json_kind(value)}"
        )
    return value


def read_option_file(path: str | Path, names, command: str) -> tuple[dict[str, Any], str]:
    """A TOML file of a command's options (``names``; dashes or underscores): each key's
    value under its option's name, and the file's text. Every way the file can be wrong is
    one ``SmartxError`` naming it (and the key)."""
    import tomllib

    path = regular_file(path, "--config")  # a FIFO would block the read
    try:
        text = path.read_bytes().decode("utf-8")
        raw = tomllib.loads(text)
    except OSError as e:
        raise SmartxError(f"--config {path}: {e.strerror or e}") from None
    except UnicodeDecodeError:
        raise SmartxError(f"--config {path}: not UTF-8 text") from None
    except tomllib.TOMLDecodeError as e:
        raise SmartxError(f"--config {path}: not TOML: {e}") from None
    except (ValueError, RecursionError) as e:  # a number of more digits than Python converts, deep nesting
        raise SmartxError(f"--config {path}: not TOML smartx can read ({type(e).__name__})") from None
    values: dict[str, Any] = {}
    for key, value in raw.items():
        name = key.replace("-", "_")
        if name not in names:
            raise SmartxError(
                f"{path}: unknown key {key!r}; the keys are {command}'s options: {', '.join(names)}"
            )
        if name in values:
            raise SmartxError(f"{path}: key {key!r} is given twice (with dashes and with underscores)")
        values[name] = value
    return values, text


def _json_kind(value: Any) -> str:
    for kind, name in ((dict, "an object"), (list, "a list"), (str, "a string"), (bool, "true/false")):
        if isinstance(value, kind):
            return name
    return "null" if value is None else "a number"


def read_json(
    path: str | Path, what: str = "file", expect: type | None = dict, max_bytes: int = MAX_JSON_BYTES
) -> Any:
    """``loads_json`` of a file, which must be a regular file of at most ``max_bytes``."""
    path = regular_file(path, what)
    try:
        size = path.stat().st_size
        if size > max_bytes:
            raise SmartxError(f"{path}: {size} bytes is too large for a {what} (at most {max_bytes})")
        data = path.read_bytes()
    except OSError as e:
        raise SmartxError(f"{path}: cannot be read ({e.strerror})") from None
    return loads_json(data, str(path), expect)


def fits(value: Any, hint: Any) -> bool:
    """Whether a JSON value has the type a dataclass field is annotated with (int, float,
    str, bool, None, Any, unions, list[...] and dict[...] of them)."""
    import types
    import typing

    origin, args = typing.get_origin(hint), typing.get_args(hint)
    if hint is Any:
        return True
    if origin in (typing.Union, types.UnionType):
        return any(fits(value, a) for a in args)
    if hint is type(None):
        return value is None
    if hint in (int, float):  # JSON has one kind of number; bool is not one
        kinds = (int,) if hint is int else (int, float)
        return isinstance(value, kinds) and not isinstance(value, bool)
    if origin is list or hint is list:
        return (
            isinstance(value, list) and all(fits(v, args[0]) for v in value)
            if args
            else isinstance(value, list)
        )
    if origin is dict or hint is dict:
        if not isinstance(value, dict):
            return False
        return not args or all(fits(k, args[0]) and fits(v, args[1]) for k, v in value.items())
    return isinstance(value, hint)


def check_fields(data: dict, kind: type, source: str, required: tuple[str, ...] = ()) -> None:
    """``data``'s values for ``kind``'s fields have their annotated types; ``required`` are there."""
    import typing

    missing = [k for k in required if k not in data]
    if missing:
        raise SmartxError(f"{source}: no {', '.join(repr(k) for k in missing)}")
    for name, hint in typing.get_type_hints(kind).items():
        if name in data and not fits(data[name], hint):
            shown = repr(data[name])
            shown = shown if len(shown) <= 40 else shown[:37] + "..."
            raise SmartxError(f"{source}: {name}: expected {_hint_name(hint)}, got {shown}")


def _hint_name(hint: Any) -> str:
    return getattr(hint, "__name__", None) or str(hint).replace("typing.", "")


def json_field(path) -> str:
    """A JSON Schema error's path as a field name: ``objects[3].position``."""
    out = ""
    for part in path:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out or "(top level)"


def read_json_lines(path: str | Path, what: str = "file") -> list[tuple[int, Any]]:
    """(line number, value) of every line of a JSON-lines file that parses as an object; a
    torn or damaged line (a writer killed mid-line, a bad byte) is skipped, not fatal."""
    path = Path(path)
    if not path.exists():
        return []
    regular_file(path, what)
    rows = []
    for number, line in enumerate(path.read_bytes().decode("utf-8", errors="replace").splitlines(), 1):
        if not line.strip():
            continue
        try:
            value = loads_json(line, f"{path} line {number}")
        except SmartxError:
            continue
        rows.append((number, value))
    return rows


def image_size(data: bytes, source: str) -> tuple[int, int]:
    """(width, height) from a PNG's IHDR or an NPY's header, before anything is decoded."""
    import struct

    if data[:8] == b"\x89PNG\r\n\x1a\n" and data[12:16] == b"IHDR" and len(data) >= 24:
        width, height = struct.unpack(">II", data[16:24])
        return width, height
    if data[:6] == b"\x93NUMPY":
        import io

        import numpy as np

        f = io.BytesIO(data)
        try:
            major, _ = np.lib.format.read_magic(f)
            read = np.lib.format.read_array_header_1_0 if major == 1 else np.lib.format.read_array_header_2_0
            shape = read(f)[0]
        except (ValueError, SyntaxError, OSError, TypeError) as e:
            raise SmartxError(f"{source}: not a numpy array file ({str(e).splitlines()[0][:120]})") from None
        if len(shape) != 2:
            raise SmartxError(f"{source}: expected a 2-D array, got shape {shape}")
        return shape[1], shape[0]
    raise SmartxError(f"{source}: not a PNG or NPY file")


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


def safe_extract(
    archive: str | Path, dest: str | Path, *, sha256: str | None, only: dict[str, int] | None = None
) -> Path:
    """Unpack a tar (any compression) or zip ``archive`` into ``dest`` and return ``dest``.

    ``sha256`` is the digest the archive must have; it is checked before the archive is
    opened. Pass None only for an archive this machine made itself. ``only`` (member name ->
    its size in bytes) unpacks those members alone, each a plain file of at most its size
    (counted as it is unpacked, not as the archive claims); the others are never written.
    ``dest`` must be missing or empty: members go to a hidden folder beside it, which
    becomes ``dest`` only when every member is out, so a refused or broken archive leaves
    nothing behind."""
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
            _extract_zip(archive, tmp, only)
        elif tarfile.is_tarfile(archive):
            _extract_tar(archive, tmp, only)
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


def _copy_capped(archive: Path, name: str, src, target: Path, cap: int) -> None:
    """Copy a member's bytes, refusing it the moment it passes ``cap``."""
    got = 0
    with open(target, "wb") as out:
        for block in iter(lambda: src.read(1 << 20), b""):
            got += len(block)
            if got > cap:
                raise _refuse(archive, name, f"is larger than the {cap} bytes listed for it")
            out.write(block)
    os.chmod(target, 0o644)


def _listed(archive: Path, only: dict[str, int], names: list[str]) -> None:
    """Every listed member is there once."""
    missing = sorted(set(only) - set(names))
    if missing:
        raise SmartxError(f"archive {archive}: has no member {missing[0]!r}; not extracting")
    twice = sorted({n for n in names if n in only and names.count(n) > 1})
    if twice:
        raise _refuse(archive, twice[0], "appears twice")


def _extract_tar(archive: Path, tmp: Path, only: dict[str, int] | None = None) -> None:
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
        if only is not None:
            _listed(archive, only, [m.name for m in members])
            for m in members:
                if m.name in only:
                    if not m.isfile():
                        raise _refuse(archive, m.name, "is not a plain file")
                    target = _check_target(archive, tmp, m.name, False)
                    target.parent.mkdir(parents=True, exist_ok=True)
                    src = tf.extractfile(m)
                    assert src is not None  # a plain file
                    _copy_capped(archive, m.name, src, target, only[m.name])
            return
        if hasattr(tarfile, "data_filter"):  # Python >= 3.11.4: the standard library checks again
            tf.extractall(tmp, members=members, filter="data")
        else:
            tf.extractall(tmp, members=members)


def _extract_zip(archive: Path, tmp: Path, only: dict[str, int] | None = None) -> None:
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
        if only is not None:
            _listed(archive, only, [i.filename for i in infos])
        for info in infos:  # written by hand, not extractall: zipfile silently rewrites bad names
            if only is not None and info.filename not in only:
                continue
            target = _check_target(archive, tmp, info.filename, info.is_dir())
            if info.is_dir():
                if only is not None:
                    raise _refuse(archive, info.filename, "is not a plain file")
                target.mkdir(parents=True, exist_ok=True)
                continue
            target.parent.mkdir(parents=True, exist_ok=True)
            cap = only[info.filename] if only is not None else MAX_MEMBER_BYTES
            with zf.open(info) as src:
                _copy_capped(archive, info.filename, src, target, cap)
