"""The table's plane from one depth image: a world frame for a camera that has no pose.

A hand-placed camera knows its intrinsics, not where it stands. Sequential RANSAC finds the
large planes of the depth image facing the camera (the table, a floor beyond it, a wall);
the table is the one with the most points just above it that stand over its footprint (the
plane under the objects, not the largest: a floor in view can hold more pixels than the
table). The world frame goes on it the way smartx's world frame sits on a rendered table:
z up (towards the camera), the origin under the objects, x along the image's x axis.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from smartx.core.errors import SmartxError
from smartx.sim.scene import Intrinsics

MAX_POINTS = 30_000  # subsample of the valid pixels: plenty for planes, fast to test
HYPOTHESES = 256  # RANSAC triples per plane, tested all at once
INLIER_TOL = 0.01  # metres from the plane: a consumer depth camera's noise at a metre
MIN_SHARE = 0.01  # a plane holds at least this share of the valid pixels (a far table: a few per cent)
MAX_PLANES = 6
OBJECT_BAND = (0.01, 0.35)  # metres above a plane: what stands on it (objects, not furniture)
FOOTPRINT_CELL = 0.02  # metres: the grid the plane's footprint is drawn on
CAMERA_HEIGHT = (0.15, 3.0)  # metres above the table: a hand-placed camera, not a box's face
MAX_DEPTH = 4.0  # metres: farther readings are too noisy to fit
SEED = 0  # the fit is reproducible: one image, one pose


@dataclass(frozen=True)
class TableFit:
    """What was fitted: the pose it gives and how well the table is supported."""

    T_world_cam: np.ndarray  # (4, 4)
    inlier_share: float  # of the valid depth pixels, on the table plane
    camera_height: float  # metres above the table
    tilt_deg: float  # the optical axis's angle from straight down
    planes: int  # planes found (the table one of them)
    object_share: float  # of the valid pixels, standing on the table over its footprint

    def to_dict(self) -> dict:
        return {
            "method": "table plane (RANSAC on the depth)",
            "inlier_share": round(self.inlier_share, 4),
            "camera_height": round(self.camera_height, 4),
            "tilt_deg": round(self.tilt_deg, 2),
            "planes_found": self.planes,
            "object_share": round(self.object_share, 4),
            "T_world_cam": [[round(float(v), 6) + 0.0 for v in row] for row in self.T_world_cam],
        }


def camera_points(depth: np.ndarray, intr: Intrinsics) -> np.ndarray:
    """(N, 3) camera-frame points of the valid pixels (OpenCV frame, metres)."""
    v, u = np.nonzero(np.isfinite(depth) & (depth > 0) & (depth < MAX_DEPTH))
    z = depth[v, u].astype(np.float64)
    return np.stack([(u - intr.cx) / intr.fx * z, (v - intr.cy) / intr.fy * z, z], axis=1)


def _ransac(pts: np.ndarray, rng: np.random.Generator) -> tuple[np.ndarray, float, np.ndarray]:
    """The plane (unit normal towards the camera, offset: n.p + d = 0, d > 0) with the most
    inliers, refitted by least squares; and its inlier mask."""
    tri = pts[rng.integers(0, len(pts), (HYPOTHESES, 3))]
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    norm = np.linalg.norm(n, axis=1)
    ok = norm > 1e-9
    n = n[ok] / norm[ok, None]
    d = -np.einsum("ij,ij->i", n, tri[ok, 0])
    counts = (np.abs(pts @ n.T + d) < INLIER_TOL).sum(axis=0)
    best = int(np.argmax(counts))
    normal, offset = n[best], d[best]
    for _ in range(2):  # least squares on the inliers, twice: the second sees the refit's inliers
        inliers = np.abs(pts @ normal + offset) < INLIER_TOL
        centre = pts[inliers].mean(axis=0)
        normal = np.linalg.svd(pts[inliers] - centre, full_matrices=False)[2][2]
        offset = -float(normal @ centre)
    if offset < 0:  # the camera (the origin) on the positive side
        normal, offset = -normal, -offset
    return normal, offset, np.abs(pts @ normal + offset) < INLIER_TOL


def _basis(normal: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """World x and y on the plane: x along the image's x axis, y = z cross x."""
    x = np.array([1.0, 0.0, 0.0]) - normal[0] * normal
    if np.linalg.norm(x) < 1e-6:  # the image's x axis along the normal: take its y instead
        x = np.array([0.0, 1.0, 0.0]) - normal[1] * normal
    x /= np.linalg.norm(x)
    return x, np.cross(normal, x)


