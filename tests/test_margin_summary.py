"""``forcestab margin`` prints its stable delay intervals summarised (the first ones and
their count), every one with --all or --json, and --help explains every field."""
from __future__ import annotations

import ast
import json
import re

import pytest
from conftest import run_cli

ROBOT = ("kF=0.1", "m1=2", "k=8e3", "b=0", "JG=1.14e-6", "r=0.057", "j=350", "Mp=0.0147", "Mn=0.0049", "phi_n=628",
         "Un=27", "M2=0.5")


@pytest.fixture(scope="module")
def answers():
    found = {}
    for flag in ("--json", "--all", None):
        done = run_cli("margin", "drill", "T", *ROBOT, *([flag] if flag else []))
        assert done.returncode == 0, done.stderr
        found[flag] = done.stdout
    return found


def test_the_summary_names_the_first_intervals_and_their_count(answers):
    full = json.loads(answers["--json"])["intervals"]
    assert len(full) > 3
    line = next(x for x in answers[None].splitlines() if x.startswith("intervals = "))
    assert len(line) < 200 and f"{len(full)} in all" in line
    shown = [tuple(map(float, pair)) for pair in re.findall(r"\(([-\d.e+]+), ([-\d.e+]+)\)", line)]
    assert shown == [pytest.approx(tuple(pair), rel=1e-5) for pair in full[:3]]
    assert len(answers[None]) < 2000


def test_all_lists_every_interval(answers):
    full = json.loads(answers["--json"])["intervals"]
    line = next(x for x in answers["--all"].splitlines() if x.startswith("intervals = "))
    assert [list(p) for p in ast.literal_eval(line.removeprefix("intervals = "))] == full


def test_help_explains_every_field(answers):
    done = run_cli("margin", "--help")
    keys = set(json.loads(answers["--json"])) - {"T"}
    assert done.returncode == 0 and all(re.search(rf"\b{k}\b", done.stdout) for k in keys), keys
