"""Where a segmenter's offset votes land, per class: a diagnostic for thin objects (issue #11).

For every instance of a dataset (ground truth, for scoring only), at the network's output
(stride 2): the share of its pixels whose vote (pixel + predicted offset) lands within
``--radius`` output pixels of its true centre (of mass, or `--centre inside`), and the centre heatmap there.
Classes are listed worst first. The grouping gives a pixel to the centre its vote is
nearest, so an object whose votes scatter is cut into pieces or lost to a neighbour.

    python research/offset_votes.py --model assets/models/segmenter.pt --data val_c
"""

from __future__ import annotations

import argparse
from collections import defaultdict

import numpy as np
import torch


def main() -> None:
    from smartx.catalogue.classes import class_names
    from smartx.perception.segmentation.model import OFFSET_SCALE, load_model, normalise
    from smartx.training.dataset import CENTRES, SegDataset, TargetConfig, _sample_ids, inside_centres

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", required=True, help="a segmenter checkpoint")
    ap.add_argument("--data", required=True, help="a make-dataset folder")
    ap.add_argument(
        "--radius", type=float, default=6.0, help="output pixels (6 at stride 2 is 12 input pixels)"
    )
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument(
        "--centre",
        choices=CENTRES,
        default="mass",
        help="the centre the model was trained to vote for (train-seg --centre)",
    )
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    model, _ = load_model(args.model)
    model.eval()
    c = model.config
    ds = SegDataset(args.data, TargetConfig(c.input_width, c.input_height, stride=2), depth=c.depth)
    names = ["background", *class_names()]
    seen = defaultdict(lambda: np.zeros(4))  # instances, share of votes near, centre heatmap, area
    with torch.inference_mode():
        for i in range(len(ds)):
            sample = ds[i]
            height = sample.get("height")
            out = model(normalise(sample["image"][None], None if height is None else height[None]))
            offset = out["offset"][0].numpy() * OFFSET_SCALE
            centre = torch.sigmoid(out["center"][0, 0]).numpy()
            h, w = offset.shape[1:]
            ids = _sample_ids(ds.ids[i], h, w)  # as the training targets are made
            yy, xx = np.mgrid[0:h, 0:w]
            n = len(ds.classes[i])
            fg = ids >= 0
            area = np.maximum(np.bincount(ids[fg], minlength=n), 1)
            mx, my = np.bincount(ids[fg], xx[fg], n) / area, np.bincount(ids[fg], yy[fg], n) / area
            if args.centre == "inside":
                mx, my = inside_centres(ids, mx, my)
            for k, cls in enumerate(ds.classes[i]):
                m = ids == k
                if ds.crowd[i][k] or m.sum() < 5:
                    continue
                cx, cy = mx[k], my[k]
                near = np.hypot(xx[m] + offset[0][m] - cx, yy[m] + offset[1][m] - cy) < args.radius
                seen[int(cls)] += (1, near.mean(), centre[int(round(cy)), int(round(cx))], m.sum())
    print(f"{'class':22s} {'objects':>7s} {'votes near':>10s} {'centre':>7s} {'area px':>8s}")
    for cls, (n, near, cen, area) in sorted(seen.items(), key=lambda t: t[1][1] / t[1][0]):
        print(f"{names[cls]:22s} {int(n):7d} {near / n:10.2f} {cen / n:7.2f} {area / n:8.0f}")


if __name__ == "__main__":
    main()
