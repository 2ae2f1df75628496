"""Sweeps on a Ray cluster of two nodes (``ray start --head`` and a second ``ray start
--address``, both on this machine): a relative ``--scenes`` path, ``RAY_ADDRESS``, records
equal to the local executor's; and what the tasks carry (scene text, model bytes)."""

import importlib.util
import os
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pytest
from support import two_easy_scenes

from smartx.episode.loop import EpisodeConfig
from smartx.evaluation import sweep
from smartx.sim.scene import ObjectSpec, SceneSpec

BASE = EpisodeConfig(segmenter="oracle", max_steps=1, pictures=False)
needs_ray = pytest.mark.skipif(importlib.util.find_spec("ray") is None, reason="pip install 'smartx[ray]'")


def _free_port() -> int:
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _ray(*args: str, env: dict) -> None:
    # `ray start` through this interpreter (the `ray` script's shebang may name another one)
    cmd = [sys.executable, "-c", "from ray.scripts.scripts import main; main()", "start", *args]
    res = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, res.stdout + res.stderr


def _stop(temp_dir: str) -> None:
    """End this cluster's processes, found by their session folder, and their children (Ray's
    workers rename themselves): ``ray stop`` would end every Ray of this user on the machine."""

    def procs():
        found = {}
        for p in Path("/proc").iterdir():
            if p.name.isdigit():
                try:
                    found[int(p.name)] = (
                        (p / "cmdline").read_bytes(),
                        int((p / "stat").read_text().rsplit(")", 1)[1].split()[1]),
                    )
                except (OSError, IndexError, ValueError):
                    pass
        return found

    for sig in (signal.SIGTERM, signal.SIGKILL):
        table = procs()
        mine = {pid for pid, (cmd, _) in table.items() if temp_dir.encode() in cmd}
        mine |= {pid for pid, (_, ppid) in table.items() if ppid in mine}
        for pid in mine:
            try:
                os.kill(pid, sig)
            except OSError:
                pass
        deadline = time.time() + 5
        while mine and time.time() < deadline:
            mine = {pid for pid in mine if Path(f"/proc/{pid}").exists() and "Z" not in _state(pid)}
            time.sleep(0.2)


def _state(pid: int) -> str:
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except (OSError, IndexError):
        return "Z"


def _env(tmp_path) -> dict:
    env = {
        **os.environ,
        "RAY_USAGE_STATS_ENABLED": "0",
        "OMP_NUM_THREADS": "1",
        "MKL_NUM_THREADS": "1",
        # a non-shared filesystem, as far as the workers know: their own cache and folder
        "SMARTX_CACHE": str(tmp_path / "node_cache"),
    }
    env.pop("RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER", None)  # a local Ray of an earlier test sets it
    env.pop("RAY_ADDRESS", None)
    return env


@pytest.fixture
def cluster(tmp_path):
    """Two nodes of one CPU each on this machine; yields the head's address."""
    temp_dir = tempfile.mkdtemp(prefix="smx-ray-", dir="/tmp")  # Ray's socket paths must stay short
    port = _free_port()
    env = _env(tmp_path)
    node = ["--num-cpus", "1", "--memory", str(4 << 30), "--object-store-memory", str(100 << 20)]
    node += ["--disable-usage-stats", "--temp-dir", temp_dir]
    try:
        _ray("--head", "--port", str(port), "--include-dashboard", "false", *node, env=env)
        _ray("--address", f"127.0.0.1:{port}", *node, env=env)
        yield f"127.0.0.1:{port}"
    finally:
        _stop(temp_dir)


def _records(folder: Path) -> list[dict]:
    from smartx.evaluation.results import read_records

    return read_records(folder / "results.jsonl")


