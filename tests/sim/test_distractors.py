"""Procedural distractors: every shape is a closed mesh of a catalogue object's size, centred
on its centre of mass, with a mass; the same generator gives the same objects."""

import numpy as np
import pytest
import trimesh

from smartx.sim.distractors import SHAPES, SIZE, make_distractor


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
