"""What was recognised, drawn on a camera's picture: each object's mask outline with its
class and score (``unknown`` in grey). The recognise picture and the explore step pictures
both draw their first view with it (``pictures.step_image``; its caption band wraps)."""

from __future__ import annotations

import colorsys

import cv2
import numpy as np

from smartx.sim.scene import View

UNKNOWN_COLOUR = (170, 170, 170)
FONT = cv2.FONT_HERSHEY_SIMPLEX


def class_colour(index: int) -> tuple[int, int, int]:
    """A bright colour per class index, far from its neighbours' (golden-ratio hues)."""
    r, g, b = colorsys.hsv_to_rgb((index * 0.618034) % 1.0, 0.85, 1.0)
    return (int(255 * r), int(255 * g), int(255 * b))


def _label(img: np.ndarray, text: str, org: tuple[int, int], colour, scale: float) -> None:
    (w, h), base = cv2.getTextSize(text, FONT, scale, 1)
    x = int(np.clip(org[0] - w // 2, 0, max(img.shape[1] - w - 1, 0)))
    y = int(np.clip(org[1], h + 2, img.shape[0] - base - 1))
    cv2.rectangle(img, (x - 2, y - h - 2), (x + w + 2, y + base), (0, 0, 0), -1)
    cv2.putText(img, text, (x, y), FONT, scale, colour, 1, cv2.LINE_AA)


def outline_objects(view: View, view_index: int, instances, recognition, scale: float = 1.0) -> np.ndarray:
    """``view``'s RGB (resized by ``scale``), dimmed, with the outline of every recognised
    object this view saw (the union of its masks here) and its class and best score;
    objects no class explains (``recognition.unknown``) in grey as ``unknown``."""
    rgb = view.rgb
    size = (round(rgb.shape[1] * scale), round(rgb.shape[0] * scale))
    img = (cv2.resize(rgb, size, interpolation=cv2.INTER_AREA) * 0.75).astype(np.uint8)
    masks = instances[view_index].masks
    drawn = [(o, False) for o in recognition.objects] + [
        (o, True) for o in getattr(recognition, "unknown", ())
    ]
    labels = []
    for obj, unknown in drawn:
        mine = [i for v, i in obj.members if v == view_index]
        if not mine:
            continue
        mask = np.any(masks[mine], axis=0).astype(np.uint8)
        if scale != 1.0:
            mask = cv2.resize(mask, size, interpolation=cv2.INTER_NEAREST)
        contours, _ = cv2.findContours(mask, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
        if not contours:
            continue
        colour = UNKNOWN_COLOUR if unknown else class_colour(obj.class_index)
        cv2.drawContours(img, contours, -1, colour, 2, cv2.LINE_AA)
        ys, xs = np.nonzero(mask)
        name = "unknown" if unknown else obj.class_name
        labels.append((f"{name} {obj.score:.2f}", (int(np.median(xs)), int(np.median(ys))), colour))
    for text, org, colour in labels:  # over every outline: none hides a label
        _label(img, text, org, colour, 0.4 * max(scale, 0.8))
    return img
