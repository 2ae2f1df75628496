"""A compact U-Net instance segmenter, trainable from scratch on a CPU.

The input (default 384x288) is folded 2x2 into channels (pixel-unshuffle: lossless and
free, and it cuts the compute ~3x against a full-resolution first level); one
encoder-decoder then predicts, at half the input resolution (192x144 by default):

- semantic logits over 28 classes (column 0 background): class and foreground per pixel,
- a centre heatmap (one peak per object, Panoptic-DeepLab style),
- a 2-D offset from every pixel to its object's centre.

Instances come from grouping: heatmap peaks (max-pool NMS) are the centres, every
foreground pixel votes for the centre its offset points to. Masks are returned at the
view's full size. ``UNetSegmenter`` reads ``view.rgb``, and for an RGB-D model also the
view's depth and camera (the height of every pixel above the table).

Two architectures share the heads, the grouping and the checkpoint format: this
module's from-scratch U-Net (``unet-panoptic-v1``) and an EfficientNet-Lite0 encoder
with a light decoder (``lite0-panoptic-v2``, ``lite.py``).
"""

from __future__ import annotations

import copy
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any, TypeAlias, cast

import numpy as np
import torch
import torch.nn.functional as F
from torch import nn

from smartx.catalogue.classes import NUM_CLASSES, OTHER, OTHER_INDEX, class_names
from smartx.core.errors import SmartxError
from smartx.core.files import file_sha256
from smartx.perception.segmentation.base import SCORE_THRESHOLD, Instances
from smartx.sim.scene import Observation

if TYPE_CHECKING:
    from smartx.perception.segmentation.lite import LitePanoptic

Network: TypeAlias = "PanopticUNet | LitePanoptic"  # what build_model makes; both keep their ModelConfig

FORMAT_VERSION = 1
ARCHITECTURES = {"unet": "unet-panoptic-v1", "lite0": "lite0-panoptic-v2"}  # encoder -> checkpoint name
HEADS = ("full", "light")  # lite0's stride-2 tail (ModelConfig.head)
OFFSET_SCALE = 16.0  # offsets are predicted in units of 16 input pixels: keeps targets ~O(1)
MEAN = (0.485, 0.456, 0.406)
STD = (0.229, 0.224, 0.225)


MAX_INPUT_SIDE = 4096  # pixels a side: a batch of 8 such views is gigabytes a layer


@dataclass(frozen=True)
class ModelConfig:
    widths: tuple[int, ...] = (16, 32, 64, 128, 192)  # channels per level, strides stem * 1, 2, 4, 8, 16
    input_width: int = 384
    input_height: int = 288
    stem: int = 2  # pixel-unshuffle factor (unet); outputs are at input size / stem for both
    num_classes: int = NUM_CLASSES + 1  # with background; OTHER_INDEX + 1 when trained with "other"
    encoder: str = "unet"  # unet (from scratch) | lite0 (EfficientNet-Lite0)
    depth: bool = False  # a 4th input channel: height above the table
    head: str = (
        "full"  # lite0's stride-2 tail: full (3x3 convolutions) | light (depthwise-separable, lite.py)
    )

    @property
    def in_channels(self) -> int:
        return 4 if self.depth else 3

    @property
    def architecture(self) -> str:
        return ARCHITECTURES[self.encoder]

    def __post_init__(self) -> None:
        if self.encoder not in ARCHITECTURES:
            raise SmartxError(f"--encoder must be one of {', '.join(ARCHITECTURES)}, got {self.encoder!r}")
        if self.encoder == "lite0" and self.stem != 2:
            raise SmartxError("the lite0 decoder ends at stride 2: stem must be 2")
        if self.encoder == "unet" and self.depth:
            raise SmartxError("depth input is built for --encoder lite0 only")
        if self.head not in HEADS:
            raise SmartxError(f"--head must be one of {', '.join(HEADS)}, got {self.head!r}")
        if self.num_classes not in (NUM_CLASSES + 1, OTHER_INDEX + 1):
            raise SmartxError(
                f"num_classes must be {NUM_CLASSES + 1} or {OTHER_INDEX + 1}, got {self.num_classes}"
            )
        if self.head != "full" and self.encoder != "lite0":
            raise SmartxError(f"--head {self.head} is built for --encoder lite0 only")
        if not (1 <= len(self.widths) <= 8 and all(type(v) is int and 1 <= v <= 1024 for v in self.widths)):
            raise SmartxError(f"widths must be 1 to 8 channel counts in 1..1024, got {list(self.widths)}")
        if type(self.stem) is not int or not 1 <= self.stem <= 8:
            raise SmartxError(f"stem must be a whole number in 1..8, got {self.stem!r}")
        sides = (self.input_width, self.input_height)
        if not all(isinstance(v, int) and 32 <= v <= MAX_INPUT_SIDE for v in sides):
            raise SmartxError(f"input size {sides[0]}x{sides[1]}: each side must be in 32..{MAX_INPUT_SIDE}")
        f = 32 if self.encoder == "lite0" else self.stem * 2 ** (len(self.widths) - 1)
        if self.input_width % f or self.input_height % f:
            raise SmartxError(f"input size {self.input_width}x{self.input_height} must be divisible by {f}")


