"""``smartx evaluate``: every (scene, strategy, setting) episode, resumable, in parallel.

Records go to ``results.jsonl``, one JSON line per finished episode, appended as each
episode finishes: a crash or Ctrl-C loses only the episodes in flight, and a rerun
skips what is recorded. Baselines that push a fixed number of times get, by default,
the mean number of pushes ``smart`` used at the same threshold (equal effort).
"""

from __future__ import annotations

import hashlib
import json
import os
import traceback
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Any, Callable, Iterable

from . import __version__
from .episode import EpisodeConfig, episode_seed
from .errors import SmartxError
from .results import SweepLock, append_record, heal_tail, of_config, read_records

BUDGETED = ("random", "sce-random")


@dataclass(frozen=True)
class Job:
    scene_path: str
    scene_sha: str
    level: str
    strategy: str
    setting: str
    config: EpisodeConfig
    ycb_root: str | None
    objects: str = "ycb"  # ycb | proxy (resolve_catalogue)
    config_hash: str = ""  # everything else that changes the episode (config_hash)
    fingerprint: str = ""  # the sweep config it belongs to (config_fingerprint)

    @property
    def key(self) -> str:
        # the config hash too: a record made under another seed, step cap or model never
        # stands in for this episode
        return f"{self.scene_sha}|{self.strategy}|{self.setting}|{self.config_hash}"


@dataclass(frozen=True)
class SweepPlan:
    strategies: tuple[str, ...]
    thresholds: tuple[float, ...] = (0.6,)
    cameras: tuple[int, ...] = (5,)
    budgets: tuple[int, ...] | None = None  # None: match smart's mean pushes per setting


def find_scenes(folder: Path) -> list[Path]:
    folder = Path(folder)
    if not folder.is_dir():
        raise SmartxError(f"--scenes {folder} is not a folder")
    paths = sorted(p for p in folder.rglob("*.json") if not p.name.startswith("."))
    if not paths:
        raise SmartxError(f"--scenes {folder} holds no scene files (*.json)")
    return paths


def setting_label(threshold: float | None, cameras: int, budget: int | None = None) -> str:
    parts = []
    if threshold is not None:
        parts.append(f"t={threshold:g}")
    if budget is not None:
        parts.append(f"budget={budget}")
    if cameras != 5:
        parts.append(f"cameras={cameras}")
    return ",".join(parts) or "-"


def config_fingerprint(config: EpisodeConfig, object_set: str, model_sha: str | None) -> str:
    """What must agree for records to share a table: all but strategy and its setting
    (the base seed too: two seeds' episodes of one scene are not one sample)."""
    d = config.to_dict()
    for k in ("strategy", "threshold", "budget", "pictures", "model"):
        d.pop(k)
    d["rig"].pop("cameras")
    d.update(object_set=object_set, model_sha=model_sha, smartx_version=__version__)
    return _digest(d)


def config_hash(config: EpisodeConfig, object_set: str, model_sha: str | None) -> str:
    """Everything that changes one episode: its whole config (seed included), the object
    set, the model's bytes (not its path) and the smartx version."""
    d = config.to_dict()
    for k in ("pictures", "model"):
        d.pop(k)
    d.update(object_set=object_set, model_sha=model_sha, smartx_version=__version__)
    return _digest(d)


def _digest(d: dict) -> str:
    return hashlib.sha256(json.dumps(d, sort_keys=True, default=str).encode()).hexdigest()[:16]


def file_sha(path: str | Path | None) -> str | None:
    if path is None or not Path(path).exists():
        return None
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()[:16]


_SEGMENTERS: dict[tuple, Any] = {}


