"""Segmenter datasets: simulated clutters rendered to PNG + one COCO instance JSON.

``make_dataset`` drops clutters with ``smartx.sim.generate.generate_scene``, renders every
camera of a jittered rig under random lighting and writes

    out/images/s00012_overhead.png    RGB
    out/depth/s00012_overhead.png     depth, uint16 millimetres (0 = nothing)
    out/scenes/s00012.json            the settled SceneSpec
    out/annotations.json              COCO: images, categories 1..27, RLE masks
    out/manifest.json                 seeds and settings

so any COCO tool (pycocotools, detectron2, Yolact) reads it. Instances seen by fewer
than ``min_area`` pixels are kept as ``iscrowd=1``: COCO evaluation ignores them instead
of counting them as misses, and training ignores their pixels.

``SegDataset`` turns the COCO files into training targets at the network's resolution:
semantic map, centre heatmap and centre offsets.
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterator
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Any, overload

import numpy as np

from smartx.catalogue.classes import NUM_CLASSES, OTHER, OTHER_INDEX, class_by_name, class_names
from smartx.core.errors import SmartxError
from smartx.core.files import write_png
from smartx.core.safe_io import json_field, read_json, resolve_inside
from smartx.sim.distractors import MAX_DISTRACTORS
from smartx.sim.frames import MAX_SIDE, depth_to_mm, mm_to_depth
from smartx.sim.generate import LEVELS
from smartx.sim.scene import Intrinsics, Lighting, Observation, View

ANNOTATIONS = "annotations.json"
MANIFEST = "manifest.json"
ALL_LEVELS = tuple(LEVELS)
IGNORE = 255  # semantic label of pixels that carry no loss (crowd instances)
DATASET_VERSION = 1


@dataclass(frozen=True)
class DatasetConfig:
    scenes: int
    seed: int
    levels: tuple[str, ...] = ALL_LEVELS
    backend: str = "pybullet"
    object_set: str = "proxy"
    renderer: str = "auto"
    cameras: int = 5
    width: int = 640
    height: int = 480
    tilt_deg: float = 30.0
    renders_per_scene: int = 1  # independent rig jitter + lighting draws of each settled clutter
    min_area: int = 150  # pixels at width x height; smaller instances become iscrowd=1
    batch: int = 5  # scenes between atomic JSON writes
    favour: tuple[tuple[str, float], ...] = ()  # GeneratorSettings.favour: rare classes drawn more often
    domain: str = (
        "sim"  # sim: the rig, clean renders; real: one hand-placed camera, sensor faults (realism.py)
    )
    distractors: int = 0  # procedural non-catalogue objects dropped on each clutter, labelled "other"
    backdrop: str = "plain"  # random: each render a table-top colour and a textured floor (realism.py)

    def __post_init__(self) -> None:
        from smartx.training.realism import DOMAINS

        if self.domain not in DOMAINS:
            raise SmartxError(f"unknown --domain {self.domain!r}; use one of {', '.join(DOMAINS)}")
        if self.domain == "real" and self.cameras != 1:
            raise SmartxError("--domain real renders one hand-placed camera per render: leave --cameras out")
        if self.scenes < 1:
            raise SmartxError(f"--scenes must be at least 1, got {self.scenes}")
        if not self.levels:
            raise SmartxError("--levels is empty")
        if self.renders_per_scene < 1:
            raise SmartxError(f"--renders-per-scene must be at least 1, got {self.renders_per_scene}")
        from smartx.training.realism import BACKDROPS

        if self.backdrop not in BACKDROPS:
            raise SmartxError(f"unknown --backdrop {self.backdrop!r}; use one of {', '.join(BACKDROPS)}")
        if not 0 <= self.distractors <= MAX_DISTRACTORS:
            raise SmartxError(f"--distractors must be in 0..{MAX_DISTRACTORS}, got {self.distractors}")

    def identity(self) -> dict[str, Any]:
        """The fields a resumed run must share with the folder's earlier run."""
        d = asdict(self)
        d.pop("scenes")
        d.pop("batch")
        d["levels"] = list(self.levels)
        if self.favour:  # absent otherwise, so folders made before it resume
            d["favour"] = dict(self.favour)
        else:
            d.pop("favour")
        if self.domain == "sim":  # absent, so folders made before it resume
            d.pop("domain")
        if not self.distractors:
            d.pop("distractors")
        if self.backdrop == "plain":
            d.pop("backdrop")
        return d


def categories(other: bool = False) -> list[dict[str, Any]]:
    """The catalogue's classes 1..27, and ``other`` (28) for a dataset with distractors."""
    cats = [{"id": i, "name": n, "supercategory": "ycb"} for i, n in enumerate(class_names(), start=1)]
    if other:
        cats.append({"id": OTHER_INDEX, "name": OTHER, "supercategory": "distractor"})
    return cats


def category_names() -> tuple[str, ...]:
    """Category id - 1 -> name: the catalogue's classes, then ``other`` (28)."""
    return (*class_names(), OTHER)


def category_index(name: str) -> int:
    return OTHER_INDEX if name == OTHER else class_by_name(name).index


def random_lighting(rng: np.random.Generator) -> Lighting:
    az = rng.uniform(0, 2 * math.pi)
    el = rng.uniform(math.radians(35), math.radians(85))
    d = (math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), math.sin(el))
    return Lighting(
        direction=d,
        ambient=float(rng.uniform(0.4, 0.8)),
        diffuse=float(rng.uniform(0.25, 0.65)),
        specular=float(rng.uniform(0.0, 0.3)),
    )


def _atomic_json(path: Path, data: Any) -> None:
    from smartx.core.files import write_atomic

    write_atomic(path, json.dumps(data, separators=(",", ":")) + "\n")


