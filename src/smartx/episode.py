"""The exploration loop: observe -> segment -> recognise -> uncertainty -> decide -> push.

An episode ends when the strategy stops (max uncertainty under the threshold, a spent
budget, or the step cap); its result is the last step's counts. Everything an episode
did is recorded: config, seeds, per-step counts, pushes, uncertainty maxima, timings.
"""

from __future__ import annotations

import hashlib
import json
import time
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Any, Callable

import numpy as np

from . import __version__
from .camera import CameraRig, RigConfig, TopDownGrid, height_map, view_points
from .errors import SmartxError
from .pushing import edge_safe_push, remove_fallen
from .scene import BackendConfig, Push, SceneSpec, ground_truth_counts, open_scene

MAX_PUSH_RETRIES = 3  # a push the robot cannot execute: mask its start region and ask again


@dataclass(frozen=True)
class EpisodeConfig:
    strategy: str = "smart"
    threshold: float = 0.8  # on the window-mean uncertainty scale of uncertainty.py
    max_steps: int = 20
    budget: int | None = None  # fixed number of pushes (random baselines)
    segmenter: str = "auto"  # auto: the shipped model with YCB objects, the oracle with proxies
    model: str | None = None  # checkpoint for the unet segmenter; None = the shipped one
    seed: int = 0
    backend: str = "pybullet"
    backend_config: BackendConfig = BackendConfig()
    rig: RigConfig = RigConfig()
    merge_h: float | None = None  # None = recognition's default
    fusion: str = "v2"  # how partitions become objects: v2 | paper (recognition.FUSIONS)
    noise_seed: int | None = None  # the segmenter's seed (oracle noise); None: ``seed``. Sweeps give every episode the user's seed
    lam: float = 0.1  # disagreement weight (paper eq. 5)
    eta: float = 0.5  # validity weight (paper eq. 8)
    pictures: bool = True

    def __post_init__(self) -> None:
        if not 0 <= self.threshold < 100:
            raise SmartxError(f"--threshold must be in [0, 100) (0: never stop on uncertainty), got {self.threshold}")
        if not 0 <= self.max_steps <= 200:
            raise SmartxError(f"--max-steps must be in 0..200, got {self.max_steps}")
        if self.budget is not None and self.budget < 0:
            raise SmartxError(f"--budget must be non-negative, got {self.budget}")
        from .recognition import FUSIONS

        if self.fusion not in FUSIONS:
            raise SmartxError(f"unknown --fusion {self.fusion!r}; use one of {', '.join(FUSIONS)}")

    @property
    def segmenter_seed(self) -> int:
        """The oracle's noise seed: with the observation's content it fixes the noise, so one
        view gives one output whichever strategy (and episode seed) produced it."""
        return self.seed if self.noise_seed is None else self.noise_seed

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["backend_config"] = {k: (str(v) if isinstance(v, Path) else v) for k, v in d["backend_config"].items()}
        return d


def episode_seed(scene_sha: str, strategy: str, setting: str, seed: int) -> int:
    """Per-episode seed: stable for a (scene, strategy, setting, seed) and independent across them."""
    digest = hashlib.sha256(f"{scene_sha}|{strategy}|{setting}|{seed}".encode()).digest()
    return int.from_bytes(digest[:4], "little")


