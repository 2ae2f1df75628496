"""Gymnasium environments (the ``gym`` extra: ``pip install 'smartx[gym]'``).

Importing this package registers ``smartx/PushExplore-v0``; ``gymnasium.make`` can also
import it itself: ``gymnasium.make("smartx.envs:smartx/PushExplore-v0", ...)``. The
adapters (``smartx.envs.adapters``, ``smartx.decision.policy``) and the action encoding
(``smartx.decision.actions``) need no gymnasium.
"""

from __future__ import annotations

ENV_ID = "smartx/PushExplore-v0"
MAX_EPISODE_STEPS = 20  # gymnasium's TimeLimit: the paper's 20 pushes (refused tries count as steps)


def register() -> None:
    """Register the environments with gymnasium (once)."""
    import gymnasium

    if ENV_ID not in gymnasium.registry:
        gymnasium.register(
            id=ENV_ID,
            entry_point="smartx.envs.push_explore:PushExploreEnv",
            max_episode_steps=MAX_EPISODE_STEPS,
        )


try:  # registered where gymnasium is installed; the adapters work without it
    register()
except ImportError:
    pass
