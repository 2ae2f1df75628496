"""The table plane of a pose-less view: found under the objects (not the larger floor), the
world frame put on it z up with the origin under the objects, and what it fitted reported."""

from __future__ import annotations

import math

import numpy as np
import pytest

from smartx.core.errors import SmartxError
from smartx.sim.camera import intrinsics_for, look_at
from smartx.sim.table_plane import fit_table

INTR = intrinsics_for(160, 120, 58.0)
BOXES = [((0.05, -0.02, 0.0), (0.06, 0.04, 0.12)), ((-0.08, 0.05, 0.0), (0.05, 0.05, 0.06))]


def _ray_depth(T_world_cam: np.ndarray, table=(0.5, 0.35), floor=-0.75, boxes=BOXES, noise=0.0):
    """Depth along the optical axis of a table top (z = 0, half sizes ``table``), a floor
    below it and boxes (centre of the bottom face, half sizes) on it, by ray casting."""
    h, w = INTR.height, INTR.width
    u, v = np.meshgrid(np.arange(w), np.arange(h))
    d_cam = np.stack([(u - INTR.cx) / INTR.fx, (v - INTR.cy) / INTR.fy, np.ones_like(u, float)], -1)
    d = d_cam @ T_world_cam[:3, :3].T  # per unit of optical depth
    o = T_world_cam[:3, 3]
    best = np.full((h, w), np.inf)
    with np.errstate(divide="ignore", invalid="ignore"):
        for z0, half in ((0.0, table), (floor, None)):
            t = (z0 - o[2]) / d[..., 2]
            x, y = o[0] + t * d[..., 0], o[1] + t * d[..., 1]
            hit = t > 0
            if half is not None:
                hit &= (np.abs(x) <= half[0]) & (np.abs(y) <= half[1])
            best = np.where(hit & (t < best), t, best)
        for (cx, cy, cz), (hx, hy, hz) in boxes:
            lo = np.array([cx - hx, cy - hy, cz])
            hi = np.array([cx + hx, cy + hy, cz + 2 * hz])
            t1, t2 = (lo - o) / d, (hi - o) / d
            tn, tf = np.minimum(t1, t2).max(-1), np.maximum(t1, t2).min(-1)
            hit = (tn <= tf) & (tn > 0)
            best = np.where(hit & (tn < best), tn, best)
    if noise:
        best = best + np.random.default_rng(1).normal(0, noise, best.shape)
    return best.astype(np.float32)


def _camera(height: float, tilt_deg: float, azimuth_deg: float = 30.0) -> np.ndarray:
    tilt, az = math.radians(tilt_deg), math.radians(azimuth_deg)
    dist = height / math.cos(tilt)
    target = np.array([0.0, 0.0, 0.0])
    eye = target + dist * np.array(
        [math.sin(tilt) * math.cos(az), math.sin(tilt) * math.sin(az), math.cos(tilt)]
    )
    return look_at(eye, target, np.array([0.0, 0.0, -1.0]) if tilt_deg else np.array([0.0, -1.0, 0.0]))


@pytest.mark.parametrize("height, tilt", [(0.4, 30.0), (0.8, 50.0), (1.2, 70.0), (0.6, 0.0)])
def test_the_table_under_the_objects_not_the_floor(height, tilt):
    T = _camera(height, tilt)
    depth = _ray_depth(T, noise=0.002)
    fit = fit_table(depth, INTR)
    assert fit.camera_height == pytest.approx(height, abs=0.01)
    assert fit.tilt_deg == pytest.approx(tilt, abs=2.0)
    # the fitted world frame: z up like the true one, the table at z = 0, the origin under
    # the boxes (their median foot lies between the two)
    true_z = T[:3, :3].T @ np.array([0, 0, 1.0])  # the world's up in camera coordinates
    assert fit.T_world_cam[2, :3] @ true_z == pytest.approx(1.0, abs=2e-3)
    R = fit.T_world_cam[:3, :3]
    assert np.allclose(R @ R.T, np.eye(3), atol=1e-9) and np.linalg.det(R) == pytest.approx(1.0)
    cam_world = np.linalg.inv(T)
    box_foot = cam_world[:3, :3] @ np.array([0.05, -0.02, 0.0]) + cam_world[:3, 3]  # in camera frame
    world = fit.T_world_cam[:3, :3] @ box_foot + fit.T_world_cam[:3, 3]
    assert abs(world[2]) < 0.01 and np.hypot(*world[:2]) < 0.15
    assert 0 < fit.inlier_share < 1 and fit.object_share > 0


def test_a_floor_larger_than_the_table_is_not_taken_for_it():
    T = _camera(0.9, 60.0)
    depth = _ray_depth(T, table=(0.3, 0.2))  # a small table: the floor fills most of the view
    floor = np.isfinite(depth)
    fit = fit_table(depth, INTR)
    assert fit.planes >= 2 and fit.inlier_share < 0.5 * floor.mean()
    assert fit.camera_height == pytest.approx(0.9, abs=0.01)


def test_no_table_is_one_clear_error():
    with pytest.raises(SmartxError, match="depth: too few depth readings"):
        fit_table(np.full((120, 160), np.inf, np.float32), INTR)
    flat = _ray_depth(_camera(0.8, 40.0), boxes=[], floor=-50)  # a table and nothing on it
    with pytest.raises(SmartxError, match="no table with objects on it"):
        fit_table(flat, INTR)


def test_the_fit_is_reproducible():
    depth = _ray_depth(_camera(0.7, 45.0), noise=0.003)
    a, b = fit_table(depth, INTR), fit_table(depth, INTR)
    assert np.array_equal(a.T_world_cam, b.T_world_cam) and a.to_dict() == b.to_dict()
