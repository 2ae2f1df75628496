"""smart-evidence: pushes through the recognised object most likely wrong, from a start
that reaches it, and falls back to smart's rule when no object is suspect enough."""

import math
from dataclasses import replace

import numpy as np
import pytest
from support import slab

from smartx.catalogue.classes import class_by_name
from smartx.decision.strategies import StepContext, StrategyConfig, create_strategy
from smartx.decision.strategies.evidence import KINDS, SmartEvidence, suspicion
from smartx.decision.strategies.smart import SmartExplorer
from smartx.perception.recognition.evidence import look_evidence
from smartx.perception.recognition.fusion import RecognisedObject, Recognition
from smartx.perception.recognition.suspicion import error_models, model_inputs
from smartx.perception.recognition.uncertainty import UncertaintyMap
from smartx.perception.segmentation.base import Instances, mask_boxes
from smartx.sim.camera import TopDownGrid
from smartx.sim.scene import Observation, Push, Workspace

GRID = TopDownGrid()
SUGAR = class_by_name("sugar_box").index
SOUP = class_by_name("tomato_soup_can").index


VIEWS = 5
GO = StrategyConfig(threshold=0.0, stop_changes=0)  # only the step cap stops it
MASK_PX = {SUGAR: 6000, SOUP: 1200}  # in a 640x480 view: a whole box, a can half hidden


def obj(points, cls, views: int, score: float, p: float) -> RecognisedObject:
    """An object seen by the first ``views`` views; its member in each is that view's
    instance ``len(objects made so far)`` (``views_for`` builds the masks)."""
    probs = np.full(28, (1 - p) / 26)
    probs[0], probs[cls] = 0.0, p
    members = tuple((v, -1) for v in range(views))  # the instance index is set by views_for
    name = class_by_name("sugar_box").name if cls == SUGAR else class_by_name("tomato_soup_can").name
    return RecognisedObject(
        name, points, score, members, cls, probs / probs.sum(), tuple(cls for _ in members)
    )


def confident(x: float, y: float) -> RecognisedObject:
    return obj(slab(x, y, 0.17, 0.09, 0.05), SUGAR, views=5, score=0.95, p=0.95)


def suspect(x: float, y: float) -> RecognisedObject:
    """One view, a weak score and a split vote: what the duplicate models flag."""
    return obj(slab(x, y, 0.06, 0.06, 0.1), SOUP, views=1, score=0.3, p=0.35)


def views_for(objects) -> tuple[tuple[RecognisedObject, ...], tuple[Instances, ...]]:
    """The objects with their members numbered, and each view's instances: one mask of
    MASK_PX pixels per object the view saw (a 160x120 view: a pixel counts 16)."""
    per_view: list[list[int]] = [[] for _ in range(VIEWS)]
    out = []
    for o in objects:
        members = []
        for v, _ in o.members:
            members.append((v, len(per_view[v])))
            per_view[v].append(o.class_index)
        out.append(replace(o, members=tuple(members)))
    insts = []
    for classes in per_view:
        masks = np.zeros((len(classes), 120, 160), bool)
        for k, cls in enumerate(classes):
            side = round(math.sqrt(MASK_PX[cls] / 16))
            masks[k, :side, :side] = True
        probs = np.zeros((len(classes), 28), np.float32)
        probs[np.arange(len(classes)), classes] = 1.0
        insts.append(
            Instances(masks, probs, np.ones(len(classes), np.float32), mask_boxes(masks), masks * 1.0)
        )
    return tuple(out), tuple(insts)


def height_of(objects) -> np.ndarray:
    h = np.zeros(GRID.shape, np.float32)
    for o in objects:
        rows, cols, inside = GRID.cells(o.points[:, :2].astype(np.float64))
        np.maximum.at(h, (rows[inside], cols[inside]), o.points[inside, 2])
    return h


def ctx(objects, step=0, previous=(), u=None) -> StepContext:
    objects, instances = views_for(objects)
    total = np.zeros(GRID.shape, np.float32) if u is None else u.astype(np.float32)
    zero = np.zeros_like(total)
    return StepContext(
        observation=Observation(views=(), renderer="test"),
        instances=instances,
        recognition=Recognition(objects, {}),
        uncertainty=UncertaintyMap(total, zero, total, total, (), 0.1, "scale", GRID),
        height_map=height_of(objects),
        grid=GRID,
        workspace=Workspace(),
        step=step,
        previous_pushes=tuple(previous),
        rng=np.random.default_rng(0),
    )


