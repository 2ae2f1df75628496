"""One default per knob: every CLI option that feeds a config field has that field's
default, sweep files resolve like the options they spell, and sweep keys do not move."""

import dataclasses
import inspect
import json
from pathlib import Path

import pytest
import typer.main
from support import run_main

from smartx.cli.main import app
from smartx.core.errors import SmartxError
from smartx.decision.config import StrategyConfig
from smartx.episode.loop import EpisodeConfig
from smartx.evaluation.config import (
    SweepOptions,
    SweepPlan,
    config_files,
    from_cli,
    plan_sweep,
    resolve_options,
)
from smartx.sim.config import BackendConfig, RigConfig
from smartx.training.train import TrainConfig


def _commands(group, prefix=""):
    """Every leaf command of the Typer app as {"assets fetch": click command}."""
    found = {}
    for name, cmd in group.commands.items():
        if hasattr(cmd, "commands"):
            found.update(_commands(cmd, f"{prefix}{name} "))
        else:
            found[f"{prefix}{name}"] = cmd
    return found


COMMANDS = _commands(typer.main.get_command(app))


def _default(command, option):
    (param,) = [p for p in COMMANDS[command].params if p.name == option]
    return param.default


def _field(cls, name):
    return getattr(cls(), name)  # the instance's: a default_factory counts too


def _param(func, name):
    return inspect.signature(func).parameters[name].default


def _image_size():
    return f"{RigConfig.width}x{RigConfig.height}"


def _rig_and_backend(command):
    return {
        (command, "renderer"): lambda: _field(BackendConfig, "renderer"),
        (command, "cameras"): lambda: _field(RigConfig, "cameras"),
        (command, "tilt"): lambda: _field(RigConfig, "tilt_deg"),
        (command, "image_size"): _image_size,
        (command, "backend"): lambda: _field(EpisodeConfig, "backend"),
    }


def _make_dataset(name):
    from smartx.training.dataset import make_dataset

    return _param(make_dataset, name)


def _run_bench(name):
    from smartx.evaluation.bench import run_bench

    return _param(run_bench, name)


def _evaluate_segmenter(name):
    from smartx.training.eval_seg import evaluate_segmenter

    return _param(evaluate_segmenter, name)


# (command, option) -> the library default it must equal (computed when the test runs)
SAME = {
    **{
        ("explore", name): (lambda name=name: _field(EpisodeConfig, name))
        for name in (
            "strategy",
            "threshold",
            "max_steps",
            "budget",
            "segmenter",
            "model",
            "runtime",
            "seed",
            "backend",
            "merge_h",
            "fusion",
            "combine",
            "open_set",
            "stop_changes",
            "pictures",
        )
    },
    **_rig_and_backend("explore"),
    ("explore", "robot"): lambda: _field(BackendConfig, "robot"),
    ("explore", "robot_root"): lambda: _field(BackendConfig, "robot_root"),
    ("demo", "seed"): lambda: _field(EpisodeConfig, "seed"),
    **{key: value for key, value in _rig_and_backend("render").items()},
    ("generate-scenes", "backend"): lambda: _field(EpisodeConfig, "backend"),
    **_rig_and_backend("make-dataset"),
    ("make-dataset", "scenes"): lambda: 200,  # make_dataset has no default: the CLI's own
    ("make-dataset", "levels"): lambda: ",".join(_make_dataset("levels")),
    ("make-dataset", "renders_per_scene"): lambda: _make_dataset("renders_per_scene"),
    ("make-dataset", "min_area"): lambda: _make_dataset("min_area"),
    ("recognise", "strategy"): lambda: _field(EpisodeConfig, "strategy"),
    ("recognise", "segmenter"): lambda: _field(EpisodeConfig, "segmenter"),
    ("recognise", "model"): lambda: _field(EpisodeConfig, "model"),
    ("recognise", "runtime"): lambda: _field(EpisodeConfig, "runtime"),
    ("demo", "runtime"): lambda: _field(EpisodeConfig, "runtime"),
    ("eval-seg", "runtime"): lambda: _field(EpisodeConfig, "runtime"),
    ("bench", "runtime"): lambda: _field(EpisodeConfig, "runtime"),
    ("export-seg", "runtime"): lambda: _field(EpisodeConfig, "runtime"),
    ("export-seg", "model"): lambda: _field(EpisodeConfig, "model"),
    ("recognise", "seed"): lambda: _field(StrategyConfig, "seed"),
    ("recognise", "merge_h"): lambda: _field(EpisodeConfig, "merge_h"),
    ("recognise", "fusion"): lambda: _recognition_default("fusion"),
    ("recognise", "combine"): lambda: _field(EpisodeConfig, "combine"),
    ("recognise", "open_set"): lambda: _field(EpisodeConfig, "open_set"),
    **{
        ("train-seg", name): (lambda name=name: _field(TrainConfig, name))
        for name in (
            "epochs",
            "minutes",
            "batch_size",
            "lr",
            "seed",
            "device",
            "val_images",
            "encoder",
            "init",
            "depth",
            "depth_noise_mm",
            "class_balance",
            "offset_balance",
            "crop",  # None on both sides; the CLI spells a window WxH
            "centre",
            "head",
            "teacher",
        )
    },
    ("train-seg", "input_size"): lambda: f"{TrainConfig.input_width}x{TrainConfig.input_height}",
    ("eval-seg", "max_images"): lambda: _evaluate_segmenter("max_images"),
    ("eval-seg", "depth_noise_mm"): lambda: _evaluate_segmenter("depth_noise_mm"),
    ("eval-seg", "seed"): lambda: _evaluate_segmenter("noise_seed"),
    ("bench", "backend"): lambda: _field(EpisodeConfig, "backend"),
    ("bench", "segmenter"): lambda: _run_bench("segmenter"),
    ("bench", "steps"): lambda: _run_bench("steps"),
    ("bench", "model"): lambda: _run_bench("model"),
    ("bench", "robot_root"): lambda: _field(BackendConfig, "robot_root"),
}

