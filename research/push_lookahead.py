"""How much could a better choice of push gain, and can the perception tell which push?

A diagnostic for issue #13 (pybullet only): along smart's path through each scene, at each
of the first ``--depth`` looks, the simulator's state is saved and several candidate
pushes are each made from it (smart's, smart-stack's, sce-random's and ``--random``
random ones, edge-safe as every strategy's), looked at and scored; then the state is
restored and smart's push followed. Ground truth is used for SCORING ONLY. ``report``
compares the errors left (FP + FN) after smart's push, the random candidates' mean, the
best candidate (a one-step oracle), and candidates picked by quantities of the
perception before the push: the mean uncertainty over the push's corridor and a
leave-one-scene-out ridge regression on 12 such quantities. With ``--twins`` every random
candidate also gets a twin (its start moved ``TWIN_SHIFT_M`` sideways, its angle turned
``TWIN_TURN_DEG``) and the first is made a second time unchanged: ``report`` then says how
far a push's outcome repeats for a push almost like it, which bounds what any model of a
push's effect could predict, and how far apart a push and its twin leave the objects (so
whether a twin's other errors come from another pile or from the segmenter seeing much the
same pile otherwise); and each candidate starts from the scene loaded anew with the
pushes so far made again, because pybullet's ``restoreState`` does not repeat a push
exactly (the same push twice from one restored state can leave other errors). (``restoreState`` restores
poses and speeds, not the dynamics pybullet changes to freeze a body that fell off the
table; the edge rule makes that rare.)

    python research/push_lookahead.py collect --out look cal/*/*.json   # 43 scenes: 18 min as two processes (the list split in two)
    python research/push_lookahead.py report look
    python research/push_lookahead.py collect --twins --depth 2 --out twins cal/*/*.json   # 43 scenes: 24 min as two processes
    python research/push_lookahead.py value twins   # a push-value CNN on those looks' patches, scored leave scenes out
    python research/push_lookahead.py picture twins hard_23_scene_0000 --depth 0 --out look.png
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

import numpy as np


def corridor_offsets(
    grid, distance: float, half_width: float = 0.025, ahead: float = 0.05, behind: float = 0.01
) -> tuple[np.ndarray, np.ndarray]:
    """Sample points of a push's corridor in its own frame (metres, along and across): the
    gripper's path from ``behind`` the start to ``ahead`` beyond the end, 2 x ``half_width`` wide."""
    t = np.arange(-behind, distance + ahead + 1e-9, grid.resolution, dtype=np.float32)
    n = np.arange(-half_width, half_width + 1e-9, grid.resolution, dtype=np.float32)
    tt, nn = np.meshgrid(t, n, indexing="ij")
    return tt.ravel(), nn.ravel()


def corridor_means(values: np.ndarray, grid, starts: np.ndarray, angles: np.ndarray, offsets) -> np.ndarray:
    """Mean of ``values`` (rows, cols) over each push's corridor, cells off the grid 0;
    ``starts`` (N, 2) world xy, ``angles`` (N,) radians from +x towards +y."""
    t, n = offsets
    cos, sin = np.cos(angles)[:, None], np.sin(angles)[:, None]
    x = starts[:, :1] + t[None] * cos - n[None] * sin
    y = starts[:, 1:] + t[None] * sin + n[None] * cos
    rows, cols, inside = grid.cells(np.stack([x.ravel(), y.ravel()], axis=1))
    v = np.zeros(rows.shape, np.float32)
    v[inside] = values[rows[inside], cols[inside]]
    return v.reshape(len(angles), -1).mean(axis=1)


TWIN_SHIFT_M = 0.005
TWIN_TURN_DEG = 2.0


def twin_name(name: str) -> str:
    """The twin's candidate name of random candidate ``name`` (random3 -> twin3)."""
    return f"twin{name[len('random') :]}"


def _looks(folder: Path):
    """Each collected look: (scene tag, state, its candidates that were made and scored)."""
    for f in sorted(folder.glob("*.json")):
        for s in json.loads(f.read_text())["states"]:
            yield f.stem, s, [c for c in s["cands"] if c.get("tp") is not None]


def twin(push):
    """A push almost like ``push``: its start moved sideways, its direction turned a little."""
    from dataclasses import replace

    a = push.angle
    start = (push.start[0] - TWIN_SHIFT_M * math.sin(a), push.start[1] + TWIN_SHIFT_M * math.cos(a))
    return replace(push, start=start, angle=a + math.radians(TWIN_TURN_DEG))


