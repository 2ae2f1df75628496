"""Training the segmenter: the U-Net from scratch, or the EfficientNet-Lite0 model from
ImageNet weights (``init="imagenet"``), on RGB or RGB-D.

Seeded end to end; AdamW with a one-cycle schedule (linear warm-up, cosine decay) over
the epoch count or the ``minutes`` budget, whichever ends first; bf16 autocast and
channels_last (on CPUs with native bf16 this halves the step time). Every epoch writes
``checkpoint.pt`` atomically (weights + optimiser, for ``resume``) and, when a
validation set is given, keeps the best validation AP50 as ``best.pt``, always judged on
the first ``val_images`` views so epochs compare like with like (the last validation also
scores them all). Losses and validation scores go to ``log.jsonl`` and ``loss.png``.
Ctrl-C (or SIGTERM) saves a usable checkpoint before it stops, and ``resume`` goes on at
the next batch of the interrupted epoch: every batch is trained on once, as in an
uninterrupted run.

With a ``teacher`` (a trained lite0 checkpoint) the run distils it into a network of
another stride-2 tail (``head="light"``): the student starts as the teacher everywhere
below that tail, which stays frozen, and only the tail learns, from the teacher's outputs
on the same views (``distillation_losses``) plus half the usual losses on the labels.
"""

from __future__ import annotations

import json
import math
import platform
import time
from dataclasses import asdict, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any, cast

import numpy as np

from smartx.catalogue.classes import OTHER
from smartx.core.errors import SmartxError
from smartx.core.files import append_line, heal_tail, write_figure
from smartx.core.safe_io import read_json_lines
from smartx.training.config import TrainConfig

if TYPE_CHECKING:
    from smartx.perception.segmentation.lite import LitePanoptic

CHECKPOINT = "checkpoint.pt"
BEST = "best.pt"
LOG = "log.jsonl"


def schedule(progress: float, lr: float, warmup: float) -> float:
    """One-cycle: linear warm-up to ``lr`` then cosine down to 2% of it."""
    if progress < warmup:
        return lr * (0.05 + 0.95 * progress / warmup)
    t = min(1.0, (progress - warmup) / max(1e-9, 1 - warmup))
    return lr * (0.02 + 0.98 * 0.5 * (1 + math.cos(math.pi * t)))


def class_weights(pixel_counts: np.ndarray, power: float, cap: float = 3.0) -> np.ndarray:
    """Median-frequency balancing (SegNet) softened by ``power`` and capped at ``cap``x either
    way: the spoon, spatula and marker cover few pixels and are what the model misses most.
    Index 0 (background) and classes absent from the data keep weight 1."""
    weights = np.ones(len(pixel_counts), np.float32)
    fg = pixel_counts[1:].astype(np.float64)
    present = fg > 0
    if power > 0 and present.any():
        ratio = np.median(fg[present]) / np.where(present, fg, 1.0)
        weights[1:] = np.where(present, np.clip(ratio**power, 1 / cap, cap), 1.0)
    return weights


def losses(
    out: dict[str, Any], batch: dict[str, Any], config: TrainConfig, semantic_weights: Any = None
) -> dict[str, Any]:
    """Weighted CE (semantic), focal loss (centre heatmap), L1 (offsets); in fp32 whatever autocast did.
    ``semantic_weights`` (classes + 1,) scales each pixel's CE by its class (class_weights)."""
    import torch.nn.functional as F

    from smartx.training.dataset import IGNORE

    ce = F.cross_entropy(out["semantic"].float(), batch["semantic"], ignore_index=IGNORE, reduction="none")
    w = batch["weight"]
    if semantic_weights is not None:  # IGNORE pixels already weigh 0; clamp only keeps the index valid
        w = w * semantic_weights[batch["semantic"].clamp(max=len(semantic_weights) - 1)]
    sem = (ce * w).sum() / w.sum().clamp(min=1)
    center = center_focal_loss(out["center"].float(), batch["center"], batch["center_weight"])
    ow = batch["offset_weight"]
    offset = ((out["offset"].float() - batch["offset"]).abs() * ow).sum() / (2 * ow.sum()).clamp(min=1)
    total = sem + config.center_weight * center + config.offset_weight * offset
    return {"loss": total, "semantic": sem, "center": center, "offset": offset}


