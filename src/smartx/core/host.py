"""The machine a number was measured on.

Piles, renders and episodes are reproducible for a seed on one kind of machine. Across
kinds they need not be: the segmenter runs in bf16 where the CPU has native bf16
(AVX512-BF16 or AMX) and in fp32 elsewhere, which moves a detection here and there and,
through the pushes that follow, whole episodes. Records and benchmarks carry ``host()``
so numbers from two kinds of machine are never mixed in one table unnoticed.
``SMARTX_BF16=1`` (or ``0``) forces the choice: a CPU without native bf16 then emulates
it, slowly, and gives a bf16 machine's numbers.
"""

from __future__ import annotations

import functools
import os
import platform
from pathlib import Path

from smartx.core.errors import SmartxError


@functools.cache
def _cpuinfo() -> str:
    try:
        return Path("/proc/cpuinfo").read_text()
    except OSError:
        return ""


def _field(name: str) -> str:
    """The first value of ``name`` in /proc/cpuinfo ("" where there is none)."""
    for line in _cpuinfo().splitlines():
        if line.startswith(name):
            return line.split(":", 1)[1].strip()
    return ""


def cpu_flags() -> frozenset[str]:
    return frozenset(_field("flags").split())


def bf16() -> bool:
    """Whether the segmenter computes in bf16 on the CPU."""
    forced = os.environ.get("SMARTX_BF16", "").strip()
    if forced:
        if forced not in ("0", "1"):
            raise SmartxError(f"SMARTX_BF16 must be 0 or 1, got {forced!r}")
        return forced == "1"
    return bool({"avx512_bf16", "amx_bf16"} & cpu_flags())


def vnni() -> bool:
    """Whether the CPU has VNNI, where an INT8 network computes what it was gated on. Without
    it the 8-bit dot products saturate (OpenVINO's "saturation issue"): the shipped IR lost
    0.064 AP50 and the bowl 0.48 on val_x under ``ONEDNN_MAX_CPU_ISA=AVX2``
    (docs/experiments/runtime.md)."""
    return bool({"avx512_vnni", "avx_vnni", "amx_int8"} & cpu_flags())


def one_blas_thread() -> None:
    """Keep numpy's BLAS pool to one thread for the rest of the process. OpenBLAS's
    threads spin for a while after each call, and on a small CPU they take the cores from
    the next torch forward: on 2 cores a 448x352 forward right after the grouping's small
    matrix product took 82 ms instead of 37. Nothing smartx gives BLAS is big enough to
    gain from a second thread. (Environment variables would come too late: numpy is
    loaded before any of our code runs.)"""
    from threadpoolctl import threadpool_limits

    threadpool_limits(limits=1, user_api="blas")


def cpu_name() -> str:
    return _field("model name") or platform.processor() or platform.machine()


def host() -> dict[str, object]:
    """What identifies the kind of machine: architecture, CPU model, the segmenter's precision."""
    return {"machine": platform.machine(), "cpu": cpu_name(), "bf16": bf16()}


def describe(machine: dict, precision: str | None = None) -> str:
    """One line for a ``host()`` record, this machine's or one read back from a file;
    ``precision``: what the segmenter ran in, where known (else torch's rule on that machine)."""
    precision = precision or ("bf16" if machine.get("bf16") else "fp32")
    return f"{machine.get('cpu', '?')}, {precision} segmenter"
