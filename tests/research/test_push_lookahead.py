"""scripts/push_lookahead.py: the twin of a push, and what the report makes of twins."""

import importlib.util
import json
import math
from pathlib import Path

import numpy as np
import pytest

from smartx.sim.scene import Push


@pytest.fixture(scope="module")
def lookahead():
    spec = importlib.util.spec_from_file_location(
        "push_lookahead", Path(__file__).parents[2] / "research" / "push_lookahead.py"
    )
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_a_twin_is_moved_sideways_and_turned_a_little(lookahead):
    push = Push(start=(0.1, -0.2), angle=math.pi / 2, distance=0.1, height=0.02)
    t = lookahead.twin(push)
    # pushing along +y, sideways is -x; the rest of the push is kept
    assert t.start == pytest.approx((0.1 - lookahead.TWIN_SHIFT_M, -0.2))
    assert t.angle == pytest.approx(math.pi / 2 + math.radians(lookahead.TWIN_TURN_DEG))
    assert (t.distance, t.height) == (push.distance, push.height)


def test_the_twin_report_picks_by_the_twin_and_checks_repeats(lookahead, tmp_path, capsys):
    def cand(name, errors):
        return {"name": name, "push": {}, "tp": 10, "fp": errors, "fn": 0}

    # look 1: the twins rank the randoms as they do themselves; look 2: the other way round
    looks = [
        [cand("random0", 1), cand("random1", 3), cand("twin0", 0), cand("twin1", 4), cand("again0", 1)],
        [cand("random0", 2), cand("random1", 0), cand("twin0", 0), cand("twin1", 3), cand("again0", 5)],
    ]
    (tmp_path / "s.json").write_text(json.dumps({"states": [{"cands": c} for c in looks]}))
    lookahead._twin_report(tmp_path)
    out = capsys.readouterr().out
    assert "in 2 looks" in out
    assert "same errors in 50% of 2 looks" in out  # look 2's repeat differs
    assert "whose twin did best    errors 1.50" in out  # look 1 picks random0 (1), look 2 random0 (2)
    assert "(oracle)          errors 0.50" in out  # the best randoms: 1 and 0
    pairs = np.array(
        [(-1, -2), (1, 2), (1, -1), (-1, 2)], float
    )  # errors and twins' minus the look's random mean
    assert f"{np.corrcoef(pairs[:, 0], pairs[:, 1])[0, 1]:+.2f}" in out


def test_a_push_patch_is_in_the_push_frame(lookahead):
    from smartx.sim.camera import TopDownGrid

    grid = TopDownGrid()
    z = {k: np.zeros(grid.shape, np.float32) for k in ("total", "seg", "obj")}
    z["height"] = np.zeros(grid.shape, np.float32)
    # a block 10 cm beyond the start along a push towards +y, 3 cm to the push's left (-x)
    r, c, inside = grid.cells(np.array([[0.1 - 0.03, -0.1 + 0.10]]))
    assert inside.all()
    z["height"][r[0], c[0]] = 0.05
    push = {"start": [0.1, -0.1], "angle": math.pi / 2, "distance": 0.08}
    patch = lookahead.push_patch(z, push, grid)
    assert patch.shape == (5, len(lookahead.PATCH_ALONG), len(lookahead.PATCH_ACROSS))
    along, across = np.unravel_index(np.argmax(patch[3]), patch[3].shape)
    assert lookahead.PATCH_ALONG[along] == pytest.approx(0.10, abs=0.006)
    assert lookahead.PATCH_ACROSS[across] == pytest.approx(0.03, abs=0.006)  # +across is the push's left
    corridor = patch[4]
    assert corridor[lookahead.PATCH_ALONG <= 0.1].any() and not corridor[lookahead.PATCH_ALONG > 0.101].any()


def test_a_look_picture_is_written(lookahead, tmp_path):
    import cv2

    from smartx.sim.camera import TopDownGrid

    grid = TopDownGrid()
    maps = {k: np.zeros(grid.shape, np.float32) for k in ("total", "seg", "obj", "height", "objmap")}
    np.savez_compressed(tmp_path / "s_d0.npz", **maps)
    push = {"start": [0.0, 0.0], "angle": 0.0, "distance": 0.1, "height": 0.015}
    cands = [{"name": n, "push": push, "tp": 5, "fp": e, "fn": 0} for n, e in (("random0", 1), ("twin0", 2))]
    (tmp_path / "s.json").write_text(
        json.dumps({"states": [{"depth": 0, "tp": 5, "fp": 1, "fn": 1, "cands": cands}]})
    )
    lookahead.picture(tmp_path, "s", 0, tmp_path / "look.png")
    img = cv2.imread(str(tmp_path / "look.png"))
    assert img.shape == (grid.shape[0], 2 * grid.shape[1] + 6, 3)
    assert (img[:, : grid.shape[1]] > 0).any()  # the arrow and the label are drawn
    with pytest.raises(SystemExit, match="no look at depth 1"):
        lookahead.picture(tmp_path, "s", 1, tmp_path / "none.png")


def test_twin_piles_measure_how_far_apart_the_objects_came_to_rest(lookahead, tmp_path):
    def cand(name, errors, x):
        return {
            "name": name,
            "push": {},
            "tp": 5,
            "fp": errors,
            "fn": 0,
            "positions": {"0": [x, 0.0, 0.0], "1": [0.3, 0.1, 0.0]},
        }

    looks = [
        [cand("random0", 1, 0.100), cand("twin0", 1, 0.101)],  # piles 1 mm apart, the same errors
        [cand("random0", 2, 0.100), cand("twin0", 3, 0.150)],  # 5 cm apart, other errors
    ]
    (tmp_path / "s.json").write_text(json.dumps({"states": [{"cands": c} for c in looks]}))
    apart = lookahead._twin_piles(tmp_path)
    assert [round(d, 4) for d, _ in apart] == [0.001, 0.05]
    assert [same for _, same in apart] == [True, False]
