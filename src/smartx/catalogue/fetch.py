"""Download the YCB ``google_16k`` meshes of the 27 classes into the layout ``--ycb-root`` reads.

For each class: skip it when its files are already there and match the subset manifest's
``sources`` checksums; else download ``<id>_<name>_google_16k.tgz`` to a ``.part`` file
(continued with an HTTP Range request when a previous run was cut off and the server
allows it), check the archive's sha256 when one is known (``--sha256-file``), unpack it
with ``safe_io.safe_extract`` into a staging folder (only the files the manifest lists, each
at most its listed size), verify them by their sha256, and only then move the class folder
into the root. A class that fails leaves nothing in the root; the others go on.
"""

from __future__ import annotations

import os
import re
import shutil
import urllib.parse
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from smartx.core.errors import SmartxError

# The YCB project's published download location: the YCB benchmarks site
# (https://www.ycbbenchmarks.com/, "Object models") points to this S3 website, and the
# project's download script (ycb-tools, scripts/download_ycb_dataset.py) fetches
# <base>/google/<id>_<name>_google_16k.tgz from http://ycb-benchmarks.s3-website-us-east-1.amazonaws.com/data/.
DEFAULT_BASE_URL = "http://ycb-benchmarks.s3-website-us-east-1.amazonaws.com/data/google/"
STAGING = ".fetch"  # inside the root: downloads (.part) and unpacked archives before they are verified
CHUNK = 1 << 16
MAX_ARCHIVE_BYTES = 2 << 30  # a google_16k archive is ~10-40 MB; refuse a server that sends gigabytes
USER_AGENT = "smartx-assets-fetch"

Progress = Callable[[str, int, int | None], None]  # (class folder, bytes so far, total or None)


class Unreachable(SmartxError):
    """The server did not answer: the classes after this one are not tried."""


@dataclass(frozen=True)
class ClassResult:
    folder: str
    status: str  # present | fetched | failed | skipped (not tried: the server did not answer)
    detail: str = ""


def archive_name(folder: str) -> str:
    return f"{folder}_google_16k.tgz"


def default_root() -> Path:
    """``SMARTX_YCB_ROOT`` if set (what ``--ycb-root`` falls back to), else ``$SMARTX_CACHE/ycb``."""
    if os.environ.get("SMARTX_YCB_ROOT"):
        return Path(os.environ["SMARTX_YCB_ROOT"]).expanduser()
    from smartx.core.checks import cache_root

    return cache_root() / "ycb"


def check_base_url(url: str) -> str:
    parts = urllib.parse.urlsplit(url)
    if parts.scheme not in ("http", "https") or not parts.netloc:
        raise SmartxError(f"--base-url must be an http:// or https:// address, got {url!r}")
    return url if url.endswith("/") else url + "/"


def read_sha256_file(path: Path) -> dict[str, str]:
    """``sha256sum`` lines (``<hex>  <archive name>``) -> {archive name: hex}."""
    from smartx.core.safe_io import regular_file

    regular_file(path, "--sha256-file")
    sums = {}
    for n, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        m = re.fullmatch(r"([0-9a-fA-F]{64})\s+\*?(\S+)", line)
        if not m:
            raise SmartxError(f"--sha256-file {path}: line {n} is not '<sha256>  <file name>'")
        sums[m.group(2).rsplit("/", 1)[-1]] = m.group(1).lower()
    return sums


def expected_files(folder: str) -> dict[str, dict]:
    """The manifest's raw-file checksums and sizes of one class, keyed ``<folder>/google_16k/<file>``."""
    from smartx.catalogue.classes import SUBSET
    from smartx.catalogue.ycb_subset import RAW_FILES, read_manifest

    manifest = read_manifest(SUBSET)
    sources, sizes = manifest.get("sources", {}), manifest.get("source_bytes", {})
    names = [f"{folder}/google_16k/{n}" for n in RAW_FILES]
    return {n: {"sha256": sources[n], "bytes": sizes[n]} for n in names if n in sources}


def damage(root: Path, folder: str) -> list:
    from smartx.catalogue.ycb_subset import verify_files

    return verify_files(root, expected_files(folder))


def fetch_ycb(
    root: Path,
    base_url: str = DEFAULT_BASE_URL,
    folders: list[str] | None = None,
    sha256s: dict[str, str] | None = None,
    timeout: float = 60.0,
    on_progress: Progress | None = None,
    on_class: Callable[[ClassResult], None] | None = None,
) -> list[ClassResult]:
    """Fetch every class in ``folders`` (default: all 27) into ``root``; returns one
    result per class. Failures are results, not exceptions, so one bad archive does not
    stop the rest; the caller decides the exit code."""
    from smartx.catalogue.classes import classes

    base_url = check_base_url(base_url)
    folders = folders or [c.folder for c in classes()]
    made = [p for p in (root, *root.parents) if not p.exists()]  # removed again if nothing comes
    root.mkdir(parents=True, exist_ok=True)
    staging = root / STAGING
    results: list[ClassResult] = []
    for i, folder in enumerate(folders):
        if not damage(root, folder):
            result = ClassResult(folder, "present")
        else:
            try:
                _fetch_class(root, staging, folder, base_url, (sha256s or {}), timeout, on_progress)
                result = ClassResult(folder, "fetched")
            except Unreachable as e:
                results.append(ClassResult(folder, "failed", str(e)))
                if on_class:
                    on_class(results[-1])
                results += [
                    ClassResult(f, "skipped", "not tried: the server did not answer")
                    for f in folders[i + 1 :]
                ]
                break
            except SmartxError as e:
                result = ClassResult(folder, "failed", str(e))
        results.append(result)
        if on_class:
            on_class(result)
    if staging.is_dir() and not any(staging.iterdir()):
        staging.rmdir()
    for path in made:  # the folders this run made, innermost first, if they stayed empty
        if path.is_dir() and not any(path.iterdir()):
            path.rmdir()
    return results


