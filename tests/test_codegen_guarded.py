"""derive.codegen.guarded: the code evaluates every branch of a Piecewise (CSE hoists them), so
no square root may see a negative argument where its branch is not taken — including the
square roots inside the conditions that choose a later branch (a Taylor tail's switch
|u| < 2 of an argument u = √(ζ² − 1)… below ζ = 1: FE_INVALID in act_and_wait's pencil)."""
import sympy as sp

from derive.codegen import guarded

y = sp.Symbol("y", real=True)


def _square_root_arguments(expr):
    return [node.base for node in sp.preorder_traversal(expr)
            if isinstance(node, sp.Pow) and node.exp == sp.Rational(1, 2)]


def test_no_square_root_of_a_negative_anywhere_where_its_branch_is_not_taken():
    inner = sp.Piecewise((y, sp.Abs(sp.sqrt(y - 1)) < 2), (sp.sqrt(y - 1) + 1, True))
    expr = sp.Piecewise((inner, y > 1), (0, True))
    safe = guarded(expr)
    for value in (0, sp.Rational(1, 2), 3, 10):
        assert safe.subs(y, value) == expr.subs(y, value)
        assert all(argument.subs(y, value) >= 0 for argument in _square_root_arguments(safe)), value
