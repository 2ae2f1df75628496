"""The segmenter's runtimes: OpenVINO computes what torch does, an IR loads only when its files
are the ones its sidecar vouches for, and the runtime knob is checked and recorded."""

from __future__ import annotations

import json
import shutil
from collections import Counter
from pathlib import Path

import numpy as np
import pytest
import torch

from smartx.core.errors import SmartxError
from smartx.perception.segmentation import runtime as rt
from smartx.perception.segmentation.model import (
    ModelConfig,
    UNetSegmenter,
    build_model,
    make_checkpoint,
    save_checkpoint,
)
from smartx.training.dataset import synthetic_observation, write_synthetic_dataset

TINY = ModelConfig(widths=(8, 16, 32), input_width=64, input_height=48)
needs_openvino = pytest.mark.skipif(not rt.openvino_installed(), reason="openvino is not installed")


@pytest.fixture()
def fp32(monkeypatch):
    monkeypatch.setenv("SMARTX_BF16", "0")  # both runtimes in fp32, on any CPU


def _tiny_checkpoint(path: Path) -> Path:
    torch.manual_seed(0)
    save_checkpoint(make_checkpoint(build_model(TINY), {"test": True}), path)
    return path


def test_a_runtime_is_checked_and_recorded_only_when_it_is_not_torch():
    from smartx.episode.loop import EpisodeConfig
    from smartx.episode.options import episode_config

    with pytest.raises(SmartxError, match="--runtime must be one of auto, torch, openvino, got 'tpu'"):
        episode_config(runtime="tpu")
    assert EpisodeConfig().runtime == "auto"  # the CLI resolves it before a run (below)
    # the keys of every sweep before the option
    assert "runtime" not in EpisodeConfig(runtime="torch").to_dict()
    assert EpisodeConfig(runtime="openvino").to_dict()["runtime"] == "openvino"
    assert episode_config(segmenter="oracle", runtime="auto").runtime == "torch"  # it runs no network


def test_auto_is_torch_without_openvino(monkeypatch, tmp_path):
    monkeypatch.setattr(rt, "openvino_installed", lambda: False)
    assert rt.resolve("auto", _tiny_checkpoint(tmp_path / "m.pt")) == "torch"
    with pytest.raises(SmartxError, match="runs on the CPU"):
        rt.resolve("openvino", tmp_path / "m.pt", device="cuda")


@needs_openvino
def test_openvino_computes_what_torch_does(tmp_path, fp32):
    path = _tiny_checkpoint(tmp_path / "m.pt")
    torch_seg = UNetSegmenter(path, runtime="torch", score_threshold=0.0)
    ov_seg = UNetSegmenter(path, runtime="openvino", score_threshold=0.0)
    assert ov_seg.describe()["runtime"] == "openvino" and ov_seg.precision == "fp32"
    obs = synthetic_observation(np.random.default_rng(1), objects=4, width=128, height=96, cameras=2)
    x = torch_seg.observation_inputs(obs)[:1].float()
    with torch.inference_mode():
        a, b = torch_seg.model(x), ov_seg.model(x.contiguous())
    for name in rt.OUTPUTS:
        assert torch.allclose(a[name].float(), b[name], atol=1e-4), name


@needs_openvino
@pytest.mark.slow
def test_openvino_and_torch_recognise_the_same_counts_on_a_fixed_scene(tmp_path, fp32):
    """The shipped network, converted (fp32), on a rendered hard clutter: its outputs agree
    with torch's to ~1e-5, so a detection could change only where a score or a probability sat
    within that of a threshold; none does on this scene, so the counts must be the same."""
    from smartx.catalogue.classes import resolve_catalogue
    from smartx.perception.recognition.fusion import recognise
    from smartx.perception.segmentation.registry import SHIPPED_MODEL
    from smartx.sim.camera import CameraRig
    from smartx.sim.config import BackendConfig, RigConfig
    from smartx.sim.generate import generate_scene
    from smartx.sim.scene import open_scene

    cat = resolve_catalogue(None)
    with open_scene("pybullet", BackendConfig(), cat) as scene:
        scene.load(generate_scene(scene, "hard", 2024, object_set=cat.object_set))
        obs = scene.observe(CameraRig.build(RigConfig()))
    checkpoint = shutil.copy(SHIPPED_MODEL, tmp_path / "segmenter.pt")  # no IR beside it: converted
    counts = {}
    for runtime in ("torch", "openvino"):
        seg = UNetSegmenter(checkpoint, runtime=runtime)
        instances = seg.segment(obs)
        counts[runtime] = (
            [Counter(i.labels.tolist()) for i in instances],
            recognise(obs.views, instances).counts,
        )
    assert counts["torch"] == counts["openvino"]
    assert sum(counts["torch"][1].values()) >= 5  # a clutter was recognised, not an empty table


def test_the_shipped_int8_ir_is_the_shipped_checkpoints_and_passed_its_gates():
    from smartx.core.files import file_sha256
    from smartx.perception.segmentation.registry import SHIPPED_MODEL

    info = rt.read_ir_info(rt.ir_beside(SHIPPED_MODEL))  # both files match their sha256
    assert info.precision == "int8" and info.gates_passed
    assert info.checkpoint_sha256 == file_sha256(SHIPPED_MODEL)
    assert info.record["gates"]["host"]["vnni"]  # gated where it runs