# options named like a config field that deliberately default to something else
DIFFERENT = {
    ("recognise", "threshold"): "frames ask for the next push: 0 always proposes one",
    ("eval-seg", "segmenter"): "scores a segmenter entry point by name; auto is not one",
    ("eval-seg", "model"): "None: the segmenter's own default checkpoint, as EpisodeConfig's",
    ("eval-seg", "device"): "inference device; TrainConfig.device is training's (both cpu)",
}
# options named like a config field that feed something else
UNRELATED = {
    ("generate-scenes", "seed"): "the batch seed of scene generation",
    ("make-dataset", "seed"): "the dataset seed",
}

CONFIGS = (
    EpisodeConfig,
    StrategyConfig,
    RigConfig,
    BackendConfig,
    SweepPlan,
    TrainConfig,
)


def _recognition_default(name):
    from smartx.perception.recognition.fusion import RecognitionConfig

    return _field(RecognitionConfig, name)


@pytest.mark.parametrize("key", sorted(SAME), ids=" ".join)
def test_a_cli_default_is_its_config_fields(key):
    assert _default(*key) == SAME[key](), key


def test_every_option_named_like_a_config_field_is_in_the_table():
    from smartx.perception.recognition.fusion import RecognitionConfig
    from smartx.perception.recognition.uncertainty import UncertaintyConfig

    names = {
        f.name for cls in (*CONFIGS, RecognitionConfig, UncertaintyConfig) for f in dataclasses.fields(cls)
    }
    missing = [
        (command, p.name)
        for command, cmd in COMMANDS.items()
        if command != "evaluate"  # all of its options are SweepOptions' (below)
        for p in cmd.params
        if p.name in names and (command, p.name) not in {**SAME, **DIFFERENT, **UNRELATED}
    ]
    assert not missing, f"options without a row in SAME, DIFFERENT or UNRELATED: {missing}"
    for key in DIFFERENT:  # a deliberate difference is still a difference
        assert key in {(c, p.name) for c, cmd in COMMANDS.items() for p in cmd.params}, key


def test_every_evaluate_option_is_a_sweep_option_with_its_default():
    params = {p.name: p.default for p in COMMANDS["evaluate"].params if p.name != "config"}
    assert set(params) == {f.name for f in dataclasses.fields(SweepOptions)}
    defaults = SweepOptions()
    for name, value in from_cli(params).items():  # lists: the comma-separated text parsed
        assert value == getattr(defaults, name), name


def test_sweep_options_default_to_the_plan_and_episode_fields():
    o, plan, ep = SweepOptions(), SweepPlan(), EpisodeConfig()
    assert (o.strategies, o.thresholds, o.budgets, o.cameras, o.fusion) == (
        plan.strategies,
        plan.thresholds,
        plan.budgets,
        plan.cameras,
        plan.fusions,
    )
    for name in (
        "max_steps",
        "segmenter",
        "runtime",
        "seed",
        "backend",
        "merge_h",
        "stop_changes",
        "combine",
        "open_set",
    ):
        assert getattr(o, name) == getattr(ep, name), name
    assert (o.robot, o.renderer, o.tilt) == (
        BackendConfig().robot,
        BackendConfig().renderer,
        RigConfig().tilt_deg,
    )
    assert o.model is None and o.robot_root is None and o.image_size == _image_size()


