"""``smartx frames import``: the intrinsics layouts recorders write, and bad input as one line."""

from __future__ import annotations

import json

import cv2
import numpy as np
import pytest
from support import cli_code

from smartx.core.errors import SmartxError
from smartx.sim.frames import FRAMES_FILE, read_frames
from smartx.sim.frames_import import import_pairs, read_intrinsics
from smartx.sim.scene import Intrinsics

EXPECT = Intrinsics(64, 48, 50.0, 51.0, 31.5, 23.5)
LAYOUTS = [
    {"width": 64, "height": 48, "fx": 50, "fy": 51, "cx": 31.5, "cy": 23.5},
    {"width": 64, "height": 48, "fx": 50, "fy": 51, "ppx": 31.5, "ppy": 23.5},  # RealSense
    {"width": 64, "height": 48, "K": [[50, 0, 31.5], [0, 51, 23.5], [0, 0, 1]]},
    {
        "width": 64,
        "height": 48,
        "camera_matrix": {"rows": 3, "cols": 3, "data": [50, 0, 31.5, 0, 51, 23.5, 0, 0, 1]},
    },
    {"width": 64, "height": 48, "intrinsic_matrix": [50, 0, 0, 0, 51, 0, 31.5, 23.5, 1]},  # Open3D
]


@pytest.mark.parametrize("layout", LAYOUTS)
def test_intrinsics_layouts(layout, tmp_path):
    (tmp_path / "i.json").write_text(json.dumps(layout))
    assert read_intrinsics(tmp_path / "i.json") == EXPECT


def _pairs(folder, n=1, scale=0.001):
    folder.mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng(0)
    for k in range(n):
        cv2.imwrite(str(folder / f"f{k}-color.png"), rng.integers(0, 255, (48, 64, 3), np.uint8))
        depth = np.full((48, 64), round(0.8 / scale), np.uint16)
        depth[0, 0] = 0
        cv2.imwrite(str(folder / f"f{k}-depth.png"), depth)
    (folder / "i.json").write_text(json.dumps(LAYOUTS[0]))


def test_depth_scale_and_one_look(tmp_path):
    _pairs(tmp_path / "src", scale=0.0001)  # tenths of a millimetre
    assert import_pairs(tmp_path / "src", tmp_path / "out", tmp_path / "src" / "i.json", 0.0001) == [
        tmp_path / "out"
    ]
    doc = json.loads((tmp_path / "out" / FRAMES_FILE).read_text())
    assert doc["views"][0]["intrinsics"] == {
        "width": 64,
        "height": 48,
        "fx": 50.0,
        "fy": 51.0,
        "cx": 31.5,
        "cy": 23.5,
    }
    mm = cv2.imread(str(tmp_path / "out" / doc["views"][0]["depth"]), cv2.IMREAD_UNCHANGED)
    assert mm[1, 1] == 800 and mm[0, 0] == 0  # millimetres; no reading stays none


def _lonely(src):
    (src / "f0-depth.png").unlink()


def _bad_intrinsics(src):
    (src / "i.json").write_text(json.dumps({"width": 64, "height": 48, "fx": 50}))


def _wrong_size(src):
    cv2.imwrite(str(src / "f0-color.png"), np.zeros((10, 10, 3), np.uint8))


@pytest.mark.parametrize(
    "damage, extra, message",
    [
        (_lonely, [], "f0-color.png has no f0-depth.png"),
        (_bad_intrinsics, [], "i.json: missing fy, cx, cy"),
        (_wrong_size, [], "is 10x10, the intrinsics say 64x48"),
        (lambda s: None, ["--depth-scale", "0"], "--depth-scale must be in (0, 1]"),
        (lambda s: None, ["--depth-scale", "1"], "depths beyond 65 m"),
    ],
)
def test_bad_imports_are_one_line_and_write_nothing(damage, extra, message, tmp_path, capsys):
    src = tmp_path / "src"
    _pairs(src)
    damage(src)
    code = cli_code(["frames", "import", src, tmp_path / "out", "--intrinsics", src / "i.json", *extra])
    err = capsys.readouterr().err
    assert code == 2 and message in err and "Traceback" not in err
    assert not (tmp_path / "out").exists() or not any((tmp_path / "out").iterdir())


def test_a_pose_less_folder_of_random_depth_says_no_table(tmp_path):
    src = tmp_path / "src"
    _pairs(src)
    out = tmp_path / "out"
    import_pairs(src, out, src / "i.json", 0.001)
    with pytest.raises(SmartxError, match=r"views\[0\]\.depth: found no table with objects on it"):
        read_frames(out)
