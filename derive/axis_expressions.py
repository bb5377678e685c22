"""Parameters given as arithmetic expressions of a chart's axes (``forcestab chart --let``):
e.g. a PI loop written with its integral time Ti charted over its two gains kp and ki by
``--let Ti=kp/ki``. Numbers, the axis names, + − * / ** and parentheses; nothing else is
evaluated (the expression is parsed, never passed to ``eval``)."""
from __future__ import annotations

import ast
import operator

import numpy as np

_BINARY = {ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul, ast.Div: operator.truediv,
           ast.Pow: operator.pow}
_UNARY = {ast.USub: operator.neg, ast.UAdd: operator.pos}


def names(text: str) -> set[str]:
    """The names ``text`` refers to (empty where it does not parse: :func:`parse` says why)."""
    try:
        return {n.id for n in ast.walk(ast.parse(text, mode="eval")) if isinstance(n, ast.Name)}
    except SyntaxError:
        return set()


def parse(name: str, text: str, axes: tuple[str, ...]) -> ast.Expression:
    """The checked syntax tree of ``text``; ValueError naming ``name`` if it is not arithmetic of
    numbers and the ``axes``."""
    try:
        tree = ast.parse(text, mode="eval")
    except SyntaxError:
        raise ValueError(f"--let {name}: {text!r} is not an arithmetic expression") from None
    for node in ast.walk(tree):
        if isinstance(node, ast.Name) and node.id not in axes:
            raise ValueError(f"--let {name}: {node.id!r} is not an axis; the axes are {', '.join(axes)}")
        if isinstance(node, ast.Constant) and (isinstance(node.value, bool)
                                               or not isinstance(node.value, (int, float))):
            raise ValueError(f"--let {name}: {node.value!r} is not a number")
        if not isinstance(node, (ast.Expression, ast.BinOp, ast.UnaryOp, ast.Name, ast.Constant, ast.Load,
                                 *_BINARY, *_UNARY)):
            raise ValueError(f"--let {name}: only numbers, the axes, + - * / ** and parentheses are allowed in "
                             f"{text!r}")
    return tree


def evaluate(tree: ast.Expression, values: dict) -> np.ndarray:
    """The expression at arrays (or numbers) of the axes, in float64 (IEEE: a division by zero
    gives inf or NaN, which the caller's domain check refuses)."""
    def walk(node):
        if isinstance(node, ast.Expression):
            return walk(node.body)
        if isinstance(node, ast.BinOp):
            return _BINARY[type(node.op)](walk(node.left), walk(node.right))
        if isinstance(node, ast.UnaryOp):
            return _UNARY[type(node.op)](walk(node.operand))
        if isinstance(node, ast.Name):
            return np.asarray(values[node.id], float)
        return np.float64(node.value)

    with np.errstate(all="ignore"):
        return np.asarray(walk(tree), float)
