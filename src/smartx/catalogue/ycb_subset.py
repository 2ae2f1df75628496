"""Deriving what smartx renders and simulates from a YCB ``google_16k`` tree.

One function, ``derive_object``, turns a class's raw files into the run-time set:

    visual.obj + visual.mtl   the mesh centred on its bounding box, decimated to
                              ``VISUAL_FACES`` faces, UVs kept
    texture_map.png           the texture as published (lossless: renders and segmenter
                              scores stay the same; re-encoding made it larger)
    collision.obj             the convex pieces, one ``o`` group each, as hulls
    meta.json                 half extents and the centre that was subtracted

It serves both object sources: the cache built from ``--ycb-root`` meshes and the
embedded subset under ``assets/ycb_subset/`` (``smartx assets build``), so the two hold
byte-identical files. Every output is text with fixed number formats or a copied PNG,
and nothing carries a time stamp: the same input gives the same bytes.

``catalogue.build.build_subset`` derives all 27 classes plus ``manifest.json`` (the sha256 of every
derived file and of the raw files it came from) and the attribution. ``verify_subset``
checks a folder against its manifest and names any damaged file.
"""

from __future__ import annotations

import json
import shutil
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import cast

import numpy as np

from smartx.core.errors import SmartxError
from smartx.core.files import file_sha256, write_atomic

VISUAL_FACES = 2000  # decimation target: renders ~3x faster, looks nearly the same
DERIVE_VERSION = 2  # bump when derived files change; part of cache keys and the manifest
MANIFEST = "manifest.json"
ATTRIBUTION = "ATTRIBUTION.md"
OBJECT_FILES = ("visual.obj", "visual.mtl", "texture_map.png", "collision.obj", "meta.json")
RAW_FILES = ("textured.obj", "texture_map.png", "textured_vhacd.obj")

ATTRIBUTION_TEXT = """\
# Attribution

The meshes and textures in this folder are derived from the **YCB Object and Model Set**
(`google_16k` scans) by `smartx assets build`: each mesh is centred on its bounding box
and decimated to {faces} faces, its texture is re-encoded losslessly, and its convex
collision pieces come from the set's `textured_vhacd.obj`.

The YCB models are licensed under the Creative Commons Attribution 4.0 International
licence (CC BY 4.0, https://creativecommons.org/licenses/by/4.0/). Cite:

> B. Calli, A. Walsman, A. Singh, S. Srinivasa, P. Abbeel and A. M. Dollar,
> "Benchmarking in Manipulation Research: Using the Yale-CMU-Berkeley Object and Model
> Set", IEEE Robotics & Automation Magazine 22(3), 2015, pp. 36-52.
>
> B. Calli, A. Singh, A. Walsman, S. Srinivasa, P. Abbeel and A. M. Dollar,
> "The YCB Object and Model Set: Towards Common Benchmarks for Manipulation Research",
> International Conference on Advanced Robotics (ICAR), 2015.

Project page: https://www.ycbbenchmarks.com/. `classes.csv` (class indices, masses, flat
colours and proxy sizes) is smartx's own. `manifest.json` lists the sha256 of every
file here and of the raw files each was derived from.
"""


@dataclass(frozen=True)
class Damage:
    """A file that does not match its manifest."""

    path: str  # relative to the checked folder
    problem: str  # missing | size | sha256


# ---------------------------------------------------------------- one object


def derive_object(src: Path, out: Path) -> None:
    """Derive one class's run-time files from its ``google_16k`` folder into ``out``.

    Written into a temporary sibling and renamed: a half-derived folder is never visible.
    An ``out`` that already exists is replaced.
    """
    import trimesh

    try:
        mesh = cast(trimesh.Trimesh, trimesh.load(src / "textured.obj", force="mesh", process=False))
        verts = np.asarray(mesh.vertices, dtype=np.float64)
        faces = np.asarray(mesh.faces)
    except Exception as e:  # a truncated or malformed OBJ
        raise SmartxError(f"{src / 'textured.obj'}: cannot read the mesh ({e})") from None
    if len(verts) < 4 or len(faces) < 4:
        raise SmartxError(
            f"{src / 'textured.obj'}: no usable mesh ({len(verts)} vertices, {len(faces)} faces)"
        )
    lo, hi = verts.min(0), verts.max(0)
    centre = (lo + hi) / 2
    uv = getattr(mesh.visual, "uv", None)
    new_v, new_f, new_uv = _decimate(verts - centre, faces, uv, VISUAL_FACES)
    vhacd = src / "textured_vhacd.obj"
    pieces = read_obj_pieces(vhacd) if vhacd.exists() else _compute_vhacd(src / "textured.obj")
    pieces = [p - centre for p in pieces]
    texture = src / "texture_map.png"

    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(dir=out.parent, prefix=f".{out.name}."))
    try:
        tmp.chmod(0o755)  # mkdtemp makes it private; a shared cache must be readable by all
        _write_obj(tmp / "visual.obj", new_v, new_f, new_uv, "texture_map.png" if texture.exists() else None)
        if texture.exists():
            _copy_texture(texture, tmp / "texture_map.png")
        write_atomic(tmp / "collision.obj", hull_obj_text(pieces))
        meta = {
            "half_extents": [round(float(v), 6) for v in (hi - lo) / 2],
            "centre": [round(float(v), 6) for v in centre],
        }
        write_atomic(tmp / "meta.json", json.dumps(meta, indent=1) + "\n")
        if out.exists():
            shutil.rmtree(out)
        tmp.rename(out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise


def _copy_texture(src: Path, dst: Path) -> None:
    """The published PNG, byte for byte, once it is known to decode."""
    import cv2
    import numpy as np

    data = src.read_bytes()
    if cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_UNCHANGED) is None:
        raise SmartxError(f"{src}: cannot read the texture")
    write_atomic(dst, data)


