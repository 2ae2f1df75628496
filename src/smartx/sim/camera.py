"""The camera rig as data, projection and unprojection, and the top-down grid.

One overhead camera plus up to four side cameras evenly spaced around the workspace
centre, all looking at the target point. Backends render a rig; everything downstream
(recognition, uncertainty, height maps) works from these numbers alone.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from smartx.sim.config import RigConfig
from smartx.sim.scene import Intrinsics, View


@dataclass(frozen=True)
class Camera:
    name: str
    intrinsics: Intrinsics
    T_world_cam: np.ndarray  # (4, 4), OpenCV camera frame

    @property
    def position(self) -> np.ndarray:
        return self.T_world_cam[:3, 3]


def intrinsics_for(width: int, height: int, vfov_deg: float) -> Intrinsics:
    f = (height / 2) / math.tan(math.radians(vfov_deg) / 2)
    return Intrinsics(width, height, f, f, (width - 1) / 2, (height - 1) / 2)


def look_at(eye: np.ndarray, target: np.ndarray, down_hint: np.ndarray) -> np.ndarray:
    """World-from-camera pose of an OpenCV camera at ``eye`` looking at ``target``,
    with the image's downward axis as close to ``down_hint`` as the view allows."""
    z = target - eye
    z = z / np.linalg.norm(z)
    x = np.cross(down_hint, z)
    x = x / np.linalg.norm(x)
    y = np.cross(z, x)
    T = np.eye(4)
    T[:3, 0], T[:3, 1], T[:3, 2], T[:3, 3] = x, y, z, eye
    return T


@dataclass(frozen=True)
class CameraRig:
    cameras: tuple[Camera, ...]
    config: RigConfig

    @staticmethod
    def build(config: RigConfig = RigConfig(), jitter: np.random.Generator | None = None) -> CameraRig:
        """The rig; ``jitter`` perturbs poses slightly (datasets only)."""
        target = np.asarray(config.target, dtype=np.float64)
        intr = intrinsics_for(config.width, config.height, config.vfov_deg)
        cams = []
        for k in range(config.cameras):
            if k == 0:
                tilt, azimuth, name = 0.0, 0.0, "overhead"
            else:
                tilt, azimuth, name = math.radians(config.tilt_deg), (k - 1) * math.pi / 2, f"side{k}"
            dist = config.distance
            if jitter is not None:
                tilt = abs(tilt + jitter.normal(0, math.radians(3)))
                azimuth += jitter.normal(0, math.radians(5))
                dist *= 1 + jitter.normal(0, 0.04)
            offset = np.array(
                [math.sin(tilt) * math.cos(azimuth), math.sin(tilt) * math.sin(azimuth), math.cos(tilt)]
            )
            look = target + (jitter.normal(0, 0.01, 3) * [1, 1, 0] if jitter is not None else 0)
            eye = look + dist * offset
            # Image "up" points away from the camera's side of the table; overhead: +y up.
            up = -np.array([math.cos(azimuth), math.sin(azimuth), 0.0]) if k else np.array([0.0, 1.0, 0.0])
            T = look_at(eye, look, -up)
            cams.append(Camera(name, intr, T))
        return CameraRig(tuple(cams), config)


