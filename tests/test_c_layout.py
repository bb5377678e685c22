"""The generated C is wrapped at the layout's width (derive/codegen/backends/c/layout.py),
and wrapping changes only where lines break: the C token stream, the preprocessor
directives and the words of every comment stay as the templates rendered them."""
from __future__ import annotations

import dataclasses
import re

import pytest
from conftest import ROOT

from derive.codegen.backends.c import layout

C_FILES = sorted((ROOT / "generated" / "c").glob("*.[ch]"))
_COMMENT = re.compile(r"/\*.*?\*/", re.S)
_C_TOKEN = re.compile(r"""
    "(?:[^"\\\n]|\\.)*" | \.?[0-9](?:[eEpP][+-]|[0-9A-Za-z_.])* | [A-Za-z_][0-9A-Za-z_]*
  | \.\.\. | <<= | >>= | -> | \+\+ | -- | << | >> | <= | >= | == | != | && | \|\| | [-+*/%&|^]= | \#\# | \S
""", re.X)


def c_tokens(text: str) -> list[str]:
    """The C tokens of ``text`` (comments are not tokens: each is one space)."""
    return _C_TOKEN.findall(_COMMENT.sub(" ", text))


def directives(text: str) -> list[str]:
    """The preprocessor directives of ``text``, comments removed, spaces collapsed."""
    code = _COMMENT.sub(" ", text)
    return [" ".join(line.split()) for line in code.split("\n") if line.lstrip().startswith("#")]


def comment_words(text: str) -> list[str]:
    """The words of every comment, without the `` * `` that begins a line of a block."""
    return [word for comment in _COMMENT.findall(text)
            for k, line in enumerate(comment.split("\n"))
            for word in (re.sub(r"^\s*\*(?!/)", "", line) if k else line).split()]


def assert_same_but_layout(old: str, new: str):
    assert c_tokens(new) == c_tokens(old)
    assert directives(new) == directives(old)
    assert comment_words(new) == comment_words(old)


def test_a_long_statement_breaks_at_its_outermost_loosest_operators():
    line = "        const forcestab_real w1 = " + " + ".join(f"x{k}*(y{k} - z{k})" for k in range(40)) + ";"
    lines = layout.wrap(line).split("\n")
    assert len(lines) > 3 and all(len(x) <= layout.WIDTH for x in lines)
    assert all(x.startswith(" " * (8 + layout.CONTINUATION) + "+ ") for x in lines[1:])
    assert_same_but_layout(line, "\n".join(lines))


def test_comments_break_between_words_and_directives_stay_one_line():
    words = " ".join(f"word{k}" for k in range(60))
    text = "\n".join([f"/* {words} */", "/**", f" * {words}", " */",
                      f"#define FORCESTAB_X FORCESTAB_R(1.0)  /* {words} */", "int x;"])
    wrapped = layout.wrap(text)
    assert all(len(x) <= layout.WIDTH for x in wrapped.split("\n"))
    assert "\n *   word" in wrapped and "\n   word" in wrapped
    define = wrapped.split("\n").index(next(x for x in wrapped.split("\n") if x.startswith("#define")))
    after = wrapped.split("\n")[define + 1]
    assert after.startswith(" " * len("#define FORCESTAB_X FORCESTAB_R(1.0)  /* ")) and after.lstrip()[:4] == "word"
    assert_same_but_layout(text, wrapped)


def test_a_token_longer_than_the_width_stays_whole():
    line = "    x = " + "y" * 200 + " + z;"
    more = "\n" + " " * (4 + layout.CONTINUATION)
    assert layout.wrap(line) == "    x =" + more + "y" * 200 + more + "+ z;"


@pytest.mark.parametrize("path", C_FILES, ids=lambda p: p.name)
def test_no_generated_c_line_exceeds_the_width_but_a_single_token(path):
    text = path.read_text(encoding="utf-8")
    assert layout.wrap(text) == text, "wrapping the generated C again changes nothing"
    too_long = [line for line in text.split("\n") if len(line) > layout.WIDTH and not re.fullmatch(r"\s*\S+", line)]
    assert not too_long


@pytest.mark.parametrize("path", C_FILES, ids=lambda p: p.name)
@pytest.mark.parametrize("width", [40, 80])
def test_wrapping_at_any_width_changes_only_the_layout(path, width):
    text = path.read_text(encoding="utf-8")
    wrapped = layout.wrap(text, width)
    assert layout.wrap(wrapped, width) == wrapped
    assert_same_but_layout(text, wrapped)


@pytest.mark.build
def test_the_generated_c_is_the_templates_rendering_wrapped(rendered, monkeypatch):
    """The C as the templates render it (the layout off) and as generated: the same tokens,
    directives and comment words, and the rendering had lines to wrap."""
    from derive import codegen, models
    c = codegen.BACKENDS["c"]
    monkeypatch.setitem(codegen.BACKENDS, "c", dataclasses.replace(c, layout=None))
    env = codegen.environment(ROOT / "templates")
    for name in models.names():
        unwrapped = codegen.render_model(models.derivation(name), env)
        for path in c.paths(name):
            assert max(len(line) for line in unwrapped[path].split("\n")) > layout.WIDTH
            # the header's content hash is of its own (wrapped) text: compared without it
            assert_same_but_layout(*(re.sub(r'(_HASH) "[0-9a-f]{16}"', r'\1 ""', text)
                                     for text in (unwrapped[path], rendered[path])))
