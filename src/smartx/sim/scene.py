"""Backend-agnostic scene data and the Scene protocol every simulator plugin implements.

Frames: world z is up, the table top is the plane z = 0 and the clutter is centred on
the world origin. Quaternions are (x, y, z, w). Object ids are the positions of the
objects in the SceneSpec they were loaded from and stay fixed for the scene's life.
"""

from __future__ import annotations

import hashlib
import json
import math
from collections import Counter
from dataclasses import asdict, dataclass, field
from functools import cache
from pathlib import Path
from typing import Any, Literal, Protocol, overload, runtime_checkable

import numpy as np

from smartx.core.errors import SmartxError
from smartx.sim.config import BackendConfig

SCHEMA_VERSION = 1


@dataclass(frozen=True)
class Workspace:
    """The table area that counts: objects outside it are off the table."""

    size_x: float = 1.5
    size_y: float = 1.0

    def contains(self, x: float, y: float, z: float, margin: float = 0.0) -> bool:
        return abs(x) <= self.size_x / 2 - margin and abs(y) <= self.size_y / 2 - margin and z > -0.05


@dataclass(frozen=True)
class ObjectSpec:
    class_name: str
    position: tuple[float, float, float]
    quaternion: tuple[float, float, float, float]


@dataclass(frozen=True)
class DistractorSpec:
    """A body outside the catalogue (``sim/distractors.py``): the recipe that rebuilds its mesh
    exactly (``shape``, ``dims`` as ``distractors.DIMS`` says, ``rgba``) and its pose (the
    mesh's centre of mass). GROUND TRUTH of no count: scoring ignores it."""

    shape: str
    dims: tuple[float, ...]
    rgba: tuple[float, float, float, float]
    position: tuple[float, float, float]
    quaternion: tuple[float, float, float, float]

    def recipe(self):
        from smartx.sim.distractors import DistractorRecipe

        return DistractorRecipe(self.shape, self.dims, self.rgba)


@dataclass(frozen=True)
class RemovedObject:
    class_name: str
    position: tuple[float, float, float]
    reason: str


