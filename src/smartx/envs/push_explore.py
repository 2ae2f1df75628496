"""``smartx/PushExplore-v0``: push a clutter until recognition is sure, as a gymnasium env.

Each episode is one ``explorer.Explorer`` episode. ``reset(seed=..., options={"scene":
PATH_OR_SPEC} or {"level": "easy" | "normal" | "hard" | "challenging"})`` loads a scene
file or generates a clutter of that level (seeded by the env's generator). Observations:
``observations.observation_of``; actions: ``actions`` (start, angle, distance, stop).
Rewards: ``"f1"`` the change in count F1 against the clutter the episode started with, or
``"uncertainty"`` the fall of the uncertainty map's integral (m^2 x scale), less
``push_cost`` per push made. A refused push changes nothing and masks its start region
(``info["blocked"]``); as many refusals in a row as an episode tries truncate. Ground truth is in ``info`` only (``ground_truth``, ``f1``,
``record``), for scoring; the observation and ``info["perception"]`` come from the views.
"""

from __future__ import annotations

import copy
from dataclasses import replace
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from smartx.core.errors import SmartxError
from smartx.decision.actions import SIZE, push_of
from smartx.decision.observations import H_MAX, H_MIN, U_MAX, observation_of
from smartx.decision.propose import MAX_PUSH_RETRIES, disc
from smartx.episode.loop import EpisodeConfig
from smartx.sim.generate import LEVELS
from smartx.sim.scene import SceneSpec

REWARDS = ("f1", "uncertainty")


class PushExploreEnv(gym.Env):
    metadata = {"render_modes": ["rgb_array"], "render_fps": 1}

    def __init__(
        self,
        scene: str | Path | SceneSpec | None = None,
        level: str = "easy",
        config: EpisodeConfig | None = None,
        objects: str = "ycb",
        ycb_root: str | Path | None = None,
        reward: str = "f1",
        push_cost: float = 0.0,
        maps: bool = True,
        render_mode: str | None = None,
    ) -> None:
        from smartx.catalogue.classes import resolve_catalogue
        from smartx.perception.segmentation.registry import open_segmenter
        from smartx.sim.camera import CameraRig, TopDownGrid

        if reward not in REWARDS:
            raise SmartxError(f"unknown reward {reward!r}; use one of {', '.join(REWARDS)}")
        if level not in LEVELS:
            raise SmartxError(f"unknown level {level!r}; use one of {', '.join(LEVELS)}")
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise SmartxError(f"unknown render_mode {render_mode!r}; use rgb_array")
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
        self.reward_kind, self.push_cost, self.maps, self.render_mode = (
            reward,
            float(push_cost),
            maps,
            render_mode,
        )
        self.grid = TopDownGrid()
        rig = CameraRig.build(self.config.rig)
        self._far = self.config.rig.far
        views: dict[str, spaces.Space] = {
            cam.name: spaces.Dict(
                {
                    "rgb": spaces.Box(0, 255, (cam.intrinsics.height, cam.intrinsics.width, 3), np.uint8),
                    "depth": spaces.Box(
                        0.0, self._far, (cam.intrinsics.height, cam.intrinsics.width), np.float32
                    ),
                }
            )
            for cam in rig.cameras
        }
        obs_spaces: dict[str, spaces.Space] = {"views": spaces.Dict(views)}
        if maps:
            obs_spaces["uncertainty"] = spaces.Box(0.0, U_MAX, self.grid.shape, np.float32)
            obs_spaces["height"] = spaces.Box(H_MIN, H_MAX, self.grid.shape, np.float32)
        self.observation_space = spaces.Dict(obs_spaces)
        self.action_space = spaces.Box(-1.0, 1.0, (SIZE,), np.float32)
        self.explorer = None
        self._generator_scene = None  # a simulator kept for generating clutters by level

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
        return self._observation(self._look), self._info(self._look, None)

    def step(self, action):
        if self.explorer is None:
            raise SmartxError("step() before reset()")
        push = push_of(action, self.grid)
        record = self.explorer.step(push)
        before, f1_before = self._look, self._f1
        terminated = push is None
        if record.push is not None:
            self._look = self.explorer.observe()
            self._f1 = self._score(self._look)
            self._blocked, self._refused = np.zeros(self.grid.shape, bool), 0
        elif (
            push is not None
        ):  # refused: its start region is masked for the next choice, as an episode's retries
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
        if self.render_mode == "rgb_array" and self.explorer is not None:
            return np.array(self._look.observation.views[0].rgb, np.uint8, copy=True)  # the overhead view
        return None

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

    def _observation(self, look) -> dict:
        return observation_of(
            look.observation.views, look.uncertainty.total, look.height_map, self.maps, self._far
        )

    def _score(self, look) -> float:
        from smartx.scoring.metrics import score_counts

        assert self.explorer is not None  # reset made it
        return float(
            score_counts(look.counts, self.explorer.ground_truth).f1
        )  # SCORING ONLY: reward and info

    def _info(self, look, record) -> dict[str, Any]:
        assert self.explorer is not None  # reset made it
        return {
            "perception": look,  # what the views say: a strategy's input (StrategyPolicy)
            "pushes": tuple(self.explorer.pushes),
            "blocked": self._blocked.copy(),  # cells around the starts refused since the last push made
            "counts": look.counts,
            # the step as episode.json has it, less its timings (which no two runs share)
            "record": None
            if record is None
            else copy.deepcopy({k: v for k, v in record.to_dict().items() if k != "timings"}),
            # GROUND TRUTH, for scoring only:
            "ground_truth": dict(self.explorer.ground_truth),
            "f1": self._f1,
            "objects_lost": len(self.explorer.lost),
        }


def _integral(look) -> float:
    return float(look.uncertainty.total.sum() * look.grid.resolution**2)
