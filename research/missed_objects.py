"""What became of each object a segmenter did not find, per class: error analysis (issue #11).

For every object of a dataset's views (ground truth, for scoring only) of at least
``--min-area`` pixels, at full view size, the segmenter's instances (any score) decide
its fate, first match wins:

- background: under half its pixels are in any instance;
- found / low score / wrong class: an instance overlaps it by IoU >= 0.5 and has its class
  and a score at the threshold, or a score under it, or another class;
- split: two or more instances each hold at least 15 % of its pixels;
- merged: the instance holding most of it is over twice its size;
- other: a single instance that is too small or too large for IoU 0.5.

Classes are listed worst first, compact ones (not given with ``--classes``) pooled.

    python research/missed_objects.py --data val_c --data val_d
"""

from __future__ import annotations

import argparse
from collections import Counter, defaultdict

import numpy as np
import torch

FATES = ("found", "low score", "wrong class", "split", "merged", "background", "other")
THIN = "spoon,spatula,large_clamp,large_marker,scissors,extra_large_clamp"


def fate(
    truth: np.ndarray, cls: str, masks: np.ndarray, labels: list[str], scores: np.ndarray, threshold: float
) -> str:
    """The fate of one object (boolean mask ``truth``) among instances ``masks`` (N, H, W)."""
    area = truth.sum()
    inter = masks[:, truth].sum(1) if len(masks) else np.zeros(0)
    if inter.sum() < 0.5 * area:
        return "background"
    sizes = masks.reshape(len(masks), -1).sum(1)
    iou = inter / (sizes + area - inter)
    best = int(np.argmax(iou))
    if iou[best] >= 0.5:
        if labels[best] != cls:
            return "wrong class"
        return "found" if scores[best] >= threshold else "low score"
    if (inter >= 0.15 * area).sum() >= 2:
        return "split"
    return "merged" if sizes[int(np.argmax(inter))] > 2 * area else "other"


def main() -> None:
    from smartx.catalogue.classes import class_names
    from smartx.perception.segmentation.model import SCORE_THRESHOLD, UNetSegmenter, default_checkpoint
    from smartx.training.dataset import observations

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", default=None, help="a segmenter checkpoint [default: the shipped one]")
    ap.add_argument("--data", action="append", required=True, help="a make-dataset folder (repeatable)")
    ap.add_argument("--classes", default=THIN, help="classes listed on their own (comma-separated)")
    ap.add_argument(
        "--min-area", type=int, default=50, help="smaller objects (pixels in the view) are skipped"
    )
    ap.add_argument("--threads", type=int, default=2)
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    names = class_names()
    own = set(args.classes.split(","))
    seg = UNetSegmenter(
        args.model or default_checkpoint(), score_threshold=0.0
    )  # every instance; the threshold is applied here
    fates: dict[str, Counter] = defaultdict(Counter)
    for data in args.data:
        for _, obs in observations(data):
            for view, inst in zip(obs.views, seg.segment(obs)):
                labels = [names[int(label) - 1] for label in inst.labels]
                for oid in np.unique(view.seg[view.seg >= 0]):
                    truth = view.seg == oid
                    if truth.sum() < args.min_area:
                        continue
                    cls = obs.object_classes[int(oid)]
                    fates[cls if cls in own else "(compact)"][
                        fate(truth, cls, inst.masks, labels, inst.scores, SCORE_THRESHOLD)
                    ] += 1
    print(f"{'class':20s} {'objects':>7s} " + " ".join(f"{f:>11s}" for f in FATES))
    for cls in sorted(fates, key=lambda c: fates[c]["found"] / sum(fates[c].values())):
        n = sum(fates[cls].values())
        print(f"{cls:20s} {n:7d} " + " ".join(f"{fates[cls][f] / n:11.2f}" for f in FATES))


if __name__ == "__main__":
    main()
