"""The docs say what the code holds: every file the docs pages, the README and the model card
name exists, every pointer from the code to an experiments page resolves, and the code's comments
and docstrings carry no issue numbers (history lives in docs/experiments/)."""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
DOCS = ROOT / "docs"
EXPERIMENTS = DOCS / "experiments"
CODE = [*sorted((ROOT / "src").rglob("*.py")), *sorted((ROOT / "plugins").rglob("*.py"))]
# `decision/propose.py` is relative to the package, `segmentation/` to its layer, `smartx_mujoco/`
# to plugins/
BASES = [
    ROOT,
    ROOT / "src" / "smartx",
    ROOT / "plugins",
    *sorted(p for p in (ROOT / "src" / "smartx").iterdir() if p.is_dir()),
]
PAGES = [
    ROOT / "README.md",
    ROOT / "CONTRIBUTING.md",
    ROOT / "assets/models/MODEL_CARD.md",
    *sorted(DOCS.rglob("*.md")),
]


def named_paths(text: str) -> list[str]:
    """The file and folder paths a page names in backticks (a slash and a file suffix, or a
    trailing slash)."""
    return [
        t
        for t in re.findall(r"`([^`\s]+)`", text)
        if "/" in t and (t.endswith("/") or re.search(r"\.(py|md|toml|json|sh)$", t))
    ]


def written_by_commands(text: str) -> list[str]:
    """The folders the docs' commands write (``--out results/main``, ``--out cal/${lv}_$s``): paths
    under them are what running the commands makes, not files of the repository."""
    return [out.split("$")[0].rstrip("/") + "/" for out in re.findall(r"--out\s+([^\s`]+)", text)]


def test_every_path_the_docs_name_exists():
    missing = []
    outputs = written_by_commands("\n".join(page.read_text() for page in PAGES))
    for page in PAGES:
        for p in named_paths(page.read_text()):
            if any(p.startswith(out) or out.startswith(p) for out in outputs):
                continue
            if not any((base / p).exists() for base in [page.parent, *BASES]):
                missing.append(f"{page.relative_to(ROOT)}: {p}")
    assert not missing, missing


def test_code_points_only_at_experiment_pages_that_exist():
    pointers = {
        (path.relative_to(ROOT), name)
        for path in CODE
        for name in re.findall(r"docs/experiments/([\w-]+\.md)", path.read_text())
    }
    assert pointers  # the code does point there
    assert not [p for p in pointers if not (EXPERIMENTS / p[1]).is_file()]


def test_the_experiments_index_lists_every_page():
    index = (EXPERIMENTS / "README.md").read_text()
    pages = {p.name for p in EXPERIMENTS.glob("*.md")} - {"README.md"}
    assert pages and {p for p in pages if f"({p})" not in index} == set()


def test_code_comments_carry_no_issue_numbers():
    issue = re.compile(r"(?<![\w&])#\d+\b|\b[Ii]ssue #?\d+")
    hits = [
        f"{path.relative_to(ROOT)}:{n}: {line.strip()}"
        for path in CODE
        for n, line in enumerate(path.read_text().splitlines(), 1)
        if issue.search(line)
    ]
    assert not hits, hits


def test_the_cli_reference_lists_every_command_and_option():
    import importlib.util

    import typer

    from smartx.cli.main import app

    spec = importlib.util.spec_from_file_location("docs_hooks", ROOT / "scripts" / "docs_hooks.py")
    assert spec is not None and spec.loader is not None
    hooks = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(hooks)
    page = (DOCS / "reference" / "cli.md").read_text()
    assert hooks.CLI_MARKER in page  # where the build puts it
    text = hooks.on_page_markdown(page)
    assert hooks.CLI_MARKER not in text

    def walk(group, prefix):
        for name, cmd in group.commands.items():
            if hasattr(cmd, "commands"):
                yield from walk(cmd, f"{prefix} {name}")
            else:
                yield f"{prefix} {name}", [o for p in cmd.params for o in p.opts if o.startswith("--")]

    for path, options in walk(typer.main.get_command(app), "smartx"):
        assert f"`{path}`" in text, path
        missing = [o for o in options if f"`{o}" not in text]
        assert not missing, (path, missing)
