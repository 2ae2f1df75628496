"""An episode's answer from every look (``looks.combine_counts``): each class's lower
median count over the distinct looks so far; ``last`` is the last look alone."""

from __future__ import annotations

from types import SimpleNamespace

import pytest
from support import RIG, SPEC  # three proxy objects, two small views

from smartx.catalogue.classes import resolve_catalogue
from smartx.core.errors import SmartxError
from smartx.episode.explorer import Explorer
from smartx.episode.loop import EpisodeConfig, run_episode
from smartx.perception.recognition.looks import combine_counts


def test_a_class_counts_what_most_looks_agree_on():
    looks = [{"mug": 2, "bowl": 1}, {"mug": 3, "bowl": 1, "spoon": 1}, {"mug": 2}]
    assert combine_counts(looks) == {
        "mug": 2,
        "bowl": 1,
    }  # a duplicate mug, a phantom spoon and a missed bowl, each in one look
    assert combine_counts(looks, "last") == {"mug": 2}
    assert combine_counts(looks[:1]) == {"mug": 2, "bowl": 1}  # one look: itself
    assert combine_counts(looks[:2]) == {"mug": 2, "bowl": 1}  # two: the smaller count of each class
    assert combine_counts([]) == {}
    with pytest.raises(ValueError, match="combine rule"):
        combine_counts(looks, "max")
    with pytest.raises(ValueError, match="combine rule"):  # the map reads objects, not counts
        combine_counts(looks, "map")


def test_the_config_refuses_an_unknown_rule():
    with pytest.raises(SmartxError, match="--combine"):
        EpisodeConfig(combine="mean")


def test_a_state_looked_at_twice_counts_once():
    ex = Explorer.__new__(Explorer)  # _looks reads only the records
    pushed, stopped = (
        SimpleNamespace(look_counts={"mug": 1}, push={"angle": 0}),
        SimpleNamespace(look_counts={"mug": 3}, push=None),
    )
    ex.records = [pushed, stopped]  # looked, pushed; looked, refused every push (nothing moved)
    assert ex._looks({"mug": 3}) == [{"mug": 1}, {"mug": 3}]  # the same state again: not a third look
    ex.records = [pushed, SimpleNamespace(look_counts={"mug": 3}, push={"angle": 1})]
    assert ex._looks({"mug": 2}) == [{"mug": 1}, {"mug": 3}, {"mug": 2}]


def test_episode_counts_combine_the_looks_and_last_keeps_the_paper_rule():
    proxies = resolve_catalogue(None, "proxy")
    base = {
        "strategy": "random",
        "budget": 3,
        "threshold": 0.0,
        "max_steps": 3,
        "segmenter": "oracle",
        "seed": 4,
        "pictures": False,
        "rig": RIG,
    }
    median = run_episode(SPEC, EpisodeConfig(**base), catalogue=proxies)
    last = run_episode(SPEC, EpisodeConfig(**base, combine="last"), catalogue=proxies)
    steps = median["steps"]
    assert len(steps) == 4 and all(s["push"] is not None for s in steps[:-1])
    assert [s["look_counts"] for s in steps] == [
        s["look_counts"] for s in last["steps"]
    ]  # the rule changes no look
    for k, s in enumerate(steps):
        assert s["counts"] == combine_counts([t["look_counts"] for t in steps[: k + 1]])
    assert median["final_counts"] == steps[-1]["counts"]
    assert last["final_counts"] == last["steps"][-1]["look_counts"] and all(
        s["counts"] == s["look_counts"] for s in last["steps"]
    )
    assert median["config"]["combine"] == "median" and last["config"]["combine"] == "last"


def test_evidence_counts_each_object_by_its_chance_and_rounds_the_mean_up_from_a_third():
    from smartx.perception.recognition.looks import chance_counts

    # three mugs, the third a likely duplicate in two looks of three; the bowl sure each time
    looks = [
        chance_counts(["mug", "mug", "mug", "bowl"], [1.0, 0.9, 0.2, 1.0]),
        chance_counts(["mug", "mug", "bowl"], [1.0, 1.0, 0.95]),
        chance_counts(["mug", "mug", "mug", "bowl"], [0.9, 1.0, 0.9, 1.0]),
    ]
    assert looks[0] == {"mug": 2.1, "bowl": 1.0}
    assert combine_counts(looks, "evidence") == {"bowl": 1, "mug": 2}  # means 2.3 and 0.98
    assert combine_counts(looks[2:], "evidence") == {"bowl": 1, "mug": 3}
    assert combine_counts([chance_counts(["spoon"], [0.3])], "evidence") == {}  # rounds to none
    assert combine_counts([chance_counts(["spoon"], [0.4])], "evidence") == {"spoon": 1}
    # a class seen in one look of three is left out, in two of three it counts (the median agrees)
    assert combine_counts([{"cup": 1.0}, {}, {}], "evidence") == {}
    assert combine_counts([{"cup": 1.0}, {"cup": 1.0}, {}], "evidence") == {"cup": 1}
    # where the median takes the smaller of two counts, the mean keeps the object half the looks saw
    two = [{"mug": 2.0}, {"mug": 3.0}]
    assert combine_counts(two, "median") == {"mug": 2} and combine_counts(two, "evidence") == {"mug": 3}
