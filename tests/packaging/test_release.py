"""One version, said everywhere a user reads it: the package, ``smartx --version``, the
changelog's latest release and CITATION.cff; the changelog keeps an Unreleased section on top."""

from __future__ import annotations

import importlib.util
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
    """No training checkpoint is committed beside the shipped model, and the models folder
    stays small (a training in progress may hold one checkpoint under 45 MB, never committed)."""
    done = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True)
    if done.returncode != 0:
        pytest.skip("not a git checkout")
    tracked = [ROOT / f for f in done.stdout.decode().split("\0") if f]
    assert [p.relative_to(ROOT).as_posix() for p in tracked if p.suffix == ".pt"] == [
        "assets/models/segmenter.pt"
    ]
    models = sum(p.stat().st_size for p in tracked if p.is_relative_to(ROOT / "assets/models") and p.exists())
    assert models <= 20e6, f"assets/models holds {models / 1e6:.1f} MB"


DEV_EXTRAS = ("lint", "docs")  # the developers' tools stay pinned: a new ruff or mkdocs changes what passes


def _requirements() -> list[tuple[str, bool]]:
    """(requirement, whether users install it beside other packages: then it is a range)."""
    import tomllib

    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    extras = project["optional-dependencies"]
    return [(r, True) for r in project["dependencies"]] + [
        (r, extra not in DEV_EXTRAS) for extra, reqs in extras.items() for r in reqs
    ]


def test_dependencies_are_ranges_and_the_constraints_pin_versions_inside_them():
    from packaging.requirements import Requirement
    from packaging.utils import canonicalize_name

    pins = {}
    for line in (ROOT / "constraints.txt").read_text().splitlines():
        if line.strip() and not line.startswith("#"):
            name, version = line.split("==")
            pins[canonicalize_name(name)] = version
    for text, ranged in _requirements():
        req = Requirement(text)
        if req.name == "smartx":  # an extra naming another (rl = smartx[gym] + ...)
            continue
        pinned_here = any(s.operator in ("==", "===") for s in req.specifier)
        assert pinned_here != ranged, f"{text}: {'a range, not a pin' if ranged else 'a pin'}"
        assert req.specifier, f"{text}: give the lower bound the tests ran on"
        pinned = pins.get(canonicalize_name(req.name))
        assert pinned is not None, f"constraints.txt lacks {req.name}"
        assert req.specifier.contains(pinned, prereleases=True), (
            f"constraints.txt: {req.name}=={pinned} is outside {text}"
        )
    setup = (ROOT / "scripts/setup.sh").read_text()
    assert setup.count("-c constraints.txt") == 2  # torch first, then smartx and its extras


@pytest.mark.slow
@pytest.mark.skipif(
    any(importlib.util.find_spec(m) is None for m in ("build", "twine")),
    reason="pip install 'smartx[release]' (build, twine)",
)
def test_sdist_and_wheel_build_and_pass_twine_check(tmp_path):
    """``python -m build`` makes both from a copy of the sources (the wheel from the sdist, so
    the sdist is complete); ``twine check`` accepts them; the package page is the short README."""
    import shutil
    import zipfile

    src = tmp_path / "src"
    src.mkdir()
    for name in ("pyproject.toml", "README.md", "README.pypi.md", "LICENSE", "src", "plugins", "assets"):
        path = ROOT / name
        if path.is_dir():
            shutil.copytree(path, src / name, ignore=shutil.ignore_patterns("__pycache__", "*.egg-info"))
        else:
            shutil.copy2(path, src / name)
    run = lambda *cmd: subprocess.run(cmd, capture_output=True, text=True, timeout=600, cwd=src)
    # no isolation: this environment has setuptools, and CI need not reach an index again
    done = run(sys.executable, "-m", "build", "--no-isolation", "--outdir", str(tmp_path / "dist"), ".")
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    built = sorted(p.name for p in (tmp_path / "dist").iterdir())
    assert sorted(n.rsplit(".", 1)[-1] for n in built) == ["gz", "whl"], built
    checked = run(
        sys.executable, "-m", "twine", "check", "--strict", *map(str, (tmp_path / "dist").iterdir())
    )
    assert checked.returncode == 0 and checked.stdout.count("PASSED") == 2, checked.stdout + checked.stderr
    (wheel,) = (tmp_path / "dist").glob("*.whl")
    with zipfile.ZipFile(wheel) as z:
        metadata = z.read(next(n for n in z.namelist() if n.endswith(".dist-info/METADATA"))).decode()
    description = metadata.split("\n\n", 1)[1]
    assert description.strip() == (ROOT / "README.pypi.md").read_text().strip()
    assert len(description) < 4000 and "Description-Content-Type: text/markdown" in metadata
    assert "Requires-Dist: torch<3,>=2.13.0" in metadata or "Requires-Dist: torch>=2.13.0,<3" in metadata
