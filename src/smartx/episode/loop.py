"""The exploration loop: observe -> segment -> recognise -> uncertainty -> decide -> push.

An episode ends when the strategy stops (max uncertainty under the threshold, settled
counts, a spent budget, or the step cap); its result is the last step's counts, which
combine every look so far (``looks.combine_counts``). Everything an episode
did is recorded: config, seeds, per-step counts, pushes, uncertainty maxima, timings.
The step itself is ``explorer.Explorer``'s; this module holds the config and the loop.
"""

from __future__ import annotations

import hashlib
from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from smartx.core.errors import SmartxError
from smartx.decision.config import StrategyConfig
from smartx.sim.config import BackendConfig, RigConfig

if TYPE_CHECKING:
    from smartx.sim.scene import SceneSpec


@dataclass(frozen=True)
class EpisodeConfig:
    """One episode's settings. The stop knobs' defaults are the strategy layer's
    (``StrategyConfig``), and the CLI's options take theirs from these fields, so the CLI,
    ``Explorer``, the gym env and sweeps stop at the same point. ``to_dict()`` is the
    record's ``config`` and what sweep keys hash: its keys and values must not move."""

    strategy: str = "smart"
    threshold: float = StrategyConfig.threshold  # on the window-mean uncertainty scale of uncertainty.py
    max_steps: int = StrategyConfig.max_steps
    budget: int | None = StrategyConfig.budget  # fixed number of pushes (random baselines)
    # stop once fewer objects than this changed over the last StrategyConfig.stop_window pushes (0: off)
    stop_changes: int = StrategyConfig.stop_changes
    segmenter: str = "auto"  # auto: the shipped model with YCB objects, the oracle with proxies
    model: str | None = None  # checkpoint for the unet segmenter; None = the shipped one
    # where the unet's network runs: torch | openvino | auto (segmentation/runtime.py); the
    # CLI resolves auto before a run, so records and sweep keys name what ran
    runtime: str = "auto"
    seed: int = 0
    backend: str = "pybullet"
    backend_config: BackendConfig = BackendConfig()
    rig: RigConfig = RigConfig()
    merge_h: float | None = None  # None = recognition's default
    # how partitions become objects: v2 | paper (recognition.FUSIONS). This and ``lam`` copy
    # RecognitionConfig.fusion and UncertaintyConfig.lam (importing those loads scipy and cv2,
    # which `smartx --help` cannot afford); tests/cli/test_config.py keeps them equal.
    fusion: str = "v2"
    combine: str = (
        "median"  # the answer after each look from the looks so far: median | last | map (looks.COMBINES)
    )
    noise_seed: int | None = (
        None  # the segmenter's seed (oracle noise); None: ``seed``. Sweeps give every episode the user's seed
    )
    lam: float = 0.1  # disagreement weight (paper eq. 5)
    # count what no catalogue class explains as unknown (the calibrated rule of
    # perception.recognition.open_set); off: only what the segmenter itself calls "other"
    open_set: bool = False
    eta: float = StrategyConfig.eta  # validity weight (paper eq. 8)
    pictures: bool = True

    def __post_init__(self) -> None:
        if not 0 <= self.threshold < 100:
            raise SmartxError(
                f"--threshold must be in [0, 100) (0: never stop on uncertainty), got {self.threshold}"
            )
        if not 0 <= self.max_steps <= 200:
            raise SmartxError(f"--max-steps must be in 0..200, got {self.max_steps}")
        if self.budget is not None and self.budget < 0:
            raise SmartxError(f"--budget must be non-negative, got {self.budget}")
        if not 0 <= self.stop_changes <= 1000:
            raise SmartxError(f"--stop-changes must be in 0..1000 (0: off), got {self.stop_changes}")
        from smartx.perception.recognition.fusion import FUSIONS

        if self.fusion not in FUSIONS:
            raise SmartxError(f"unknown --fusion {self.fusion!r}; use one of {', '.join(FUSIONS)}")
        from smartx.perception.recognition.looks import COMBINES

        if self.combine not in COMBINES:
            raise SmartxError(f"unknown --combine {self.combine!r}; use one of {', '.join(COMBINES)}")
        from smartx.perception.segmentation.runtime import check_runtime

        check_runtime(self.runtime)

    @property
    def segmenter_seed(self) -> int:
        """The oracle's noise seed: with the observation's content it fixes the noise, so one
        view gives one output whichever strategy (and episode seed) produced it."""
        return self.seed if self.noise_seed is None else self.noise_seed

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        if d["runtime"] == "torch":  # what every record before the option ran: keys stay
            del d["runtime"]
        if not d["open_set"]:  # likewise
            del d["open_set"]
        d["backend_config"] = {
            k: (str(v) if isinstance(v, Path) else v) for k, v in d["backend_config"].items()
        }
        return d


def episode_seed(scene_sha: str, strategy: str, setting: str, seed: int) -> int:
    """Per-episode seed: stable for a (scene, strategy, setting, seed) and independent across them."""
    digest = hashlib.sha256(f"{scene_sha}|{strategy}|{setting}|{seed}".encode()).digest()
    return int.from_bytes(digest[:4], "little")


def run_episode(
    spec: SceneSpec,
    config: EpisodeConfig,
    out: Path | None = None,
    catalogue=None,
    segmenter=None,
    on_step: Callable[[int, dict], None] | None = None,
) -> dict[str, Any]:
    """Run one episode on ``spec``: steps until the strategy stops (or no push it chose could
    be made); returns the episode record as a dict, as ``episode.json`` holds it (and writes
    that file under ``out``). ``records.EpisodeRecord.from_dict`` types it."""
    from smartx.episode.explorer import Explorer

    with Explorer(spec, config, catalogue=catalogue, segmenter=segmenter, out=out) as explorer:
        explorer.reset()
        while True:
            record = explorer.step()
            if on_step:
                on_step(record.step, record.to_dict())
            if record.push is None:
                break
        episode = explorer.episode_record()
    if out is not None:
        from smartx.core.files import write_atomic

        write_atomic(out / "episode.json", episode.to_json())
    return episode.to_dict()
