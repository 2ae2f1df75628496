"""``smartx evaluate``: every (scene, strategy, setting) episode, resumable, in parallel.

Records go to ``results.jsonl``, one JSON line per finished episode, appended as each
episode finishes: a crash or Ctrl-C loses only the episodes in flight, and a rerun
skips what is recorded. Baselines that push a fixed number of times get, by default,
the mean number of pushes ``smart`` used at the same threshold (equal effort).
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import logging
import os
import traceback
from collections.abc import Callable, Iterable
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Any

from smartx.core.errors import SmartxError
from smartx.core.files import file_sha256
from smartx.core.host import host
from smartx.core.safe_io import read_json
from smartx.core.version import __version__
from smartx.episode.loop import EpisodeConfig, episode_seed
from smartx.episode.records import EpisodeRecord
from smartx.evaluation.config import SweepPlan  # defined beside the options it is planned from
from smartx.evaluation.results import (
    REPORTED,
    Failure,
    Finished,
    SweepLock,
    SweepRow,
    append_record,
    check_record,
    heal_tail,
    of_config,
    read_records,
)

BUDGETED = ("random", "sce-random")
log = logging.getLogger("smartx.sweep")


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
    # the scene file's text, carried by jobs sent to other machines (Ray): their workers may
    # not see the driver's files, nor resolve its relative paths
    scene_text: str | None = None

    @property
    def key(self) -> str:
        # the config hash too: a record made under another seed, step cap or model never
        # stands in for this episode
        return f"{self.scene_sha}|{self.strategy}|{self.setting}|{self.config_hash}"


def find_scenes(folder: Path) -> list[Path]:
    folder = Path(folder)
    if not folder.is_dir():
        raise SmartxError(f"--scenes {folder} is not a folder")
    paths = sorted(p for p in folder.rglob("*.json") if not p.name.startswith("."))
    if not paths:
        raise SmartxError(f"--scenes {folder} holds no scene files (*.json)")
    return paths


def setting_label(
    threshold: float | None, cameras: int, budget: int | None = None, fusion: str = "v2"
) -> str:
    parts = []
    if threshold is not None:
        parts.append(f"t={threshold:g}")
    if budget is not None:
        parts.append(f"budget={budget}")
    if cameras != 5:
        parts.append(f"cameras={cameras}")
    if fusion != "v2":  # the default fusion leaves labels as they were
        parts.append(f"fusion={fusion}")
    return ",".join(parts) or "-"


def config_fingerprint(config: EpisodeConfig, object_set: str, model_sha: str | None) -> str:
    """What must agree for records to share a table: all but strategy and its setting
    (the base seed too: two seeds' episodes of one scene are not one sample), and the
    kind of machine (``host``: a sweep resumed on another kind would mix its numbers)."""
    d = config.to_dict()
    for k in ("strategy", "threshold", "budget", "pictures", "model", "fusion"):
        d.pop(k)
    d["rig"].pop("cameras")
    d.update(object_set=object_set, model_sha=model_sha, smartx_version=__version__, host=host())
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
    return file_sha256(path)[:16]


_SEGMENTERS: dict[tuple, Any] = {}


def run_job(job: Job) -> dict[str, Any]:
    """One episode as a results record (``SweepRow.to_dict()``); failures are records too,
    never exceptions."""
    from smartx.catalogue.classes import resolve_catalogue
    from smartx.episode import loop  # looked up at call time: tests swap run_episode
    from smartx.perception.segmentation.registry import checkpoint_for, open_segmenter
    from smartx.sim.scene import SceneSpec

    try:
        spec = (
            SceneSpec.load(job.scene_path)
            if job.scene_text is None
            else SceneSpec.from_json(job.scene_text, job.scene_path)
        )
        if spec.sha256() != job.scene_sha:
            raise SmartxError(f"{job.scene_path} changed since the sweep started; rerun it")
        cat = resolve_catalogue(job.ycb_root, job.objects)
        # the oracle (also when auto picks it) is seeded per episode: shared, its noise would
        # depend on which episodes a worker ran before
        oracle = checkpoint_for(job.config.segmenter, cat, job.config.model) is None
        cache_key = (
            job.config.segmenter,
            job.config.model,
            job.config.runtime,
            cat.object_set,
            job.config.segmenter_seed if oracle else None,
        )
        if cache_key not in _SEGMENTERS:  # loading a model per episode would dominate short episodes
            _SEGMENTERS[cache_key] = open_segmenter(
                job.config.segmenter,
                cat,
                model=job.config.model,
                seed=job.config.segmenter_seed,
                runtime=job.config.runtime,
            )
        episode = EpisodeRecord.from_dict(
            loop.run_episode(spec, job.config, out=None, catalogue=cat, segmenter=_SEGMENTERS[cache_key])
        )
    except SmartxError as e:
        return _row(job, failure=Failure(str(e), traceback.format_exc())).to_dict()
    except Exception as e:  # a crash in one episode must not end the sweep
        return _row(job, failure=Failure(f"{type(e).__name__}: {e}", traceback.format_exc())).to_dict()
    finished = Finished.of(
        episode,
        scene_name=spec.name,
        model_sha256=file_sha(episode.segmenter.get("checkpoint")),
        host=host(),
    )
    return _row(job, finished=finished).to_dict()


def _row(job: Job, *, finished: Finished | None = None, failure: Failure | None = None) -> SweepRow:
    """The results record of ``job``: which episode it is, and its result or its failure."""
    return SweepRow(
        key=job.key,
        fingerprint=job.fingerprint,
        config_hash=job.config_hash,
        scene=job.scene_path,
        scene_sha256=job.scene_sha,
        level=job.level,
        strategy=job.strategy,
        setting=job.setting,
        finished=finished,
        failure=failure,
    )


# ---- running --------------------------------------------------------------------------


@dataclass(frozen=True)
class SceneRef:
    path: str
    sha: str
    level: str


@dataclass(frozen=True)
class Stamp:
    """What a sweep adds to each job's config for its key: the resolved object set and model."""

    object_set: str
    model_sha: str | None
    fingerprint: str


def load_scenes(paths: list[Path], catalogue=None, backend: str | None = None) -> list[SceneRef]:
    """Every scene file validated (and, given a catalogue, made with its object set; given a
    backend, loadable by it) before anything runs; all bad files named in one error."""
    from smartx.catalogue.classes import check_scene_objects
    from smartx.sim.distractors import check_backend
    from smartx.sim.scene import SceneSpec

    refs, bad = [], []
    for path in paths:
        try:
            spec = SceneSpec.load(path)
            if catalogue is not None:
                check_scene_objects(catalogue, spec.object_set, str(path))
            if backend is not None:
                check_backend(spec, backend, str(path))
        except SmartxError as e:
            bad.append(str(e))
            continue
        refs.append(SceneRef(str(path), spec.sha256(), spec.level))
    if bad:
        raise SmartxError(
            f"{len(bad)} of {len(paths)} scene files are invalid; nothing was run:\n  " + "\n  ".join(bad)
        )
    return refs


Setting = tuple[float | None, int, int | None]  # (threshold, cameras, budget): one setting of a sweep


def make_jobs(
    scenes: list[SceneRef],
    strategies: Iterable[str],
    settings: list[Setting],
    base: EpisodeConfig,
    ycb_root: str | None,
    objects: str = "ycb",
    stamp: Stamp = Stamp("", None, ""),
    fusions: Iterable[str] | None = None,
) -> list[Job]:
    jobs = []
    for ref in scenes:
        for strategy in strategies:
            for (threshold, cams, budget), fusion in (
                (s, f) for s in settings for f in (fusions or (base.fusion,))
            ):
                fixed = strategy in BUDGETED and threshold is None
                label = setting_label(
                    None if strategy == "none" else threshold, cams, budget if fixed else None, fusion
                )
                cfg = replace(
                    base,
                    strategy=strategy,
                    # no push or a fixed budget: the threshold changes nothing, so one config
                    threshold=0.0
                    if strategy == "none" or fixed
                    else threshold
                    if threshold is not None
                    else base.threshold,
                    budget=budget if strategy in BUDGETED else None,
                    rig=replace(base.rig, cameras=cams),
                    pictures=False,
                    seed=episode_seed(ref.sha, strategy, label, base.seed),
                    fusion=fusion,
                    noise_seed=base.segmenter_seed,  # the oracle's noise: the same for every strategy (fair pairs)
                )
                digest = config_hash(cfg, stamp.object_set, stamp.model_sha)
                jobs.append(
                    Job(
                        ref.path,
                        ref.sha,
                        ref.level,
                        strategy,
                        label,
                        cfg,
                        ycb_root,
                        objects,
                        digest,
                        stamp.fingerprint,
                    )
                )
    unique = {j.key: j for j in jobs}  # `none` ignores the threshold: one episode per scene and camera count
    return list(unique.values())


def execute(
    jobs: list[Job],
    results: Path,
    workers: int,
    executor: str,
    ray_address: str | None,
    on_done: Callable[[dict], None],
) -> None:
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
    with (
        ProcessPoolExecutor(
            max_workers=workers, mp_context=mp.get_context("spawn"), initializer=_worker_init
        ) as pool,
        _one_thread_env(),
    ):
        futures = [
            pool.submit(run_job, job) for job in jobs
        ]  # the workers start here, inside the pinned environment
        try:
            for fut in as_completed(futures):
                rec = fut.result()
                append_record(results, rec)
                on_done(rec)
        except BaseException:  # Ctrl-C, SIGTERM, a callback's error: stop the workers too
            procs = list((getattr(pool, "_processes", None) or {}).values())  # shutdown sets it to None
            manager = getattr(pool, "_executor_manager_thread", None)
            pool.shutdown(wait=False, cancel_futures=True)
            for proc in procs:
                proc.terminate()
            # Wait for the pool's thread to see its workers gone and close its pipe: Python
            # 3.11's exit hook writes to that pipe, and racing the close it printed a traceback.
            # A second Ctrl-C or SIGTERM cuts this short (cli.main).
            for proc in procs:
                proc.join(10)
            if manager is not None:
                manager.join(10)
            raise


# One thread per worker for every pool a worker's libraries start (OpenBLAS under numpy,
# OpenMP under torch and OpenCV, MKL): N workers on N cores, not N x cores threads
# thrashing. Read once when each library loads, which in a spawned worker happens while
# it unpickles its first job, before any initializer: so they are set for the children.
THREAD_ENV = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMEXPR_NUM_THREADS")


@contextlib.contextmanager
def _one_thread_env():
    saved = {k: os.environ.get(k) for k in THREAD_ENV}
    os.environ.update({k: "1" for k in THREAD_ENV})
    try:
        yield
    finally:
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v


def _worker_init() -> None:
    import signal

    signal.signal(
        signal.SIGINT, signal.SIG_IGN
    )  # Ctrl-C reaches the whole group: the parent stops the workers
    for k in THREAD_ENV:
        os.environ[k] = "1"  # for anything loaded later (a worker started outside execute)
    try:
        import torch

        torch.set_num_threads(1)  # one core per worker: N workers share N cores without thrashing
        try:
            torch.set_num_interop_threads(1)
        except RuntimeError:  # already set, or parallel work already ran
            pass
    except ImportError:
        pass
    try:
        import cv2

        cv2.setNumThreads(1)  # OpenCV's own pool (resizing, morphology in the segmenter)
    except ImportError:
        pass


# What one Ray task asks of its node: one episode peaked at 1.03 GB RSS (smartx explore, a
# hard clutter, 3 pushes, the shipped segmenter; docs/guides/cluster.md), so 1.5 GiB keeps a
# node from taking more episodes than its memory holds. Ray schedules by it, enforces nothing.
RAY_TASK_MEMORY = 3 << 29


def ray_address(given: str | None) -> str | None:
    """``--ray-address``, else ``RAY_ADDRESS`` (Ray's own variable), else None: a Ray of our own."""
    return given or os.environ.get("RAY_ADDRESS") or None


def _execute_ray(jobs: list[Job], results: Path, address: str | None, on_done) -> None:
    address = ray_address(address)
    if not address:
        # On Linux Ray swaps 127.0.0.1 for the machine's network address (and listens there)
        # unless told it runs one machine only; it reads this once, at import.
        os.environ.setdefault("RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER", "0")
    try:
        import ray
    except ImportError:
        raise SmartxError("--executor ray needs Ray: pip install 'smartx[ray]'") from None
    if not ray.is_initialized():
        # No address: a fresh instance of our own ("local", not whatever cluster is found),
        # listening on the loopback only; Ray's dashboard stays off either way.
        where: dict[str, Any] = (
            {"address": address}
            if address
            else {"address": "local", "_node_ip_address": "127.0.0.1", "dashboard_host": "127.0.0.1"}
        )
        try:
            ray.init(**where, include_dashboard=False, log_to_driver=False, configure_logging=False)
        except (ConnectionError, RuntimeError, ValueError) as e:
            raise SmartxError(
                f"--ray-address {address}: no Ray cluster there ({(str(e).splitlines() or [''])[0]})"
            ) from None
    # Tasks carry what a node without the driver's files needs: the scene's text, and the
    # checkpoint's bytes (once, in Ray's object store) for a --model outside the package.
    from smartx.core.safe_io import regular_file
    from smartx.sim.scene import SceneSpec

    models = {j.config.model for j in jobs if j.config.model}
    refs: dict[str | None, Any] = {
        m: ray.put((file_sha256(m), regular_file(m, "--model").read_bytes())) for m in models
    }
    texts = {path: SceneSpec.load(path).to_json() for path in {j.scene_path for j in jobs}}
    remote = ray.remote(num_cpus=1, memory=RAY_TASK_MEMORY)(run_shipped_job)
    pending = [
        remote.remote(replace(job, scene_text=texts[job.scene_path]), refs.get(job.config.model))
        for job in jobs
    ]
    while pending:
        done, pending = ray.wait(pending, num_returns=1)
        rec = ray.get(done[0])
        append_record(results, rec)
        on_done(rec)


def run_shipped_job(job: Job, model: tuple[str, bytes] | None) -> dict[str, Any]:
    """``run_job`` on a node that may not share the driver's files: the checkpoint's bytes,
    if shipped, are written once to a content-addressed path in this node's cache
    (``models/<sha256>.pt``) and the job runs on that path. Its sha is the record's
    model_sha256, as the driver's file would give."""
    if model is not None:
        from smartx.core.checks import cache_root
        from smartx.core.files import write_atomic

        sha, data = model
        path = cache_root() / "models" / f"{sha}.pt"
        if not path.is_file() or file_sha256(path) != sha:
            path.parent.mkdir(parents=True, exist_ok=True)
            write_atomic(path, data)
        job = replace(job, config=replace(job.config, model=str(path)))
    return run_job(job)


def machine_kind(record: dict) -> tuple[str, str, str]:
    """What must agree for two records' numbers to mix: the architecture, the segmenter's
    precision (bf16 or fp32: the CPU's) and the runtime it ran on (torch or openvino); the
    oracle has neither."""
    seg = record.get("segmenter") or {}
    machine = record.get("host") or {}
    return (str(machine.get("machine", "?")), str(seg.get("precision", "-")), str(seg.get("runtime", "-")))


def mixed_machines(records: list[dict]) -> str | None:
    """A warning when a sweep's finished episodes ran on more than one kind of machine
    (``machine_kind``), as a cluster of mixed CPUs gives; None when they agree."""
    kinds: dict[tuple[str, str, str], list[dict]] = {}
    for r in records:
        if r.get("status") == "ok":
            kinds.setdefault(machine_kind(r), []).append(r)
    if len(kinds) < 2:
        return None
    parts = [
        f"{len(recs)} on {kind[0]}, precision {kind[1]}, runtime {kind[2]} (e.g. {(recs[0].get('host') or {}).get('cpu', '?')})"
        for kind, recs in sorted(kinds.items(), key=lambda kv: -len(kv[1]))
    ]
    return (
        "episodes ran on machines of different kinds, whose numbers differ and do not mix in one table: "
        + "; ".join(parts)
        + " (run the sweep on one kind of node, or set SMARTX_BF16 the same on every node)"
    )


def missing_episodes(records: list[dict], meta: dict) -> str | None:
    """What an incomplete sweep lacks, in one line (None when complete): every scene of the
    sweep (``sweep.json``'s, else the records') at every strategy and setting the records
    hold, and the strategies of the plan that never ran."""
    scenes = set(meta.get("scenes") or ()) | {r["scene_sha256"] for r in records}
    groups = {(r["strategy"], r["setting"]) for r in records}
    have = {(r["scene_sha256"], r["strategy"], r["setting"]) for r in records}
    missing = [(s, g) for g in sorted(groups) for s in sorted(scenes) if (s, *g) not in have]
    never = [s for s in (meta.get("plan") or {}).get("strategies", ()) if s not in {g[0] for g in groups}]
    if not missing and not never:
        return None
    total = len(scenes) * len(groups)
    parts = []
    if missing:
        (strategy, setting) = missing[0][1]
        parts.append(
            f"{len(missing)} of {total} episodes have no record (e.g. {strategy} {setting} on scene {missing[0][0][:12]})"
        )
    if never:
        parts.append(f"no episode of {', '.join(never)}")
    return "the sweep is incomplete: " + "; ".join(parts) + "; rerun its command to finish it"


def smart_budgets(records: list[dict], setting: str) -> int | None:
    """The mean number of pushes smart used at this setting, rounded (at least 1)."""
    pushes = [
        r["motions"]
        for r in records
        if r["strategy"] == "smart" and r["setting"] == setting and r["status"] == "ok"
    ]
    if not pushes:
        return None
    return max(1, round(sum(pushes) / len(pushes)))


def check_config(base: EpisodeConfig, catalogue) -> None:
    """Open the backend and the segmenter once: a wrong --backend, --renderer, --robot-root
    or --model is one error before the sweep, not a failed record per episode."""
    from smartx.perception.segmentation.registry import checkpoint_for, open_segmenter
    from smartx.sim.scene import open_scene

    for what, opener in (
        (
            f"--backend {base.backend}",
            lambda: open_scene(base.backend, base.backend_config, catalogue).close(),
        ),
        (
            f"--segmenter {base.segmenter}",
            lambda: open_segmenter(base.segmenter, catalogue, model=base.model, seed=base.seed),
        ),
    ):
        try:
            made = opener()
        except SmartxError:
            raise
        except Exception as e:
            raise SmartxError(
                f"{what} does not start: {type(e).__name__}: {(str(e).splitlines() or [''])[0]}"
            ) from None
        if made is not None and checkpoint_for(base.segmenter, catalogue, base.model) is not None:
            _SEGMENTERS[(base.segmenter, base.model, catalogue.object_set, None)] = (
                made  # run_job's key: loaded once
            )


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
    on_done: Callable[[dict | None], None] = lambda r: None,  # None: a job done before
    objects: str = "ycb",
    files: dict[str, str] | None = None,
) -> list[dict]:
    """Run what ``results.jsonl`` lacks for this plan and config; returns this config's
    records, one per key. Everything is checked before the first write. ``files`` (name ->
    text; ``config.config_files``: the sweep file and the resolved options) are written
    next to ``sweep.json``."""
    from smartx.catalogue.classes import resolve_catalogue
    from smartx.core.checks import check_cache, check_output_dir
    from smartx.perception.segmentation.registry import checkpoint_for

    _check_strategies(plan)
    check_output_dir(out)
    check_cache()
    cat = resolve_catalogue(ycb_root, objects)
    scenes = load_scenes(find_scenes(scenes_dir), cat, base.backend)
    checkpoint = checkpoint_for(base.segmenter, cat, base.model)
    model = str(checkpoint) if checkpoint else None
    check_config(base, cat)
    fingerprint = config_fingerprint(base, cat.object_set, file_sha(model))
    stamp = Stamp(cat.object_set, file_sha(model), fingerprint)
    results = out / "results.jsonl"
    _check_matched_budgets(plan, results, fingerprint)

    out.mkdir(parents=True, exist_ok=True)
    with SweepLock(out):
        records = _open_results(results, fingerprint, allow_mixed)
        meta = {
            "fingerprint": fingerprint,
            "config": base.to_dict(),
            "plan": asdict(plan),
            "object_set": cat.object_set,
            "model": model,
            "smartx_version": __version__,
            "host": host(),
            "scenes": [ref.sha for ref in scenes],  # what a complete report covers (missing_episodes)
        }
        _write_meta(out, meta, files or {})

        done = {r["key"] for r in records if r["status"] == "ok"}  # failed ones run again
        direct: list[Setting] = [(t, c, None) for t in plan.thresholds for c in plan.cameras]
        budgeted = [s for s in plan.strategies if s in BUDGETED]
        jobs = _direct_jobs(plan, scenes, direct, budgeted, base, ycb_root, objects, stamp)
        later_strategies = budgeted if plan.budgets is None else []
        on_total(len(jobs) + len(scenes) * len(later_strategies) * len(direct) * len(plan.fusions))
        _run_new(jobs, done, results, workers, executor, ray_address, on_done)
        if later_strategies:
            later = _matched_jobs(
                plan,
                scenes,
                direct,
                later_strategies,
                of_config(read_records(results), fingerprint),
                base,
                ycb_root,
                objects,
                stamp,
            )
            _run_new(later, done, results, workers, executor, ray_address, on_done)
        mine = of_config(read_records(results), fingerprint)
        mixed = mixed_machines(mine)
        if mixed:
            log.warning(mixed)
        return mine


