"""Training views that look like a real RGB-D camera's (``make-dataset --domain real``).

A hand-placed camera (0.4-1.2 m above the table, looking 30-70 degrees below the horizon
at the clutter, from any side, a little roll, a consumer camera's 45-degree vertical field
of view) sees the clutter alone (one view per example).
Its colour picture gets a random exposure, white balance, blur and sensor noise; its depth
the faults of a structured-light / stereo camera (after Nguyen et al. 2012 and Khoshelham &
Elberink 2012 for Kinect-class sensors):

- axial noise growing with distance (sigma = 1.2 mm + 1.9 mm (z - 0.4 m)^2),
- disparity quantisation: depth steps of z^2 / (f b) per 1/8 pixel of disparity (b = 5 cm),
  so the steps grow with the square of the distance,
- holes along depth edges (the projector's shadow, the matcher's failures) and on dark or
  shiny surfaces (too little or too much returned light), and a few random blobs,
- flying pixels: edge pixels whose depth lies between the front and the back surface.

Every draw comes from the generator it is given: a dataset scene stays reproducible.
"""

from __future__ import annotations

import math
from dataclasses import replace

import cv2
import numpy as np

from smartx.sim.camera import Camera, CameraRig, intrinsics_for, look_at
from smartx.sim.config import RigConfig
from smartx.sim.scene import View

DOMAINS = ("sim", "real")  # sim: today's five-camera rig and clean renders
HEIGHT = (0.4, 1.2)  # metres above the table
PITCH_DEG = (30.0, 70.0)  # optical axis below the horizon
VFOV_DEG = 45.0  # a consumer RGB-D camera's colour field of view (RealSense D435: 42, Kinect: 43)
FAR = 6.0  # metres: the farthest such a camera sees the clutter from is ~2.4 m
ROLL_DEG = 5.0
TARGET_JITTER = 0.08  # metres: where the camera aims, around the clutter's centre
BASELINE = 0.05  # metres: projector-camera (or stereo) baseline
SUBPIXEL = 8  # disparity steps per pixel
EDGE_JUMP = 0.02  # metres between neighbours: a depth edge
DARK, SHINY = 35, 245  # luminance (0-255) below or above which the sensor often returns nothing


def hand_placed_rig(rng: np.random.Generator, config: RigConfig) -> CameraRig:
    """One camera as a person would put it: height, tilt, side and roll drawn."""
    h = rng.uniform(*HEIGHT)
    pitch = math.radians(rng.uniform(*PITCH_DEG))
    azimuth = rng.uniform(0, 2 * math.pi)
    target = np.array([*rng.normal(0, TARGET_JITTER / 2, 2), 0.0]) + np.asarray(config.target, float) * [
        1,
        1,
        0,
    ]
    eye = target + np.array([math.sin(azimuth), math.cos(azimuth), 0.0]) * h / math.tan(pitch) + [0, 0, h]
    roll = math.radians(rng.uniform(-ROLL_DEG, ROLL_DEG))
    away = -np.array([math.sin(azimuth), math.cos(azimuth), 0.0])  # image up: away from the camera
    T = look_at(eye, target, -away)
    c, s = math.cos(roll), math.sin(roll)
    T[:3, :2] = T[:3, :2] @ np.array([[c, -s], [s, c]])  # turn about the optical axis
    config = replace(config, cameras=1, vfov_deg=VFOV_DEG, far=max(config.far, FAR))
    intr = intrinsics_for(config.width, config.height, config.vfov_deg)
    return CameraRig((Camera("hand", intr, T),), config)


