"""train-seg's log.jsonl survives a writer killed mid-line, as results.jsonl does."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import pytest

from smartx.training.config import TrainConfig
from smartx.training.dataset import write_synthetic_dataset
from smartx.training.train import LOG, train

CFG = TrainConfig(epochs=1, batch_size=2, widths=(8, 16, 32), input_width=64, input_height=48, log_every=1)


@pytest.fixture(scope="module")
def tiny_data(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("seg") / "tiny"
    write_synthetic_dataset(out, scenes=2, seed=3, objects=3, width=64, height=48, min_area=10)
    return out


def test_a_torn_log_line_is_healed_on_resume_and_every_later_line_parses(tiny_data, tmp_path):
    run = tmp_path / "run"
    train(tiny_data, run, config=CFG, progress=False)
    log = run / LOG
    whole = log.read_text().splitlines()
    with open(log, "a") as f:
        f.write('{"kind": "step", "step": 99, "lo')  # killed mid-line
    train(tiny_data, run, config=replace(CFG, epochs=2), resume=True, progress=False)
    lines = log.read_text().splitlines()
    rows = [json.loads(line) for line in lines]  # no fragment left, none joined to a new line
    assert lines[: len(whole)] == whole and len(rows) > len(whole)
    assert all(r["step"] != 99 for r in rows)
    assert (run / "loss.png").stat().st_size > 1000
