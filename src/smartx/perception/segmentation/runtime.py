"""Where the segmenter's network runs: torch, or OpenVINO.

``torch`` runs the checkpoint's network (bf16 kernels on a CPU with native bf16). ``openvino``
runs the same network compiled by OpenVINO: the checkpoint's own IR when one was exported
beside it (``smartx export-seg``: ``<checkpoint>.int8.xml`` + ``.bin`` + ``.json``) and passed
its accuracy gates, otherwise the checkpoint converted in memory (fp32 weights: the same
outputs as torch to ~1e-5). ``auto`` takes OpenVINO where it is installed and either an IR
passed its gates or the CPU lacks native bf16 (where torch's bf16 path is the fast one).
An INT8 IR runs only on a CPU with VNNI (``host.vnni``), where it was gated: elsewhere its
8-bit dot products saturate, and the checkpoint is converted instead.
OpenVINO computes in fp32 on every CPU (an INT8 IR's other layers too).

An IR is data, never code: OpenVINO builds only its own operations (a program must add an
extension library itself, and smartx never does), and before one is compiled its two files
must match the sha256 its sidecar records, and every operation must come from an opset.
"""

from __future__ import annotations

import importlib.util
import json
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from smartx.core.errors import SmartxError
from smartx.core.files import file_sha256

RUNTIMES = ("auto", "torch", "openvino")
IR_FORMAT = "smartx-openvino-ir"
IR_FORMAT_VERSION = 1
OUTPUTS = ("semantic", "center", "offset")

if TYPE_CHECKING:
    import torch


def check_runtime(runtime: str) -> str:
    if runtime not in RUNTIMES:
        raise SmartxError(f"--runtime must be one of {', '.join(RUNTIMES)}, got {runtime!r}")
    return runtime


def openvino_installed() -> bool:
    return importlib.util.find_spec("openvino") is not None


def _openvino():
    try:
        import openvino
    except ImportError:
        raise SmartxError(
            "--runtime openvino needs OpenVINO, a dependency of smartx: pip install openvino (or --runtime torch)"
        ) from None
    return openvino


def ir_beside(checkpoint: str | Path) -> Path:
    """Where ``export-seg`` writes a checkpoint's INT8 IR by default (its ``.xml``)."""
    checkpoint = Path(checkpoint)
    return checkpoint.with_name(f"{checkpoint.stem}.int8.xml")


def sidecar(xml: Path) -> Path:
    return xml.with_suffix(".json")


@dataclass(frozen=True)
class IrInfo:
    """An IR's sidecar: what it was made from and how it scored."""

    xml: Path
    checkpoint_sha256: str
    precision: str  # int8 | fp32
    gates_passed: bool
    record: dict[str, Any]


def read_ir_info(xml: str | Path) -> IrInfo:
    """The sidecar of an IR, its two files checked against the sha256 it records."""
    xml = Path(xml)
    side, binary = sidecar(xml), xml.with_suffix(".bin")
    for path in (xml, binary, side):
        if not path.is_file():
            raise SmartxError(f"OpenVINO IR {xml}: {path.name} does not exist")
    try:
        record = json.loads(side.read_text())
        if record.get("format") != IR_FORMAT or record.get("format_version") != IR_FORMAT_VERSION:
            raise SmartxError(
                f"{side} is not a smartx IR sidecar of format version {IR_FORMAT_VERSION} "
                f"(format {record.get('format')!r}, version {record.get('format_version')!r})"
            )
        want = {xml.name: record["xml_sha256"], binary.name: record["bin_sha256"]}
        info = IrInfo(
            xml,
            str(record["checkpoint_sha256"]),
            str(record["precision"]),
            bool(record.get("gates", {}).get("passed", False)),
            record,
        )
    except (ValueError, KeyError, TypeError, AttributeError) as e:
        raise SmartxError(f"{side} is not a readable IR sidecar ({type(e).__name__}: {e})") from None
    for path in (xml, binary):
        if file_sha256(path) != want[path.name]:
            raise SmartxError(f"OpenVINO IR {path} does not match the sha256 in {side.name}; refusing it")
    return info


