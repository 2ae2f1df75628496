"""``train-seg``'s settings: one frozen record, light to import (the CLI reads its defaults)."""

from __future__ import annotations

import re
from dataclasses import dataclass, replace

from smartx.core.errors import SmartxError


@dataclass(frozen=True)
class TrainConfig:
    epochs: int = 30
    minutes: float | None = None  # wall-clock budget; the schedule stretches to fit it
    batch_size: int = 8
    lr: float = 3e-3
    weight_decay: float = 1e-4
    warmup: float = 0.04  # fraction of the run
    seed: int = 0
    device: str = "cpu"
    input_width: int = 384
    input_height: int = 288
    stem: int = 2
    widths: tuple[int, ...] = (16, 32, 64, 128, 192)
    encoder: str = "unet"  # unet | lite0 (model.ARCHITECTURES)
    depth: bool = False  # RGB-D input (lite0 only)
    # random | imagenet (lite0 only: the packaged ImageNet weights) | shipped (the shipped
    # segmenter) or a smartx checkpoint's path: a fine-tune from its weights, the semantic head
    # grown by "other" when the data has it
    init: str = "random"
    depth_noise_mm: float = 0.0  # augmentation: max Gaussian noise on the height channel
    class_balance: float = 0.0  # power of the class weights (class_weights); 0 is off
    offset_balance: float = (
        0.0  # power of the per-instance offset weights (TargetConfig.offset_balance); 0 is off
    )
    crop: tuple[int, int] | None = None  # (width, height): train on random windows of the input-size views
    centre: str = "mass"  # where an instance's centre is (TargetConfig.centre): mass | inside
    head: str = "full"  # lite0's stride-2 tail (ModelConfig.head)
    teacher: str | None = None  # a lite0 checkpoint to distil into this head (module doc)
    center_weight: float = 1.0
    offset_weight: float = 1.0
    val_every: int = 1  # epochs
    # cap per validation pass (the final one uses all); train-seg's default, which every
    # committed recipe overrides (--val-images 40)
    val_images: int | None = 50
    log_every: int = 20  # steps

    def __post_init__(self) -> None:
        if not re.fullmatch(r"cpu|cuda(:\d{1,2})?", self.device):
            raise SmartxError(f"--device must be cpu, cuda or cuda:N, got {self.device!r}")
        from smartx.perception.segmentation.model import MAX_INPUT_SIDE

        if not (32 <= self.input_width <= MAX_INPUT_SIDE and 32 <= self.input_height <= MAX_INPUT_SIDE):
            raise SmartxError(
                f"--input-size {self.input_width}x{self.input_height}: each side must be in 32..{MAX_INPUT_SIDE}"
            )
        if self.epochs < 1:
            raise SmartxError(f"--epochs must be at least 1, got {self.epochs}")
        if self.minutes is not None and self.minutes <= 0:
            raise SmartxError(f"--minutes must be positive, got {self.minutes}")
        if self.batch_size < 1:
            raise SmartxError(f"--batch-size must be at least 1, got {self.batch_size}")
        if not self.lr > 0:
            raise SmartxError(f"--lr must be positive, got {self.lr}")
        if not self.depth_noise_mm >= 0:
            raise SmartxError(f"--depth-noise-mm must be 0 or more, got {self.depth_noise_mm}")
        if not 0 <= self.class_balance <= 1:
            raise SmartxError(f"--class-balance must be in [0, 1], got {self.class_balance}")
        if not 0 <= self.offset_balance <= 1:
            raise SmartxError(f"--offset-balance must be in [0, 1], got {self.offset_balance}")
        from smartx.training.dataset import CENTRES

        if self.centre not in CENTRES:
            raise SmartxError(f"--centre must be {' or '.join(CENTRES)}, got {self.centre!r}")
        if self.depth_noise_mm and not self.depth:
            raise SmartxError("--depth-noise-mm needs --depth (the noise goes on the height channel)")
        if not self.init:
            raise SmartxError("--init must be random, imagenet or a checkpoint's path")
        if self.init == "imagenet" and self.encoder != "lite0":
            raise SmartxError(
                "--init imagenet needs --encoder lite0 (ImageNet weights exist for that encoder only)"
            )
        if self.teacher is not None and self.encoder != "lite0":
            raise SmartxError(
                "--teacher needs --encoder lite0 (the student is the teacher below its stride-2 tail)"
            )
        if self.teacher is not None and self.init != "random":
            raise SmartxError("--teacher gives the student its weights: leave --init at random")
        if self.crop is not None:
            cw, ch = self.crop
            if not (0 < cw <= self.input_width and 0 < ch <= self.input_height):
                raise SmartxError(
                    f"--crop {cw}x{ch} must fit inside --input-size {self.input_width}x{self.input_height}"
                )
            try:  # the network's own size rule (divisible by its total stride)
                replace(self.model_config(), input_width=cw, input_height=ch)
            except SmartxError as e:
                raise SmartxError(f"--crop: {e}") from None

    def model_config(self):
        from smartx.perception.segmentation.model import ModelConfig

        return ModelConfig(
            self.widths,
            self.input_width,
            self.input_height,
            self.stem,
            encoder=self.encoder,
            depth=self.depth,
            head=self.head,
        )
