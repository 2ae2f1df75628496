"""``smartx export-seg``: a checkpoint as an OpenVINO IR (fp32, or INT8 by NNCF's post-training
quantisation calibrated on a dataset's views), with the sha256 of its files and the accuracy
gates it passed, written beside it (``runtime.ir_beside``) where ``--runtime openvino`` finds it.

The gates compare the IR with the torch network in fp32 on a held-out dataset (``eval-seg``'s
scores): mask AP50 and count F1 within ``GATES`` of it, and no class's AP50 lower by more.
"""

from __future__ import annotations

import contextlib
import json
import os
import shutil
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

from smartx.core.errors import SmartxError
from smartx.core.files import file_sha256, write_atomic
from smartx.perception.segmentation.runtime import IR_FORMAT, IR_FORMAT_VERSION, _openvino, sidecar

GATES = {"ap50": 0.01, "count_f1": 0.01, "class_ap50": 0.03}  # the most the IR may lose


@contextlib.contextmanager
def _precision(bf16: bool | None):
    """``SMARTX_BF16`` set for the segmenters built inside (None: the machine's own rule)."""
    before = os.environ.get("SMARTX_BF16")
    if bf16 is not None:
        os.environ["SMARTX_BF16"] = "1" if bf16 else "0"
    try:
        yield
    finally:
        if before is None:
            os.environ.pop("SMARTX_BF16", None)
        else:
            os.environ["SMARTX_BF16"] = before


def calibration_inputs(segmenter, data: str | Path, views: int) -> list[np.ndarray]:
    """The first ``views`` views of a dataset as network inputs (1, C, H, W) float32."""
    from smartx.training.dataset import observations

    inputs: list[np.ndarray] = []
    for _, obs in observations(data):
        x = segmenter.observation_inputs(obs).float()
        inputs += [np.ascontiguousarray(v.numpy()) for v in x.split(1)]
        if len(inputs) >= views:
            break
    if not inputs:
        raise SmartxError(f"--calibration {data} holds no views")
    return inputs[:views]


def gate_validation(segmenter, fp32_model, data: str | Path, views: int):
    """NNCF's accuracy control on a validation dataset: its items (a view's network input, its
    COCO image record, its size) and a validation function giving the margin by which a model
    passes the AP50 and per-class AP50 gates against ``fp32_model`` there (0: just passes; the
    fp32 model itself has ``GATES["ap50"]``). Count F1 is left to the gates."""
    from smartx.perception.segmentation.model import head_activations, instances_from_outputs
    from smartx.training.dataset import load_coco, observations
    from smartx.training.eval_seg import _rle, coco_eval

    coco, _ = load_coco(data)
    items: list[tuple[np.ndarray, dict[str, Any], tuple[int, int]]] = []
    for images, obs in observations(data):
        x = segmenter.observation_inputs(obs).float()
        items += [
            (np.ascontiguousarray(v.numpy()), im, view.rgb.shape[:2])
            for v, im, view in zip(x.split(1), images, obs.views)
        ]
        if len(items) >= views:
            break
    items = items[:views]

    def scores(compiled, chosen: list) -> dict[str, Any]:
        detections, ids = [], set()
        for x, im, hw in chosen:
            result = compiled(x)
            sem, cen, off = head_activations({o.get_any_name(): result[o] for o in compiled.outputs})
            inst = instances_from_outputs(sem[0], cen[0], off[0], hw, segmenter.post)
            ids.add(im["id"])
            detections += [
                {"image_id": im["id"], "category_id": int(c), "segmentation": _rle(m), "score": float(p)}
                for m, c, p in zip(inst.masks, inst.labels, inst.scores)
            ]
        gt = {
            "images": [im for _, im, _ in chosen],
            "annotations": [a for a in coco["annotations"] if a["image_id"] in ids],
            "categories": coco["categories"],
        }
        return coco_eval(gt, detections)

    ov = _openvino()
    reference = scores(ov.Core().compile_model(fp32_model, "CPU", {"INFERENCE_PRECISION_HINT": "f32"}), items)

    def margin(compiled, chosen) -> tuple[float, None]:
        chosen = list(chosen)  # NNCF passes an iterator
        got = scores(compiled, chosen)
        if len(chosen) != len(items):  # NNCF's first call probes one item
            return got["ap50"], None
        worst = min(got["per_class"].get(k, 0.0) - ap for k, ap in reference["per_class"].items())
        return min(got["ap50"] - reference["ap50"] + GATES["ap50"], worst + GATES["class_ap50"]), None

    return items, margin


def gate_results(reference: dict[str, Any], candidate: dict[str, Any]) -> dict[str, Any]:
    """How ``candidate`` scores against ``reference`` (eval-seg results) on the gates."""
    classes = {
        name: candidate["per_class"].get(name, 0.0) - ap for name, ap in reference["per_class"].items()
    }
    worst = min(classes, key=lambda k: classes[k]) if classes else None
    checks = {
        "ap50": candidate["ap50"] - reference["ap50"] >= -GATES["ap50"],
        "count_f1": candidate["count_f1"] - reference["count_f1"] >= -GATES["count_f1"],
        "class_ap50": worst is None or classes[worst] >= -GATES["class_ap50"],
    }
    return {
        "passed": all(checks.values()),
        "checks": checks,
        "limits": GATES,
        "reference": {k: reference[k] for k in ("ap50", "ap", "count_f1", "seconds_per_view")},
        "ir": {k: candidate[k] for k in ("ap50", "ap", "count_f1", "seconds_per_view")},
        "worst_class": {"name": worst, "change": classes[worst] if worst else 0.0},
        "per_class_change": classes,
    }


