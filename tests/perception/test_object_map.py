"""The object map: looks linked into groups, the median taken group by group."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from smartx.perception.recognition.fusion import RecognisedObject
from smartx.perception.recognition.looks import combine_counts
from smartx.perception.recognition.object_map import ObjectMap
from smartx.sim.camera import TopDownGrid
from smartx.sim.scene import Push

GRID = TopDownGrid()


def box(name: str, x: float, y: float, size: float = 0.04, dx: float = 0.0) -> RecognisedObject:
    """A recognised object: a block of points at (x, y) (5 mm apart), ``dx`` wide more."""
    s = np.arange(0, size, 0.005)
    sx = np.arange(0, size + dx, 0.005)
    pts = np.stack(np.meshgrid(sx, s, s), axis=-1).reshape(-1, 3) + [x, y, 0.005]
    return RecognisedObject(name, pts.astype(np.float32), 0.9, ((0, 0),))


def halves(name: str, x: float, y: float) -> list[RecognisedObject]:
    """One object seen as two: its two halves."""
    a, b = box(name, x, y), box(name, x, y)
    return [
        RecognisedObject(name, a.points[a.points[:, 0] < x + 0.02], 0.9, ((0, 0),)),
        RecognisedObject(name, b.points[b.points[:, 0] >= x + 0.02], 0.9, ((1, 0),)),
    ]


def heights(objects: list[RecognisedObject]) -> np.ndarray:
    """The height map the objects make."""
    h = np.zeros(GRID.shape, np.float32)
    for o in objects:
        r, c, inside = GRID.cells(o.points[:, :2].astype(np.float64))
        np.maximum.at(h, (r[inside], c[inside]), o.points[inside, 2])
    return h


def counts(objects) -> dict[str, int]:
    out: dict[str, int] = {}
    for o in objects:
        out[o.class_name] = out.get(o.class_name, 0) + 1
    return dict(sorted(out.items()))


MUGS = [box("mug", -0.2, 0.0), box("mug", 0.0, 0.0), box("mug", 0.2, 0.0)]


def test_a_static_scene_seen_twice_gives_the_look():
    look = [*MUGS, box("bowl", 0.0, 0.2)]
    m = ObjectMap(GRID)
    assert m.add(look, heights(look)) == counts(look)
    assert m.add(look, heights(look)) == counts(look) == {"bowl": 1, "mug": 3}
    assert len(m.groups()) == 4  # each object its own group


def test_errors_of_different_objects_in_different_looks_are_outvoted_one_by_one():
    # one mug seen as two halves in the second look, another in the third: every look but the
    # first counts 4 mugs, so the class median does too; the map counts each mug once
    looks = [
        MUGS,
        [*halves("mug", -0.2, 0.0), MUGS[1], MUGS[2]],
        [MUGS[0], *halves("mug", 0.0, 0.0), MUGS[2]],
        [MUGS[0], MUGS[1], *halves("mug", 0.2, 0.0)],
    ]
    m = ObjectMap(GRID)
    answers = [m.add(look, heights(MUGS)) for look in looks]
    assert combine_counts([counts(look) for look in looks]) == {"mug": 4}
    assert answers[-1] == {"mug": 3}


def test_a_pushed_object_is_one_object_in_both_places():
    before = [MUGS[0], box("bowl", 0.3, 0.3)]
    after = [MUGS[0], box("bowl", 0.3, 0.15)]  # pushed 15 cm towards -y
    push = Push(start=(0.32, 0.38), angle=-np.pi / 2, distance=0.2)
    m = ObjectMap(GRID)
    m.add(before, heights(before))
    assert m.add(after, heights(after), push) == {"bowl": 1, "mug": 1}
    assert m.disturbed == [0, 1]  # the bowl, not the mug


def test_a_pushed_object_split_in_two_is_outvoted_by_its_earlier_look():
    before = [MUGS[0], box("bowl", 0.3, 0.3)]
    after = [MUGS[0], *halves("bowl", 0.3, 0.15)]
    push = Push(start=(0.32, 0.38), angle=-np.pi / 2, distance=0.2)
    m = ObjectMap(GRID)
    m.add(before, heights(before))
    assert m.add(after, heights(after), push) == {"bowl": 1, "mug": 1}  # the lower of 1 and 2


def test_a_likely_duplicate_counts_by_its_chance():
    look = [*MUGS, box("mug", 0.0, 0.06)]
    assert ObjectMap(GRID).add(look, heights(look), weights=[1.0, 1.0, 1.0, 0.2]) == {"mug": 3}
    assert ObjectMap(GRID).add(look, heights(look), weights=[1.0, 1.0, 1.0, 0.8]) == {"mug": 4}


def test_a_look_that_sees_nothing_invents_nothing():
    m = ObjectMap(GRID)
    m.add(MUGS, heights(MUGS))
    assert m.add([], np.zeros(GRID.shape, np.float32)) == {}  # the lower of 3 and 0
    assert m.add([], np.zeros(GRID.shape, np.float32)) == {}


@settings(max_examples=25, deadline=None, derandomize=True)
@given(st.permutations(range(5)), st.permutations(range(5)))
def test_the_order_of_a_looks_objects_changes_nothing(first, second):
    objs = [*MUGS, box("bowl", 0.0, 0.2), box("bowl", 0.0, -0.2)]
    moved = [*MUGS[:2], box("mug", 0.2, 0.1), box("bowl", 0.0, 0.2), box("bowl", 0.1, -0.2)]
    push = Push(start=(0.22, -0.1), angle=np.pi / 2, distance=0.15)
    ref = ObjectMap(GRID)
    ref.add(objs, heights(objs))
    want = ref.add(moved, heights(moved), push)
    m = ObjectMap(GRID)
    m.add([objs[i] for i in first], heights(objs))
    assert m.add([moved[i] for i in second], heights(moved), push) == want