KD_CENTER_WEIGHT = 5.0  # the heatmap's distillation term is small beside the others'
KD_LABEL_WEIGHT = 0.5  # the usual losses on the labels, beside the teacher's


def distillation_losses(out: dict[str, Any], teacher: dict[str, Any]) -> dict[str, Any]:
    """How far a student's outputs are from its teacher's: KL of the class distributions,
    BCE to the teacher's heatmap (its peaks weigh up to 21x), L1 to its offsets where it
    sees foreground."""
    import torch
    import torch.nn.functional as F

    t_logp = F.log_softmax(teacher["semantic"].float(), 1)
    t_p = t_logp.exp()
    kl = (t_p * (t_logp - F.log_softmax(out["semantic"].float(), 1))).sum(1).mean()
    t_c = torch.sigmoid(teacher["center"].float())
    center = (
        F.binary_cross_entropy_with_logits(out["center"].float(), t_c, reduction="none") * (1 + 20 * t_c)
    ).mean()
    fg = 1 - t_p[:, :1]
    offset = ((out["offset"].float() - teacher["offset"].float()).abs() * fg).sum() / (2 * fg.sum()).clamp(
        min=1
    )
    return {"kd_semantic": kl, "kd_center": center, "kd_offset": offset}


def center_focal_loss(logits, target, weight):
    """CenterNet's penalty-reduced focal loss: learns sparse peaks far faster than MSE."""
    import torch
    import torch.nn.functional as F

    p = torch.sigmoid(logits).clamp(1e-4, 1 - 1e-4)
    pos = (target >= 1.0).float()
    pos_loss = -F.logsigmoid(logits) * (1 - p) ** 2 * pos
    neg_loss = -F.logsigmoid(-logits) * p**2 * (1 - target) ** 4 * (1 - pos)
    return ((pos_loss + neg_loss) * weight).sum() / pos.sum().clamp(min=1)


def _collate(samples: list[dict[str, Any]]) -> dict[str, Any]:
    import torch

    return {k: torch.stack([s[k] for s in samples]) for k in samples[0]}


def _batches(dataset, order: np.ndarray, batch_size: int):
    for s in range(
        0, len(order) - batch_size + 1, batch_size
    ):  # drop the ragged last batch: BN dislikes tiny ones
        yield _collate([dataset[int(i)] for i in order[s : s + batch_size]])


STEP_KEYS = ("loss", "semantic", "offset", "center")  # what every step row of the log holds


def _numbers(row: dict[str, Any], *keys: str) -> bool:
    """The row has these keys, all numbers: a damaged row is left out of the plot."""
    return all(isinstance(row.get(k), (int, float)) and not isinstance(row.get(k), bool) for k in keys)


