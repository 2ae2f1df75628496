"""smartx: recognise every object in dense clutter by looking and pushing (Smart Explorer)."""

from typing import TYPE_CHECKING

from smartx.core.version import __version__

if TYPE_CHECKING:  # what __getattr__ returns, for checkers; at run time nothing is imported here
    from smartx.episode.explorer import Explorer, StepRecord

__all__ = ["Explorer", "StepRecord", "__version__"]


def __getattr__(name: str):
    # lazily: `import smartx` (and `smartx --help`) stays free of numpy, torch and simulators
    if name in ("Explorer", "StepRecord"):
        from smartx.episode import explorer

        return getattr(explorer, name)
    raise AttributeError(f"module 'smartx' has no attribute {name!r}")
