"""``smartx/PushExplore-v0``: push a clutter until recognition is sure, as a gymnasium env.

Each episode is one ``explorer.Explorer`` episode. ``reset(seed=..., options={"scene":
PATH_OR_SPEC} or {"level": "easy" | "normal" | "hard" | "challenging"})`` loads a scene
file or generates a clutter of that level (seeded by the env's generator).

Observations (``obs_mode``), each a flat ``Dict`` of fixed-shape arrays (what RL libraries
take, SB3's ``MultiInputPolicy`` included):

- ``"maps"`` (default): ``height`` (metres) and ``uncertainty`` on the top-down grid, each
  cell the maximum of a block of the 500x750 2 mm grid (``map_shape``, default 50x75: 2 cm).
- ``"rgbd"``: ``{camera}_rgb`` uint8 HxWx3 and ``{camera}_depth`` float32 metres (0: no
  reading), resized to ``view_shape`` (default 120x160).
- ``"state"``: ``state``, a float32 vector: this look's count of each catalogue class
  (``STATE_CLASSES`` order), then pushes made, refused pushes in a row, the peak and the
  integral (m^2) of the uncertainty map.

Actions: ``actions`` (start, angle, distance, stop). Rewards: ``"f1"`` the change in count F1
against the clutter the episode started with, or ``"uncertainty"`` the fall of the
uncertainty map's integral (m^2 x scale), less ``push_cost`` per push made. A refused push
changes nothing and masks its start region; as many refusals in a row as an episode tries
truncate, as do ``config.max_steps`` pushes.

``info`` holds numbers only (``INFO_KEYS``), so vector envs can stack it; ground truth is
there for scoring only (``f1``, ``true_objects``). ``full_info=True`` adds the Python objects
a strategy decides from (``perception``, ``pushes``, ``blocked``, ``counts``) and the step's
``record`` and ``ground_truth``: for one env, not a vector of them.
"""

from __future__ import annotations

import copy
from dataclasses import replace
from pathlib import Path
from typing import Any

import cv2
import gymnasium as gym
import numpy as np
from gymnasium import spaces

from smartx.core.errors import SmartxError
from smartx.decision.actions import SIZE, push_of
from smartx.decision.observations import H_MAX, H_MIN, U_MAX, maps_of, observation_of
from smartx.decision.propose import MAX_PUSH_RETRIES, disc
from smartx.episode.loop import EpisodeConfig
from smartx.sim.generate import LEVELS
from smartx.sim.scene import SceneSpec

REWARDS = ("f1", "uncertainty")
OBS_MODES = ("maps", "rgbd", "state")
MAP_SHAPE = (50, 75)  # 2 cm cells: 10x10 blocks of the 2 mm grid
VIEW_SHAPE = (120, 160)  # a quarter of the 640x480 views, per side
INFO_KEYS = (
    "f1",
    "true_objects",
    "objects_recognised",
    "objects_lost",
    "pushes_made",
    "pushed",
    "refused",
    "max_uncertainty",
)
STATE_EXTRA = ("pushes_made", "refused", "max_uncertainty", "uncertainty_integral")
STATE_HIGH = 1000.0  # above any entry: pushes <= 200, peak <= U_MAX, integral <= U_MAX x 1.5 m^2


def state_classes() -> tuple[str, ...]:
    """The class order of the ``state`` vector's counts."""
    from smartx.catalogue.classes import classes

    return tuple(c.name for c in classes())