def camera_effects(rgb: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Exposure, white balance, blur and sensor noise of a consumer colour camera."""
    img = rgb.astype(np.float32)
    img *= rng.uniform(0.7, 1.3)  # exposure
    img *= rng.uniform(0.85, 1.15, 3)  # white balance, per channel
    sigma = rng.uniform(0.0, 1.5)
    if sigma > 0.3:  # defocus or motion: a blur of up to 1.5 pixels
        img = cv2.GaussianBlur(img, (0, 0), sigma)
    read = rng.uniform(1.0, 6.0)
    shot = rng.uniform(0.0, 0.6)
    img += rng.normal(0, 1, img.shape).astype(np.float32) * np.sqrt(read**2 + shot * np.clip(img, 0, None))
    return np.clip(np.round(img), 0, 255).astype(np.uint8)


def depth_noise(depth: np.ndarray, rgb: np.ndarray, fx: float, rng: np.random.Generator) -> np.ndarray:
    """``depth`` (metres, inf: none) as a structured-light / stereo camera would return it;
    ``rgb`` (the clean render) says which surfaces are dark or shiny."""
    z = depth.astype(np.float64)
    valid = np.isfinite(z) & (z > 0)
    zf = np.where(valid, z, 0.0)
    # edges: the largest jump to a 4-neighbour
    jump = np.zeros_like(zf)
    for axis in (0, 1):
        d = np.abs(np.diff(np.where(valid, zf, 10.0), axis=axis))
        pad = [(0, 0), (0, 0)]
        pad[axis] = (0, 1)
        jump = np.maximum(jump, np.pad(d, pad))
        pad[axis] = (1, 0)
        jump = np.maximum(jump, np.pad(d, pad))
    edge = jump > EDGE_JUMP
    band = (
        cv2.dilate(edge.astype(np.uint8), np.ones((3, 3), np.uint8), iterations=int(rng.integers(1, 3))) > 0
    )
    # flying pixels: some edge pixels between their front and back surfaces
    near = cv2.erode(np.where(valid, zf, 10.0).astype(np.float32), np.ones((3, 3), np.uint8))
    far = cv2.dilate(zf.astype(np.float32), np.ones((3, 3), np.uint8))
    flying = edge & valid & (rng.random(z.shape) < 0.3)
    mix = rng.random(z.shape)
    z = np.where(flying, near + mix * (far - near), z)
    # axial noise, then disparity quantisation
    sigma = 0.0012 + 0.0019 * (z - 0.4) ** 2
    z = z + rng.normal(0, 1, z.shape) * np.where(valid, sigma, 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        disparity = np.round(fx * BASELINE / z * SUBPIXEL) / SUBPIXEL
        z = fx * BASELINE / disparity
    # holes: along edges, on dark and shiny surfaces, and a few blobs
    lum = cv2.cvtColor(rgb, cv2.COLOR_RGB2GRAY)
    holes = (band & ~flying & (rng.random(z.shape) < 0.6)) | (lum < DARK) & (rng.random(z.shape) < 0.7)
    holes |= (lum > SHINY) & (rng.random(z.shape) < 0.5)
    blobs = np.zeros(z.shape, np.uint8)
    for _ in range(int(rng.integers(0, 6))):
        centre = (int(rng.integers(0, z.shape[1])), int(rng.integers(0, z.shape[0])))
        cv2.circle(blobs, centre, int(rng.integers(2, 12)), 1, -1)
    holes |= blobs > 0
    out = np.where(valid & ~holes & np.isfinite(z) & (z > 0), z, np.inf)
    return out.astype(np.float32)


def real_view(view: View, rng: np.random.Generator) -> View:
    """``view`` with the colour camera's effects and the depth camera's faults."""
    return replace(
        view,
        rgb=camera_effects(view.rgb, rng),
        depth=depth_noise(view.depth, view.rgb, view.intrinsics.fx, rng),
    )


BACKDROPS = ("plain", "random")  # plain: the simulator's beige table over nothing
TABLE_COLOURS = (  # families of real table tops (RGB 0-1): white, grey, black, light and dark wood
    (0.92, 0.92, 0.90),
    (0.60, 0.61, 0.62),
    (0.12, 0.12, 0.13),
    (0.76, 0.60, 0.42),
    (0.42, 0.28, 0.17),
)


def random_backdrop(rng: np.random.Generator) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """A table-top colour (one of ``TABLE_COLOURS``, jittered) and a floor colour (any, not
    too bright), for ``make-dataset --backdrop random``."""
    base = np.asarray(TABLE_COLOURS[int(rng.integers(len(TABLE_COLOURS)))])
    table = np.clip(base * rng.uniform(0.85, 1.15) + rng.normal(0, 0.03, 3), 0, 1)
    floor = rng.uniform(0.05, 0.8, 3)
    return (*(float(v) for v in table), 1.0), (*(float(v) for v in floor), 1.0)
