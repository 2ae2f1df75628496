"""``smartx assets fetch``: the YCB google_16k meshes of the 27 classes, from the YCB project's server."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from smartx.catalogue.fetch import (
    DEFAULT_BASE_URL,  # fetch.py imports its network modules only when it downloads
)
from smartx.core.errors import SmartxError


def assets_fetch(
    root: Annotated[
        Path | None,
        typer.Option(
            "--root",
            help="Folder for the <id>_<name>/google_16k/ tree (default: $SMARTX_YCB_ROOT, else $SMARTX_CACHE/ycb).",
        ),
    ] = None,
    base_url: Annotated[
        str,
        typer.Option(
            "--base-url",
            help="Where the <id>_<name>_google_16k.tgz archives are (default: the YCB project's download location).",
        ),
    ] = DEFAULT_BASE_URL,
    classes: Annotated[
        str | None, typer.Option("--classes", help="Comma-separated class names (default: all 27).")
    ] = None,
    sha256_file: Annotated[
        Path | None,
        typer.Option(
            "--sha256-file",
            help="sha256sum lines for the archives; each archive is then checked before it is opened.",
        ),
    ] = None,
    timeout: Annotated[float, typer.Option(help="Seconds to wait for the server, per request.")] = 60.0,
) -> None:
    """Download, verify and unpack the YCB google_16k meshes (resumable; for --ycb-root / SMARTX_YCB_ROOT)."""
    from rich.progress import BarColumn, DownloadColumn, Progress, TaskID, TextColumn, TransferSpeedColumn

    from smartx.catalogue.classes import class_by_name
    from smartx.catalogue.fetch import check_base_url, default_root, fetch_ycb, read_sha256_file
    from smartx.cli.options import console as cli_console
    from smartx.core.checks import check_output_dir

    url = check_base_url(base_url)
    root = root or default_root()
    check_output_dir(root, "--root")
    if not 0 < timeout <= 3600:
        raise SmartxError(f"--timeout must be in (0, 3600] seconds, got {timeout}")
    folders = None
    if classes is not None:
        names = [n.strip() for n in classes.split(",") if n.strip()]
        if not names:
            raise SmartxError("--classes names no class")
        try:
            folders = [class_by_name(n).folder for n in names]
        except SmartxError as e:
            raise SmartxError(f"--classes: {e}") from None
    sums = read_sha256_file(sha256_file) if sha256_file else None

    console = cli_console()
    done: list = []
    columns = (TextColumn("{task.description}"), BarColumn(), DownloadColumn(), TransferSpeedColumn())
    with Progress(*columns, console=console, transient=True) as progress:
        tasks: dict[str, TaskID] = {}

        def on_progress(folder: str, got: int, total: int | None) -> None:
            if folder not in tasks:
                tasks[folder] = progress.add_task(folder, total=total)
            progress.update(tasks[folder], completed=got, total=total)

        def on_class(result) -> None:
            done.append(result)
            if result.folder in tasks:
                progress.remove_task(tasks.pop(result.folder))
            mark = {"present": "[dim]present[/]", "fetched": "[green]fetched[/]", "failed": "[red]failed[/]"}[
                result.status
            ]  # skipped classes are not reported one by one
            console.print(
                f"{len(done):>2} {result.folder}: {mark}" + (f" ({result.detail})" if result.detail else ""),
                highlight=False,
                soft_wrap=True,
            )

        results = fetch_ycb(root, url, folders, sums, timeout, on_progress, on_class)
    failed = [r for r in results if r.status in ("failed", "skipped")]
    fetched = sum(r.status == "fetched" for r in results)
    console.print(
        f"{fetched} fetched, {len(results) - fetched - len(failed)} already present, {len(failed)} failed: {root}",
        highlight=False,
        soft_wrap=True,
    )
    if failed:  # one line: the first failure (its URL) and how many more
        more = f" (and {len(failed) - 1} more)" if len(failed) > 1 else ""
        raise SmartxError(f"{len(failed)} of {len(results)} classes not fetched: {failed[0].detail}{more}")
    console.print(
        f"use it: smartx assets check --ycb-root {root}   (or export SMARTX_YCB_ROOT={root})",
        highlight=False,
        soft_wrap=True,
    )  # pasteable: no wrapping


def register(assets_app: typer.Typer) -> None:
    assets_app.command("fetch")(assets_fetch)
