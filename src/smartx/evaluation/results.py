"""The results file of a sweep: one JSON line per finished episode, appended, never rewritten.

A record's ``key`` names its scene, strategy, setting and a hash of everything else that
changes the episode; its ``fingerprint`` names the sweep config it belongs to (records of
one fingerprint share a table). A crash mid-write leaves at most a torn last line, which
``heal_tail`` removes before the next append; ``SweepLock`` keeps a second writer out;
``one_per_key`` keeps one record per key however the file came to hold several.

A line is a ``SweepRow`` (``to_dict`` / ``from_dict``); readers take the lines as dicts, the
same keys and values whatever the version. A line without ``schema_version`` is of the first.
"""

from __future__ import annotations

import errno
import fcntl
import json
import os
from dataclasses import dataclass, fields
from pathlib import Path
from typing import Any

from smartx.core import files
from smartx.core.errors import SmartxError
from smartx.core.files import append_line
from smartx.core.safe_io import check_fields, loads_json, read_json_lines
from smartx.episode.records import EpisodeRecord, check_schema_version

ROW_SCHEMA_VERSION = 1


@dataclass(frozen=True)
class Failure:
    """What a failed row adds: the error and where it happened."""

    error: str
    traceback: str


@dataclass(frozen=True)
class Finished:
    """What a finished (``ok``) row adds: the episode's result, every step's counts and truth
    (any prefix of the episode can be scored), and what it ran on."""

    scene_name: str | None  # the SceneSpec's label for reports (None: the file's name is used)
    tp: int
    fp: int
    fn: int
    motions: int  # pushes made
    final_counts: dict[str, int]
    ground_truth: dict[str, int]
    objects_lost: int  # pushed off the table: misses in fn
    max_uncertainty: list[float]  # per step
    step_counts: list[dict[str, int]]  # the answer after each look (looks combined)
    step_look_counts: list[dict[str, int]]  # each look alone: the counts stop rule's
    step_truth: list[dict[str, int]]
    # scoring only: the kinds of error (breakdown.KINDS) at the end and at every step
    breakdown: dict[str, int]
    step_breakdown: list[dict[str, int]]
    step_uncertainty: dict[str, list[float]]  # uncertainty_total, uncertainty_mean_occupied per step
    seconds: float
    seed: int
    config: dict[str, Any]
    backend: str
    renderer: str
    object_set: str
    segmenter: dict[str, Any]
    model_sha256: str | None
    smartx_version: str
    host: dict[str, Any]
    # per step, the objects no catalogue class explains (never counted); None (no key in the
    # line): no look found any, as every closed-set row
    step_unknown: list[int] | None = None

    @staticmethod
    def of(
        episode: EpisodeRecord, *, scene_name: str | None, model_sha256: str | None, host: dict
    ) -> Finished:
        """The row's part of ``episode``: each field taken once, from the typed record."""
        steps = episode.steps
        return Finished(
            scene_name=scene_name,
            tp=episode.score.tp,
            fp=episode.score.fp,
            fn=episode.score.fn,
            motions=episode.pushes,
            final_counts=episode.final_counts,
            ground_truth=episode.ground_truth,
            objects_lost=episode.objects_lost,
            max_uncertainty=[st.max_uncertainty for st in steps],
            step_counts=[st.counts for st in steps],
            step_look_counts=[st.look_counts for st in steps],
            step_truth=[st.ground_truth for st in steps],
            breakdown=episode.breakdown,
            step_breakdown=[st.breakdown for st in steps],
            step_uncertainty={
                "uncertainty_total": [st.uncertainty_total for st in steps],
                "uncertainty_mean_occupied": [st.uncertainty_mean_occupied for st in steps],
            },
            seconds=episode.seconds,
            seed=episode.config["seed"],
            config=episode.config,
            backend=episode.backend,
            renderer=episode.renderer,
            object_set=episode.object_set,
            segmenter=episode.segmenter,
            model_sha256=model_sha256,
            smartx_version=episode.smartx_version,
            host=host,
            step_unknown=[st.unknown for st in steps] if any(st.unknown for st in steps) else None,
        )


