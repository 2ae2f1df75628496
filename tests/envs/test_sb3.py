"""The docs' RL example (examples/train_ppo.py) trains SB3's PPO on the maps of two envs and
its policy acts on gymnasium's own sync vector env (tiny maps, a few updates: seconds)."""

from __future__ import annotations

import runpy
from pathlib import Path

import pytest

pytest.importorskip("gymnasium")
pytest.importorskip("stable_baselines3")

EXAMPLE = Path(__file__).parents[2] / "examples" / "train_ppo.py"


def test_ppo_trains_on_two_envs_and_acts_on_make_vec(tmp_path):
    train = runpy.run_path(str(EXAMPLE))["train"]
    done = train(steps=32, n_steps=8, seed=0, out=tmp_path, map_shape=(10, 15))
    assert done["timesteps"] >= 32 and done["action_shape"] == (2, 5)
    assert len(done["pushed"]) == 2 and all(0.0 <= f <= 1.0 for f in done["f1"])
    assert (tmp_path / "ppo_push_explore.zip").stat().st_size > 1000