def _decimate(verts, faces, uv, target):
    if len(faces) <= target:
        return verts, faces, uv
    import fast_simplification

    # without return_collapses it returns the two arrays only
    new_v, new_f = cast(
        tuple[np.ndarray, np.ndarray],
        fast_simplification.simplify(verts, faces, target_reduction=1 - target / len(faces)),
    )
    new_uv = None
    if uv is not None and len(uv) == len(verts):
        from scipy.spatial import cKDTree  # pyright: ignore[reportAttributeAccessIssue]  (compiled, no stub)

        # Decimation moves vertices; each keeps the UV of the nearest original vertex.
        _, idx = cKDTree(verts).query(new_v)
        new_uv = np.asarray(uv)[idx]
    return new_v, new_f, new_uv


def _write_obj(path: Path, verts, faces, uv, texture_name: str | None) -> None:
    lines = []
    if texture_name:
        write_atomic(path.parent / "visual.mtl", f"newmtl material_0\nKd 1 1 1\nmap_Kd {texture_name}\n")
        lines += ["mtllib visual.mtl", "usemtl material_0"]
    # 10 µm and 1e-5 of a texture: below anything a 640x480 render resolves, 15 % smaller.
    lines += [f"v {x:.5f} {y:.5f} {z:.5f}" for x, y, z in verts]
    if uv is not None:
        lines += [f"vt {u:.5f} {v:.5f}" for u, v in uv]
        lines += [f"f {a + 1}/{a + 1} {b + 1}/{b + 1} {c + 1}/{c + 1}" for a, b, c in faces]
    else:
        lines += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in faces]
    write_atomic(path, "\n".join(lines) + "\n")


def hull_obj_text(pieces: list[np.ndarray]) -> str:
    """Convex pieces as one OBJ, one ``o`` group a piece, each with its hull's faces.

    pybullet turns such a file given to ``createCollisionShape`` into a compound of one
    convex hull per group; ``read_obj_pieces`` reads the vertex sets back for MuJoCo.
    """
    from scipy.spatial import ConvexHull

    lines, offset = [], 1
    for i, piece in enumerate(pieces):
        piece = np.round(piece, 6)
        faces = ConvexHull(piece, qhull_options="QJ").simplices  # QJ: flat pieces hull too
        lines.append(f"o piece_{i}")
        lines += [f"v {x:.6f} {y:.6f} {z:.6f}" for x, y, z in piece]
        lines += [f"f {a + offset} {b + offset} {c + offset}" for a, b, c in faces]
        offset += len(piece)
    return "\n".join(lines) + "\n"


def read_obj_pieces(path: Path) -> list[np.ndarray]:
    """Vertex sets of each ``o``/``g`` group of an OBJ (convex decomposition output)."""
    verts: list[list[float]] = []
    groups: list[set[int]] = [set()]
    try:
        for line in Path(path).read_text().splitlines():
            if line.startswith("v "):
                verts.append([float(t) for t in line.split()[1:4]])
            elif line.startswith(("o ", "g ")):
                if groups[-1]:
                    groups.append(set())
            elif line.startswith("f "):
                groups[-1].update(int(t.split("/")[0]) - 1 for t in line.split()[1:])
        v = np.asarray(verts, dtype=np.float64)
        pieces = [v[sorted(g)] for g in groups if len(g) >= 4]
    except (ValueError, IndexError, UnicodeDecodeError) as e:
        raise SmartxError(f"{path}: not a readable OBJ ({e})") from None
    if not pieces:
        raise SmartxError(f"{path}: no convex piece with 4 or more vertices")
    return pieces


def _compute_vhacd(obj: Path) -> list[np.ndarray]:
    """Convex decomposition with pybullet's V-HACD, for meshes shipped without one."""
    import pybullet as p

    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "vhacd.obj"
        cid = p.connect(p.DIRECT)
        try:
            p.vhacd(str(obj), str(out), str(Path(tmp) / "log.txt"), physicsClientId=cid)
        finally:
            p.disconnect(cid)
        return read_obj_pieces(out)


# ---------------------------------------------------------------- the subset


def read_manifest(folder: Path) -> dict:
    from smartx.core.safe_io import read_json

    path = Path(folder) / MANIFEST
    try:
        data = read_json(path, "asset manifest")
        files = data["files"]
        if not isinstance(files, dict):
            raise TypeError("files is not an object")
    except SmartxError as e:
        if path.exists():
            raise SmartxError(f"{e} (not a smartx asset manifest)") from None
        raise SmartxError(
            f"{path}: missing (the embedded YCB subset is incomplete; rebuild it with 'smartx assets build')"
        ) from None
    except (ValueError, KeyError, TypeError) as e:
        raise SmartxError(f"{path}: not a smartx asset manifest ({e})") from None
    return data


def verify_files(folder: Path, expected: dict[str, dict], names: list[str] | None = None) -> list[Damage]:
    """Files under ``folder`` that are missing or differ from ``expected`` (manifest entries)."""
    damaged = []
    for rel in names if names is not None else sorted(expected):
        entry, path = expected[rel], Path(folder) / rel
        if not path.is_file():
            damaged.append(Damage(rel, "missing"))
        elif "bytes" in entry and path.stat().st_size != entry["bytes"]:
            damaged.append(Damage(rel, "size"))
        elif file_sha256(path) != entry["sha256"]:
            damaged.append(Damage(rel, "sha256"))
    return damaged


def verify_subset(folder: Path) -> list[Damage]:
    return verify_files(folder, read_manifest(folder)["files"])