FEATURES = [
    "u_mean",
    "u_max",
    "useg_mean",
    "uobj_mean",
    "h_max",
    "h_std",
    "occupied",
    "objects",
    "one_view_objects",
    "min_agreement",
    "distance",
    "u_sum",
]


def collect(out: Path, files: list[str], depth: int, n_random: int, twins: bool = False) -> None:
    import pybullet as pb

    from smartx.decision.propose import choose_push, perceive
    from smartx.decision.strategies.registry import create_strategy
    from smartx.episode.explorer import Explorer
    from smartx.episode.loop import EpisodeConfig
    from smartx.scoring.metrics import score_counts
    from smartx.sim.scene import SceneSpec

    out.mkdir(parents=True, exist_ok=True)
    for f in files:
        tag = f"{Path(f).parent.name}_{Path(f).stem}"
        if (out / f"{tag}.json").exists():  # resumable: a scene is written once, whole
            continue
        spec = SceneSpec.load(f)
        ex = Explorer(spec, EpisodeConfig(strategy="smart", pictures=False, seed=0, budget=8))
        look = ex.reset()
        sc, gt, conf = ex.scene, ex.ground_truth, ex.strategy_config
        named = {n: create_strategy(n, conf) for n in ("smart", "smart-stack", "sce-random")}
        rand = create_strategy("random", conf)
        states, done = [], []
        for d in range(depth):
            before = score_counts(look.counts, gt)
            saved = None if twins else pb.saveState(physicsClientId=sc.cid)

            def restore():
                if twins:  # the scene loaded again and the pushes so far made again: repeats where restoreState does not
                    sc.load(spec)
                    for p in done:
                        sc.push(p)
                else:
                    pb.restoreState(saved, physicsClientId=sc.cid)

            cands = [
                (n, choose_push(look, s, np.random.default_rng(1000 + d), tuple(done)).decision.push)
                for n, s in named.items()
            ]
            randoms = [
                (
                    f"random{i}",
                    choose_push(look, rand, np.random.default_rng(d * 100 + i), tuple(done)).decision.push,
                )
                for i in range(n_random)
            ]
            cands += randoms
            if twins:
                cands += [(twin_name(name), twin(push)) for name, push in randoms if push is not None]
                cands += [("again0", randoms[0][1])] if randoms and randoms[0][1] is not None else []
            results, follow = [], None
            for name, push in cands:
                if push is None:
                    results.append({"name": name, "push": None})
                    continue
                restore()
                if not sc.push(push).executed:
                    results.append({"name": name, "push": None})
                    continue
                after = perceive(
                    sc.observe(ex.rig),
                    spec.workspace,
                    ex.segmenter,
                    ex.recognition_config,
                    ex.uncertainty_config,
                    ex.grid,
                )
                s = score_counts(after.counts, gt)
                results.append(
                    {
                        "name": name,
                        "push": {
                            "start": list(push.start),
                            "angle": push.angle,
                            "distance": push.distance,
                            "height": push.height,
                        },
                        "tp": s.tp,
                        "fp": s.fp,
                        "fn": s.fn,
                    }
                )
                if twins:  # where the objects came to rest (GROUND TRUTH, analysis only): do twins leave other piles?
                    results[-1]["positions"] = {str(o.id): list(o.position) for o in sc.object_states()}
                if name == "smart":
                    follow = (after, None if twins else pb.saveState(physicsClientId=sc.cid), push)
            grid = ex.grid
            objmap = np.zeros(grid.shape, np.int16)
            objects = []
            for k, o in enumerate(look.recognition.objects):
                r, c, inside = grid.cells(o.points[:, :2])
                objmap[r[inside], c[inside]] = k + 1
                objects.append(
                    {
                        "class": o.class_name,
                        "views": o.views,
                        "agreement": float(o.agreement),
                        "score": float(o.score),
                    }
                )
            u = look.uncertainty
            np.savez_compressed(
                out / f"{tag}_d{d}.npz",
                total=u.total,
                seg=u.seg,
                obj=u.obj,
                height=look.height_map,
                objmap=objmap,
            )
            states.append(
                {
                    "depth": d,
                    "tp": before.tp,
                    "fp": before.fp,
                    "fn": before.fn,
                    "cands": results,
                    "objects": objects,
                }
            )
            print(tag, d, [(r["name"], r.get("fp", 0) + r.get("fn", 0)) for r in results], flush=True)
            if follow is None:
                break
            look, state, push = follow
            done.append(push)
            if twins:
                restore()
            else:
                pb.restoreState(state, physicsClientId=sc.cid)
        ex.close()
        tmp = out / f"{tag}.json.tmp"
        tmp.write_text(json.dumps({"scene": f, "gt": gt, "states": states}))
        tmp.replace(out / f"{tag}.json")


