"""The kind of machine travels with every number: records, sweep fingerprints, benchmarks."""

from __future__ import annotations

import pytest

from smartx.core import host
from smartx.core.errors import SmartxError
from smartx.episode.loop import EpisodeConfig
from smartx.evaluation import sweep as evaluate


def test_smartx_bf16_forces_the_segmenter_precision(monkeypatch):
    monkeypatch.setenv("SMARTX_BF16", "1")
    assert host.bf16() is True and host.host()["bf16"] is True
    monkeypatch.setenv("SMARTX_BF16", "0")
    assert host.bf16() is False
    from smartx.perception.segmentation.model import _cpu_has_bf16

    assert _cpu_has_bf16() is False  # the segmenter asks the same place
    monkeypatch.setenv("SMARTX_BF16", "yes")
    with pytest.raises(SmartxError, match="SMARTX_BF16 must be 0 or 1"):
        host.bf16()


def test_a_sweep_on_another_kind_of_machine_has_another_fingerprint(monkeypatch):
    config = EpisodeConfig()
    here = evaluate.config_fingerprint(config, "ycb", "abc")
    assert evaluate.config_fingerprint(config, "ycb", "abc") == here
    monkeypatch.setattr(
        evaluate, "host", lambda: {"machine": "x86_64", "cpu": "Another CPU", "bf16": not host.bf16()}
    )
    assert evaluate.config_fingerprint(config, "ycb", "abc") != here


def test_the_segmenter_keeps_numpys_blas_to_one_thread():
    """OpenBLAS threads spinning after a grouping's matrix product slowed the next forward
    about twofold on 2 cores; the segmenter limits the pool when it is made."""
    from threadpoolctl import threadpool_info, threadpool_limits

    from smartx.perception.segmentation.model import create

    def blas_threads() -> set[int]:
        return {i["num_threads"] for i in threadpool_info() if i["user_api"] == "blas"}

    with threadpool_limits(limits=2, user_api="blas"):  # restored on the way out
        create()
        assert blas_threads() == {1}
