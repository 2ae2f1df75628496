"""The docs say what the code holds: every file docs/architecture.md and docs/experiments/ name
exists, every pointer from the code to an experiments page resolves, and the code's comments
and docstrings carry no issue numbers (history lives in docs/experiments/)."""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
DOCS = ROOT / "docs"
EXPERIMENTS = DOCS / "experiments"
CODE = [*sorted((ROOT / "src").rglob("*.py")), *sorted((ROOT / "plugins").rglob("*.py"))]
# `decision/propose.py` is relative to the package, `segmentation/` to its layer
BASES = [ROOT, ROOT / "src" / "smartx", *sorted(p for p in (ROOT / "src" / "smartx").iterdir() if p.is_dir())]


def named_paths(text: str) -> list[str]:
    """The file and folder paths a page names in backticks (a slash and a file suffix, or a
    trailing slash)."""
    return [
        t
        for t in re.findall(r"`([^`\s]+)`", text)
        if "/" in t and (t.endswith("/") or re.search(r"\.(py|md|toml|json|sh)$", t))
    ]


def test_every_path_the_docs_name_exists():
    pages = [DOCS / "architecture.md", *sorted(EXPERIMENTS.glob("*.md"))]
    missing = [
        f"{page.relative_to(ROOT)}: {p}"
        for page in pages
        for p in named_paths(page.read_text())
        if not any((base / p).exists() for base in BASES)
    ]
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
