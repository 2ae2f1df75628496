"""Fuzzing every reader of a file someone else made: a valid file (scene, frames.json, COCO
annotations, dataset manifest, sweep.json, results.jsonl, log.jsonl, checkpoint metadata),
mutated byte by byte or field by field, read through the command that reads it. Each run
succeeds, or ends in one line starting with "error:" and exit code 2, writes nothing, and
leaves no traceback file.

Reproducible and bounded: hypothesis draws from a fixed seed (``derandomize``), and each
reader gets ``BUDGET_S`` seconds; examples past it pass untried, so CI stays within its
minutes on a slow machine (on this one every reader finishes its examples inside it)."""

from __future__ import annotations

import copy
import json
import shutil
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from support import one_object_scene, run_main, tiny_frames

pytestmark = pytest.mark.slow

BUDGET_S = 3.0  # per reader
FUZZ = settings(
    derandomize=True,  # a fixed seed: the same examples on every run
    database=None,
    max_examples=12,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)
RAW = "\x00RAW\x00"  # stands for a value that json.dumps cannot write: spliced into the text
HOSTILE = [
    None,
    True,
    -1,
    0,
    1e308,
    float("nan"),
    "",
    "x" * 300,
    [],
    {},
    [1, "a", None],
    {"a": {"b": []}},
    10**30,
    (RAW, "9" * 5000),  # more digits than Python converts
    (RAW, "[" * 50000 + "]" * 50000),  # deeper than the parser's stack
]


class Budget:
    """Seconds left for one reader's examples."""

    def __init__(self) -> None:
        self.start = time.monotonic()

    def spent(self) -> bool:
        return time.monotonic() - self.start > BUDGET_S


def _paths(value: Any, prefix: tuple = ()) -> list[tuple]:
    """Every place in a JSON document a mutation can land (the document itself too)."""
    out = [prefix]
    if isinstance(value, dict):
        for k, v in value.items():
            out += _paths(v, (*prefix, k))
    elif isinstance(value, list):
        for i, v in enumerate(value[:3]):
            out += _paths(v, (*prefix, i))
    return out


def _dumps(doc: Any, raw: str | None) -> bytes:
    text = json.dumps(doc)
    return (text.replace(json.dumps(RAW), raw) if raw is not None else text).encode()


@st.composite
def mutated(draw, doc: Any) -> bytes:
    """``doc`` with one field replaced, deleted or given a sibling, or its bytes damaged."""
    text = json.dumps(doc).encode()
    kind = draw(st.sampled_from(["replace", "delete", "add", "truncate", "bytes", "top"]))
    if kind == "truncate":
        return text[: draw(st.integers(0, len(text) - 1))]
    if kind == "bytes":
        at = draw(st.integers(0, len(text)))
        return text[:at] + draw(st.sampled_from([b"\xff\xfe", b"\x00", b'"', b"}", b"\xc3("])) + text[at:]
    value = draw(st.sampled_from(HOSTILE))
    raw = value[1] if isinstance(value, tuple) else None
    value = RAW if raw is not None else value
    if kind == "top":
        return _dumps(value, raw)
    doc = copy.deepcopy(doc)
    path = draw(st.sampled_from(_paths(doc)[1:]))
    node = doc
    for key in path[:-1]:
        node = node[key]
    if kind == "replace":
        node[path[-1]] = value
    elif kind == "delete":
        del node[path[-1]]
    elif isinstance(node, dict):
        node["zz_extra"] = value
    else:
        node.append(value)
    return _dumps(doc, raw)


def _listing(root: Path) -> dict[str, int]:
    return {str(p.relative_to(root)): p.stat().st_mtime_ns for p in root.rglob("*") if not p.is_symlink()}


