"""Open set (issue #45): what the recogniser's own numbers say about objects no catalogue
class explains, and the rejection rule calibrated on them.

``capture``: for each seed, a YCB clutter (pybullet, ``generate_scene``) with and without
``--distractors`` procedural objects that are not in the catalogue (``sim/distractors.py``),
dropped onto it and settled; the shipped segmenter and recognition (v2, default settings)
on the five-camera rig; one JSON line per scene: the ground-truth counts, and per counted
object its class, agreement (fused probability of its class), fused probability of
``other``, best score, views, whether its size fits its class, and its fate from the
simulator's segmentation buffer (scoring only): ``catalogue`` (most of its pixels are one
catalogue object), ``distractor`` (its points lie on a distractor) or ``phantom`` (neither).
The objects the segmenter itself calls ``other`` are kept too, marked ``"unknown": true``
(never counted). ``--noise``: every view gets a real camera's colour and depth faults
(``training.realism.real_view``). ``--model``: another checkpoint than the shipped one.

``fit``: the rejection rule ``unknown`` when the agreement is below a threshold, the
probability of ``other`` reaches a second one, or a sorted extent exceeds the class's by
more than ``EXCESS`` metres; of the threshold pairs that reject at most 5 % of the objects
on catalogue objects of the calibration file, the one that keeps the fewest objects on
anything else; reported on the other file: phantoms per frame (a look of five views) and the
unknown rate on catalogue objects, and the count F1 of known classes with and without the
rule, with and without distractors.

    python research/open_set.py capture --seeds 100-111 --out calib.jsonl
    python research/open_set.py capture --seeds 200-211 --out test.jsonl
    python research/open_set.py fit calib.jsonl test.jsonl
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

MAX_UNKNOWN = 0.05  # the target: unknown rate on catalogue objects


def _add_distractors(scene, rng: np.random.Generator, n: int, region: float = 0.35) -> list:
    """Drop ``n`` distractors onto the clutter (pybullet bodies the scene does not track:
    they show as background, -1, in the segmentation buffer); their body ids."""
    import tempfile

    from smartx.sim.distractors import make_distractor

    p, cid = scene._p, scene.cid
    uids = []
    folder = Path(tempfile.mkdtemp(prefix="distractors-"))
    for k in range(n):
        d = make_distractor(rng)
        col = p.createCollisionShape(p.GEOM_MESH, vertices=d.vertices.tolist(), physicsClientId=cid)
        obj = folder / f"d{k}.obj"  # the EGL renderer draws meshes from files only
        obj.write_text(
            "".join(f"v {x:.6f} {y:.6f} {z:.6f}\n" for x, y, z in d.vertices)
            + "".join(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in d.faces)
        )
        vis = p.createVisualShape(p.GEOM_MESH, fileName=str(obj), rgbaColor=list(d.rgba), physicsClientId=cid)
        xy = rng.uniform(-region / 2, region / 2, 2)
        uid = p.createMultiBody(
            baseMass=d.mass,
            baseCollisionShapeIndex=col,
            baseVisualShapeIndex=vis,
            basePosition=[float(xy[0]), float(xy[1]), 0.35 + d.half_height],
            physicsClientId=cid,
        )
        uids.append(uid)
        scene.step(240)
    scene.step(720)
    return uids


def _fate(obj, views, obs, distractor_xyz: np.ndarray, instances) -> str:
    """Where a recognised object's pixels land in the ground truth (scoring only)."""
    ids = []
    for v, i in obj.members:
        ids.append(views[v].seg[instances[v].masks[i]])
    ids = np.concatenate(ids)
    objects = ids[ids >= 0]
    if len(objects) > 0.5 * len(ids):
        oid = int(np.bincount(objects).argmax())
        return f"catalogue:{oid}:{obs.object_classes.get(oid, '?')}"
    if len(distractor_xyz):
        c = np.median(obj.points, axis=0)
        if np.min(np.linalg.norm(distractor_xyz - c, axis=1)) < 0.12:
            return "distractor"
    return "phantom"