@needs_ray
@pytest.mark.slow
def test_a_two_node_cluster_gives_the_local_executors_records(tmp_path, cluster):
    """The user's commands, each in a fresh interpreter (Ray reads its settings at import)."""
    work = tmp_path / "work"
    two_easy_scenes(work / "scenes")
    env = _env(tmp_path)
    sweep_args = ["evaluate", "--scenes", "scenes", "--strategies", "none,random", "--budgets", "1"]
    sweep_args += ["--objects", "proxy", "--segmenter", "oracle", "--max-steps", "1"]
    run = lambda *args, **extra: subprocess.run(
        [sys.executable, "-m", "smartx.cli", *args],
        cwd=work,  # --scenes scenes: relative, as a user types it
        env={**env, **extra},
        capture_output=True,
        text=True,
        timeout=300,
    )
    local = run(*sweep_args, "--out", "local")
    assert local.returncode == 0, local.stderr
    # no --ray-address: Ray's own variable is honoured
    remote = run(*sweep_args, "--executor", "ray", "--out", "ray", RAY_ADDRESS=cluster)
    assert remote.returncode == 0, remote.stderr
    assert "warning" not in remote.stderr, remote.stderr  # one kind of machine, nothing missing
    nodes = subprocess.run(
        [sys.executable, "-c", "import ray; ray.init(); print(sum(n['Alive'] for n in ray.nodes()))"],
        env={**env, "RAY_ADDRESS": cluster},
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert nodes.stdout.split()[-1:] == ["2"], nodes.stdout + nodes.stderr
    here, there = _records(work / "local"), _records(work / "ray")
    assert len(there) == 4 and all(r["status"] == "ok" for r in there), [r.get("error") for r in there]
    same = ("key", "tp", "fp", "fn", "motions", "seed", "final_counts", "step_counts", "step_truth")
    strip = lambda recs: sorted(tuple(str(r[k]) for k in same) for r in recs)
    assert strip(here) == strip(there)
    assert all(r["host"] and r["scene"].startswith("scenes/") for r in there)


def test_ray_address_comes_from_the_option_then_ray_address(monkeypatch):
    monkeypatch.delenv("RAY_ADDRESS", raising=False)
    assert sweep.ray_address(None) is None
    monkeypatch.setenv("RAY_ADDRESS", "10.0.0.1:6379")
    assert sweep.ray_address(None) == "10.0.0.1:6379"
    assert sweep.ray_address("auto") == "auto"


def test_a_shipped_model_runs_from_a_content_addressed_copy(tmp_path, monkeypatch):
    from smartx.core.files import file_sha256

    model = tmp_path / "elsewhere.pt"
    model.write_bytes(b"weights")
    sha = file_sha256(model)
    seen = []
    monkeypatch.setattr(sweep, "run_job", lambda job: seen.append(job) or {})
    job = sweep.Job("s.json", "abc", "easy", "none", "-", EpisodeConfig(model="/not/on/this/node.pt"), None)
    for _ in range(2):  # the second finds the copy made by the first
        sweep.run_shipped_job(job, (sha, model.read_bytes()))
    copy = Path(seen[0].config.model)
    assert copy == Path(os.environ["SMARTX_CACHE"]) / "models" / f"{sha}.pt"
    assert copy.read_bytes() == b"weights" and seen[1].config.model == str(copy)


def test_a_shipped_scene_is_run_from_its_text_and_checked(tmp_path):
    spec = SceneSpec(objects=(ObjectSpec("mug", (0.0, 0.0, 0.041), (0.0, 0.0, 0.0, 1.0)),), level="easy")
    job = sweep.Job(
        "scenes/gone.json", "0" * 64, "easy", "none", "-", BASE, None, "proxy", scene_text=spec.to_json()
    )
    rec = sweep.run_job(job)  # the file is nowhere: the text is what runs, and its sha must agree
    assert rec["status"] == "failed" and "changed since the sweep started" in rec["error"]


def _rec(machine="x86_64", precision="fp32", runtime="torch", cpu="A"):
    return {
        "status": "ok",
        "host": {"machine": machine, "cpu": cpu, "bf16": precision == "bf16"},
        "segmenter": {"precision": precision, "runtime": runtime},
    }


def test_mixed_machine_kinds_are_named_in_one_warning():
    assert sweep.mixed_machines([_rec(cpu="A"), _rec(cpu="B")]) is None  # same kind, other CPU model
    said = sweep.mixed_machines([_rec(), _rec(), _rec(precision="bf16", cpu="Sapphire")])
    assert (
        said is not None and "2 on x86_64, precision fp32" in said and "1 on x86_64, precision bf16" in said
    )
    assert "Sapphire" in said
    assert sweep.mixed_machines([_rec(), _rec(runtime="openvino")]) is not None


def test_missing_episodes_name_what_an_incomplete_sweep_lacks():
    def r(scene, strategy, setting="t=2"):
        return {"scene_sha256": scene, "strategy": strategy, "setting": setting}

    meta = {"scenes": ["a", "b", "c"], "plan": {"strategies": ["smart", "random", "none"]}}
    said = sweep.missing_episodes([r("a", "smart"), r("b", "smart"), r("a", "random")], meta)
    assert said is not None
    assert "3 of 6 episodes have no record" in said and "no episode of none" in said
    full = [r(s, g) for s in "abc" for g in ("smart", "random", "none")]
    assert sweep.missing_episodes(full, meta) is None