def _standing(pts: np.ndarray, normal, offset, inliers, ex, ey) -> np.ndarray:
    """Which points stand on the plane: within ``OBJECT_BAND`` above it and over the convex
    hull of its inliers (objects hide the table under them: its hull covers them)."""
    height = pts @ normal + offset
    near = (height > OBJECT_BAND[0]) & (height < OBJECT_BAND[1])
    uv = np.stack([pts @ ex, pts @ ey], axis=1)
    lo = uv[inliers].min(axis=0)
    cells = np.floor((uv - lo) / FOOTPRINT_CELL).astype(np.int64)
    top = cells[inliers].max(axis=0) + 1
    hull = cv2.convexHull(cells[inliers].astype(np.int32))
    grid = np.zeros((int(top[1]), int(top[0])), np.uint8)
    cv2.fillConvexPoly(grid, hull, 1)
    inside = (cells >= 0).all(axis=1) & (cells < top).all(axis=1)
    over = np.zeros(len(pts), bool)
    over[inside] = grid[cells[inside, 1], cells[inside, 0]] > 0
    return near & over


def fit_table(depth: np.ndarray, intr: Intrinsics, where: str = "depth") -> TableFit:
    """The world frame on the table seen in ``depth``; a ``SmartxError`` naming ``where`` when
    no plane with objects on it is found."""
    pts = camera_points(depth, intr)
    if len(pts) < 100:
        raise SmartxError(f"{where}: too few depth readings ({len(pts)}) to find the table")
    rng = np.random.default_rng(SEED)
    if len(pts) > MAX_POINTS:
        pts = pts[np.sort(rng.choice(len(pts), MAX_POINTS, replace=False))]
    left = np.ones(len(pts), bool)
    planes = []  # (normal, offset, inliers) of every plane found
    for _ in range(MAX_PLANES):
        if left.sum() < MIN_SHARE * len(pts):
            break
        normal, offset, inliers = _ransac(pts[left], rng)
        inliers_all = np.zeros(len(pts), bool)
        inliers_all[np.flatnonzero(left)[inliers]] = True
        left &= ~inliers_all
        if inliers_all.sum() < MIN_SHARE * len(pts):
            break
        planes.append((normal, offset, inliers_all))
    on_a_plane = np.any([p[2] for p in planes], axis=0) if planes else np.zeros(len(pts), bool)
    best = None
    for normal, offset, inliers in planes:
        if not CAMERA_HEIGHT[0] <= offset <= CAMERA_HEIGHT[1]:
            continue
        ex, ey = _basis(normal)
        # what stands on it, less other planes (a box's face has the table in front of it)
        standing = _standing(pts, normal, offset, inliers, ex, ey) & ~on_a_plane
        if best is None or standing.sum() > best[-1].sum():
            best = (normal, offset, inliers, ex, ey, standing)
    if best is None or not best[-1].any():
        raise SmartxError(
            f"{where}: found no table with objects on it in the depth (give the view's T_world_cam)"
        )
    normal, offset, inliers, ex, ey, standing = best
    # the origin under the objects: the median of their feet on the plane
    feet = pts[standing] - np.outer(pts[standing] @ normal + offset, normal)
    origin = np.median(feet, axis=0)
    R = np.stack([ex, ey, normal])  # world axes as rows: camera -> world rotation
    T = np.eye(4)
    T[:3, :3] = R  # T_world_cam maps camera points to world points: p_w = R (p_c - origin)
    T[:3, 3] = -R @ origin
    tilt = float(np.degrees(np.arccos(np.clip(-normal[2], -1, 1))))
    return TableFit(
        T_world_cam=T,
        inlier_share=float(inliers.mean()),
        camera_height=float(offset),
        tilt_deg=tilt,
        planes=len(planes),
        object_share=float(standing.mean()),
    )