def _check_strategies(plan: SweepPlan) -> None:
    """Every strategy is registered, and every policy loads, before anything runs."""
    from smartx.core.plugins import available
    from smartx.decision.strategies.registry import check_strategy

    if not plan.strategies:
        raise SmartxError("--strategies names no strategy")
    unknown = [s for s in plan.strategies if not s.startswith("policy:") and s not in available("strategy")]
    if unknown:
        raise SmartxError(
            f"unknown strategies: {', '.join(unknown)}; available: {', '.join(available('strategy'))}, or policy:MODULE:FUNCTION"
        )
    for name in plan.strategies:
        if name.startswith("policy:"):
            check_strategy(name)


def _check_matched_budgets(plan: SweepPlan, results: Path, fingerprint: str) -> None:
    """Random baselines without --budgets take smart's mean pushes: smart must run too, or have run."""
    matched = (
        plan.budgets is None
        and any(s in BUDGETED for s in plan.strategies)
        and "smart" not in plan.strategies
    )
    if matched and not any(
        r["strategy"] == "smart" and r["status"] == "ok"
        for r in of_config(read_records(results), fingerprint)
    ):
        raise SmartxError(
            "random baselines match smart's mean pushes, but --strategies has no smart and --out no smart episodes of this config; add smart or give --budgets"
        )


