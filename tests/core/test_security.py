"""A checkpoint, dataset or archive from someone else never runs code or
writes outside its folder, and the Ray instance smartx starts listens on the loopback."""

from __future__ import annotations

import hashlib
import io
import json
import os
import stat
import subprocess
import sys
import tarfile
import types
import zipfile
from pathlib import Path

import pytest
import torch

from smartx.core.errors import SmartxError
from smartx.core.safe_io import resolve_inside, safe_extract
from smartx.perception.segmentation.model import (
    ModelConfig,
    PanopticUNet,
    make_checkpoint,
    read_checkpoint,
    save_checkpoint,
)
from smartx.sim.scene import ObjectSpec, SceneSpec
from smartx.training.dataset import ANNOTATIONS, load_coco, write_synthetic_dataset

REPO = Path(__file__).resolve().parents[2]


def smartx(*args, cwd):
    return subprocess.run(
        [sys.executable, "-m", "smartx.cli", *args], capture_output=True, text=True, cwd=cwd
    )


def one_line_error(res) -> str:
    assert res.returncode == 2, res.stdout + res.stderr
    assert "Traceback" not in res.stderr
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), res.stderr
    return lines[0]


def tree(folder: Path) -> set[str]:
    return {str(p.relative_to(folder)) for p in folder.rglob("*")}


# ---------------------------------------------------------------- 1. checkpoints are data


class Evil:
    """Unpickling this calls os.system: the attack of the issue."""

    def __init__(self, marker: Path):
        self.marker = marker

    def __reduce__(self):
        return (os.system, (f"touch {self.marker}",))


@pytest.fixture
def evil(tmp_path) -> tuple[Path, Path]:
    marker = tmp_path / "pwned"
    path = tmp_path / "evil.pt"
    torch.save({"format_version": Evil(marker)}, path)
    return path, marker


def test_the_crafted_checkpoint_really_is_an_exploit(evil):
    # Guards the tests below against a harmless "exploit": a full unpickle runs the payload.
    path, marker = evil
    torch.load(path, weights_only=False)
    assert marker.exists()


def test_reading_a_crafted_checkpoint_runs_nothing(evil):
    path, marker = evil
    with pytest.raises(SmartxError, match=r"posix\.system.*data only") as e:
        read_checkpoint(path)
    assert "\n" not in str(e.value) and str(path) in str(e.value)
    assert not marker.exists()


def test_explore_with_a_crafted_model_exits_2_and_runs_nothing(evil, tmp_path):
    path, marker = evil
    from smartx.catalogue.classes import resolve_catalogue

    object_set = resolve_catalogue(None).object_set  # what the command will use by default
    spec = SceneSpec(
        objects=(ObjectSpec("mug", (0.0, 0.0, 0.041), (0.0, 0.0, 0.0, 1.0)),), object_set=object_set
    )
    (tmp_path / "scene.json").write_text(spec.to_json())
    res = smartx(
        "explore", "scene.json", "--segmenter", "unet", "--model", str(path), "--out", "run", cwd=tmp_path
    )
    assert "data only" in one_line_error(res)
    assert not marker.exists() and not (tmp_path / "run").exists()


@pytest.fixture
def tiny_dataset(tmp_path) -> Path:
    return write_synthetic_dataset(
        tmp_path / "data", scenes=2, seed=0, objects=3, width=64, height=48, min_area=10
    ).parent


def test_eval_seg_with_a_crafted_model_exits_2_and_runs_nothing(evil, tiny_dataset, tmp_path):
    path, marker = evil
    res = smartx("eval-seg", "--data", str(tiny_dataset), "--model", str(path), cwd=tmp_path)
    assert "data only" in one_line_error(res)
    assert not marker.exists()


def test_train_seg_resume_of_a_crafted_checkpoint_exits_2_and_runs_nothing(evil, tiny_dataset, tmp_path):
    path, marker = evil
    run = tmp_path / "run"
    run.mkdir()
    path.rename(run / "checkpoint.pt")
    before = tree(run)
    res = smartx(
        "train-seg",
        "--data",
        str(tiny_dataset),
        "--out",
        str(run),
        "--resume",
        "--batch-size",
        "2",
        "--input-size",
        "128x96",
        "--threads",
        "1",
        cwd=tmp_path,
    )
    assert "data only" in one_line_error(res)
    assert not marker.exists() and tree(run) == before


