"""Training recipes: ``smartx train-seg --config FILE`` takes its options from a TOML file,
the command line overrides it, and a bad file is a one-line error naming the file and key."""

import re
import subprocess
import sys
from pathlib import Path

import pytest

RECIPES = sorted((Path(__file__).resolve().parents[2] / "recipes").glob("*.toml"))


def train_seg(*args, cwd):
    return subprocess.run(
        [sys.executable, "-m", "smartx.cli", "train-seg", *args], capture_output=True, text=True, cwd=cwd
    )


def one_error(res) -> str:
    lines = res.stderr.strip().splitlines()
    assert res.returncode == 2 and len(lines) == 1 and lines[0].startswith("error: "), res.stderr
    return lines[0]


@pytest.mark.parametrize("recipe", RECIPES, ids=[p.name for p in RECIPES])
def test_every_shipped_recipe_is_read_whole(recipe, tmp_path):
    # every key parses and converts: the command gets as far as opening the datasets it names
    error = one_error(train_seg("--config", str(recipe), "--out", "run", cwd=tmp_path))
    assert re.fullmatch(r"error: dataset \w+ does not exist", error), error
    assert not (tmp_path / "run").exists()


def test_the_command_line_overrides_the_file(tmp_path):
    (tmp_path / "r.toml").write_text('data = ["from_file"]\nout = "run"\noffset_balance = 2\n')
    assert "--offset-balance must be in [0, 1]" in one_error(train_seg("--config", "r.toml", cwd=tmp_path))
    # a list option given on the command line replaces the file's list
    res = train_seg("--config", "r.toml", "--offset-balance", "0.5", "--data", "given", cwd=tmp_path)
    assert "dataset given does not exist" in one_error(res)


@pytest.mark.parametrize(
    ("text", "says"),
    [
        ('data = ["a"]\nfoo = 1\n', "r.toml: unknown key 'foo'"),
        ('data = "a"\n', "r.toml: key 'data' must be an array"),
        ('data = ["a"]\nlr = [1, 2]\n', "r.toml: key 'lr' must be one value"),
        ('data = ["a"]\ninput-size = "64x64"\ninput_size = "64x64"\n', "key 'input_size' is given twice"),
        ("data = [\n", "--config r.toml: not TOML"),
    ],
)
def test_a_bad_recipe_is_one_line_naming_file_and_key(tmp_path, text, says):
    (tmp_path / "r.toml").write_text(text)
    assert says in one_error(train_seg("--config", "r.toml", "--out", "run", cwd=tmp_path))
    assert not (tmp_path / "run").exists()