def _open_results(results: Path, fingerprint: str, allow_mixed: bool) -> list[dict]:
    """The records already there (under the sweep's lock): of this config unless mixing is
    allowed, with a torn last line healed."""
    records = read_records(results)
    others = sum(r.get("fingerprint") != fingerprint for r in records)
    if others and not allow_mixed:
        raise SmartxError(
            f"{results} holds {others} records of another config (another seed, step cap, segmenter, backend, kind of machine... or an older smartx); "
            "use another --out, or --allow-mixed to add this config's records beside them (a report covers one config)"
        )
    if heal_tail(results):  # a writer killed mid-line: the next record must not join its fragment
        records = read_records(results)
    return records


def _write_meta(out: Path, meta: dict, files: dict[str, str]) -> None:
    from smartx.core.files import write_atomic

    write_atomic(out / "sweep.json", json.dumps(meta, indent=1, default=str) + "\n")
    for name, text in files.items():
        write_atomic(out / name, text)


def _direct_jobs(
    plan: SweepPlan,
    scenes: list[SceneRef],
    direct: list[Setting],
    budgeted: list[str],
    base: EpisodeConfig,
    ycb_root: str | None,
    objects: str,
    stamp: Stamp,
) -> list[Job]:
    """The jobs known before any episode ran: every strategy at every threshold setting, and
    the budgeted baselines at the given budgets."""
    plain = [s for s in plan.strategies if s not in BUDGETED]
    jobs = make_jobs(scenes, plain, direct, base, ycb_root, objects, stamp, plan.fusions)
    if plan.budgets is not None:
        settings: list[Setting] = [(None, c, b) for b in plan.budgets for c in plan.cameras]
        jobs += make_jobs(scenes, budgeted, settings, base, ycb_root, objects, stamp, plan.fusions)
    return jobs


