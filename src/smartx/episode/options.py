"""Option values (the CLI's, a sweep file's) turned into an ``EpisodeConfig``.

Every check a command makes before it runs anything is here, each a one-line
``SmartxError`` naming the option, so ``smartx explore``, ``smartx evaluate`` and a sweep
file refuse the same values with the same words. Defaults are the configs' fields.
"""

from __future__ import annotations

import os
from pathlib import Path

from smartx.core.errors import SmartxError
from smartx.episode.loop import EpisodeConfig
from smartx.sim.config import IMAGE_SIZES, BackendConfig, RigConfig

# RigConfig's width and height as the --image-size option spells them
IMAGE_SIZE = f"{RigConfig.width}x{RigConfig.height}"


def rig_config(
    cameras: int = RigConfig.cameras, tilt: float = RigConfig.tilt_deg, image_size: str = IMAGE_SIZE
) -> RigConfig:
    if image_size not in IMAGE_SIZES:
        raise SmartxError(f"--image-size must be one of {', '.join(IMAGE_SIZES)}, got {image_size!r}")
    if not 0 <= tilt < 80:
        raise SmartxError(f"--tilt must be in [0, 80) degrees, got {tilt}")
    w, h = IMAGE_SIZES[image_size]
    return RigConfig(cameras=cameras, tilt_deg=tilt, width=w, height=h)


def backend_config(
    robot: str = BackendConfig.robot,
    renderer: str = BackendConfig.renderer,
    robot_root: str | Path | None = BackendConfig.robot_root,
) -> BackendConfig:
    """``robot_root`` falls back to ``$SMARTX_ROBOT_ROOT``."""
    from smartx.sim.pushing import check_robot

    try:
        check_robot(robot)
    except SmartxError as e:
        raise SmartxError(f"--robot: {e}") from None
    root = robot_root or os.environ.get("SMARTX_ROBOT_ROOT")
    return BackendConfig(robot=robot, renderer=renderer, robot_root=Path(root) if root else None)


def episode_config(
    *,
    strategy: str = EpisodeConfig.strategy,
    threshold: float = EpisodeConfig.threshold,
    max_steps: int = EpisodeConfig.max_steps,
    budget: int | None = EpisodeConfig.budget,
    stop_changes: int = EpisodeConfig.stop_changes,
    segmenter: str = EpisodeConfig.segmenter,
    model: str | Path | None = EpisodeConfig.model,
    runtime: str = EpisodeConfig.runtime,
    seed: int = EpisodeConfig.seed,
    backend: str = EpisodeConfig.backend,
    robot: str = BackendConfig.robot,
    robot_root: str | Path | None = BackendConfig.robot_root,
    renderer: str = BackendConfig.renderer,
    cameras: int = RigConfig.cameras,
    tilt: float = RigConfig.tilt_deg,
    image_size: str = IMAGE_SIZE,
    merge_h: float | None = EpisodeConfig.merge_h,
    fusion: str = EpisodeConfig.fusion,
    combine: str = EpisodeConfig.combine,
    open_set: bool = EpisodeConfig.open_set,
    pictures: bool = EpisodeConfig.pictures,
) -> EpisodeConfig:
    """The episode config of these option values (the CLI's names), checked first: an
    unknown strategy, segmenter or backend, a missing --model, a bad seed or --merge-h."""
    from smartx.core.checks import check_seed
    from smartx.core.plugins import available
    from smartx.decision.strategies.registry import check_strategy

    check_strategy(strategy)
    if segmenter not in ("auto", *available("segmenter")):
        raise SmartxError(
            f"unknown segmenter {segmenter!r}; available: auto, {', '.join(available('segmenter'))}"
        )
    if backend not in available("backend"):  # before any output folder is made
        raise SmartxError(f"unknown backend {backend!r}; available: {', '.join(available('backend'))}")
    check_seed(seed)
    if model is not None and not Path(model).is_file():
        raise SmartxError(f"--model {model} does not exist")
    if merge_h is not None and not 0 < merge_h < 1:  # also refuses nan and inf
        raise SmartxError(f"--merge-h must be in (0, 1) metres, got {merge_h}")
    runtime = segmenter_runtime(runtime, segmenter, model)
    return EpisodeConfig(
        strategy=strategy,
        threshold=threshold,
        max_steps=max_steps,
        budget=budget,
        segmenter=segmenter,
        model=str(model) if model else None,
        runtime=runtime,
        seed=seed,
        backend=backend,
        backend_config=backend_config(robot, renderer, robot_root),
        rig=rig_config(cameras, tilt, image_size),
        merge_h=merge_h,
        pictures=pictures,
        fusion=fusion,
        combine=combine,
        open_set=open_set,
        stop_changes=stop_changes,
    )


def segmenter_runtime(runtime: str, segmenter: str, model: str | Path | None) -> str:
    """``runtime`` with auto resolved for this segmenter and checkpoint (torch for the oracle,
    which runs no network), so a record and a sweep's keys name the runtime that ran."""
    from smartx.perception.segmentation.runtime import check_runtime, resolve

    check_runtime(runtime)
    if runtime != "auto":
        return runtime
    if segmenter == "oracle":
        return "torch"
    from smartx.perception.segmentation.registry import SHIPPED_MODEL

    return resolve(runtime, model or SHIPPED_MODEL)
