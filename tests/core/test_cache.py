"""The cache folder: SMARTX_CACHE, else the platform's user cache folder (platformdirs)."""

from pathlib import Path

from smartx.catalogue.classes import cache_dir
from smartx.catalogue.fetch import default_root
from smartx.core.checks import cache_root


def test_smartx_cache_wins_and_the_platform_folder_is_the_default(tmp_path, monkeypatch):
    from platformdirs import user_cache_path

    monkeypatch.setenv("SMARTX_CACHE", str(tmp_path / "c"))
    monkeypatch.delenv("SMARTX_YCB_ROOT", raising=False)
    assert cache_root() == cache_dir() == tmp_path / "c" and default_root() == tmp_path / "c" / "ycb"
    monkeypatch.delenv("SMARTX_CACHE")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))  # where platformdirs looks on Linux
    assert cache_root() == user_cache_path("smartx", appauthor=False) == tmp_path / "xdg" / "smartx"
    assert default_root() == tmp_path / "xdg" / "smartx" / "ycb"
    monkeypatch.setenv("SMARTX_CACHE", "~/elsewhere")
    assert cache_root() == Path.home() / "elsewhere"
