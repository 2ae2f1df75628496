"""Settling after a push stops at rest (and says when it hit the cap),
bodies that left the table are not simulated, scene generation keeps its own settling,
evaluate's workers run one thread each, and ``bench --compare`` refuses what it cannot
compare. Behaviour only: speed itself is measured by ``smartx bench``, never by a test."""

from __future__ import annotations

import math

import pytest

from smartx.catalogue.classes import Catalogue
from smartx.core.errors import SmartxError
from smartx.evaluation.bench import push_rows
from smartx.sim.config import BackendConfig
from smartx.sim.generate import generate_scene
from smartx.sim.pushing import remove_fallen
from smartx.sim.scene import ObjectSpec, Push, SceneSpec, open_scene

PROXY = Catalogue("proxy")


def _resting(name: str, x: float, y: float) -> ObjectSpec:
    return ObjectSpec(name, (x, y, PROXY.geometry(name).half_extents[2] + 0.0005), (0.0, 0.0, 0.0, 1.0))


def _open(backend: str, **kw):
    if backend == "mujoco":
        pytest.importorskip("mujoco")
    return open_scene(
        backend, BackendConfig(renderer="tiny" if backend == "pybullet" else "auto", **kw), PROXY
    )


def _settle_after_push(scene) -> int:
    return scene.settle_after_push() if hasattr(scene, "settle_after_push") else scene.settle()


@pytest.mark.parametrize("backend", ["pybullet", "mujoco"])
def test_settling_after_a_push_stops_at_rest_well_before_the_cap(backend):
    with _open(backend) as s:
        s.load(
            SceneSpec(
                objects=(_resting("sugar_box", 0.0, 0.0), _resting("foam_brick", 0.3, 0.25)),
                object_set="proxy",
            )
        )
        s.settle()
        result = s.push(Push(start=(-0.1, 0.0), angle=0.0, distance=0.12))
        assert result.executed, result.reason
        assert 0 < result.settle_steps < s.config.settle_max_steps / 4
        at_stop = {o.id: o.position for o in s.object_states()}
        s.step(240)  # one more simulated second: nothing was still moving
        for o in s.object_states():
            assert math.dist(o.position, at_stop[o.id]) < 0.002


def test_settling_does_not_stop_while_an_object_still_falls():
    with _open("pybullet") as s:
        s.load(
            SceneSpec(
                objects=(ObjectSpec("foam_brick", (0.0, 0.0, 0.3), (0.0, 0.0, 0.0, 1.0)),), object_set="proxy"
            )
        )
        steps = s.settle_after_push()
        assert steps > 50  # a 0.3 m fall alone takes 60 steps at 240 Hz
        (z,) = [o.position[2] for o in s.object_states()]
        assert (
            z < PROXY.geometry("foam_brick").half_extents[2] + 0.01
        )  # it stopped on the table, not in the air


def test_the_settle_cap_is_reported_by_the_step_count_and_by_bench():
    with _open("pybullet", settle_max_steps=16) as s:
        spec = SceneSpec(
            objects=(ObjectSpec("foam_brick", (0.0, 0.0, 0.3), (0.0, 0.0, 0.0, 1.0)),), object_set="proxy"
        )
        s.load(spec)
        assert s.settle_after_push() == 16  # still falling at the cap: the cap's count comes back
        rows = {r.what: r for r in push_rows(s, [spec], "gripper", "pybullet")}
    capped = rows["settle after a push reached the cap (gripper)"]
    assert capped.unit == "share" and capped.median_s == 1.0 and capped.runs == 3
    timed = rows["one push + settle (gripper)"]
    assert timed.runs == 3 and 0 < timed.median_s < 60