def export_seg(
    checkpoint: str | Path,
    out: str | Path | None = None,
    *,
    int8: bool = False,
    calibration: str | Path | None = None,
    calibration_views: int = 300,
    gate_data: str | Path | None = None,
    ignore_heads: bool = False,
    validation: str | Path | None = None,
    progress=None,
) -> tuple[Path, dict[str, Any]]:
    """Write ``out`` (.xml + .bin + .json sidecar; default beside the checkpoint) and return it
    and the sidecar's record. ``gate_data``: score the IR against torch fp32 there (else gates unmeasured)."""
    import torch

    from smartx.perception.segmentation.model import UNetSegmenter, fuse_for_inference, load_model
    from smartx.perception.segmentation.runtime import ir_beside
    from smartx.training.eval_seg import evaluate_segmenter

    checkpoint = Path(checkpoint)
    if out is None:
        out = ir_beside(checkpoint) if int8 else checkpoint.with_name(f"{checkpoint.stem}.fp32.xml")
    out = Path(out)
    if out.suffix != ".xml":
        raise SmartxError(f"--out {out} must end in .xml (the .bin and .json go beside it)")
    if int8 and calibration is None:
        raise SmartxError("--int8 needs --calibration DATASET (views from make-dataset, not the test split)")
    if not int8 and calibration is not None:
        raise SmartxError("--calibration is for --int8")
    if calibration_views < 1:
        raise SmartxError(f"--calibration-views must be at least 1, got {calibration_views}")
    if validation is not None and not int8:
        raise SmartxError("--validation (NNCF's accuracy control) is for --int8")
    for option, folder in (
        ("--calibration", calibration),
        ("--gate-data", gate_data),
        ("--validation", validation),
    ):
        if folder is not None and not (Path(folder) / "annotations.json").is_file():
            raise SmartxError(f"{option} {folder} is not a dataset (no annotations.json)")
    say = progress or (lambda text: None)
    ov = _openvino()
    with _precision(False):  # the reference is torch fp32
        reference = UNetSegmenter(checkpoint, runtime="torch")
    network, _ = load_model(checkpoint)
    config = network.config
    with torch.no_grad():
        ov_model = ov.convert_model(
            fuse_for_inference(network),
            example_input=torch.zeros(1, config.in_channels, config.input_height, config.input_width),
        )
    record: dict[str, Any] = {
        "format": IR_FORMAT,
        "format_version": IR_FORMAT_VERSION,
        "checkpoint": checkpoint.name,
        "checkpoint_sha256": file_sha256(checkpoint),
        "precision": "int8" if int8 else "fp32",
        "input_size": [config.input_width, config.input_height],
        "openvino": ov.__version__,
    }
    if int8:
        import nncf

        assert calibration is not None  # checked above
        t = time.perf_counter()
        inputs = calibration_inputs(reference, calibration, calibration_views)
        say(f"calibrating on {len(inputs)} views of {calibration}")
        ignored = nncf.IgnoredScope(patterns=[".*head.*"]) if ignore_heads else None
        items: list = []
        if validation is None:
            ov_model = nncf.quantize(
                ov_model, nncf.Dataset(inputs), subset_size=len(inputs), ignored_scope=ignored
            )
        else:  # layers go back to fp32, the most harmful first, until the gates pass there
            say(f"accuracy control on {validation}: AP50 and each class's within the gates of fp32")
            items, margin = gate_validation(reference, ov_model, validation, calibration_views)
            ov_model = nncf.quantize_with_accuracy_control(
                ov_model,
                nncf.Dataset(inputs),
                nncf.Dataset(items, lambda item: item[0]),
                margin,
                max_drop=GATES["ap50"],  # fp32's own margin: the INT8 model must keep a margin of 0 or more
                subset_size=len(inputs),
                ignored_scope=ignored,
            )
        record.update(
            nncf=nncf.__version__,
            calibration={
                "data": str(calibration),
                "annotations_sha256": file_sha256(Path(calibration) / "annotations.json"),
                "views": len(inputs),
                "heads_in_fp32": ignore_heads,
                "accuracy_control": None
                if validation is None
                else {
                    "data": str(validation),
                    "annotations_sha256": file_sha256(Path(validation) / "annotations.json"),
                    "views": len(items),
                },
                "seconds": round(time.perf_counter() - t, 1),
            },
        )
    with tempfile.TemporaryDirectory(dir=out.parent if out.parent.exists() else None) as tmp:
        staged = Path(tmp) / out.name
        ov.save_model(ov_model, str(staged), compress_to_fp16=False)
        record.update(xml_sha256=file_sha256(staged), bin_sha256=file_sha256(staged.with_suffix(".bin")))
        record["gates"] = {"passed": False, "measured": False}
        if gate_data is not None:
            write_atomic(sidecar(staged), json.dumps(record))
            say(f"scoring torch fp32 and the IR on {gate_data}")
            with _precision(False):
                ref_scores = evaluate_segmenter(reference, gate_data)
            candidate = UNetSegmenter(checkpoint, ir=staged)
            ir_scores = evaluate_segmenter(candidate, gate_data)
            record["gates"] = {
                "measured": True,
                "data": str(gate_data),
                "ir_precision": candidate.precision,
                **gate_results(ref_scores, ir_scores),
            }
            from smartx.core.host import host, vnni

            record["gates"]["host"] = {**host(), "vnni": vnni()}  # where an INT8 IR computes as gated
        out.parent.mkdir(parents=True, exist_ok=True)
        shutil.move(staged.with_suffix(".bin"), out.with_suffix(".bin"))
        shutil.move(staged, out)
    write_atomic(
        sidecar(out), json.dumps(record, indent=1, sort_keys=True) + "\n"
    )  # last: it vouches for both
    return out, record
