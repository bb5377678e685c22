"""The README starts where a user starts (issue 21): a table of contents linking every
section, the user's sections before the developer's, what each extra brings, the papers
cited by reference rather than by a path outside a clone, no install from an index the
package is not published on, the long reference parts in linked docs/ pages, and the
tools the tests use named. (That its commands run: tests/test_readme_commands.py.)"""
from __future__ import annotations

import re
import tomllib

from conftest import ROOT

README = (ROOT / "README.md").read_text(encoding="utf-8")
SECTIONS = re.findall(r"^## (.+)$", README, flags=re.M)
USERS = ("Install", "A first answer in a minute", "Command line", "Your own model", "Embedding the C", "Notebooks")
DEVELOPERS = ("The two commands", "What the tests need", "Architecture", "Papers", "Errata")


def _anchor(title: str) -> str:
    return "#" + re.sub(r"[^\w\- ]", "", title.lower()).replace(" ", "-")


def test_a_table_of_contents_links_every_section():
    contents = README.split("## Contents", 1)[1].split("\n## ", 1)[0]
    linked = set(re.findall(r"\]\((#[^)]+)\)", contents))
    assert {_anchor(s) for s in SECTIONS if s != "Contents"} <= linked, linked


def test_the_users_sections_come_before_the_developers():
    at = {s: i for i, s in enumerate(SECTIONS)}
    assert set(USERS) | set(DEVELOPERS) <= set(at), SECTIONS
    assert max(at[s] for s in USERS) < min(at[s] for s in DEVELOPERS), SECTIONS


def test_every_extra_is_listed_with_what_it_brings():
    extras = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]["optional-dependencies"]
    rows = {m.group(1) for m in re.finditer(r"^\| `\.\[(\w+)\]` \|", README, flags=re.M)}
    assert set(extras) <= rows, set(extras) - rows
    plain = next(line for line in README.splitlines() if line.startswith("| `.` |"))
    generate = next(line for line in README.splitlines() if line.startswith("| `.[generate]` |"))
    # "pip install . is enough" was wrong for these: they need Matplotlib
    assert "Matplotlib" in generate and all(c in generate for c in ("chart -o", "reproduce", "notebooks")), generate
    assert "reproduce" not in plain and "chart -o" not in plain, plain


def test_the_papers_are_cited_by_reference_not_by_a_path():
    assert "shared/papers" not in README and "../" not in README
    papers = README.split("## Papers", 1)[1].split("\n## ", 1)[0]
    for model in ("drill", "cooperating", "two_dof_delay", "act_and_wait"):
        row = next(line for line in papers.splitlines() if line.startswith(f"| `{model}`"))
        assert re.search(r'"[^"]{20,}"', row), row  # a title in quotes, with its authors before it


def test_the_install_is_from_a_clone_not_an_index():
    assert "not on PyPI" in README
    assert not re.search(r"pip install ['\"]?forcestab", README)


def test_the_long_reference_is_in_linked_pages():
    linked = set(re.findall(r"\]\((docs/[\w-]+\.md)\)", README))
    pages = {p.relative_to(ROOT).as_posix() for p in (ROOT / "docs").glob("*.md")}
    assert linked and linked <= pages, linked - pages
    assert len(README.splitlines()) < 400  # the issue found 924 lines


def test_the_tools_the_tests_use_are_named():
    needs = README.split("## What the tests need", 1)[1].split("\n## ", 1)[0]
    for tool in ("clang", "arm-none-eabi-gcc", "qemu-system-arm", "cmake"):
        assert f"`{tool}`" in needs, tool
