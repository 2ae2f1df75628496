"""Dense clutter generation: objects dropped one by one onto a growing pile.

easy / normal / hard drop 10 / 15 / 20 objects at random landing points in a small
region (the authors drop into about 0.2 m x 0.24 m) with orientations uniform over
rotations, each released just above the pile; the pile settles. ``challenging`` builds
piles arranged for heavy occlusion: small objects first (they end up under the
others), tall ones standing against them, the rest dropped on top.

Temporary walls around the region are available (``wall_height > 0``) but off by
default: a walled tower collapses and scatters when the walls go, and free drops onto
the pile give denser piles (docs/experiments/clutter-generation.md).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from smartx.catalogue.classes import OTHER, ObjectClass, class_by_name, classes
from smartx.core.errors import SmartxError
from smartx.core.files import write_atomic
from smartx.sim.distractors import MAX_DISTRACTORS, drop_distractors
from smartx.sim.scene import (
    DistractorSpec,
    RemovedObject,
    Scene,
    SceneSpec,
    Workspace,
    distractor_from_state,
    spec_from_states,
)

LEVELS = {"easy": 10, "normal": 15, "hard": 20, "challenging": 20}  # objects; the order reports use
RANDOM_LEVELS = tuple(level for level in LEVELS if level != "challenging")  # dropped at random, not arranged


@dataclass(frozen=True)
class GeneratorSettings:
    region: tuple[float, float] = (0.20, 0.24)  # drop region, metres (the authors' size)
    challenging_region: tuple[float, float] = (0.26, 0.26)
    wall_height: float = 0.0  # metres; 0: no temporary walls (see the module docstring)
    drop_clearance: float = 0.02  # released this far above the pile's top
    steps_per_drop: int = 120  # 0.5 s at 240 Hz: the object lands before the next one
    class_pool: float = 0.6  # classes are drawn from ceil(0.6 n) of the 27, with repetition
    workspace: Workspace = Workspace()
    # (class, weight) pairs: those classes enter a clutter's pool that much more often
    # (training data for rare, hard classes); empty for every scene set of docs/experiments/.
    favour: tuple[tuple[str, float], ...] = ()
    # procedural objects outside the catalogue dropped on the settled clutter (pybullet),
    # from their own stream: 0 draws nothing, so scene files stay as they were
    distractors: int = 0

    def __post_init__(self) -> None:
        if not 0 <= self.distractors <= MAX_DISTRACTORS:
            raise SmartxError(f"--distractors must be in 0..{MAX_DISTRACTORS}, got {self.distractors}")
        names = {c.name for c in classes()} if self.favour else set()
        for name, weight in self.favour:
            if name not in names:
                raise SmartxError(f"--favour: unknown class {name!r}")
            if not weight > 0:
                raise SmartxError(f"--favour-weight must be positive, got {weight}")


def scene_seed(seed: int, index: int) -> int:
    """The seed of scene ``index`` of a batch generated with ``seed`` (stable, independent)."""
    return int(np.random.SeedSequence([seed, index]).generate_state(1)[0])


def random_quaternion(rng: np.random.Generator) -> tuple[float, float, float, float]:
    """Uniform over rotations (Shoemake), as (x, y, z, w)."""
    u1, u2, u3 = rng.random(3)
    a, b = math.sqrt(1 - u1), math.sqrt(u1)
    return (
        a * math.sin(2 * math.pi * u2),
        a * math.cos(2 * math.pi * u2),
        b * math.sin(2 * math.pi * u3),
        b * math.cos(2 * math.pi * u3),
    )


def yaw_quaternion(yaw: float) -> tuple[float, float, float, float]:
    return (0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))


def draw_classes(
    rng: np.random.Generator, n: int, pool_fraction: float, favour: tuple[tuple[str, float], ...] = ()
) -> list[ObjectClass]:
    size = max(2, math.ceil(pool_fraction * n))
    if favour:
        weight = dict(favour)
        p = np.array([weight.get(c.name, 1.0) for c in classes()])
        pool = rng.choice(len(classes()), size=size, replace=False, p=p / p.sum())
    else:  # the draws every scene set so far was made with
        pool = rng.choice(len(classes()), size=size, replace=False)
    return [classes()[int(i)] for i in rng.choice(pool, size=n, replace=True)]


def _half(cls: ObjectClass) -> float:
    return max(cls.extents) / 2


def _pile_top(scene: Scene) -> float:
    """The pile's top, from centres and half the longest side (exact for the common poses)."""
    return max(
        (s.position[2] + _half(class_by_name(s.class_name)) for s in scene.object_states()), default=0.0
    )


