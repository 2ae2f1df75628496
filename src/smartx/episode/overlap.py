"""Render, segment and lift a look with the stages overlapped on two cores.

pybullet holds the GIL while it renders; an OpenVINO inference does not. So a worker
thread segments each view while this thread renders the next one, then this thread lifts
the views while the worker finishes the last. The views, instances and points are those of
rendering every view, then segmenting, then lifting (``tests/episode/test_overlap.py``).
Only a segmenter that declares ``segments_while_rendering`` (the unet on a CPU with
OpenVINO) is run so; the others see the whole observation at once, after it rendered.
Measured: docs/experiments/runtime.md, "Overlapped stages".
"""

from __future__ import annotations

import os
from concurrent.futures import ThreadPoolExecutor
from dataclasses import replace
from functools import cache

import numpy as np

from smartx.core.timer import Timer
from smartx.sim.camera import CameraRig, view_points
from smartx.sim.scene import Observation, Scene


def render_and_segment(
    scene: Scene, rig: CameraRig, segmenter, timer: Timer
) -> tuple[Observation, tuple, tuple[np.ndarray, ...]]:
    """The observation, each view's instances and each view's points (world frame), timed
    as ``render``, ``lift_merge`` and ``segment`` (overlapped: what segmenting still
    needed once the views were rendered and lifted, so the stages sum to the wall time)."""
    if not getattr(segmenter, "segments_while_rendering", False) or len(rig.cameras) < 2:
        with timer("render"):
            obs = scene.observe(rig)
        with timer("segment"):
            instances = tuple(segmenter.segment(obs))
        with timer("lift_merge"):
            points = tuple(view_points(v) for v in obs.views)
        return obs, instances, points
    looks, pending = [], []
    try:
        with timer("render"):
            for camera in rig.cameras:  # one camera at a time: its own observation, the same pixels
                look = scene.observe(replace(rig, cameras=(camera,)))
                looks.append(look)
                pending.append(_worker().submit(segmenter.segment, look))
        views = tuple(look.views[0] for look in looks)
        with timer("lift_merge"):
            points = tuple(view_points(v) for v in views)
        with timer("segment"):
            instances = tuple(p.result()[0] for p in pending)  # a segmenter's error is raised here
    finally:  # a failed render or segmenter: the views not begun are not segmented
        for p in pending:
            p.cancel()
    obs = Observation(views=views, renderer=looks[0].renderer, object_classes=looks[0].object_classes)
    return obs, instances, points


@cache
def _worker() -> ThreadPoolExecutor:
    """One thread for the process, kept: a fresh thread for each look made the look 9 %
    slower with OpenVINO in a probe on a loaded machine (docs/experiments/runtime.md)."""
    return ThreadPoolExecutor(1, thread_name_prefix="smartx-segment")


os.register_at_fork(after_in_child=_worker.cache_clear)  # a forked child has none of its threads
