"""Soak (not in the default suite: ``bash scripts/test.sh -m soak tests/evaluation/test_soak.py``):
a sweep killed (SIGKILL of the whole process group, or SIGTERM) and restarted at random
points ends with exactly the records of an uninterrupted run."""

import os
import random
import signal
import subprocess
import sys
import time

import pytest

from smartx.evaluation.results import read_records
from smartx.evaluation.sweep import report_records
from smartx.sim.scene import ObjectSpec, SceneSpec

pytestmark = pytest.mark.soak

KILLS = int(os.environ.get("SMARTX_SOAK_KILLS", "8"))


def _scenes(folder):
    folder.mkdir()
    for i in range(3):
        x = 0.06 * i
        spec = SceneSpec(
            objects=(
                ObjectSpec("sugar_box", (x, 0.0, 0.025), (0.7071068, 0.0, 0.0, 0.7071068)),
                ObjectSpec("softball", (x + 0.1, 0.05, 0.048), (0.0, 0.0, 0.0, 1.0)),
                ObjectSpec("mug", (x - 0.1, -0.05, 0.041), (0.0, 0.0, 0.0, 1.0)),
            ),
            level="easy",
            seed=i,
        )
        (folder / f"scene_{i:04d}.json").write_text(spec.to_json())
    return folder


def _start(scenes, out, workers):
    env = {k: v for k, v in os.environ.items() if k != "SMARTX_YCB_ROOT"}
    args = [
        "evaluate",
        "--scenes",
        str(scenes),
        "--strategies",
        "none,smart,random",
        "--thresholds",
        "0.6",
        "--cameras",
        "1",
        "--max-steps",
        "2",
    ]
    args += ["--segmenter", "oracle", "--objects", "proxy", "--workers", str(workers), "--out", str(out)]
    return subprocess.Popen(
        [sys.executable, "-m", "smartx.cli", *args],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
        start_new_session=True,
    )


def _essence(records):
    keep = (
        "key",
        "status",
        "tp",
        "fp",
        "fn",
        "motions",
        "final_counts",
        "ground_truth",
        "step_counts",
        "step_truth",
        "seed",
        "config",
    )
    return sorted(tuple(repr(r.get(k)) for k in keep) for r in records)


def test_a_sweep_killed_and_restarted_at_random_points_ends_with_an_uninterrupted_runs_records(tmp_path):
    scenes = _scenes(tmp_path / "scenes")
    t = time.monotonic()
    ref = _start(scenes, tmp_path / "ref", 1)
    assert ref.wait(600) == 0, ref.stderr.read()
    full = time.monotonic() - t
    reference, _ = report_records(tmp_path / "ref")

    rng = random.Random(int(os.environ.get("SMARTX_SOAK_SEED", "16")))
    out = tmp_path / "out"
    kills = 0
    while True:
        proc = _start(scenes, out, rng.choice([1, 2]))
        if kills < KILLS:
            try:
                proc.wait(rng.uniform(0.3, full))  # finished before the kill: done
            except subprocess.TimeoutExpired:
                if rng.random() < 0.5:
                    os.killpg(proc.pid, signal.SIGKILL)  # a crash: no handler runs, a line may be torn
                else:
                    proc.send_signal(signal.SIGTERM)  # a polite stop: the workers are stopped too
                proc.wait(120)
                kills += 1
                continue
        assert proc.wait(600) == 0, proc.stderr.read()
        break

    assert kills >= 1
    records, _ = report_records(out)
    assert _essence(records) == _essence(reference)
    raw = read_records(out / "results.jsonl")
    assert len({r["key"] for r in raw}) == len(reference)  # nothing of another key crept in
    assert (out / "results.jsonl").read_bytes().endswith(b"\n")
