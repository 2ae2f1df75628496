"""The 27 object classes, where their meshes are, and the geometry a backend builds.

The project's own catalogue lives in ``assets/ycb_subset/classes.csv`` (class index 1..27,
YCB id and name, mass, flat colour, proxy shape and size). Objects come from one of
three sources:

- the embedded YCB subset, ``assets/ycb_subset/`` (the default): meshes, textures and
  collision pieces derived by ``smartx assets build`` and checked against its manifest;
- full ``google_16k`` meshes under ``--ycb-root`` / ``SMARTX_YCB_ROOT``, derived the same
  way into a cache on first use (so both sources give byte-identical files);
- procedural proxies of the real sizes, only when asked for (``--objects proxy``).

Every object's frame is the centre of its mesh's bounding box, in both object sets and
both backends, so a pose in a SceneSpec means the same placement everywhere.
"""

from __future__ import annotations

import csv
import hashlib
import json
import os
from dataclasses import dataclass
from functools import cache
from pathlib import Path
from typing import cast

import numpy as np

from smartx.catalogue.ycb_subset import (
    DERIVE_VERSION,
    MANIFEST,
    OBJECT_FILES,
    RAW_FILES,
    Damage,
    derive_object,
    read_manifest,
    read_obj_pieces,
    verify_files,
)
from smartx.core.errors import SmartxError

OBJECT_SETS = ("ycb", "proxy")


def _assets_dir() -> Path:
    """``SMARTX_ASSETS``, else the ``smartx_assets`` package data (the repository's
    ``assets/`` folder in a checkout, site-packages in a wheel)."""
    if os.environ.get("SMARTX_ASSETS"):
        return Path(os.environ["SMARTX_ASSETS"])
    from importlib.resources import files

    return Path(str(files("smartx_assets")))


ASSETS = _assets_dir()
SUBSET = ASSETS / "ycb_subset"


@dataclass(frozen=True)
class ObjectClass:
    index: int  # 1..27; 0 is background
    ycb_id: str
    name: str
    mass: float
    rgb: tuple[float, float, float]
    proxy_shape: str  # box | cylinder | sphere
    extents: tuple[float, float, float]

    @property
    def folder(self) -> str:
        return f"{self.ycb_id}_{self.name}"


def _hex_rgb(text: str) -> tuple[float, float, float]:
    text = text.lstrip("#")
    r, g, b = (int(text[i : i + 2], 16) / 255.0 for i in (0, 2, 4))
    return (r, g, b)


def load_classes_csv() -> Path:
    """The catalogue's CSV (shipped with the subset, read whatever the object source)."""
    return SUBSET / "classes.csv"


@cache
def classes() -> tuple[ObjectClass, ...]:
    with open(load_classes_csv(), newline="") as f:
        rows = list(csv.DictReader(f))
    return tuple(
        ObjectClass(
            index=int(r["class_index"]),
            ycb_id=r["ycb_id"],
            name=r["name"],
            mass=float(r["mass_kg"]),
            rgb=_hex_rgb(r["flat_rgb"]),
            proxy_shape=r["proxy_shape"],
            extents=(float(r["extent_x_m"]), float(r["extent_y_m"]), float(r["extent_z_m"])),
        )
        for r in rows
    )


NUM_CLASSES = 27
# Objects outside the catalogue: a training label (make-dataset --distractors) and a
# segmenter's last class when it was trained with them; never a class of a scene.
OTHER = "other"
OTHER_INDEX = NUM_CLASSES + 1


def class_names() -> tuple[str, ...]:
    return tuple(c.name for c in classes())


def class_by_name(name: str) -> ObjectClass:
    for c in classes():
        if c.name == name:
            return c
    raise SmartxError(f"unknown object class {name!r} (see assets/ycb_subset/classes.csv)")


def class_by_index(index: int) -> ObjectClass:
    if not 1 <= index <= len(classes()):
        raise SmartxError(f"class index {index} out of range 1..{len(classes())}")
    return classes()[index - 1]