@dataclass(frozen=True)
class SceneSpec:
    """A settled clutter: loads into any backend and gives the same placement."""

    objects: tuple[ObjectSpec, ...]
    workspace: Workspace = Workspace()
    level: str = "custom"
    seed: int | None = None
    object_set: str = "proxy"
    backend: str = "pybullet"  # the backend that settled it
    generator: dict[str, Any] = field(default_factory=dict)
    removed: tuple[RemovedObject, ...] = ()
    schema_version: int = SCHEMA_VERSION
    name: str | None = None  # a label for reports (imported or hand-built clutters); not part of sha256
    # bodies outside the catalogue (generate-scenes --distractors), in id order from DISTRACTOR_IDS
    distractors: tuple[DistractorSpec, ...] = ()

    def ground_truth_counts(self) -> dict[str, int]:
        return dict(sorted(Counter(o.class_name for o in self.objects).items()))

    def _data(self, with_name: bool = True) -> dict[str, Any]:
        data = asdict(self)
        if data["name"] is None or not with_name:  # unnamed scenes keep the files (and hashes) they had
            del data["name"]
        if not data["distractors"]:  # and scenes without distractors theirs
            del data["distractors"]
        return data

    def to_json(self) -> str:
        return json.dumps(_rounded(self._data()), indent=1, sort_keys=True) + "\n"

    def sha256(self) -> str:
        """The clutter's identity: renaming a scene keeps its hash, hence its episode seeds and result keys."""
        text = json.dumps(_rounded(self._data(with_name=False)), indent=1, sort_keys=True) + "\n"
        return hashlib.sha256(text.encode()).hexdigest()

    @staticmethod
    def from_json(text: str | bytes, source: str = "scene") -> SceneSpec:
        """Parse and validate: the JSON Schema (``scene_schema()``), then what a schema
        cannot say. Every problem is a one-line ``SmartxError`` naming ``source`` and the field."""
        from smartx.core.safe_io import loads_json

        data = loads_json(text, source)
        version = data.get("schema_version")
        if isinstance(version, int) and not isinstance(version, bool) and version > SCHEMA_VERSION:
            raise SmartxError(
                f"{source}: schema_version {version} is newer than this smartx reads ({SCHEMA_VERSION}); upgrade smartx"
            )
        _check_schema(data, source)
        ws = Workspace(**data.get("workspace", {}))
        _check_physics(data, ws, source)
        from smartx.catalogue.classes import class_by_name

        for i, o in enumerate(data["objects"]):
            try:
                class_by_name(o["class_name"])
            except SmartxError as e:
                raise SmartxError(f"{source}: objects[{i}].class_name: {e}") from None
        _check_apart(data["objects"], source)
        return SceneSpec(
            objects=tuple(
                ObjectSpec(o["class_name"], _vec(o["position"], 3), _vec(o["quaternion"], 4))
                for o in data["objects"]
            ),
            workspace=ws,
            level=data.get("level", "custom"),
            seed=data.get("seed"),
            object_set=data.get("object_set", "proxy"),
            backend=data.get("backend", "pybullet"),
            generator=dict(data.get("generator", {})),
            removed=tuple(
                RemovedObject(r["class_name"], _vec(r["position"], 3), r["reason"])
                for r in data.get("removed", [])
            ),
            schema_version=data["schema_version"],
            name=data.get("name"),
            distractors=tuple(
                DistractorSpec(
                    d["shape"],
                    tuple(float(v) for v in d["dims"]),
                    _vec(d["rgba"], 4),
                    _vec(d["position"], 3),
                    _vec(d["quaternion"], 4),
                )
                for d in data.get("distractors", [])
            ),
        )

    @staticmethod
    def load(path: str | Path) -> SceneSpec:
        from smartx.core.safe_io import regular_file

        path = regular_file(path, "scene file")
        try:
            if path.stat().st_size > MAX_SCENE_BYTES:
                raise SmartxError(
                    f"{path}: {path.stat().st_size} bytes is too large for a scene file (at most {MAX_SCENE_BYTES})"
                )
            data = path.read_bytes()
        except OSError as e:
            raise SmartxError(f"{path}: cannot be read ({e.strerror})") from None
        return SceneSpec.from_json(data, source=str(path))


MAX_OBJECTS = 50  # the schema's objects.maxItems; the densest level has 20
MAX_SCENE_BYTES = 16 * 2**20  # a 50-object scene is ~10 kB
MAX_HEIGHT = 2.0  # metres above the table: higher is no settled clutter
QUATERNION_TOLERANCE = 1e-3  # |q| - 1: files round each component to 1e-7


def scene_schema() -> dict[str, Any]:
    """The SceneSpec format as a JSON Schema (draft 2020-12), shipped in the package."""
    from importlib.resources import files

    return json.loads(files("smartx.sim").joinpath("scene.schema.json").read_text())


@cache
def _validator():
    from jsonschema import Draft202012Validator

    schema = scene_schema()
    Draft202012Validator.check_schema(schema)
    return Draft202012Validator(schema)


def _check_schema(data: dict, source: str) -> None:
    from jsonschema.exceptions import best_match

    from smartx.core.safe_io import json_field

    error = best_match(_validator().iter_errors(data))
    if error is None:
        return
    message = error.message
    if error.validator == "additionalProperties":  # name the field rather than quote the rule
        allowed = set(error.schema.get("properties", {}))
        unknown = sorted(k for k in error.instance if k not in allowed)
        message = f"unknown field{'s' if len(unknown) > 1 else ''} {', '.join(map(repr, unknown))} (known: {', '.join(sorted(allowed))})"
    elif error.validator in ("minItems", "maxItems") and list(error.absolute_path) == ["objects"]:
        message = f"{len(error.instance)} objects; a scene holds 1 to {MAX_OBJECTS}"
    raise SmartxError(f"{source}: {json_field(error.absolute_path)}: {message[:300]}")


