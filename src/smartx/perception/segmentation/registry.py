"""Choosing a segmenter by name; ``auto`` is the shipped model with YCB objects."""

from __future__ import annotations

from pathlib import Path

from smartx.catalogue.classes import ASSETS, Catalogue
from smartx.core.errors import SmartxError
from smartx.core.plugins import available, load

SHIPPED_MODEL = ASSETS / "models" / "segmenter.pt"  # see assets/models/MODEL_CARD.md
PACKAGED_MODELS = {"shipped": SHIPPED_MODEL}  # --model NAME (a file of that name wins)


class Explained:
    """A segmenter picked by ``auto``; its description says why, so every output does."""

    def __init__(self, inner, why: str) -> None:
        self.inner, self.why = inner, why
        self.name, self.uses_ground_truth = inner.name, inner.uses_ground_truth
        self.segments_while_rendering = getattr(inner, "segments_while_rendering", False)

    def segment(self, observation):
        return self.inner.segment(observation)

    def describe(self) -> dict:
        return {**self.inner.describe(), "chosen_by": self.why}


def checkpoint_for(name: str, catalogue: Catalogue, model: str | Path | None = None) -> Path | None:
    """The checkpoint ``open_segmenter`` would load for these arguments; None: the oracle."""
    if name == "oracle" or (
        name == "auto" and (catalogue.object_set != "ycb" or (model is None and not SHIPPED_MODEL.exists()))
    ):
        return None
    return Path(model) if model else SHIPPED_MODEL


def open_segmenter(
    name: str, catalogue: Catalogue, model: str | Path | None = None, seed: int = 0, runtime: str = "auto"
):
    """The segmenter ``name``. ``auto`` picks the shipped model for the YCB set and the
    oracle for proxies: the model was trained on YCB meshes and knows nothing else.
    ``runtime`` (runtime.py) is the unet's; the oracle runs no network and ignores it."""
    if name == "auto":
        checkpoint = checkpoint_for(name, catalogue, model)
        if checkpoint is not None:
            return Explained(
                load("segmenter", "unet")(checkpoint=checkpoint, runtime=runtime),
                "auto: YCB objects -> trained model",
            )
        why = (
            "proxy objects, which the trained model has never seen"
            if catalogue.object_set != "ycb"
            else f"no model at {SHIPPED_MODEL}"
        )
        return Explained(load("segmenter", "oracle")(seed=seed), f"auto: {why} -> oracle")
    if name not in available("segmenter"):
        raise SmartxError(f"unknown segmenter {name!r}; available: auto, {', '.join(available('segmenter'))}")
    factory = load("segmenter", name)
    if name == "oracle":
        return factory(seed=seed)
    if name == "unet":
        return factory(checkpoint=checkpoint_for(name, catalogue, model), runtime=runtime)
    if runtime == "openvino":  # another package's segmenter takes checkpoint= only; auto: its own
        raise SmartxError(f"--runtime {runtime} is the unet segmenter's; {name!r} chooses its own")
    return factory(checkpoint=checkpoint_for(name, catalogue, model))