def _plot(log_path: Path, png: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = [row for _, row in read_json_lines(log_path, "training log")]
    steps = [r for r in rows if r.get("kind") == "step" and _numbers(r, "step", *STEP_KEYS)]
    vals = [r for r in rows if r.get("kind") == "epoch" and _numbers(r, "step", "val_ap50")]
    fig, ax = plt.subplots(figsize=(7, 4))
    if steps:
        x = [r["step"] for r in steps]
        for key in ("loss", "semantic", "offset"):
            ax.plot(x, [r[key] for r in steps], label=key)
        weight = [r["center_weight"] if _numbers(r, "center_weight") else 1 for r in steps]
        ax.plot(x, [r["center"] * w for r, w in zip(steps, weight)], label="centre (weighted)")
        if "kd_semantic" in steps[-1]:  # a distilling run (--teacher): how far from the teacher
            ax.plot(
                x,
                [r["kd_semantic"] if _numbers(r, "kd_semantic") else float("nan") for r in steps],
                "--",
                label="semantic KL to the teacher",
            )
        ax.legend(loc="upper left")  # a run shorter than one log interval has no step rows
    ax.set_yscale("log")
    ax.set_xlabel("step")
    ax.set_ylabel("training loss")
    if vals:
        ax2 = ax.twinx()
        ax2.plot([r["step"] for r in vals], [r["val_ap50"] for r in vals], "ko-", label="val AP50")
        ax2.set_ylim(0, 1)
        ax2.set_ylabel("validation mask AP50")
        ax2.legend(loc="upper right")
    fig.tight_layout()
    write_figure(png, fig, dpi=100)


def train(
    data: str | Path | list[str | Path],
    out: str | Path,
    val: str | Path | None = None,
    config: TrainConfig | None = None,
    resume: bool = False,
    progress: bool = True,
) -> Path:
    """Train on the COCO dataset(s) ``data``; returns the checkpoint to ship (best.pt with a
    validation set, else checkpoint.pt)."""
    import torch

    config = TrainConfig() if config is None else config

    from smartx.perception.segmentation.model import (
        build_model,
        save_checkpoint,
    )
    from smartx.training.dataset import AugmentConfig, SegDataset, TargetConfig

    out = Path(out)
    ckpt_path, best_path, log_path = out / CHECKPOINT, out / BEST, out / LOG
    teacher_ckpt = _check_inputs(config, ckpt_path, val, resume)
    init_ckpt = _init_checkpoint(config) if config.init not in INITS else None

    from smartx.core.host import one_blas_thread

    one_blas_thread()  # numpy work between steps would leave BLAS threads spinning beside torch's
    torch.manual_seed(config.seed)
    model_config = config.model_config()  # bad encoder/depth combinations fail before loading data
    weights = None
    if config.init == "imagenet" and not resume:
        from smartx.perception.segmentation.lite import imagenet_weights_path

        weights = imagenet_weights_path()
    target = TargetConfig(
        config.input_width,
        config.input_height,
        stride=config.stem,
        offset_balance=config.offset_balance,
        centre=config.centre,
    )
    train_set = SegDataset(
        data,
        target,
        AugmentConfig(height_noise_mm=config.depth_noise_mm),
        seed=config.seed,
        progress=progress,
        depth=config.depth,
        crop=config.crop,
        other=init_ckpt is not None and init_ckpt.get("class_names", [])[-1:] == [OTHER],
    )
    if len(train_set) < config.batch_size:
        raise SmartxError(f"{data} has {len(train_set)} images, fewer than one batch of {config.batch_size}")
    device = torch.device(config.device)
    model_config = replace(model_config, num_classes=train_set.num_classes)
    model = build_model(model_config)
    if weights is not None:
        cast("LitePanoptic", model).load_imagenet(weights)  # --init imagenet is lite0's only
    if init_ckpt is not None and not resume:
        load_init(model, init_ckpt, config.init)
    teacher = None
    if teacher_ckpt is not None:
        assert config.teacher is not None  # the teacher's checkpoint was read from it
        teacher = (
            _teacher(teacher_ckpt, config.teacher, model).to(device).to(memory_format=torch.channels_last)
        )
    model = model.to(device)
    model = model.to(memory_format=torch.channels_last)  # pyright: ignore[reportCallIssue]  (torch's overloads omit it)
    opt = torch.optim.AdamW(
        [p for p in model.parameters() if p.requires_grad], lr=config.lr, weight_decay=config.weight_decay
    )
    use_bf16 = device.type == "cuda" or _native_bf16()
    semantic_weights = None
    if config.class_balance:
        semantic_weights = torch.from_numpy(
            class_weights(train_set.class_pixel_counts(), config.class_balance)
        ).to(device)

    state = {
        "epoch": 0,
        "step": 0,
        "batch": 0,
        "elapsed": 0.0,
        "best_ap50": -1.0,
    }  # batch: done in this epoch
    if resume:
        state.update(_restored_state(ckpt_path, model, opt, config))
        heal_tail(log_path)  # a run killed mid-line: the next row must not join its fragment
    steps_per_epoch = len(train_set) // config.batch_size
    run = _Run(
        state=state,
        model=model,
        opt=opt,
        meta_base=_run_metadata(config, data, val, train_set, model, use_bf16, teacher_ckpt, init_ckpt),
        out=out,
        val=val,
        device=config.device,
        total_steps=config.epochs * steps_per_epoch,
        budget=config.minutes * 60 if config.minutes else None,
    )
    if semantic_weights is not None:  # the log says which loss each step ran under
        run.log(
            {
                "kind": "class_weights",
                "step": state["step"],
                "power": config.class_balance,
                "weights": [round(float(v), 3) for v in semantic_weights],
            }
        )
    bar = None
    if progress:
        from smartx.training.dataset import _progress

        bar = _progress()
        run.task = bar.add_task("training", total=1000, completed=int(1000 * min(1.0, run.progress())))
        bar.start()
    interrupted = False
    last_plot = run.tick = time.perf_counter()
    try:
        while state["epoch"] < config.epochs and run.progress() < 1.0:
            sums, n = _train_epoch(run, train_set, teacher, config, device, use_bf16, semantic_weights, bar)
            state["epoch"] += 1
            state["batch"] = 0
            row = {
                "kind": "epoch",
                "epoch": state["epoch"],
                "step": state["step"],
                "elapsed": round(state["elapsed"], 1),
                **{k: v / max(1, n) for k, v in sums.items()},
            }
            last = state["epoch"] >= config.epochs or run.progress() >= 1.0
            if val is not None and (state["epoch"] % config.val_every == 0 or last):
                chosen_by = _validate_epoch(run.validate, config, last, row)
                if chosen_by > state["best_ap50"]:
                    state["best_ap50"] = chosen_by
                    save_checkpoint(_weights_only(run.checkpoint("best")), best_path)
            run.log(row)
            save_checkpoint(run.checkpoint("epoch"), ckpt_path)
            if last or time.perf_counter() - last_plot > 60:  # matplotlib costs ~1 s a plot
                _plot(log_path, out / "loss.png")
                last_plot = time.perf_counter()
    except KeyboardInterrupt:
        interrupted = True
        save_checkpoint(run.checkpoint("interrupted"), ckpt_path)
        run.log(
            {
                "kind": "interrupted",
                "epoch": state["epoch"],
                "step": state["step"],
                "elapsed": round(state["elapsed"], 1),
            }
        )
    finally:
        if bar:
            bar.stop()
    if interrupted:
        raise KeyboardInterrupt(f"training interrupted; checkpoint saved to {ckpt_path} (--resume continues)")
    return best_path if best_path.exists() else ckpt_path


class _Run:
    """One training run's moving parts: the counters a checkpoint saves (``state``), the model
    and optimiser they belong to, the log, and how far the schedule has got."""

    def __init__(self, *, state, model, opt, meta_base, out, val, device, total_steps, budget) -> None:
        self.state, self.model, self.opt, self.meta_base = state, model, opt, meta_base
        self.out, self.val, self.device = out, val, device
        self.total_steps, self.budget = total_steps, budget
        self.tick = 0.0  # wall clock at the last step: data loading and validation count too
        self.task: Any = None  # the progress bar's task

    def checkpoint(self, kind: str) -> dict[str, Any]:
        from smartx.perception.segmentation.model import make_checkpoint

        meta = {
            **self.meta_base,
            "epochs": self.state["epoch"],
            "steps": self.state["step"],
            "train_seconds": round(self.state["elapsed"], 1),
            "saved": kind,
        }
        return make_checkpoint(
            self.model, meta, {"optimizer": self.opt.state_dict(), "train_state": dict(self.state)}
        )

    def log(self, row: dict[str, Any]) -> None:
        self.out.mkdir(parents=True, exist_ok=True)
        append_line(self.out / LOG, json.dumps(row))

    def progress(self) -> float:
        """The schedule's position in [0, 1]: steps done, or the time budget spent, whichever is further."""
        p = self.state["step"] / max(1, self.total_steps)
        if self.budget:
            p = max(p, self.state["elapsed"] / self.budget)
        return p

    def validate(self, max_images: int | None) -> dict[str, Any] | None:
        if self.val is None:
            return None
        from smartx.perception.segmentation.model import UNetSegmenter
        from smartx.training.eval_seg import evaluate_segmenter

        seg = UNetSegmenter.from_model(self.model, self.checkpoint("validation"), device=self.device)
        try:
            return evaluate_segmenter(seg, self.val, max_images=max_images)
        finally:
            self.model.train()


def _train_epoch(
    run: _Run, train_set, teacher, config: TrainConfig, device, use_bf16: bool, semantic_weights, bar
) -> tuple[dict[str, float], int]:
    """The batches of one epoch not trained on yet; returns the summed losses and the batch count."""
    state, model, opt = run.state, run.model, run.opt
    train_set.set_epoch(state["epoch"])
    order = np.random.default_rng(np.random.SeedSequence([config.seed, state["epoch"]])).permutation(
        len(train_set)
    )
    _set_train_mode(model, teacher)
    sums: dict[str, float] = {}
    n = 0
    # An interrupted epoch goes on where it stopped: no batch is seen twice or skipped.
    done = int(state.get("batch", 0)) * config.batch_size
    for batch in _batches(train_set, order[done:], config.batch_size):
        lr = schedule(run.progress(), config.lr, config.warmup)
        for g in opt.param_groups:
            g["lr"] = lr
        parts = _train_batch(model, teacher, opt, batch, config, device, use_bf16, semantic_weights)
        state["step"] += 1
        state["batch"] = state.get("batch", 0) + 1
        now = time.perf_counter()
        state["elapsed"] += now - run.tick
        run.tick = now
        values = {k: float(v.detach()) for k, v in parts.items()}
        if not math.isfinite(values["loss"]):
            raise SmartxError(
                f"training diverged at step {state['step']} (loss {values['loss']}); lower --lr"
            )
        for k, v in values.items():
            sums[k] = sums.get(k, 0.0) + v
        n += 1
        if state["step"] % config.log_every == 0:
            run.log(
                {
                    "kind": "step",
                    "step": state["step"],
                    "epoch": state["epoch"],
                    "lr": lr,
                    "elapsed": round(state["elapsed"], 1),
                    "center_weight": config.center_weight,
                    **values,
                }
            )
        if bar:
            bar.update(
                run.task,
                completed=int(1000 * min(1.0, run.progress())),
                description=f"training e{state['epoch']} loss {values['loss']:.3f}",
            )
        if run.progress() >= 1.0:
            break
    return sums, n


INITS = ("random", "imagenet")  # --init's names; "shipped" is the shipped segmenter, anything else a path


def _init_checkpoint(config: TrainConfig) -> dict[str, Any]:
    """``--init PATH``: the checkpoint to start from, read (as data) and checked before the
    data loads: the same encoder, depth input and head as this run."""
    from smartx.perception.segmentation.model import read_checkpoint
    from smartx.perception.segmentation.registry import SHIPPED_MODEL

    try:
        ckpt = read_checkpoint(SHIPPED_MODEL if config.init == "shipped" else config.init)
    except SmartxError as e:
        raise SmartxError(f"--init: {e}") from None
    hp = ckpt.get("hyper_params", {})
    made = (hp.get("encoder", "unet"), bool(hp.get("depth", False)), hp.get("head", "full"))
    if made != (config.encoder, config.depth, config.head):
        raise SmartxError(
            f"--init {config.init} is encoder {made[0]}, depth {made[1]}, head {made[2]}; this run is {config.encoder}, {config.depth}, {config.head}"
        )
    return ckpt


def load_init(model, ckpt: dict[str, Any], source: str) -> None:
    """Start ``model`` from a checkpoint's weights. Where the model has one class more (the
    data has "other" and the checkpoint does not), the semantic head's new row starts as the
    mean of the catalogue classes' rows: a generic object the training then tells apart."""
    import torch

    own = model.state_dict()
    weights = dict(ckpt["state_dict"])
    for key, tensor in weights.items():
        want = own.get(key)
        if want is not None and tensor.shape != want.shape:
            if tensor.shape[1:] != want.shape[1:] or want.shape[0] != tensor.shape[0] + 1:
                raise SmartxError(
                    f"--init {source}: {key} is {tuple(tensor.shape)}, this model's {tuple(want.shape)}"
                )
            weights[key] = torch.cat([tensor, tensor[1:].mean(0, keepdim=True)])
    try:
        model.load_state_dict(weights)
    except (RuntimeError, KeyError) as e:
        raise SmartxError(
            f"--init {source}: weights do not fit this model ({str(e).splitlines()[0]})"
        ) from None


def _check_inputs(config: TrainConfig, ckpt_path: Path, val: str | Path | None, resume: bool) -> Any:
    """Refuse what would fail later (the device, the output folder, the validation set, the
    teacher) before any data is loaded; returns the teacher's checkpoint, or None."""
    import torch

    from smartx.perception.segmentation.model import read_checkpoint
    from smartx.training.dataset import load_coco

    if config.device.startswith("cuda") and not torch.cuda.is_available():
        raise SmartxError("--device cuda asked for, but torch sees no CUDA device")
    if not resume and ckpt_path.exists():
        raise SmartxError(f"{ckpt_path} exists; pass --resume to continue it or choose another --out")
    if resume and not ckpt_path.exists():
        raise SmartxError(f"--resume: no {ckpt_path} to continue")
    if val is not None:
        load_coco(val)  # fail now, not after the first epoch
    if config.teacher is None:
        return None
    try:  # a bad teacher fails now, not after loading the data
        teacher_ckpt = read_checkpoint(config.teacher)
    except SmartxError as e:
        raise SmartxError(f"--teacher: {e}") from None
    hp = teacher_ckpt.get("hyper_params", {})
    if (hp.get("encoder", "unet"), bool(hp.get("depth", False))) != (config.encoder, config.depth):
        raise SmartxError(
            f"--teacher {config.teacher} is encoder {hp.get('encoder', 'unet')} with depth {hp.get('depth', False)}; the student is {config.encoder} with depth {config.depth}"
        )
    return teacher_ckpt


def _restored_state(ckpt_path: Path, model, opt, config: TrainConfig) -> dict[str, Any]:
    """``--resume``: load the run's own checkpoint.pt into ``model`` and ``opt`` after checking
    it was made with the same network and seed; returns its training state (epoch, step...)."""
    from smartx.perception.segmentation.model import read_checkpoint

    old = read_checkpoint(ckpt_path)  # data only: a crafted checkpoint.pt runs nothing
    if not isinstance(old.get("optimizer"), dict) or not isinstance(old.get("train_state"), dict):
        raise SmartxError(
            f"--resume: {ckpt_path} has no optimiser state (a shipped best.pt?); resume needs the run's own checkpoint.pt"
        )
    made = old.get("metadata", {}).get("config", {})
    if (made.get("encoder", "unet"), made.get("depth", False)) != (config.encoder, config.depth):
        raise SmartxError(
            f"--resume: {ckpt_path} is encoder {made.get('encoder', 'unet')} with depth {made.get('depth', False)}; pass the same --encoder and --depth"
        )
    if (made.get("head", "full"), made.get("teacher") is None) != (config.head, config.teacher is None):
        raise SmartxError(
            f"--resume: {ckpt_path} is head {made.get('head', 'full')} with teacher {made.get('teacher')}; pass the same --head and --teacher"
        )
    try:
        model.load_state_dict(old["state_dict"])
        opt.load_state_dict(old["optimizer"])
    except (KeyError, RuntimeError, ValueError) as e:
        raise SmartxError(
            f"--resume: {ckpt_path} does not fit this model and optimiser ({str(e).splitlines()[0]})"
        ) from None
    if made.get("seed") != config.seed or made.get("batch_size") != config.batch_size:
        raise SmartxError(
            f"--resume: {ckpt_path} was trained with seed {made.get('seed')} and batch size {made.get('batch_size')}; pass the same"
        )
    return old["train_state"]


def _run_metadata(
    config: TrainConfig, data, val, train_set, model, use_bf16: bool, teacher_ckpt: Any, init_ckpt: Any = None
) -> dict[str, Any]:
    """What every checkpoint of the run records about how it was made."""
    import torch

    from smartx.perception.segmentation.model import count_parameters
    from smartx.training.dataset import load_coco

    folders = list(data) if isinstance(data, (list, tuple)) else [data]
    infos = [load_coco(d)[0].get("info", {}) for d in folders]
    meta = {
        "config": {**asdict(config), "widths": list(config.widths)},
        "seed": config.seed,
        "train_data": [str(Path(d)) for d in folders],
        "train_images": len(train_set),
        "train_info": infos,
        "val_data": str(Path(val)) if val is not None else None,
        "parameters": count_parameters(model),
        "torch": torch.__version__,
        "host": platform.machine(),
        "bf16": use_bf16,
    }
    if teacher_ckpt is not None:  # the student's training time and steps are the teacher's plus its own
        meta["teacher"] = {
            k: teacher_ckpt.get("metadata", {}).get(k) for k in ("steps", "train_seconds", "train_data")
        }
    if init_ckpt is not None:  # a fine-tune: where its weights began
        meta["init"] = {
            k: init_ckpt.get("metadata", {}).get(k) for k in ("steps", "train_seconds", "train_data")
        } | {"class_names": len(init_ckpt.get("class_names", []))}
    return meta


def _set_train_mode(model, teacher) -> None:
    model.train()
    if teacher is not None:  # only the tail learns: the rest keeps the teacher's norms
        model.eval()
        for m in model.tail_modules():
            m.train()


def _train_batch(
    model, teacher, opt, batch: dict[str, Any], config: TrainConfig, device, use_bf16: bool, semantic_weights
) -> dict[str, Any]:
    """One optimiser step on ``batch``; returns its losses (tensors, ``loss`` the one stepped on)."""
    import torch

    from smartx.perception.segmentation.model import normalise

    batch = {k: v.to(device) for k, v in batch.items()}
    x = normalise(batch["image"], batch.get("height")).contiguous(memory_format=torch.channels_last)
    with torch.autocast(device.type, dtype=torch.bfloat16, enabled=use_bf16):
        if teacher is None:
            outputs = model(x)
        else:
            with torch.no_grad():
                z = model.features(x)  # the teacher's own, frozen
                taught = teacher.tail(z)
            outputs = model.tail(z)
    parts = losses(outputs, batch, config, semantic_weights)
    if teacher is not None:
        kd = distillation_losses(outputs, taught)
        total = (
            kd["kd_semantic"]
            + KD_CENTER_WEIGHT * kd["kd_center"]
            + kd["kd_offset"]
            + KD_LABEL_WEIGHT * parts["loss"]
        )
        parts = {**parts, **kd, "loss": total}
    opt.zero_grad(set_to_none=True)
    parts["loss"].backward()
    torch.nn.utils.clip_grad_norm_(model.parameters(), 5.0)
    opt.step()
    return parts


def _validate_epoch(validate, config: TrainConfig, last: bool, row: dict[str, Any]) -> float:
    """Score the epoch on the validation set into ``row``; returns the AP50 best.pt is chosen
    by, always on the first ``val_images`` views so epochs compare like with like."""
    t0 = time.perf_counter()
    res = validate(None if last else config.val_images)
    row.update(
        {
            "val_ap50": res["ap50"],
            "val_ap": res["ap"],
            "val_count_f1": res["count_f1"],
            "val_images": res["images"],
            "val_seconds": round(time.perf_counter() - t0, 1),
        }
    )
    chosen_by = res["ap50"]
    if last and config.val_images is not None and res["images"] > config.val_images:
        # best.pt is chosen on the views every earlier epoch was scored on
        chosen_by = validate(config.val_images)["ap50"]
        row["val_ap50_selection"] = chosen_by
    return chosen_by


def _teacher(ckpt: dict[str, Any], path: str, student) -> Any:
    """The teacher's network (eval, frozen); ``student`` gets its weights below the
    stride-2 tail, frozen too."""
    from smartx.perception.segmentation.model import model_from_checkpoint

    teacher = model_from_checkpoint(ckpt, f"--teacher {path}")  # train() checked its encoder and depth
    tail = set(student.tail_modules())
    prefixes = tuple(f"{name}." for name, m in student.named_modules() if m in tail)
    below = {k: v for k, v in teacher.state_dict().items() if not k.startswith(prefixes)}
    missing, unexpected = student.load_state_dict(below, strict=False)
    wrong = sorted(unexpected) + [k for k in missing if not k.startswith(prefixes)]
    if wrong:
        raise SmartxError(f"--teacher {path}: its weights do not fit the student below the tail ({wrong[0]})")
    for name, p in student.named_parameters():
        p.requires_grad_(name.startswith(prefixes))
    return teacher.eval().requires_grad_(False)


def _weights_only(ckpt: dict[str, Any]) -> dict[str, Any]:
    """A shippable checkpoint: without optimiser state it is a third of the size."""
    return {k: v for k, v in ckpt.items() if k not in ("optimizer", "train_state")}


def _native_bf16() -> bool:
    from smartx.perception.segmentation.model import _cpu_has_bf16

    return _cpu_has_bf16()