def _matched_jobs(
    plan: SweepPlan,
    scenes: list[SceneRef],
    direct: list[Setting],
    strategies: list[str],
    mine: list[dict],
    base: EpisodeConfig,
    ycb_root: str | None,
    objects: str,
    stamp: Stamp,
) -> list[Job]:
    """The budgeted baselines at smart's mean pushes of each setting (known once smart ran)."""
    later: list[Job] = []
    for (t, c, _), fusion in ((d, f) for d in direct for f in plan.fusions):
        label = setting_label(t, c, fusion=fusion)
        budget = smart_budgets(mine, label)
        if budget is None:
            raise SmartxError(
                f"random baselines match smart's pushes, but no smart episode at {label} finished; add smart to --strategies or give --budgets"
            )
        later += make_jobs(scenes, strategies, [(t, c, budget)], base, ycb_root, objects, stamp, (fusion,))
    return later


def _run_new(
    jobs: list[Job],
    done: set[str],
    results: Path,
    workers: int,
    executor: str,
    ray_address: str | None,
    on_done: Callable[[dict | None], None],
) -> None:
    """Run the jobs not done yet; the done ones count as progress at once."""
    todo = [j for j in jobs if j.key not in done]
    for _ in range(len(jobs) - len(todo)):
        on_done(None)
    execute(todo, results, workers, executor, ray_address, on_done)


def report_records(out: Path) -> tuple[list[dict], dict]:
    """The records ``--report-only`` reports: those of the config in ``sweep.json`` (the
    last run), one per key; without sweep.json, the one config the records hold."""
    results, meta_path = out / "results.jsonl", out / "sweep.json"
    records = read_records(results)
    meta: dict = {}
    if meta_path.exists():
        meta = read_json(meta_path, "sweep file")
    fingerprint = meta.get("fingerprint")
    if fingerprint is not None and not isinstance(fingerprint, str):
        raise SmartxError(f"{meta_path}: fingerprint: expected a string; rerun the sweep to rewrite it")
    if fingerprint is None:
        kinds = {r.get("fingerprint") for r in records}
        if len(kinds) > 1:
            raise SmartxError(
                f"{results} holds records of {len(kinds)} configs and {meta_path} is missing: rerun one sweep's command to say which"
            )
        fingerprint = next(iter(kinds), None)
    mine = of_config(records, fingerprint) if fingerprint is not None else []
    for rec in mine:
        check_record(rec, f"{results}: record {rec['key']!r}", REPORTED)
    if not mine:
        raise SmartxError(f"{results} holds no records" + (" of the config in sweep.json" if records else ""))
    return mine, meta