def _features(z, push: dict, objects: list[dict], grid) -> np.ndarray:
    t, n = corridor_offsets(grid, push["distance"], 0.025, 0.05)
    a = push["angle"]
    x = push["start"][0] + t * math.cos(a) - n * math.sin(a)
    y = push["start"][1] + t * math.sin(a) + n * math.cos(a)
    r, c, inside = grid.cells(np.stack([x, y], axis=1))
    cells = np.unique(r[inside] * grid.shape[1] + c[inside])
    u, h = z["total"].ravel()[cells], z["height"].ravel()[cells]
    ids = np.unique(z["objmap"].ravel()[cells])
    objs = [objects[i - 1] for i in ids if i > 0]
    return np.array(
        [
            u.mean(),
            u.max(),
            z["seg"].ravel()[cells].mean(),
            z["obj"].ravel()[cells].mean(),
            h.max(),
            h.std(),
            (h > 0.01).mean(),
            len(objs),
            sum(o["views"] <= 1 for o in objs),
            min([o["agreement"] for o in objs], default=1.0),
            push["distance"],
            u.sum() * grid.resolution**2 * 1e3,
        ]
    )


def report(folder: Path) -> None:
    from smartx.sim.camera import TopDownGrid

    grid = TopDownGrid()
    rows = []  # per state: (scene, depth, errors before, [(name, errors after, features, corridor mean)])
    for tag, s, cands in _looks(folder):
        if len(cands) < 2:
            continue
        z = np.load(folder / f"{tag}_d{s['depth']}.npz")
        starts = np.array([c["push"]["start"] for c in cands])
        angles = np.array([c["push"]["angle"] for c in cands])
        corridor = corridor_means(z["total"], grid, starts, angles, corridor_offsets(grid, 0.1, 0.025, 0.05))
        rows.append(
            (
                tag,
                s["depth"],
                s["fp"] + s["fn"],
                [
                    (c["name"], c["fp"] + c["fn"], _features(z, c["push"], s["objects"], grid), m)
                    for c, m in zip(cands, corridor)
                ],
            )
        )
    if not rows:
        raise SystemExit(f"{folder}: no states with two or more scored candidates")
    _twin_report(folder)

    def pick(score, among=lambda name: True) -> float:
        out = []
        for row in rows:
            c = [(x, score(row, x)) for x in row[3] if among(x[0])]
            out.append(max(c, key=lambda t: t[1])[0][1])
        return float(np.mean(out))

    is_random = lambda name: name.startswith("random")  # noqa: E731
    random_mean = np.mean([np.mean([x[1] for x in r[3] if is_random(x[0])]) for r in rows])
    smart = [next(x[1] for x in r[3] if x[0] == "smart") for r in rows if any(x[0] == "smart" for x in r[3])]
    print(
        f"{len(rows)} looks of {len({r[0] for r in rows})} scenes, {sum(len(r[3]) for r in rows)} candidate pushes; errors (FP + FN) per look"
    )
    print(f"  before the push                       {np.mean([r[2] for r in rows]):.2f}")
    print(f"  after smart's push                    {np.mean(smart):.2f}")
    print(f"  after a random push (mean)            {random_mean:.2f}")
    print(f"  after the best candidate (oracle)     {pick(lambda r, x: -x[1]):.2f}")
    print(f"  after the best random one (oracle)    {pick(lambda r, x: -x[1], is_random):.2f}")
    print(f"  highest corridor mean U, all          {pick(lambda r, x: x[3]):.2f}")
    print(f"  highest corridor mean U, randoms only {pick(lambda r, x: x[3], is_random):.2f}")
    # ridge on within-look deviations (a ranking), fitted without the held-out scene
    X = np.concatenate([np.array([x[2] for x in r[3]]) - np.mean([x[2] for x in r[3]], axis=0) for r in rows])
    y = np.concatenate([np.array([x[1] for x in r[3]], float) - np.mean([x[1] for x in r[3]]) for r in rows])
    scene = np.concatenate([[r[0]] * len(r[3]) for r in rows])
    scale = X.std(axis=0) + 1e-9
    print(
        "  correlation of each quantity with the errors left (within a look): "
        + ", ".join(f"{n} {np.corrcoef(X[:, j], y)[0, 1]:+.2f}" for j, n in enumerate(FEATURES))
    )
    pred = np.zeros(len(y))
    for s in sorted(set(scene)):
        train = scene != s
        A = X[train] / scale
        w = np.linalg.solve(A.T @ A + 10.0 * np.eye(A.shape[1]), A.T @ y[train])
        pred[~train] = (X[~train] / scale) @ w
    i = 0
    for r in rows:
        r[3][:] = [(*x, p) for x, p in zip(r[3], pred[i : i + len(r[3])])]
        i += len(r[3])
    print(f"  ridge on {len(FEATURES)} quantities, leave one scene out {pick(lambda r, x: -x[4]):.2f}")