@dataclass(frozen=True)
class PostConfig:
    """Grouping settings (inference only; not part of the weights)."""

    score_threshold: float = SCORE_THRESHOLD
    center_threshold: float = 0.15  # minimal heatmap peak to become a centre
    nms_kernel: int = 5  # max-pool window for peak finding, output pixels
    top_k: int = 60
    fg_threshold: float = 0.5  # pixel is foreground when P(background) < 0.5
    min_area: int = 6  # output pixels; smaller groups are noise
    # score = peak * conf ("product") or its square root ("geometric"); conf is the
    # instance's top class probability among the foreground classes.
    score_mode: str = "geometric"
    max_vote_distance: float | None = (
        12.0  # output pixels; votes landing farther from every centre stay unassigned
    )
    # Squared output pixels added to a pixel's vote distance to a centre, times (1 - the
    # pixel's probability of that centre's class): a thin object's pixels beside a big
    # one keep to their own centre where the offsets blur across the edge. 0: the votes
    # alone (class-agnostic). How 144 was chosen: docs/experiments/segmenter.md.
    class_penalty: float = 144.0

    def __post_init__(self) -> None:
        if self.score_mode not in ("product", "geometric"):
            raise SmartxError(f"score_mode must be product or geometric, got {self.score_mode!r}")
        if not self.class_penalty >= 0:
            raise SmartxError(f"class_penalty must be 0 or more, got {self.class_penalty}")


def _block(cin: int, cout: int) -> nn.Sequential:
    return nn.Sequential(
        nn.Conv2d(cin, cout, 3, padding=1, bias=False),
        nn.BatchNorm2d(cout),
        nn.ReLU(inplace=True),
        nn.Conv2d(cout, cout, 3, padding=1, bias=False),
        nn.BatchNorm2d(cout),
        nn.ReLU(inplace=True),
    )


class PanopticUNet(nn.Module):
    """U-Net encoder-decoder with a semantic head and a centre + offset head."""

    def __init__(self, config: ModelConfig = ModelConfig()):
        super().__init__()
        w = config.widths
        self.config = config
        self.enc = nn.ModuleList(
            [_block(3 * config.stem**2, w[0])] + [_block(w[i - 1], w[i]) for i in range(1, len(w))]
        )
        self.dec = nn.ModuleList([_block(w[i + 1] + w[i], w[i]) for i in range(len(w) - 1)])
        hidden = 32
        self.sem_head = nn.Sequential(
            nn.Conv2d(w[0], hidden, 3, padding=1),
            nn.ReLU(inplace=True),
            nn.Conv2d(hidden, config.num_classes, 1),
        )
        self.inst_head = nn.Sequential(
            nn.Conv2d(w[0], hidden, 3, padding=1), nn.ReLU(inplace=True), nn.Conv2d(hidden, 3, 1)
        )
        # Heatmap starts at sigmoid(-4) ~ 0.02 everywhere (CenterNet's prior): no false peaks.
        last = cast(nn.Conv2d, self.inst_head[-1])
        assert last.bias is not None
        with torch.no_grad():
            last.weight.normal_(std=1e-3)
            last.bias.copy_(torch.tensor([-4.0, 0.0, 0.0]))

    def forward(self, x: torch.Tensor) -> dict[str, torch.Tensor]:
        if self.config.stem > 1:
            # pixel_unshuffle returns NCHW; keep channels_last or every conv takes a slow path
            x = F.pixel_unshuffle(x, self.config.stem).contiguous(memory_format=torch.channels_last)
        skips = []
        for i, block in enumerate(self.enc):
            if i:
                x = F.max_pool2d(x, 2)
            x = block(x)
            skips.append(x)
        for i in range(len(self.dec) - 1, -1, -1):
            x = F.interpolate(x, size=skips[i].shape[-2:], mode="bilinear", align_corners=False)
            x = self.dec[i](torch.cat([x, skips[i]], dim=1))
        inst = self.inst_head(x)
        return {"semantic": self.sem_head(x), "center": inst[:, :1], "offset": inst[:, 1:]}