def passes_near(push: Push, xy, tol: float) -> bool:
    """Whether the push's segment passes within ``tol`` metres of ``xy``."""
    a = np.array(push.start)
    d = np.array([math.cos(push.angle), math.sin(push.angle)])
    t = float(np.clip(np.dot(np.array(xy) - a, d), 0.0, push.distance))
    return float(np.linalg.norm(a + t * d - np.array(xy))) <= tol


def test_models_ship_with_the_package_and_match_the_features():
    models = error_models()
    assert set(KINDS) <= set(models)
    objects, instances = views_for([confident(0.0, 0.0)])
    (e,) = look_evidence(Recognition(objects, {}), instances=instances).objects
    names = set(model_inputs(e.to_dict()))
    for m in models.values():
        assert set(m.features) <= names and len(m.weights) == len(m.features) + 1


def test_the_suspect_is_more_suspect_than_the_confident():
    objects, instances = views_for([confident(-0.2, 0.0), suspect(0.2, 0.1)])
    p = suspicion(look_evidence(Recognition(objects, {}), instances=instances))
    assert p.shape == (2,) and np.all((p >= 0) & (p <= 1))
    assert p[1] >= SmartEvidence.MIN_SUSPICION > p[0]


def test_pushes_through_the_most_suspect_object():
    s = suspect(0.2, 0.1)
    objects = [confident(-0.2, 0.0), s]
    u = np.zeros(GRID.shape, np.float32)
    u[50:80, 50:80] = 3.0  # smart would go here, far from both objects
    d = create_strategy("smart-evidence").decide(ctx(objects, u=u))
    assert d.push is not None and d.reason.startswith("through tomato_soup_can")
    centre = s.points[:, :2].mean(axis=0)
    assert passes_near(d.push, centre, 0.005)  # through its centre (within a few mm of the cell)
    gap = math.dist(d.push.start, centre)
    assert 12 * GRID.resolution - 0.003 <= gap <= 0.1 + 0.003  # a gripper away, within reach
    assert d.push.distance == pytest.approx(gap + SmartEvidence.OVERSHOOT, abs=0.003)
    assert d.scores["suspicion"] >= SmartEvidence.MIN_SUSPICION
    assert d.target_cell is not None and math.dist(d.target_cell, (50, 50)) > 100


def test_falls_back_to_smart_when_nothing_is_suspect():
    objects = [confident(-0.2, 0.0), confident(0.2, 0.15)]
    u = np.zeros(GRID.shape, np.float32)
    u[200:240, 300:340] = 1.0
    d = SmartEvidence(GO).decide(ctx(objects, u=u))
    base = SmartExplorer(GO).decide(ctx(objects, u=u))
    assert d.reason.startswith("smart's rule") and d.push == base.push
    assert d.start_cell == base.start_cell and d.target_cell == base.target_cell


def test_an_object_aimed_at_is_not_aimed_at_again_in_the_episode():
    objects = [confident(-0.2, 0.0), suspect(0.2, 0.1), suspect(-0.1, -0.25)]
    s = SmartEvidence(GO)
    first = s.decide(ctx(objects))
    second = s.decide(ctx(objects, step=1, previous=[first.push]))
    assert first.reason.startswith("through") and second.reason.startswith("through")
    assert first.target_cell is not None and second.target_cell is not None
    assert math.dist(first.target_cell, second.target_cell) > 50
    third = s.decide(ctx(objects, step=2, previous=[first.push, second.push]))
    assert third.reason.startswith("smart's rule")
    again = s.decide(ctx(objects))  # a new episode forgets
    assert again.target_cell == first.target_cell and again.push == first.push


def test_stop_rules_as_smart():
    objects = [suspect(0.2, 0.1)]
    assert SmartEvidence(StrategyConfig(budget=2)).decide(ctx(objects, step=2)).stop
    assert SmartEvidence(StrategyConfig(threshold=0.5, stop_changes=0)).decide(ctx(objects)).stop
    assert not SmartEvidence(StrategyConfig(threshold=0.0, stop_changes=0)).decide(ctx(objects)).stop


def test_registered_with_the_config_it_is_given():
    s = create_strategy("smart-evidence", StrategyConfig(threshold=0.4))
    assert isinstance(s, SmartEvidence) and s.name == "smart-evidence" and s.config.threshold == 0.4
    assert s.needs_uncertainty
