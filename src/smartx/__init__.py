"""smartx: recognise every object in dense clutter by looking and pushing (Smart Explorer)."""

__version__ = "0.1.0"

__all__ = ["Explorer", "StepRecord", "__version__"]


def __getattr__(name: str):
    # lazily: `import smartx` (and `smartx --help`) stays free of numpy, torch and simulators
    if name in ("Explorer", "StepRecord"):
        from . import explorer

        return getattr(explorer, name)
    raise AttributeError(f"module 'smartx' has no attribute {name!r}")
