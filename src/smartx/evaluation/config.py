"""What ``smartx evaluate`` was asked to do: its options as one frozen record, read from
the command line and/or a sweep file (TOML), checked, and turned into a plan.

``SweepOptions`` holds every evaluate option by its Python name; its defaults are the
configs' fields (``SweepPlan``, ``EpisodeConfig``, ``RigConfig``, ``BackendConfig``) and the
CLI takes its defaults from it. A sweep file's keys are these names, with underscores or
dashes (``max_steps`` or ``max-steps``); list options take a TOML array (or one value, or
for strategies and fusion a comma-separated string, as on the command line); paths are
relative to the working folder, as on the command line.
"""

from __future__ import annotations

import importlib.util
import json
import os
from dataclasses import asdict, dataclass, fields, replace
from pathlib import Path
from typing import Any

from smartx.core.errors import SmartxError
from smartx.episode.loop import EpisodeConfig
from smartx.episode.options import IMAGE_SIZE
from smartx.sim.config import BackendConfig, RigConfig

CONFIG_SCHEMA = 1  # config.json's layout
SWEEP_FILE = "sweep.toml"  # the sweep file a run was given, copied next to its results
CONFIG_FILE = "config.json"  # every option's final value


@dataclass(frozen=True)
class SweepPlan:
    """Which episodes a sweep runs on every scene: strategies x settings (threshold or
    budget, camera count, fusion rule)."""

    strategies: tuple[str, ...] = ("none", "random", "sce-random", "smart")
    thresholds: tuple[float, ...] = (EpisodeConfig.threshold,)
    cameras: tuple[int, ...] = (RigConfig.cameras,)
    budgets: tuple[int, ...] | None = None  # None: match smart's mean pushes per setting
    fusions: tuple[str, ...] = (EpisodeConfig.fusion,)  # recognition rules run side by side (a setting each)


@dataclass(frozen=True)
class SweepOptions:
    """Every ``smartx evaluate`` option, typed (lists as tuples, paths as ``Path``)."""

    scenes: Path | None = None
    strategies: tuple[str, ...] = SweepPlan.strategies
    thresholds: tuple[float, ...] = SweepPlan.thresholds
    budgets: tuple[int, ...] | None = SweepPlan.budgets
    cameras: tuple[int, ...] = SweepPlan.cameras
    workers: int = 1
    executor: str = "local"
    ray_address: str | None = None
    out: Path = Path("results/main")
    report_only: bool = False
    allow_mixed: bool = False
    max_steps: int = EpisodeConfig.max_steps
    segmenter: str = EpisodeConfig.segmenter
    model: Path | None = None
    runtime: str = EpisodeConfig.runtime
    seed: int = EpisodeConfig.seed
    backend: str = EpisodeConfig.backend
    robot: str = BackendConfig.robot
    robot_root: Path | None = None
    renderer: str = BackendConfig.renderer
    tilt: float = RigConfig.tilt_deg
    image_size: str = IMAGE_SIZE
    ycb_root: Path | None = None
    objects: str = "ycb"
    merge_h: float | None = EpisodeConfig.merge_h
    stop_changes: int = EpisodeConfig.stop_changes
    combine: str = EpisodeConfig.combine
    open_set: bool = EpisodeConfig.open_set
    fusion: tuple[str, ...] = SweepPlan.fusions

    def to_dict(self) -> dict[str, Any]:
        """JSON values: tuples as lists, paths as strings."""
        return {
            k: (str(v) if isinstance(v, Path) else list(v) if isinstance(v, tuple) else v)
            for k, v in asdict(self).items()
        }


# How a value is spelt: on the command line (comma lists) and in a sweep file (TOML types).
_PATHS = {"scenes", "out", "model", "robot_root", "ycb_root"}
_STRS = {
    "executor",
    "ray_address",
    "segmenter",
    "runtime",
    "backend",
    "robot",
    "renderer",
    "image_size",
    "objects",
    "combine",
}
_INTS = {"workers", "max_steps", "seed", "stop_changes"}
_FLOATS = {"tilt", "merge_h"}
_BOOLS = {"report_only", "allow_mixed", "open_set"}
_LISTS = {"strategies": str, "fusion": str, "thresholds": float, "budgets": int, "cameras": int}
OPTION_NAMES = tuple(f.name for f in fields(SweepOptions))