def view_annotations(
    seg: np.ndarray, object_classes: dict[int, str], image_id: int, min_area: int
) -> list[dict[str, Any]]:
    """COCO annotations (RLE) of every object visible in a ground-truth id map."""
    from pycocotools import mask as mask_util

    anns = []
    ids, counts = np.unique(seg[seg >= 0], return_counts=True)
    for k, (obj, area) in enumerate(zip(ids.tolist(), counts.tolist())):
        if obj not in object_classes:
            continue
        m = np.asfortranarray(seg == obj)
        rle = mask_util.encode(m.astype(np.uint8))
        rle["counts"] = rle["counts"].decode("ascii")  # pyright: ignore[reportAttributeAccessIssue]  (bytes; pycocotools types it str)
        x, y, w, h = (float(v) for v in mask_util.toBbox(rle))
        anns.append(
            {
                "id": image_id * 1000 + k + 1,  # stable ids: independent of resume order
                "image_id": image_id,
                "category_id": category_index(object_classes[obj]),
                "segmentation": rle,
                "area": int(area),
                "bbox": [x, y, w, h],
                "iscrowd": int(area < min_area),
                "object_id": int(obj),
            }
        )
    return anns


def image_entry(image_id: int, file_name: str, view: View, **extra: Any) -> dict[str, Any]:
    intr = view.intrinsics
    return {
        "id": image_id,
        "file_name": file_name,
        "width": int(view.rgb.shape[1]),
        "height": int(view.rgb.shape[0]),
        "view": view.name,
        "intrinsics": [intr.fx, intr.fy, intr.cx, intr.cy],
        "T_world_cam": np.asarray(view.T_world_cam, dtype=float).round(7).tolist(),
        **extra,
    }


@dataclass
class CocoWriter:
    """Accumulates images and annotations; ``save`` writes the JSON atomically."""

    root: Path
    info: dict[str, Any] = field(default_factory=dict)
    images: list[dict[str, Any]] = field(default_factory=list)
    annotations: list[dict[str, Any]] = field(default_factory=list)
    other: bool = False  # the dataset has distractors: category "other"

    def add_view(
        self,
        image_id: int,
        stem: str,
        view: View,
        object_classes: dict[int, str],
        min_area: int,
        **extra: Any,
    ) -> None:
        rel = f"images/{stem}.png"
        write_png(self.root / rel, view.rgb)
        if view.depth is not None:
            write_png(self.root / "depth" / f"{stem}.png", depth_to_mm(view.depth))
        self.images.append(image_entry(image_id, rel, view, depth_file=f"depth/{stem}.png", **extra))
        self.annotations.extend(view_annotations(view.seg, object_classes, image_id, min_area))

    def data(self) -> dict[str, Any]:
        images = sorted(self.images, key=lambda im: im["id"])
        anns = sorted(self.annotations, key=lambda a: a["id"])
        return {
            "info": self.info,
            "licenses": [],
            "categories": categories(self.other),
            "images": images,
            "annotations": anns,
        }

    def save(self) -> Path:
        path = self.root / ANNOTATIONS
        _atomic_json(path, self.data())
        return path


