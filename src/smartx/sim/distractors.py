"""Distractors: procedural objects that are not in the catalogue (boxes, cylinders, spheres,
tori, random convex hulls, random colours and sizes), for what a recogniser must call
``unknown`` rather than force into the nearest class. Backend-neutral meshes: a backend
makes bodies of them (``add_distractor``, pybullet); they carry no catalogue class, so no
ground-truth count holds them, and training data labels them ``other`` (``make-dataset
--distractors``). A ``DistractorRecipe`` (shape, dimensions, colour) rebuilds one mesh
exactly: scene files hold recipes (``SceneSpec.distractors``, ``generate-scenes --distractors``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from smartx.core.errors import SmartxError

DISTRACTOR_IDS = 100_000  # a backend's distractor ids start here, far from its objects' 0, 1, ...
SHAPES = ("box", "cylinder", "sphere", "torus", "hull")
SIZE = (0.04, 0.16)  # metres: the longest side, like the catalogue's objects
DENSITY = 300.0  # kg/m^3: a light household object (the hull's volume times this: its mass)
HULL_POINTS = 12
# The numbers a recipe's ``dims`` hold, per shape (metres)
DIMS = {
    "box": "extents x, y, z",
    "cylinder": "radius, height",
    "sphere": "radius",
    "torus": "major radius, minor radius",
    "hull": f"{HULL_POINTS} points x, y, z (their convex hull)",
}
DIMS_LENGTH = {"box": 3, "cylinder": 2, "sphere": 1, "torus": 2, "hull": 3 * HULL_POINTS}
MAX_DISTRACTORS = 12  # per clutter (make-dataset, generate-scenes): more would bury it
REACH = 0.16  # metres from the table's centre: over the clutter (0.20 x 0.24) and its rim
DROP_HEIGHT = 0.3  # metres above the table a distractor's centre is released, plus its half height
DROP_STEPS = 240  # simulation steps between drops: each lands before the next falls


@dataclass(frozen=True)
class DistractorRecipe:
    """What rebuilds one distractor's mesh exactly (``build_distractor``): ``dims`` as ``DIMS`` says."""

    shape: str
    dims: tuple[float, ...]
    rgba: tuple[float, float, float, float]


@dataclass(frozen=True, eq=False)
class Distractor:
    shape: str
    vertices: np.ndarray  # (V, 3) float metres, centred on the mesh's centre of mass
    faces: np.ndarray  # (F, 3) int
    rgba: tuple[float, float, float, float]
    mass: float  # kg

    @property
    def half_height(self) -> float:
        return float(np.abs(self.vertices).max())


def draw_recipe(rng: np.random.Generator, shape: str | None = None) -> DistractorRecipe:
    """One random distractor's recipe (``shape``: one of ``SHAPES``; None: drawn). The draws,
    in this order, are the ones every ``make-dataset --distractors`` dataset was made with."""
    shape = shape or str(rng.choice(SHAPES))
    if shape not in SHAPES:
        raise ValueError(f"unknown distractor shape {shape!r}; use one of {', '.join(SHAPES)}")
    size = rng.uniform(*SIZE)
    if shape == "box":
        dims = size * rng.uniform(0.3, 1.0, 3)
    elif shape == "cylinder":
        dims = np.array([size * rng.uniform(0.15, 0.5), size])
    elif shape == "sphere":
        dims = np.array([size / 2])
    elif shape == "torus":
        major = size / 2 * rng.uniform(0.6, 0.8)
        dims = np.array([major, size / 2 - major])
    else:
        dims = (rng.normal(0, 1, (HULL_POINTS, 3)) * size * rng.uniform(0.2, 0.5, 3)).ravel()
    r, g, b = (float(c) for c in rng.uniform(0.05, 0.95, 3))
    return DistractorRecipe(shape, tuple(float(v) for v in dims), (r, g, b, 1.0))


def build_distractor(recipe: DistractorRecipe) -> Distractor:
    """The mesh, mass and colour of ``recipe``, centred on its centre of mass."""
    import trimesh

    d = recipe.dims
    if recipe.shape == "box":
        mesh = trimesh.creation.box(extents=np.array(d))
    elif recipe.shape == "cylinder":
        mesh = trimesh.creation.cylinder(radius=d[0], height=d[1], sections=24)
    elif recipe.shape == "sphere":
        mesh = trimesh.creation.icosphere(subdivisions=2, radius=d[0])
    elif recipe.shape == "torus":
        mesh = trimesh.creation.torus(major_radius=d[0], minor_radius=d[1], major_sections=24)
    elif recipe.shape == "hull":
        mesh = trimesh.convex.convex_hull(np.reshape(d, (HULL_POINTS, 3)))
    else:
        raise ValueError(f"unknown distractor shape {recipe.shape!r}; use one of {', '.join(SHAPES)}")
    mesh.apply_translation(-mesh.center_mass)
    return Distractor(
        recipe.shape,
        np.asarray(mesh.vertices, np.float64),
        np.asarray(mesh.faces, np.int64),
        recipe.rgba,
        float(max(abs(mesh.volume), 1e-6) * DENSITY),
    )


def make_distractor(rng: np.random.Generator, shape: str | None = None) -> Distractor:
    """One random distractor (``shape``: one of ``SHAPES``; None: drawn)."""
    return build_distractor(draw_recipe(rng, shape))


def drop_distractors(scene, rng: np.random.Generator, n: int) -> tuple[DistractorRecipe, ...]:
    """Drop ``n`` random distractors one by one in and around the clutter (the generator
    piles it at the table's centre) on a scene that can add them (``add_distractor``), then
    settle the objects; returns their recipes in id order. ``make-dataset --distractors`` and
    ``generate-scenes --distractors`` both drop them here."""
    recipes = []
    for _ in range(n):
        recipe = draw_recipe(rng)
        d = build_distractor(recipe)
        x, y = rng.uniform(-REACH, REACH, 2)
        scene.add_distractor(d, (float(x), float(y), DROP_HEIGHT + d.half_height))
        scene.step(DROP_STEPS)
        recipes.append(recipe)
    scene.settle()
    return tuple(recipes)


BACKENDS = ("pybullet",)  # the backends that build distractors' meshes (``add_distractor``)


def check_backend(spec, backend: str, source: str = "the scene") -> None:
    """A one-line error when ``spec`` (a ``SceneSpec``) has distractors and ``backend`` cannot load them."""
    if spec.distractors and backend not in BACKENDS:
        raise SmartxError(
            f"{source}: has {len(spec.distractors)} distractors (objects outside the catalogue), which the "
            f"{backend} backend cannot load; use --backend {' or '.join(BACKENDS)}"
        )