def option_flag(name: str) -> str:
    return "--" + name.replace("_", "-")


def parse_list(name: str, text: str | None) -> tuple | None:
    """A comma-separated command-line list as its typed tuple (``budgets`` "" or None: None)."""
    if name == "strategies":
        return tuple(s for s in (text or "").split(",") if s)
    if name == "fusion":  # repeated rules run once
        return tuple(dict.fromkeys(f.strip() for f in (text or "").split(",") if f.strip()))
    if name == "budgets" and not text:
        return None
    kind = _LISTS[name]
    try:
        return tuple(kind(t) for t in (text or "").split(",") if t.strip())
    except ValueError:
        what = "numbers" if kind is float else "integers"
        raise SmartxError(f"{option_flag(name)} must be comma-separated {what}, got {text!r}") from None


def list_text(values: tuple) -> str:
    """A typed tuple as the command line spells it (the CLI's defaults)."""
    return ",".join(f"{v:g}" if isinstance(v, float) else str(v) for v in values)


def from_cli(values: dict[str, Any]) -> dict[str, Any]:
    """Command-line values (lists as comma-separated text) as ``SweepOptions`` values."""
    return {k: parse_list(k, v) if k in _LISTS else v for k, v in values.items()}


def read_sweep_file(path: Path) -> tuple[dict[str, Any], str]:
    """The options a sweep file sets, typed and each checked alone, and the file's text.
    An unknown key, a wrong type or a bad value is a one-line error naming file and key."""
    from smartx.core.safe_io import read_option_file

    raw, text = read_option_file(path, OPTION_NAMES, "smartx evaluate")
    values: dict[str, Any] = {}
    for name, value in raw.items():
        try:
            values[name] = _typed(name, value)
        except SmartxError as e:
            raise SmartxError(f"{path}: key {name!r}: {e}") from None
    for name, value in values.items():  # each value alone, the others at their defaults
        try:
            _check_alone(replace(SweepOptions(), **{name: value}))
        except SmartxError as e:
            raise SmartxError(f"{path}: key {name!r}: {e}") from None
    return values, text


def _typed(name: str, value: Any) -> Any:
    def wrong(what: str) -> SmartxError:
        return SmartxError(f"must be {what}, got {type(value).__name__} {value!r}")

    if name in _PATHS or name in _STRS:
        if not isinstance(value, str):
            raise wrong("a string")
        return Path(value) if name in _PATHS else value
    if name in _BOOLS:
        if not isinstance(value, bool):
            raise wrong("true or false")
        return value
    if name in _INTS:
        if isinstance(value, bool) or not isinstance(value, int):
            raise wrong("an integer")
        return value
    if name in _FLOATS:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise wrong("a number")
        return float(value)
    kind = _LISTS[name]
    if kind is str and isinstance(value, str):
        return parse_list(name, value)
    items = value if isinstance(value, list) else [value]
    if kind is str:
        if not all(isinstance(v, str) for v in items):
            raise wrong("a list of strings")
        return parse_list(name, ",".join(items)) if name == "fusion" else tuple(items)
    ok = (int, float) if kind is float else int
    if not all(isinstance(v, ok) and not isinstance(v, bool) for v in items):
        raise wrong("a list of numbers" if kind is float else "a list of integers")
    return tuple(kind(v) for v in items)


