"""The wheel works outside the source checkout: it builds without deprecation
warnings, carries the YCB subset, the shipped segmenter and the licences, and the
``smartx`` it installs finds them through ``importlib.resources``."""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
import sysconfig
import zipfile
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
SOURCES = ("pyproject.toml", "README.md", "README.pypi.md", "LICENSE", "src", "plugins", "assets")

pytestmark = pytest.mark.slow


def _run(cmd, **kw) -> subprocess.CompletedProcess:
    return subprocess.run(cmd, capture_output=True, text=True, timeout=300, **kw)


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    """A wheel built from a copy of the sources (building in the checkout leaves build/
    and egg-info behind, and other people work there)."""
    root = tmp_path_factory.mktemp("wheel")
    src = root / "src"
    src.mkdir()
    for name in SOURCES:
        path = REPO / name
        if path.is_dir():
            shutil.copytree(path, src / name, ignore=shutil.ignore_patterns("__pycache__", "*.egg-info"))
        else:
            shutil.copy2(path, src / name)
    # No build isolation: the test venv has setuptools, and CI need not reach an index again.
    done = _run(
        [
            sys.executable,
            "-m",
            "pip",
            "wheel",
            ".",
            "--no-deps",
            "--no-build-isolation",
            "-w",
            str(root / "dist"),
        ],
        cwd=src,
        env=_clean_env(),
    )
    assert done.returncode == 0, done.stdout + done.stderr
    log = (done.stdout + done.stderr).lower()
    assert "deprecat" not in log and "warning" not in log, done.stdout + done.stderr
    (whl,) = (root / "dist").glob("smartx-*.whl")
    return whl


def _clean_env() -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k not in ("SMARTX_ASSETS", "PYTHONPATH", "SMARTX_YCB_ROOT")}
    env.update(OMP_NUM_THREADS="1", PYTHONDONTWRITEBYTECODE="1")
    return env


def test_wheel_carries_assets_model_and_licences(wheel):
    names = set(zipfile.ZipFile(wheel).namelist())
    manifest = json.loads((REPO / "assets/ycb_subset/manifest.json").read_text())
    missing = [f for f in manifest["files"] if f"smartx_assets/ycb_subset/{f}" not in names]
    assert not missing, f"wheel lacks {len(missing)} subset files, e.g. {missing[:3]}"
    for needed in (
        "smartx_assets/ycb_subset/manifest.json",
        "smartx_assets/ycb_subset/classes.csv",
        "smartx_assets/models/segmenter.pt",
        "smartx/sim/scene.schema.json",
        "smartx/py.typed",
    ):
        assert needed in names
    assert any(n.endswith(".dist-info/licenses/LICENSE") for n in names)
    # what users run and nothing else: no training runs or checkpoints beside the shipped model
    models = {n.removeprefix("smartx_assets/models/") for n in names if n.startswith("smartx_assets/models/")}
    assert {m for m in models if m.endswith(".pt")} == {"segmenter.pt"} and "/" not in "".join(models), models
    stated = re.search(r"The wheel \((\d+) MB\)", (REPO / "README.md").read_text())
    assert stated and abs(int(stated[1]) - wheel.stat().st_size / 1e6) < 1, "README: say the wheel's size"
    metadata = next(n for n in names if n.endswith(".dist-info/METADATA"))
    text = zipfile.ZipFile(wheel).read(metadata).decode()
    assert "License-Expression: MIT" in text


def test_installed_wheel_runs_outside_the_checkout(wheel, tmp_path):
    """A fresh venv holding only the wheel; the dependencies come from this interpreter's
    site-packages by a path line (its .pth files, the editable install among them, are
    not run), so nothing resolves to the checkout."""
    venv = tmp_path / "venv"
    assert _run([sys.executable, "-m", "venv", "--without-pip", str(venv)]).returncode == 0
    py = venv / "bin" / "python"
    done = _run(
        [sys.executable, "-m", "pip", "--python", str(py), "install", "--no-deps", "--no-index", str(wheel)],
        env=_clean_env(),
    )
    assert done.returncode == 0, done.stdout + done.stderr
    assert "deprecat" not in (done.stdout + done.stderr).lower()
    purelib = _run(
        [str(py), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"]
    ).stdout.strip()
    (Path(purelib) / "_smartx_test_deps.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    env = {**_clean_env(), "SMARTX_CACHE": str(tmp_path / "cache")}
    work = tmp_path / "elsewhere"
    work.mkdir()

    check = _run([str(venv / "bin" / "smartx"), "assets", "check"], cwd=work, env=env)
    assert check.returncode == 0, check.stdout + check.stderr
    assert "embedded subset" in check.stdout and check.stdout.count(" ok ") == 27, check.stdout

    probe = (
        "import json, smartx, smartx_assets\n"
        "from smartx.catalogue import resolve_catalogue\n"
        "from smartx.perception.segmentation.registry import open_segmenter\n"
        "seg = open_segmenter('auto', resolve_catalogue())\n"
        "print(json.dumps({'smartx': smartx.__file__, 'assets': smartx_assets.__file__, 'segmenter': seg.describe()}, default=str))\n"
    )
    done = _run([str(py), "-c", probe], cwd=work, env=env)
    assert done.returncode == 0, done.stderr
    info = json.loads(done.stdout.strip().splitlines()[-1])
    for key in ("smartx", "assets"):
        assert Path(info[key]).is_relative_to(venv), info  # the installed copy, not the checkout
    assert info["segmenter"]["name"] == "unet", info  # the shipped model, not the oracle
    assert str(venv) in json.dumps(info["segmenter"]), info
