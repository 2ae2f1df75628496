"""Score answers made from captured looks (``research/map_capture.py``): the class median
(smartx's ``median``), the last look, and the object map (``--combine map``), on the same
looks, episode by episode, without simulating again.

Prints pooled F1 (%) after k pushes per strategy and rule, each rule minus the median
(paired bootstrap over scenes, 95 %), and the error kinds the answers keep. Ground truth
is used for scoring only.

    python research/map_replay.py /tmp/map_looks/cal --ks 0,1,2,4,8
"""

from __future__ import annotations

import argparse
import json
import math
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from smartx.perception.recognition.fusion import RecognisedObject
from smartx.perception.recognition.looks import chance_counts, combine_counts, lower_median, per_class
from smartx.perception.recognition.object_map import MapConfig, ObjectMap
from smartx.perception.recognition.suspicion import COUNTED
from smartx.scoring.metrics import score_counts
from smartx.sim.scene import Push


@dataclass
class Look:
    objects: list[RecognisedObject]
    height_map: np.ndarray
    push_before: Push | None
    counts: dict[str, int]
    meta: dict


@dataclass
class Episode:
    scene: str
    level: str
    strategy: str
    truth: dict[str, int]
    looks: list[Look]


def load(folder: Path) -> Iterator[Episode]:
    for meta_path in sorted(folder.glob("*.json")):
        meta = json.loads(meta_path.read_text())
        arr = np.load(meta_path.with_suffix(".npz"), allow_pickle=False)
        looks, before = [], None
        for i, m in enumerate(meta["looks"]):
            pts, off = arr[f"l{i}_points"], arr[f"l{i}_offsets"]
            probs, cls, score = arr[f"l{i}_probs"], arr[f"l{i}_class_index"], arr[f"l{i}_score"]
            objects = [
                RecognisedObject(
                    class_name=m["classes"][j],
                    points=pts[off[j] : off[j + 1]],
                    score=float(score[j]),
                    members=tuple(tuple(x) for x in m["members"][j]),
                    class_index=int(cls[j]),
                    class_probs=probs[j],
                    labels=tuple(m["labels"][j]),
                )
                for j in range(len(m["classes"]))
            ]
            hm = arr[f"l{i}_height_mm"].astype(np.float32) / 1000.0
            looks.append(Look(objects, hm, before, m["counts"], m))
            before = Push.from_dict(m["push"]) if m["push"] else None
        yield Episode(meta["scene"], meta["level"], meta["strategy"], meta["ground_truth"], looks)


def rule_median(ep: Episode) -> list[dict[str, int]]:
    return [combine_counts([lk.counts for lk in ep.looks[: i + 1]], "median") for i in range(len(ep.looks))]


def rule_last(ep: Episode) -> list[dict[str, int]]:
    return [dict(lk.counts) for lk in ep.looks]


def rule_map(ep: Episode, config: MapConfig = MapConfig()) -> list[dict[str, int]]:
    m = ObjectMap(config=config)
    return [m.add(lk.objects, lk.height_map, lk.push_before) for lk in ep.looks]


def _p_kind(look: Look, kind: str) -> np.ndarray:
    from smartx.perception.recognition.suspicion import error_models, model_inputs

    if "p_" + kind not in look.meta:
        rows = [model_inputs(e) for e in look.meta["evidence"]]
        look.meta["p_" + kind] = error_models()[kind].predict(rows)
    return look.meta["p_" + kind]


def weights(look: Look, merge: bool = False) -> np.ndarray:
    """Each object's expected number of true objects: less its chance of being a duplicate,
    plus (``merge``) its chance of holding a second object."""
    if not look.objects:
        return np.zeros(0)
    w = 1.0 - _p_kind(look, COUNTED)
    return w + _p_kind(look, "merge") if merge else w


def chance_looks(ep: Episode, merge: bool = False) -> list[dict[str, float]]:
    """Each look's counts with every object counted by ``weights``."""
    return [chance_counts([o.class_name for o in lk.objects], weights(lk, merge).tolist()) for lk in ep.looks]


def rule_evidence(ep: Episode, merge: bool = False) -> list[dict[str, int]]:
    """``--combine evidence``, look by look (``merge``: a candidate that also adds each object's
    chance of holding a second one)."""
    looks = chance_looks(ep, merge)
    return [combine_counts(looks[: i + 1], "evidence") for i in range(len(looks))]


def rule_map_evidence(
    ep: Episode, merge: bool = False, config: MapConfig = MapConfig()
) -> list[dict[str, int]]:
    m = ObjectMap(config=config)
    return [m.add(lk.objects, lk.height_map, lk.push_before, weights=weights(lk, merge)) for lk in ep.looks]


