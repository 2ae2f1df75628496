"""Capture every look of evaluation episodes, to study answers made from an object map offline.

For each scene and strategy the episode ``smartx evaluate`` would run (the same per-episode
seed, so the same pushes), every look's recognised objects (points, fused class
distribution, members, score), their error evidence, the height map and the push made after
it go to one ``.npz`` per episode (arrays only, read with ``allow_pickle=False``) with a JSON
side file. SCORING ONLY, kept apart under ``truth_*`` keys: each object's breakdown verdict
(kind, owner), the true objects on the table and their positions.

    OMP_NUM_THREADS=1 python research/map_capture.py /tmp/t1/scenes --strategies smart,random \
        --pushes 8 --out /tmp/map_looks/t1
"""

from __future__ import annotations

import argparse
import json
import time
from dataclasses import replace
from pathlib import Path

import numpy as np


def episode_configs(
    scene_paths: list[Path],
    strategies: list[str],
    pushes: int,
    cameras: int = 5,
    backend: str = "pybullet",
    segmenter: str = "auto",
):
    """(path, strategy, config) of the episodes ``smartx evaluate --thresholds 0 --stop-changes 0
    --budgets N --max-steps N --cameras C --segmenter S`` runs."""
    from smartx.episode.loop import EpisodeConfig, episode_seed
    from smartx.evaluation.sweep import BUDGETED, setting_label
    from smartx.sim.scene import SceneSpec

    base = EpisodeConfig(max_steps=pushes, stop_changes=0, pictures=False)
    base = replace(base, rig=replace(base.rig, cameras=cameras), backend=backend, segmenter=segmenter)
    for path in scene_paths:
        sha = SceneSpec.load(path).sha256()
        for strategy in strategies:
            fixed = strategy in BUDGETED
            threshold = None if fixed else 0.0
            label = setting_label(threshold, base.rig.cameras, pushes if fixed else None, base.fusion)
            cfg = replace(
                base,
                strategy=strategy,
                threshold=0.0,
                budget=pushes if fixed else None,
                seed=episode_seed(sha, strategy, label, base.seed),
                noise_seed=base.segmenter_seed,
            )
            yield path, strategy, cfg


def capture_look(ex, look) -> tuple[dict[str, np.ndarray], dict]:
    """One look's arrays and metadata (truth under ``truth_*``: scoring only)."""
    from smartx.perception.recognition.evidence import look_evidence
    from smartx.scoring.breakdown import recognition_breakdown

    rec = look.recognition
    ev = look_evidence(
        rec,
        instances=look.instances,
        height_map=look.height_map,
        grid=look.grid,
        config=ex.recognition_config,
    )
    bd = recognition_breakdown(rec, look.observation.views, look.instances, ex._truth_ids)
    objs = rec.objects
    sizes = np.array([len(o.points) for o in objs], dtype=np.int64)
    arrays = {
        "points": np.concatenate([o.points for o in objs]).astype(np.float32)
        if objs
        else np.zeros((0, 3), np.float32),
        "offsets": np.concatenate([[0], np.cumsum(sizes)]).astype(np.int64),
        "probs": np.stack([o.class_probs for o in objs]).astype(np.float32)
        if objs
        else np.zeros((0, 28), np.float32),
        "class_index": np.array([o.class_index for o in objs], dtype=np.int64),
        "score": np.array([o.score for o in objs], dtype=np.float32),
        "height_mm": np.clip(np.round(look.height_map * 1000), 0, 65535).astype(np.uint16),
    }
    states = ex.scene.object_states()
    meta = {
        "members": [[list(m) for m in o.members] for o in objs],
        "labels": [list(o.labels) for o in objs],
        "classes": [o.class_name for o in objs],
        "counts": dict(look.counts),
        "evidence": [e.to_dict() for e in ev.objects],
        "look_evidence": ev.to_dict(),
        "truth_kind": [v.kind for v in bd.objects],
        "truth_owner": [int(v.owner) for v in bd.objects],
        "truth_breakdown": bd.to_dict(),
        "truth_missed": list(bd.missed),
        "truth_hidden": list(bd.hidden),
        "truth_merged": list(bd.merged),
        "truth_objects": {
            str(s.id): [s.class_name, [round(float(c), 4) for c in s.position]]
            for s in states
            if s.id in ex._truth_ids
        },
    }
    return arrays, meta


def run(
    scenes: Path,
    strategies: list[str],
    pushes: int,
    out: Path,
    cameras: int = 5,
    backend: str = "pybullet",
    segmenter_name: str = "auto",
) -> None:
    import torch

    from smartx.episode.explorer import Explorer
    from smartx.sim.scene import SceneSpec

    torch.set_num_threads(1)
    out.mkdir(parents=True, exist_ok=True)
    paths = sorted(scenes.rglob("scene_*.json"))
    segmenter = None
    for path, strategy, cfg in episode_configs(paths, strategies, pushes, cameras, backend, segmenter_name):
        name = f"{path.parent.name}__{path.stem}__{strategy}"
        if (out / f"{name}.json").exists():  # resumable: the json is written last
            continue
        t0 = time.perf_counter()
        spec = SceneSpec.load(path)
        looks_meta, arrays = [], {}
        with Explorer(spec, cfg, segmenter=segmenter) as ex:
            segmenter = ex.segmenter
            ex.reset()
            while True:
                look = ex.observe()
                a, m = capture_look(ex, look)
                i = len(looks_meta)
                arrays.update({f"l{i}_{k}": v for k, v in a.items()})
                record = ex.step()
                m["push"] = record.push
                m["combined"] = dict(record.counts)
                looks_meta.append(m)
                if record.push is None:
                    break
            episode = ex.episode()
        meta = {
            "scene": str(path),
            "level": spec.level,
            "strategy": strategy,
            "seed": cfg.seed,
            "ground_truth": episode["ground_truth"],
            "final_counts": episode["final_counts"],
            "objects_lost": episode["objects_lost"],
            "grid": {"resolution": look.grid.resolution, "shape": list(look.height_map.shape)},
            "looks": looks_meta,
        }
        np.savez_compressed(out / f"{name}.npz", **arrays)
        (out / f"{name}.json.tmp").write_text(json.dumps(meta))
        (out / f"{name}.json.tmp").rename(out / f"{name}.json")
        print(f"{name}: {len(looks_meta)} looks, {time.perf_counter() - t0:.0f} s", flush=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    ap.add_argument("scenes", type=Path)
    ap.add_argument("--strategies", default="smart,random")
    ap.add_argument("--pushes", type=int, default=8)
    ap.add_argument("--cameras", type=int, default=5)
    ap.add_argument("--backend", default="pybullet")
    ap.add_argument(
        "--segmenter", default="auto", help="auto, unet or oracle (the ceiling: ground-truth masks + noise)"
    )
    ap.add_argument("--out", type=Path, required=True)
    args = ap.parse_args()
    run(
        args.scenes,
        args.strategies.split(","),
        args.pushes,
        args.out,
        args.cameras,
        args.backend,
        args.segmenter,
    )


if __name__ == "__main__":
    main()
