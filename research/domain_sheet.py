"""A contact sheet of a make-dataset folder: each view's RGB beside its depth (turbo colours,
black: no reading), for looking at what ``--domain real`` renders (docs/guides/real-camera.md);
the masks annotated ``other`` (``--distractors``) outlined in magenta on the RGB.

    smartx make-dataset --out real_demo --scenes 2 --seed 7 --renders-per-scene 3 --domain real --levels normal,hard
    python research/domain_sheet.py real_demo docs/figures/real-camera/domain-real.png
    smartx make-dataset --out dis_demo --scenes 2 --seed 7 --renders-per-scene 2 --domain real --levels normal,hard --distractors 5 --backdrop random
    python research/domain_sheet.py dis_demo docs/figures/real-camera/distractors.png
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import cv2
import numpy as np


def _others(folder: Path) -> dict[str, list]:
    """Image file name -> the RLE masks annotated ``other`` in it."""
    coco = json.loads((folder / "annotations.json").read_text())
    other = {c["id"] for c in coco["categories"] if c["name"] == "other"}
    names = {im["id"]: Path(im["file_name"]).name for im in coco["images"]}
    out: dict[str, list] = {}
    for a in coco["annotations"]:
        if a["category_id"] in other:
            out.setdefault(names[a["image_id"]], []).append(a["segmentation"])
    return out


def sheet(folder: Path, columns: int = 2, scale: float = 0.3) -> np.ndarray:
    from pycocotools import mask as mask_util

    tiles = []
    others = _others(folder)
    for rgb_file in sorted((folder / "images").glob("*.png")):
        rgb = cv2.imread(str(rgb_file))
        for rle in others.get(rgb_file.name, []):
            m = mask_util.decode({**rle, "counts": rle["counts"].encode()}).astype(np.uint8)
            contours, _ = cv2.findContours(m, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
            cv2.drawContours(rgb, contours, -1, (255, 0, 255), 3, cv2.LINE_AA)
        depth = cv2.imread(str(folder / "depth" / rgb_file.name), cv2.IMREAD_UNCHANGED).astype(np.float64)
        lo, hi = np.percentile(depth[depth > 0], [2, 98])
        colour = cv2.applyColorMap(
            (255 * np.clip((depth - lo) / (hi - lo), 0, 1)).astype(np.uint8), cv2.COLORMAP_TURBO
        )
        colour[depth == 0] = 0
        tiles.append(np.concatenate([rgb, colour], axis=1))
    rows = -(-len(tiles) // columns)
    tiles += [np.zeros_like(tiles[0])] * (rows * columns - len(tiles))
    grid = np.concatenate(
        [np.concatenate(tiles[c * rows : (c + 1) * rows], axis=0) for c in range(columns)], axis=1
    )
    return cv2.resize(grid, None, fx=scale, fy=scale, interpolation=cv2.INTER_AREA)


if __name__ == "__main__":
    out = Path(sys.argv[2])
    out.parent.mkdir(parents=True, exist_ok=True)
    cv2.imwrite(str(out), sheet(Path(sys.argv[1])))