@needs_openvino
@pytest.mark.slow
def test_the_shipped_int8_ir_counts_about_what_torch_fp32_counts_on_a_fixed_scene(fp32):
    """On a CPU with VNNI the default runtime is the INT8 IR. Its AP50 is 0.005 below torch
    fp32's on 600 held-out views; without a push on Table I its answer is within two objects of
    fp32's on 32 of 38 clutters, four at most. On this hard clutter it is two objects away and
    the IR computed as a CPU without VNNI would (saturated, ``ONEDNN_MAX_CPU_ISA=AVX2``) five:
    so at most three. Without VNNI the IR is not used."""
    from smartx.catalogue.classes import resolve_catalogue
    from smartx.core.host import vnni
    from smartx.perception.recognition.fusion import recognise
    from smartx.perception.segmentation.registry import SHIPPED_MODEL
    from smartx.sim.camera import CameraRig
    from smartx.sim.config import BackendConfig, RigConfig
    from smartx.sim.generate import generate_scene
    from smartx.sim.scene import open_scene

    seg = UNetSegmenter(SHIPPED_MODEL, runtime="openvino")
    if not vnni():
        assert seg.precision == "fp32" and rt.usable_ir(SHIPPED_MODEL) is None
        pytest.skip("this CPU has no VNNI: the INT8 IR is not used here")
    assert seg.precision == "int8+fp32" and rt.resolve("auto", SHIPPED_MODEL) == "openvino"
    cat = resolve_catalogue(None)
    with open_scene("pybullet", BackendConfig(), cat) as scene:
        scene.load(generate_scene(scene, "hard", 2024, object_set=cat.object_set))
        obs = scene.observe(CameraRig.build(RigConfig()))
    int8_counts = recognise(obs.views, seg.segment(obs)).counts
    fp32_counts = recognise(obs.views, UNetSegmenter(SHIPPED_MODEL, runtime="torch").segment(obs)).counts
    apart = sum(
        abs(int8_counts.get(c, 0) - fp32_counts.get(c, 0)) for c in set(int8_counts) | set(fp32_counts)
    )
    assert apart <= 3, (int8_counts, fp32_counts)
    assert sum(fp32_counts.values()) >= 5


@needs_openvino
def test_an_ir_loads_only_as_its_sidecar_vouches(tmp_path, fp32):
    from smartx.training.export import export_seg

    path = _tiny_checkpoint(tmp_path / "m.pt")
    xml, record = export_seg(path)
    assert xml == tmp_path / "m.fp32.xml" and record["precision"] == "fp32"
    assert not record["gates"]["measured"] and rt.usable_ir(path) is None  # fp32, ungated: not used
    seg = UNetSegmenter(path, ir=xml)
    assert seg.runtime == "openvino" and seg.describe()["runtime"] == "openvino"

    binary = xml.with_suffix(".bin")
    original = binary.read_bytes()
    binary.write_bytes(original[:-4] + b"\0\0\0\0")
    with pytest.raises(SmartxError, match="does not match the sha256"):
        UNetSegmenter(path, ir=xml)
    binary.write_bytes(original)
    other = _tiny_checkpoint(tmp_path / "other.pt")
    torch.manual_seed(1)
    save_checkpoint(make_checkpoint(build_model(TINY), {"test": 2}), other)
    with pytest.raises(SmartxError, match="exported from another checkpoint"):
        UNetSegmenter(other, ir=xml)
    side = rt.sidecar(xml)
    side.write_text(json.dumps({**json.loads(side.read_text()), "format_version": 99}))
    with pytest.raises(SmartxError, match="not a smartx IR sidecar"):
        UNetSegmenter(path, ir=xml)
    side.unlink()
    with pytest.raises(SmartxError, match="m.fp32.json does not exist"):
        UNetSegmenter(path, ir=xml)


@needs_openvino
def test_an_int8_ir_is_used_beside_its_checkpoint_only_when_it_passed_its_gates(tmp_path, fp32, monkeypatch):
    """... and only on a CPU with VNNI: without it the 8-bit dot products saturate."""
    pytest.importorskip("nncf")
    import smartx.core.host as host
    from smartx.training.export import export_seg

    data = tmp_path / "data"
    write_synthetic_dataset(data, scenes=2, seed=3, objects=4, width=128, height=96, min_area=40)
    path = _tiny_checkpoint(tmp_path / "m.pt")
    xml, record = export_seg(path, int8=True, calibration=data, calibration_views=4, gate_data=data)
    assert xml == rt.ir_beside(path) and record["precision"] == "int8"
    assert record["gates"]["measured"] and record["calibration"]["views"] == 4
    assert set(record["gates"]["checks"]) == {"ap50", "count_f1", "class_ap50"}
    side = rt.sidecar(xml)
    assert isinstance(record["gates"]["host"]["vnni"], bool)
    for passed, vnni in ((True, True), (False, True), (True, False)):
        monkeypatch.setattr(host, "vnni", lambda vnni=vnni: vnni)
        side.write_text(json.dumps({**record, "gates": {**record["gates"], "passed": passed}}))
        used = passed and vnni
        assert (rt.usable_ir(path) is not None) == used
        assert rt.resolve("openvino", path) == "openvino"
        seg = UNetSegmenter(path, runtime="openvino")
        assert seg.precision == ("int8+fp32" if used else "fp32")


def test_export_seg_refuses_bad_options_before_writing(tmp_path):
    from smartx.training.export import export_seg

    path = _tiny_checkpoint(tmp_path / "m.pt")
    for kwargs, words in (
        ({"int8": True}, "--int8 needs --calibration"),
        ({"calibration": tmp_path}, "--calibration is for --int8"),
        ({"out": tmp_path / "m.onnx"}, "must end in .xml"),
        ({"int8": True, "calibration": tmp_path / "none"}, "is not a dataset"),
    ):
        with pytest.raises(SmartxError, match=words):
            export_seg(path, **kwargs)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m.pt"]
