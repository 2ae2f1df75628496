"""Layer 7: one exploration episode: the ``Explorer`` (reset / observe / step) and the loop over it."""

from smartx.episode.explorer import Explorer, StepRecord
from smartx.episode.loop import EpisodeConfig, run_episode

__all__ = ["EpisodeConfig", "Explorer", "StepRecord", "run_episode"]
