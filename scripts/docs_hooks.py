"""mkdocs hook (mkdocs.yml, ``hooks``): the CLI reference is generated from the Typer app each
time the site is built, by Typer's own Markdown generator, so it lists what ``smartx`` takes."""

from __future__ import annotations

from typing import Any

CLI_MARKER = "<!-- the smartx command line, generated -->"


def cli_markdown() -> str:
    """Every ``smartx`` command with its options, as Markdown (``typer utils docs``)."""
    import typer
    from typer.cli import get_docs_for_click

    from smartx.cli.main import app

    command = typer.main.get_command(app)
    return get_docs_for_click(obj=command, ctx=typer.Context(command), indent=1, name="smartx").strip() + "\n"


def on_page_markdown(markdown: str, **_: Any) -> str:
    return markdown.replace(CLI_MARKER, cli_markdown()) if CLI_MARKER in markdown else markdown
