"""Per-object error evidence (``perception/recognition/evidence.py``) against the error breakdown.

Three steps (issue #41, its first part):

- ``collect``: every scene of the given folders explored with the ``Explorer`` (shipped
  segmenter, strategy random, ``--pushes`` pushes); at every look, each recognised object's
  evidence and its kind from the breakdown (SCORING ONLY: the labels), and the look's
  unexplained volume with its missed and hidden objects, one JSON row each.
- ``fit``: per error kind, a logistic regression (numpy, standardised features, L2) on the
  calibration rows; its coefficients and the F1-best threshold go to a small JSON.
- ``report``: on rows the model was not fitted on, each kind's AUC, precision and recall at
  that threshold, and every feature's own AUC; per look, how unexplained volume goes with
  the missed and hidden objects.

Labels: ``duplicate``, ``phantom``, ``confusion`` are the breakdown's object kinds;
``merge`` marks the recognised object a fragment-merged true object went into (one of its
member masks is mostly that object, or it holds ``MERGED_SHARE`` of its pixels); ``wrong``
is any of them.

    OMP_NUM_THREADS=1 python research/error_evidence.py collect /tmp/map_data/cal --out cal.jsonl
    python research/error_evidence.py fit cal.jsonl --out evidence_model.json
    python research/error_evidence.py report t1.jsonl --model evidence_model.json
    python research/error_evidence.py bench /tmp/t1/scenes --scenes 4   # its CPU time a look
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np

from smartx.perception.recognition.suspicion import model_inputs  # the features the shipped models read

TARGETS = ("duplicate", "merge", "phantom", "confusion", "wrong")
MIN_POSITIVES = 10  # a kind with fewer examples in the calibration rows gets no model
# Features as the model reads them: distances on a log scale (a gap of 1 mm and of 1 cm
# differ more than 20 and 30 cm), booleans as 0/1.
FEATURES = (
    "single_view",
    "views",
    "label_agreement",
    "agreement",
    "margin",
    "score",
    "log_points",
    "size_ratio",
    "area_ratio",
    "fits",
    "fits_runner_up",
    "excess",
    "same_class_near",
    "log_same_class_gap",
    "union_fits_near",
    "log_runner_up_gap",
    "log_any_gap",
    "log_mask_pixels",
    "mask_spread",
    "unexplained_near",
)


# ---- collect ---------------------------------------------------------------------------


def _merge_hosts(bd, pixels, objects) -> set[int]:
    """Indices of the recognised objects a fragment-merged true object went into."""
    from smartx.scoring.breakdown import MERGED_SHARE

    hosts = set()
    for k in bd.merged:
        for j, (_, members) in enumerate(objects):
            if bd.objects[j].kind == "phantom":
                continue
            acc: dict[int, int] = {}
            majority = False
            for m in members:
                px = pixels.get(tuple(m), {})
                for t, n in px.items():
                    acc[t] = acc.get(t, 0) + n
                total = sum(px.values())
                majority |= bool(total) and px.get(k, 0) / total >= 0.5
            if majority or acc.get(k, 0) / max(1, sum(acc.values())) >= MERGED_SHARE:
                hosts.add(j)
    return hosts


def collect(folders: list[str], out: Path, pushes: int, seed: int) -> None:
    import torch

    from smartx.episode.explorer import Explorer
    from smartx.episode.loop import EpisodeConfig
    from smartx.perception.recognition.evidence import look_evidence
    from smartx.scoring.breakdown import breakdown, member_pixels, visible_pixels
    from smartx.sim.scene import SceneSpec

    torch.set_num_threads(1)
    paths = sorted(p for f in folders for p in Path(f).rglob("scene_*.json"))
    done = set()
    if out.exists():  # resumable: scenes already written are kept
        done = {json.loads(line)["scene"] for line in out.read_text().splitlines() if line.strip()}
    config = EpisodeConfig(strategy="random", budget=pushes, max_steps=pushes, pictures=False, seed=seed)
    with out.open("a") as fh:
        for path in paths:
            name = f"{path.parent.name}/{path.stem}"
            if name in done:
                continue
            t0 = time.perf_counter()
            spec = SceneSpec.load(path)
            rows = []
            with Explorer(spec, config) as ex:
                ex.reset()
                for _ in range(pushes + 1):
                    look = ex.observe()
                    t1 = time.perf_counter()
                    ev = look_evidence(
                        look.recognition,
                        instances=look.instances,
                        height_map=look.height_map,
                        grid=look.grid,
                        config=ex.recognition_config,
                    )
                    ms = (time.perf_counter() - t1) * 1e3
                    # SCORING ONLY from here: the labels
                    views = look.observation.views
                    objects = [(o.class_name, o.members) for o in look.recognition.objects]
                    pixels = member_pixels(views, look.instances)
                    bd = breakdown(objects, pixels, ex._truth_ids, visible_pixels(views))
                    hosts = _merge_hosts(bd, pixels, objects)
                    step = len(ex.pushes)
                    for j, (o, oe, v) in enumerate(zip(look.recognition.objects, ev.objects, bd.objects)):
                        rows.append(
                            {
                                "row": "object",
                                "scene": name,
                                "level": spec.level,
                                "step": step,
                                "class": o.class_name,
                                "kind": v.kind,
                                "merge": j in hosts,
                                "true_class": v.owner_class,
                                "evidence": oe.to_dict(),
                            }
                        )
                    rows.append(
                        {
                            "row": "look",
                            "scene": name,
                            "level": spec.level,
                            "step": step,
                            "objects": len(objects),
                            "truth": len(ex._truth_ids),
                            "breakdown": bd.to_dict(),
                            "evidence": ev.to_dict(),
                            "evidence_ms": round(ms, 2),
                        }
                    )
                    record = ex.step()
                    if record.push is None:
                        break
            for r in rows:  # a scene at a time: an interrupted run leaves whole scenes
                fh.write(json.dumps(r) + "\n")
            fh.flush()
            print(
                f"{name}: {sum(r['row'] == 'object' for r in rows)} objects, {time.perf_counter() - t0:.0f} s"
            )


# ---- fit and report --------------------------------------------------------------------


def load(path: Path) -> tuple[list[dict], list[dict]]:
    rows = [json.loads(line) for line in path.read_text().splitlines() if line.strip()]
    return [r for r in rows if r["row"] == "object"], [r for r in rows if r["row"] == "look"]


def labels(rows: list[dict], target: str) -> np.ndarray:
    if target == "merge":
        return np.array([r["merge"] for r in rows], bool)
    if target == "wrong":
        return np.array([r["kind"] != "correct" or r["merge"] for r in rows], bool)
    return np.array([r["kind"] == target for r in rows], bool)


def matrix(rows: list[dict]) -> np.ndarray:
    return np.array([[model_inputs(r["evidence"])[f] for f in FEATURES] for r in rows], float)


def auc(score: np.ndarray, y: np.ndarray) -> float:
    """Area under the ROC curve (ties count half): P(score of a positive > a negative's)."""
    pos, neg = score[y], score[~y]
    if len(pos) == 0 or len(neg) == 0:
        return float("nan")
    order = np.argsort(np.concatenate([pos, neg]), kind="mergesort")
    ranks = np.empty(len(order))
    allv = np.concatenate([pos, neg])[order]
    # average ranks over ties
    _, start, counts = np.unique(allv, return_index=True, return_counts=True)
    avg = start + (counts - 1) / 2.0 + 1
    ranks[order] = np.repeat(avg, counts)
    return float((ranks[: len(pos)].sum() - len(pos) * (len(pos) + 1) / 2) / (len(pos) * len(neg)))


def logistic(X: np.ndarray, y: np.ndarray, l2: float = 1.0, iters: int = 200) -> np.ndarray:
    """Weights (bias first) of an L2-regularised logistic regression, by Newton steps."""
    A = np.hstack([np.ones((len(X), 1)), X])
    w = np.zeros(A.shape[1])
    reg = np.full(A.shape[1], l2)
    reg[0] = 0.0
    for _ in range(iters):
        p = 1 / (1 + np.exp(-A @ w))
        grad = A.T @ (p - y) + reg * w
        H = (A * (p * (1 - p))[:, None]).T @ A + np.diag(reg) + 1e-9 * np.eye(len(w))
        step = np.linalg.solve(H, grad)
        w -= step
        if np.abs(step).max() < 1e-8:
            break
    return w


def predict(model: dict, X: np.ndarray) -> np.ndarray:
    """P(the kind) of every row of X (all of FEATURES' columns; the model picks its own)."""
    Z = (X[:, [FEATURES.index(f) for f in model["features"]]] - np.array(model["mean"])) / np.array(
        model["scale"]
    )
    w = np.array(model["weights"])
    return 1 / (1 + np.exp(-(w[0] + Z @ w[1:])))


def best_threshold(p: np.ndarray, y: np.ndarray) -> float:
    """The probability cut with the best F1 on (p, y)."""
    best, cut = -1.0, 0.5
    for t in np.unique(np.round(p, 3)):
        pred = p >= t
        tp = (pred & y).sum()
        f1 = 2 * tp / max(1, pred.sum() + y.sum())
        if f1 > best:
            best, cut = f1, float(t)
    return cut


def _fit_one(X: np.ndarray, y: np.ndarray, columns: list[int], l2: float) -> dict:
    """A logistic regression on ``columns`` of X, standardised; with its F1-best threshold."""
    Xc = X[:, columns]
    mean, scale = Xc.mean(axis=0), Xc.std(axis=0)
    scale[scale == 0] = 1.0
    w = logistic((Xc - mean) / scale, y.astype(float), l2)
    model = {
        "features": [FEATURES[k] for k in columns],
        "mean": mean.tolist(),
        "scale": scale.tolist(),
        "weights": w.tolist(),
    }
    p = predict(model, X)
    model["threshold"] = best_threshold(p, y)
    model["positives"], model["rows"] = int(y.sum()), len(y)
    model["train_auc"] = round(auc(p, y), 4)
    return model


def fit(path: Path, out: Path, l2: float, small: int) -> None:
    """Per kind, a model on every feature and a readable one on ``small`` features chosen
    one at a time, each the one that raises the fitted AUC on these rows most."""
    objs, _ = load(path)
    X = matrix(objs)
    models, compact = {}, {}
    for target in TARGETS:
        y = labels(objs, target)
        if y.sum() < MIN_POSITIVES:
            print(f"{target:10s} positives {int(y.sum()):4d}/{len(y)}: too few to fit, left out")
            continue
        models[target] = _fit_one(X, y, list(range(len(FEATURES))), l2)
        chosen: list[int] = []  # forward selection: the feature that adds most to the fitted AUC
        for _ in range(small):
            rest = [k for k in range(len(FEATURES)) if k not in chosen]
            gain = [_fit_one(X, y, [*chosen, k], l2)["train_auc"] for k in rest]
            chosen.append(rest[int(np.argmax(gain))])
        compact[target] = _fit_one(X, y, chosen, l2)
    doc = {
        "what": "per-object error evidence: logistic regressions on research/error_evidence.py's model_inputs",
        "fitted_on": str(path),
        "l2": l2,
        "models": models,
        "compact": compact,
    }
    out.write_text(json.dumps(doc, indent=1) + "\n")
    for target in models:
        m, c = models[target], compact[target]
        print(
            f"{target:10s} positives {m['positives']:4d}/{m['rows']}  train AUC {m['train_auc']:.3f}, "
            f"compact {c['train_auc']:.3f} on {', '.join(c['features'])}"
        )


def _ranks(v: np.ndarray) -> np.ndarray:
    """Ranks with ties averaged (most looks have no hidden object: ties matter)."""
    _, inverse, counts = np.unique(v, return_inverse=True, return_counts=True)
    start = np.concatenate([[0], np.cumsum(counts)[:-1]])
    return (start + (counts - 1) / 2.0)[inverse]


def _rank_corr(a: np.ndarray, b: np.ndarray) -> float:
    """Spearman's rank correlation (nan where either side is constant)."""
    ra, rb = _ranks(a), _ranks(b)
    if ra.std() == 0 or rb.std() == 0:
        return float("nan")
    return float(np.corrcoef(ra, rb)[0, 1])


def report(path: Path, model_path: Path) -> str:
    objs, looks = load(path)
    doc = json.loads(model_path.read_text())
    X = matrix(objs)
    lines = [f"rows: {len(objs)} objects, {len(looks)} looks, {len({r['scene'] for r in objs})} scenes", ""]
    lines += [
        "| kind | positives | AUC [95 % CI, scenes resampled] | precision | recall | flagged |",
        "|---|---|---|---|---|---|",
    ]
    scenes = np.array([r["scene"] for r in objs])
    names = np.unique(scenes)
    rng = np.random.default_rng(0)
    # Each resample draws whole scenes: the looks and objects of one scene are not independent.
    draws = [
        np.concatenate([np.flatnonzero(scenes == s) for s in rng.choice(names, len(names))])
        for _ in range(200)
    ]
    for which in ("models", "compact"):
        for target, m in doc[which].items():
            y = labels(objs, target)
            p = predict(m, X)
            pred = p >= m["threshold"]
            tp = int((pred & y).sum())
            name = target if which == "models" else f"{target} (compact: {', '.join(m['features'])})"
            lo, hi = np.nanpercentile([auc(p[d], y[d]) for d in draws], [2.5, 97.5])
            lines.append(
                f"| {name} | {int(y.sum())} / {len(y)} | {auc(p, y):.3f} [{lo:.2f}, {hi:.2f}] | "
                f"{tp / max(1, pred.sum()):.2f} | "
                f"{tp / max(1, y.sum()):.2f} | {int(pred.sum())} |"
            )
    # The observation as a rule, for comparison: one view, or a class agreement under 0.6.
    y = labels(objs, "wrong")
    rule = np.array([r["evidence"]["views"] == 1 or r["evidence"]["agreement"] < 0.6 for r in objs])
    tp = int((rule & y).sum())
    top = np.argsort(-predict(doc["models"]["wrong"], X), kind="stable")[: int(rule.sum())]
    lines += [
        "",
        f"Baseline rule (wrong when seen by one view or agreement < 0.6): precision "
        f"{tp / max(1, rule.sum()):.2f}, recall {tp / max(1, y.sum()):.2f}, flagged {int(rule.sum())}; "
        f"the 'wrong' model's top {int(rule.sum())}: precision {y[top].mean():.2f}, "
        f"recall {y[top].sum() / max(1, y.sum()):.2f}",
    ]
    # What a push policy would use: the look's most suspect objects. Precision of its top k.
    p_wrong = predict(doc["models"]["wrong"], X)
    look_of = [(r["scene"], r["step"]) for r in objs]
    groups: dict[tuple, list[int]] = {}
    for k, key in enumerate(look_of):
        groups.setdefault(key, []).append(k)
    tops = []
    for k in (1, 3, 5):
        hit = [y[sorted(g, key=lambda j: -p_wrong[j])[:k]].mean() for g in groups.values() if len(g) >= k]
        tops.append(f"top {k}: {np.mean(hit):.2f}")
    lines += [
        "",
        f"Per look, the share of wrong objects among its k most suspect ('wrong' model), over {len(groups)} "
        f"looks: {', '.join(tops)} (any object: {y.mean():.2f})",
    ]
    lines += ["", "Single features' AUC (> 0.5: higher means more likely that kind; < 0.5: lower does)", ""]
    lines += ["| feature | " + " | ".join(TARGETS) + " |", "|---" * (len(TARGETS) + 1) + "|"]
    for k, f in enumerate(FEATURES):
        lines.append(f"| {f} | " + " | ".join(f"{auc(X[:, k], labels(objs, t)):.2f}" for t in TARGETS) + " |")
    if looks:
        lost = np.array([r["breakdown"]["missed"] + r["breakdown"]["hidden"] for r in looks], float)
        hidden = np.array([r["breakdown"]["hidden"] for r in looks], float)
        n = np.array([r["objects"] for r in looks], float)
        levels = np.array([r["level"] for r in looks])
        lines += [
            "",
            f"Per look ({int(lost.sum())} missed + hidden, {int(hidden.sum())} of them hidden): rank correlation "
            "with them, pooled and within a level (the mean of the levels' own, weighted by their looks: "
            "a level fixes the clutter's size, which drives both)",
            "",
            "| look feature | missed + hidden | within level | hidden | within level |",
            "|---|---|---|---|---|",
        ]
        cols = ("unexplained_area", "unexplained_volume", "unexplained_blobs", "largest_blob", "unconfirmed")
        for c in (*cols, "objects"):
            v = n if c == "objects" else np.array([r["evidence"][c] for r in looks], float)
            cells = []
            for target in (lost, hidden):
                per = [
                    (_rank_corr(v[levels == lv], target[levels == lv]), (levels == lv).sum())
                    for lv in set(levels)
                ]
                per = [(r, w) for r, w in per if np.isfinite(r)]
                within = sum(r * w for r, w in per) / max(1, sum(w for _, w in per))
                cells += [f"{_rank_corr(v, target):+.2f}", f"{within:+.2f}"]
            lines.append(f"| {c if c != 'objects' else '(recognised count)'} | " + " | ".join(cells) + " |")
        ms = np.array([r["evidence_ms"] for r in looks])
        lines += ["", f"evidence cost a look: median {np.median(ms):.1f} ms, max {ms.max():.1f} ms"]
    return "\n".join(lines)


def bench(folders: list[str], scenes: int, repeats: int) -> None:
    """CPU time of ``look_evidence`` (process time: the wall clock of a shared machine says
    little) on the first look of the first ``scenes`` scenes."""
    import torch

    from smartx.episode.explorer import Explorer
    from smartx.episode.loop import EpisodeConfig
    from smartx.perception.recognition.evidence import look_evidence
    from smartx.sim.scene import SceneSpec

    torch.set_num_threads(1)
    paths = sorted(p for f in folders for p in Path(f).rglob("scene_*.json"))[:scenes]
    config = EpisodeConfig(strategy="random", budget=0, pictures=False)
    for path in paths:
        with Explorer(SceneSpec.load(path), config) as ex:
            look = ex.reset()
            kw = {"instances": look.instances, "height_map": look.height_map, "grid": look.grid}
            look_evidence(look.recognition, **kw)  # warm
            t0 = time.process_time()
            for _ in range(repeats):
                look_evidence(look.recognition, **kw)
            ms = (time.process_time() - t0) / repeats * 1e3
            points = sum(len(o.points) for o in look.recognition.objects)
            print(
                f"{path.parent.name}/{path.stem}: {look.recognition.total} objects, {points} points, {ms:.1f} ms CPU"
            )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    c = sub.add_parser("collect")
    c.add_argument("folders", nargs="+")
    c.add_argument("--out", type=Path, required=True)
    c.add_argument("--pushes", type=int, default=2)
    c.add_argument("--seed", type=int, default=0)
    f = sub.add_parser("fit")
    f.add_argument("rows", type=Path)
    f.add_argument("--out", type=Path, required=True)
    f.add_argument("--l2", type=float, default=1.0)
    f.add_argument("--small", type=int, default=3, help="features of each compact model")
    r = sub.add_parser("report")
    r.add_argument("rows", type=Path)
    r.add_argument("--model", type=Path, required=True)
    b = sub.add_parser("bench")
    b.add_argument("folders", nargs="+")
    b.add_argument("--scenes", type=int, default=4)
    b.add_argument("--repeats", type=int, default=10)
    args = ap.parse_args()
    if args.cmd == "collect":
        collect(args.folders, args.out, args.pushes, args.seed)
    elif args.cmd == "bench":
        bench(args.folders, args.scenes, args.repeats)
    elif args.cmd == "fit":
        fit(args.rows, args.out, args.l2, args.small)
    else:
        print(report(args.rows, args.model))


if __name__ == "__main__":
    main()