def build_model(config: ModelConfig) -> Network:
    """The network a config describes (randomly initialised)."""
    if config.encoder == "lite0":
        from smartx.perception.segmentation.lite import LitePanoptic

        return LitePanoptic(config)
    return PanopticUNet(config)


def fuse_for_inference(model: Network) -> Network:
    """Fold every BatchNorm into the convolution before it (eval only): same outputs,
    about a fifth less forward time on a CPU."""
    from torch.nn.utils.fusion import fuse_conv_bn_eval

    model.eval()
    if not isinstance(model, PanopticUNet):
        from smartx.perception.segmentation.lite import fuse_lite

        return fuse_lite(model)
    for blocks in (model.enc, model.dec):
        for i, seq in enumerate(blocks):
            layers = list(cast(nn.Sequential, seq))  # _block makes Sequentials
            fused = []
            j = 0
            while j < len(layers):
                conv, bn = layers[j], layers[j + 1] if j + 1 < len(layers) else None
                if isinstance(conv, nn.Conv2d) and isinstance(bn, nn.BatchNorm2d):
                    fused.append(fuse_conv_bn_eval(conv, bn))
                    j += 2
                else:
                    fused.append(layers[j])
                    j += 1
            blocks[i] = nn.Sequential(*fused)
    return model


def count_parameters(model: nn.Module) -> int:
    return sum(p.numel() for p in model.parameters())


def normalise(rgb: torch.Tensor, height: torch.Tensor | None = None) -> torch.Tensor:
    """uint8 (B, 3, H, W) or float in [0, 1] -> the network's input normalisation; with
    ``height`` (B, 1, H, W, already in the height channel's units) appended as channel 4."""
    if rgb.dtype == torch.uint8:
        rgb = rgb.float() / 255.0
    mean = torch.tensor(MEAN, dtype=rgb.dtype, device=rgb.device).view(1, 3, 1, 1)
    std = torch.tensor(STD, dtype=rgb.dtype, device=rgb.device).view(1, 3, 1, 1)
    x = (rgb - mean) / std
    return x if height is None else torch.cat([x, height.to(x.dtype)], dim=1)


# ---------------------------------------------------------------- checkpoints


def make_checkpoint(
    model: Network, metadata: dict[str, Any], extra: dict[str, Any] | None = None
) -> dict[str, Any]:
    c = model.config
    ckpt = {
        "format_version": FORMAT_VERSION,
        "architecture": c.architecture,
        "hyper_params": {
            "widths": list(c.widths),
            "stem": c.stem,
            "offset_scale": OFFSET_SCALE,
            "mean": MEAN,
            "std": STD,
            "encoder": c.encoder,
            "depth": c.depth,
            "head": c.head,
        },
        "class_names": checkpoint_class_names(c.num_classes > OTHER_INDEX),
        "input_size": [c.input_width, c.input_height],
        "state_dict": {k: v.detach().cpu() for k, v in model.state_dict().items()},
        "metadata": metadata,
    }
    if extra:
        ckpt.update(extra)
    return ckpt


def checkpoint_class_names(other: bool) -> list[str]:
    """A checkpoint's classes: background, the catalogue's, and ``other`` if trained with it."""
    return ["background", *class_names(), *([OTHER] if other else [])]


def save_checkpoint(ckpt: dict[str, Any], path: str | Path) -> None:
    """Atomic write: an interrupted save never leaves a truncated checkpoint."""
    import io

    from smartx.core.files import write_atomic

    buf = io.BytesIO()
    torch.save(ckpt, buf)
    write_atomic(path, buf.getvalue())