def test_the_stop_knobs_have_one_default_everywhere():
    """The API, the gym env and `smartx explore` stop at the same point (0.6: what every
    documented run used)."""
    s, e = StrategyConfig(), EpisodeConfig()
    assert (e.threshold, e.max_steps, e.budget, e.stop_changes, e.eta) == (
        s.threshold,
        s.max_steps,
        s.budget,
        s.stop_changes,
        s.eta,
    )
    assert e.threshold == 0.6 == SweepPlan().thresholds[0] == _default("explore", "threshold")
    assert TrainConfig().val_images == 50 == _default("train-seg", "val_images")


def test_episode_config_copies_of_perception_defaults_are_equal():
    from smartx.perception.recognition.fusion import RecognitionConfig
    from smartx.perception.recognition.uncertainty import UncertaintyConfig

    assert EpisodeConfig().lam == UncertaintyConfig().lam
    assert EpisodeConfig().fusion == RecognitionConfig().fusion
    from smartx.perception.segmentation.model import UNetSegmenter, create
    from smartx.perception.segmentation.registry import open_segmenter

    for func in (create, UNetSegmenter, open_segmenter):  # the segmenter's runtime knob
        assert _param(func, "runtime") == EpisodeConfig().runtime, func


# ---- sweep files --------------------------------------------------------------------------


def _scenes(tmp_path):
    folder = tmp_path / "scenes"
    folder.mkdir(exist_ok=True)
    return folder


def test_a_sweep_file_gives_the_plan_and_config_of_the_same_options(tmp_path):
    scenes = _scenes(tmp_path)
    toml = tmp_path / "sweep.toml"
    toml.write_text(
        f'scenes = "{scenes}"\nstrategies = ["smart", "random"]\nthresholds = [0]\nbudgets = [8]\n'
        'max-steps = 8\nworkers = 2\nsegmenter = "oracle"\ncameras = 3\nfusion = "v2,paper"\n'
    )
    from_file, text = resolve_options({}, set(), toml)
    cli = {
        "scenes": scenes,
        "strategies": "smart,random",
        "thresholds": "0",
        "budgets": "8",
        "max_steps": 8,
        "workers": 2,
        "segmenter": "oracle",
        "cameras": "3",
        "fusion": "v2,paper",
    }
    from_cli, none = resolve_options(cli, set(cli))
    assert from_file == from_cli and none is None and text == toml.read_text()
    plan, base = plan_sweep(from_file)
    assert plan == SweepPlan(("smart", "random"), (0.0,), (3,), (8,), ("v2", "paper"))
    assert plan_sweep(from_cli) == (plan, base)
    assert base.max_steps == 8 and base.threshold == 0.0 and base.segmenter == "oracle" and not base.pictures
    files = config_files(from_file, text)
    assert files["sweep.toml"] == text
    resolved = json.loads(files["config.json"])
    assert resolved["max_steps"] == 8 and resolved["strategies"] == ["smart", "random"]
    assert resolved["scenes"] == str(scenes) and resolved["out"] == "results/main"


def test_a_command_line_option_overrides_the_sweep_file(tmp_path, monkeypatch):
    import smartx.cli.evaluate as evaluate_cli

    scenes = _scenes(tmp_path)
    toml = tmp_path / "sweep.toml"
    toml.write_text(f'scenes = "{scenes}"\nmax_steps = 8\nseed = 5\nstrategies = "none"\n')
    seen = {}

    def capture(options, plan, base, files, console):
        seen.update(options=options, plan=plan, base=base, files=files)
        raise SmartxError("captured")  # stop before any episode runs

    monkeypatch.setattr(evaluate_cli, "_run", capture)
    out = tmp_path / "out"
    code, _, err = run_main(
        monkeypatch, "evaluate", "--config", str(toml), "--max-steps", "3", "--out", str(out)
    )
    assert code == 2 and "captured" in err
    assert seen["base"].max_steps == 3  # the command line's
    assert seen["base"].seed == 5 and seen["plan"].strategies == ("none",)  # the file's
    assert seen["options"].out == out  # given on the command line; the file left it at its default
    assert json.loads(seen["files"]["config.json"])["max_steps"] == 3
    assert seen["files"]["sweep.toml"] == toml.read_text()