def check_options(o: SweepOptions) -> None:
    """The checks every run makes, ``--report-only`` too; nothing is written."""
    from smartx.core.checks import check_output_dir, check_seed

    if o.executor not in ("local", "ray"):
        raise SmartxError(f"--executor must be local or ray, got {o.executor!r}")
    most = 4 * (os.cpu_count() or 1)  # more processes than that only thrash
    if not 1 <= o.workers <= most:
        raise SmartxError(f"--workers must be in 1..{most} (4 x this machine's cores), got {o.workers}")
    if o.executor == "ray" and importlib.util.find_spec("ray") is None:
        raise SmartxError("--executor ray needs Ray: pip install 'smartx[ray]'")
    check_seed(o.seed)
    check_output_dir(o.out)


def plan_sweep(o: SweepOptions) -> tuple[SweepPlan, EpisodeConfig]:
    """The plan and the base episode config of a sweep (not ``--report-only``), checked."""
    check_options(o)
    if o.scenes is None:
        raise SmartxError("--scenes is required (or --report-only)")
    # the final options together: a budget over --max-steps would stop there, labelled wrongly
    bad = [b for b in o.budgets or () if not 0 <= b <= o.max_steps]
    if bad:
        raise SmartxError(f"--budgets must be in 0..{o.max_steps} (--max-steps), got {bad[0]}")
    return _plan(o), _base(o)


def _check_alone(o: SweepOptions) -> None:
    """A sweep file's value with every other option at its default (so an error names its key)."""
    check_options(o)
    if o.scenes is not None and not o.scenes.is_dir():
        raise SmartxError(f"--scenes {o.scenes} is not a folder")
    _plan(o)
    _base(o)


def _plan(o: SweepOptions) -> SweepPlan:
    from smartx.perception.recognition.fusion import FUSIONS

    if not o.thresholds or any(not 0 <= t < 100 for t in o.thresholds):
        raise SmartxError(
            f"--thresholds must be numbers in [0, 100) (0: run to --max-steps), got {list_text(o.thresholds)!r}"
        )
    if any(not 1 <= c <= 5 for c in o.cameras):
        raise SmartxError(f"--cameras must be in 1..5, got {list_text(o.cameras)!r}")
    if not o.fusion or any(f not in FUSIONS for f in o.fusion):
        raise SmartxError(
            f"--fusion must be a comma-separated list of {', '.join(FUSIONS)}, got {list_text(o.fusion)!r}"
        )
    return SweepPlan(o.strategies, o.thresholds, o.cameras, o.budgets, o.fusion)


def _base(o: SweepOptions) -> EpisodeConfig:
    """The config every job's derives from: the first threshold, five cameras (each job
    sets its own), the default fusion, no pictures."""
    from smartx.episode.options import episode_config

    return episode_config(
        threshold=o.thresholds[0] if o.thresholds else EpisodeConfig.threshold,
        max_steps=o.max_steps,
        segmenter=o.segmenter,
        model=o.model,
        runtime=o.runtime,
        seed=o.seed,
        backend=o.backend,
        robot=o.robot,
        robot_root=o.robot_root,
        renderer=o.renderer,
        tilt=o.tilt,
        image_size=o.image_size,
        merge_h=o.merge_h,
        pictures=False,
        stop_changes=o.stop_changes,
        combine=o.combine,
        open_set=o.open_set,
    )


def resolve_options(
    cli: dict[str, Any], given: set[str], sweep_file: Path | None = None
) -> tuple[SweepOptions, str | None]:
    """The options of a run: a command-line value where one was ``given``, else the sweep
    file's, else the default. Returns them and the sweep file's text."""
    file_values, text = read_sweep_file(sweep_file) if sweep_file is not None else ({}, None)
    values = {**file_values, **{k: v for k, v in from_cli(cli).items() if k in given}}
    return replace(SweepOptions(), **values), text


def config_files(options: SweepOptions, sweep_text: str | None) -> dict[str, str]:
    """What a run writes next to its results so it can be repeated from its folder."""
    files = {CONFIG_FILE: json.dumps({"schema": CONFIG_SCHEMA, **options.to_dict()}, indent=1) + "\n"}
    if sweep_text is not None:
        files[SWEEP_FILE] = sweep_text
    return files
