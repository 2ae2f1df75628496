"""The oracle segmenter: ground-truth instance ids made to behave like a real network.

A perfect oracle would make every uncertainty map flat and every push pointless, so
the ground truth goes through a seeded noise model shaped like a trained segmenter's
errors:

- *missed* instances: the less of an object a view shows (its visible fraction,
  estimated from its pixel area against the larger of the class's typical projected
  area and its largest area in any view), the likelier it is dropped;
- *confused* classes: small or occluded instances get a softer class distribution,
  and sometimes most of the mass moves to a random other class;
- *uncertain edges*: the foreground probability is ~1 deep inside a mask and falls
  to ~0.5 at its edge and towards 0 in a band outside it (inside the box); noise in
  that band makes the thresholded mask edges ragged;
- *scores* follow the confidence: detections under SCORE_THRESHOLD are dropped.

Distractors (``Observation.distractors``: bodies outside the catalogue) are missed as
objects are, and a detected one is labelled ``other`` (class column 28, in every view's
distributions when the observation has distractors), never a catalogue class: recognition
reports it as unknown, as a segmenter trained with distractors would.

Same seed and same observation give the same output: the noise is drawn from the seed and
the observation's content (each view's name, ids and depth, and the objects' classes), so
one view gets the same masks whichever strategy or episode produced it, and strategies
start from equal no-push scores on one scene. It reads ground truth
(``uses_ground_truth = True``): a labelled upper bound and a test fixture, never a
result.
"""

from __future__ import annotations

import hashlib
from dataclasses import asdict, dataclass, replace
from typing import Any

import numpy as np

from smartx.catalogue.classes import NUM_CLASSES, OTHER_INDEX, class_by_name
from smartx.core.errors import SmartxError
from smartx.perception.segmentation.base import SCORE_THRESHOLD, Instances
from smartx.sim.scene import Observation, View


@dataclass(frozen=True)
class OracleNoise:
    min_area: int = 40  # pixels: fewer are never detected
    visible_mid: float = 0.18  # visible fraction detected half of the time
    visible_width: float = 0.05  # softness of that step
    full_visibility: float = 0.6  # visible fraction from which an instance counts as fully seen
    small_area: int = 1500  # pixels: smaller instances get softer class distributions
    confuse_max: float = 0.4  # chance of a confused class for a barely visible instance
    edge_band: float = 2.5  # pixels: width of the uncertain band at a mask's edge
    edge_noise: float = 0.12  # foreground-probability noise at the edge
    box_margin: int = 4  # pixels of slack around the mask in the returned box
    score_threshold: float = SCORE_THRESHOLD


