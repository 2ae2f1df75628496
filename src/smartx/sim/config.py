"""The simulator's settings: the camera rig and the backend. Light to import: the CLI reads their defaults."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from smartx.core.errors import SmartxError

IMAGE_SIZES = {"640x480": (640, 480), "1440x1024": (1440, 1024)}


@dataclass(frozen=True)
class RigConfig:
    cameras: int = 5  # 1 overhead + (cameras - 1) side views
    tilt_deg: float = 30.0  # side cameras, from vertical (authors' code; the paper's text says 60)
    distance: float = 0.55  # metres from the target
    vfov_deg: float = 70.0
    width: int = 640
    height: int = 480
    target: tuple[float, float, float] = (0.0, 0.0, 0.0)
    near: float = 0.05
    far: float = 3.0

    def __post_init__(self) -> None:
        if not 1 <= self.cameras <= 5:
            raise SmartxError(f"--cameras must be 1..5, got {self.cameras}")


@dataclass(frozen=True)
class BackendConfig:
    robot: str = "gripper"  # gripper | ur5
    renderer: str = "auto"  # backend-specific names; auto picks the best that works
    robot_root: Path | None = None  # UR5 files for the ur5 robot
    settle_velocity: float = 0.01  # m/s and rad/s: below this every object counts as still
    settle_max_steps: int = 2000  # at 240 Hz: ~8 s of simulated time
    time_step: float = 1.0 / 240.0