def _twin_report(folder: Path) -> None:
    """How far a push's outcome repeats: each random candidate against its twin and its repeat."""
    pairs, repeats, looks, apart = (
        [],
        [],
        [],
        [],
    )  # looks: per look, (errors, F1) of the random mean, twin-picked, best random
    for _, _, cands in _looks(folder):
        got = {
            c["name"]: (c["fp"] + c["fn"], 100.0 * 2 * c["tp"] / max(1, 2 * c["tp"] + c["fp"] + c["fn"]))
            for c in cands
        }
        if "again0" in got and "random0" in got:
            repeats.append(got["again0"] == got["random0"])
        apart += _pile_pairs(cands)
        rand = {n: v for n, v in got.items() if n.startswith("random") and twin_name(n) in got}
        if len(rand) < 2:
            continue
        mean = np.mean([v[0] for v in rand.values()])
        pairs += [(v[0] - mean, got[twin_name(n)][0] - mean) for n, v in rand.items()]
        # a model that knew what a push almost like each one does would pick by the twins
        by_twin = rand[min(rand, key=lambda n: got[twin_name(n)][0])]
        looks.append((np.mean(list(rand.values()), axis=0), by_twin, min(rand.values())))
    if not pairs:
        return
    a, lk = np.array(pairs), np.array(looks)  # lk: (looks, 3, [errors, F1])
    print(
        f"twins: {len(pairs)} random pushes with a twin ({TWIN_SHIFT_M * 1000:.0f} mm aside, {TWIN_TURN_DEG:.0f} degrees turned) in {len(looks)} looks"
    )
    print(
        f"  the same push made twice leaves the same errors in {np.mean(repeats):.0%} of {len(repeats)} looks"
    )
    print(
        f"  correlation of a push's errors left with its twin's (within a look) {np.corrcoef(a[:, 0], a[:, 1])[0, 1]:+.2f}"
    )
    for k, name in enumerate(
        ("a random push (mean)", "the random push whose twin did best", "the best random push (oracle)")
    ):
        print(f"  after {name:38s} errors {lk[:, k, 0].mean():.2f}, F1 {lk[:, k, 1].mean():.1f}")
    if apart:
        d, same = np.array([x[0] for x in apart]), np.array([x[1] for x in apart])
        still = d <= 0.002
        print(
            f"  a push and its twin leave the piles up to {1000 * np.median(d):.0f} mm apart (median over {len(d)} pairs of the farthest-moved object)"
        )
        print(
            f"  piles alike within 2 mm: {still.mean():.0%} of pairs, their errors differ in {1 - same[still].mean() if still.any() else float('nan'):.0%}; piles apart by more: errors differ in {1 - same[~still].mean() if (~still).any() else float('nan'):.0%}"
        )


def _twin_piles(folder: Path) -> list[tuple[float, bool]]:
    """Each random push and its twin: how far apart their piles came to rest (the object that
    ended farthest from its place in the other), and whether they left the same errors."""
    return [pair for _, _, cands in _looks(folder) for pair in _pile_pairs(cands)]


def _pile_pairs(cands: list[dict]) -> list[tuple[float, bool]]:
    """``_twin_piles`` for one look's scored candidates."""
    got = {c["name"]: c for c in cands if c.get("positions")}
    out = []
    for name, c in got.items():
        t = got.get(twin_name(name)) if name.startswith("random") else None
        if t is None:
            continue
        shared = set(c["positions"]) & set(t["positions"])
        d = max((math.dist(c["positions"][k], t["positions"][k]) for k in shared), default=0.0)
        out.append((d, (c["fp"], c["fn"]) == (t["fp"], t["fn"])))
    return out


