"""Layer 1: the 27 object classes, the embedded YCB subset, and fetching or deriving their meshes."""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from smartx.catalogue.classes import Catalogue, ObjectClass, class_by_name, resolve_catalogue

__all__ = ["Catalogue", "ObjectClass", "class_by_name", "resolve_catalogue"]


def __getattr__(name: str):
    # loaded on first use: `smartx --help` imports catalogue.fetch, which needs no numpy
    if name in __all__:
        return getattr(importlib.import_module("smartx.catalogue.classes"), name)
    raise AttributeError(f"module 'smartx.catalogue' has no attribute {name!r}")