def read_checkpoint(path: str | Path) -> dict[str, Any]:
    from smartx.core.safe_io import regular_file

    path = regular_file(path, "checkpoint")  # a FIFO would block torch.load
    import pickle
    import re
    import warnings

    from torch.torch_version import TorchVersion

    try:
        # Data only: unpickling may build tensors and plain containers, never call code.
        # TorchVersion (a str) is allowed because every checkpoint's metadata records it.
        with torch.serialization.safe_globals([TorchVersion]), warnings.catch_warnings():
            warnings.simplefilter(
                "ignore", UserWarning
            )  # torch's note on a foreign pickle: we refuse it anyway
            ckpt = torch.load(path, map_location="cpu", weights_only=True)
    except pickle.UnpicklingError as e:
        found = re.search(r"GLOBAL ([\w.]+)", str(e))  # what the file asked to import or call
        if found:
            raise SmartxError(
                f"checkpoint {path} holds code or objects other than tensors and plain data ({found.group(1)}); smartx loads checkpoints as data only and refuses it"
            ) from None
        raise SmartxError(f"checkpoint {path} is not a readable torch file (UnpicklingError)") from None
    except Exception as e:  # torch raises many types for a corrupt or foreign file
        raise SmartxError(f"checkpoint {path} is not a readable torch file ({type(e).__name__})") from None
    if not isinstance(ckpt, dict) or "format_version" not in ckpt:
        raise SmartxError(f"checkpoint {path} is not a smartx segmenter checkpoint (no format_version)")
    if ckpt["format_version"] != FORMAT_VERSION:
        raise SmartxError(
            f"checkpoint {path} has format version {ckpt['format_version']}; this smartx reads version {FORMAT_VERSION}"
        )
    if ckpt.get("architecture") not in ARCHITECTURES.values():
        raise SmartxError(
            f"checkpoint {path} is architecture {ckpt.get('architecture')!r}; this smartx builds {' or '.join(map(repr, ARCHITECTURES.values()))}"
        )
    names = ckpt.get("class_names", [])
    if not isinstance(names, list) or not all(isinstance(n, str) for n in names):
        raise SmartxError(
            f"checkpoint {path}: class_names must be a list of names, got {type(names).__name__}"
        )
    expected = checkpoint_class_names(len(names) == OTHER_INDEX + 1)
    if len(names) != len(expected):
        raise SmartxError(
            f"checkpoint {path} has {len(names)} classes; the catalogue has {NUM_CLASSES + 1} (with background; {OTHER_INDEX + 1} with {OTHER!r})"
        )
    if names != expected:
        raise SmartxError(
            f"checkpoint {path} was trained on other class names (first difference: {next(a for a, b in zip(names, expected) if a != b)!r})"
        )
    for key in ("metadata", "hyper_params"):  # read with .get() everywhere: a list would crash it
        if not isinstance(ckpt.get(key, {}), dict):
            raise SmartxError(f"checkpoint {path}: {key} is {type(ckpt[key]).__name__}, not a dictionary")
    size = ckpt.get("input_size", (384, 288))
    if not (isinstance(size, (list, tuple)) and len(size) == 2 and all(type(v) is int for v in size)):
        raise SmartxError(f"checkpoint {path}: input_size must be [width, height] in pixels, got {size!r}")
    if not all(32 <= v <= MAX_INPUT_SIDE for v in size):
        raise SmartxError(
            f"checkpoint {path}: input_size {size[0]}x{size[1]}: each side must be in 32..{MAX_INPUT_SIDE}"
        )
    return ckpt


def model_from_checkpoint(ckpt: dict[str, Any], source: str = "checkpoint") -> Network:
    hp = ckpt.get("hyper_params", {})
    w, h = ckpt.get("input_size", (384, 288))
    try:
        encoder = {v: k for k, v in ARCHITECTURES.items()}[ckpt["architecture"]]
        config = ModelConfig(
            widths=tuple(hp["widths"]),
            input_width=int(w),
            input_height=int(h),
            stem=int(hp["stem"]),
            encoder=encoder,
            depth=bool(hp.get("depth", False)),
            head=str(hp.get("head", "full")),
            num_classes=len(ckpt.get("class_names", ())) or NUM_CLASSES + 1,
        )
    except (KeyError, TypeError, ValueError) as e:
        raise SmartxError(f"{source}: malformed hyper-parameters ({type(e).__name__}: {e})") from None
    except SmartxError as e:
        raise SmartxError(f"{source}: {e}") from None
    model = build_model(config)
    try:
        model.load_state_dict(ckpt["state_dict"])
    except (RuntimeError, KeyError, TypeError, AttributeError) as e:
        raise SmartxError(
            f"{source}: weights do not fit the architecture ({(str(e).splitlines() or [''])[0]})"
        ) from None
    return model


def load_model(path: str | Path) -> tuple[Network, dict[str, Any]]:
    ckpt = read_checkpoint(path)
    return model_from_checkpoint(ckpt, str(path)), ckpt


# ---------------------------------------------------------------- post-processing


