"""Time ``smartx/PushExplore-v0``'s ``reset`` and ``step`` per observation mode (the gym
guide's table): medians over ``--repeats`` resets and as many pushes, each on its own env.

    OMP_NUM_THREADS=1 python examples/bench_gym.py --repeats 3

Two settings: the defaults (the embedded YCB objects, the shipped segmenter, five 640x480
views) and the fast one the RL example trains on (proxy objects, the oracle, two 160x120
views). A step is one push and the look after it.
"""

from __future__ import annotations

import argparse
import math
import os
import statistics
import time

import gymnasium as gym

from smartx.core.host import describe, host
from smartx.decision.actions import action_of
from smartx.envs import ENV_ID
from smartx.envs.push_explore import OBS_MODES
from smartx.episode import EpisodeConfig
from smartx.sim.config import RigConfig
from smartx.sim.scene import Push

SETTINGS = {
    "defaults": dict(),
    "fast": dict(
        objects="proxy",
        config=EpisodeConfig(segmenter="oracle", rig=RigConfig(cameras=2, width=160, height=120)),
    ),
}


def time_mode(setting: str, mode: str, repeats: int) -> tuple[float, float]:
    env = gym.make(ENV_ID, level="easy", obs_mode=mode, **SETTINGS[setting])
    resets, steps = [], []
    try:
        for i in range(repeats):
            t = time.perf_counter()
            env.reset(seed=i)
            resets.append(time.perf_counter() - t)
            # through the table's centre, a different way each time: a push that is made
            push = Push((0.05 * math.cos(i), 0.05 * math.sin(i)), i + math.pi, 0.1)
            t = time.perf_counter()
            env.step(action_of(push))
            steps.append(time.perf_counter() - t)
    finally:
        env.close()
    return statistics.median(resets), statistics.median(steps)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--settings", default=",".join(SETTINGS))
    args = parser.parse_args()
    print(f"{describe(host())}; load average {os.getloadavg()[0]:.2f} at the start")
    print("| setting | obs_mode | reset (s, median) | step (s, median) |")
    print("| --- | --- | --- | --- |")
    for setting in args.settings.split(","):
        for mode in OBS_MODES:
            reset, step = time_mode(setting, mode, args.repeats)
            print(f"| {setting} | {mode} | {reset:.2f} | {step:.2f} |", flush=True)
    print(f"load average {os.getloadavg()[0]:.2f} at the end")


if __name__ == "__main__":
    main()