def check_reader(monkeypatch, root: Path, args: list[str], label: str) -> None:
    """Run ``smartx ARGS``: success, or one line, exit 2, nothing written, no traceback file."""
    tracebacks = root / "tmp"
    tracebacks.mkdir(exist_ok=True)
    monkeypatch.setattr(tempfile, "tempdir", str(tracebacks))
    before = _listing(root)
    code, out, err = run_main(monkeypatch, *args)
    assert "Traceback" not in err + out and "internal error" not in err, (label, err)
    assert not list(tracebacks.iterdir()), (label, err)
    assert code in (0, 2), (label, code, err)
    if code == 2:
        lines = err.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("error: "), (label, err)
        assert _listing(root) == before, (label, err)


def _fresh(tmp_path_factory, template: Path) -> Path:
    """A copy of ``template``'s folder for one example."""
    root = Path(tempfile.mkdtemp(dir=tmp_path_factory.getbasetemp()))
    shutil.copytree(template, root / "in", symlinks=True)
    return root


def _fuzz(doc: Any, body: Callable[[bytes], None]):
    """A hypothesis test that feeds ``body`` mutations of ``doc`` within the budget."""
    budget, tried = Budget(), []

    @FUZZ
    @given(data=mutated(doc))
    def run(data: bytes) -> None:
        if not budget.spent():
            body(data)
            tried.append(data)

    run()
    assert tried  # at least one example ran within the budget
    print(f"{len(tried)} examples in {time.monotonic() - budget.start:.1f} s")


def _fuzz_file(tmp_path_factory, monkeypatch, template: Path, name: str, args: Callable[[Path], list[str]]):
    """Mutations of ``template/name`` read by ``smartx ARGS`` (``args`` of the copied folder)."""
    doc = json.loads((template / name).read_text())

    def body(data: bytes) -> None:
        root = _fresh(tmp_path_factory, template)
        (root / "in" / name).write_bytes(data)
        check_reader(monkeypatch, root, args(root / "in"), name)

    _fuzz(doc, body)


# ---------------------------------------------------------------- the readers