def capture(
    seeds: list[int], out: Path, distractors: int, level: str, model: Path | None = None, noise: bool = False
) -> None:
    from dataclasses import replace

    from smartx.catalogue.classes import OTHER_INDEX, class_by_name, resolve_catalogue
    from smartx.perception.recognition.fusion import (
        RecognitionConfig,
        class_extents,
        extents,
        fits_class,
        recognise,
    )
    from smartx.perception.segmentation.registry import open_segmenter
    from smartx.sim.camera import CameraRig, view_points
    from smartx.sim.config import BackendConfig, RigConfig
    from smartx.sim.generate import generate_scene
    from smartx.sim.scene import ground_truth_counts, open_scene

    cat = resolve_catalogue(None, "ycb")
    from smartx.cli.options import packaged_model

    seg = open_segmenter("unet", cat, model=packaged_model(model))  # --model shipped: the packaged one
    config = RecognitionConfig()
    with open(out, "a") as f, open_scene("pybullet", BackendConfig(), cat) as scene:
        for seed in seeds:
            spec = generate_scene(scene, level, seed, object_set="ycb")
            for n in (0, distractors):
                scene.load(spec)
                uids = _add_distractors(scene, np.random.default_rng(10_000 + seed), n) if n else []
                xyz = np.array(
                    [scene._p.getBasePositionAndOrientation(u, physicsClientId=scene.cid)[0] for u in uids]
                ).reshape(-1, 3)
                obs = scene.observe(CameraRig.build(RigConfig()))
                if noise:  # a real camera's faults on every view (make-dataset --domain real's)
                    from smartx.training.realism import real_view

                    rng = np.random.default_rng(20_000 + seed)
                    obs = replace(obs, views=tuple(real_view(v, rng) for v in obs.views))
                inst = list(seg.segment(obs))
                points = [view_points(v) for v in obs.views]
                rec = recognise(obs.views, inst, config, spec.workspace, points)
                objs = []
                for o, unknown in [(o, False) for o in rec.objects] + [(o, True) for o in rec.unknown]:
                    nearest = class_by_name(o.nearest_class).index
                    objs.append(
                        {
                            "class": o.nearest_class,
                            "unknown": unknown,
                            "agreement": round(o.agreement, 4),
                            # the fused probability of "other" (0 for a segmenter without it)
                            "p_other": round(float(o.class_probs[OTHER_INDEX]), 4)
                            if o.class_probs is not None and len(o.class_probs) > OTHER_INDEX
                            else 0.0,
                            "score": round(float(o.score), 4),
                            "views": o.views,
                            "fits": bool(fits_class(o.points, nearest, config)),
                            # how much larger than its class: the worst sorted extent's excess, metres
                            "excess": round(float((extents(o.points) - class_extents()[nearest]).max()), 4),
                            "fate": _fate(o, obs.views, obs, xyz, inst),
                        }
                    )
                row = {
                    "seed": seed,
                    "level": level,
                    "distractors": n,
                    "noise": noise,
                    "on_table": int(
                        sum(1 for p in xyz if abs(p[0]) < 0.75 and abs(p[1]) < 0.5 and p[2] > -0.05)
                    ),
                    "truth": ground_truth_counts(scene, spec.workspace),
                    "objects": objs,
                }
                for u in uids:  # the scene does not track them: gone before the next clutter
                    scene._p.removeBody(u, physicsClientId=scene.cid)
                f.write(json.dumps(row) + "\n")
                f.flush()
                print(seed, n, len(objs), file=sys.stderr)


EXCESS = 0.2  # RecognitionConfig.open_set_excess: a safety net, see fit()
OFF = 1.01  # a p_other threshold no object reaches: the rule without it


def _rejected(o: dict, rule: tuple[float, float] | None) -> bool:
    """Unknown: the segmenter's own "other", or (with a rule) the open-set rule: agreement
    under ``rule[0]``, a fused probability of "other" of at least ``rule[1]``, or too large."""
    if o.get("unknown"):
        return True
    if rule is None:
        return False
    agreement, other = rule
    return o["agreement"] < agreement or o.get("p_other", 0.0) >= other or o["excess"] > EXCESS


def _f1(rows: list[dict], rule: tuple[float, float] | None) -> tuple[float, float, float]:
    from smartx.scoring.metrics import score_counts, total

    scores = []
    for r in rows:
        counts: dict[str, int] = {}
        for o in r["objects"]:
            if not _rejected(o, rule):
                counts[o["class"]] = counts.get(o["class"], 0) + 1
        scores.append(score_counts(counts, r["truth"]))
    s = total(scores)
    return 100 * s.f1, 100 * s.precision, 100 * s.recall