def _check_physics(data: dict, ws: Workspace, source: str) -> None:
    """What the schema cannot say: finite numbers (JSON readers accept NaN and Infinity),
    unit quaternions, objects on the table and not above it."""
    for name in ("size_x", "size_y"):
        if not math.isfinite(getattr(ws, name)):
            raise SmartxError(f"{source}: workspace.{name}: must be finite, got {getattr(ws, name)}")
    ws = Workspace(*_rounded([float(ws.size_x), float(ws.size_y)]))
    for group in ("objects", "removed", "distractors"):
        for i, o in enumerate(data.get(group, [])):
            where = f"{source}: {group}[{i}]"
            for key in ("position",) if group == "removed" else ("position", "quaternion"):
                if not all(math.isfinite(v) for v in o[key]):
                    raise SmartxError(f"{where}.{key}: must be finite numbers, got {o[key]}")
            if group == "removed":
                continue
            norm = math.sqrt(sum(v * v for v in o["quaternion"]))
            if abs(norm - 1.0) > QUATERNION_TOLERANCE:
                raise SmartxError(
                    f"{where}.quaternion: must have unit length (x, y, z, w), got length {norm:.6g}"
                )
            x, y, z = _rounded([float(v) for v in o["position"]])  # as to_json writes it: what loads, reloads
            if not ws.contains(x, y, z) or z > MAX_HEIGHT:
                raise SmartxError(
                    f"{where}.position: ({x:g}, {y:g}, {z:g}) is off the table "
                    f"(|x| <= {ws.size_x / 2:g}, |y| <= {ws.size_y / 2:g}, -0.05 < z <= {MAX_HEIGHT:g})"
                )
            if group == "distractors":
                _check_recipe(o, where)


def _check_recipe(d: dict, where: str) -> None:
    """A distractor's dims are finite and, for a hull, span a volume (the schema checks counts and ranges)."""
    if not all(math.isfinite(v) for v in d["dims"]):
        raise SmartxError(f"{where}.dims: must be finite numbers")
    if d["shape"] == "hull":
        points = np.reshape(np.asarray(d["dims"], float), (-1, 3))
        if np.linalg.matrix_rank(points - points.mean(axis=0), tol=1e-4) < 3:
            raise SmartxError(f"{where}.dims: the hull's points lie in a plane or a line: no solid")


OVERLAP = 0.25  # of the thinner object's smallest side: centres closer than this interpenetrate


def _check_apart(objects: list[dict], source: str) -> None:
    """No two objects start inside each other: one centre within a quarter of the thinner
    object's smallest side of another's cannot be a resting clutter (it would count twice)."""
    import numpy as np

    from smartx.catalogue.classes import class_by_name

    if len(objects) < 2:
        return
    centres = np.array([o["position"] for o in objects], float)
    thin = np.array([min(class_by_name(o["class_name"]).extents) for o in objects])
    gaps = np.linalg.norm(centres[:, None] - centres[None], axis=2)
    limit = OVERLAP * np.minimum(thin[:, None], thin[None])
    np.fill_diagonal(gaps, np.inf)
    close = np.argwhere(gaps < limit)
    if len(close):
        i, j = sorted(close[0].tolist())
        raise SmartxError(
            f"{source}: objects[{i}] and objects[{j}] ({objects[i]['class_name']}, {objects[j]['class_name']}) "
            f"start {1000 * gaps[i, j]:.1f} mm apart: inside each other; move them apart"
        )


@overload
def _vec(value: Any, n: Literal[3]) -> tuple[float, float, float]: ...


