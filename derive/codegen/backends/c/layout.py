"""The layout of the generated C: lines wrapped at :data:`WIDTH` columns, changing only
where lines break. A statement breaks after a comma or an assignment, or before a binary
operator, preferring the outermost parentheses and the loosest operator, with
:data:`CONTINUATION` more columns of indentation; a comment breaks between words (a line
of a ``/** ... */`` block goes on with the block's `` * `` and two more columns, any other
comment with spaces under its text). Preprocessor code and single tokens longer than a
line stay whole. A pure function of the text (deterministic), and wrapping wrapped text
changes nothing. Knows no model."""
from __future__ import annotations

import re

WIDTH = 120
"""The widest line, in characters, where a line can be broken."""
CONTINUATION = 8
"""Columns of indentation a continued statement adds to its first line."""

_TOKEN = re.compile(r"""
    (?P<comment>/\*.*?(?:\*/|$))
  | (?P<string>"(?:[^"\\]|\\.)*"|'(?:[^'\\]|\\.)*')
  | (?P<number>\.?[0-9](?:[eEpP][+-]|[0-9A-Za-z_.])*)
  | (?P<name>[A-Za-z_][0-9A-Za-z_]*)
  | (?P<punct>\.\.\.|<<=|>>=|->|\+\+|--|<<|>>|<=|>=|==|!=|&&|\|\||[-+*/%&|^!=<>]=|\#\#|\S)
""", re.VERBOSE)
"""A C token (maximal munch, numbers as preprocessing numbers) or a comment, to the end
of the line if it does not close there."""

_LOOSENESS = {",": 0, ";": 0, "=": 1, "?": 2, ":": 2, "||": 3, "&&": 4, "|": 5, "^": 6, "&": 7, "==": 8, "!=": 8,
              "<": 9, ">": 9, "<=": 9, ">=": 9, "<<": 10, ">>": 10, "+": 11, "-": 11, "*": 12, "/": 12, "%": 12}
"""Where a statement breaks best, loosest first: after a comma, semicolon or assignment,
else before the binary operator of lowest precedence."""
_AFTER = {",", ";", "="}
"""The breaks that end a line (before the other operators of :data:`_LOOSENESS`)."""
_NOT_OPERANDS = {"return", "sizeof", "case", "else", "forcestab_real", "int", "void", "double", "float", "char"}
"""Names after which an operator is unary (``return -x``) or a declarator (``int *p``)."""
_DECORATION = re.compile(r"\s*\*?\s*")
"""The start of a line inside a block comment: indentation and its `` * ``."""


def wrap(text: str, width: int = WIDTH) -> str:
    """``text`` (C source) with every line longer than ``width`` broken where it can be."""
    lines, in_comment = [], False
    for line in text.split("\n"):
        lines.extend(_wrap_line(line, in_comment, width) if len(line) > width else [line])
        in_comment = _ends_in_comment(line, in_comment)
    return "\n".join(lines)


def _ends_in_comment(line: str, in_comment: bool) -> bool:
    """Whether a block comment is still open at the end of ``line``."""
    if in_comment:
        end = line.find("*/")
        if end < 0:
            return True
        line = line[end + 2:]
    if "/*" not in line:  # no comment opens in it (most lines: tokenized only where one might)
        return False
    return any(t.lastgroup == "comment" and not t.group().endswith("*/") for t in _TOKEN.finditer(line))


def _wrap_line(line: str, in_comment: bool, width: int) -> list[str]:
    if in_comment:
        if "*/" in line[:-2]:
            return [line]
        decoration = _DECORATION.match(line).group()
        return _words(decoration, line[len(decoration):], decoration + "  ", width)
    tokens = [(m.lastgroup, m.group(), m.start()) for m in _TOKEN.finditer(line)]
    indent = line[:len(line) - len(line.lstrip())]
    comment = tokens[-1] if tokens and tokens[-1][0] == "comment" else None
    code = tokens[:-1] if comment else tokens
    if not code:
        start = len(indent)
        return _words(indent, line[start:], indent + "   ", width)
    if line.lstrip().startswith("#"):
        lines = [line[:code[-1][2] + len(code[-1][1])]]
    else:
        lines = _statement(line, code, indent, width)
    if comment:
        gap = line[code[-1][2] + len(code[-1][1]):comment[2]]
        lines[-1:] = _words(lines[-1] + gap, comment[1], " " * (len(lines[-1] + gap) + 3), width)
    return lines


def _words(first: str, text: str, prefix: str, width: int) -> list[str]:
    """``first`` then the words of ``text`` (a comment, or the rest of one), each line
    filled to ``width`` (a longer word alone), the lines after the first beginning with
    ``prefix``; a comment's opening ``/*`` keeps its first word, its closing ``*/`` its
    last."""
    pieces = re.split(r"(\s+)", text)
    if len(pieces) > 2 and pieces[-1] == "*/":
        pieces[-3:] = ["".join(pieces[-3:])]
    lines, line, words = [], first + pieces[0], pieces[0] not in ("", "/*")
    for gap, word in zip(pieces[1::2], pieces[2::2], strict=True):
        if words and len(line) + len(gap) + len(word) > width:
            lines.append(line)
            line = prefix + word
        else:
            line += gap + word
        words = True
    return lines + [line]


def _statement(line: str, code: list[tuple], indent: str, width: int) -> list[str]:
    """The code of ``line`` in lines of at most ``width`` where it can break: each line
    ends at the outermost, loosest break that fills at least half of it (any break that
    fits if none does; the first break after a longer token)."""
    ends = [start + len(text) for _, text, start in code]
    breaks = _breaks(code)
    lines, first, offset, head = [], 0, 0, ""
    while True:
        room = width - len(head)
        later = [i for i in breaks if i > first]
        if ends[-1] - offset <= room or not later:
            return lines + [head + line[offset:ends[-1]]]
        fits = [i for i in later if ends[i - 1] - offset <= room]
        if fits:
            full = [i for i in fits if ends[i - 1] - offset >= room // 2] or fits
            cut = min(full, key=lambda i: (breaks[i], -i))
        else:
            cut = later[0]
        lines.append(head + line[offset:ends[cut - 1]])
        first, offset, head = cut, code[cut][2], indent + " " * CONTINUATION


def _operand_end(token: tuple) -> bool:
    """Whether ``token`` ends an operand (then an operator after it is binary)."""
    kind, text, _ = token
    return kind in ("name", "number") and text not in _NOT_OPERANDS or text in (")", "]")


def _breaks(code: list[tuple]) -> dict[int, tuple[int, int]]:
    """Token index -> (parenthesis depth, looseness) of a break before that token."""
    breaks, depth = {}, 0
    for i, (_, text, _) in enumerate(code):
        if i and code[i - 1][1] in _AFTER:
            breaks[i] = (depth, _LOOSENESS[code[i - 1][1]])
        elif i and text in _LOOSENESS and text not in _AFTER and (text in ("?", ":") or _operand_end(code[i - 1])):
            breaks[i] = (depth, _LOOSENESS[text])
        if text in ("(", "[", "{"):
            depth += 1
        elif text in (")", "]", "}"):
            depth -= 1
    return breaks