def _stats(rows: list[dict], rule: tuple[float, float]) -> dict:
    cat = [o for r in rows for o in r["objects"] if o["fate"].startswith("catalogue")]
    other = [o for r in rows for o in r["objects"] if not o["fate"].startswith("catalogue")]
    kept_other = [o for o in other if not _rejected(o, rule)]
    frames = len(rows)
    return {
        "frames": frames,
        "objects_on_catalogue": len(cat),
        "unknown_rate_on_catalogue_closed_set": round(float(np.mean([_rejected(o, None) for o in cat])), 4)
        if cat
        else None,
        "unknown_rate_on_catalogue": round(float(np.mean([_rejected(o, rule) for o in cat])), 4)
        if cat
        else None,
        "phantoms_per_frame_closed_set": round(sum(not _rejected(o, None) for o in other) / frames, 3),
        "phantoms_per_frame_open_set": round(len(kept_other) / frames, 3),
        "f1_p_r_closed_set": [round(v, 1) for v in _f1(rows, None)],
        "f1_p_r_open_set": [round(v, 1) for v in _f1(rows, rule)],
    }


def _fit_rule(on_cat: list[dict], others: list[dict], with_other: bool) -> tuple[float, float]:
    """The rule with the fewest objects kept on non-catalogue things of the calibration file
    among those that reject at most 5 % of its objects on catalogue objects (ties: the fewer
    rejected catalogue objects). Without "other" probabilities: the highest agreement
    threshold, as before."""
    grid = np.round(np.arange(0.0, 1.0, 0.01), 2)
    others_grid = [*np.round(np.arange(0.01, 1.0, 0.01), 2), OFF] if with_other else [OFF]
    best, best_key = (0.0, OFF), None
    for u in others_grid:
        for t in grid:
            rule = (float(t), float(u))
            rate = float(np.mean([_rejected(o, rule) for o in on_cat]))
            if rate > MAX_UNKNOWN:
                continue
            key = (sum(not _rejected(o, rule) for o in others), rate, -t)
            if best_key is None or key < best_key:
                best, best_key = rule, key
    return best


def fit(calib: Path, test: Path) -> None:
    load = lambda p: [json.loads(line) for line in Path(p).read_text().splitlines() if line.strip()]  # noqa: E731
    cal, tst = load(calib), load(test)
    on_cat = [o for r in cal for o in r["objects"] if o["fate"].startswith("catalogue")]
    others = [o for r in cal for o in r["objects"] if not o["fate"].startswith("catalogue")]
    # The size rule alone, at EXCESS: 1-4 % of the objects on catalogue objects (merged or bled
    # masks), few distractors (they are of the catalogue's sizes); kept for what real tables hold
    # that is much larger than the class it is taken for (a mug called a tuna can).
    size_rejects = np.mean([o["excess"] > EXCESS for o in on_cat])
    with_other = any(o.get("p_other", 0.0) > 0 for o in on_cat + others)
    rule = _fit_rule(on_cat, others, with_other)
    report = {
        "threshold": rule[0],
        "other_threshold": rule[1] if rule[1] < OFF else None,
        "size_rejects_on_catalogue_calibration": round(float(size_rejects), 4),
    }
    for name, rows in (("calibration", cal), ("test", tst)):
        for n in sorted({r["distractors"] for r in rows}):
            report[f"{name}, {n} distractors"] = _stats([r for r in rows if r["distractors"] == n], rule)
    print(json.dumps(report, indent=1))


def _seeds(text: str) -> list[int]:
    lo, _, hi = text.partition("-")
    return list(range(int(lo), int(hi or lo) + 1))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    c = sub.add_parser("capture")
    c.add_argument("--seeds", required=True, help="a range, e.g. 100-111")
    c.add_argument("--out", type=Path, required=True)
    c.add_argument("--distractors", type=int, default=4)
    c.add_argument("--level", default="normal")
    c.add_argument("--model", type=Path, default=None, help="a unet checkpoint (default: the shipped one)")
    c.add_argument(
        "--noise", action="store_true", help="a real camera's colour and depth faults on every view"
    )
    f = sub.add_parser("fit")
    f.add_argument("calib", type=Path)
    f.add_argument("test", type=Path)
    a = ap.parse_args()
    if a.cmd == "capture":
        capture(_seeds(a.seeds), a.out, a.distractors, a.level, a.model, a.noise)
    else:
        fit(a.calib, a.test)


if __name__ == "__main__":
    main()
