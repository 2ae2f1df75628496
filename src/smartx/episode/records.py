"""The episode's records, typed: ``StepRecord`` (one look and its push) and ``EpisodeRecord``
(``episode.json``).

Their JSON is what readers have always read as plain dicts (``evaluation/report.py``,
``scoring/anytime.py``, ``research/``, notebooks): the same keys and values, plus a
``schema_version``. A record without one is of the first version; one newer than this smartx
knows is refused (``check_schema_version``), never half read.
"""

from __future__ import annotations

import json
from dataclasses import MISSING, dataclass, field, fields
from typing import Any

from smartx.core.errors import SmartxError

STEP_SCHEMA_VERSION = 1
EPISODE_SCHEMA_VERSION = 1


def check_schema_version(data: dict[str, Any], known: int, source: str) -> int:
    """The record's schema version (1 when it has none: written before versions were); a
    newer or malformed one is a one-line error naming ``source``."""
    version = data.get("schema_version", 1)
    if not isinstance(version, int) or isinstance(version, bool) or version < 1:
        raise SmartxError(f"{source}: schema_version must be a positive integer, got {version!r}")
    if version > known:
        raise SmartxError(
            f"{source}: schema_version {version} is newer than this smartx reads ({known}); upgrade smartx"
        )
    return version


def _known(cls, data: dict[str, Any], source: str) -> dict[str, Any]:
    """``data``'s values for the fields of dataclass ``cls``; a missing one without a default
    is a one-line error."""
    if not isinstance(data, dict):
        raise SmartxError(f"{source}: expected a JSON object, got {type(data).__name__}")
    out = {}
    for f in fields(cls):
        if f.name in data:
            out[f.name] = data[f.name]
        elif f.default is MISSING and f.default_factory is MISSING:  # a required field
            raise SmartxError(f"{source}: no {f.name!r}")
    return out


@dataclass(frozen=True)
class StepRecord:
    """One step as ``episode.json`` records it: what was recognised before the push, the push."""

    step: int  # pushes executed before this step
    # the episode's answer after this look: every look so far, combined (config.combine)
    counts: dict[str, int]
    look_counts: dict[str, int]  # what this look alone recognised
    objects_recognised: int
    ground_truth: dict[str, int]  # SCORING ONLY: the clutter the episode started with
    objects_lost: int  # objects off the table when this step looked
    breakdown: dict[str, int]  # SCORING ONLY: the kinds of error (breakdown.KINDS)
    unconfirmed: int
    objects: list[dict[str, Any]]
    max_uncertainty: float  # the stop rule's quantity: the highest gripper-window mean of U
    max_cell_uncertainty: float
    # candidates for other stop rules, scored afterwards from the records:
    # the map's integral (m^2 x scale) and its mean over occupied cells
    uncertainty_total: float
    uncertainty_mean_occupied: float
    push: dict[str, Any] | None  # the push executed (``Push.to_dict``), None: the step stopped
    reason: str
    failed_pushes: list[dict[str, Any]]  # {"push": Push.to_dict(), "reason": why it was refused}
    timings: dict[str, float] = field(compare=False)
    picture: str | None = None
    schema_version: int = STEP_SCHEMA_VERSION
    unknown: int = 0  # objects this look found that no catalogue class explains (never counted)

    @property
    def pushed(self):
        """The push executed, as a ``Push`` (exactly the one made), or None."""
        from smartx.sim.scene import Push

        return None if self.push is None else Push.from_dict(self.push)

    def to_dict(self) -> dict[str, Any]:
        d = {f.name: getattr(self, f.name) for f in fields(self)}
        if d["picture"] is None:  # records without pictures have no such key
            del d["picture"]
        if not d["unknown"]:  # nor closed-set looks: their records stay as they were
            del d["unknown"]
        return d

    @classmethod
    def from_dict(cls, data: dict[str, Any], source: str = "step record") -> StepRecord:
        check_schema_version(data, STEP_SCHEMA_VERSION, source)
        return cls(**_known(cls, data, source))

    def to_json(self) -> str:
        return json.dumps(self.to_dict(), sort_keys=True)

    @classmethod
    def from_json(cls, text: str, source: str = "step record") -> StepRecord:
        return cls.from_dict(_loads(text, source), source)


@dataclass(frozen=True)
class SceneInfo:
    """Which clutter an episode ran on (``episode.json``'s ``scene``)."""

    level: str
    seed: int | None
    sha256: str
    object_set: str
    settled_by: str  # the backend that settled the scene file


@dataclass(frozen=True)
class EpisodeScore:
    """The final counts against the ground truth (``metrics.score_counts``)."""

    tp: int
    fp: int
    fn: int
    precision: float
    recall: float
    f1: float


@dataclass(frozen=True)
class EpisodeRecord:
    """An episode as ``episode.json`` records it: its config, every step, the result."""

    smartx_version: str
    scene: SceneInfo
    config: dict[str, Any]  # EpisodeConfig.to_dict()
    backend: str
    renderer: str
    object_set: str
    segmenter: dict[str, Any]  # the segmenter's describe()
    strategy: str
    steps: tuple[StepRecord, ...]
    pushes: int
    final_counts: dict[str, int]  # the last step's counts: the episode's answer
    ground_truth: dict[str, int]  # SCORING ONLY: the clutter the episode started with
    ground_truth_on_table: dict[str, int]
    objects_lost: int
    lost_objects: list[dict[str, Any]]
    score: EpisodeScore
    breakdown: dict[str, int]  # the last step's
    seconds: float = field(compare=False)
    schema_version: int = EPISODE_SCHEMA_VERSION

    def to_dict(self) -> dict[str, Any]:
        d = {f.name: getattr(self, f.name) for f in fields(self)}
        d.update(
            scene={f.name: getattr(self.scene, f.name) for f in fields(self.scene)},
            steps=[s.to_dict() for s in self.steps],
            score={f.name: getattr(self.score, f.name) for f in fields(self.score)},
        )
        return d

    @classmethod
    def from_dict(cls, data: dict[str, Any], source: str = "episode") -> EpisodeRecord:
        check_schema_version(data, EPISODE_SCHEMA_VERSION, source)
        d = _known(cls, data, source)
        d.update(
            scene=SceneInfo(**_known(SceneInfo, d["scene"], f"{source}: scene")),
            steps=tuple(StepRecord.from_dict(s, f"{source}: steps[{i}]") for i, s in enumerate(d["steps"])),
            score=EpisodeScore(**_known(EpisodeScore, d["score"], f"{source}: score")),
        )
        return cls(**d)

    def to_json(self) -> str:
        """``episode.json``'s text."""
        return json.dumps(self.to_dict(), indent=1, sort_keys=True) + "\n"

    @classmethod
    def from_json(cls, text: str, source: str = "episode.json") -> EpisodeRecord:
        return cls.from_dict(_loads(text, source), source)


def _loads(text: str, source: str) -> Any:
    from smartx.core.safe_io import loads_json

    return loads_json(text, source)
