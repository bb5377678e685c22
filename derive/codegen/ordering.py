"""SymPy's canonical order with remembered node counts, while code is generated. ``ordered``
(which ``cse`` calls on the arguments of every sum and product it rebuilds, and ``And``,
``Or``, ``Max``, ``Min`` on their arguments whenever one is built) sorts first by the number
of nodes of each argument, and SymPy counts them anew over the whole subtree every time
(``sorting._node_count``): on the models' large expressions that recount, at every level of
every rebuild, was a large part of the CSE and of :func:`derive.codegen.guarded`. The count
is a function of the expression alone, so remembering it changes no order and no output.
Knows no model."""
from __future__ import annotations

import contextlib
import functools

from sympy.core import sorting


@functools.lru_cache(maxsize=1 << 17, typed=True)
def _node_count(expr) -> float:
    """``sorting._node_count`` of ``expr`` (a Float counts one half), remembered per subexpression."""
    if expr.is_Float:
        return 0.5
    return 1 + sum(map(_node_count, expr.args))


@contextlib.contextmanager
def remembered_node_counts():
    """SymPy's ``ordered`` counting the nodes of an expression once (:func:`_node_count`) inside the
    block; SymPy's own count again after it."""
    original = sorting._node_count
    sorting._node_count = _node_count
    try:
        yield
    finally:
        sorting._node_count = original