def run_job(job: Job) -> dict[str, Any]:
    """One episode as a results record; failures are records too, never exceptions."""
    from .catalogue import resolve_catalogue
    from .episode import run_episode
    from .scene import SceneSpec
    from .segmentation.registry import open_segmenter

    base = {
        "key": job.key,
        "fingerprint": job.fingerprint,
        "config_hash": job.config_hash,
        "scene": job.scene_path,
        "scene_sha256": job.scene_sha,
        "level": job.level,
        "strategy": job.strategy,
        "setting": job.setting,
    }
    try:
        spec = SceneSpec.load(job.scene_path)
        cat = resolve_catalogue(job.ycb_root, job.objects)
        cache_key = (job.config.segmenter, job.config.model, cat.object_set, job.config.seed if job.config.segmenter == "oracle" else None)
        if cache_key not in _SEGMENTERS:  # loading a model per episode would dominate short episodes
            _SEGMENTERS[cache_key] = open_segmenter(job.config.segmenter, cat, model=job.config.model, seed=job.config.seed)
        episode = run_episode(spec, job.config, out=None, catalogue=cat, segmenter=_SEGMENTERS[cache_key])
    except SmartxError as e:
        return {**base, "status": "failed", "error": str(e), "traceback": traceback.format_exc()}
    except Exception as e:  # a crash in one episode must not end the sweep
        return {**base, "status": "failed", "error": f"{type(e).__name__}: {e}", "traceback": traceback.format_exc()}
    s = episode["score"]
    return {
        **base,
        "status": "ok",
        "tp": s["tp"],
        "fp": s["fp"],
        "fn": s["fn"],
        "motions": episode["pushes"],
        "final_counts": episode["final_counts"],
        "ground_truth": episode["ground_truth"],
        "max_uncertainty": [st["max_uncertainty"] for st in episode["steps"]],
        # what each step counted and what was there: any prefix of the episode can be scored
        "step_counts": [st["counts"] for st in episode["steps"]],
        "step_truth": [st["ground_truth"] for st in episode["steps"]],
        "step_uncertainty": {k: [st[k] for st in episode["steps"]] for k in ("uncertainty_total", "uncertainty_mean_occupied")},
        "seconds": episode["seconds"],
        "seed": job.config.seed,
        "config": episode["config"],
        "backend": episode["backend"],
        "renderer": episode["renderer"],
        "object_set": episode["object_set"],
        "segmenter": episode["segmenter"],
        "model_sha256": file_sha(episode["segmenter"].get("checkpoint")),
        "smartx_version": __version__,
    }


# ---- running --------------------------------------------------------------------------


def make_jobs(scenes: list[Path], strategies: Iterable[str], settings: list[tuple[float | None, int, int | None]], base: EpisodeConfig, ycb_root: str | None, objects: str = "ycb") -> list[Job]:
    from .scene import SceneSpec

    jobs = []
    for path in scenes:
        try:
            spec = SceneSpec.load(path)
            sha, level = spec.sha256(), spec.level
        except SmartxError:
            sha, level = hashlib.sha256(str(path).encode()).hexdigest(), "unknown"  # recorded as failed by run_job
        for strategy in strategies:
            for threshold, cams, budget in settings:
                label = "-" if strategy == "none" else setting_label(threshold, cams, budget if strategy in BUDGETED and threshold is None else None)
                rig = replace(base.rig, cameras=cams)
                cfg = replace(
                    base,
                    strategy=strategy,
                    threshold=threshold if threshold is not None else base.threshold,
                    budget=budget if strategy in BUDGETED else None,
                    rig=rig,
                    pictures=False,
                    seed=episode_seed(sha, strategy, label, base.seed),
                )
                jobs.append(Job(str(path), sha, level, strategy, label, cfg, ycb_root, objects))
    unique = {j.key: j for j in jobs}  # `none` ignores the setting: one episode per scene
    return list(unique.values())


def execute(jobs: list[Job], results: Path, workers: int, executor: str, ray_address: str | None, on_done: Callable[[dict], None]) -> None:
    if not jobs:
        return
    if executor == "ray":
        return _execute_ray(jobs, results, ray_address, on_done)
    if workers <= 1:
        for job in jobs:
            rec = run_job(job)
            append_record(results, rec)
            on_done(rec)
        return
    import multiprocessing as mp
    from concurrent.futures import ProcessPoolExecutor, as_completed

    # spawn, not fork: simulators and torch keep threads and GL state that fork copies badly
    with ProcessPoolExecutor(max_workers=workers, mp_context=mp.get_context("spawn"), initializer=_worker_init) as pool:
        futures = [pool.submit(run_job, job) for job in jobs]
        try:
            for fut in as_completed(futures):
                rec = fut.result()
                append_record(results, rec)
                on_done(rec)
        except BaseException:  # Ctrl-C, SIGTERM, a callback's error: stop the workers too
            pool.shutdown(wait=False, cancel_futures=True)
            for proc in list(getattr(pool, "_processes", {}).values()):
                proc.terminate()
            raise


def _worker_init() -> None:
    try:
        import torch

        torch.set_num_threads(1)  # one core per worker: N workers share N cores without thrashing
    except ImportError:
        pass


