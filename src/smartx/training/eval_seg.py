"""Scoring a segmenter on a COCO dataset: mask AP (pycocotools) and per-view counting.

- ``ap50`` / ``ap``: COCO mask AP at IoU 0.5 and averaged over IoU 0.5:0.95
  (``COCOeval(iouType="segm")``, all areas, 100 detections). Instances marked
  ``iscrowd=1`` (barely visible) are ignored: detecting them is neither a hit nor a miss.
- ``per_class``: AP50 per class name (NaN-free: classes absent from the data are left out).
- ``ap50_agnostic``: AP50 with every class made one: how good the masks and instances
  are whatever their labels (the gap to ``ap50`` is what wrong classes cost).
- ``confusion``: what each true instance was detected as, class-agnostically matched
  (``confusion_table``): ``{true class: {detected class or "missed": n}}``.
- ``count_*``: the paper's count metric applied to each view alone: per class
  TP = min(pred, true), FP = max(pred - true, 0), FN = max(true - pred, 0), summed over
  views; true counts are the view's non-crowd instances, predicted counts the segmenter's
  instances by label. Objects outside the catalogue (``other``, a dataset made with
  ``--distractors``) and instances a segmenter trained with them calls ``other`` are left out
  of the counts (they are no catalogue class) and reported as ``count_other_*``; in the mask
  AP ``other`` is a class like the others where the dataset has it.
"""

from __future__ import annotations

import contextlib
import io
import time
from collections import Counter
from collections.abc import Mapping
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from smartx.catalogue.classes import OTHER
from smartx.core.errors import SmartxError
from smartx.scoring.metrics import CountScore, score_counts, total
from smartx.training.dataset import category_names, load_coco, noisy_depth, observations


def _rle(mask: np.ndarray) -> Mapping[str, Any]:
    from pycocotools import mask as mask_util

    rle = mask_util.encode(np.asfortranarray(mask.astype(np.uint8)))
    rle["counts"] = rle["counts"].decode("ascii")  # pyright: ignore[reportAttributeAccessIssue]  (bytes; pycocotools types it str)
    return rle


def coco_eval(coco_gt: dict[str, Any], detections: list[dict[str, Any]]) -> dict[str, Any]:
    """AP50, AP and per-class AP50 of ``detections`` (COCO result dicts) against ``coco_gt``."""
    from pycocotools.coco import COCO
    from pycocotools.cocoeval import COCOeval

    names = category_names()
    gt = COCO()
    gt.dataset = {
        "images": coco_gt["images"],
        "annotations": coco_gt["annotations"],
        "categories": coco_gt["categories"],
    }
    with contextlib.redirect_stdout(io.StringIO()):  # pycocotools prints its progress
        gt.createIndex()
        if not detections:
            return {
                "ap50": 0.0,
                "ap": 0.0,
                "per_class": {
                    names[c - 1]: 0.0
                    for c in sorted(
                        {a["category_id"] for a in coco_gt["annotations"] if not a.get("iscrowd")}
                    )
                },
            }
        dt = gt.loadRes(  # it takes a list of results too (pycocotools types it str); it writes into them
            [{k: d[k] for k in ("image_id", "category_id", "segmentation", "score")} for d in detections]  # pyright: ignore[reportArgumentType]
        )
        ev = COCOeval(gt, dt, iouType="segm")
        ev.evaluate()
        ev.accumulate()
        ev.summarize()
    precision = ev.eval["precision"]  # (iou, recall, class, area, maxdets)
    per_class = {}
    for k, cat in enumerate(ev.params.catIds):
        p = precision[0, :, k, 0, -1]
        p = p[p > -1]
        if len(p):  # -1: no ground truth of this class
            per_class[names[cat - 1]] = float(p.mean())
    return {"ap50": max(0.0, float(ev.stats[1])), "ap": max(0.0, float(ev.stats[0])), "per_class": per_class}


def class_agnostic(
    coco_gt: dict[str, Any], detections: list[dict[str, Any]]
) -> tuple[dict[str, Any], list[dict[str, Any]]]:
    """``coco_gt`` and ``detections`` with every category replaced by the first one."""
    one = coco_gt["categories"][0]["id"]
    gt = {**coco_gt, "annotations": [{**a, "category_id": one} for a in coco_gt["annotations"]]}
    return gt, [{**d, "category_id": one} for d in detections]


def confusion_table(
    coco_gt: dict[str, Any], detections: list[dict[str, Any]], iou: float = 0.5
) -> dict[str, dict[str, int]]:
    """Per view, detections in descending score order each take the unmatched non-crowd
    true instance whose mask they overlap most, if by IoU >= ``iou``, whatever the two
    classes; ``{true class: {class it was detected as, or "missed": count}}``."""
    from pycocotools import mask as mask_util

    names = category_names()
    truths: dict[int, list[dict[str, Any]]] = {}
    for a in coco_gt["annotations"]:
        if not a.get("iscrowd"):
            truths.setdefault(a["image_id"], []).append(a)
    found: dict[int, list[dict[str, Any]]] = {}
    for d in detections:
        found.setdefault(d["image_id"], []).append(d)
    table: dict[str, Counter] = {}
    for image, gts in truths.items():
        dts = sorted(found.get(image, []), key=lambda d: -d["score"])
        taken = np.zeros(len(gts), bool)
        if dts:
            overlap = np.asarray(
                mask_util.iou(
                    [d["segmentation"] for d in dts], [g["segmentation"] for g in gts], [0] * len(gts)
                )
            )
            for k, d in enumerate(dts):
                row = np.where(taken, -1.0, overlap[k])
                j = int(np.argmax(row))
                if row[j] >= iou:
                    taken[j] = True
                    table.setdefault(names[gts[j]["category_id"] - 1], Counter())[
                        names[d["category_id"] - 1]
                    ] += 1
        for g, hit in zip(gts, taken):
            if not hit:
                table.setdefault(names[g["category_id"] - 1], Counter())["missed"] += 1
    return {k: dict(sorted(v.items())) for k, v in sorted(table.items())}


