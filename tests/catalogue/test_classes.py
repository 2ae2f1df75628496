"""The catalogue: 27 classes, the embedded subset by default, proxies on request."""

import pytest

from smartx.catalogue.classes import NUM_CLASSES, SUBSET, classes, resolve_catalogue
from smartx.core.errors import SmartxError


def test_catalogue_has_27_classes_indexed_1_to_27():
    cs = classes()
    assert len(cs) == NUM_CLASSES == 27
    assert [c.index for c in cs] == list(range(1, 28))
    assert len({c.name for c in cs}) == 27
    assert all(c.mass > 0 and all(e > 0 for e in c.extents) for c in cs)


def test_no_ycb_root_means_the_embedded_subset(monkeypatch):
    monkeypatch.delenv("SMARTX_YCB_ROOT", raising=False)
    cat = resolve_catalogue(None)
    assert cat.object_set == "ycb" and cat.ycb_root is None and "embedded" in cat.describe()
    g = cat.geometry("master_chef_can")
    assert g.visual_mesh.is_file() and g.texture.is_file() and len(g.collision_pieces()) >= 1
    assert g.visual_mesh.is_relative_to(SUBSET)


def test_proxies_only_when_asked_for(monkeypatch):
    monkeypatch.delenv("SMARTX_YCB_ROOT", raising=False)
    cat = resolve_catalogue(None, "proxy")
    assert cat.object_set == "proxy"
    with pytest.raises(SmartxError, match="--objects must be one of"):
        resolve_catalogue(None, "lego")
    g = cat.geometry("master_chef_can")
    assert g.primitive == "cylinder" and g.visual_mesh is None


def test_ycb_root_without_meshes_is_a_clear_error(tmp_path):
    with pytest.raises(SmartxError, match="no google_16k/textured.obj"):
        resolve_catalogue(tmp_path)
