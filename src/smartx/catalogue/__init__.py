"""Layer 1: the 27 object classes, the embedded YCB subset, and fetching or deriving their meshes."""

from smartx.catalogue.classes import Catalogue, ObjectClass, class_by_name, resolve_catalogue

__all__ = ["Catalogue", "ObjectClass", "class_by_name", "resolve_catalogue"]