RULES: dict[str, Callable[[Episode], list[dict[str, int]]]] = {
    "median": rule_median,  # smartx's --combine median, last, evidence and map
    "last": rule_last,
    "evidence": rule_evidence,
    "map": rule_map_evidence,
    # candidates, measured on the calibration looks (docs/experiments/2026-12-object-map.md)
    "map-unweighted": rule_map,
    "evidence+merge": lambda ep: rule_evidence(ep, merge=True),
}


def scores(episodes: list[Episode], rule, ks: list[int]) -> dict[tuple[str, str], np.ndarray]:
    """(strategy, scene) -> (len(ks), 3) tp fp fn."""
    out = {}
    for ep in episodes:
        answers = rule(ep)
        rows = []
        for k in ks:
            s = score_counts(answers[min(k, len(answers) - 1)], ep.truth)
            rows.append((s.tp, s.fp, s.fn))
        out[(ep.strategy, ep.scene)] = np.array(rows, float)
    return out


def f1(t: np.ndarray) -> np.ndarray:
    tp, fp, fn = t[..., 0], t[..., 1], t[..., 2]
    return 100 * 2 * tp / np.maximum(2 * tp + fp + fn, 1)


def table(episodes: list[Episode], rules: list[str], ks: list[int], seed: int = 0) -> str:
    res = {r: scores(episodes, RULES[r], ks) for r in rules}
    strategies = sorted({ep.strategy for ep in episodes})
    lines = ["| strategy | rule | " + " | ".join(f"k={k}" for k in ks) + " |", "|---" * (2 + len(ks)) + "|"]
    rng = np.random.default_rng(seed)
    for s in strategies:
        scenes = sorted(sc for (st, sc) in res[rules[0]] if st == s)
        idx = rng.integers(0, len(scenes), (2000, len(scenes)))
        stack = {r: np.stack([res[r][(s, sc)] for sc in scenes]) for r in rules}
        for r in rules:
            cells = []
            for ki in range(len(ks)):
                v = f1(stack[r][:, ki].sum(0))
                if r == rules[0]:
                    cells.append(f"{v:.1f}")
                else:
                    d = f1(stack[r][idx, ki].sum(1)) - f1(stack[rules[0]][idx, ki].sum(1))
                    lo, hi = np.percentile(d, [2.5, 97.5])
                    cells.append(
                        f"{v:.1f} ({v - f1(stack[rules[0]][:, ki].sum(0)):+.1f} [{lo:+.1f}, {hi:+.1f}])"
                    )
            lines.append(f"| {s} | {r} | " + " | ".join(cells) + " |")
    lines += ["", "Over- and under-counts (FP / FN, summed over scenes):", ""]
    lines += ["| strategy | rule | " + " | ".join(f"k={k}" for k in ks) + " |", "|---" * (2 + len(ks)) + "|"]
    for s in strategies:
        for r in rules:
            tot = np.sum([v for (st, _), v in res[r].items() if st == s], axis=0)
            lines.append(f"| {s} | {r} | " + " | ".join(f"{int(t[1])} / {int(t[2])}" for t in tot) + " |")
    return "\n".join(lines)