def evaluate_segmenter(
    segmenter: Any,
    data: str | Path,
    max_images: int | None = None,
    progress: bool = False,
    depth_noise_mm: float = 0.0,
    noise_seed: int = 0,
) -> dict[str, Any]:
    """Run ``segmenter`` on every view of the dataset and score it (see module doc).

    Views are grouped by (scene, render) into Observations, so segmenters that look at
    several views (the oracle) see what they would see in an episode. ``depth_noise_mm``
    adds Gaussian noise to every view's depth first (seeded by ``noise_seed`` and the
    image id): how the model would fare on a real sensor's depth.
    """
    if not depth_noise_mm >= 0:
        raise SmartxError(f"--depth-noise-mm must be 0 or more, got {depth_noise_mm}")
    coco, _ = load_coco(data)
    names = category_names()
    detections: list[dict[str, Any]] = []
    scores: list[CountScore] = []
    used_images: list[dict[str, Any]] = []
    seconds = 0.0
    other_true = other_found = 0
    truths = _true_counts(coco, names)
    bar = None
    if progress:
        from smartx.training.dataset import _progress

        bar = _progress()
        task = bar.add_task("evaluating", total=min(len(coco["images"]), max_images or len(coco["images"])))
        bar.start()
    try:
        for images, obs in observations(data):
            if max_images is not None and len(used_images) >= max_images:
                break
            if depth_noise_mm:
                obs = _with_depth_noise(obs, images, depth_noise_mm, noise_seed)
            t = time.perf_counter()
            per_view = segmenter.segment(obs)
            seconds += time.perf_counter() - t
            for im, inst in zip(images, per_view):
                used_images.append(im)
                labels = inst.labels
                for m, lab, s in zip(inst.masks, labels, inst.scores):
                    detections.append(
                        {
                            "image_id": im["id"],
                            "category_id": int(lab),
                            "segmentation": _rle(m),
                            "score": float(s),
                        }
                    )
                truth = truths.get(im["id"], Counter())
                pred = Counter(names[int(lab) - 1] for lab in labels)
                other_true += truth.pop(OTHER, 0)
                other_found += pred.pop(OTHER, 0)
                scores.append(score_counts(pred, truth))
            if bar:
                bar.advance(task, len(images))
    finally:
        if bar:
            bar.stop()
    result = _mask_scores(coco, used_images, detections)
    count = total(scores)
    describe = segmenter.describe() if hasattr(segmenter, "describe") else {}
    result.update(
        {
            "count_precision": count.precision,
            "count_recall": count.recall,
            "count_f1": count.f1,
            "count_tp": count.tp,
            "count_fp": count.fp,
            "count_fn": count.fn,
            "count_other_true": other_true,
            "count_other_found": other_found,
            "images": len(used_images),
            "detections": len(detections),
            "seconds_per_view": seconds / max(1, len(used_images)),
            "segmenter": describe.get("name", getattr(segmenter, "name", "?")),
            "uses_ground_truth": bool(getattr(segmenter, "uses_ground_truth", False)),
            "depth_noise_mm": float(depth_noise_mm),
        }
    )
    return result


def _true_counts(coco: dict[str, Any], names) -> dict[int, Counter]:
    """image id -> how many of each class it shows (crowd instances do not count)."""
    truths: dict[int, Counter] = {}
    for a in coco["annotations"]:
        if not a.get("iscrowd"):
            truths.setdefault(a["image_id"], Counter())[names[a["category_id"] - 1]] += 1
    return truths


def _with_depth_noise(obs, images: list[dict[str, Any]], depth_noise_mm: float, noise_seed: int):
    """``obs`` with Gaussian noise on every view's depth, seeded by ``noise_seed`` and the image id."""
    return replace(
        obs,
        views=tuple(
            replace(
                v,
                depth=noisy_depth(
                    v.depth,
                    depth_noise_mm / 1000,
                    np.random.default_rng([noise_seed, int(im["id"])]),
                ),
            )
            for im, v in zip(images, obs.views)
        ),
    )


def _mask_scores(
    coco: dict[str, Any], used_images: list[dict[str, Any]], detections: list[dict[str, Any]]
) -> dict[str, Any]:
    """COCO mask AP (by class and class-agnostic) and the confusion table, on the views used."""
    ids = {im["id"] for im in used_images}
    gt = {
        "images": used_images,
        "annotations": [a for a in coco["annotations"] if a["image_id"] in ids],
        "categories": coco["categories"],
    }
    result = coco_eval(gt, detections)
    result["ap50_agnostic"] = coco_eval(*class_agnostic(gt, detections))["ap50"] if detections else 0.0
    result["confusion"] = confusion_table(gt, detections)
    return result
