"""Distractors: procedural objects that are not in the catalogue (boxes, cylinders, spheres,
tori, random convex hulls, random colours and sizes), for what a recogniser must call
``unknown`` rather than force into the nearest class. Backend-neutral meshes: a backend
makes bodies of them (``add_distractor``, pybullet); they carry no catalogue class, so no
ground-truth count holds them, and training data labels them ``other`` (``make-dataset
--distractors``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

DISTRACTOR_IDS = 100_000  # a backend's distractor ids start here, far from its objects' 0, 1, ...
SHAPES = ("box", "cylinder", "sphere", "torus", "hull")
SIZE = (0.04, 0.16)  # metres: the longest side, like the catalogue's objects
DENSITY = 300.0  # kg/m^3: a light household object (the hull's volume times this: its mass)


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


def make_distractor(rng: np.random.Generator, shape: str | None = None) -> Distractor:
    """One random distractor (``shape``: one of ``SHAPES``; None: drawn)."""
    import trimesh

    shape = shape or str(rng.choice(SHAPES))
    size = rng.uniform(*SIZE)
    if shape == "box":
        mesh = trimesh.creation.box(extents=size * rng.uniform(0.3, 1.0, 3))
    elif shape == "cylinder":
        mesh = trimesh.creation.cylinder(radius=size * rng.uniform(0.15, 0.5), height=size, sections=24)
    elif shape == "sphere":
        mesh = trimesh.creation.icosphere(subdivisions=2, radius=size / 2)
    elif shape == "torus":
        major = size / 2 * rng.uniform(0.6, 0.8)
        mesh = trimesh.creation.torus(major_radius=major, minor_radius=size / 2 - major, major_sections=24)
    elif shape == "hull":
        mesh = trimesh.convex.convex_hull(rng.normal(0, 1, (12, 3)) * size * rng.uniform(0.2, 0.5, 3))
    else:
        raise ValueError(f"unknown distractor shape {shape!r}; use one of {', '.join(SHAPES)}")
    mesh.apply_translation(-mesh.center_mass)
    r, g, b = (float(c) for c in rng.uniform(0.05, 0.95, 3))
    return Distractor(
        shape,
        np.asarray(mesh.vertices, np.float64),
        np.asarray(mesh.faces, np.int64),
        (r, g, b, 1.0),
        float(max(abs(mesh.volume), 1e-6) * DENSITY),
    )