class OracleSegmenter:
    name = "oracle"
    uses_ground_truth = True

    def __init__(self, seed: int = 0, noise: OracleNoise = OracleNoise()):
        self.seed = int(seed)
        self.noise = noise

    def describe(self) -> dict:
        return {
            "name": self.name,
            "uses_ground_truth": True,
            "description": "oracle (ground truth + noise model)",
            "seed": self.seed,
            "noise": asdict(self.noise),
        }

    def _rngs(self, observation: Observation) -> tuple[np.random.Generator, np.random.Generator]:
        """Seeded by (seed, observation content): a re-run on the same views repeats itself.
        The objects' stream (first) and the distractors' (second) both leave the distractors'
        pixels out: distractors that hide nothing leave every object's noise as it was."""
        h = hashlib.blake2b(digest_size=16)
        for v in observation.views:
            seg, depth = v.seg, v.depth
            if observation.distractors:  # as if they were not there
                away = np.isin(seg, observation.distractors)
                seg = np.where(away, -1, seg).astype(seg.dtype)
                depth = None if depth is None else np.where(away, np.inf, depth).astype(depth.dtype)
            h.update(v.name.encode())
            h.update(np.ascontiguousarray(seg).tobytes())
            if depth is not None:
                h.update(np.ascontiguousarray(depth).tobytes())
        for k in sorted(observation.object_classes):
            h.update(f"{k}:{observation.object_classes[k]};".encode())
        words = np.frombuffer(h.digest(), dtype=np.uint32).tolist()
        return (
            np.random.default_rng(np.random.SeedSequence([self.seed, *words])),
            np.random.default_rng(np.random.SeedSequence([self.seed, *words, 0xD157])),
        )

    def segment(self, observation: Observation) -> list[Instances]:
        rng, other_rng = self._rngs(observation)
        classes = observation.object_classes
        areas = []
        for v in observation.views:
            if v.seg is None:
                raise SmartxError(f"the oracle needs ground-truth ids, but view {v.name} has none")
            ids, counts = np.unique(v.seg[v.seg >= 0], return_counts=True)
            areas.append(dict(zip(ids.tolist(), counts.tolist())))
        largest: dict[int, int] = {}
        for a in areas:
            for k, n in a.items():
                largest[k] = max(largest.get(k, 0), n)
        others = frozenset(observation.distractors)
        return [
            self._view(v, a, largest, classes, others, rng, other_rng)
            for v, a in zip(observation.views, areas)
        ]

    def _typical_area(self, view: View, obj_mask: np.ndarray, class_name: str) -> float:
        """Pixels the whole object would cover at its depth (median face of its box)."""
        if view.depth is None:
            return 0.0
        z = view.depth[obj_mask]
        z = z[np.isfinite(z) & (z > 0)]
        if len(z) == 0:
            return 0.0
        e = sorted(class_by_name(class_name).extents)
        face = sorted([e[0] * e[1], e[0] * e[2], e[1] * e[2]])[1]
        f = 0.5 * (view.intrinsics.fx + view.intrinsics.fy)
        return float(0.8 * face * (f / np.median(z)) ** 2)

    def _view(
        self,
        view: View,
        areas: dict[int, int],
        largest: dict[int, int],
        classes: dict[int, str],
        others: frozenset[int],
        rng: np.random.Generator,
        other_rng: np.random.Generator,
    ) -> Instances:
        nz = self.noise
        H, W = view.seg.shape
        width = NUM_CLASSES + 1 + bool(others)  # an "other" column where there are distractors
        masks, probs, scores, boxes, fgs = [], [], [], [], []
        for obj in sorted(areas):
            if obj in others:  # from their own stream: they shift no object's draws
                found = self._other(view, obj, areas[obj], largest, width, other_rng)
                if found is not None:
                    for out, x in zip((masks, probs, scores, boxes, fgs), found):
                        out.append(x)
                continue
            if obj not in classes:
                continue
            area = areas[obj]
            true = class_by_name(classes[obj]).index
            # Draws happen for every object whatever the outcome: one object's fate never
            # shifts another's random stream.
            u_detect, u_confuse, conf_noise, alt_draw = (
                rng.random(),
                rng.random(),
                rng.normal(0, 0.05),
                int(rng.integers(1, NUM_CLASSES)),
            )
            edge_seed = int(rng.integers(0, 2**31))
            m = view.seg == obj
            full = max(largest.get(obj, area), self._typical_area(view, m, classes[obj]))
            vis = float(np.clip(area / max(full, 1.0), 0.0, 1.0))
            p_detect = (
                0.0
                if area < nz.min_area
                else float(1.0 / (1.0 + np.exp(-(vis - nz.visible_mid) / nz.visible_width)))
            )
            if u_detect >= p_detect:
                continue
            seen = min(1.0, vis / nz.full_visibility)
            size = min(1.0, area / nz.small_area) ** 0.5
            conf = float(np.clip(0.5 + 0.45 * seen * size + conf_noise, 0.3, 0.97))
            alt = alt_draw if alt_draw < true else alt_draw + 1  # uniform over the other classes
            bg = 0.02 + 0.1 * (1 - seen)
            rest = max(0.0, 1.0 - conf - bg)
            p = np.full(width, 0.3 * rest / (NUM_CLASSES - 2), np.float64)
            p[NUM_CLASSES + 1 :] = 0.0  # an object is never "other"
            p[0] = bg
            confused = u_confuse < nz.confuse_max * (1 - seen * size)
            top, second = (alt, true) if confused else (true, alt)
            p[top] = conf
            p[second] = 0.7 * rest
            p /= p.sum()
            mask, fg, box = self._edges(m, vis, np.random.default_rng(edge_seed))
            if not mask.any():
                continue
            score = float(p[top] * (0.7 + 0.3 * p_detect))
            if score < nz.score_threshold:
                continue
            masks.append(mask)
            probs.append(p.astype(np.float32))
            scores.append(score)
            boxes.append(box)
            fgs.append(fg)
        if not masks:
            empty = Instances.empty(H, W)
            return replace(empty, class_probs=np.zeros((0, width), np.float32))
        return Instances(
            np.stack(masks),
            np.stack(probs),
            np.array(scores, np.float32),
            np.array(boxes, np.int32),
            np.stack(fgs),
        )

    def _other(
        self, view: View, obj: int, area: int, largest: dict[int, int], width: int, rng: np.random.Generator
    ) -> tuple | None:
        """A distractor: detected as objects are (its visible fraction from its largest area
        in any view: it has no class size), then labelled ``other`` with the confidence an
        object seen as well would get; None: missed. (mask, probs, score, box, fg)."""
        nz = self.noise
        u_detect, conf_noise, edge_seed = rng.random(), rng.normal(0, 0.05), int(rng.integers(0, 2**31))
        vis = float(np.clip(area / max(largest.get(obj, area), 1), 0.0, 1.0))
        p_detect = (
            0.0
            if area < nz.min_area
            else float(1.0 / (1.0 + np.exp(-(vis - nz.visible_mid) / nz.visible_width)))
        )
        if u_detect >= p_detect:
            return None
        seen = min(1.0, vis / nz.full_visibility)
        size = min(1.0, area / nz.small_area) ** 0.5
        conf = float(np.clip(0.5 + 0.45 * seen * size + conf_noise, 0.5, 0.97))
        bg = 0.02 + 0.1 * (1 - seen)
        p = np.full(width, max(0.0, 1.0 - conf - bg) / NUM_CLASSES, np.float64)  # the rest over the catalogue
        p[0], p[OTHER_INDEX] = bg, conf
        p /= p.sum()
        mask, fg, box = self._edges(view.seg == obj, vis, np.random.default_rng(edge_seed))
        score = float(p[OTHER_INDEX] * (0.7 + 0.3 * p_detect))
        if not mask.any() or score < nz.score_threshold:
            return None
        return mask, p.astype(np.float32), score, box, fg

    def _edges(
        self, m: np.ndarray, vis: float, rng: np.random.Generator
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Foreground probability with a soft, noisy edge; the mask is where it exceeds 0.5."""
        import cv2

        nz = self.noise
        H, W = m.shape
        ys, xs = np.nonzero(m.any(1))[0], np.nonzero(m.any(0))[0]
        g = nz.box_margin
        x0, y0, x1, y1 = max(0, xs[0] - g), max(0, ys[0] - g), min(W, xs[-1] + 1 + g), min(H, ys[-1] + 1 + g)
        crop = m[y0:y1, x0:x1].astype(np.uint8)
        band = nz.edge_band * (1 + 1.5 * (1 - vis))  # occluded objects: vaguer edges
        # Pad so the crop's border does not count as background for the inside distance.
        pad = cv2.copyMakeBorder(crop, 1, 1, 1, 1, cv2.BORDER_REPLICATE)
        d_in = cv2.distanceTransform(pad, cv2.DIST_L2, 3)[1:-1, 1:-1]
        d_out = cv2.distanceTransform(1 - crop, cv2.DIST_L2, 3)
        inside = crop.astype(bool)
        p = np.where(inside, 1 - 0.5 * np.exp(-(d_in - 0.5) / band), 0.5 * np.exp(-(d_out - 0.5) / band))
        near = np.exp(-np.where(inside, d_in, d_out) / band)
        p = np.clip(p + rng.normal(0, nz.edge_noise, p.shape) * near, 0.0, 1.0).astype(np.float32)
        fg = np.zeros((H, W), np.float32)
        fg[y0:y1, x0:x1] = p
        mask = np.zeros((H, W), bool)
        mask[y0:y1, x0:x1] = p > 0.5
        return mask, fg, np.array([x0, y0, x1, y1], np.int32)


def create(seed: int = 0, **options: Any) -> OracleSegmenter:
    """Entry point ``smartx.segmenters: oracle``."""
    if options:
        raise SmartxError(f"unknown oracle segmenter option(s): {', '.join(sorted(options))} (known: seed)")
    return OracleSegmenter(seed=seed)