def usable_ir(checkpoint: str | Path) -> IrInfo | None:
    """The IR exported beside ``checkpoint`` if it was made from these very bytes, passed its
    gates and the CPU computes it as it was gated (INT8: VNNI); None when there is none, it is
    stale or failed, or would saturate here (then OpenVINO converts the checkpoint)."""
    from smartx.core.host import vnni

    xml = ir_beside(checkpoint)
    if not xml.is_file():
        return None
    info = read_ir_info(xml)
    if info.checkpoint_sha256 != file_sha256(checkpoint) or not info.gates_passed:
        return None
    if info.precision == "int8" and not vnni():
        return None
    return info


def resolve(runtime: str, checkpoint: str | Path, device: str = "cpu") -> str:
    """``torch`` or ``openvino``: what ``runtime`` means for this checkpoint on this machine."""
    from smartx.core.host import bf16

    check_runtime(runtime)
    if runtime == "openvino" and not device.startswith("cpu"):
        raise SmartxError(f"--runtime openvino runs on the CPU; --device {device} is torch's")
    if runtime != "auto":
        return runtime
    if not device.startswith("cpu") or not openvino_installed():
        return "torch"
    return "openvino" if usable_ir(checkpoint) is not None or not bf16() else "torch"


class OpenVinoNetwork:
    """A compiled OpenVINO model called like the torch network: a (1, C, H, W) float tensor
    -> {"semantic", "center", "offset"} tensors (the heads' raw outputs)."""

    def __init__(self, model: Any, config: Any, precision: str, source: str) -> None:
        import torch

        ov = _openvino()
        self.config, self.precision, self.source = config, precision, source
        shape = [1, config.in_channels, config.input_height, config.input_width]
        model.reshape({model.inputs[0]: shape})
        names = {o.get_any_name() for o in model.outputs}
        if len(model.inputs) != 1 or names != set(OUTPUTS):
            raise SmartxError(f"{source}: an IR with one input and outputs {', '.join(OUTPUTS)} expected")
        self.compiled = ov.Core().compile_model(
            model,
            "CPU",
            {
                "INFERENCE_NUM_THREADS": torch.get_num_threads(),
                # f32 on every CPU: torch fp32's numbers (OpenVINO's own bf16 lost a class 0.05
                # AP50 on the test split, where torch's bf16 path keeps within 0.03)
                "INFERENCE_PRECISION_HINT": "f32",
                "PERFORMANCE_HINT": "LATENCY",
                "ENABLE_CPU_PINNING": False,  # sweep workers share the cores
            },
        )
        self.request = self.compiled.create_infer_request()
        self.outputs = {o.get_any_name(): o for o in self.compiled.outputs}

    def __call__(self, x: torch.Tensor) -> dict[str, torch.Tensor]:
        import numpy as np
        import torch

        result = self.request.infer({0: np.ascontiguousarray(x.numpy())})  # copies the outputs
        return {name: torch.from_numpy(result[self.outputs[name]]) for name in OUTPUTS}

    @classmethod
    def from_network(cls, network: torch.nn.Module, config: Any, source: str) -> OpenVinoNetwork:
        """The torch network converted in memory (fp32 weights)."""
        import torch

        ov = _openvino()
        example = torch.zeros(1, config.in_channels, config.input_height, config.input_width)
        with torch.no_grad():
            model = ov.convert_model(network.eval(), example_input=example)
        return cls(model, config, "fp32", source)

    @classmethod
    def from_ir(cls, info: IrInfo, config: Any) -> OpenVinoNetwork:
        ov = _openvino()
        model = ov.Core().read_model(str(info.xml))
        foreign = sorted(
            {
                f"{op.get_type_name()} ({op.get_type_info().version_id})"
                for op in model.get_ops()
                if not str(op.get_type_info().version_id).startswith("opset")
            }
        )
        if foreign:
            raise SmartxError(f"OpenVINO IR {info.xml} uses operations outside OpenVINO's opsets: {foreign}")
        return cls(model, config, info.precision, str(info.xml))
