"""Layer 7: one exploration episode: the ``Explorer`` (reset / observe / step), the loop over it
and its typed records (``records``: ``StepRecord``, ``EpisodeRecord``)."""

import importlib
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # what __getattr__ returns, for checkers; at run time nothing is imported here
    from smartx.episode.explorer import Explorer
    from smartx.episode.loop import EpisodeConfig, run_episode
    from smartx.episode.records import EpisodeRecord, StepRecord

# where each public name lives; loaded on first use so that the CLI, which reads EpisodeConfig's
# defaults to build its options, does not import the simulator-facing Explorer at start-up
_EXPORTS = {
    "EpisodeConfig": "loop",
    "run_episode": "loop",
    "Explorer": "explorer",
    "EpisodeRecord": "records",
    "StepRecord": "records",
}
__all__ = ["EpisodeConfig", "EpisodeRecord", "Explorer", "StepRecord", "run_episode"]  # _EXPORTS' names


def __getattr__(name: str):
    if name in _EXPORTS:
        return getattr(importlib.import_module(f"smartx.episode.{_EXPORTS[name]}"), name)
    raise AttributeError(f"module 'smartx.episode' has no attribute {name!r}")
