"""Train stable-baselines3's PPO on ``smartx/PushExplore-v0``'s maps, then run the policy on
gymnasium's own vector env (``pip install 'smartx[rl]'``; docs/guides/gym.md).

    python examples/train_ppo.py --steps 256 --out runs/ppo

SB3 trains on its own vector env (``make_vec_env``, two envs stepped in turn: what
``gym.make_vec(..., vectorization_mode="sync")`` does); the trained policy then acts on
``gym.make_vec(ENV_ID, num_envs=2, vectorization_mode="sync")``, whose observations and infos
are the same arrays, one row per env. Proxy objects and the oracle segmenter on two small
views: seconds per step, not minutes (RL on the real pipeline is a matter of hours).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import gymnasium as gym
import numpy as np
from stable_baselines3 import PPO
from stable_baselines3.common.env_util import make_vec_env

from smartx.envs import ENV_ID
from smartx.episode import EpisodeConfig
from smartx.sim.config import RigConfig

ENV_KWARGS = dict(
    level="easy",
    config=EpisodeConfig(max_steps=4, segmenter="oracle", rig=RigConfig(cameras=2, width=160, height=120)),
    objects="proxy",
    obs_mode="maps",
    map_shape=(20, 30),  # 5 cm cells (25 x 25 blocks of the 2 mm grid): 1,200 numbers an observation
)


def train(steps: int = 256, n_steps: int = 64, seed: int = 0, out: Path | None = None, **env_kwargs) -> dict:
    """PPO for ``steps`` env steps (``n_steps`` per env per update) on two envs; then one
    vector step of the trained policy on ``gym.make_vec``. Returns what it did, in numbers."""
    kwargs = {**ENV_KWARGS, **env_kwargs}
    envs = make_vec_env(ENV_ID, n_envs=2, seed=seed, env_kwargs=kwargs)
    model = PPO(
        "MultiInputPolicy", envs, n_steps=n_steps, batch_size=n_steps, n_epochs=2, seed=seed, verbose=0
    )
    model.learn(total_timesteps=steps)
    envs.close()
    if out is not None:
        Path(out).mkdir(parents=True, exist_ok=True)
        model.save(Path(out) / "ppo_push_explore")
    vec = gym.make_vec(ENV_ID, num_envs=2, vectorization_mode="sync", **kwargs)
    try:
        obs, info = vec.reset(seed=seed + 100)
        action, _ = model.predict(obs, deterministic=True)
        obs, reward, terminated, truncated, info = vec.step(action)
    finally:
        vec.close()
    return {
        "timesteps": int(model.num_timesteps),
        "action_shape": tuple(np.shape(action)),
        "reward": [float(r) for r in reward],
        "pushed": [bool(p) for p in info["pushed"]],
        "f1": [float(f) for f in info["f1"]],
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=256, help="env steps to train for (both envs together)")
    parser.add_argument("--n-steps", type=int, default=64, help="steps per env between PPO updates")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, default=None, help="folder for the trained model (a zip)")
    args = parser.parse_args()
    print(train(args.steps, args.n_steps, args.seed, args.out))


if __name__ == "__main__":
    main()
