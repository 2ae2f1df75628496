"""``Explorer``: one clutter in a simulator, stepped one push at a time.

``reset()`` loads the scene, ``observe()`` renders and perceives the clutter as it is now
(``propose.perceive``), ``step(push)`` makes a push (or lets the configured strategy
choose one through ``propose.choose_push``) and returns the step's ``StepRecord``; ``close()``
ends the simulation (or use it as a context manager). ``episode.run_episode``, ``evaluate``
and the gymnasium environment all drive it, so an episode is recorded one way.

The records hold ground truth for SCORING ONLY (``ground_truth``, ``breakdown``, the
objects' true classes); what a strategy sees is the ``Perception``, made from the views.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from smartx.core.errors import SmartxError
from smartx.core.timer import Timer
from smartx.core.version import __version__
from smartx.decision.propose import Perception, choose_push, perceive
from smartx.episode.overlap import render_and_segment
from smartx.episode.records import EpisodeRecord, EpisodeScore, SceneInfo, StepRecord
from smartx.perception.recognition.looks import BY_CHANCE, combine_counts
from smartx.perception.recognition.object_map import ObjectMap
from smartx.perception.recognition.suspicion import distinct_counts
from smartx.sim.camera import CameraRig, TopDownGrid
from smartx.sim.pushing import EdgeRule
from smartx.sim.scene import Push, SceneSpec, ground_truth_counts, open_scene

# and "answer" (the error evidence, and the map) with combine evidence or map
STAGES = ("render", "segment", "lift_merge", "uncertainty", "decide", "push_settle")


class _Decide:
    """The default of ``Explorer.step``: the configured strategy chooses."""

    def __repr__(self) -> str:
        return "DECIDE"


DECIDE = _Decide()


class Explorer:
    """One episode on ``spec`` under ``config`` (an ``episode.EpisodeConfig``). ``out``: the
    folder for step pictures (when ``config.pictures``)."""

    def __init__(
        self, spec: SceneSpec, config, *, catalogue=None, segmenter=None, out: Path | None = None
    ) -> None:
        from smartx.catalogue.classes import check_scene_objects, resolve_catalogue
        from smartx.decision.config import StrategyConfig
        from smartx.perception.recognition.fusion import RecognitionConfig
        from smartx.perception.recognition.uncertainty import UncertaintyConfig
        from smartx.perception.segmentation.registry import open_segmenter
        from smartx.sim.distractors import check_backend

        self.spec, self.config, self.out = spec, config, out
        self.catalogue = catalogue or resolve_catalogue()
        check_scene_objects(
            self.catalogue, spec.object_set, f"the scene (level {spec.level}, seed {spec.seed})"
        )
        check_backend(spec, config.backend, f"the scene (level {spec.level}, seed {spec.seed})")
        self.strategy_config = StrategyConfig(
            threshold=config.threshold,
            max_steps=config.max_steps,
            budget=config.budget,
            stop_changes=config.stop_changes,
            eta=config.eta,
            seed=config.seed,
        )
        self.strategy = self._new_strategy()  # an unknown name fails before anything opens
        self.segmenter = segmenter or open_segmenter(
            config.segmenter,
            self.catalogue,
            model=config.model,
            seed=config.segmenter_seed,
            runtime=config.runtime,
        )
        rules: dict = (
            {"fusion": config.fusion}
            if config.merge_h is None
            else {"h": config.merge_h, "fusion": config.fusion}
        )
        if config.open_set:
            from smartx.perception.recognition.open_set import OPEN_SET, OPEN_SET_OTHER

            rules.update(open_set=OPEN_SET, open_set_other=OPEN_SET_OTHER)
        self.recognition_config = RecognitionConfig(**rules)
        self.uncertainty_config = UncertaintyConfig(lam=config.lam)
        self.rig = CameraRig.build(config.rig)
        self.grid = TopDownGrid()
        self.scene = None
        self.records: list[StepRecord] = []
        self.pushes: list[Push] = []
        self.lost: list[dict[str, Any]] = []
        if out is not None:
            out.mkdir(parents=True, exist_ok=True)

    def _new_strategy(self):
        from smartx.decision.strategies import registry  # looked up at call time: tests swap create_strategy

        return registry.create_strategy(self.config.strategy, self.strategy_config)

    # ---- the episode ---------------------------------------------------------------------

    def reset(self) -> Perception:
        """Load the scene (the first call opens the simulator) and look at it."""
        from smartx.scoring.breakdown import truth_objects

        self._t0 = time.perf_counter()
        if self.scene is None:
            self.scene = open_scene(self.config.backend, self.config.backend_config, self.catalogue)
        self.scene.load(self.spec)
        if self.records:  # a second episode: a fresh strategy, as the first had
            self.strategy = self._new_strategy()
        self.rng = np.random.default_rng(self.config.seed)
        self.records, self.pushes, self.lost = [], [], []
        # The episode's GROUND TRUTH is the clutter it started with: an object pushed off
        # the table is a miss, so no strategy gains by pushing hard objects away.
        self.ground_truth = ground_truth_counts(self.scene, self.spec.workspace)
        self._truth_ids = truth_objects(
            self.scene, self.spec.workspace
        )  # the same clutter, by object: the breakdown's
        self._look: Perception | None = None
        self.object_map = ObjectMap(self.grid) if self.config.combine == "map" else None
        self._chances: list[dict[str, float]] = []  # per distinct look: counts by distinct chance
        self._by_chance = self.config.combine in BY_CHANCE
        self._stages = (*STAGES, "answer") if self._by_chance else STAGES
        return self.observe()

    def observe(self) -> Perception:
        """The clutter as the cameras see it now (rendered and perceived once per state)."""
        if self.scene is None:
            raise SmartxError("Explorer.observe() before reset()")
        if self._look is None:
            self._timer = Timer(*self._stages)
            obs, instances, points = render_and_segment(self.scene, self.rig, self.segmenter, self._timer)
            self._look = perceive(
                obs,
                self.spec.workspace,
                self.segmenter,
                self.recognition_config,
                self.uncertainty_config,
                self.grid,
                self._timer,
                segmented=(instances, points),
            )
            if self._by_chance:
                with self._timer("answer"):
                    self._add_to_answer(self._look)
        return self._look

    def step(self, push: Push | Any | None = DECIDE) -> StepRecord:
        """Look, then push: ``push`` is a ``Push`` to make (edge-safe, once), ``None`` to stop,
        a strategy to ask, or by default the configured strategy (retried as
        ``propose.choose_push`` retries). ``record.push`` is None where no push was made."""
        from smartx.decision.strategies.base import Decision
        from smartx.scoring.breakdown import recognition_breakdown

        look = self.observe()
        timer = self._timer
        lost_before = len(self.lost)
        # SCORING ONLY, after recognition: what kind of error each wrong object is
        errors = recognition_breakdown(
            look.recognition, look.observation.views, look.instances, self._truth_ids
        )
        peak = look.uncertainty.peak(self.strategy_config.gripper_px)
        if push is None:
            choice = None
            decision = Decision(None, "stop asked for", peak_uncertainty=peak)
        else:
            if isinstance(push, Push):  # made as given or refused, never turned
                chooser, tries = _Given(Decision(push, "push given", peak_uncertainty=peak)), 1
            else:
                chooser, tries = (self.strategy if push is DECIDE else push), None
            kwargs = {} if tries is None else {"tries": tries, "edge_rule": EdgeRule(turn_step=0.0)}
            before = tuple(
                r.look_counts for r in self.records if r.push is not None
            )  # one look before each push made
            choice = choose_push(
                look,
                chooser,
                self.rng,
                tuple(self.pushes),
                execute=self._execute,
                timer=timer,
                previous_counts=before,
                **kwargs,
            )
            decision = choice.decision
            if (
                tries == 1 and decision.push is None and choice.failures
            ):  # a given push: say why it was refused
                decision = replace(decision, reason=f"push given, refused: {choice.failures[0][1]}")
        executed = decision.push
        unc = look.uncertainty
        occupied = look.height_map > self.strategy_config.occupied_height
        step = len(self.pushes) - (executed is not None)
        record = StepRecord(
            step=step,
            counts=self._answer(look),
            look_counts=look.counts,
            objects_recognised=int(sum(look.recognition.counts.values())),
            ground_truth=self.ground_truth,
            objects_lost=lost_before,
            breakdown=errors.to_dict(),
            unconfirmed=len(look.recognition.unconfirmed),
            unknown=len(look.recognition.unknown),
            objects=[
                {
                    "class": o.class_name,
                    "views": o.views,
                    "agreement": round(o.agreement, 3),
                    "kind": v.kind,
                    "true_class": v.owner_class,
                }
                for o, v in zip(look.recognition.objects, errors.objects)
            ],
            max_uncertainty=float(
                decision.peak_uncertainty if decision.peak_uncertainty is not None else unc.total.max()
            ),
            max_cell_uncertainty=float(unc.total.max()),
            uncertainty_total=float(unc.total.sum() * self.grid.resolution**2),
            uncertainty_mean_occupied=float(unc.total[occupied].mean()) if occupied.any() else 0.0,
            push=executed.to_dict() if executed else None,
            reason=decision.reason,
            failed_pushes=[
                {"push": p.to_dict(), "reason": why} for p, why in (choice.failures if choice else ())
            ],
            timings=timer.rounded(),
        )
        if self.out is not None and self.config.pictures:
            from smartx.viz.pictures import step_picture

            name = f"step_{step:02d}.png"
            drawn = {}
            if self._by_chance:
                n = sum(record.counts.values())
                drawn = {
                    "objects": look.recognition.objects,
                    "weights": self._weights,
                    "answer": f"{self.config.combine}: {n} objects ({sum(look.counts.values())} in this look)",
                }
            step_picture(
                self.out / name,
                look.observation,
                unc,
                self.grid,
                decision,
                executed is not None,
                step=step,
                counts=record.counts,
                **drawn,
                instances=look.instances,
                recognition=look.recognition,
            )
            record = replace(record, picture=name)
        self.records.append(record)
        if executed is not None:
            self._look = None  # the clutter moved: the next observe() renders again
        else:
            self._timer = Timer(*self._stages)  # the same state; a further step times itself afresh
        return record

    def _add_to_answer(self, look: Perception) -> None:
        """The error evidence of a new look, into the map or the looks' chance counts."""
        self._weights, counts = distinct_counts(
            look.recognition, look.instances, look.height_map, look.grid, self.recognition_config
        )
        self._chances.append(counts)
        if self.object_map is not None:
            push = self.pushes[-1] if self.pushes else None
            self.object_map.add(look.recognition.objects, look.height_map, push, weights=self._weights)

    def _answer(self, look: Perception) -> dict[str, int]:
        """The answer after this look, by ``config.combine``."""
        if self.object_map is not None:
            return self.object_map.counts()
        if self.config.combine == "evidence":
            return combine_counts(self._chances, "evidence")
        return combine_counts(self._looks(look.counts), self.config.combine)

    def _looks(self, current: dict[str, int]) -> list[dict[str, int]]:
        """The counts of every distinct look so far, this one last: a state looked at twice
        (a step that made no push, then another) counts once."""
        fresh = [
            r.look_counts
            for i, r in enumerate(self.records)
            if i == 0 or self.records[i - 1].push is not None
        ]
        if self.records and self.records[-1].push is None:
            fresh.pop()  # the state did not change since: ``current`` is that look again
        return [*fresh, current]

    def _execute(self, push: Push) -> str | None:
        from smartx.sim.pushing import remove_fallen

        assert self.scene is not None  # step() runs after reset(), which opened it
        with self._timer("push_settle"):
            result = self.scene.push(push)
        if not result.executed:
            return result.reason
        step = len(self.pushes)
        self.pushes.append(push)
        # bodies that left the table leave the simulation; scored as misses
        self.lost += [
            {"step": step, "id": o.id, "class": o.class_name, "position": [round(v, 4) for v in o.position]}
            for o in remove_fallen(self.scene, self.spec.workspace)
        ]
        return None

    def episode(self) -> dict[str, Any]:
        """The episode record as ``episode.json`` holds it (``episode_record().to_dict()``)."""
        return self.episode_record().to_dict()

    def episode_record(self) -> EpisodeRecord:
        """The episode record (``episode.json``): its result is the last step's counts
        (every look, combined by ``config.combine``)."""
        from smartx.scoring.metrics import score_counts

        if not self.records:
            raise SmartxError("Explorer.episode() before any step")
        if self.scene is None:
            raise SmartxError("Explorer.episode() before reset() or after close()")
        final = self.records[-1].counts
        score = score_counts(final, self.ground_truth)
        spec, config = self.spec, self.config
        return EpisodeRecord(
            smartx_version=__version__,
            scene=SceneInfo(
                level=spec.level,
                seed=spec.seed,
                sha256=spec.sha256(),
                object_set=spec.object_set,
                settled_by=spec.backend,
            ),
            config=_plain(config.to_dict()),
            backend=config.backend,
            renderer=self.scene.renderer,
            object_set=self.catalogue.object_set,
            segmenter=_plain(self.segmenter.describe()),
            strategy=config.strategy,
            steps=tuple(self.records),
            pushes=len(self.pushes),
            final_counts=final,
            ground_truth=self.ground_truth,
            ground_truth_on_table=ground_truth_counts(self.scene, spec.workspace),
            objects_lost=len(self.lost),
            lost_objects=list(self.lost),
            score=EpisodeScore(
                tp=score.tp,
                fp=score.fp,
                fn=score.fn,
                precision=score.precision,
                recall=score.recall,
                f1=score.f1,
            ),
            breakdown=self.records[-1].breakdown,
            seconds=round(time.perf_counter() - self._t0, 3),
        )

    def close(self) -> None:
        if self.scene is not None:
            self.scene.close()
            self.scene = None

    def __enter__(self) -> Explorer:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


@dataclass(frozen=True, eq=False)
class _Given:
    """A push chosen outside (a gym action, a caller): made once, never re-chosen."""

    decision: Any
    name: str = "given"
    needs_uncertainty: bool = False

    def decide(self, ctx) -> Any:
        return self.decision


def _plain(value: Any) -> Any:
    """``value`` with its tuples as lists, as its JSON reads back: a record equals itself read back."""
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    return value