def _progress():
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )

    return Progress(
        TextColumn("{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        TimeRemainingColumn(),
    )


def make_dataset(
    out: str | Path,
    scenes: int,
    seed: int,
    levels: tuple[str, ...] | list[str] = ALL_LEVELS,
    backend: str = "pybullet",
    ycb_root: str | Path | None = None,
    objects: str = "ycb",
    renderer: str = "auto",
    cameras: int = 5,
    width: int = 640,
    height: int = 480,
    tilt_deg: float = 30.0,
    renders_per_scene: int = 1,
    min_area: int = 150,
    progress: bool = True,
    favour: tuple[tuple[str, float], ...] = (),
    domain: str = "sim",
    distractors: int = 0,
    backdrop: str = "plain",
) -> Path:
    """Generate (or resume) a dataset of ``scenes`` clutters; returns the COCO JSON path.

    Scene ``i`` uses level ``levels[i % len(levels)]`` and clutter seed
    ``scenes.scene_seed(seed, i)``; camera jitter and lighting come from an independent
    stream of (seed, i), so every scene is reproducible on its own and a resumed run
    writes the same files as an uninterrupted one. ``domain="real"``: each render is one
    hand-placed camera with a real camera's faults (``realism.py``), from a third stream.
    ``distractors``: that many procedural objects outside the catalogue dropped on each
    settled clutter (pybullet), from a fourth stream, annotated as category ``other``.
    ``backdrop="random"``: each render a table-top colour and a textured floor (pybullet),
    from a fifth stream.
    """
    from smartx.catalogue.classes import resolve_catalogue
    from smartx.sim.config import BackendConfig, RigConfig
    from smartx.sim.generate import GeneratorSettings
    from smartx.sim.scene import open_scene

    levels = tuple(levels)
    for lv in levels:
        if lv not in LEVELS:
            raise SmartxError(f"unknown level {lv!r}; choose from {', '.join(LEVELS)}")
    catalogue = resolve_catalogue(ycb_root, objects)
    config = DatasetConfig(
        scenes=scenes,
        seed=seed,
        levels=levels,
        backend=backend,
        object_set=catalogue.object_set,
        renderer=renderer,
        cameras=cameras,
        width=width,
        height=height,
        tilt_deg=tilt_deg,
        renders_per_scene=renders_per_scene,
        min_area=min_area,
        favour=tuple(favour),
        domain=domain,
        distractors=distractors,
        backdrop=backdrop,
    )
    settings = GeneratorSettings(favour=config.favour)  # checks the class names before any file is written
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    writer = CocoWriter(out, other=config.distractors > 0)
    manifest_path = out / MANIFEST
    done, written = _resume(out, config, writer)
    manifest: dict[str, Any] = {
        "dataset_version": DATASET_VERSION,
        "config": config.identity(),
        "catalogue": catalogue.describe(),
        "scenes": written,
    }
    todo = [i for i in range(scenes) if i not in done]
    rig_config = RigConfig(cameras=cameras, width=width, height=height, tilt_deg=config.tilt_deg)
    with open_scene(backend, BackendConfig(renderer=renderer), catalogue) as scene:
        if config.distractors and not hasattr(scene, "add_distractor"):
            raise SmartxError(f"--distractors needs a backend that can add them (pybullet); {backend} cannot")
        if config.backdrop != "plain" and not hasattr(scene, "set_backdrop"):
            raise SmartxError(
                f"--backdrop {config.backdrop} needs a backend that can draw one (pybullet); {backend} cannot"
            )
        manifest["renderer"] = scene.renderer
        writer.info = {
            "description": "smartx segmentation dataset",
            "version": DATASET_VERSION,
            "seed": seed,
            "backend": backend,
            "renderer": scene.renderer,
        }
        bar = _progress() if progress else None
        task = bar.add_task(f"dataset {out.name}", total=len(todo)) if bar else None
        if bar:
            bar.start()
        try:
            for n, i in enumerate(todo):
                manifest["scenes"][str(i)] = _write_scene(scene, writer, out, i, config, settings, rig_config)
                if (n + 1) % config.batch == 0 or n + 1 == len(todo):
                    writer.save()
                    _atomic_json(manifest_path, manifest)
                if bar and task is not None:  # task is None only without a bar
                    bar.advance(task)
        finally:
            if bar:
                bar.stop()
    if not (out / ANNOTATIONS).exists():
        writer.save()
    _atomic_json(manifest_path, manifest)
    return out / ANNOTATIONS


def _resume(out: Path, config: DatasetConfig, writer: CocoWriter) -> tuple[set[int], dict[str, Any]]:
    """What an earlier run of the same settings left in ``out``: the scenes already written
    (their images and annotations go back into ``writer``) and their manifest entries."""
    manifest_path = out / MANIFEST
    if not manifest_path.exists():
        return set(), {}
    old = read_json(manifest_path, "dataset manifest")
    if old.get("config") != config.identity():
        raise SmartxError(
            f"{out} holds a dataset made with other settings (see {MANIFEST}); use another --out"
        )
    scenes = old.get("scenes", {})
    if not isinstance(scenes, dict):
        raise SmartxError(f"{manifest_path}: scenes: expected an object; use another --out")
    done: set[int] = set()
    if (out / ANNOTATIONS).exists():
        coco, _ = load_coco(out)
        writer.images, writer.annotations = coco["images"], coco["annotations"]
        done = {im["scene"] for im in writer.images if "scene" in im}
    return done, scenes


def _write_scene(
    scene, writer: CocoWriter, out: Path, i: int, config: DatasetConfig, settings, rig_config
) -> dict[str, Any]:
    """Drop scene ``i``, write its SceneSpec and every render's views; returns its manifest entry."""
    from smartx.core.files import write_atomic
    from smartx.sim.camera import CameraRig
    from smartx.sim.distractors import drop_distractors
    from smartx.sim.generate import generate_scene, scene_seed

    level = config.levels[i % len(config.levels)]
    s = scene_seed(config.seed, i)
    spec = generate_scene(scene, level, s, settings, object_set=config.object_set)
    write_atomic(out / "scenes" / f"s{i:05d}.json", spec.to_json())  # without the distractors
    if config.distractors:
        drop_distractors(
            scene, np.random.default_rng(np.random.SeedSequence([config.seed, i, 0xD157])), config.distractors
        )
    rng = np.random.default_rng(np.random.SeedSequence([config.seed, i, 0x5E6]))
    per_scene_images = config.cameras * config.renders_per_scene
    for r in range(config.renders_per_scene):
        if config.backdrop == "random":
            from smartx.training.realism import random_backdrop

            scene.set_backdrop(
                *random_backdrop(np.random.default_rng(np.random.SeedSequence([config.seed, i, r, 0xBAC])))
            )
        if config.domain == "real":
            from smartx.training.realism import hand_placed_rig, real_view

            real = np.random.default_rng(np.random.SeedSequence([config.seed, i, r, 0x2EA1]))
            obs = scene.observe(hand_placed_rig(real, rig_config), random_lighting(real))
            obs = replace(obs, views=tuple(real_view(v, real) for v in obs.views))
        else:
            rig = CameraRig.build(rig_config, jitter=rng)
            obs = scene.observe(rig, random_lighting(rng))
        for k, view in enumerate(obs.views):
            image_id = i * per_scene_images + r * config.cameras + k + 1
            writer.add_view(
                image_id,
                f"s{i:05d}_r{r}_{view.name}",
                view,
                {**obs.object_classes, **dict.fromkeys(obs.distractors, OTHER)},
                config.min_area,
                scene=i,
                render=r,
                level=level,
                scene_seed=s,
            )
    return {
        "seed": s,
        "level": level,
        "objects": len(spec.objects),
        "removed": len(spec.removed),
        "spec_sha256": spec.sha256(),
    }


# ---------------------------------------------------------------- reading


def annotations_path(data: str | Path) -> Path:
    """A dataset folder (or its JSON) -> the COCO JSON; a one-line error when there is none."""
    data = Path(data)
    path = data if data.suffix == ".json" else data / ANNOTATIONS
    if not path.exists():
        if not data.exists():
            raise SmartxError(f"dataset {data} does not exist")
        raise SmartxError(
            f"{data} is not a smartx dataset: no {path.name} (make one with 'smartx make-dataset')"
        )
    return path


_INT, _NUM, _STR = {"type": "integer"}, {"type": "number"}, {"type": "string"}
_SIDE = {"type": "integer", "minimum": 1, "maximum": MAX_SIDE}
COCO_SCHEMA: dict[str, Any] = {  # what smartx reads of a COCO instance file, and its bounds
    "type": "object",
    "required": ["images", "annotations", "categories"],
    "properties": {
        "images": {
            "type": "array",
            "items": {
                "type": "object",
                "required": ["id", "file_name", "width", "height"],
                "properties": {
                    "id": _INT,
                    "file_name": _STR,
                    "depth_file": _STR,
                    "width": _SIDE,
                    "height": _SIDE,
                    "view": _STR,
                    "scene": _INT,
                    "render": _INT,
                    "intrinsics": {"type": "array", "items": _NUM, "minItems": 4, "maxItems": 4},
                    "T_world_cam": {
                        "type": "array",
                        "minItems": 4,
                        "maxItems": 4,
                        "items": {"type": "array", "items": _NUM, "minItems": 4, "maxItems": 4},
                    },
                },
            },
        },
        "annotations": {
            "type": "array",
            "items": {
                "type": "object",
                "required": ["id", "image_id", "category_id", "segmentation", "area", "iscrowd"],  # mask AP's
                "properties": {
                    "id": _INT,
                    "image_id": _INT,
                    "object_id": _INT,
                    "category_id": {"type": "integer", "minimum": 1, "maximum": OTHER_INDEX},
                    "segmentation": {
                        "type": "object",
                        "required": ["size", "counts"],
                        "properties": {
                            "size": {"type": "array", "items": _SIDE, "minItems": 2, "maxItems": 2},
                            "counts": {"type": "string", "pattern": "^[0-o]*$"},
                        },
                    },
                    "iscrowd": {"enum": [0, 1]},
                    "area": {"type": "number", "minimum": 0},
                    "bbox": {"type": "array", "items": _NUM, "minItems": 4, "maxItems": 4},
                },
            },
        },
        "categories": {
            "type": "array",
            "items": {"type": "object", "required": ["id", "name"], "properties": {"id": _INT, "name": _STR}},
        },
    },
}


def load_coco(data: str | Path) -> tuple[dict[str, Any], Path]:
    """The validated COCO dict and the folder its file names are relative to: the schema
    (``COCO_SCHEMA``), then what a schema cannot say (ids that refer, masks the size of their
    image; pycocotools refuses runs that do not cover the mask when it decodes one)."""
    from jsonschema import Draft202012Validator
    from jsonschema.exceptions import best_match

    from smartx.sim.frames import MAX_VIEW_PIXELS

    path = annotations_path(data)
    coco = read_json(path, "COCO annotations file")
    error = best_match(Draft202012Validator(COCO_SCHEMA).iter_errors(coco))
    if error is not None:
        raise SmartxError(f"{path}: {json_field(error.absolute_path)}: {error.message[:200]}")
    if not coco["images"]:
        raise SmartxError(f"{path}: the dataset has no images")
    names = {c["id"]: c["name"] for c in coco["categories"]}
    expected = dict(enumerate(class_names(), start=1))
    if names != expected and names != {**expected, OTHER_INDEX: OTHER}:
        raise SmartxError(
            f"{path}: categories differ from the catalogue's 27 classes (and {OTHER!r}, {OTHER_INDEX}, for distractors)"
        )
    top = OTHER_INDEX if OTHER_INDEX in names else NUM_CLASSES
    for i, a in enumerate(coco["annotations"]):
        if a["category_id"] > top:
            raise SmartxError(
                f"{path}: annotations[{i}].category_id: {a['category_id']} is not a category here"
            )
    sizes = {}
    for i, im in enumerate(coco["images"]):  # names from the file stay in its folder
        at = f"{path}: images[{i}]"
        if im["id"] in sizes:
            raise SmartxError(f"{at}.id: {im['id']} appears twice")
        if im["width"] * im["height"] > MAX_VIEW_PIXELS:
            raise SmartxError(f"{at}: {im['width']}x{im['height']} is more pixels than a view may have")
        sizes[im["id"]] = [im["height"], im["width"]]
        resolve_inside(path.parent, im["file_name"], f"{at}.file_name")
        if im.get("depth_file"):
            resolve_inside(path.parent, im["depth_file"], f"{at}.depth_file")
    for i, a in enumerate(coco["annotations"]):
        at = f"{path}: annotations[{i}]"
        if a["image_id"] not in sizes:
            raise SmartxError(f"{at}.image_id: no image has id {a['image_id']}")
        rle, size = a["segmentation"], sizes[a["image_id"]]
        if rle["size"] != size:
            raise SmartxError(f"{at}.segmentation.size: {rle['size']}, its image is {size}")
    return coco, path.parent


def _read_png(root: Path, image: dict[str, Any], field: str) -> np.ndarray:
    """A dataset image, sized from its header (the image entry's) before it is decoded."""
    from smartx.sim.frames import read_png

    path = resolve_inside(root, image.get(field), f"image {field}")
    return read_png(path, f"image {image.get('id')} {field}", (image["height"], image["width"]))


def read_rgb(root: Path, image: dict[str, Any]) -> np.ndarray:
    img = _read_png(root, image, "file_name")
    if img.ndim != 3 or img.dtype != np.uint8:
        raise SmartxError(
            f"image {image.get('file_name')}: expected 8-bit colour, got {img.dtype} {img.shape}"
        )
    return np.ascontiguousarray(img[..., 2::-1])  # BGR(A) -> RGB


def id_map(image: dict[str, Any], anns: list[dict[str, Any]]) -> np.ndarray:
    """(H, W) int32: index of the annotation covering each pixel in ``anns``, -1 none."""
    from pycocotools import mask as mask_util

    ids = np.full((image["height"], image["width"]), -1, np.int32)
    for k, a in enumerate(anns):
        try:
            ids[mask_util.decode(a["segmentation"]).astype(bool)] = k
        except ValueError as e:  # runs that do not add up to the mask's size
            raise SmartxError(f"annotation {a.get('id')}: segmentation: {e}") from None
    return ids


def group_annotations(coco: dict[str, Any]) -> dict[int, list[dict[str, Any]]]:
    by_image: dict[int, list[dict[str, Any]]] = {im["id"]: [] for im in coco["images"]}
    for a in coco["annotations"]:
        by_image.setdefault(a["image_id"], []).append(a)
    return by_image


def observations(data: str | Path) -> Iterator[tuple[list[dict[str, Any]], Observation]]:
    """Rebuild an Observation per (scene, render) — views with rgb, depth, ground-truth
    ids and cameras — so any Segmenter, the oracle included, can run on a dataset."""

    coco, root = load_coco(data)
    by_image = group_annotations(coco)
    groups: dict[Any, list[dict[str, Any]]] = {}
    for im in coco["images"]:
        groups.setdefault((im.get("scene", im["id"]), im.get("render", 0)), []).append(im)
    names = category_names()
    for key in sorted(groups, key=str):
        views, classes = [], {}
        for im in groups[key]:
            anns = by_image[im["id"]]
            ids = id_map(im, anns)
            seg = np.full(ids.shape, -1, np.int32)
            obj_ids = np.array([a.get("object_id", a["id"]) for a in anns], np.int32)
            seg[ids >= 0] = obj_ids[ids[ids >= 0]]
            for a in anns:
                classes[int(a.get("object_id", a["id"]))] = names[a["category_id"] - 1]
            depth = np.full(ids.shape, np.inf, np.float32)
            depth_path = (
                resolve_inside(root, im["depth_file"], "image depth_file") if im.get("depth_file") else None
            )
            if depth_path is not None and depth_path.exists():
                depth = mm_to_depth(_read_png(root, im, "depth_file"))
            fx, fy, cx, cy = im.get(
                "intrinsics", [im["width"], im["width"], im["width"] / 2, im["height"] / 2]
            )
            T = np.asarray(im.get("T_world_cam", np.eye(4)), dtype=np.float64)
            intr = Intrinsics(im["width"], im["height"], fx, fy, cx, cy)
            views.append(View(im.get("view", str(im["id"])), read_rgb(root, im), depth, seg, intr, T))
        others = tuple(sorted(k for k, name in classes.items() if name == OTHER))
        known = {k: name for k, name in classes.items() if name != OTHER}
        yield groups[key], Observation(tuple(views), "dataset", known, distractors=others)


# ---------------------------------------------------------------- training targets


@dataclass(frozen=True)
class TargetConfig:
    input_width: int = 384
    input_height: int = 288
    stride: int = 2  # targets at input size / stride: the network's output resolution
    sigma: float = 2.0  # centre Gaussian, output pixels
    small_area: float = 0.004  # instances under this fraction of the image get extra loss weight
    # Offsets of each pixel weigh (small_area x image / its instance's area) to this power,
    # within 1/4..4x: 0 is per pixel (a plate's 3,000 pixels outvote a spoon's 100); thin,
    # long objects are where the offsets fail (a spoon's votes miss its centre 3 times in 5).
    offset_balance: float = 0.0
    # Where an instance's centre is: "mass", its centre of mass; "inside", its pixel deepest
    # inside it (farthest from another id), less INSIDE_PULL per pixel from the centre of
    # mass. A spoon's centre of mass lies on its thin neck, where the heatmap seldom peaks.
    centre: str = "mass"


CENTRES = ("mass", "inside")
INSIDE_PULL = 0.1  # a pixel 10 px farther from the centre of mass wins only if 1 px deeper


def inside_centres(
    ids: np.ndarray, cx: np.ndarray, cy: np.ndarray, pull: float = INSIDE_PULL
) -> tuple[np.ndarray, np.ndarray]:
    """Each instance's pixel deepest inside it (the Euclidean distance to the nearest pixel
    of another id or outside the image) less ``pull`` times its distance from (cx, cy), its
    centre of mass. A convex object keeps (about) its centre of mass; a spoon's moves from
    the neck into the bowl. ``ids`` (h, w), -1 none; returns whole-pixel (x, y) per instance."""
    import cv2

    pad = np.pad(ids, 1, constant_values=-2)
    inner = pad[1:-1, 1:-1]
    edge = (
        (pad[:-2, 1:-1] != inner)
        | (pad[2:, 1:-1] != inner)
        | (pad[1:-1, :-2] != inner)
        | (pad[1:-1, 2:] != inner)
    )
    depth = cv2.distanceTransform((~edge).astype(np.uint8), cv2.DIST_L2, cv2.DIST_MASK_PRECISE)
    ys, xs = np.nonzero(ids >= 0)
    k = ids[ys, xs]
    score = depth[ys, xs] - pull * np.hypot(xs - cx[k], ys - cy[k])
    order = np.lexsort((-score, k))  # by instance, the best pixel first
    first = order[np.r_[True, k[order][1:] != k[order][:-1]]] if len(order) else order
    x, y = cx.copy(), cy.copy()
    x[k[first]], y[k[first]] = xs[first], ys[first]
    return x, y


@dataclass(frozen=True)
class AugmentConfig:
    hflip: float = 0.5
    vflip: float = 0.25
    zoom: float = 0.5  # probability of a zoom-in crop
    max_zoom: float = 1.35
    brightness: float = 0.25
    contrast: float = 0.25
    saturation: float = 0.25
    hue_deg: float = 4.0  # small: bowl, mug and plate differ little in colour
    noise: float = 3.0  # max Gaussian pixel noise, 0..255 scale
    height_noise_mm: float = 0.0  # max Gaussian noise on the height channel (a sensor's depth noise)


def _sample_ids(ids: np.ndarray, h: int, w: int) -> np.ndarray:
    """Nearest-neighbour resampling of an id map (exact centres, no label mixing)."""
    H, W = ids.shape
    rows = np.minimum(((np.arange(h) + 0.5) * H / h).astype(np.int64), H - 1)
    cols = np.minimum(((np.arange(w) + 0.5) * W / w).astype(np.int64), W - 1)
    return ids[rows[:, None], cols[None, :]]


def make_targets(
    ids: np.ndarray, classes: np.ndarray, crowd: np.ndarray, cfg: TargetConfig = TargetConfig()
) -> dict[str, np.ndarray]:
    """Semantic labels, per-pixel loss weights, centre heatmap and offsets from an id map.

    ``ids`` (h, w) int: instance index or -1; ``classes`` (n,) 1..27; ``crowd`` (n,) bool.
    Offsets are (dx, dy) to the instance's centre (``cfg.centre``: of mass, or deep inside
    it; rounded to a pixel) divided by OFFSET_SCALE.
    """
    from smartx.perception.segmentation.model import OFFSET_SCALE

    h, w = ids.shape
    n = len(classes)
    fg = ids >= 0
    safe = np.where(fg, ids, 0)
    semantic = np.zeros((h, w), np.int64)
    if n:
        semantic[fg] = classes[safe[fg]]
        semantic[fg & crowd[safe]] = IGNORE
    area = np.bincount(ids[fg], minlength=n).astype(np.float64) if n else np.zeros(0)
    yy, xx = np.mgrid[0:h, 0:w].astype(np.float32)
    cx = np.bincount(ids[fg], weights=xx[fg], minlength=n) / np.maximum(area, 1) if n else np.zeros(0)
    cy = np.bincount(ids[fg], weights=yy[fg], minlength=n) / np.maximum(area, 1) if n else np.zeros(0)
    weight = np.ones((h, w), np.float32)
    weight[fg] = 2.0
    small = area < cfg.small_area * h * w
    if n:
        weight[fg & small[safe]] = 4.0  # small objects: what gets missed first
        weight[semantic == IGNORE] = 0.0
    if n and cfg.centre == "inside":
        cx, cy = inside_centres(ids, cx, cy)
    # Centres sit on whole pixels so each heatmap peak is exactly 1 (the focal loss's positive).
    if n:
        cx = np.clip(np.round(cx), 0, w - 1)
        cy = np.clip(np.round(cy), 0, h - 1)
    center = np.zeros((h, w), np.float32)
    s = cfg.sigma
    r = int(3 * s)
    for k in range(n):
        if crowd[k] or area[k] == 0:
            continue
        x0, x1 = max(0, int(cx[k]) - r), min(w, int(cx[k]) + r + 1)
        y0, y1 = max(0, int(cy[k]) - r), min(h, int(cy[k]) + r + 1)
        g = np.exp(-((xx[y0:y1, x0:x1] - cx[k]) ** 2 + (yy[y0:y1, x0:x1] - cy[k]) ** 2) / (2 * s * s))
        np.maximum(center[y0:y1, x0:x1], g, out=center[y0:y1, x0:x1])
    offset = np.zeros((2, h, w), np.float32)
    valid = fg & (semantic != IGNORE)
    if n:
        offset[0][fg] = (cx[safe[fg]] - xx[fg]) / OFFSET_SCALE
        offset[1][fg] = (cy[safe[fg]] - yy[fg]) / OFFSET_SCALE
        offset[:, ~valid] = 0
    offset_weight = valid.astype(np.float32)
    if n and cfg.offset_balance:
        per_instance = np.clip(
            (cfg.small_area * h * w / np.maximum(area, 1)) ** cfg.offset_balance, 0.25, 4.0
        ).astype(np.float32)
        offset_weight[valid] = per_instance[safe[valid]]
    center_weight = np.ones((h, w), np.float32)
    if n:
        center_weight[fg & crowd[safe]] = 0.0
    return {
        "semantic": semantic,
        "weight": weight,
        "center": center[None],
        "center_weight": center_weight[None],
        "offset": offset,
        "offset_weight": offset_weight[None],
    }


@overload
def augment(
    rgb: np.ndarray,
    ids: np.ndarray,
    rng: np.random.Generator,
    cfg: AugmentConfig = ...,
    height: None = None,
) -> tuple[np.ndarray, np.ndarray]: ...
@overload
def augment(
    rgb: np.ndarray, ids: np.ndarray, rng: np.random.Generator, cfg: AugmentConfig, height: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]: ...
def augment(
    rgb: np.ndarray,
    ids: np.ndarray,
    rng: np.random.Generator,
    cfg: AugmentConfig = AugmentConfig(),
    height: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray] | tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Zoom-crop, flips and colour jitter; a ``height`` channel gets the same geometry
    (a pixel's height above the table does not change when the image is flipped or
    cropped) and is returned third."""
    import cv2

    h, w = ids.shape
    if rng.random() < cfg.zoom:
        z = rng.uniform(1.0, cfg.max_zoom)
        cw, ch = int(round(w / z)), int(round(h / z))
        x0, y0 = int(rng.integers(0, w - cw + 1)), int(rng.integers(0, h - ch + 1))
        rgb = cv2.resize(rgb[y0 : y0 + ch, x0 : x0 + cw], (w, h), interpolation=cv2.INTER_LINEAR)
        ids = _sample_ids(ids[y0 : y0 + ch, x0 : x0 + cw], h, w)
        if height is not None:
            height = cv2.resize(
                np.ascontiguousarray(height[y0 : y0 + ch, x0 : x0 + cw]),
                (w, h),
                interpolation=cv2.INTER_LINEAR,
            )
    if rng.random() < cfg.hflip:
        rgb, ids = rgb[:, ::-1], ids[:, ::-1]
        height = None if height is None else height[:, ::-1]
    if rng.random() < cfg.vflip:
        rgb, ids = rgb[::-1], ids[::-1]
        height = None if height is None else height[::-1]
    hsv = cv2.cvtColor(np.ascontiguousarray(rgb), cv2.COLOR_RGB2HSV).astype(np.float32)
    hsv[..., 0] = (hsv[..., 0] + rng.uniform(-cfg.hue_deg, cfg.hue_deg) / 2) % 180  # OpenCV hue is 0..180
    hsv[..., 1] *= rng.uniform(1 - cfg.saturation, 1 + cfg.saturation)
    rgb = cv2.cvtColor(np.clip(hsv, 0, 255).astype(np.uint8), cv2.COLOR_HSV2RGB).astype(np.float32)
    mean = rgb.mean()
    rgb = (rgb - mean) * rng.uniform(1 - cfg.contrast, 1 + cfg.contrast) + mean
    rgb = rgb * rng.uniform(1 - cfg.brightness, 1 + cfg.brightness)
    if cfg.noise:
        rgb = rgb + rng.normal(0, rng.uniform(0, cfg.noise), rgb.shape)
    out = np.clip(rgb, 0, 255).astype(np.uint8), np.ascontiguousarray(ids)
    if height is not None and cfg.height_noise_mm:
        from smartx.perception.segmentation.lite import HEIGHT_SCALE

        sigma = rng.uniform(0, cfg.height_noise_mm) / 1000 / HEIGHT_SCALE  # mm -> height units
        height = (height + rng.normal(0, sigma, height.shape)).astype(np.float32)
    return out if height is None else (*out, np.ascontiguousarray(height))


def noisy_depth(depth: np.ndarray, sigma_m: float, rng: np.random.Generator) -> np.ndarray:
    """``depth`` with Gaussian noise of ``sigma_m`` metres where it is finite (a depth
    sensor's noise, constant over the range; real ones grow with distance)."""
    out = depth.astype(np.float32, copy=True)
    seen = np.isfinite(out)
    out[seen] += rng.normal(0, sigma_m, int(seen.sum())).astype(np.float32)
    return out


def read_height(root: Path, image: dict[str, Any]) -> np.ndarray:
    """The height channel of a dataset view (its depth PNG, intrinsics and pose)."""

    from smartx.perception.segmentation.lite import height_channel

    if not image.get("depth_file"):
        raise SmartxError(f"image {image.get('file_name')} has no depth_file: an RGB-D model needs depth")
    png = _read_png(root, image, "depth_file")
    fx, fy, cx, cy = image["intrinsics"]
    return height_channel(mm_to_depth(png), fx, fy, cx, cy, np.asarray(image["T_world_cam"], np.float64))


class SegDataset:
    """A torch-style Dataset over a COCO folder, held in memory at network resolution.

    ``set_epoch`` reseeds the augmentation so a run is reproducible whatever the
    order the loader visits samples in.
    """

    def __init__(
        self,
        data: str | Path | list[str | Path] | tuple[str | Path, ...],
        target: TargetConfig = TargetConfig(),
        augment_config: AugmentConfig | None = None,
        seed: int = 0,
        progress: bool = False,
        depth: bool = False,
        crop: tuple[int, int] | None = None,
        other: bool = False,
    ):
        """``crop`` (width, height): each sample is a random window of that size of its
        (augmented) view at network resolution: cheaper steps at the same pixel scale.
        ``other``: the classes end with "other" even where no folder has distractors (a
        fine-tune of a checkpoint that has it keeps it)."""
        import cv2

        folders = list(data) if isinstance(data, (list, tuple)) else [data]
        if not folders:
            raise SmartxError("no training data given")
        seen: dict[Path, str | Path] = {}
        for d in folders:  # a folder given twice would be trained on twice as often as the others
            if (key := Path(d).resolve()) in seen:
                raise SmartxError(
                    f"--data {d}: the same folder as --data {seen[key]}; each dataset counts once"
                )
            seen[key] = d
        loaded = [load_coco(d) for d in folders]  # validate every folder before the slow part
        self.paths = [annotations_path(d) for d in folders]
        self.target = target
        self.augment_config = augment_config
        self.seed = seed
        self.epoch = 0
        w, h = target.input_width, target.input_height
        if crop is not None and not (0 < crop[0] <= w and 0 < crop[1] <= h):
            raise SmartxError(f"--crop {crop[0]}x{crop[1]} must fit inside the input size {w}x{h}")
        self.crop = crop
        self.images = [im for coco, _ in loaded for im in coco["images"]]
        # With distractors in any folder the network learns "other" as its last class.
        other = other or any(c["id"] == OTHER_INDEX for coco, _ in loaded for c in coco["categories"])
        self.num_classes = (OTHER_INDEX if other else NUM_CLASSES) + 1  # with background
        self.rgb = np.zeros((len(self.images), h, w, 3), np.uint8)
        self.ids = np.zeros((len(self.images), h, w), np.int16)
        # float16: 0.001 of a unit (0.1 mm) near the table, half the memory of float32
        self.height = np.zeros((len(self.images), h, w), np.float16) if depth else None
        self.classes: list[np.ndarray] = []
        self.crowd: list[np.ndarray] = []
        bar = _progress() if progress else None
        if bar:
            bar.start()
            task = bar.add_task("loading data", total=len(self.images))
        try:
            i = 0
            for coco, root in loaded:
                by_image = group_annotations(coco)
                for im in coco["images"]:
                    anns = by_image[im["id"]]
                    self.rgb[i] = cv2.resize(read_rgb(root, im), (w, h), interpolation=cv2.INTER_AREA)
                    self.ids[i] = _sample_ids(id_map(im, anns), h, w)
                    if self.height is not None:
                        self.height[i] = cv2.resize(
                            read_height(root, im), (w, h), interpolation=cv2.INTER_AREA
                        )
                    cls = np.array([a["category_id"] for a in anns], np.int64)
                    self.classes.append(cls)
                    # Crowd is decided at full size so it means the same as in evaluation.
                    self.crowd.append(np.array([bool(a.get("iscrowd", 0)) for a in anns], bool))
                    i += 1
                    if bar:
                        bar.advance(task)
        finally:
            if bar:
                bar.stop()

    def __len__(self) -> int:
        return len(self.images)

    def set_epoch(self, epoch: int) -> None:
        self.epoch = epoch

    def __getitem__(self, i: int) -> dict[str, Any]:
        import torch

        rgb, ids = self.rgb[i], self.ids[i].astype(np.int64)
        height = None if self.height is None else self.height[i].astype(np.float32)
        rng = np.random.default_rng(np.random.SeedSequence([self.seed, self.epoch, i]))
        if self.augment_config is not None:
            if height is None:
                rgb, ids = augment(rgb, ids, rng, self.augment_config)
            else:
                rgb, ids, height = augment(rgb, ids, rng, self.augment_config, height)
        if self.crop is not None:
            (cw, ch), (h, w) = self.crop, ids.shape
            x0, y0 = int(rng.integers(0, w - cw + 1)), int(rng.integers(0, h - ch + 1))
            rgb, ids = rgb[y0 : y0 + ch, x0 : x0 + cw], ids[y0 : y0 + ch, x0 : x0 + cw]
            height = None if height is None else height[y0 : y0 + ch, x0 : x0 + cw]
        s = self.target.stride
        ids = _sample_ids(ids, ids.shape[0] // s, ids.shape[1] // s) if s > 1 else ids
        t = make_targets(ids, self.classes[i], self.crowd[i], self.target)
        sample = {k: torch.from_numpy(np.ascontiguousarray(v)) for k, v in t.items()}
        sample["image"] = torch.from_numpy(np.ascontiguousarray(rgb)).permute(2, 0, 1)
        if height is not None:
            sample["height"] = torch.from_numpy(height)[None]
        return sample

    def class_pixel_counts(self) -> np.ndarray:
        counts = np.zeros(self.num_classes, np.int64)
        for ids, cls in zip(self.ids, self.classes):
            fg = ids >= 0
            counts[0] += (~fg).sum()
            if len(cls):
                counts += np.bincount(cls[ids[fg]], minlength=self.num_classes)
        return counts


# ---------------------------------------------------------------- synthetic views


def synthetic_observation(
    rng: np.random.Generator, objects: int = 6, width: int = 320, height: int = 240, cameras: int = 2
) -> Observation:
    """Coloured boxes and discs on a grey table: a simulator-free stand-in for tests and
    smoke runs. Each object's class sets its colour, so the task is learnable."""
    import cv2

    from smartx.catalogue.classes import classes
    from smartx.sim.camera import intrinsics_for

    cls = rng.integers(1, NUM_CLASSES + 1, size=objects)
    shapes = [
        (rng.uniform(0.15, 0.85), rng.uniform(0.15, 0.85), rng.uniform(0.05, 0.12), rng.integers(0, 2))
        for _ in range(objects)
    ]
    views = []
    for c in range(cameras):
        rgb = np.full((height, width, 3), 110, np.uint8) + rng.integers(0, 8, (height, width, 1)).astype(
            np.uint8
        )
        seg = np.full((height, width), -1, np.int32)
        depth = np.full((height, width), 0.55, np.float32)
        for k, (x, y, s, kind) in enumerate(shapes):
            x, y = (x + rng.normal(0, 0.02)) * width, (y + rng.normal(0, 0.02)) * height
            r = int(s * min(width, height))
            m = np.zeros((height, width), np.uint8)
            if kind:
                cv2.circle(m, (int(x), int(y)), r, 1, -1)
            else:
                cv2.rectangle(m, (int(x - r), int(y - 0.6 * r)), (int(x + r), int(y + 0.6 * r)), 1, -1)
            m = m.astype(bool)
            colour = np.array(classes()[cls[k] - 1].rgb) * 255
            rgb[m] = np.clip(colour + rng.normal(0, 6, 3), 0, 255).astype(np.uint8)
            seg[m] = k
            depth[m] = 0.5 - 0.005 * k
        views.append(View(f"cam{c}", rgb, depth, seg, intrinsics_for(width, height, 70.0), np.eye(4)))
    names = class_names()
    return Observation(
        tuple(views), renderer="synthetic", object_classes={k: names[cls[k] - 1] for k in range(objects)}
    )


def write_synthetic_dataset(
    out: str | Path,
    scenes: int,
    seed: int,
    objects: int = 6,
    width: int = 320,
    height: int = 240,
    min_area: int = 30,
) -> Path:
    """A COCO dataset of ``synthetic_observation`` scenes, in the same layout as make_dataset."""
    out = Path(out)
    rng = np.random.default_rng(seed)
    writer = CocoWriter(out, info={"description": "smartx synthetic segmentation dataset", "seed": seed})
    for i in range(scenes):
        obs = synthetic_observation(rng, objects, width, height)
        for k, view in enumerate(obs.views):
            writer.add_view(
                i * len(obs.views) + k + 1,
                f"s{i:05d}_r0_{view.name}",
                view,
                obs.object_classes,
                min_area,
                scene=i,
                render=0,
                level="synthetic",
            )
    return writer.save()