def _execute_ray(jobs: list[Job], results: Path, address: str | None, on_done) -> None:
    if not address:
        # On Linux Ray swaps 127.0.0.1 for the machine's network address (and listens there)
        # unless told it runs one machine only; it reads this once, at import (#18).
        os.environ.setdefault("RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER", "0")
    try:
        import ray
    except ImportError:
        raise SmartxError("--executor ray needs Ray: pip install 'smartx[ray]'") from None
    if not ray.is_initialized():
        # No --ray-address: a fresh instance of our own ("local", not whatever cluster is
        # found), listening on the loopback only; Ray's dashboard stays off either way (#18).
        where = {"address": address} if address else {"address": "local", "_node_ip_address": "127.0.0.1", "dashboard_host": "127.0.0.1"}
        ray.init(**where, include_dashboard=False, log_to_driver=False, configure_logging=False)
    remote = ray.remote(run_job)
    pending = [remote.remote(job) for job in jobs]
    while pending:
        done, pending = ray.wait(pending, num_returns=1)
        rec = ray.get(done[0])
        append_record(results, rec)
        on_done(rec)


def smart_budgets(records: list[dict], setting: str) -> int | None:
    """The mean number of pushes smart used at this setting, rounded (at least 1)."""
    pushes = [r["motions"] for r in records if r["strategy"] == "smart" and r["setting"] == setting and r["status"] == "ok"]
    if not pushes:
        return None
    return max(1, round(sum(pushes) / len(pushes)))


def run_sweep(
    scenes_dir: Path,
    out: Path,
    plan: SweepPlan,
    base: EpisodeConfig,
    ycb_root: str | None,
    workers: int = 1,
    executor: str = "local",
    ray_address: str | None = None,
    allow_mixed: bool = False,
    on_total: Callable[[int], None] = lambda n: None,
    on_done: Callable[[dict], None] = lambda r: None,
    objects: str = "ycb",
) -> list[dict]:
    from .catalogue import resolve_catalogue
    from .plugins import available

    unknown = [s for s in plan.strategies if s not in available("strategy")]
    if unknown:
        raise SmartxError(f"unknown strategies: {', '.join(unknown)}; available: {', '.join(available('strategy'))}")
    scenes = find_scenes(scenes_dir)
    out.mkdir(parents=True, exist_ok=True)
    results = out / "results.jsonl"
    cat = resolve_catalogue(ycb_root, objects)
    from .segmentation.registry import checkpoint_for

    checkpoint = checkpoint_for(base.segmenter, cat, base.model)
    model = str(checkpoint) if checkpoint else None
    fingerprint = config_fingerprint(base, cat.object_set, file_sha(model))
    meta_path = out / "sweep.json"
    if meta_path.exists() and not allow_mixed:
        old = json.loads(meta_path.read_text()).get("fingerprint")
        if old != fingerprint:
            raise SmartxError(f"{results} was made with another config ({old} != {fingerprint}); use another --out or --allow-mixed")
    from .scenes import write_atomic

    write_atomic(meta_path, json.dumps({"fingerprint": fingerprint, "config": base.to_dict(), "plan": asdict(plan), "object_set": cat.object_set, "model": model, "smartx_version": __version__}, indent=1, default=str) + "\n")

    records = read_records(results)
    done = {r["key"] for r in records}
    direct = [(t, c, None) for t in plan.thresholds for c in plan.cameras]
    plain = [s for s in plan.strategies if s not in BUDGETED]
    budgeted = [s for s in plan.strategies if s in BUDGETED]
    jobs = make_jobs(scenes, plain, direct, base, ycb_root, objects)
    if plan.budgets is not None:
        jobs += make_jobs(scenes, budgeted, [(None, c, b) for b in plan.budgets for c in plan.cameras], base, ycb_root, objects)
    later_strategies = budgeted if plan.budgets is None else []
    on_total(len(jobs) + len(scenes) * len(later_strategies) * len(direct))
    todo = [j for j in jobs if j.key not in done]
    for _ in range(len(jobs) - len(todo)):
        on_done(None)
    execute(todo, results, workers, executor, ray_address, on_done)
    if later_strategies:
        records = read_records(results)
        later: list[Job] = []
        for t, c, _ in direct:
            label = setting_label(t, c)
            budget = smart_budgets(records, label)
            if budget is None:
                raise SmartxError(f"random baselines match smart's pushes, but no smart episode at {label} finished; add smart to --strategies or give --budgets")
            for j in make_jobs(scenes, later_strategies, [(t, c, budget)], base, ycb_root, objects):
                later.append(j)
        todo = [j for j in later if j.key not in done]
        for _ in range(len(later) - len(todo)):
            on_done(None)
        execute(todo, results, workers, executor, ray_address, on_done)
    return read_records(results)