def test_a_body_off_the_table_is_frozen_and_still_reported_as_fallen():
    with _open("pybullet") as s:
        s.load(
            SceneSpec(
                objects=(
                    _resting("sugar_box", 0.0, 0.0),
                    ObjectSpec("foam_brick", (0.9, 0.0, -0.2), (0, 0, 0, 1)),
                ),
                object_set="proxy",
            )
        )
        assert s.settle_after_push() < 100  # not waited for
        before = {o.id: o.position for o in s.object_states()}
        s.step(100)
        assert s.object_states()[1].position == pytest.approx(before[1], abs=1e-9)  # not simulated any more
        fallen = remove_fallen(s, s.workspace)
        assert [o.class_name for o in fallen] == ["foam_brick"]
        assert [o.class_name for o in s.object_states()] == ["sugar_box"]


@pytest.mark.parametrize("backend", ["pybullet", "mujoco"])
def test_scene_generation_keeps_its_own_settling(backend, monkeypatch):
    """Scenes stay byte-identical for a seed: generation never uses the post-push rule."""
    with _open(backend) as s:
        if hasattr(s, "settle_after_push"):
            monkeypatch.setattr(
                s, "settle_after_push", lambda: pytest.fail("generation used the post-push settling")
            )
        spec = generate_scene(s, "easy", 3, object_set="proxy")
    assert spec.objects


def test_evaluate_workers_start_with_one_thread_each():
    import multiprocessing as mp
    from concurrent.futures import ProcessPoolExecutor

    from smartx.evaluation.sweep import THREAD_ENV, _one_thread_env, _worker_init

    with (
        ProcessPoolExecutor(
            max_workers=1, mp_context=mp.get_context("spawn"), initializer=_worker_init
        ) as pool,
        _one_thread_env(),
    ):
        env, torch_threads, cv2_threads = pool.submit(_threads_seen).result()
    assert env == {k: "1" for k in THREAD_ENV}
    assert torch_threads in (None, 1) and cv2_threads in (None, 1)


def _threads_seen():
    import os

    from smartx.evaluation.sweep import THREAD_ENV

    try:
        import torch

        t = torch.get_num_threads()
    except ImportError:
        t = None
    try:
        import cv2

        c = cv2.getNumThreads()
    except ImportError:
        c = None
    return {k: os.environ.get(k) for k in THREAD_ENV}, t, c


def test_bench_compare_refuses_a_folder_that_is_no_checkout(tmp_path):
    from smartx.evaluation.bench_compare import resolve_ref

    with pytest.raises(SmartxError, match="not a smartx checkout"):
        resolve_ref(str(tmp_path), tmp_path)
    with pytest.raises(SmartxError, match="neither a smartx checkout folder nor a git revision"):
        resolve_ref("no-such-revision-xyz", tmp_path)