def _drop(scene: Scene, cls: ObjectClass, xy, quat, settings: GeneratorSettings) -> None:
    # Released just above the pile: high drops make objects bounce and roll off the pile,
    # spawning inside another object ejects both.
    z = _pile_top(scene) + settings.drop_clearance + _half(cls)
    scene.add_object(cls.name, (float(xy[0]), float(xy[1]), z), quat)
    scene.step(settings.steps_per_drop)


def generate_scene(
    scene: Scene,
    level: str,
    seed: int,
    settings: GeneratorSettings = GeneratorSettings(),
    object_set: str = "proxy",
) -> SceneSpec:
    """Build one clutter in ``scene`` and return its settled SceneSpec."""
    if level not in LEVELS:
        raise SmartxError(f"unknown level {level!r}; choose from {', '.join(LEVELS)}")
    if seed < 0:
        raise SmartxError(f"a scene seed must be non-negative, got {seed}")
    if settings.distractors and not hasattr(scene, "add_distractor"):
        raise SmartxError(
            f"--distractors needs a backend that can add them (pybullet); {scene.backend} cannot"
        )
    rng = np.random.default_rng(seed)
    n = LEVELS[level]
    base = SceneSpec(
        objects=(),
        workspace=settings.workspace,
        level=level,
        seed=seed,
        object_set=object_set,
        backend=scene.backend,
        generator=_settings_dict(settings),
    )
    scene.load(base)
    drawn = draw_classes(rng, n, settings.class_pool, settings.favour)
    if level == "challenging":
        _build_challenging(scene, rng, drawn, settings)
    else:
        rx, ry = settings.region
        if settings.wall_height > 0:
            scene.set_walls((-rx / 2, -ry / 2, rx / 2, ry / 2), settings.wall_height)
        for cls in drawn:
            margin = 0.02
            xy = rng.uniform([-rx / 2 + margin, -ry / 2 + margin], [rx / 2 - margin, ry / 2 - margin])
            _drop(scene, cls, xy, random_quaternion(rng), settings)
    if settings.wall_height > 0:
        scene.settle()  # at rest inside the walls first, then without them
        scene.set_walls(None)
    scene.settle()
    distractors, off = _add_distractors(scene, seed, settings) if settings.distractors else ((), ())
    states = scene.object_states()
    gone = [s for s in states if not settings.workspace.contains(*s.position)]
    scene.remove_objects([s.id for s in gone])
    removed = tuple(RemovedObject(s.class_name, s.position, "ended outside the workspace") for s in gone)
    return replace(
        spec_from_states(scene.object_states(), base), removed=removed + off, distractors=distractors
    )


def _add_distractors(
    scene: Any, seed: int, settings: GeneratorSettings
) -> tuple[tuple[DistractorSpec, ...], tuple[RemovedObject, ...]]:
    """Drop ``settings.distractors`` on the settled clutter from the scene seed's own stream
    and settle them too (pybullet: ``add_distractor``); returns those at rest on the table
    (recipes and poses rounded as files hold them, so a spec is the one its file reloads) and
    those that fell off, as ``removed`` items of class ``other`` (and out of the scene)."""
    rng = np.random.default_rng(np.random.SeedSequence([seed, 0xD157]))
    recipes = drop_distractors(scene, rng, settings.distractors)
    scene.settle(distractors=True)  # the objects settled in drop_distractors; now the distractors too
    kept, off = [], []
    for recipe, state in zip(recipes, scene.distractor_states()):
        if settings.workspace.contains(*state.position):
            kept.append(distractor_from_state(recipe, state))
        else:
            off.append(RemovedObject(OTHER, state.position, "distractor ended outside the workspace"))
            scene.remove_distractors([state.id])
    return tuple(kept), tuple(off)