PATCH_ALONG = np.arange(
    -0.06, 0.26 + 1e-9, 0.01, dtype=np.float32
)  # metres in the push's frame: behind the start to past its end
PATCH_ACROSS = np.arange(-0.08, 0.08 + 1e-9, 0.01, dtype=np.float32)


def push_patch(z, push: dict, grid) -> np.ndarray:
    """The look's maps around a push, in the push's frame: (5, along, across) of U, U_seg,
    U_obj, height and the gripper's swept corridor; cells off the grid are 0."""
    tt, nn = np.meshgrid(PATCH_ALONG, PATCH_ACROSS, indexing="ij")
    a = push["angle"]
    x = push["start"][0] + tt.ravel() * math.cos(a) - nn.ravel() * math.sin(a)
    y = push["start"][1] + tt.ravel() * math.sin(a) + nn.ravel() * math.cos(a)
    r, c, inside = grid.cells(np.stack([x, y], axis=1))
    maps = []
    for key in ("total", "seg", "obj", "height"):
        v = np.zeros(len(r), np.float32)
        v[inside] = z[key][r[inside], c[inside]]
        maps.append(v.reshape(tt.shape))
    maps.append(((tt <= push["distance"] + 0.02) & (np.abs(nn) <= 0.025)).astype(np.float32))
    return np.stack(maps)


def value(folder: Path, folds: int = 6, epochs: int = 60) -> None:
    """A learned push-value model: a small CNN on each candidate's patch, trained to predict
    the errors it leaves (less its look's mean), scored on scenes it was not trained on."""
    import torch

    from smartx.sim.camera import TopDownGrid

    grid = TopDownGrid()
    X, y, look, scene, names = [], [], [], [], []
    for tag, s, cands in _looks(folder):
        if len(cands) < 2:
            continue
        z = np.load(folder / f"{tag}_d{s['depth']}.npz")
        errors = np.array([c["fp"] + c["fn"] for c in cands], float)
        X += [push_patch(z, c["push"], grid) for c in cands]
        y += list(errors - errors.mean())
        look += [look[-1] + 1 if look else 0] * len(cands)
        scene += [tag] * len(cands)
        names += [c["name"] for c in cands]
    if not X:
        raise SystemExit(f"{folder}: no looks with two or more scored candidates")
    X, y, look, names = torch.from_numpy(np.array(X)), np.array(y), np.array(look), np.array(names)
    X = (X - X.mean((0, 2, 3), keepdim=True)) / (X.std((0, 2, 3), keepdim=True) + 1e-6)
    scenes = sorted(set(scene))
    fold = np.array([scenes.index(s) % folds for s in scene])
    torch.manual_seed(0)
    pred = np.zeros(len(y))
    for k in range(folds):
        train = fold != k
        net = torch.nn.Sequential(
            torch.nn.Conv2d(X.shape[1], 16, 3, padding=1),
            torch.nn.ReLU(),
            torch.nn.Conv2d(16, 16, 3, padding=1, stride=2),
            torch.nn.ReLU(),
            torch.nn.AdaptiveAvgPool2d(1),
            torch.nn.Flatten(),
            torch.nn.Linear(16, 1),
        )
        opt = torch.optim.Adam(net.parameters(), 1e-3, weight_decay=1e-3)
        xt, yt = X[train], torch.from_numpy(y[train]).float()
        for _ in range(epochs):
            order = torch.randperm(len(xt))
            for i in range(0, len(xt), 64):
                b = order[i : i + 64]
                loss = ((net(xt[b])[:, 0] - yt[b]) ** 2).mean()
                opt.zero_grad()
                loss.backward()
                opt.step()
        with torch.no_grad():
            pred[~train] = net(X[~train])[:, 0].numpy()
    picked, mean = [], []
    for k in np.unique(look):
        m = (look == k) & np.char.startswith(names, "random")
        if m.sum() >= 2:
            picked.append(y[m][np.argmin(pred[m])])
            mean.append(y[m].mean())
    print(
        f"push-value CNN on {len(y)} candidate pushes of {len(np.unique(look))} looks, {folds} folds by scene"
    )
    print(
        f"  correlation with the errors left on scenes it did not see (within a look) {np.corrcoef(pred, y)[0, 1]:+.3f}"
    )
    print(
        f"  its pick among the random candidates leaves {np.mean(picked) - np.mean(mean):+.2f} errors against their mean"
    )


