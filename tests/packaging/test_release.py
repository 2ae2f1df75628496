"""One version, said everywhere a user reads it: the package, ``smartx --version``, the
changelog's latest release and CITATION.cff; the changelog keeps an Unreleased section on top."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

from smartx.core.version import __version__

ROOT = Path(__file__).resolve().parents[2]


def test_smartx_version_prints_the_package_version():
    done = subprocess.run([sys.executable, "-m", "smartx.cli", "--version"], capture_output=True, text=True)
    assert done.returncode == 0 and done.stdout.strip() == f"smartx {__version__}"


def test_the_changelog_has_unreleased_first_then_this_version():
    headings = re.findall(
        r"^## \[([^\]]+)\](?: - (\d{4}-\d{2}-\d{2}))?$", (ROOT / "CHANGELOG.md").read_text(), re.M
    )
    assert headings[0] == ("Unreleased", "")
    assert headings[1][0] == __version__ and headings[1][1], headings[:2]  # the latest release, dated
    kinds = set(re.findall(r"^### (\w+)$", (ROOT / "CHANGELOG.md").read_text(), re.M))
    assert kinds <= {"Added", "Changed", "Deprecated", "Removed", "Fixed", "Security"}, kinds


def test_citation_cites_the_paper_and_this_version():
    yaml = pytest.importorskip("yaml")  # the docs extra brings it
    cff = yaml.safe_load((ROOT / "CITATION.cff").read_text())
    assert cff["cff-version"] == "1.2.0" and cff["type"] == "software"
    assert str(cff["version"]) == __version__
    paper = cff["preferred-citation"]
    assert paper["title"].startswith("Smart Explorer") and len(paper["authors"]) == 5


def test_the_tree_is_lean():
    """No training checkpoint is committed beside the shipped model, and the models folder stays
    small (a training in progress may hold one checkpoint under 45 MB, never committed)."""
    done = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True)
    if done.returncode != 0:
        pytest.skip("not a git checkout")
    tracked = [ROOT / f for f in done.stdout.decode().split("\0") if f]
    assert [p.relative_to(ROOT).as_posix() for p in tracked if p.suffix == ".pt"] == [
        "assets/models/segmenter.pt"
    ]
    models = sum(p.stat().st_size for p in tracked if p.is_relative_to(ROOT / "assets/models") and p.exists())
    assert models <= 20e6, f"assets/models holds {models / 1e6:.1f} MB"