def _build_challenging(
    scene: Scene, rng: np.random.Generator, drawn: list[ObjectClass], settings: GeneratorSettings
) -> None:
    rx, ry = settings.challenging_region
    if settings.wall_height > 0:
        scene.set_walls((-rx / 2, -ry / 2, rx / 2, ry / 2), settings.wall_height)
    by_size = sorted(drawn, key=lambda c: float(np.prod(c.extents)))
    small, large = by_size[: len(by_size) * 2 // 5], by_size[len(by_size) * 2 // 5 :]
    # 1. small objects at the bottom, close together: they end up under the others
    for cls in small:
        _drop(scene, cls, rng.uniform(-0.05, 0.05, 2), random_quaternion(rng), settings)
    # 2. the tallest stand upright around them, leaning against and hiding them from the sides
    tall = sorted(large, key=lambda c: -c.extents[2])[: len(large) // 2]
    for k, cls in enumerate(tall):
        angle = 2 * math.pi * k / max(1, len(tall)) + rng.normal(0, 0.2)
        r = _clear_radius(scene, cls, angle, min(rx, ry) / 2 - max(cls.extents[:2]) / 2 - 0.01)
        xy = (r * math.cos(angle), r * math.sin(angle))
        scene.add_object(cls.name, (xy[0], xy[1], cls.extents[2] / 2 + 0.005), yaw_quaternion(angle))
        scene.step(settings.steps_per_drop // 2)
    # 3. the rest fall on top, covering the middle from above
    for cls in large:
        if cls in tall:
            tall.remove(cls)
            continue
        _drop(scene, cls, rng.uniform(-0.04, 0.04, 2), random_quaternion(rng), settings)


def _clear_radius(
    scene: Scene, cls: ObjectClass, angle: float, r: float, step: float = 0.005, limit: float = 0.3
) -> float:
    """The smallest radius from ``r`` outwards at which ``cls``, standing upright, does not
    spawn inside an object already there: large objects got radii near the centre, inside
    the small ones, and pybullet ejected both from the table. Objects count as discs of
    0.6 x half their longest side (lying objects are thinner than their bounding sphere)."""
    footprint = max(cls.extents[:2]) / 2
    others = [
        (s.position[0], s.position[1], 0.6 * _half(class_by_name(s.class_name)))
        for s in scene.object_states()
    ]
    r = max(0.0, r)
    while r < limit:
        x, y = r * math.cos(angle), r * math.sin(angle)
        if all(math.hypot(x - ox, y - oy) >= footprint + rad for ox, oy, rad in others):
            return r
        r += step
    return r  # nothing clear before the limit: stand at it


def _settings_dict(settings: GeneratorSettings) -> dict:
    d = {k: v for k, v in asdict(settings).items() if k not in ("workspace", "favour", "distractors")}
    if settings.favour:  # absent otherwise: scene files stay byte-identical to before
        d["favour"] = dict(settings.favour)
    if settings.distractors:  # likewise
        d["distractors"] = settings.distractors
    return d


def generate_scenes(
    scene: Scene,
    out: Path,
    level: str,
    count: int,
    seed: int,
    settings: GeneratorSettings = GeneratorSettings(),
    object_set: str = "proxy",
    on_scene: Callable[[int, SceneSpec | None], None] | None = None,
    overwrite: bool = False,
) -> list[Path]:
    """Write ``scene_0000.json``... to ``out``; files already there with the same level, seed
    and object set are kept. A file there of another kind is refused before anything is
    generated, unless ``overwrite``."""
    if level not in LEVELS:
        raise SmartxError(f"unknown level {level!r}; choose from {', '.join(LEVELS)}")
    if count < 1:
        raise SmartxError(f"--count must be at least 1, got {count}")
    from smartx.core.checks import check_output_dir, check_seed

    check_seed(seed)
    check_output_dir(out)
    kept = _kept(Path(out), level, count, seed, object_set, overwrite, settings.distractors)
    paths = []
    for i in range(count):
        path = Path(out) / f"scene_{i:04d}.json"
        s = scene_seed(seed, i)
        if i in kept:
            spec = None  # resumed: already generated
        else:
            spec = generate_scene(scene, level, s, settings, object_set)
            spec = replace(spec, generator={**spec.generator, "batch_seed": seed, "index": i})
            write_atomic(path, spec.to_json())
        paths.append(path)
        if on_scene:
            on_scene(i, spec)
    return paths


def _kept(
    out: Path, level: str, count: int, seed: int, object_set: str, overwrite: bool, distractors: int = 0
) -> set[int]:
    """The indices whose file is already this batch's scene; another scene there is refused
    (one line naming it) unless ``overwrite``."""
    kept = set()
    for i in range(count):
        path = out / f"scene_{i:04d}.json"
        if not path.exists() and not path.is_symlink():
            continue
        try:
            old = SceneSpec.load(path)
        except SmartxError as e:
            if overwrite:
                continue
            raise SmartxError(f"{e}; it would be replaced: use another --out, or --overwrite") from None
        old_distractors = old.generator.get("distractors", 0)
        if (old.level, old.seed, old.object_set, old_distractors) == (
            level,
            scene_seed(seed, i),
            object_set,
            distractors,
        ):
            kept.add(i)
        elif not overwrite:
            raise SmartxError(
                f"{path} is another batch's scene (level {old.level}, seed {old.seed}, object set {old.object_set}, "
                f"{old_distractors} distractors); this one (--level {level} --seed {seed}, object set {object_set}, "
                f"--distractors {distractors}) would replace it: use another --out, or --overwrite"
            )
    return kept
