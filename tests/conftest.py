import os
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
SHARED = REPO.parent / "shared"


def ycb_root() -> Path | None:
    root = Path(os.environ.get("SMARTX_YCB_ROOT", SHARED / "ycb"))
    return root if (root / "002_master_chef_can").is_dir() else None


@pytest.fixture
def ycb():
    root = ycb_root()
    if root is None:
        pytest.skip("no YCB root (set SMARTX_YCB_ROOT)")
    return root


@pytest.fixture(autouse=True)
def _cache(tmp_path_factory, monkeypatch):
    # One mesh cache for the session, unless the caller set one (CI keeps it in the checkout).
    if "SMARTX_CACHE" not in os.environ:
        monkeypatch.setenv("SMARTX_CACHE", str(tmp_path_factory.getbasetemp() / "cache"))


@pytest.hookimpl(trylast=True)  # after pytest has grouped the items by their module-scoped parameters
def pytest_collection_modifyitems(items):
    # PyBullet's EGL plugin renders black once MuJoCo's EGL context ran in the process
    # (docs/limits.md): the backend contract's mujoco cases run after every other test, so
    # test_backend_contract.py[mujoco] never renders before test_pybullet.py or the pybullet cases.
    def mujoco_case(item) -> bool:
        callspec = getattr(item, "callspec", None)
        return callspec is not None and callspec.params.get("backend") == "mujoco"

    items.sort(key=mujoco_case)  # stable: everything else keeps its order