def test_shipped_and_saved_checkpoints_load_as_data(tmp_path):
    shipped = read_checkpoint(REPO / "assets" / "models" / "segmenter.pt")
    assert shipped["state_dict"] and shipped["metadata"]
    # What train-seg writes: weights, AdamW state with a step taken, training state.
    model = PanopticUNet(ModelConfig(widths=(8, 16, 32), input_width=64, input_height=48))
    opt = torch.optim.AdamW(model.parameters())
    model(torch.zeros(1, 3, 48, 64))["semantic"].sum().backward()
    opt.step()
    meta = {"torch": torch.__version__, "config": {"seed": 0, "widths": [8, 16, 32]}, "val_data": None}
    save_checkpoint(
        make_checkpoint(
            model, meta, {"optimizer": opt.state_dict(), "train_state": {"epoch": 1, "best_ap50": 0.5}}
        ),
        tmp_path / "c.pt",
    )
    back = read_checkpoint(tmp_path / "c.pt")
    assert back["optimizer"]["state"] and back["train_state"] == {"epoch": 1, "best_ap50": 0.5}


def test_a_checkpoint_with_foreign_objects_is_a_one_line_error(tmp_path):
    import numpy as np

    ckpt = make_checkpoint(
        PanopticUNet(ModelConfig(widths=(8, 16, 32), input_width=64, input_height=48)),
        {"score": np.float64(0.5)},
    )
    torch.save(ckpt, tmp_path / "numpy.pt")
    with pytest.raises(SmartxError, match=r"numpy\..*data only") as e:
        read_checkpoint(tmp_path / "numpy.pt")
    assert "\n" not in str(e.value)


def test_resume_from_a_shipped_checkpoint_is_a_one_line_error(tiny_dataset, tmp_path):
    from smartx.training.train import TrainConfig, train

    run = tmp_path / "run"
    run.mkdir()
    ckpt = make_checkpoint(
        PanopticUNet(ModelConfig(widths=(8, 16, 32), input_width=64, input_height=48)),
        {"config": {"seed": 0, "batch_size": 2}},
    )
    save_checkpoint(ckpt, run / "checkpoint.pt")  # no optimiser: a best.pt copied in
    cfg = TrainConfig(epochs=1, batch_size=2, widths=(8, 16, 32), input_width=64, input_height=48)
    with pytest.raises(SmartxError, match="no optimiser state"):
        train(tiny_dataset, run, config=cfg, resume=True, progress=False)


# ---------------------------------------------------------------- 2. archives cannot escape


def _tar(path: Path, members: list[tuple[tarfile.TarInfo, bytes | None]]) -> Path:
    with tarfile.open(path, "w:gz") as tf:
        for info, data in members:
            if data is not None:
                info.size = len(data)
            tf.addfile(info, io.BytesIO(data) if data is not None else None)
    return path


def _info(name: str, kind: bytes = tarfile.REGTYPE, linkname: str = "") -> tarfile.TarInfo:
    info = tarfile.TarInfo(name)
    info.type, info.linkname, info.mode = kind, linkname, 0o644
    return info


