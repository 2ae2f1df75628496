"""The environment's observation, built from what the views show (no gymnasium, no ground truth).

``{"views": {name: {"rgb": (H, W, 3) uint8, "depth": (H, W) float32 metres, 0 = no
reading}}, "uncertainty": (500, 750) float32, "height": (500, 750) float32 metres}``, the
maps on the top-down grid (row 0 at +y, column 0 at -x; 2 mm cells) and only with ``maps``.
"""

from __future__ import annotations

import numpy as np

U_MAX = 100.0  # the uncertainty map is clipped here (the stop thresholds live in [0, 100))
H_MIN, H_MAX = -1.0, 1.0  # height map clip, metres


def observation_of(
    views, uncertainty: np.ndarray | None, height: np.ndarray | None, maps: bool = True, far: float = 3.0
) -> dict:
    """Fresh arrays every call: a caller may keep or change them."""
    obs: dict = {
        "views": {
            v.name: {"rgb": np.array(v.rgb, np.uint8, copy=True), "depth": _depth(v.depth, far)}
            for v in views
        }
    }
    if maps:
        assert uncertainty is not None and height is not None, "the maps are made from both"
        obs |= maps_of(uncertainty, height)
    return obs


def maps_of(uncertainty: np.ndarray, height: np.ndarray) -> dict[str, np.ndarray]:
    """The two maps, clipped to their spaces' bounds (NaN: 0), as float32 copies."""
    return {
        "uncertainty": np.clip(np.nan_to_num(uncertainty, nan=0.0), 0.0, U_MAX).astype(np.float32),
        "height": np.clip(np.nan_to_num(height, nan=0.0), H_MIN, H_MAX).astype(np.float32),
    }


def _depth(depth: np.ndarray, far: float) -> np.ndarray:
    d = np.asarray(depth, np.float32)
    d = np.where(np.isfinite(d) & (d > 0) & (d <= far), d, 0.0)  # no reading: 0, as frames' millimetre PNGs
    return d.astype(np.float32)