def test_bench_compare_bad_ref_is_one_error_line_and_exit_2(tmp_path):
    import subprocess
    import sys

    r = subprocess.run(
        [sys.executable, "-m", "smartx.cli", "bench", "--compare", str(tmp_path / "missing")],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 2
    assert r.stderr.strip().startswith("error:") and len(r.stderr.strip().splitlines()) == 1


def test_bench_steps_take_the_next_scene_when_smart_cannot_push(monkeypatch):
    """A scene where every push is refused must not end bench in a traceback."""
    import smartx.episode.loop as episode
    import smartx.evaluation.bench as bench
    import smartx.perception.segmentation.registry as registry

    seeds = []
    monkeypatch.setattr(
        bench, "generate_scene", lambda scene, level, seed, object_set=None: seeds.append(seed) or seed
    )

    class FakeSegmenter:
        def describe(self):
            return {"name": "fake"}

    monkeypatch.setattr(registry, "open_segmenter", lambda *a, **k: FakeSegmenter())
    timings = {
        "render": 0.3,
        "segment": 0.5,
        "lift_merge": 0.1,
        "uncertainty": 0.1,
        "answer": 0.02,  # bench's episodes answer with the object map
        "decide": 0.01,
        "push_settle": 0.4,
    }
    pushes = {2024: None, 2025: {"start": [0, 0]}}
    monkeypatch.setattr(
        episode,
        "run_episode",
        lambda spec, cfg, **k: {"steps": [{"push": pushes.get(spec), "timings": timings}]},
    )
    monkeypatch.setattr(
        bench,
        "fixed_look_rows",
        lambda backend, spec, *a: [bench.BenchRow(f"fixed look of {spec}", backend, 0.05, 1)],
    )
    rows = bench.step_rows("pybullet", 2, None, objects="proxy")
    assert seeds == [2024, 2025]
    assert {r.what: r.median_s for r in rows}["step: push + settle"] == 0.4
    assert rows[-1].what == "fixed look of 2025"  # the scene the steps were timed on

    pushes[2025] = None
    seeds.clear()
    with pytest.raises(SmartxError, match="no executable push"):
        bench.step_rows("pybullet", 2, None, objects="proxy")
    assert seeds == [2024, 2025, 2026]


def test_the_fixed_look_row_times_the_same_views_every_time():
    """bench's segmenter row on one look: every call sees the same views, so two
    segmenters compared side by side are timed on the same input."""
    from smartx.evaluation.bench import fixed_look_rows
    from smartx.sim.camera import CameraRig
    from smartx.sim.config import RigConfig

    seen = []

    class Recorder:
        def segment(self, obs):
            seen.append([v.rgb.tobytes() for v in obs.views])
            return []

        def describe(self):
            return {"name": "recorder"}

    spec = SceneSpec(objects=(ObjectSpec("mug", (0.0, 0.0, 0.041), (0.0, 0.0, 0.0, 1.0)),))
    rig = CameraRig.build(RigConfig(cameras=2, width=64, height=48))
    (row,) = fixed_look_rows("pybullet", spec, PROXY, {"torch": Recorder()}, rig, 3)
    assert len(seen) == 4 and all(s == seen[0] for s in seen)  # a warm-up and three timed calls
    assert (
        row.what == "segment one 640x480 view, one fixed look (recorder)"
        and row.target_s == 0.06
        and row.median_s >= 0
    )


def test_bench_times_two_runtimes_in_turns_and_prints_their_ratio(monkeypatch):
    """``bench --runtime torch,openvino``: the runtimes' episodes alternate on one scene, each
    stage gets a row per runtime, and the table ends with each stage's ratio."""
    import io

    from rich.console import Console

    import smartx.episode.loop as episode
    import smartx.evaluation.bench as bench
    import smartx.perception.segmentation.registry as registry

    monkeypatch.setattr(bench, "generate_scene", lambda scene, level, seed, object_set=None: seed)

    class FakeSegmenter:
        def __init__(self, runtime):
            self.runtime = runtime

        def describe(self):
            return {"name": "fake"}

    monkeypatch.setattr(registry, "open_segmenter", lambda *a, runtime, **k: FakeSegmenter(runtime))
    ran = []

    def run_episode(spec, cfg, segmenter, **k):
        ran.append(segmenter.runtime)
        segment = 0.5 if segmenter.runtime == "torch" else 0.2
        timings = dict(
            render=0.3,
            segment=segment,
            lift_merge=0.1,
            uncertainty=0.1,
            answer=0.02,  # bench's episodes answer with the object map
            decide=0.01,
            push_settle=0.4,
        )
        return {"steps": [{"push": {"start": [0, 0]}, "timings": timings}]}

    monkeypatch.setattr(episode, "run_episode", run_episode)
    monkeypatch.setattr(bench, "fixed_look_rows", lambda *a: [])
    rows = bench.step_rows("pybullet", 2, None, objects="proxy", runtimes=("torch", "openvino"))
    assert ran == ["torch", "openvino", "torch", "openvino"]
    segment = {r.runtime: r.median_s for r in rows if r.what == "step: segment 5 views (fake)"}
    assert segment == {"torch": 0.5, "openvino": 0.2}
    out = io.StringIO()
    bench.print_table(rows, Console(file=out, width=200))
    text = out.getvalue()
    assert "step: segment 5 views (fake): torch/openvino = 2.50x" in text and "CPU flags:" in text
