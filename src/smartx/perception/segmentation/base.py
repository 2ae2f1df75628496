"""What a segmenter returns for one view, and the protocol every segmenter follows."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np

from smartx.catalogue.classes import NUM_CLASSES
from smartx.sim.scene import Observation

SCORE_THRESHOLD = 0.35  # the paper's segmentation confidence threshold


@dataclass(frozen=True, eq=False)
class Instances:
    """N instances of one view. Class column 0 is background, 1..27 the catalogue's classes,
    and 28 ``other`` (outside the catalogue) for a segmenter trained with distractors."""

    masks: np.ndarray  # (N, H, W) bool
    class_probs: np.ndarray  # (N, 28) float32, rows sum to 1; (N, 29) with "other"
    scores: np.ndarray  # (N,) float32 in [0, 1]
    boxes: np.ndarray  # (N, 4) int32 x0, y0, x1, y1 (x1, y1 exclusive)
    fg_probs: np.ndarray  # (N, H, W) float32 foreground probability inside each box, 0 outside

    def __len__(self) -> int:
        return len(self.scores)

    @property
    def labels(self) -> np.ndarray:
        """(N,) predicted class index 1..27, or 28 (``other``), the most probable foreground class."""
        if len(self) == 0:
            return np.zeros(0, dtype=np.int64)
        return 1 + np.argmax(self.class_probs[:, 1:], axis=1)

    @staticmethod
    def empty(height: int, width: int) -> Instances:
        return Instances(
            masks=np.zeros((0, height, width), bool),
            class_probs=np.zeros((0, NUM_CLASSES + 1), np.float32),
            scores=np.zeros(0, np.float32),
            boxes=np.zeros((0, 4), np.int32),
            fg_probs=np.zeros((0, height, width), np.float32),
        )

    def select(self, keep: np.ndarray) -> Instances:
        return Instances(
            self.masks[keep], self.class_probs[keep], self.scores[keep], self.boxes[keep], self.fg_probs[keep]
        )


def mask_boxes(masks: np.ndarray) -> np.ndarray:
    """Tight (x0, y0, x1, y1) boxes of boolean masks (N, H, W); exclusive upper corner."""
    boxes = np.zeros((len(masks), 4), np.int32)
    for i, m in enumerate(masks):
        ys, xs = np.nonzero(m.any(axis=1))[0], np.nonzero(m.any(axis=0))[0]
        if len(ys):
            boxes[i] = (xs[0], ys[0], xs[-1] + 1, ys[-1] + 1)
    return boxes


class Segmenter(Protocol):
    """Turns each view of an observation into instances.

    Learned segmenters read only ``view.rgb``. Only a segmenter that declares
    ``uses_ground_truth = True`` (the oracle) may read ``view.seg`` and
    ``observation.object_classes``; every output records which one was used.

    ``segments_while_rendering = True`` (optional, False when absent) lets an episode
    segment each view alone in a worker thread while the next one renders
    (``episode/overlap.py``): for a segmenter whose views do not depend on each other and
    whose inference releases the GIL (which pybullet holds while it renders).
    """

    name: str
    uses_ground_truth: bool

    def segment(self, observation: Observation) -> list[Instances]: ...

    def describe(self) -> dict: ...
