"""How likely each recognised object is wrong, and how: per error kind (duplicate, fragment
merge, confusion), a logistic model over the object's error evidence (``evidence.py``),
fitted by ``research/error_evidence.py`` on calibration scenes and shipped as
``error_evidence_model.json`` (read as JSON). Why these features: docs/experiments/error-evidence.md.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from functools import cache
from importlib import resources

import numpy as np

from smartx.core.errors import SmartxError
from smartx.perception.recognition.evidence import look_evidence
from smartx.perception.recognition.looks import chance_counts

MODEL_FILE = "error_evidence_model.json"


def model_inputs(ev: dict) -> dict[str, float]:
    """The models' features from one ``ObjectEvidence.to_dict()`` (``research/error_evidence.py``
    fits the models on this transform)."""
    return {
        "single_view": float(ev["views"] == 1),
        "views": float(ev["views"]),
        "label_agreement": ev["label_agreement"],
        "agreement": ev["agreement"],
        "margin": ev["margin"],
        "score": ev["score"],
        "log_points": float(np.log1p(ev["points"])),
        "size_ratio": min(ev["size_ratio"], 5.0),
        "area_ratio": min(ev["area_ratio"], 5.0),
        "fits": float(ev["fits"]),
        "fits_runner_up": float(ev["fits_runner_up"]),
        "excess": ev["excess"],
        "same_class_near": float(ev["same_class_near"]),
        "log_same_class_gap": float(np.log(ev["same_class_gap"] + 1e-3)),
        # a near twin that would fit with it: the duplicate's (and the split's) signature
        "union_fits_near": float(ev["union_fits"] and ev["same_class_gap"] < 0.03),
        "log_runner_up_gap": float(np.log(ev["runner_up_gap"] + 1e-3)),
        "log_any_gap": float(np.log(ev["any_gap"] + 1e-3)),
        "log_mask_pixels": float(np.log1p(ev["mask_pixels"])),
        "mask_spread": ev["mask_spread"],
        "unexplained_near": ev["unexplained_near"] * 1e4,  # cm^2
    }


@dataclass(frozen=True)
class LogisticModel:
    """P(kind) = sigmoid(w0 + w . (x - mean) / scale) over named features."""

    features: tuple[str, ...]
    mean: np.ndarray
    scale: np.ndarray
    weights: np.ndarray  # bias first

    def predict(self, rows: list[dict[str, float]]) -> np.ndarray:
        if not rows:
            return np.zeros(0)
        x = np.array([[r[f] for f in self.features] for r in rows], float)
        z = (x - self.mean) / self.scale
        return 1.0 / (1.0 + np.exp(-(self.weights[0] + z @ self.weights[1:])))


@cache
def error_models() -> dict[str, LogisticModel]:
    """The shipped per-kind models (read once; JSON, never pickle)."""
    text = resources.files("smartx.perception.recognition").joinpath(MODEL_FILE).read_text()
    out = {}
    for kind, m in json.loads(text)["models"].items():
        w = np.asarray(m["weights"], float)
        if len(w) != len(m["features"]) + 1:
            raise SmartxError(
                f"{MODEL_FILE}: model {kind!r} has {len(w)} weights for {len(m['features'])} features"
            )
        out[kind] = LogisticModel(tuple(m["features"]), np.asarray(m["mean"]), np.asarray(m["scale"]), w)
    return out


def kind_chance(evidence, kind: str) -> np.ndarray:
    """Each object's P(``kind``) from a ``LookEvidence``."""
    return error_models()[kind].predict([model_inputs(o.to_dict()) for o in evidence.objects])


def error_chance(evidence, kinds) -> np.ndarray:
    """Each object's P(any of ``kinds``) (noisy-or of the kinds' models)."""
    rows = [model_inputs(o.to_dict()) for o in evidence.objects]
    clean = np.ones(len(rows))
    for kind in kinds:
        clean *= 1.0 - error_models()[kind].predict(rows)
    return 1.0 - clean


COUNTED = "counted_duplicate"  # refitted on every look of pushed episodes, 5 cameras (with 2 it drops right objects)


def distinct_chance(recognition, instances, height_map, grid, config) -> np.ndarray:
    """Each recognised object's chance of being an object of its own, not a duplicate of a
    neighbour: what ``--combine evidence`` and ``map`` count it as."""
    if not recognition.objects:
        return np.zeros(0)
    evidence = look_evidence(
        recognition, instances=instances, height_map=height_map, grid=grid, config=config
    )
    return 1.0 - kind_chance(evidence, COUNTED)


def distinct_counts(recognition, instances, height_map, grid, config) -> tuple[np.ndarray, dict[str, float]]:
    """Each object's distinct chance and the look's counts by them: what ``--combine evidence``
    combines over the looks (an episode's, or ``recognise``'s frames folders)."""
    chances = distinct_chance(recognition, instances, height_map, grid, config)
    return chances, chance_counts([o.class_name for o in recognition.objects], chances.tolist())
