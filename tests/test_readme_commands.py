"""Every runnable command of the README and of the pages in docs/ is run, in this process
(``conftest.run_cli``), and prints what the page shows.

The convention: a fenced block marked ``console`` holds commands, each on a line starting
with ``$ forcestab`` (a trailing backslash continues it on the next line, a ``#`` starts a
comment), followed by what it prints. A shown line must be printed, in that order (lines
left out are marked ``...``, which is only a reminder); a number in it must agree with the
printed one to the digits shown (or to 1e-9 relative, for the last digits of a full
double). A line ``[exit N]`` says the command exits with N (otherwise 0). The commands of
a page run in order in one fresh folder (what ``generate`` or ``examples --copy`` writes is
there for the commands after it). Commands that derive, compile, sample or sweep a grid — and any
command after a ``generate`` in the same page — are in the ``build`` tier; the rest run in
the default one. Other fenced blocks (``sh``, ``python``, ``c``, ``text``) are not run."""
from __future__ import annotations

import re
import shlex
from dataclasses import dataclass

import pytest
from conftest import ROOT, run_cli

PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
BUILD_COMMANDS = {"generate", "check", "reproduce", "chart", "robustness", "bench", "intervals"}
BUILD_OPTIONS = {"--backend=c", "--executor"}
NUMBER = re.compile(r"[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?")


@dataclass(frozen=True)
class Command:
    page: str
    index: int
    argv: tuple[str, ...]
    shown: tuple[str, ...]
    exit: int
    build: bool

    def __str__(self):
        return f"{self.page}#{self.index}: forcestab {' '.join(self.argv)}"


def _blocks(text: str):
    """The bodies of the ``console`` blocks of a Markdown text."""
    return re.findall(r"^```console\n(.*?)^```", text, flags=re.S | re.M)


def _commands(page) -> list[Command]:
    name = page.relative_to(ROOT).as_posix()
    found: list[Command] = []
    after_generate = False
    for body in _blocks(page.read_text(encoding="utf-8")):
        lines = body.splitlines()
        i = 0
        while i < len(lines):
            line = lines[i]
            if not line.startswith("$ "):
                raise AssertionError(f"{name}: a console block starts with a command, not {line!r}")
            command = line[2:]
            while command.endswith("\\"):
                i += 1
                command = command[:-1] + " " + lines[i].strip()
            i += 1
            shown = []
            while i < len(lines) and not lines[i].startswith("$ "):
                shown.append(lines[i])
                i += 1
            words = shlex.split(command, comments=True)
            assert words[0] == "forcestab", f"{name}: a console block runs forcestab only, not {command!r}"
            argv = tuple(words[1:])
            codes = [int(m.group(1)) for s in shown if (m := re.fullmatch(r"\[exit (\d+)\]", s.strip()))]
            shown = [s for s in shown if s.strip() not in ("...", "") and not re.fullmatch(r"\[exit \d+\]", s.strip())]
            build = after_generate or argv[0] in BUILD_COMMANDS or any(
                a in BUILD_OPTIONS or a.startswith("--executor") for a in _joined(argv))
            after_generate = after_generate or argv[0] == "generate"
            found.append(Command(name, len(found), argv, tuple(shown), codes[0] if codes else 0, build))
    return found


def _joined(argv):
    """``--backend c`` as ``--backend=c``, to look options up."""
    for a, b in zip(argv, (*argv[1:], "")):
        yield f"{a}={b}" if a == "--backend" else a


COMMANDS = [c for page in PAGES for c in _commands(page)]


def _numbers_agree(shown: str, printed: str) -> bool:
    a, b = float(shown), float(printed)
    mantissa = re.split(r"[eE]", shown)[0]
    decimals = len(mantissa.split(".")[1]) if "." in mantissa else 0
    exponent = int(re.split(r"[eE]", shown)[1]) if re.search(r"[eE]", shown) else 0
    half_unit = 0.5 * 10.0 ** (exponent - decimals)
    return abs(a - b) <= max(half_unit * (1 + 1e-12), 1e-9 * abs(b))


def _line_matches(shown: str, printed: str) -> bool:
    shown_text, printed_text = NUMBER.split(shown.rstrip()), NUMBER.split(printed.rstrip())
    shown_numbers, printed_numbers = NUMBER.findall(shown), NUMBER.findall(printed)
    return (shown_text == printed_text and len(shown_numbers) == len(printed_numbers)
            and all(_numbers_agree(s, p) for s, p in zip(shown_numbers, printed_numbers)))


def missing_lines(shown, printed) -> list[str]:
    """The shown lines not found, in order, among the printed ones."""
    printed = list(printed)
    at, missing = 0, []
    for line in shown:
        for j in range(at, len(printed)):
            if _line_matches(line, printed[j]):
                at = j + 1
                break
        else:
            missing.append(line)
    return missing


class _Pages:
    """One fresh folder per page, and the commands of it that already ran there."""

    def __init__(self, factory):
        self.factory, self.folders, self.ran = factory, {}, {}

    def run(self, command: Command):
        folder = self.folders.setdefault(command.page, self.factory.mktemp("page"))
        done = self.ran.setdefault(command.page, set())
        for earlier in COMMANDS:  # a default-tier command needs no build-tier one before it
            if (earlier.page == command.page and earlier.index < command.index and earlier.index not in done
                    and (command.build or not earlier.build)):
                run_cli(*earlier.argv, cwd=folder)
                done.add(earlier.index)
        result = run_cli(*command.argv, cwd=folder)
        done.add(command.index)
        return result, folder


@pytest.fixture(scope="module")
def pages(tmp_path_factory):
    return _Pages(tmp_path_factory)


def _case(command: Command):
    return pytest.param(command, id=str(command).replace(" ", "_")[:120],
                        marks=[pytest.mark.build] if command.build else [])


def test_the_pages_hold_runnable_commands():
    readme = [c for c in COMMANDS if c.page == "README.md"]
    assert len(readme) >= 8 and any(not c.build for c in readme) and any(c.build for c in readme)


@pytest.mark.parametrize("command", [_case(c) for c in COMMANDS])
def test_a_shown_command_prints_what_the_page_shows(command, pages):
    result, folder = pages.run(command)
    printed = (result.stdout + result.stderr).replace(f"{folder}/", "").replace(str(folder), ".").splitlines()
    assert result.returncode == command.exit, f"{command}: exit {result.returncode}\n{result.stderr}"
    missing = missing_lines(command.shown, printed)
    assert not missing, f"{command}: not printed: {missing}\nprinted:\n" + "\n".join(printed)


@pytest.mark.parametrize("shown, printed, agree", [
    ("kF = 0.0943925", "kF = 0.09439246693887982", True),
    ("kF = 0.0943925", "kF = 0.09439346693887982", False),
    ("x = 2.773815494093844", "x = 2.7738154940938445", True),
    ("T = 9.94e-3 s", "T = 0.00994 s", True),
    ("T = 9.94e-3 s", "T = 9.943e-3 s", True),
    ("stable = False", "stable = True", False),
])
def test_the_number_convention(shown, printed, agree):
    assert _line_matches(shown, printed) is agree
