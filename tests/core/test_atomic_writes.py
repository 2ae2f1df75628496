"""Every file smartx writes goes through ``core.files.write_atomic``: encoded in memory, a
temporary file of a random name opened with O_EXCL in the target's folder, renamed into place.
A link planted where a temporary file used to be named is never written through; a full disk
is one line naming the file, and what was there before stays whole."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from support import one_object_scene, run_main

from smartx.core.errors import SmartxError
from smartx.core.files import DiskFull, append_line, write_atomic, write_png

REPO = Path(__file__).resolve().parents[2]
VICTIM_TEXT = "precious\n"


def _victim(tmp_path: Path) -> Path:
    victim = tmp_path / "victim.txt"
    victim.write_text(VICTIM_TEXT)
    return victim


def test_write_atomic_names_its_temporary_file_at_random_and_never_follows_a_link(tmp_path, monkeypatch):
    import secrets

    victim = _victim(tmp_path)
    monkeypatch.setattr(secrets, "token_hex", lambda n: "0" * (2 * n))  # the attacker guessed the name
    (tmp_path / f".out.txt.{'0' * 16}.tmp").symlink_to(victim)
    with pytest.raises(OSError):
        write_atomic(tmp_path / "out.txt", "new\n")
    assert victim.read_text() == VICTIM_TEXT and not (tmp_path / "out.txt").exists()


def test_write_atomic_replaces_a_link_at_the_target_instead_of_writing_through_it(tmp_path):
    victim = _victim(tmp_path)
    (tmp_path / "out.png").symlink_to(victim)
    import numpy as np

    write_png(tmp_path / "out.png", np.zeros((4, 4, 3), np.uint8))
    assert victim.read_text() == VICTIM_TEXT and not (tmp_path / "out.png").is_symlink()


# Writing outside core.files: the calls that open a file by name and follow a link there.
WRITERS = re.compile(
    r"\.savefig\(|cv2\.imwrite\(|\.write_text\(|\.write_bytes\(|np\.save\(|copyfile\(|open\([^)]*[\"'][wax]b?[\"']"
)
ALLOWED = {
    "src/smartx/core/safe_io.py": "members land in a private mkdtemp folder",
    "src/smartx/cli/main.py": "the traceback file comes from mkstemp (O_EXCL, random name)",
}


def test_no_module_writes_a_file_except_through_core_files():
    found = []
    for path in [*(REPO / "src").rglob("*.py"), *(REPO / "plugins").rglob("*.py")]:
        rel = str(path.relative_to(REPO))
        if rel == "src/smartx/core/files.py" or rel in ALLOWED:
            continue
        for n, line in enumerate(path.read_text().splitlines(), 1):
            if WRITERS.search(line) and not line.lstrip().startswith("#"):
                found.append(f"{rel}:{n}: {line.strip()}")
    assert not found, "\n".join(found)


def _plant(folder: Path, names, victim: Path) -> None:
    for name in names:
        link = folder / name
        link.unlink(missing_ok=True)
        link.symlink_to(victim)


@pytest.mark.slow
def test_evaluate_report_only_never_writes_through_links_at_the_old_temporary_names(tmp_path, monkeypatch):
    (tmp_path / "scenes").mkdir()
    one_object_scene(tmp_path / "scenes" / "s.json")
    out = tmp_path / "ev"
    base = ["evaluate", "--scenes", str(tmp_path / "scenes"), "--objects", "proxy", "--out", str(out)]
    args = [*base, "--strategies", "none", "--cameras", "1", "--max-steps", "1"]
    code, _, err = run_main(monkeypatch, *args)
    assert code == 0, err
    victim = _victim(tmp_path)
    pngs = [p.name for p in out.glob("*.png")]
    assert pngs
    _plant(out, [f".{n}.tmp.png" for n in pngs], victim)
    code, _, err = run_main(monkeypatch, *args, "--report-only")
    assert code == 0, err
    assert victim.read_text() == VICTIM_TEXT


def test_recognise_never_writes_through_a_link_at_the_old_temporary_name(tmp_path, monkeypatch):
    from smartx.sim.frames import write_frames
    from smartx.sim.scene import Workspace

    sys.path.insert(0, str(REPO / "tests" / "sim"))
    try:
        from test_frames import _synthetic_views
    finally:
        sys.path.pop(0)
    frames = tmp_path / "frames"
    frames.mkdir()
    write_frames(_synthetic_views(2), frames, Workspace(1.2, 0.8))
    out = tmp_path / "out"
    out.mkdir()
    victim = _victim(tmp_path)
    _plant(out, [f".uncertainty.png.{os.getpid()}.tmp.png"], victim)
    code, _, err = run_main(monkeypatch, "recognise", str(frames), "--out", str(out))
    assert code == 0, err
    assert victim.read_text() == VICTIM_TEXT and (out / "uncertainty.png").stat().st_size > 100


# ---------------------------------------------------------------- a full disk


def _small_tmpfs(tmp_path: Path) -> Path:
    """A 1 MiB tmpfs, where this platform lets a test mount one (root on Linux)."""
    if sys.platform != "linux" or os.geteuid() != 0 or shutil.which("mount") is None:
        pytest.skip("mounting a small tmpfs needs root on Linux")
    mnt = tmp_path / "small"
    mnt.mkdir()
    res = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=1m", "tmpfs", str(mnt)], capture_output=True)
    if res.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here ({res.stderr.decode(errors='replace').strip()})")
    return mnt


@pytest.fixture
def small_disk(tmp_path):
    mnt = _small_tmpfs(tmp_path)
    yield mnt
    subprocess.run(["umount", str(mnt)], check=False)


def test_a_full_disk_is_one_line_naming_the_file_and_the_old_file_stays_whole(small_disk):
    target = small_disk / "summary.md"
    write_atomic(target, "old\n")
    with pytest.raises(DiskFull, match=f"no space left on device writing {target}"):
        write_atomic(target, "x" * (2 << 20))
    assert target.read_text() == "old\n" and sorted(p.name for p in small_disk.iterdir()) == ["summary.md"]
    append_line(small_disk / "log.jsonl", '{"a": 1}')
    with pytest.raises(SmartxError, match="no space left on device writing"):
        append_line(small_disk / "log.jsonl", "x" * (2 << 20))


def test_generate_scenes_on_a_full_disk_exits_1_with_one_line_and_keeps_whole_scenes(small_disk, monkeypatch):
    (small_disk / "fill").write_bytes(b"\0" * ((1 << 20) - (12 << 10)))  # room for one scene or so
    out = small_disk / "scenes"
    code, _, err = run_main(
        monkeypatch,
        "generate-scenes",
        "--level",
        "easy",
        "--count",
        "5",
        "--objects",
        "proxy",
        "--out",
        str(out),
    )
    assert code == 1, err
    assert err.strip().splitlines()[-1].startswith("error: no space left on device writing ")
    assert "internal error" not in err and "Traceback" not in err
    from smartx.sim.scene import SceneSpec

    for scene in out.glob("*.json"):
        SceneSpec.load(scene)  # every scene kept is whole
    assert not list(out.glob(".*"))  # no temporary file left


def _frames(folder: Path) -> None:
    from support import tiny_frames

    tiny_frames(folder)


def _checkpoint(folder: Path) -> None:
    from smartx.perception.segmentation.model import (
        ModelConfig,
        PanopticUNet,
        make_checkpoint,
        save_checkpoint,
    )

    net = PanopticUNet(ModelConfig(widths=(8, 16, 32), input_width=64, input_height=48))
    save_checkpoint(make_checkpoint(net, {}), folder / "model.pt")


def _dataset(folder: Path) -> None:
    from smartx.training.dataset import write_synthetic_dataset

    write_synthetic_dataset(folder / "data", scenes=1, seed=0, objects=2, width=64, height=48, min_area=10)


def _figure(folder: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from smartx.core.files import write_figure

    write_figure(folder / "plot.png", plt.figure(), dpi=50)


@pytest.mark.parametrize("writer", [_frames, _checkpoint, _dataset, _figure])
def test_each_writer_opens_its_files_only_through_write_atomic(tmp_path, monkeypatch, writer):
    import secrets

    calls = []
    real = secrets.token_hex
    monkeypatch.setattr(secrets, "token_hex", lambda n: calls.append(n) or real(n))
    opened = []
    real_open = os.open

    def watch(path, flags, *a, **k):
        if flags & os.O_WRONLY:
            opened.append((str(path), flags))
        return real_open(path, flags, *a, **k)

    monkeypatch.setattr(os, "open", watch)
    writer(tmp_path)
    written = [p for p in tmp_path.rglob("*") if p.is_file()]
    assert written and len(calls) >= len(written)  # one random name per file
    assert all(f & os.O_EXCL and f & os.O_NOFOLLOW for _, f in opened), opened
