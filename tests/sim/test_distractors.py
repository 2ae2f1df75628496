"""Procedural distractors: every shape is a closed mesh of a catalogue object's size, centred
on its centre of mass, with a mass; the same generator gives the same objects, and a recipe
(what a scene file holds) rebuilds the same mesh."""

from dataclasses import replace

import numpy as np
import pytest
import trimesh

from smartx.sim.distractors import DIMS_LENGTH, SHAPES, SIZE, build_distractor, draw_recipe, make_distractor


@pytest.mark.parametrize("shape", SHAPES)
def test_each_shape(shape):
    d = make_distractor(np.random.default_rng(0), shape)
    mesh = trimesh.Trimesh(d.vertices, d.faces)
    assert d.shape == shape and mesh.is_watertight
    assert np.allclose(mesh.center_mass, 0, atol=1e-6)
    assert SIZE[0] * 0.3 <= mesh.extents.max() <= SIZE[1] * 1.6 and d.mass > 0
    assert all(0 <= c <= 1 for c in d.rgba)


def test_drawn_shapes_are_reproducible_and_varied():
    a = [make_distractor(np.random.default_rng(5)) for _ in range(3)]
    b = [make_distractor(np.random.default_rng(5)) for _ in range(3)]
    assert all(np.array_equal(x.vertices, y.vertices) and x.rgba == y.rgba for x, y in zip(a, b))
    rng = np.random.default_rng(1)
    assert len({make_distractor(rng).shape for _ in range(40)}) == len(SHAPES)
    with pytest.raises(ValueError, match="unknown distractor shape"):
        make_distractor(rng, "cube")


@pytest.mark.parametrize("shape", SHAPES)
def test_a_recipe_rebuilds_its_mesh_and_a_file_s_rounding_moves_it_under_a_micrometre(shape):
    recipe = draw_recipe(np.random.default_rng(3), shape)
    assert len(recipe.dims) == DIMS_LENGTH[shape]
    drawn, again = make_distractor(np.random.default_rng(3), shape), build_distractor(recipe)
    assert np.array_equal(drawn.vertices, again.vertices) and np.array_equal(drawn.faces, again.faces)
    assert drawn.mass == again.mass and drawn.rgba == again.rgba
    filed = build_distractor(replace(recipe, dims=tuple(round(v, 7) for v in recipe.dims)))
    assert filed.vertices.shape == drawn.vertices.shape
    assert np.abs(filed.vertices - drawn.vertices).max() < 1e-6