def _fetch_class(
    root: Path,
    staging: Path,
    folder: str,
    base_url: str,
    sha256s: dict[str, str],
    timeout: float,
    on_progress: Progress | None,
) -> None:
    from smartx.core.safe_io import safe_extract

    name = archive_name(folder)
    if sha256s and name not in sha256s:
        raise SmartxError(f"{name}: not listed in --sha256-file")
    staging.mkdir(parents=True, exist_ok=True)
    part = staging / f"{name}.part"
    archive = staging / name
    if not archive.is_file():
        download(
            base_url + urllib.parse.quote(name),
            part,
            timeout,
            lambda got, total: on_progress and on_progress(folder, got, total),
        )
        part.replace(archive)
    unpacked = staging / f"{folder}.unpacked"
    shutil.rmtree(unpacked, ignore_errors=True)  # a previous run's, killed half-way
    try:
        # The real server publishes no archive checksums: without --sha256-file the archive is
        # opened unchecked (safe_extract still refuses links, '..', absolute names), only the
        # files the manifest lists come out, none larger than its size, and each is verified
        # by its sha256 below before anything reaches the root. The checksums are what make a
        # plain-http source safe.
        listed = {rel: entry["bytes"] for rel, entry in expected_files(folder).items()}
        safe_extract(archive, unpacked, sha256=sha256s.get(name), only=listed)
        bad = damage(unpacked, folder)
        if bad:
            d = bad[0]
            what = (
                "missing"
                if d.problem == "missing"
                else f"not the published file (its {d.problem} differs from the manifest)"
            )
            raise SmartxError(f"{name}: {d.path} is {what}; not installed")
        _install(unpacked / folder, root / folder)
    except SmartxError:
        archive.unlink(missing_ok=True)  # a bad download: fetched afresh next time
        raise
    finally:
        shutil.rmtree(unpacked, ignore_errors=True)
    archive.unlink(missing_ok=True)


def _install(src: Path, dest: Path) -> None:
    """Replace ``dest`` (an incomplete or damaged copy, if any) by ``src`` with renames."""
    old = dest.with_name(f".{dest.name}.old")
    shutil.rmtree(old, ignore_errors=True)
    if dest.exists():
        dest.replace(old)
    src.replace(dest)
    shutil.rmtree(old, ignore_errors=True)


def download(
    url: str, part: Path, timeout: float, on_progress: Callable[[int, int | None], None] | None = None
) -> None:
    """GET ``url`` into ``part``, continuing a partial file with a Range request; a server
    that ignores Range sends the whole file again, which then replaces the partial one."""
    import http.client
    import urllib.error
    import urllib.request

    have = part.stat().st_size if part.is_file() else 0
    request = urllib.request.Request(
        url, headers={"User-Agent": USER_AGENT, **({"Range": f"bytes={have}-"} if have else {})}
    )
    try:
        response = urllib.request.urlopen(request, timeout=timeout)
    except urllib.error.HTTPError as e:
        if e.code == 416 and have:  # nothing after what we have: the partial file was complete, or wrong
            part.unlink()
            return download(url, part, timeout, on_progress)
        raise SmartxError(f"GET {url}: HTTP {e.code} {e.reason}") from None
    except (OSError, http.client.HTTPException) as e:  # URLError is an OSError
        reason = getattr(e, "reason", e)
        raise Unreachable(f"GET {url}: cannot connect ({reason})") from None
    with response:
        resumed = response.status == 206
        if have and not resumed:
            have = 0  # the server sent everything: start over
        length = response.headers.get("Content-Length")
        total = have + int(length) if length and length.isdigit() else None
        if total is not None and total > MAX_ARCHIVE_BYTES:
            raise SmartxError(
                f"GET {url}: {total} bytes is more than a google_16k archive ({MAX_ARCHIVE_BYTES})"
            )
        got = have
        try:
            flags = os.O_WRONLY | os.O_CREAT | os.O_NOFOLLOW | (os.O_APPEND if resumed else os.O_TRUNC)
            with os.fdopen(os.open(part, flags, 0o644), "wb") as f:  # a link planted there is refused
                while True:
                    block = response.read(CHUNK)
                    if not block:
                        break
                    f.write(block)
                    got += len(block)
                    if got > MAX_ARCHIVE_BYTES:
                        raise SmartxError(f"GET {url}: more than {MAX_ARCHIVE_BYTES} bytes; stopped")
                    if on_progress:
                        on_progress(got, total)
        except (
            OSError,
            http.client.HTTPException,
        ) as e:  # the connection dropped: keep the part for next time
            raise SmartxError(
                f"GET {url}: cut off after {got} bytes ({type(e).__name__}); run again to continue"
            ) from None
    if total is not None and got < total:
        raise SmartxError(f"GET {url}: cut off after {got} of {total} bytes; run again to continue")