@pytest.mark.parametrize(
    "text, words",
    [
        ("max_stepz = 3\n", "unknown key 'max_stepz'"),
        ('max_steps = "8"\n', "key 'max_steps': must be an integer"),
        ("thresholds = [0.6, true]\n", "key 'thresholds': must be a list of numbers"),
        ("workers = 0\n", "key 'workers': --workers must be in 1.."),
        ("max-steps = 500\n", "key 'max_steps': --max-steps must be in 0..200"),
        ('strategies = ["smart", 3]\n', "key 'strategies': must be a list of strings"),
        ('segmenter = "nope"\n', "key 'segmenter': unknown segmenter 'nope'"),
        ('runtime = "tpu"\n', "key 'runtime': --runtime must be one of auto, torch, openvino"),
        ("max_steps = 3\nmax-steps = 4\n", "given twice"),
        ("max_steps = = 3\n", "not TOML"),
        ("workers = " + "9" * 5000 + "\n", "not TOML smartx can read"),
        ("budgets = " + "[" * 5000 + "]" * 5000 + "\n", "not TOML smartx can read"),
    ],
)
def test_a_bad_sweep_file_is_one_line_naming_file_and_key(tmp_path, monkeypatch, text, words):
    toml = tmp_path / "bad.toml"
    toml.write_text(text)
    out = tmp_path / "out"
    code, stdout, err = run_main(monkeypatch, "evaluate", "--config", str(toml), "--out", str(out))
    assert code == 2, (code, err, stdout[-500:])
    line = err.strip()
    assert "\n" not in line and "Traceback" not in line and str(toml) in line and words in line, line
    assert not out.exists()  # nothing written


# ---- sweep keys ---------------------------------------------------------------------------

# computed on the code before the configs were single-sourced: an existing results folder
# must still resume (the record key hashes EpisodeConfig.to_dict())
PINNED_CONFIG = {
    "backend": "pybullet",
    "backend_config": {
        "renderer": "auto",
        "robot": "gripper",
        "robot_root": None,
        "settle_max_steps": 2000,
        "settle_velocity": 0.01,
        "time_step": 1.0 / 240.0,
    },
    "budget": None,
    "combine": "median",
    "eta": 0.5,
    "fusion": "v2",
    "lam": 0.1,
    "max_steps": 8,
    "merge_h": None,
    "model": None,
    "noise_seed": None,
    "pictures": False,
    "rig": {
        "cameras": 5,
        "distance": 0.55,
        "far": 3.0,
        "height": 480,
        "near": 0.05,
        "target": [0.0, 0.0, 0.0],
        "tilt_deg": 30.0,
        "vfov_deg": 70.0,
        "width": 640,
    },
    "seed": 3,
    "segmenter": "oracle",
    "stop_changes": 7,
    "strategy": "smart",
    "threshold": 0.6,
}
PINNED_KEYS = [
    ("none|-|f1cec62171bec68a", 347648861),
    ("none|fusion=paper|99eb598fe27607f0", 1868087786),
    ("none|cameras=3|9e075487d4543f1f", 2722986087),
    ("none|cameras=3,fusion=paper|3c171b488fe24713", 3729533495),
    ("smart|t=0.6|9995e84ebd45204d", 199030106),
    ("smart|t=0.6,fusion=paper|c69367123d1672bf", 4034951445),
    ("smart|t=0,cameras=3|813680e26cec11e5", 3704873718),
    ("smart|t=0,cameras=3,fusion=paper|a02a79c1dc2f623a", 2236605698),
    ("random|budget=4|151ff4148cfd685c", 4238609966),
]


def test_sweep_keys_and_fingerprint_stay_as_they_were(monkeypatch):
    import smartx.evaluation.sweep as sweep

    monkeypatch.setattr(sweep, "host", lambda: "test-host")
    monkeypatch.setattr(sweep, "__version__", "0.0-test")
    # what `smartx evaluate --segmenter oracle --max-steps 8 --seed 3` builds
    monkeypatch.delenv("SMARTX_ROBOT_ROOT", raising=False)  # it fills in robot_root
    base = plan_sweep(SweepOptions(scenes=Path("."), segmenter="oracle", max_steps=8, seed=3))[1]
    # the oracle runs no network: auto is torch, so the keys are those of every sweep before the knob
    assert base == EpisodeConfig(
        threshold=0.6, segmenter="oracle", max_steps=8, seed=3, pictures=False, runtime="torch"
    )
    assert json.loads(json.dumps(base.to_dict(), sort_keys=True)) == PINNED_CONFIG
    assert sweep.config_fingerprint(base, "proxy", None) == "8267ee0f9241604e"
    assert sweep.config_hash(base, "proxy", "0123456789abcdef") == "44e28a3d42defdca"
    ref = sweep.SceneRef("scenes/scene_0000.json", "f" * 64, "easy")
    stamp = sweep.Stamp("proxy", None, "fp")
    jobs = sweep.make_jobs(
        [ref],
        ("none", "smart"),
        [(0.6, 5, None), (0.0, 3, None)],
        base,
        None,
        "proxy",
        stamp,
        ("v2", "paper"),
    )
    jobs += sweep.make_jobs([ref], ("random",), [(None, 5, 4)], base, None, "proxy", stamp)
    assert [(j.key.split("|", 1)[1], j.config.seed) for j in jobs] == PINNED_KEYS