@pytest.fixture(scope="module")
def scene_template(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("scene")
    one_object_scene(folder / "s.json")
    return folder


def test_scene_files(scene_template, tmp_path_factory, monkeypatch):
    def args(folder: Path) -> list[str]:
        out = str(folder.parent / "out")
        return ["render", str(folder / "s.json"), "--objects", "proxy", "--cameras", "1", "--out", out]

    _fuzz_file(tmp_path_factory, monkeypatch, scene_template, "s.json", args)


def test_frames_json(tmp_path_factory, monkeypatch):
    template = tiny_frames(tmp_path_factory.mktemp("frames"))
    _fuzz_file(
        tmp_path_factory,
        monkeypatch,
        template,
        "frames.json",
        lambda folder: ["recognise", str(folder), "--out", str(folder.parent / "out")],
    )


@pytest.fixture(scope="module")
def dataset(tmp_path_factory) -> Path:
    from smartx.training.dataset import write_synthetic_dataset

    folder = tmp_path_factory.mktemp("coco") / "data"
    write_synthetic_dataset(folder, scenes=1, seed=0, objects=2, width=64, height=48, min_area=10)
    return folder


def test_coco_annotations(dataset, tmp_path_factory, monkeypatch):
    from smartx.training.dataset import ANNOTATIONS

    args = lambda folder: ["eval-seg", "--data", str(folder), "--segmenter", "oracle"]  # noqa: E731
    _fuzz_file(tmp_path_factory, monkeypatch, dataset, ANNOTATIONS, args)


MAKE = ["--scenes", "1", "--levels", "easy", "--cameras", "1", "--objects", "proxy", "--min-area", "10"]


@pytest.fixture(scope="module")
def made_dataset(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("made") / "data"
    mp = pytest.MonkeyPatch()
    try:
        code, _, err = run_main(mp, "make-dataset", "--out", str(out), *MAKE)
    finally:
        mp.undo()
    assert code == 0, err
    return out


def test_dataset_manifest(made_dataset, tmp_path_factory, monkeypatch):
    from smartx.training.dataset import MANIFEST

    args = lambda folder: ["make-dataset", "--out", str(folder), *MAKE]  # noqa: E731
    _fuzz_file(tmp_path_factory, monkeypatch, made_dataset, MANIFEST, args)


@pytest.fixture(scope="module")
def swept(tmp_path_factory) -> Path:
    root = tmp_path_factory.mktemp("swept")
    (root / "scenes").mkdir()
    one_object_scene(root / "scenes" / "s.json")
    out = root / "ev"
    args = ["evaluate", "--scenes", str(root / "scenes"), "--strategies", "none", "--max-steps", "1"]
    mp = pytest.MonkeyPatch()
    try:
        code, _, err = run_main(
            mp, *args, "--segmenter", "oracle", "--objects", "proxy", "--cameras", "1", "--out", str(out)
        )
    finally:
        mp.undo()
    assert code == 0, err
    for junk in out.glob("*.png"):  # the report is re-made each run: fewer plots, faster examples
        junk.unlink()
    return out


def test_sweep_json(swept, tmp_path_factory, monkeypatch):
    args = lambda folder: ["evaluate", "--report-only", "--out", str(folder)]  # noqa: E731
    _fuzz_file(tmp_path_factory, monkeypatch, swept, "sweep.json", args)


def test_results_jsonl(swept, tmp_path_factory, monkeypatch):
    line = (swept / "results.jsonl").read_text().splitlines()[0]
    doc = json.loads(line)

    def body(data: bytes) -> None:
        root = _fresh(tmp_path_factory, swept)
        (root / "in" / "results.jsonl").write_bytes(line.encode() + b"\n" + data + b"\n")
        check_reader(monkeypatch, root, ["evaluate", "--report-only", "--out", str(root / "in")], "results")

    _fuzz(doc, body)


def test_training_log_jsonl(tmp_path_factory):
    from smartx.training.train import _plot

    row = {
        "kind": "step",
        "step": 1,
        "epoch": 0,
        "lr": 0.001,
        "loss": 1.0,
        "semantic": 0.5,
        "offset": 0.3,
        "center": 0.2,
    }
    epoch = {"kind": "epoch", "epoch": 1, "step": 1, "val_ap50": 0.5}
    good = (json.dumps(row) + "\n" + json.dumps(epoch) + "\n").encode()

    def body(data: bytes) -> None:
        root = Path(tempfile.mkdtemp(dir=tmp_path_factory.getbasetemp()))
        (root / "log.jsonl").write_bytes(good + data + b"\n" + good)
        _plot(root / "log.jsonl", root / "loss.png")  # a damaged row is left out, never fatal
        assert (root / "loss.png").stat().st_size > 1000

    _fuzz(row, body)


@pytest.fixture(scope="module")
def checkpoint(tmp_path_factory) -> dict:
    from smartx.perception.segmentation.model import ModelConfig, PanopticUNet, make_checkpoint

    config = ModelConfig(widths=(8, 16, 32), input_width=64, input_height=48)
    return make_checkpoint(PanopticUNet(config), {"seed": 0, "config": {"seed": 0}})


def test_checkpoint_metadata(checkpoint, dataset, tmp_path_factory, monkeypatch):
    from smartx.perception.segmentation.model import save_checkpoint

    fields = {k: v for k, v in checkpoint.items() if k != "state_dict"}  # what a checkpoint says of itself

    def body(data: bytes) -> None:
        try:
            changed = json.loads(data)
        except (ValueError, RecursionError):
            return  # damaged bytes are torch's format's business: test_security covers them
        root = _fresh(tmp_path_factory, dataset)
        ckpt = {**changed, "state_dict": checkpoint["state_dict"]} if isinstance(changed, dict) else changed
        save_checkpoint(ckpt, root / "in" / "model.pt")
        args = ["eval-seg", "--data", str(root / "in"), "--model", str(root / "in" / "model.pt")]
        check_reader(monkeypatch, root, args, "checkpoint")

    _fuzz(fields, body)