@dataclass(frozen=True)
class SweepRow:
    """One line of ``results.jsonl``: which episode (scene, strategy, setting, config), and
    either its result (``finished``, status ``ok``) or why it failed (``failure``)."""

    key: str
    fingerprint: str
    config_hash: str
    scene: str  # the scene file's path
    scene_sha256: str
    level: str
    strategy: str
    setting: str
    finished: Finished | None = None
    failure: Failure | None = None
    schema_version: int = ROW_SCHEMA_VERSION

    def __post_init__(self) -> None:
        if (self.finished is None) == (self.failure is None):
            raise ValueError("a SweepRow is finished or failed, one of the two")

    @property
    def status(self) -> str:
        return "ok" if self.finished is not None else "failed"

    def to_dict(self) -> dict[str, Any]:
        """The JSON line's object: the row's fields flat, ``status`` beside them."""
        d: dict[str, Any] = {f.name: getattr(self, f.name) for f in fields(self) if f.name in _ID}
        d["status"] = self.status
        part: Finished | Failure | None = self.finished or self.failure
        assert part is not None  # __post_init__: one of the two
        d.update({f.name: getattr(part, f.name) for f in fields(part)})
        if d.get("step_unknown", 0) is None:  # closed-set rows keep the lines they had
            del d["step_unknown"]
        d["schema_version"] = self.schema_version
        return d

    @classmethod
    def from_dict(cls, data: dict[str, Any], source: str = "results record") -> SweepRow:
        """A line as ``to_dict`` wrote it. A line from an older smartx may lack fields added
        since: they read as None (its dict, as ``read_records`` gives it, lacks them)."""
        version = check_schema_version(data, ROW_SCHEMA_VERSION, source)
        missing = [k for k in (*_ID, "status") if k not in data]
        if missing:
            raise SmartxError(f"{source}: no {', '.join(repr(k) for k in missing)}")

        def read(kind: type) -> Any:
            return kind(**{f.name: data.get(f.name) for f in fields(kind)})

        ok = data["status"] == "ok"
        return cls(
            **{k: data[k] for k in _ID},
            finished=read(Finished) if ok else None,
            failure=None if ok else read(Failure),
            schema_version=version,
        )

    def to_json(self) -> str:
        """The line (without its newline)."""
        return json.dumps(self.to_dict(), sort_keys=True)

    @classmethod
    def from_json(cls, text: str, source: str = "results record") -> SweepRow:
        return cls.from_dict(loads_json(text, source), source)


def final_unknown(record: dict[str, Any]) -> int:
    """What an episode's last look called unknown (0: a row without ``step_unknown``, closed set)."""
    return int((record.get("step_unknown") or [0])[-1])


_ID = ("key", "fingerprint", "config_hash", "scene", "scene_sha256", "level", "strategy", "setting")


def read_records(path: Path) -> list[dict[str, Any]]:
    """Every complete record, as dicts; a torn last line (a crash mid-write) is ignored. A
    record newer than this smartx reads is a one-line error naming the file and line."""
    records = []
    for number, rec in read_json_lines(path, "results file"):
        if "key" in rec:
            check_record(rec, f"{path} line {number}")
            records.append(rec)
    return records


REPORTED = ("scene", "scene_sha256", "level", "strategy", "setting")  # what a report reads of every row
SCORED = ("tp", "fp", "fn", "motions")  # and of every finished one


def check_record(rec: dict[str, Any], source: str, required: tuple[str, ...] = ()) -> None:
    """A line's fields have the types ``SweepRow`` writes, and it has ``key``, ``status`` and
    ``required`` (``REPORTED``: what a report needs; ``SCORED`` too for a finished row)."""
    check_schema_version(rec, ROW_SCHEMA_VERSION, source)
    missing = [k for k in ("key", "status", *required) if k not in rec]
    if rec.get("status") == "ok" and required:
        missing += [k for k in SCORED if k not in rec]
    if missing:
        raise SmartxError(f"{source}: no {', '.join(repr(k) for k in missing)}")
    wrong = next((k for k in (*_ID, "status") if k in rec and not isinstance(rec[k], str)), None)
    if wrong:
        raise SmartxError(f"{source}: {wrong}: expected a string, got {rec[wrong]!r:.40}")
    if rec["status"] not in ("ok", "failed"):
        raise SmartxError(f"{source}: status: expected 'ok' or 'failed', got {rec['status']!r:.40}")
    check_fields(rec, Finished if rec["status"] == "ok" else Failure, source)


def append_record(path: Path, record: SweepRow | dict[str, Any]) -> None:
    if isinstance(record, SweepRow):
        record = record.to_dict()
    append_line(path, json.dumps(record, sort_keys=True))


def heal_tail(path: Path) -> bool:
    """``core.files.heal_tail`` for records: a last line is whole when it holds a key."""
    return files.heal_tail(path, lambda rec: isinstance(rec, dict) and "key" in rec)


def one_per_key(records: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """One record per key, in first-seen order: the last ``ok`` one, else the last failed
    one (a failure retried successfully counts once, as its success)."""
    best: dict[str, dict[str, Any]] = {}
    for rec in records:
        old = best.get(rec["key"])
        if old is None or rec.get("status") == "ok" or old.get("status") != "ok":
            best[rec["key"]] = rec
    return list(best.values())


def of_config(records: list[dict[str, Any]], fingerprint: str) -> list[dict[str, Any]]:
    """The records of one sweep config, one per key."""
    return one_per_key([r for r in records if r.get("fingerprint") == fingerprint])


class SweepLock:
    """An exclusive lock on the output folder for one writer; a second is refused at once.

    ``flock`` on the folder itself: nothing is written for it, and the kernel lets go when
    the process dies, however it dies (no stale lock files)."""

    def __init__(self, folder: Path) -> None:
        self.folder = Path(folder)
        self.fd: int | None = None

    def __enter__(self) -> SweepLock:
        self.fd = os.open(self.folder, os.O_RDONLY)
        try:
            fcntl.flock(self.fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError as e:
            os.close(self.fd)
            self.fd = None
            if e.errno in (errno.EWOULDBLOCK, errno.EAGAIN):
                raise SmartxError(
                    f"another smartx evaluate is writing to {self.folder}; wait for it to finish or use another --out"
                ) from None
            raise
        return self

    def __exit__(self, *exc: object) -> None:
        if self.fd is not None:
            os.close(self.fd)  # closing releases the lock
            self.fd = None
