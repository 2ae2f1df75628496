"""Cameras: projection round trips, the rig's tilt, the top-down grid."""

import numpy as np
import pytest

from smartx.sim.camera import CameraRig, TopDownGrid, project, unproject
from smartx.sim.config import RigConfig


@pytest.mark.parametrize("cfg", [RigConfig(), RigConfig(tilt_deg=60, width=1440, height=1024)])
def test_project_unproject_round_trip(cfg):
    rig = CameraRig.build(cfg)
    rng = np.random.default_rng(0)
    for cam in rig.cameras:
        depth = rng.uniform(0.3, 0.8, (cfg.height, cfg.width)).astype(np.float32)
        pts = unproject(depth, cam.intrinsics, cam.T_world_cam).reshape(-1, 3)
        uv, z = project(pts.astype(np.float64), cam.intrinsics, cam.T_world_cam)
        u, v = np.meshgrid(np.arange(cfg.width), np.arange(cfg.height))
        assert np.abs(uv[:, 0] - u.ravel()).max() < 1e-2
        assert np.abs(uv[:, 1] - v.ravel()).max() < 1e-2
        assert np.allclose(z, depth.ravel(), atol=1e-4)


def test_rig_looks_at_the_target_from_the_configured_tilt():
    rig = CameraRig.build(RigConfig(tilt_deg=30, distance=0.5))
    assert [c.name for c in rig.cameras] == ["overhead", "side1", "side2", "side3", "side4"]
    for cam in rig.cameras:
        uv, z = project(np.zeros((1, 3)), cam.intrinsics, cam.T_world_cam)
        assert np.allclose(uv[0], [cam.intrinsics.cx, cam.intrinsics.cy]) and np.isclose(z[0], 0.5)
    for cam in rig.cameras[1:]:
        axis = cam.T_world_cam[:3, 2]
        assert np.isclose(np.degrees(np.arccos(-axis[2])), 30, atol=1e-6)
    # the overhead image has world +x to the right and +y up
    uv, _ = project(
        np.array([[0.1, 0, 0], [0, 0.1, 0]]), rig.cameras[0].intrinsics, rig.cameras[0].T_world_cam
    )
    assert uv[0, 0] > rig.cameras[0].intrinsics.cx and uv[1, 1] < rig.cameras[0].intrinsics.cy


def test_grid_is_the_papers_750_by_500_and_cells_round_trip():
    grid = TopDownGrid()
    assert grid.shape == (500, 750)
    x, y = grid.cell_centre(10, 20)
    r, c, inside = grid.cells(np.array([[x, y], [5.0, 0.0]]))
    assert (r[0], c[0]) == (10, 20) and inside.tolist() == [True, False]


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
@pytest.mark.parametrize(
    "grid", [TopDownGrid(), TopDownGrid(size_x=0.3, size_y=0.2, resolution=0.003, centre=(0.05, -0.02))]
)
def test_flat_cells_are_the_cells_flattened(grid, dtype):
    """``flat_cells`` (the uncertainty and height maps' fast path) says inside exactly where
    ``cells`` does, with its row * cols + col there: points off the grid, on cell edges, NaN
    and infinite ones."""
    rng = np.random.default_rng(0)
    xy = rng.uniform(-1, 1, (50_000, 2)).astype(dtype)
    xy[::29] = np.round(xy[::29] / grid.resolution) * grid.resolution  # on cell edges
    xy[::17, 0], xy[::19, 1], xy[::23, 0] = np.nan, np.inf, -np.inf
    rows, cols, inside = grid.cells(xy)
    flat = grid.flat_cells(xy)
    assert flat.dtype == np.int64 and 0 < inside.sum() < len(xy)
    assert np.array_equal(flat >= 0, inside)
    assert np.array_equal(flat[inside], (rows * grid.shape[1] + cols)[inside])
    assert np.all(flat[~inside] == -1)