def project(
    points_world: np.ndarray, intr: Intrinsics, T_world_cam: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Pixel coordinates (N, 2) as (u, v) and depths (N,) of world points."""
    T_cam_world = np.linalg.inv(T_world_cam)
    pc = points_world @ T_cam_world[:3, :3].T + T_cam_world[:3, 3]
    z = pc[:, 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        u = intr.fx * pc[:, 0] / z + intr.cx
        v = intr.fy * pc[:, 1] / z + intr.cy
    return np.stack([u, v], axis=1), z


def pixels_to_world(
    u, v, z, intr: Intrinsics, T_world_cam: np.ndarray, axes: tuple[int, ...] = (0, 1, 2)
) -> np.ndarray:
    """World coordinates (..., len(axes)) float32 of pixels at columns ``u`` and rows ``v``
    with depth ``z`` (arrays that broadcast together); NaN where ``z`` is not finite.

    world = R (x_n z, y_n z, z) + t, one axis at a time: 3x faster than a (N, 3) @ R.T
    product, and one formula for every caller, so their points agree to the bit."""
    z = np.asarray(z)
    finite = np.isfinite(z)
    if not (z.dtype == np.float32 and finite.all()):  # the usual depth image is used as it is, uncopied
        z = np.where(finite, z, np.float32(np.nan)).astype(np.float32)
    xn = (np.asarray(u, np.float32) - np.float32(intr.cx)) / np.float32(intr.fx)
    yn = (np.asarray(v, np.float32) - np.float32(intr.cy)) / np.float32(intr.fy)
    T = np.asarray(T_world_cam, np.float32)
    out = np.empty((*z.shape, len(axes)), np.float32)
    for k, d in enumerate(axes):
        out[..., k] = (T[d, 0] * xn + T[d, 1] * yn + T[d, 2]) * z + T[d, 3]
    return out


def unproject(depth: np.ndarray, intr: Intrinsics, T_world_cam: np.ndarray) -> np.ndarray:
    """World points (H, W, 3) of every pixel; NaN where depth is not finite."""
    h, w = depth.shape
    return pixels_to_world(np.arange(w)[None, :], np.arange(h)[:, None], depth, intr, T_world_cam)


def view_points(view: View) -> np.ndarray:
    return unproject(view.depth, view.intrinsics, view.T_world_cam)


@dataclass(frozen=True)
class TopDownGrid:
    """The paper's top-down grid: 1.5 m x 1.0 m at 2 mm, row 0 at +y, column 0 at -x."""

    size_x: float = 1.5
    size_y: float = 1.0
    resolution: float = 0.002
    centre: tuple[float, float] = (0.0, 0.0)

    @property
    def shape(self) -> tuple[int, int]:
        return (round(self.size_y / self.resolution), round(self.size_x / self.resolution))

    def cells(self, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(rows, cols, inside) of world xy points (N, 2)."""
        rows_n, cols_n = self.shape
        x, y = xy[:, 0], xy[:, 1]  # per column: a 2-D isfinite(...).all(axis=1) costs 5x more
        finite = np.isfinite(x) & np.isfinite(y)
        if not finite.all():  # unseen pixels land far outside, not in cell 0
            x, y = np.where(finite, x, 1e6), np.where(finite, y, 1e6)
        col = np.floor((x - (self.centre[0] - self.size_x / 2)) / self.resolution).astype(np.int64)
        row = np.floor(((self.centre[1] + self.size_y / 2) - y) / self.resolution).astype(np.int64)
        inside = (row >= 0) & (row < rows_n) & (col >= 0) & (col < cols_n) & finite
        return row, col, inside

    def flat_cells(self, xy: np.ndarray) -> np.ndarray:
        """(N,) int64: ``row * cols + col`` of each world xy point's cell, -1 outside the
        grid or not finite; ``cells``' rows and columns where it says inside. Tested on
        floors before any cast (NaN fails every test), about 3x faster than ``cells``."""
        rows_n, cols_n = self.shape
        # cells()'s arithmetic, in place: each temporary costs a pass over every pixel
        col = np.subtract(xy[:, 0], self.centre[0] - self.size_x / 2)
        col /= self.resolution
        np.floor(col, out=col)
        row = np.subtract(self.centre[1] + self.size_y / 2, xy[:, 1])
        row /= self.resolution
        np.floor(row, out=row)
        inside = (col >= 0) & (col < cols_n) & (row >= 0) & (row < rows_n)
        if rows_n * cols_n > 2**24:  # float32 counts exactly only up to 2**24
            row, col = row.astype(np.float64), col.astype(np.float64)
        row *= cols_n
        row += col
        row[~inside] = -1  # before the cast: NaN has no integer
        return row.astype(np.int64)

    def cell_centre(self, row: float, col: float) -> tuple[float, float]:
        x = self.centre[0] - self.size_x / 2 + (col + 0.5) * self.resolution
        y = self.centre[1] + self.size_y / 2 - (row + 0.5) * self.resolution
        return (x, y)


def height_map(
    views: tuple[View, ...] | list[View],
    grid: TopDownGrid = TopDownGrid(),
    points: list[np.ndarray] | None = None,
) -> np.ndarray:
    """Highest observed surface per cell (metres above the table), 0 where unseen
    (``points``: the views' ``view_points``, if the caller has them already)."""
    return _scatter(views, grid, points)[0]


def height_and_coverage(
    views: tuple[View, ...] | list[View],
    grid: TopDownGrid = TopDownGrid(),
    points: list[np.ndarray] | None = None,
    fill: int = 2,
) -> tuple[np.ndarray, np.ndarray]:
    """``height_map`` and the cells some view saw: a cell counts as seen when a pixel's
    point landed within ``fill`` cells of it, which closes the gaps between a far view's
    pixels (about 5 mm apart at the table's edge) but not the shadow behind an object."""
    from scipy.ndimage import maximum_filter

    hm, hit = _scatter(views, grid, points)
    return hm, maximum_filter(hit, size=2 * fill + 1, mode="constant", cval=False)


def _scatter(views, grid: TopDownGrid, points) -> tuple[np.ndarray, np.ndarray]:
    rows, cols = grid.shape
    hm = np.zeros(rows * cols, dtype=np.float32)
    hit = np.zeros(rows * cols, dtype=bool)
    for k, view in enumerate(views):
        pts = (view_points(view) if points is None else points[k]).reshape(-1, 3)
        z = pts[:, 2]
        cell = grid.flat_cells(pts[:, :2])
        keep = (cell >= 0) & np.isfinite(z)
        flat = np.compress(keep, cell)
        # ufunc.at on one flat index takes numpy's fast path: 6x a (row, col) pair
        np.maximum.at(hm, flat, np.clip(np.compress(keep, z), 0, None).astype(np.float32, copy=False))
        hit[flat] = True
    return hm.reshape(rows, cols), hit.reshape(rows, cols)
