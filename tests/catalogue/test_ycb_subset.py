"""The embedded YCB subset: derived by `smartx assets build`, checked against its manifest."""

import os
import shutil
import subprocess
import sys

import numpy as np
import pytest

from smartx.catalogue import classes as catalogue_module
from smartx.catalogue.build import build_subset
from smartx.catalogue.classes import SUBSET, Catalogue, classes, resolve_catalogue
from smartx.catalogue.ycb_subset import verify_subset
from smartx.core.errors import SmartxError
from smartx.sim.camera import CameraRig
from smartx.sim.config import BackendConfig, RigConfig
from smartx.sim.scene import ObjectSpec, SceneSpec, open_scene

MAX_BYTES = 15_000_000


def smartx(*args: str, env: dict | None = None) -> subprocess.CompletedProcess:
    env = {**(os.environ if env is None else env), "COLUMNS": "250"}  # rich wraps table cells otherwise
    return subprocess.run(
        [sys.executable, "-m", "smartx.cli", *args], capture_output=True, text=True, env=env
    )


def test_the_committed_subset_matches_its_manifest_and_fits_the_budget():
    assert verify_subset(SUBSET) == []
    manifest = (SUBSET / "manifest.json").read_text()
    assert all(c.folder in manifest for c in classes())
    total = sum(p.stat().st_size for p in SUBSET.rglob("*") if p.is_file())
    assert total <= MAX_BYTES, f"{total / 1e6:.1f} MB"
    assert "CC BY 4.0" in (SUBSET / "ATTRIBUTION.md").read_text()


def _triangles(path) -> set:
    """A visual.obj's triangles as sets of vertex positions, whatever the vertex order."""
    verts, tris = [], set()
    for line in path.read_text().splitlines():
        if line.startswith("v "):
            verts.append(line.split()[1:4])
        elif line.startswith("f "):
            tris.add(tuple(sorted(tuple(verts[int(t.split("/")[0]) - 1]) for t in line.split()[1:4])))
    return tris


@pytest.mark.slow
def test_building_from_the_full_meshes_gives_the_committed_subset(ycb, tmp_path):
    """Byte for byte on the kind of machine that built the subset (an Intel CPU with
    AVX-512). On others fast-simplification lists the same triangles in another vertex
    order and a few seam vertices take another of their coinciding UVs (an AMD EPYC
    without AVX-512): the geometry, hulls, sizes and textures still agree exactly."""
    build_subset(ycb, tmp_path / "subset")
    built = sorted(
        p.relative_to(tmp_path / "subset") for p in (tmp_path / "subset").rglob("*") if p.is_file()
    )
    committed = sorted(p.relative_to(SUBSET) for p in SUBSET.rglob("*") if p.is_file())
    assert built == committed
    for rel in built:
        mine, theirs = tmp_path / "subset" / rel, SUBSET / rel
        if rel.name == "visual.obj" and mine.read_bytes() != theirs.read_bytes():
            assert _triangles(mine) == _triangles(theirs), rel
        elif rel.name != "manifest.json":  # the manifest lists the visual meshes' checksums
            assert mine.read_bytes() == theirs.read_bytes(), rel


@pytest.mark.slow
def test_a_scene_renders_the_same_from_the_subset_and_from_the_full_meshes(ycb):
    spec = SceneSpec(
        objects=(
            ObjectSpec("mug", (0.0, 0.0, 0.05), (0.0, 0.0, 0.0, 1.0)),
            ObjectSpec("cracker_box", (0.12, 0.05, 0.11), (0.0, 0.0, 0.0, 1.0)),
            ObjectSpec("banana", (-0.1, -0.08, 0.03), (0.0, 0.0, 0.0, 1.0)),
        ),
        object_set="ycb",
        level="custom",
    )
    rig = CameraRig.build(RigConfig(cameras=2))
    rgb = []
    for cat in (Catalogue("ycb"), resolve_catalogue(ycb)):
        with open_scene("pybullet", BackendConfig(), cat) as scene:
            scene.load(spec)
            rgb.append(np.stack([v.rgb for v in scene.observe(rig).views]))
    assert rgb[0].std() > 10  # something textured is in view
    # One derivation: zero pixels apart where the subset was built; elsewhere a few seam
    # vertices take another UV (0.36% of the pixels differ on an AMD EPYC).
    differ = (rgb[0] != rgb[1]).any(-1)
    assert differ.mean() < 0.01


def _copy_assets(tmp_path):
    root = tmp_path / "assets"
    shutil.copytree(SUBSET, root / "ycb_subset")
    return root


def test_a_damaged_subset_file_is_named_and_refused(tmp_path, monkeypatch):
    root = _copy_assets(tmp_path)
    obj = root / "ycb_subset" / "025_mug" / "visual.obj"
    obj.write_bytes(obj.read_bytes()[: obj.stat().st_size * 9 // 10])  # cut to 90 %
    env = {**os.environ, "SMARTX_ASSETS": str(root)}
    env.pop("SMARTX_YCB_ROOT", None)
    res = smartx("assets", "check", env=env)
    assert res.returncode == 2
    assert (
        "025_mug/visual.obj: size" in res.stdout and res.stderr.strip() == "error: 1 damaged object(s): mug"
    )
    monkeypatch.setattr(catalogue_module, "SUBSET", root / "ycb_subset")
    catalogue_module._subset_geometry.cache_clear()
    try:
        with pytest.raises(SmartxError, match="025_mug/visual.obj is damaged"):
            Catalogue("ycb").geometry("mug")
        assert Catalogue("ycb").geometry("banana").visual_mesh.is_file()  # the others still load
    finally:
        catalogue_module._subset_geometry.cache_clear()


def test_a_damaged_file_under_a_ycb_root_is_named(ycb, tmp_path):
    root = tmp_path / "ycb"
    root.mkdir()
    for c in classes():
        (root / c.folder).symlink_to(ycb / c.folder)
    (root / "025_mug").unlink()
    shutil.copytree(ycb / "025_mug", root / "025_mug")
    obj = root / "025_mug" / "google_16k" / "textured.obj"
    obj.write_bytes(obj.read_bytes()[: obj.stat().st_size * 9 // 10])
    res = smartx("assets", "check", "--ycb-root", str(root))
    assert res.returncode == 2 and "025_mug/google_16k/textured.obj: sha256" in res.stdout
    with pytest.raises(SmartxError, match="textured.obj does not match the checksum"):
        catalogue_module._ycb_geometry(root.resolve(), catalogue_module.class_by_name("mug"))


def test_a_scene_runs_only_on_the_object_set_it_was_made_with():
    from smartx.catalogue.classes import check_scene_objects

    check_scene_objects(Catalogue("ycb"), "ycb", "s.json")
    with pytest.raises(SmartxError, match="made with proxy objects.*add --objects proxy"):
        check_scene_objects(Catalogue("ycb"), "proxy", "s.json")
    with pytest.raises(SmartxError, match="drop --objects proxy"):
        check_scene_objects(Catalogue("proxy"), "ycb", "s.json")
