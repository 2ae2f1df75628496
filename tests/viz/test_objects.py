"""Pictures that show the answer: recognised objects outlined on the RGB in their class's
colour (unknown in grey) with class and score."""

import numpy as np

from smartx.catalogue.classes import class_by_name
from smartx.perception.recognition.fusion import RecognisedObject, Recognition
from smartx.perception.segmentation.base import Instances
from smartx.sim.scene import Intrinsics, View
from smartx.viz.objects import UNKNOWN_COLOUR, class_colour, outline_objects


def _scene():
    h, w = 120, 160
    view = View(
        "overhead",
        np.full((h, w, 3), 200, np.uint8),
        np.ones((h, w), np.float32),
        np.full((h, w), -1, np.int32),
        Intrinsics(w, h, 100, 100, 79.5, 59.5),
        np.eye(4),
    )
    masks = np.zeros((2, h, w), bool)
    masks[0, 20:60, 20:70] = True
    masks[1, 70:110, 90:150] = True
    inst = Instances(
        masks,
        np.zeros((2, 28), np.float32),
        np.array([0.9, 0.6], np.float32),
        np.zeros((2, 4), np.int32),
        masks.astype(np.float32),
    )
    mug = class_by_name("mug")
    known = RecognisedObject("mug", np.zeros((5, 3), np.float32), 0.9, ((0, 0),), mug.index)
    other = RecognisedObject(
        "bowl", np.zeros((5, 3), np.float32), 0.6, ((0, 1),), class_by_name("bowl").index
    )
    rec = Recognition((known,), {"mug": 1}, unknown=(other,))
    return view, inst, rec, mug


def _has(img, colour):
    return bool(np.all(img == np.array(colour, np.uint8), axis=-1).any())


def test_each_object_is_outlined_in_its_colour_and_unknown_in_grey():
    view, inst, rec, mug = _scene()
    img = outline_objects(view, 0, [inst], rec)
    assert img.shape == view.rgb.shape
    assert _has(img, class_colour(mug.index)) and _has(img, UNKNOWN_COLOUR)
    # the outline follows the mask's edge: its left side, not its inside
    assert tuple(img[52, 20]) == class_colour(mug.index) and not _has(
        img[50:56, 35:55], class_colour(mug.index)
    )
    # with nothing recognised, nothing is drawn but the dimmed picture
    empty = outline_objects(view, 0, [inst], Recognition((), {}))
    assert len(np.unique(empty.reshape(-1, 3), axis=0)) == 1
    # another view's objects are not drawn on this one
    assert not _has(
        outline_objects(
            view,
            0,
            [inst],
            Recognition((rec.objects[0].__class__("mug", np.zeros((1, 3)), 0.9, ((1, 0),), mug.index),), {}),
        ),
        class_colour(mug.index),
    )


def test_outlines_scale_with_the_panel():
    view, inst, rec, mug = _scene()
    img = outline_objects(view, 0, [inst], rec, scale=2.5)
    assert img.shape == (300, 400, 3) and _has(img, class_colour(mug.index))