def run_episode(
    spec: SceneSpec,
    config: EpisodeConfig,
    out: Path | None = None,
    catalogue=None,
    segmenter=None,
    on_step: Callable[[int, dict], None] | None = None,
) -> dict[str, Any]:
    """Run one episode on ``spec``; returns the episode record (and writes it under ``out``)."""
    from .catalogue import check_scene_objects, resolve_catalogue
    from .recognition import RecognitionConfig, recognise
    from .segmentation.registry import open_segmenter
    from .strategies.base import StepContext, StrategyConfig, create_strategy
    from .uncertainty import UncertaintyConfig, uncertainty_map

    cat = catalogue or resolve_catalogue()
    check_scene_objects(cat, spec.object_set, f"the scene (level {spec.level}, seed {spec.seed})")
    strategy_config = StrategyConfig(threshold=config.threshold, max_steps=config.max_steps, budget=config.budget, eta=config.eta, seed=config.seed)
    strategy = create_strategy(config.strategy, strategy_config)
    from .breakdown import recognition_breakdown, truth_objects

    seg = segmenter or open_segmenter(config.segmenter, cat, model=config.model, seed=config.segmenter_seed)
    rec_cfg = RecognitionConfig(fusion=config.fusion) if config.merge_h is None else RecognitionConfig(h=config.merge_h, fusion=config.fusion)
    unc_cfg = UncertaintyConfig(lam=config.lam)
    rig = CameraRig.build(config.rig)
    grid = TopDownGrid()
    rng = np.random.default_rng(config.seed)
    steps: list[dict[str, Any]] = []
    pushes: list[Push] = []
    pictures: list[str] = []
    if out is not None:
        out.mkdir(parents=True, exist_ok=True)
    t_episode = time.perf_counter()
    with open_scene(config.backend, config.backend_config, cat) as scene:
        scene.load(spec)
        # The episode's GROUND TRUTH is the clutter it started with: an object pushed off
        # the table is a miss, so no strategy gains by pushing hard objects away.
        truth_start = ground_truth_counts(scene, spec.workspace)
        truth_ids = truth_objects(scene, spec.workspace)  # the same clutter, by object: what the breakdown scores against
        lost: list[dict[str, Any]] = []
        step = 0
        while True:
            timings: dict[str, float] = {}
            t = time.perf_counter()
            obs = scene.observe(rig)
            timings["render"] = time.perf_counter() - t
            lost_before = len(lost)  # objects off the table when this step looked
            t = time.perf_counter()
            instances = seg.segment(obs)
            timings["segment"] = time.perf_counter() - t
            t = time.perf_counter()
            points = [view_points(v) for v in obs.views]  # lifted once, shared by both stages
            recognition = recognise(obs.views, instances, rec_cfg, spec.workspace, points)
            timings["lift_merge"] = time.perf_counter() - t
            t = time.perf_counter()
            unc = uncertainty_map(obs.views, instances, grid, unc_cfg, points, recognition)
            hmap = height_map(obs.views[:1], grid, points[:1])  # the overhead camera's height map (paper eq. 7)
            timings["uncertainty"] = time.perf_counter() - t
            # SCORING ONLY, after recognition: what kind of error each wrong object is
            errors = recognition_breakdown(recognition, obs.views, instances, truth_ids)
            occupied = hmap > strategy_config.occupied_height
            blocked = np.zeros(grid.shape, bool)
            edge_map = None  # every view's height map: the overhead alone misses the table's edges
            failures: list[dict[str, Any]] = []
            decide_time = 0.0
            push_time = 0.0
            decision = None
            for attempt in range(MAX_PUSH_RETRIES + 1):
                ctx = StepContext(
                    observation=obs,
                    instances=tuple(instances),
                    recognition=recognition,
                    uncertainty=unc,
                    height_map=hmap,
                    grid=grid,
                    workspace=spec.workspace,
                    step=step,
                    previous_pushes=tuple(pushes),
                    rng=rng,
                    blocked=blocked,
                )
                t = time.perf_counter()
                decision = strategy.decide(ctx)
                decide_time += time.perf_counter() - t
                if decision.push is None:
                    break
                # Every strategy's push alike: shortened or refused where it would drive
                # what the views show ahead of it over the table's edge (never the ground truth).
                if edge_map is None:
                    edge_map = height_map(obs.views, grid, points)
                edge = edge_safe_push(decision.push, edge_map, grid, spec.workspace)
                if edge.push is None:
                    failures.append({"push": _push_dict(decision.push), "reason": edge.reason})
                    blocked = blocked | _disc(grid, decision.push.start, 0.03)
                    continue
                if edge.push is not decision.push:
                    decision = replace(decision, push=edge.push, reason=f"{decision.reason}; {edge.reason}")
                t = time.perf_counter()
                result = scene.push(decision.push)
                push_time += time.perf_counter() - t
                if result.executed:
                    pushes.append(decision.push)
                    # bodies that left the table leave the simulation; scored as misses
                    lost += [{"step": step, "id": o.id, "class": o.class_name, "position": [round(v, 4) for v in o.position]} for o in remove_fallen(scene, spec.workspace)]
                    break
                failures.append({"push": _push_dict(decision.push), "reason": result.reason})
                blocked = blocked | _disc(grid, decision.push.start, 0.03)
            else:
                decision = replace(decision, push=None, reason=f"no executable push after {MAX_PUSH_RETRIES + 1} tries")
            timings["decide"] = decide_time
            timings["push_settle"] = push_time
            executed = decision.push if (decision.push is not None and pushes and pushes[-1] is decision.push) else None
            record = {
                "step": step,
                "counts": dict(sorted(recognition.counts.items())),
                "objects_recognised": int(sum(recognition.counts.values())),
                "ground_truth": truth_start,
                "objects_lost": lost_before,
                "breakdown": errors.to_dict(),
                "unconfirmed": len(recognition.unconfirmed),
                "objects": [
                    {"class": o.class_name, "views": o.views, "agreement": round(o.agreement, 3), "kind": v.kind, "true_class": v.owner_class}
                    for o, v in zip(recognition.objects, errors.objects)
                ],
                # the stop rule's quantity: the highest gripper-window mean of U
                "max_uncertainty": float(decision.peak_uncertainty if decision.peak_uncertainty is not None else unc.total.max()),
                "max_cell_uncertainty": float(unc.total.max()),
                # candidates for other stop rules, scored afterwards from the records:
                # the map's integral (m^2 x scale) and its mean over occupied cells
                "uncertainty_total": float(unc.total.sum() * grid.resolution**2),
                "uncertainty_mean_occupied": float(unc.total[occupied].mean()) if occupied.any() else 0.0,
                "push": _push_dict(executed) if executed else None,
                "reason": decision.reason,
                "failed_pushes": failures,
                "timings": {k: round(v, 4) for k, v in timings.items()},
            }
            if out is not None and config.pictures:
                from .pictures import step_picture

                name = f"step_{step:02d}.png"
                step_picture(out / name, obs, unc, grid, decision, executed is not None)
                pictures.append(name)
                record["picture"] = name
            steps.append(record)
            if on_step:
                on_step(step, record)
            if executed is None:
                break
            step += 1
        truth_end = ground_truth_counts(scene, spec.workspace)
        renderer = scene.renderer
    final = steps[-1]["counts"]
    from .metrics import score_counts

    score = score_counts(final, truth_start)
    episode = {
        "smartx_version": __version__,
        "scene": {"level": spec.level, "seed": spec.seed, "sha256": spec.sha256(), "object_set": spec.object_set, "settled_by": spec.backend},
        "config": config.to_dict(),
        "backend": config.backend,
        "renderer": renderer,
        "object_set": cat.object_set,
        "segmenter": seg.describe(),
        "strategy": config.strategy,
        "steps": steps,
        "pushes": len(pushes),
        "final_counts": final,
        "ground_truth": truth_start,
        "ground_truth_on_table": truth_end,
        "objects_lost": len(lost),
        "lost_objects": lost,
        "score": {"tp": score.tp, "fp": score.fp, "fn": score.fn, "precision": score.precision, "recall": score.recall, "f1": score.f1},
        "breakdown": steps[-1]["breakdown"],
        "seconds": round(time.perf_counter() - t_episode, 3),
    }
    if out is not None:
        from .scenes import write_atomic

        write_atomic(out / "episode.json", json.dumps(episode, indent=1, sort_keys=True) + "\n")
    return episode


def _push_dict(push: Push) -> dict[str, Any]:
    return {"start": [round(v, 5) for v in push.start], "angle": round(push.angle, 5), "distance": round(push.distance, 5), "end": [round(v, 5) for v in push.end]}


def _disc(grid: TopDownGrid, xy: tuple[float, float], radius: float) -> np.ndarray:
    rows, cols = grid.shape
    r, c, _ = grid.cells(np.array([xy]))
    rr, cc = np.ogrid[:rows, :cols]
    return (rr - r[0]) ** 2 + (cc - c[0]) ** 2 <= (radius / grid.resolution) ** 2
