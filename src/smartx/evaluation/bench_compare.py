"""``smartx bench --compare REF``: the same measurements for this checkout and another,
alternating in one run, so every speed claim is a side-by-side one.

Both sides run as child processes of the same interpreter (``python -m smartx.cli bench
... --json``), in the order A B B A A B ... so a drift in the machine's load hits both
alike; REF's code comes first on ``PYTHONPATH`` (its ``src`` and ``plugins``) and its
``assets`` through ``SMARTX_ASSETS``. Each child's peak RSS is read from ``wait4``, so
it is known for a REF whose bench does not report it.
"""

from __future__ import annotations

import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

from smartx.core.errors import SmartxError

RSS_ROW = "peak RSS of the child process"


@dataclass(frozen=True)
class Side:
    label: str  # "this" | "ref"
    env: dict  # environment of its child processes
    source: str  # where its smartx package was imported from


@dataclass(frozen=True)
class CompareRow:
    what: str
    backend: str
    this: float
    ref: float
    unit: str

    @property
    def ratio(self) -> float | None:
        """REF / this: above 1 means this checkout is faster (or smaller)."""
        ok = self.this > 0 and self.ref == self.ref and self.unit != "share"  # ref == ref: not nan
        return self.ref / self.this if ok else None


def resolve_ref(ref: str, work: Path) -> Path:
    """A checkout folder as it is, or a git revision of the current repository exported
    into ``work`` (its committed files)."""
    path = Path(ref)
    if path.is_dir():
        if not (path / "src" / "smartx" / "__init__.py").is_file():
            raise SmartxError(f"--compare: {ref} is not a smartx checkout (no src/smartx/__init__.py)")
        return path.resolve()
    git = shutil.which("git")
    if (
        git
        and subprocess.run(
            [git, "rev-parse", "--verify", "--quiet", f"{ref}^{{commit}}"], capture_output=True
        ).returncode
        == 0
    ):
        out = work / "ref"
        out.mkdir()
        archive = subprocess.run(
            [git, "archive", "--format=tar", ref], capture_output=True, check=True
        ).stdout
        subprocess.run(["tar", "-x", "-C", str(out)], input=archive, check=True)
        return out
    raise SmartxError(f"--compare: {ref!r} is neither a smartx checkout folder nor a git revision")


def _side(label: str, env: dict) -> Side:
    probe = subprocess.run(
        [
            sys.executable,
            "-c",
            "import smartx, smartx_pybullet; print(smartx.__file__); print(smartx_pybullet.__file__)",
        ],
        env=env,
        capture_output=True,
        text=True,
    )
    if probe.returncode != 0:
        raise SmartxError(
            f"--compare: the {label} side does not import: {probe.stderr.strip().splitlines()[-1:]}"
        )
    return Side(label, env, probe.stdout.strip().replace("\n", ", "))


def sides(ref_root: Path) -> tuple[Side, Side]:
    this_env = dict(os.environ)
    ref_env = dict(os.environ)
    ref_env["PYTHONPATH"] = os.pathsep.join(
        [str(ref_root / "src"), str(ref_root / "plugins")]
        + ([os.environ["PYTHONPATH"]] if os.environ.get("PYTHONPATH") else [])
    )
    if (ref_root / "assets").is_dir():
        ref_env["SMARTX_ASSETS"] = str(ref_root / "assets")
    ref = _side("ref", ref_env)
    if not ref.source.startswith(str(ref_root)):
        raise SmartxError(f"--compare: the ref side imports smartx from {ref.source}, not from {ref_root}")
    this = _side("this", this_env)
    if this.source.startswith(str(ref_root)):
        raise SmartxError("--compare: this checkout and REF are the same code")
    return this, ref


def run_child(side: Side, args: list[str], out: Path) -> tuple[list[dict], float]:
    """One bench run of ``side``: its rows and its peak RSS (MB)."""
    with open(out.with_suffix(".log"), "w") as log:
        proc = subprocess.Popen(
            [sys.executable, "-m", "smartx.cli", "bench", *args, "--json", str(out)],
            env=side.env,
            stdout=log,
            stderr=subprocess.STDOUT,
        )
        _, status, usage = os.wait4(proc.pid, 0)
        proc.returncode = os.waitstatus_to_exitcode(status)
    if proc.returncode != 0:
        tail = out.with_suffix(".log").read_text(errors="replace").strip().splitlines()[-3:]
        raise SmartxError(
            f"--compare: the {side.label} side's bench failed (exit {proc.returncode}): {' | '.join(tail)}"
        )
    return json.loads(out.read_text()), usage.ru_maxrss / 1024


def compare(ref: str, args: list[str], rounds: int, console=None) -> tuple[list[CompareRow], Side, Side]:
    """``rounds`` bench runs per side, alternating (A B, B A, ...); per row the median of
    the runs' medians on each side."""
    with tempfile.TemporaryDirectory(prefix="smartx-compare-") as tmp:
        work = Path(tmp)
        this, other = sides(resolve_ref(ref, work))
        values: dict[tuple[str, str, str], dict[str, list[float]]] = {}
        for r in range(rounds):
            for side in (this, other) if r % 2 == 0 else (other, this):
                if console:
                    console.print(
                        f"[dim]round {r + 1}/{rounds}: {side.label} ({side.source.split(',')[0]})[/dim]"
                    )
                rows, rss = run_child(side, args, work / f"{side.label}_{r}.json")
                rows.append({"what": RSS_ROW, "backend": "", "median_s": rss, "unit": "MB"})
                for row in rows:
                    key = (row["what"], row["backend"], row.get("unit", "s"))
                    values.setdefault(key, {"this": [], "ref": []})[side.label].append(row["median_s"])
    nan = float("nan")  # a row one side does not measure
    out = [
        CompareRow(
            what,
            backend,
            statistics.median(v["this"]) if v["this"] else nan,
            statistics.median(v["ref"]) if v["ref"] else nan,
            unit,
        )
        for (what, backend, unit), v in values.items()
    ]
    return out, this, other


def _fmt(v: float, unit: str) -> str:
    if v != v:
        return "-"
    return f"{v:.0f} MB" if unit == "MB" else f"{v:.0%}" if unit == "share" else f"{v:.3f}"


def print_compare(rows: list[CompareRow], this: Side, ref: Side, rounds: int, console) -> None:
    from rich.table import Table

    load = os.getloadavg()
    table = Table(
        title=f"smartx bench --compare: medians over {rounds} alternating runs per side (load average {load[0]:.2f} {load[1]:.2f} {load[2]:.2f})"
    )
    for col in ("what", "backend", "this", "ref", "ref / this"):
        table.add_column(col)
    for r in rows:
        table.add_row(
            r.what,
            r.backend,
            _fmt(r.this, r.unit),
            _fmt(r.ref, r.unit),
            "" if r.ratio is None else f"{r.ratio:.2f}x",
        )
    console.print(table)
    console.print(f"this: {this.source}\nref:  {ref.source}")