def _sha(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def test_a_good_tar_and_zip_extract_with_their_sha256(tmp_path):
    tar = _tar(tmp_path / "ok.tar.gz", [(_info("./", tarfile.DIRTYPE), None), (_info("./a/b.txt"), b"hello")])
    assert (safe_extract(tar, tmp_path / "t", sha256=_sha(tar)) / "a" / "b.txt").read_bytes() == b"hello"
    with zipfile.ZipFile(tmp_path / "ok.zip", "w") as zf:
        zf.writestr("dir/", "")
        zf.writestr("dir/c.txt", "zip")
    zp = tmp_path / "ok.zip"
    assert (safe_extract(zp, tmp_path / "z", sha256=_sha(zp).upper()) / "dir" / "c.txt").read_text() == "zip"
    assert not [p for p in tmp_path.iterdir() if p.name.endswith(".partial")]


def _tar_attacks(tmp_path: Path) -> dict[str, list]:
    outside = tmp_path / "outside.txt"
    return {
        "absolute": [(_info(str(outside)), b"x")],
        "dotdot": [(_info("ok.txt"), b"fine"), (_info("../outside.txt"), b"x")],
        "nested-dotdot": [(_info("a/../../outside.txt"), b"x")],
        "symlink": [(_info("link", tarfile.SYMTYPE, str(tmp_path)), None), (_info("link/outside.txt"), b"x")],
        "hardlink": [(_info("hard", tarfile.LNKTYPE, "/etc/passwd"), None)],
        "device": [(_info("dev", tarfile.CHRTYPE), None)],
        "fifo": [(_info("fifo", tarfile.FIFOTYPE), None)],
    }


@pytest.mark.parametrize("attack", list(_tar_attacks(Path("/x"))))
def test_a_crafted_tar_is_refused_and_writes_nothing(tmp_path, attack):
    tar = _tar(tmp_path / "evil.tar.gz", _tar_attacks(tmp_path)[attack])
    before = tree(tmp_path)
    with pytest.raises(SmartxError, match="not extracting") as e:
        safe_extract(tar, tmp_path / "new" / "dest", sha256=_sha(tar))
    assert "\n" not in str(e.value)
    assert tree(tmp_path) == before  # no dest, no folder made for it, no partial folder, no outside.txt


def _zip_attacks() -> dict[str, tuple[str, int]]:
    return {
        "absolute": ("/outside.txt", 0),
        "dotdot": ("../outside.txt", 0),
        "backslash-dotdot": ("..\\outside.txt", 0),
        "drive": ("C:/outside.txt", 0),
        "symlink": ("link", stat.S_IFLNK | 0o777),
        "device": ("dev", stat.S_IFCHR | 0o644),
    }


@pytest.mark.parametrize("attack", list(_zip_attacks()))
def test_a_crafted_zip_is_refused_and_writes_nothing(tmp_path, attack):
    name, mode = _zip_attacks()[attack]
    zp = tmp_path / "evil.zip"
    with zipfile.ZipFile(zp, "w") as zf:
        zf.writestr("ok.txt", "fine")
        info = zipfile.ZipInfo(name)
        info.external_attr = mode << 16
        zf.writestr(info, "/etc/passwd")
    before = tree(tmp_path)
    with pytest.raises(SmartxError, match="not extracting"):
        safe_extract(zp, tmp_path / "dest", sha256=_sha(zp))
    assert tree(tmp_path) == before


def test_a_wrong_sha256_is_refused_before_opening(tmp_path):
    tar = _tar(tmp_path / "evil.tar.gz", [(_info("../outside.txt"), b"x")])
    before = tree(tmp_path)
    with pytest.raises(SmartxError, match="has sha256 .*expected 0{64}"):
        safe_extract(tar, tmp_path / "dest", sha256="0" * 64)
    assert tree(tmp_path) == before


def test_a_broken_or_foreign_archive_leaves_nothing(tmp_path):
    tar = _tar(tmp_path / "ok.tar.gz", [(_info("big.bin"), os.urandom(200_000))])
    cut = tmp_path / "cut.tar.gz"
    cut.write_bytes(tar.read_bytes()[:-5000])  # a download that stopped early
    (tmp_path / "plain.txt").write_text("not an archive")
    before = tree(tmp_path)
    for archive in (cut, tmp_path / "plain.txt"):
        with pytest.raises(SmartxError) as e:
            safe_extract(archive, tmp_path / "dest", sha256=None)
        assert "\n" not in str(e.value)
    assert tree(tmp_path) == before


def test_extraction_never_lands_on_a_non_empty_folder(tmp_path):
    tar = _tar(tmp_path / "ok.tar.gz", [(_info("a.txt"), b"new")])
    (tmp_path / "dest").mkdir()
    (tmp_path / "dest" / "a.txt").write_text("mine")
    with pytest.raises(SmartxError, match="not an empty folder"):
        safe_extract(tar, tmp_path / "dest", sha256=_sha(tar))
    assert (tmp_path / "dest" / "a.txt").read_text() == "mine"


# ---------------------------------------------------------------- 3. names from files stay inside


@pytest.mark.parametrize(
    "name", ["../../etc/passwd", "/etc/passwd", "a/../../x", "..\\..\\x", "C:\\x", "", None, 7, "a\x00b"]
)
def test_resolve_inside_refuses_names_that_leave(tmp_path, name):
    with pytest.raises(SmartxError, match=r"^coco\.json: images\[0\]\.file_name .*refused$"):
        resolve_inside(tmp_path, name, "coco.json: images[0].file_name")


def test_resolve_inside_follows_symlinks_only_inside(tmp_path):
    (tmp_path / "in").mkdir()
    (tmp_path / "in" / "images").mkdir()
    (tmp_path / "in" / "alias").symlink_to(tmp_path / "in" / "images")
    (tmp_path / "in" / "out").symlink_to(tmp_path)
    assert resolve_inside(tmp_path / "in", "alias/a.png") == (tmp_path / "in" / "images" / "a.png").resolve()
    with pytest.raises(SmartxError, match="resolves outside"):
        resolve_inside(tmp_path / "in", "out/secret.txt")


@pytest.mark.parametrize("field", ["file_name", "depth_file"])
def test_a_coco_dataset_naming_files_outside_is_refused(tiny_dataset, tmp_path, field):
    path = tiny_dataset / ANNOTATIONS
    coco = json.loads(path.read_text())
    coco["images"][1][field] = "../../etc/passwd"
    path.write_text(json.dumps(coco))
    with pytest.raises(
        SmartxError, match=rf"images\[1\]\.{field} '\.\./\.\./etc/passwd' leaves its folder"
    ) as e:
        load_coco(tiny_dataset)
    assert str(path) in str(e.value)
    res = smartx("eval-seg", "--data", str(tiny_dataset), "--segmenter", "oracle", cwd=tmp_path)
    assert f"images[1].{field}" in one_line_error(res)


# ---------------------------------------------------------------- 4. local services stay local


def _fake_ray(calls: list) -> types.ModuleType:
    ray = types.ModuleType("ray")
    ray.is_initialized = lambda: False
    ray.init = lambda **kw: calls.append(kw)
    ray.remote = lambda **options: lambda f: f  # ray.remote(num_cpus=..., memory=...)(run_shipped_job)
    return ray


@pytest.mark.parametrize("address", [None, "ray://cluster:10001"])
def test_ray_starts_its_own_instance_on_the_loopback_only(tmp_path, monkeypatch, address):
    from smartx.evaluation.sweep import _execute_ray

    calls: list = []
    monkeypatch.setitem(sys.modules, "ray", _fake_ray(calls))
    monkeypatch.delenv("RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER", raising=False)  # restored afterwards
    monkeypatch.delenv("RAY_ADDRESS", raising=False)
    _execute_ray([], tmp_path / "results.jsonl", address, lambda r: None)
    (kw,) = calls
    assert kw["include_dashboard"] is False
    if address is None:  # ours: a new instance, never a cluster found on the machine
        assert (
            kw["address"] == "local"
            and kw["_node_ip_address"] == "127.0.0.1"
            and kw["dashboard_host"] == "127.0.0.1"
        )
        # without this, Ray on Linux replaces 127.0.0.1 by the machine's network address
        assert os.environ["RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER"] == "0"
    else:  # the user's cluster: its own addresses
        assert kw["address"] == address and "_node_ip_address" not in kw
        assert "RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER" not in os.environ


def test_ray_address_in_the_environment_joins_that_cluster(tmp_path, monkeypatch):
    from smartx.evaluation.sweep import _execute_ray

    calls: list = []
    monkeypatch.setitem(sys.modules, "ray", _fake_ray(calls))
    monkeypatch.delenv("RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER", raising=False)
    monkeypatch.setenv("RAY_ADDRESS", "head:6379")
    _execute_ray([], tmp_path / "results.jsonl", None, lambda r: None)
    (kw,) = calls
    assert kw["address"] == "head:6379" and "_node_ip_address" not in kw  # not "local" (it was)


# Run in a fresh interpreter, as the CLI does: Ray reads its network settings at import.
# It prints every address that a process of the new Ray instance listens on.
RAY_PROBE = r"""
import json, os, sys
from pathlib import Path
from smartx.evaluation.sweep import _execute_ray

def children():
    parent = {}
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        parent[int(stat.parent.name)] = int(fields[1])
    mine, grew = {os.getpid()}, True
    while grew:
        more = {p for p, pp in parent.items() if pp in mine} - mine
        mine |= more
        grew = bool(more)
    return mine

def listening():
    inodes = set()
    for pid in children():
        try:
            for fd in Path(f"/proc/{pid}/fd").iterdir():
                target = os.readlink(fd)
                if target.startswith("socket:["):
                    inodes.add(target[8:-1])
        except OSError:
            continue
    found = []
    for table in ("/proc/net/tcp", "/proc/net/tcp6"):
        for line in Path(table).read_text().splitlines()[1:]:
            f = line.split()
            if f[3] == "0A" and f[9] in inodes:  # 0A: LISTEN
                found.append(f[1].split(":")[0])
    return found

_execute_ray([], Path(sys.argv[1]), None, lambda r: None)
import ray
try:
    print(json.dumps({"gcs": ray.get_runtime_context().gcs_address, "nodes": [n["NodeManagerAddress"] for n in ray.nodes()], "listening": listening()}))
finally:
    ray.shutdown()
"""
LOOPBACK = {
    "0100007F",
    "0000000000000000FFFF00000100007F",
    "00000000000000000000000001000000",
}  # 127.0.0.1, ::ffff:127.0.0.1, ::1


@pytest.mark.skipif(not Path("/proc/net/tcp").exists(), reason="reads /proc (Linux)")
def test_a_real_ray_instance_listens_on_the_loopback_only(tmp_path):
    pytest.importorskip("ray")
    env = {k: v for k, v in os.environ.items() if not k.startswith("RAY_")}
    res = subprocess.run(
        [sys.executable, "-c", RAY_PROBE, str(tmp_path / "results.jsonl")],
        capture_output=True,
        text=True,
        env=env,
        timeout=300,
    )
    assert res.returncode == 0, res.stderr[-2000:]
    seen = json.loads(res.stdout.strip().splitlines()[-1])
    assert seen["gcs"].startswith("127.0.0.1:") and set(seen["nodes"]) == {"127.0.0.1"}
    assert len(seen["listening"]) >= 2 and set(seen["listening"]) <= LOOPBACK, (
        seen
    )  # GCS, raylet, ...: never 0.0.0.0 or the LAN