@dataclass(frozen=True)
class ObjectGeometry:
    """What a backend needs to build one object, in its bounding-box-centred frame."""

    cls: ObjectClass
    rgba: tuple[float, float, float, float]
    half_extents: tuple[float, float, float]
    visual_mesh: Path | None = None  # decimated, centred OBJ with UVs (YCB set)
    texture: Path | None = None  # PNG, or None: the flat colour
    collision_file: Path | None = None  # OBJ of convex hulls, one group a piece (YCB set)
    primitive: str | None = None  # box | cylinder | sphere (proxy set)

    def collision_pieces(self) -> list[np.ndarray]:
        """Convex pieces as (N, 3) float arrays in the object frame."""
        if self.collision_file is None:
            raise ValueError("proxies collide as primitives")
        return read_obj_pieces(self.collision_file)

    @property
    def radius(self) -> float:
        """Proxy cylinder/sphere radius."""
        hx, hy, hz = self.half_extents
        return (hx + hy + hz) / 3 if self.primitive == "sphere" else max(hx, hy)


def cache_dir() -> Path:
    from smartx.core.checks import cache_root

    path = cache_root()
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise SmartxError(
            f"cache folder {path} cannot be created ({e.strerror}; set SMARTX_CACHE to a writable folder)"
        ) from None
    return path


@dataclass(frozen=True)
class Catalogue:
    """The object set in use: ``ycb`` (the embedded subset, or full meshes under
    ``ycb_root``) or ``proxy`` primitives."""

    object_set: str
    ycb_root: Path | None = None  # None with "ycb": the embedded subset

    def describe(self) -> str:
        if self.object_set == "proxy":
            return "proxy (procedural boxes, cylinders, spheres)"
        return f"ycb ({self.ycb_root})" if self.ycb_root else f"ycb (embedded subset, {SUBSET})"

    def geometry(self, name: str) -> ObjectGeometry:
        return _geometry(self, name)

    def check(self) -> list[tuple[str, str, str]]:
        """(class, status, detail) for every class: what was found where, and whether it
        matches the subset manifest's checksums."""
        if self.object_set == "proxy":
            return [(c.name, "proxy", c.proxy_shape) for c in classes()]
        manifest = read_manifest(SUBSET)
        rows = []
        for c in classes():
            if self.ycb_root is None:
                names = [f"{c.folder}/{n}" for n in OBJECT_FILES if f"{c.folder}/{n}" in manifest["files"]]
                damage = verify_files(SUBSET, manifest["files"], names)
                found = ", ".join(n.split("/", 1)[1] for n in names)
            else:
                d = self.ycb_root / c.folder / "google_16k"
                names = [
                    f"{c.folder}/google_16k/{n}"
                    for n in RAW_FILES
                    if f"{c.folder}/google_16k/{n}" in manifest.get("sources", {})
                ]
                damage = _verify_raw(self.ycb_root, manifest, names)
                found = ", ".join(p for p in RAW_FILES if (d / p).exists()) or f"nothing in {d}"
            if damage:
                rows.append((c.name, "damaged", "; ".join(f"{x.path}: {x.problem}" for x in damage)))
            else:
                rows.append((c.name, "ok", found))
        return rows


def _verify_raw(root: Path, manifest: dict, names: list[str]) -> list[Damage]:
    expected = {n: {"sha256": manifest["sources"][n]} for n in names}
    return verify_files(root, expected, names)


def resolve_catalogue(ycb_root: str | Path | None = None, objects: str = "ycb") -> Catalogue:
    """``--objects proxy`` for proxies; else ``--ycb-root`` over ``SMARTX_YCB_ROOT`` for
    full meshes, and neither means the embedded subset."""
    if objects not in OBJECT_SETS:
        raise SmartxError(f"--objects must be one of {', '.join(OBJECT_SETS)}, got {objects!r}")
    if objects == "proxy":
        return Catalogue("proxy")
    root = ycb_root or os.environ.get("SMARTX_YCB_ROOT")
    if not root:
        read_manifest(SUBSET)  # a clear error now rather than at the first object
        return Catalogue("ycb")
    root = Path(root).expanduser().resolve()
    if not root.is_dir():
        raise SmartxError(f"YCB root {root} is not a directory (--ycb-root / SMARTX_YCB_ROOT)")
    missing = [c.folder for c in classes() if not (root / c.folder / "google_16k" / "textured.obj").exists()]
    if missing:
        raise SmartxError(
            f"YCB root {root} has no google_16k/textured.obj for {len(missing)} classes, e.g. {missing[0]}"
        )
    return Catalogue("ycb", root)


