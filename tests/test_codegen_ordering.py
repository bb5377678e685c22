"""SymPy's canonical order with remembered node counts (derive.codegen.ordering): the same counts,
the same order, SymPy's own count back after the block."""
import sympy as sp
from sympy.core import sorting

from derive.codegen import ordering

x, y, z = sp.symbols("x y z", real=True)
EXPRS = [x + 1, sp.Float(0.5) * x + y**2, sp.sin(x * y) + sp.exp(-z) / (1 + x), sp.Max(x, y + sp.Float(2.5)),
         sp.Derivative(sp.Function("f")(x), x), (x + y) * (y + z) - x * z]


def test_counts_and_order_as_sympy():
    expected = [sorting._nodes(e) for e in EXPRS], list(sp.ordered(EXPRS))
    original = sorting._node_count
    with ordering.remembered_node_counts():
        assert sorting._node_count is not original
        found = [sorting._nodes(e) for e in EXPRS], list(sp.ordered(EXPRS))
    assert sorting._node_count is original
    assert found == expected
