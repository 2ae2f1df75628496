"""Overlapped stages (``episode/overlap.py``): rendering, segmenting and lifting a look with
the segmenter in a worker thread gives what doing them one after the other gives, to the
bit, on a rendered hard YCB clutter with the shipped network (torch made to overlap, and
OpenVINO, which overlaps, where installed); an episode makes the same pushes and counts;
a segmenter's error still reaches the caller."""

from __future__ import annotations

import numpy as np
import pytest

from smartx.catalogue.classes import resolve_catalogue
from smartx.core.errors import SmartxError
from smartx.core.timer import Timer
from smartx.episode.loop import EpisodeConfig, run_episode
from smartx.episode.overlap import render_and_segment
from smartx.perception.segmentation.model import create
from smartx.sim.camera import CameraRig, view_points
from smartx.sim.config import BackendConfig, RigConfig
from smartx.sim.generate import generate_scene
from smartx.sim.scene import open_scene


class Wrapped:
    """The same segmenter, overlapping (``segments_while_rendering``) or not as asked."""

    def __init__(self, inner, overlap: bool) -> None:
        self.inner, self.name, self.uses_ground_truth = inner, inner.name, False
        self.segments_while_rendering = overlap

    def segment(self, observation):
        return self.inner.segment(observation)

    def describe(self) -> dict:
        return self.inner.describe()


@pytest.fixture(scope="module")
def ycb_set():
    return resolve_catalogue(None, "ycb")


@pytest.fixture(scope="module")
def unet():
    return create(runtime="torch")  # torch's path, which never overlaps (auto may pick OpenVINO)


@pytest.fixture(scope="module")
def hard(ycb_set):
    with open_scene("pybullet", BackendConfig(), ycb_set) as scene:
        return generate_scene(scene, "hard", 2024, object_set=ycb_set.object_set)


@pytest.mark.parametrize("runtime", ["torch", "openvino"])
def test_overlapped_look_is_the_sequential_look_to_the_bit(ycb_set, unet, hard, runtime):
    if runtime == "openvino":
        pytest.importorskip("openvino")
        seg = create(runtime="openvino")
        assert seg.segments_while_rendering
    else:
        assert not unet.segments_while_rendering  # torch waits for the GIL: made to overlap here
        seg = Wrapped(unet, overlap=True)
    rig = CameraRig.build(RigConfig())
    with open_scene("pybullet", BackendConfig(), ycb_set) as scene:
        scene.load(hard)
        timer = Timer("render", "segment", "lift_merge")
        obs, instances, points = render_and_segment(scene, rig, seg, timer)
        ref = scene.observe(rig)
    ref_instances = seg.segment(ref)
    assert [v.name for v in obs.views] == [c.name for c in rig.cameras]
    assert obs.object_classes == ref.object_classes and obs.renderer == ref.renderer
    for v, r in zip(obs.views, ref.views):
        for field in ("rgb", "depth", "seg", "T_world_cam"):
            assert np.array_equal(getattr(v, field), getattr(r, field), equal_nan=True), (v.name, field)
    assert sum(len(i) for i in instances) > 20  # a hard clutter: the comparison compares something
    for a, b in zip(instances, ref_instances, strict=True):
        for field in ("masks", "class_probs", "scores", "boxes", "fg_probs"):
            assert np.array_equal(getattr(a, field), getattr(b, field)), field
    for p, v in zip(points, ref.views, strict=True):
        assert np.array_equal(p, view_points(v), equal_nan=True)  # NaN: no depth
    assert all(timer.seconds[s] > 0 for s in ("render", "segment", "lift_merge"))


def test_an_episode_makes_the_same_pushes_and_counts_overlapped(ycb_set, unet, hard):
    cfg = EpisodeConfig(strategy="smart", threshold=0.0, stop_changes=0, max_steps=2, pictures=False)
    overlapped = run_episode(hard, cfg, catalogue=ycb_set, segmenter=Wrapped(unet, overlap=True))
    sequential = run_episode(hard, cfg, catalogue=ycb_set, segmenter=Wrapped(unet, overlap=False))
    keys = ("push", "counts", "look_counts", "objects", "max_uncertainty", "uncertainty_total")
    assert [s["push"] for s in overlapped["steps"]].count(None) < len(overlapped["steps"])
    assert [{k: s[k] for k in keys} for s in overlapped["steps"]] == [
        {k: s[k] for k in keys} for s in sequential["steps"]
    ]
    assert overlapped["final_counts"] == sequential["final_counts"]


def test_a_segmenter_error_in_the_worker_reaches_the_caller(ycb_set, hard):
    class Failing:
        name, uses_ground_truth, segments_while_rendering = "failing", False, True

        def segment(self, observation):
            raise SmartxError(f"view {observation.views[0].name}: no")

    rig = CameraRig.build(RigConfig(width=96, height=72))
    with open_scene("pybullet", BackendConfig(), ycb_set) as scene:
        scene.load(hard)
        with pytest.raises(SmartxError, match="view overhead: no"):
            render_and_segment(scene, rig, Failing(), Timer())


def test_a_forked_child_gets_its_own_worker():
    """A child forked after a look (a gym vector env) would otherwise queue to a thread it lacks."""
    import os

    from smartx.episode import overlap

    overlap._worker().submit(int).result()  # the parent's worker exists
    pid = os.fork()
    if pid == 0:  # the child: exit 0 once its worker ran something, never back into pytest
        try:
            os._exit(0 if overlap._worker().submit(lambda: 7).result(timeout=20) == 7 else 1)
        finally:
            os._exit(2)
    _, status = os.waitpid(pid, 0)
    assert os.waitstatus_to_exitcode(status) == 0