def check_scene_objects(cat: Catalogue, object_set: str, where: str) -> None:
    """Refuse to run a scene on another object set than it was made with: a proxy
    scene's poses put meshes inside each other, and the reverse gives wrong sizes."""
    if object_set == cat.object_set:
        return
    hint = "add --objects proxy" if object_set == "proxy" else "drop --objects proxy"
    raise SmartxError(
        f"{where} was made with {object_set} objects, but the object set in use is {cat.object_set}; {hint}"
    )


def _geometry(cat: Catalogue, name: str) -> ObjectGeometry:
    c = class_by_name(name)
    if cat.object_set == "proxy":
        x, y, z = c.extents
        return ObjectGeometry(c, (*c.rgb, 1.0), (x / 2, y / 2, z / 2), primitive=c.proxy_shape)
    return _subset_geometry(c) if cat.ycb_root is None else _ycb_geometry(cat.ycb_root, c)


@cache
def _subset_geometry(c: ObjectClass) -> ObjectGeometry:
    """A class of the embedded subset, its files checked against the manifest once."""
    files = read_manifest(SUBSET)["files"]
    names = [f"{c.folder}/{n}" for n in OBJECT_FILES if f"{c.folder}/{n}" in files]
    damage = verify_files(SUBSET, files, names)
    if damage:
        d = damage[0]
        raise SmartxError(
            f"embedded YCB subset: {SUBSET / d.path} is damaged ({d.problem} differs from {MANIFEST}); restore it (git checkout) or rebuild with 'smartx assets build'"
        )
    return _derived_geometry(c, SUBSET / c.folder)


@cache
def _ycb_geometry(root: Path, c: ObjectClass) -> ObjectGeometry:
    """A class of a full YCB tree, derived into the cache on first use."""
    src = root / c.folder / "google_16k"
    obj = src / "textured.obj"
    stat = obj.stat()
    key = hashlib.sha1(f"{obj}:{stat.st_size}:{stat.st_mtime_ns}:v{DERIVE_VERSION}".encode()).hexdigest()[:12]
    out = cache_dir() / "meshes" / f"{c.folder}_{key}"
    if not all((out / n).exists() for n in ("visual.obj", "collision.obj", "meta.json")):
        manifest = read_manifest(SUBSET)
        names = [
            f"{c.folder}/google_16k/{n}"
            for n in RAW_FILES
            if f"{c.folder}/google_16k/{n}" in manifest.get("sources", {})
        ]
        damage = _verify_raw(root, manifest, names)
        if damage:
            d = damage[0]
            # A checksum cannot tell a damaged file from another YCB release: both would
            # change renders, physics and every score, so both are refused.
            raise SmartxError(
                f"YCB root: {root / d.path} does not match the checksum recorded in the subset manifest ({d.problem}: damaged, or another YCB release); see 'smartx assets check'"
            )
        try:
            derive_object(src, out)
        except OSError as e:
            raise SmartxError(
                f"cannot write the mesh cache {out} ({e.strerror}; set SMARTX_CACHE to a writable folder)"
            ) from None
    return _derived_geometry(c, out)


def _derived_geometry(c: ObjectClass, folder: Path) -> ObjectGeometry:
    meta = json.loads((folder / "meta.json").read_text())
    texture = folder / "texture_map.png"
    return ObjectGeometry(
        c,
        (*c.rgb, 1.0),
        # derive_object writes three half extents
        cast(tuple[float, float, float], tuple(float(v) for v in meta["half_extents"])),
        visual_mesh=folder / "visual.obj",
        texture=texture if texture.exists() else None,
        collision_file=folder / "collision.obj",
    )