class PushExploreEnv(gym.Env):
    metadata = {"render_modes": ["rgb_array"], "render_fps": 2}

    def __init__(
        self,
        scene: str | Path | SceneSpec | None = None,
        level: str = "easy",
        config: EpisodeConfig | None = None,
        objects: str = "ycb",
        ycb_root: str | Path | None = None,
        reward: str = "f1",
        push_cost: float = 0.0,
        obs_mode: str = "maps",
        map_shape: tuple[int, int] = MAP_SHAPE,
        view_shape: tuple[int, int] = VIEW_SHAPE,
        full_info: bool = False,
        render_mode: str | None = None,
    ) -> None:
        from smartx.catalogue.classes import resolve_catalogue
        from smartx.perception.segmentation.registry import open_segmenter
        from smartx.sim.camera import CameraRig, TopDownGrid

        if reward not in REWARDS:
            raise SmartxError(f"unknown reward {reward!r}; use one of {', '.join(REWARDS)}")
        if level not in LEVELS:
            raise SmartxError(f"unknown level {level!r}; use one of {', '.join(LEVELS)}")
        if obs_mode not in OBS_MODES:
            raise SmartxError(f"unknown obs_mode {obs_mode!r}; use one of {', '.join(OBS_MODES)}")
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise SmartxError(f"unknown render_mode {render_mode!r}; use rgb_array")
        self.grid = TopDownGrid()
        rows, cols = self.grid.shape
        map_shape, view_shape = _shape(map_shape, "map_shape"), _shape(view_shape, "view_shape")
        if rows % map_shape[0] or cols % map_shape[1]:
            raise SmartxError(f"map_shape {map_shape} must divide the {rows}x{cols} grid")
        self.config = replace(config or EpisodeConfig(), pictures=False)
        self.catalogue = resolve_catalogue(ycb_root, objects)
        # One segmenter for every episode: its (oracle) noise is seeded by the config and
        # the view's content, so it needs no reseeding per episode.
        self.segmenter = open_segmenter(
            self.config.segmenter,
            self.catalogue,
            model=self.config.model,
            seed=self.config.segmenter_seed,
            runtime=self.config.runtime,
        )
        self.default_scene, self.level = scene, level
        self.reward_kind, self.push_cost = reward, float(push_cost)
        self.obs_mode, self.map_shape, self.view_shape = obs_mode, map_shape, view_shape
        self.full_info, self.render_mode = full_info, render_mode
        self._far = self.config.rig.far
        self._classes = state_classes()
        self.observation_space = spaces.Dict(self._spaces(CameraRig.build(self.config.rig).cameras))
        self.action_space = spaces.Box(-1.0, 1.0, (SIZE,), np.float32)
        self.explorer = None
        self._generator_scene = None  # a simulator kept for generating clutters by level
        self._last_push, self._pushed = None, False

    def _spaces(self, cameras) -> dict[str, spaces.Space]:
        if self.obs_mode == "maps":
            return {
                "height": spaces.Box(H_MIN, H_MAX, self.map_shape, np.float32),
                "uncertainty": spaces.Box(0.0, U_MAX, self.map_shape, np.float32),
            }
        if self.obs_mode == "rgbd":
            out: dict[str, spaces.Space] = {}
            for cam in cameras:
                out[f"{cam.name}_rgb"] = spaces.Box(0, 255, (*self.view_shape, 3), np.uint8)
                out[f"{cam.name}_depth"] = spaces.Box(0.0, self._far, self.view_shape, np.float32)
            return out
        n = len(self._classes) + len(STATE_EXTRA)
        return {"state": spaces.Box(0.0, STATE_HIGH, (n,), np.float32)}

    # ---- gymnasium API ---------------------------------------------------------------

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        from smartx.episode.explorer import Explorer

        super().reset(seed=seed)
        spec = self._scene(options or {})
        episode_seed = int(self.np_random.integers(2**31))
        if self.explorer is not None:
            self.explorer.close()
        config = replace(self.config, seed=episode_seed, noise_seed=self.config.segmenter_seed)
        self.explorer = Explorer(spec, config, catalogue=self.catalogue, segmenter=self.segmenter)
        self._look = self.explorer.reset()
        self._f1 = self._score(self._look)
        self._blocked, self._refused = np.zeros(self.grid.shape, bool), 0
        self._last_push, self._pushed = None, False
        return self._observation(self._look), self._info(self._look, None)

    def step(self, action):
        if self.explorer is None:
            raise SmartxError("step() before reset()")
        push = push_of(action, self.grid)
        record = self.explorer.step(push)
        before, f1_before = self._look, self._f1
        terminated = push is None
        self._last_push, self._pushed = push, record.push is not None
        if record.push is not None:
            self._look = self.explorer.observe()
            self._f1 = self._score(self._look)
            self._blocked, self._refused = np.zeros(self.grid.shape, bool), 0
        elif push is not None:  # refused: its start region is masked, as an episode's retries
            self._blocked = self._blocked | disc(self.grid, push.start, 0.03)
            self._refused += 1
        reward = 0.0
        if record.push is not None:
            if self.reward_kind == "f1":
                reward = self._f1 - f1_before
            else:
                reward = _integral(before) - _integral(self._look)
            reward -= self.push_cost
        # the step cap, or as many refused pushes in a row as an episode's step tries
        truncated = not terminated and (
            len(self.explorer.pushes) >= self.config.max_steps or self._refused >= MAX_PUSH_RETRIES + 1
        )
        return (
            self._observation(self._look),
            float(reward),
            terminated,
            truncated,
            self._info(self._look, record),
        )

    def render(self):
        """The step picture (``viz.pictures.step_image``) at half size: the overhead view,
        the uncertainty with the last push (green: made, red: refused), the counts."""
        if self.render_mode != "rgb_array" or self.explorer is None:
            return None
        from smartx.decision.strategies.base import Decision
        from smartx.viz.pictures import step_image, step_image_height

        look = self._look
        image = step_image(
            look.observation,
            look.uncertainty,
            self.grid,
            Decision(self._last_push, "refused" if self._last_push and not self._pushed else ""),
            self._pushed,
            step=len(self.explorer.pushes),
            counts=look.counts,
        )
        # every frame one size, as video writers want: room for a third header line (many classes)
        height = step_image_height(header_lines=3)
        image = np.pad(image[:height], ((0, max(0, height - image.shape[0])), (0, 0), (0, 0)))
        return cv2.resize(image, None, fx=0.5, fy=0.5, interpolation=cv2.INTER_AREA)

    def close(self) -> None:
        if self.explorer is not None:
            self.explorer.close()
            self.explorer = None
        if self._generator_scene is not None:
            self._generator_scene.close()
            self._generator_scene = None

    # ---- helpers ----------------------------------------------------------------------

    def episode(self) -> dict[str, Any]:
        """The episode so far as ``episode.json`` records it."""
        if self.explorer is None:
            raise SmartxError("episode() before reset()")
        return self.explorer.episode()

    def _scene(self, options: dict[str, Any]) -> SceneSpec:
        unknown = set(options) - {"scene", "level"}
        if unknown or len(options) > 1:
            raise SmartxError(f"reset options take one of 'scene' or 'level', got {sorted(options)}")
        scene = options.get("scene", self.default_scene if "level" not in options else None)
        if scene is not None:
            return scene if isinstance(scene, SceneSpec) else SceneSpec.load(scene)
        level = options.get("level", self.level)
        if level not in LEVELS:
            raise SmartxError(f"unknown level {level!r}; use one of {', '.join(LEVELS)}")
        from smartx.sim.generate import generate_scene
        from smartx.sim.scene import open_scene

        if self._generator_scene is None:
            self._generator_scene = open_scene(
                self.config.backend, self.config.backend_config, self.catalogue
            )
        return generate_scene(
            self._generator_scene,
            level,
            int(self.np_random.integers(2**31)),
            object_set=self.catalogue.object_set,
        )

    def _observation(self, look) -> dict[str, np.ndarray]:
        if self.obs_mode == "maps":
            full = maps_of(look.uncertainty.total, look.height_map)
            return {k: _block_max(full[k], self.map_shape) for k in ("height", "uncertainty")}
        if self.obs_mode == "rgbd":
            views = observation_of(look.observation.views, None, None, False, self._far)["views"]
            size = self.view_shape[::-1]  # cv2 takes (width, height)
            out = {}
            for name, v in views.items():
                out[f"{name}_rgb"] = cv2.resize(v["rgb"], size, interpolation=cv2.INTER_AREA)
                out[f"{name}_depth"] = cv2.resize(v["depth"], size, interpolation=cv2.INTER_NEAREST)
            return out
        assert self.explorer is not None  # reset made it
        counts = look.counts
        extra = (
            len(self.explorer.pushes),
            self._refused,
            float(np.clip(np.nan_to_num(look.uncertainty.total.max()), 0.0, U_MAX)),
            _integral(look),
        )
        vector = [counts.get(c, 0) for c in self._classes] + list(extra)
        return {"state": np.asarray(vector, np.float32)}

    def _score(self, look) -> float:
        from smartx.scoring.metrics import score_counts

        assert self.explorer is not None  # reset made it
        return float(
            score_counts(look.counts, self.explorer.ground_truth).f1
        )  # SCORING ONLY: reward and info

    def _info(self, look, record) -> dict[str, Any]:
        assert self.explorer is not None  # reset made it
        info: dict[str, Any] = {
            # GROUND TRUTH, for scoring only:
            "f1": self._f1,
            "true_objects": int(sum(self.explorer.ground_truth.values())),
            "objects_lost": len(self.explorer.lost),
            # what the views say:
            "objects_recognised": int(sum(look.counts.values())),
            "pushes_made": len(self.explorer.pushes),
            "pushed": record is not None and record.push is not None,
            "refused": self._refused,
            "max_uncertainty": float(np.nan_to_num(look.uncertainty.total.max())),
        }
        if self.full_info:
            info |= {
                "perception": look,  # a strategy's input (StrategyPolicy)
                "pushes": tuple(self.explorer.pushes),
                "blocked": self._blocked.copy(),  # cells around the starts refused since the last push
                "counts": look.counts,
                # the step as episode.json has it, less its timings (which no two runs share)
                "record": None
                if record is None
                else copy.deepcopy({k: v for k, v in record.to_dict().items() if k != "timings"}),
                "ground_truth": dict(self.explorer.ground_truth),  # GROUND TRUTH
            }
        return info


def _shape(value, name: str) -> tuple[int, int]:
    try:
        h, w = (int(v) for v in value)
    except (TypeError, ValueError):
        raise SmartxError(f"{name} must be two positive integers (rows, columns), got {value!r}") from None
    if h < 1 or w < 1:
        raise SmartxError(f"{name} must be two positive integers (rows, columns), got {value!r}")
    return h, w


def _block_max(a: np.ndarray, shape: tuple[int, int]) -> np.ndarray:
    """Each output cell the maximum of its block: a peak of uncertainty or height survives."""
    rows, cols = shape
    return a.reshape(rows, a.shape[0] // rows, cols, a.shape[1] // cols).max(axis=(1, 3))


def _integral(look) -> float:
    return float(look.uncertainty.total.sum() * look.grid.resolution**2)