def group_instances(
    sem_prob: torch.Tensor, center: torch.Tensor, offset: torch.Tensor, post: PostConfig = PostConfig()
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """One image's outputs (C, h, w), (1, h, w) heatmap in [0, 1], (2, h, w) offsets in pixels
    -> instance id map (h, w) int32 (-1 none), per-instance centre peak (N,), class vectors (N, C).

    NumPy, single-threaded: these arrays are small, and torch's per-op threading costs
    more than the work on a busy CPU."""
    import cv2

    sem = np.ascontiguousarray(sem_prob.detach().cpu().numpy(), dtype=np.float32)
    cen = np.ascontiguousarray(center.detach().cpu().numpy()[0], dtype=np.float32)
    off = offset.detach().cpu().numpy()
    C, h, w = sem.shape
    ids = np.full((h, w), -1, np.int32)
    fg = sem[0] < post.fg_threshold
    pooled = cv2.dilate(cen, np.ones((post.nms_kernel, post.nms_kernel), np.uint8))  # max filter
    ys, xs = np.nonzero((cen == pooled) & (cen > post.center_threshold))
    values = cen[ys, xs]
    if len(values) > post.top_k:
        top = np.argsort(-values, kind="stable")[: post.top_k]
        ys, xs, values = ys[top], xs[top], values[top]
    if len(values) == 0 or not fg.any():
        return ids, np.zeros(0, np.float32), np.zeros((0, C), np.float32)
    py, px = np.nonzero(fg)
    vy = py + off[1, py, px]
    vx = px + off[0, py, px]
    pixel_probs = sem[:, py, px]  # (C, pixels)
    # Each foreground pixel joins the centre its offset vote lands closest to, a centre of
    # a class the pixel doubts being farther by up to class_penalty (squared pixels).
    d2 = (vy[:, None] - ys[None].astype(np.float32)) ** 2 + (vx[:, None] - xs[None].astype(np.float32)) ** 2
    cost = d2
    if post.class_penalty:
        centre_class = sem[1:, ys, xs].argmax(0) + 1  # the semantic head's class at each peak
        cost = d2 + np.float32(post.class_penalty) * (1.0 - pixel_probs[centre_class].T)
    owner = np.argmin(cost, axis=1)
    if post.max_vote_distance is not None:
        near = d2[np.arange(len(owner)), owner] <= post.max_vote_distance**2
        py, px, owner, pixel_probs = py[near], px[near], owner[near], pixel_probs[:, near]
    n = len(values)
    counts = np.bincount(owner, minlength=n)
    onehot = np.zeros((len(owner), n), np.float32)
    onehot[np.arange(len(owner)), owner] = 1.0
    sums = onehot.T @ pixel_probs.T  # (n, C) summed class probabilities
    keep = counts >= post.min_area
    remap = np.full(n, -1, np.int32)
    remap[keep] = np.arange(int(keep.sum()), dtype=np.int32)
    ids[py, px] = remap[owner]
    probs = sums[keep] / np.maximum(counts[keep, None], 1)
    return ids, values[keep].astype(np.float32), probs.astype(np.float32)


def head_activations(out: dict[str, Any]) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """The heads' raw outputs (tensors or arrays, batch first) -> class probabilities, centre
    heatmap in [0, 1] and offsets in output pixels, what the grouping reads."""
    sem, cen, off = (torch.as_tensor(out[k]).float() for k in ("semantic", "center", "offset"))
    # NCHW: the numpy views of the grouping need no copy
    return torch.softmax(sem, 1).contiguous().cpu(), torch.sigmoid(cen).cpu(), (off * OFFSET_SCALE).cpu()


def instances_from_outputs(
    sem_prob: torch.Tensor,
    center: torch.Tensor,
    offset: torch.Tensor,
    out_hw: tuple[int, int],
    post: PostConfig = PostConfig(),
) -> Instances:
    """Group at network resolution, then return masks and foreground probabilities at ``out_hw``."""
    ids, peaks, probs = group_instances(sem_prob, center, offset, post)
    H, W = out_hw
    h, w = ids.shape
    n = len(peaks)
    if n == 0:
        return Instances.empty(H, W)
    probs = probs / probs.sum(1, keepdims=True)
    conf = probs[:, 1:].max(1) / np.clip(probs[:, 1:].sum(1), 1e-6, None)
    scores = peaks.clip(0, 1) * conf
    if post.score_mode == "geometric":
        scores = np.sqrt(scores)
    scores = scores.astype(np.float32)
    # No mask NMS: every pixel belongs to one instance of the id map, so masks never overlap.
    kept_ids = np.nonzero(scores >= post.score_threshold)[0]
    if len(kept_ids) == 0:
        return Instances.empty(H, W)
    import cv2

    big_ids = cv2.resize(ids, (W, H), interpolation=cv2.INTER_NEAREST)
    fg_full = cv2.resize(
        (1.0 - sem_prob[0].detach().cpu().numpy()).astype(np.float32), (W, H), interpolation=cv2.INTER_LINEAR
    )
    masks = np.zeros((len(kept_ids), H, W), bool)
    fg = np.zeros((len(kept_ids), H, W), np.float32)
    boxes = np.zeros((len(kept_ids), 4), np.int32)
    from scipy.ndimage import find_objects

    low_boxes = find_objects(ids + 1)  # one pass over the id map: each id's bounding slices
    sx, sy = W / w, H / h
    for j, k in enumerate(kept_ids):
        # Compare only inside the low-resolution box scaled up (plus a pixel of rounding).
        rows, cols = low_boxes[k]  # every kept id has pixels (min_area)
        bx0, by0, bx1, by1 = cols.start, rows.start, cols.stop, rows.stop
        X0, Y0 = max(0, int(bx0 * sx) - 1), max(0, int(by0 * sy) - 1)
        X1, Y1 = min(W, int(np.ceil(bx1 * sx)) + 1), min(H, int(np.ceil(by1 * sy)) + 1)
        m = big_ids[Y0:Y1, X0:X1] == k
        ys, xs = np.nonzero(m.any(1))[0], np.nonzero(m.any(0))[0]
        if len(ys) == 0:
            continue
        x0, y0, x1, y1 = X0 + xs[0], Y0 + ys[0], X0 + xs[-1] + 1, Y0 + ys[-1] + 1
        masks[j, Y0:Y1, X0:X1] = m
        boxes[j] = (x0, y0, x1, y1)
        fg[j, y0:y1, x0:x1] = fg_full[y0:y1, x0:x1]
    out = Instances(masks, probs[kept_ids], scores[kept_ids], boxes, fg)
    nonempty = boxes[:, 2] > boxes[:, 0]
    # Indexing copies ~20 MB of full-size arrays: only when an instance vanished upsampling.
    return out if nonempty.all() else out.select(np.nonzero(nonempty)[0])


# ---------------------------------------------------------------- the segmenter


class UNetSegmenter:
    """The trained network behind the Segmenter protocol; reads only ``view.rgb``."""

    name = "unet"
    uses_ground_truth = False

    def __init__(
        self,
        checkpoint: str | Path,
        device: str = "cpu",
        score_threshold: float = SCORE_THRESHOLD,
        input_size: tuple[int, int] | None = None,
        class_penalty: float | None = None,
        runtime: str = "auto",
        ir: str | Path | None = None,
    ):
        """``input_size`` (width, height): resize views to this instead of the size the
        checkpoint was trained at (the network is fully convolutional; thin objects gain
        from a larger one, at a cost in time). ``runtime``: torch, openvino or auto
        (``runtime.py``); ``ir``: an OpenVINO IR of this checkpoint to run, gates or not."""
        from smartx.perception.segmentation.runtime import read_ir_info, resolve

        if device.startswith("cuda") and not torch.cuda.is_available():
            raise SmartxError("--device cuda asked for, but torch sees no CUDA device")
        self.runtime = resolve(runtime, checkpoint, device) if ir is None else "openvino"
        model, ckpt = load_model(checkpoint)
        if input_size is not None:
            model.config = replace(
                model.config, input_width=int(input_size[0]), input_height=int(input_size[1])
            )
        self.parameters = count_parameters(model)
        post = PostConfig(score_threshold=float(score_threshold))
        if class_penalty is not None:
            post = replace(post, class_penalty=float(class_penalty))
        torch_path = self.runtime == "torch"
        fused = fuse_for_inference(model)
        self._setup(fused, ckpt, str(checkpoint), device, post, for_inference=torch_path)
        if not torch_path:
            from smartx.perception.segmentation.runtime import OpenVinoNetwork, usable_ir

            if ir is not None and input_size is not None:
                raise SmartxError(f"OpenVINO IR {ir} runs at the size it was calibrated at: no --input-size")
            # an IR is calibrated at its size: another input size converts the checkpoint
            info = read_ir_info(ir) if ir is not None else None if input_size else usable_ir(checkpoint)
            if info is not None and info.checkpoint_sha256 != file_sha256(checkpoint):
                raise SmartxError(f"OpenVINO IR {ir} was exported from another checkpoint than {checkpoint}")
            self.model = (  # the torch network goes: only the compiled one is kept
                OpenVinoNetwork.from_ir(info, fused.config)
                if info is not None
                else OpenVinoNetwork.from_network(fused, fused.config, str(checkpoint))
            )
            self.autocast, self.input_dtype = False, torch.float32

    @classmethod
    def from_model(
        cls,
        model: Network,
        ckpt: dict[str, Any],
        device: str = "cpu",
        score_threshold: float = SCORE_THRESHOLD,
    ) -> UNetSegmenter:
        """Wrap a network in memory (validation during training) without a file."""
        self = cls.__new__(cls)
        self.parameters, self.runtime = count_parameters(model), "torch"
        self._setup(
            model, ckpt, "(in memory)", device, PostConfig(score_threshold=float(score_threshold))
        )  # unfused: training goes on with it
        return self

    def _setup(
        self,
        model: Network,
        ckpt: dict[str, Any],
        source: str,
        device: str,
        post: PostConfig,
        for_inference: bool = False,
    ) -> None:
        from smartx.core.host import one_blas_thread

        one_blas_thread()  # its spinning pool would slow every forward after a grouping
        self.checkpoint = source
        self.model, self.ckpt = model, ckpt
        self.device = torch.device(device)
        self.model.to(self.device).eval()
        self.model.to(memory_format=torch.channels_last)  # pyright: ignore[reportCallIssue]  (torch's overloads omit it)
        self.post = post
        # bf16 on a CPU with native bf16 (AVX512-BF16/AMX) halves the forward time.
        self.autocast = self.device.type == "cuda" or _cpu_has_bf16()
        self.input_dtype = torch.float32
        if (
            for_inference
            and self.device.type == "cpu"
            and model.config.encoder == "lite0"
            and torch.backends.mkldnn.is_available()
        ):
            from smartx.perception.segmentation.lite import LitePanoptic, pointwise_kernels

            # The same numbers as autocast (every convolution in bf16) with each activation
            # inside its convolution's kernel: a third less forward time. A oneDNN build
            # without these kernels (another CPU architecture) keeps the plain network.
            dtype = torch.bfloat16 if self.autocast else torch.float32
            fast = pointwise_kernels(cast(LitePanoptic, copy.deepcopy(self.model)), dtype)  # lite0's network
            try:
                with torch.inference_mode():
                    fast(
                        torch.zeros(1, model.config.in_channels, 64, 64, dtype=dtype).contiguous(
                            memory_format=torch.channels_last
                        )
                    )
            except (RuntimeError, NotImplementedError):
                pass
            else:
                self.model, self.autocast, self.input_dtype = fast, False, dtype

    @property
    def precision(self) -> str:
        """fp32 or bf16; "int8+fp32" for an INT8 IR (its other layers in fp32)."""
        if self.runtime == "openvino":
            return "int8+fp32" if getattr(self.model, "precision", "") == "int8" else "fp32"
        return "bf16" if self.autocast or self.input_dtype == torch.bfloat16 else "fp32"

    @property
    def input_size(self) -> tuple[int, int]:
        return (self.model.config.input_width, self.model.config.input_height)

    @property
    def segments_while_rendering(self) -> bool:
        """On a CPU a view's instances are the same to the bit segmented alone (``predict``
        runs one view at a time; a GPU batches them), and OpenVINO's inference is one call
        without the GIL. torch's is not: each operation waits for the GIL while pybullet
        renders, so overlapping gains nothing (docs/experiments/runtime.md)."""
        return self.device.type == "cpu" and self.runtime == "openvino"

    def _check(self, rgb: np.ndarray, name: str) -> None:
        if not isinstance(rgb, np.ndarray) or rgb.ndim != 3 or rgb.shape[2] != 3:
            raise SmartxError(
                f"view {name}: rgb must be an (H, W, 3) array, got shape {getattr(rgb, 'shape', None)}"
            )
        if rgb.dtype != np.uint8:
            raise SmartxError(f"view {name}: rgb must be uint8, got {rgb.dtype}")
        if rgb.shape[0] < 16 or rgb.shape[1] < 16:
            raise SmartxError(f"view {name}: rgb of {rgb.shape[1]}x{rgb.shape[0]} is too small")

    @property
    def uses_depth(self) -> bool:
        return self.model.config.depth

    def network_inputs(
        self, rgbs: list[np.ndarray], names: list[str] | None = None, heights: list[np.ndarray] | None = None
    ) -> torch.Tensor:
        """The views as the network's input batch (B, C, H, W), checked, resized and normalised."""
        import cv2

        names = names or [str(i) for i in range(len(rgbs))]
        for rgb, n in zip(rgbs, names):
            self._check(rgb, n)
        if self.uses_depth and (heights is None or len(heights) != len(rgbs)):
            raise SmartxError(f"{self.checkpoint} is an RGB-D model: every view needs its depth")
        w, h = self.input_size
        batch = np.stack([cv2.resize(r, (w, h), interpolation=cv2.INTER_AREA) for r in rgbs])
        height = None
        if self.uses_depth:
            assert heights is not None  # checked above
            height = torch.from_numpy(
                np.stack([cv2.resize(z, (w, h), interpolation=cv2.INTER_AREA) for z in heights])
            )[:, None].to(self.device)
        x = normalise(torch.from_numpy(batch).permute(0, 3, 1, 2).to(self.device), height)
        return x.to(self.input_dtype).contiguous(memory_format=torch.channels_last)

    def observation_inputs(self, observation: Observation) -> torch.Tensor:
        views = observation.views
        heights = [view_height(v) for v in views] if self.uses_depth else None
        return self.network_inputs([v.rgb for v in views], [v.name for v in views], heights)

    @torch.inference_mode()
    def predict(
        self, rgbs: list[np.ndarray], names: list[str] | None = None, heights: list[np.ndarray] | None = None
    ) -> list[Instances]:
        """Instances of each view; an RGB-D model also needs each view's ``heights``
        (``lite.height_channel`` at the view's size)."""
        if not rgbs:
            return []
        x = self.network_inputs(rgbs, names, heights)
        # On a CPU one view at a time: one view's activations stay in the caches, five
        # views' spill out of them. The same outputs to the bit, and faster
        # (docs/experiments/2026-12-segmenter-rounds.md, "One view at a time").
        outputs = []  # (semantic, centre, offset) of each view
        for batch in x.split(1) if self.device.type == "cpu" else (x,):
            with torch.autocast(self.device.type, dtype=torch.bfloat16, enabled=self.autocast):
                out = self.model(batch)
            outputs += zip(*head_activations(out))
        return [
            instances_from_outputs(sem, cen, off, rgb.shape[:2], self.post)
            for (sem, cen, off), rgb in zip(outputs, rgbs)
        ]

    def segment(self, observation: Observation) -> list[Instances]:
        views = observation.views
        heights = [view_height(v) for v in views] if self.uses_depth else None
        return self.predict([v.rgb for v in views], [v.name for v in views], heights)

    def describe(self) -> dict:
        meta = self.ckpt.get("metadata", {})
        return {
            "name": self.name,
            "uses_ground_truth": False,
            "description": (
                "EfficientNet-Lite0 encoder, " if self.model.config.encoder == "lite0" else "U-Net "
            )
            + ("on RGB-D, " if self.uses_depth else "")
            + "with semantic, centre and offset heads (Panoptic-DeepLab grouping)",
            "checkpoint": self.checkpoint,
            "architecture": self.ckpt["architecture"],
            "format_version": self.ckpt["format_version"],
            "input_size": list(self.input_size),
            "parameters": self.parameters,
            "score_threshold": self.post.score_threshold,
            "class_penalty": self.post.class_penalty,
            "other_class": self.model.config.num_classes > OTHER_INDEX,  # it says unknown
            "device": str(self.device),
            "runtime": self.runtime,
            "precision": self.precision,
            "trained": {k: meta[k] for k in ("epochs", "train_seconds", "seed", "train_data") if k in meta},
        }


def view_height(view) -> np.ndarray:
    """The height channel of a view, from its depth and camera only."""
    from smartx.perception.segmentation.lite import height_channel

    i = view.intrinsics
    return height_channel(view.depth, i.fx, i.fy, i.cx, i.cy, view.T_world_cam)


def _cpu_has_bf16() -> bool:
    from smartx.core.host import bf16

    return bf16()


def default_checkpoint() -> Path:
    from smartx.perception.segmentation.registry import SHIPPED_MODEL

    return SHIPPED_MODEL


def set_threads(threads: int | None, what: str = "threads") -> None:
    """torch's intra-op threads for this process (None: leave torch's choice)."""
    if threads is None:
        return
    if int(threads) < 1:
        raise SmartxError(f"{what} must be at least 1, got {threads}")
    torch.set_num_threads(int(threads))


def create(
    checkpoint: str | Path | None = None,
    device: str = "cpu",
    score_threshold: float = SCORE_THRESHOLD,
    threads: int | None = None,
    input_size: tuple[int, int] | None = None,
    class_penalty: float | None = None,
    runtime: str = "auto",
    **options: Any,
) -> UNetSegmenter:
    """Entry point ``smartx.segmenters: unet``; without a checkpoint, the shipped model.

    ``threads`` sets torch's intra-op threads for the process: on a CPU shared with other
    busy processes one thread is several times faster than two (no spinning at barriers).
    """
    if options:
        raise SmartxError(
            f"unknown unet segmenter option(s): {', '.join(sorted(options))} (known: checkpoint, device, score_threshold, threads, input_size, class_penalty, runtime)"
        )
    set_threads(threads)
    return UNetSegmenter(
        checkpoint or default_checkpoint(),
        device=device,
        score_threshold=score_threshold,
        input_size=input_size,
        class_penalty=class_penalty,
        runtime=runtime,
    )


__all__ = [
    "ModelConfig",
    "PostConfig",
    "PanopticUNet",
    "UNetSegmenter",
    "create",
    "load_model",
    "save_checkpoint",
    "make_checkpoint",
]