def picture(folder: Path, tag: str, depth: int, out: Path) -> None:
    """One look of a ``--twins`` run: its uncertainty map (left) and height map (right),
    each random push (thick) and its twin (thin) drawn with the errors it left."""
    import cv2

    from smartx.core.files import write_png
    from smartx.sim.camera import TopDownGrid
    from smartx.sim.scene import Push
    from smartx.viz.pictures import heat

    grid = TopDownGrid()
    data = json.loads((folder / f"{tag}.json").read_text())
    state = next((s for s in data["states"] if s["depth"] == depth), None)
    if state is None:
        raise SystemExit(f"{folder / tag}.json has no look at depth {depth}")
    z = np.load(folder / f"{tag}_d{depth}.npz")
    u = heat(cv2.GaussianBlur(z["total"].astype(np.float32), (0, 0), 2.0))
    h = (255 * np.clip(z["height"] / max(float(z["height"].max()), 1e-6), 0, 1)).astype(np.uint8)
    panels = [u, np.repeat(h[..., None], 3, axis=2)]
    got = {c["name"]: c for c in state["cands"] if c.get("tp") is not None}
    colours = [(255, 80, 80), (80, 255, 80), (80, 160, 255), (255, 255, 80), (255, 80, 255), (80, 255, 255)]
    for k, (name, c) in enumerate((n, c) for n, c in got.items() if n.startswith("random")):
        colour = colours[k % len(colours)]
        twin_cand = got.get(twin_name(name))
        for cand, thick in ((c, 3), (twin_cand, 1)):
            if cand is None:
                continue
            push = Push(tuple(cand["push"]["start"]), cand["push"]["angle"], cand["push"]["distance"])
            (r, c0, _), (r2, c2, _) = grid.cells(np.array([push.start])), grid.cells(np.array([push.end]))
            for p in panels:
                cv2.arrowedLine(
                    p, (int(c0[0]), int(r[0])), (int(c2[0]), int(r2[0])), colour, thick, tipLength=0.2
                )
        twin_errors = twin_cand["fp"] + twin_cand["fn"] if twin_cand is not None else "-"
        label = f"{name}: {c['fp'] + c['fn']} errors, twin {twin_errors}"
        cv2.putText(
            panels[1], label, (8, 22 + 20 * k), cv2.FONT_HERSHEY_SIMPLEX, 0.55, colour, 1, cv2.LINE_AA
        )
    cv2.putText(
        panels[0],
        f"{tag}, look {depth}: {state['fp'] + state['fn']} errors before the push",
        (8, 22),
        cv2.FONT_HERSHEY_SIMPLEX,
        0.55,
        (255, 255, 255),
        1,
        cv2.LINE_AA,
    )
    sep = np.full((grid.shape[0], 6, 3), 255, np.uint8)
    write_png(out, np.concatenate([panels[0], sep, panels[1]], axis=1))
    print(out)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    c = sub.add_parser("collect")
    c.add_argument("--out", type=Path, required=True)
    c.add_argument("--depth", type=int, default=3)
    c.add_argument("--random", type=int, default=6)
    c.add_argument(
        "--twins", action="store_true", help="also a twin of every random candidate, and the first made twice"
    )
    c.add_argument("scenes", nargs="+")
    r = sub.add_parser("report")
    r.add_argument("folder", type=Path)
    v = sub.add_parser("value", help="train and score a push-value CNN on collected looks, leave scenes out")
    v.add_argument("folder", type=Path)
    pic = sub.add_parser(
        "picture", help="one look of a --twins run: maps, random pushes and twins, their errors"
    )
    pic.add_argument("folder", type=Path)
    pic.add_argument("tag", help="a scene's file stem in the folder, e.g. hard_23_scene_0000")
    pic.add_argument("--depth", type=int, default=0)
    pic.add_argument("--out", type=Path, required=True)
    a = ap.parse_args()
    if a.command == "collect":
        collect(a.out, a.scenes, a.depth, a.random, a.twins)
    elif a.command == "value":
        value(a.folder)
    elif a.command == "picture":
        picture(a.folder, a.tag, a.depth, a.out)
    else:
        report(a.folder)


if __name__ == "__main__":
    main()