REDUCTIONS: dict[str, Callable[[list[float]], float]] = {
    "lower median": lower_median,
    "mean": lambda v: sum(v) / len(v),
    "upper quartile": lambda v: sorted(v)[int(0.75 * (len(v) - 1))],
    "upper median": lambda v: sorted(v)[len(v) // 2],
}


def rule_reduced(reduce: Callable[[list[float]], float], offset: float, merge: bool = False):
    """Each class's chance counts over the looks so far reduced by ``reduce``, plus ``offset``,
    rounded (``--combine evidence`` is ``mean`` + 0.15)."""

    def rule(ep: Episode) -> list[dict[str, int]]:
        looks = chance_looks(ep, merge)
        return [
            per_class(looks[: i + 1], lambda v: math.floor(reduce(v) + offset + 0.5))
            for i in range(len(looks))
        ]

    return rule


def cross_validate(episodes: list[Episode]) -> None:
    """Replace every look's duplicate chances by those of a model fitted on the other half of
    the scenes (alternate scenes in sorted order): calibration numbers that are not in-sample."""
    from error_evidence import matrix, predict

    scenes = sorted({ep.scene for ep in episodes})
    fold = {sc: i % 2 for i, sc in enumerate(scenes)}
    for f in (0, 1):
        model = fit_duplicates([ep for ep in episodes if fold[ep.scene] != f])
        for ep in episodes:
            if fold[ep.scene] == f:
                for lk in ep.looks:
                    rows = [{"evidence": e} for e in lk.meta["evidence"]]
                    lk.meta["p_" + COUNTED] = predict(model, matrix(rows)) if rows else np.zeros(0)


def calibrate(episodes: list[Episode], ks: list[int]) -> str:
    """The evidence answer's reduction and offset: mean F1 over the budgets after the first
    look and over the strategies, duplicate chances cross-validated."""
    cross_validate(episodes)
    strategies = sorted({ep.strategy for ep in episodes})

    def mean_f1(rule) -> float:
        res = scores(episodes, rule, ks)
        return float(
            np.mean(
                [f1(np.sum([v for (st, _), v in res.items() if st == s], axis=0)[1:]) for s in strategies]
            )
        )

    offsets = (0.0, 0.1, 0.15, 0.2, 0.3)
    lines = [
        f"median answer: {mean_f1(rule_median):.2f} (mean F1 after {', '.join(map(str, ks[1:]))} pushes)",
        "",
        "| reduction | " + " | ".join(f"+{o}" for o in offsets) + " |",
        "|---" * (1 + len(offsets)) + "|",
    ]
    for merge in (False, True):
        for name, reduce in REDUCTIONS.items():
            cells = [f"{mean_f1(rule_reduced(reduce, o, merge)):.2f}" for o in offsets]
            lines.append(f"| {name}{', merge chance added' if merge else ''} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def stop_rules(episodes: list[Episode], rule: str = "evidence") -> str:
    """A stop rule read from the looks' error evidence, against fixed budgets: stop at the
    first look whose expected number of wrong objects (the sum of each object's chance of
    being wrong) is under a threshold; pooled F1 of ``rule``'s answer there and the mean
    number of pushes, per strategy."""
    lines = ["| strategy | stop | mean pushes | F1 |", "|---|---|---|---|"]
    for s in sorted({ep.strategy for ep in episodes}):
        eps = [ep for ep in episodes if ep.strategy == s]
        answers = [RULES[rule](ep) for ep in eps]
        wrong = [[float(_p_kind(lk, "wrong").sum()) if lk.objects else 0.0 for lk in ep.looks] for ep in eps]

        def pooled(stops: list[int]) -> float:
            t = np.zeros(3)
            for a, i, ep in zip(answers, stops, eps):
                sc = score_counts(a[i], ep.truth)
                t += (sc.tp, sc.fp, sc.fn)
            return float(f1(t))

        for k in (1, 2, 3, 4, 6, 8):
            stops = [min(k, len(a) - 1) for a in answers]
            lines.append(f"| {s} | after {k} pushes | {np.mean(stops):.2f} | {pooled(stops):.1f} |")
        for tau in (0.5, 1.0, 2.0, 3.0):
            stops = [next((i for i, w in enumerate(ws) if w < tau), len(ws) - 1) for ws in wrong]
            lines.append(
                f"| {s} | expected wrong objects < {tau} | {np.mean(stops):.2f} | {pooled(stops):.1f} |"
            )
    return "\n".join(lines)


def versus(episodes: list[Episode], rules: list[str], ks: list[int], seed: int = 0) -> str:
    """Every pair of strategies, each rule's answer: F1 differences paired by scene, with
    95 % bootstrap intervals over scenes."""
    strategies = sorted({ep.strategy for ep in episodes})
    lines = ["| rule | strategies | " + " | ".join(f"k={k}" for k in ks) + " |", "|---" * (2 + len(ks)) + "|"]
    rng = np.random.default_rng(seed)
    for r in rules:
        res = scores(episodes, RULES[r], ks)
        scenes = sorted({sc for (_, sc) in res if all((s, sc) in res for s in strategies)})
        idx = rng.integers(0, len(scenes), (2000, len(scenes)))
        stack = {s: np.stack([res[(s, sc)] for sc in scenes]) for s in strategies}
        for i, a in enumerate(strategies):
            for b in strategies[:i] + strategies[i + 1 :]:
                if (a, b) not in {
                    ("smart", "random"),
                    ("smart-evidence", "random"),
                    ("smart-evidence", "smart"),
                }:
                    continue
                cells = []
                for ki in range(len(ks)):
                    d = f1(stack[a][:, ki].sum(0)) - f1(stack[b][:, ki].sum(0))
                    boot = f1(stack[a][idx, ki].sum(1)) - f1(stack[b][idx, ki].sum(1))
                    lo, hi = np.percentile(boot, [2.5, 97.5])
                    cells.append(f"{d:+.1f} [{lo:+.1f}, {hi:+.1f}]")
                lines.append(f"| {r} | {a} − {b} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def under_counts(episodes: list[Episode], rule: str, ks: list[int]) -> str:
    """What the answer's under-counts are, from the breakdown of the look it was given at
    (SCORING ONLY): of a class's missing objects, how many that look missed (visible, not
    found), merged into another object or had hidden from every camera; the rest, the looks
    saw and the combination lost."""
    lines = [
        "| strategy | k | under-counts | missed | merged | hidden | lost by the answer |",
        "|---" * 7 + "|",
    ]
    answers = {id(ep): RULES[rule](ep) for ep in episodes}  # once per episode, not per budget
    for s in sorted({ep.strategy for ep in episodes}):
        for k in ks:
            tot = np.zeros(5, int)
            for ep in (e for e in episodes if e.strategy == s):
                answer = answers[id(ep)]
                i = min(k, len(answer) - 1)
                meta = ep.looks[i].meta
                owners = meta["truth_objects"]

                def by_class(ids: list[int]) -> dict[str, int]:
                    out: dict[str, int] = {}
                    for j in ids:
                        if str(j) in owners:
                            out[owners[str(j)][0]] = out.get(owners[str(j)][0], 0) + 1
                    return out

                kinds = [by_class(meta[f"truth_{x}"]) for x in ("missed", "merged", "hidden")]
                for c, t in ep.truth.items():
                    d = t - answer[i].get(c, 0)
                    if d > 0:  # each missing object explained once, in this order
                        row, left = [d], d
                        for kd in kinds:
                            row.append(min(left, kd.get(c, 0)))
                            left -= row[-1]
                        tot += np.array([*row, left])
            lines.append(f"| {s} | {k} | " + " | ".join(str(v) for v in tot) + " |")
    return "\n".join(lines)


def fit_duplicates(episodes: list[Episode], l2: float = 1.0) -> dict:
    """The duplicate model refitted on every look of ``episodes`` (pushed clutter as well as
    the first look): each object's evidence, labelled by the breakdown (scoring only)."""
    from error_evidence import FEATURES, _fit_one, matrix

    rows = [
        {"evidence": e, "kind": k}
        for ep in episodes
        for lk in ep.looks
        for e, k in zip(lk.meta["evidence"], lk.meta["truth_kind"])
    ]
    y = np.array([r["kind"] == "duplicate" for r in rows], bool)
    model = _fit_one(matrix(rows), y, list(range(len(FEATURES))), l2)
    print(
        f"duplicate model on {len(rows)} objects ({int(y.sum())} duplicates): train AUC {model['train_auc']}"
    )
    return model


def main() -> None:
    ap = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    ap.add_argument("folder", type=Path)
    ap.add_argument("--rules", default="median,last,map")
    ap.add_argument("--ks", default="0,1,2,4,8")
    ap.add_argument(
        "--fit", type=Path, help=f"refit the {COUNTED} model on FOLDER's looks into this model file (JSON)"
    )
    ap.add_argument(
        "--calibrate",
        action="store_true",
        help="choose the evidence answer's reduction and offset on FOLDER (duplicate model cross-validated)",
    )
    ap.add_argument(
        "--stop", action="store_true", help="stop rules read from the error evidence, against budgets"
    )
    ap.add_argument(
        "--under", action="store_true", help="what the first rule's under-counts are (scoring only)"
    )
    ap.add_argument("--versus", action="store_true", help="strategies against each other, paired by scene")
    args = ap.parse_args()
    episodes = list(load(args.folder))
    ks = [int(k) for k in args.ks.split(",")]
    if args.calibrate:
        print(calibrate(episodes, ks))
        return
    if args.under:
        print(under_counts(episodes, args.rules.split(",")[0], ks))
        return
    if args.versus:
        print(versus(episodes, args.rules.split(","), ks))
        return
    if args.stop:
        print(stop_rules(episodes))
        return
    if args.fit:
        doc = json.loads(args.fit.read_text())
        model = fit_duplicates(episodes)
        model["fitted_on"] = f"every look of {len(episodes)} episodes in {args.folder}"
        doc["models"][COUNTED] = model
        args.fit.write_text(json.dumps(doc, indent=1) + "\n")
        return
    print(f"{len(episodes)} episodes")
    print(table(episodes, args.rules.split(","), ks))


if __name__ == "__main__":
    main()