@overload
def _vec(value: Any, n: Literal[4]) -> tuple[float, float, float, float]: ...
def _vec(value: Any, n: int) -> tuple[float, ...]:
    if len(value) != n:
        raise ValueError(f"expected {n} numbers, got {len(value)}")
    return tuple(float(v) for v in value)


def _rounded(value: Any) -> Any:
    """Round floats so files are stable and readable (0.1 µm, 1e-7 of a quaternion)."""
    if isinstance(value, float):
        return round(value, 7)
    if isinstance(value, dict):
        return {k: _rounded(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_rounded(v) for v in value]
    return value


@dataclass(frozen=True)
class ObjectState:
    id: int
    class_name: str
    position: tuple[float, float, float]
    quaternion: tuple[float, float, float, float]


@dataclass(frozen=True)
class Intrinsics:
    width: int
    height: int
    fx: float
    fy: float
    cx: float  # pixel-index convention: the centre of pixel u is at u
    cy: float


@dataclass(frozen=True, eq=False)
class View:
    """One camera's picture. Camera frame is OpenCV's: x right, y down, z forward."""

    name: str
    rgb: np.ndarray  # (H, W, 3) uint8
    depth: np.ndarray  # (H, W) float32 metres along the optical axis; inf where nothing
    seg: np.ndarray  # (H, W) int32 object ids, -1 background. GROUND TRUTH: datasets, scoring, oracle only
    intrinsics: Intrinsics
    T_world_cam: np.ndarray  # (4, 4)


@dataclass(frozen=True, eq=False)
class Observation:
    views: tuple[View, ...]
    renderer: str
    # GROUND TRUTH (object id -> class name): for datasets, scoring and the oracle only.
    object_classes: dict[int, str] = field(default_factory=dict)
    # GROUND TRUTH: the ids in ``View.seg`` of bodies outside the catalogue (distractors)
    distractors: tuple[int, ...] = ()

    def view(self, name: str) -> View:
        for v in self.views:
            if v.name == name:
                return v
        raise KeyError(name)


@dataclass(frozen=True)
class Lighting:
    """A directional light; datasets vary it so the segmenter does not overfit one look."""

    direction: tuple[float, float, float] = (0.4, -0.3, 1.0)  # towards the light, world frame
    ambient: float = 0.6
    diffuse: float = 0.5
    specular: float = 0.1


@dataclass(frozen=True)
class Push:
    """Closed gripper descends at ``start`` (x, y), moves ``distance`` along ``angle``, lifts."""

    start: tuple[float, float]
    angle: float  # radians, from world +x towards +y
    distance: float
    height: float = 0.015  # fingertip height above the table while pushing, before validity clearance

    @property
    def direction(self) -> tuple[float, float]:
        return (float(np.cos(self.angle)), float(np.sin(self.angle)))

    @property
    def end(self) -> tuple[float, float]:
        dx, dy = self.direction
        return (self.start[0] + dx * self.distance, self.start[1] + dy * self.distance)

    def to_dict(self, *, rounded: bool = False) -> dict[str, Any]:
        """The push as JSON, in the table frame (metres, radians from +x towards +y).

        Exact (episode records): the numbers as made, to the last bit, so ``from_dict``
        gives this push back and replays the episode (rounded, a push sends the clutter
        elsewhere); ``end`` is for reading only. ``rounded`` (``smartx recognise``'s
        proposal, for people and robots): fewer digits and the unit ``direction``."""
        end = [round(v, 5) for v in self.end]
        if rounded:
            return {
                "start": [round(v, 5) for v in self.start],
                "direction": [round(v, 6) for v in self.direction],
                "angle": round(self.angle, 6),
                "distance": round(self.distance, 5),
                "end": end,
                "height": round(self.height, 5),
            }
        return {
            "start": [float(v) for v in self.start],
            "angle": float(self.angle),
            "distance": float(self.distance),
            "height": float(self.height),
            "end": end,
        }

    @staticmethod
    def from_dict(data: dict[str, Any], source: str = "push") -> Push:
        """The push ``to_dict`` wrote (``end`` and ``direction`` are derived, so not read);
        no ``height``: the default."""
        try:
            x, y = data["start"]
            height = {"height": float(data["height"])} if "height" in data else {}
            return Push(
                start=(float(x), float(y)),
                angle=float(data["angle"]),
                distance=float(data["distance"]),
                **height,
            )
        except (KeyError, TypeError, ValueError) as e:
            raise SmartxError(f"{source}: not a push ({type(e).__name__}: {e})") from None


@dataclass(frozen=True)
class PushResult:
    executed: bool
    reason: str = ""  # why not, when not executed
    settle_steps: int = 0


@runtime_checkable
class Scene(Protocol):
    """A simulated table with objects, cameras and a pushing robot."""

    backend: str
    renderer: str

    def load(self, spec: SceneSpec) -> None:
        """Reset to an empty table and place the spec's objects at rest at their poses."""

    def add_object(
        self,
        class_name: str,
        position: tuple[float, float, float],
        quaternion: tuple[float, float, float, float],
    ) -> int:
        """Add one free object; returns its id (the next index)."""
        ...

    def set_walls(self, region: tuple[float, float, float, float] | None, height: float = 0.3) -> None:
        """Temporary walls around (xmin, ymin, xmax, ymax); None removes them."""

    def step(self, steps: int) -> None:
        """Advance the physics a number of steps."""

    def settle(self) -> int:
        """Step until every object is slower than the threshold (or the cap); returns steps."""
        ...

    def remove_objects(self, ids: list[int]) -> None: ...

    def object_states(self) -> tuple[ObjectState, ...]:
        """Every object still in the scene."""
        ...

    def observe(self, rig: Any, lighting: Lighting | None = None) -> Observation:
        """Render every camera of a ``camera.CameraRig`` (RGB, metric depth, object ids)."""
        ...

    def push(self, push: Push) -> PushResult:
        """Execute a push and settle; an impossible push is reported, never raised."""
        ...

    def close(self) -> None: ...

    def __enter__(self) -> Scene: ...

    def __exit__(self, *exc: object) -> None: ...


def ground_truth_counts(scene: Scene, workspace: Workspace | None = None) -> dict[str, int]:
    """Class name → count of the objects in the scene now, inside ``workspace`` if given
    (GROUND TRUTH: scoring only)."""
    states = [s for s in scene.object_states() if workspace is None or workspace.contains(*s.position)]
    return dict(sorted(Counter(s.class_name for s in states).items()))


def spec_from_states(states: tuple[ObjectState, ...], base: SceneSpec) -> SceneSpec:
    from dataclasses import replace

    # Rounded as files hold them, so a spec explored at once is the one its file reloads:
    # the simulation amplifies a difference of 1e-8 m into another episode.
    objs = tuple(
        ObjectSpec(s.class_name, tuple(_rounded(s.position)), tuple(_rounded(s.quaternion))) for s in states
    )
    return replace(base, objects=objs)


def distractor_from_state(recipe: Any, state: ObjectState) -> DistractorSpec:
    """A distractor's recipe (``distractors.DistractorRecipe``) at the pose it rests at,
    rounded as files hold them (as ``spec_from_states``: a spec is the one its file reloads)."""
    return DistractorSpec(
        recipe.shape,
        tuple(_rounded(recipe.dims)),
        tuple(_rounded(recipe.rgba)),
        tuple(_rounded(state.position)),
        tuple(_rounded(state.quaternion)),
    )


def open_scene(
    backend: str = "pybullet", config: BackendConfig | None = None, catalogue: Any = None
) -> Scene:
    """Create a scene from the ``smartx.backends`` entry point named ``backend``."""
    from smartx.catalogue.classes import resolve_catalogue
    from smartx.core.plugins import load

    factory = load("backend", backend)
    return factory(config or BackendConfig(), catalogue or resolve_catalogue())
