"""The README is short and true: its two set-up commands come first, every Python example in it
runs (with the bash block just before it, which makes what it reads), and every ``smartx`` line
it shows names a command and options that exist. The user docs carry no issue numbers."""

from __future__ import annotations

import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest
import typer

from smartx.cli.main import app

ROOT = Path(__file__).resolve().parents[2]
README = ROOT / "README.md"
SETUP = [
    "bash scripts/setup.sh && .venv/bin/smartx demo",
    "bash scripts/setup.sh && bash scripts/test.sh",
]
# pages that say what is true now (docs/experiments/ holds the history)
USER_DOCS = [README, ROOT / "CONTRIBUTING.md", ROOT / "assets/models/MODEL_CARD.md"] + sorted(
    p for p in (ROOT / "docs").rglob("*.md") if "experiments" not in p.parts
)


def blocks(text: str) -> list[tuple[str, str]]:
    """The fenced code blocks, as (language, code)."""
    return re.findall(r"^```(\w*)\n(.*?)^```", text, flags=re.S | re.M)


def test_the_readme_is_short_and_starts_with_the_two_commands():
    text = README.read_text()
    assert len(text.splitlines()) <= 250
    lang, first = blocks(text)[0]
    assert lang == "bash" and [line.split("#")[0].strip() for line in first.splitlines()] == SETUP
    assert text.index("```") < text.index("\n## ")  # before anything else
    for script in ("scripts/setup.sh", "scripts/test.sh"):
        assert (ROOT / script).is_file()


def test_user_docs_carry_no_issue_numbers():
    issue = re.compile(r"(?<![\w&/])#\d+\b|\b[Ii]ssue #?\d+")
    hits = [
        f"{p.relative_to(ROOT)}:{n}: {line.strip()}"
        for p in USER_DOCS
        for n, line in enumerate(p.read_text().splitlines(), 1)
        if issue.search(line)
    ]
    assert not hits, hits


def _commands(group, prefix=()) -> dict[tuple[str, ...], set[str]]:
    """Every command path of the CLI and the option spellings it takes."""
    out = {}
    for name, cmd in getattr(group, "commands", {}).items():
        path = (*prefix, name)
        if hasattr(cmd, "commands"):
            out.update(_commands(cmd, path))
        else:
            out[path] = {o for p in cmd.params for o in (*p.opts, *p.secondary_opts)}
    return out


def smartx_lines(text: str) -> list[str]:
    """The ``smartx ...`` command lines of a page's bash blocks, comments and shell tails cut."""
    lines = []
    for lang, code in blocks(text):
        if lang != "bash":
            continue
        for line in code.replace("\\\n", " ").splitlines():  # continuation lines joined
            line = line.strip().split(" # ")[0].split(";")[0].split(" && ")[0]
            if line.startswith("smartx "):
                lines.append(line)
    return lines


DOCS_WITH_COMMANDS = [README, *USER_DOCS[1:]]


@pytest.mark.parametrize(
    "page", DOCS_WITH_COMMANDS, ids=[str(p.relative_to(ROOT)) for p in DOCS_WITH_COMMANDS]
)
def test_every_smartx_line_names_a_command_and_its_options(page):
    commands = _commands(typer.main.get_command(app))
    wrong = []
    for line in smartx_lines(page.read_text()):
        words = shlex.split(line.replace("$", "X"))[1:]
        path = next((p for n in (2, 1) if (p := tuple(words[:n])) in commands), None)
        if path is None:
            wrong.append(f"{line}: no such command")
            continue
        unknown = {w.split("=")[0] for w in words if w.startswith("--")} - commands[path] - {"--help"}
        if unknown:
            wrong.append(f"{line}: {sorted(unknown)}")
    assert not wrong, wrong


@pytest.mark.slow
def test_the_readme_examples_run(tmp_path):
    found = blocks(README.read_text())
    env = {**os.environ, "OMP_NUM_THREADS": "1", "PYTHONDONTWRITEBYTECODE": "1"}
    ran = 0
    for i, (lang, code) in enumerate(found):
        if lang != "python":
            continue
        before_lang, before = found[i - 1]
        if before_lang == "bash":  # makes what the example reads
            for line in smartx_lines(f"```bash\n{before}```\n"):
                done = subprocess.run(
                    [sys.executable, "-m", "smartx.cli", *shlex.split(line)[1:]],
                    cwd=tmp_path,
                    env=env,
                    capture_output=True,
                    text=True,
                )
                assert done.returncode == 0, f"{line}\n{done.stderr}"
        done = subprocess.run(
            [sys.executable, "-c", code], cwd=tmp_path, env=env, capture_output=True, text=True, timeout=600
        )
        assert done.returncode == 0, f"README example {i} failed:\n{code}\n{done.stderr}"
        assert done.stdout.strip()  # it printed what it says it prints
        ran += 1
    assert ran >= 2  # the Explorer and the gym examples


@pytest.mark.slow
def test_the_demo_prints_what_the_readme_says_for_this_kind_of_cpu(tmp_path):
    """The README gives the demo's pushes and F1 for each kind of CPU (INT8 where it has VNNI,
    else bf16 or fp32); this machine's kind must print its line (the whole demo: ~15-50 s)."""
    from smartx.core.host import bf16, vnni

    said = dict(
        (kind, (int(n), f1))
        for kind, n, f1 in re.findall(
            r"\*\*(int8|bf16|fp32)\*\*[^*]*?(\d+) pushes,\s+F1 ([\d.]+)", README.read_text()
        )
    )
    assert set(said) == {"int8", "bf16", "fp32"}, said
    env = {k: v for k, v in os.environ.items() if k not in ("SMARTX_YCB_ROOT", "SMARTX_ASSETS")}
    done = subprocess.run(
        [sys.executable, "-m", "smartx.cli", "demo", "--out", str(tmp_path / "demo")],
        capture_output=True,
        text=True,
        env={**env, "COLUMNS": "200"},
        timeout=600,
    )
    assert done.returncode == 0, done.stderr
    pushes, f1 = said["int8" if vnni() else "bf16" if bf16() else "fp32"]
    assert f"smart: {pushes} pushes" in done.stdout and f"F1 {f1} " in done.stdout, done.stdout
