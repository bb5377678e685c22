"""Long derived formulas in a form a reader can follow: the expression with its largest
subexpressions named (w_1, w_2, …, each defined once, a name's definition before its
first use), sums broken at their terms, every line of LaTeX about :data:`LINE`
characters at most. The report shows this form and folds the expanded one. Knows no
model."""
from __future__ import annotations

import functools

import sympy as sp
from sympy.printing.latex import LatexPrinter

LINE = 320
"""Characters of LaTeX per line of the abbreviated form."""


def latex(expr) -> str:
    """``sp.latex(expr)``, the same text, printed with every commutative symbol that carries
    assumptions (``positive=True``, …) replaced by a plain symbol of its name. SymPy's
    printer asks of each negative exponent of a product (``exp(-c h/(2 m))``, ``x**(-a)``)
    whether it is constant (``fraction(exact=True)`` → ``is_constant``, which simplifies it);
    a nonconstant exponent stays in the numerator, as one of unknown sign does, so the
    answer is the same and the costly question is not asked (of examples/force_pi_sampled.py's
    report 65 of 335 profile seconds). Printing reads names, never assumptions; where two
    symbols share a name the expression is printed as it is. Printed once per expression
    (the abbreviation measures every node, the report prints the whole again), and each
    subexpression once (:class:`_Latex`, :func:`_plain`)."""
    try:
        return _latex_once(expr)
    except TypeError:  # unhashable (a mutable matrix)
        return _latex_uncached(expr)


@functools.lru_cache(maxsize=1 << 14)
def _latex_once(expr) -> str:
    return _latex_uncached(expr)


def _latex_uncached(expr) -> str:
    symbols = getattr(expr, "free_symbols", set())
    names = {s.name for s in symbols}
    if not any(_assumed(s) for s in symbols) or len(names) != len(symbols):
        return _PRINTER.doprint(expr)
    matrix = isinstance(expr, sp.MatrixBase)
    if frozenset().union(*map(_symbols, expr if matrix else [expr])) == symbols:  # none bound: _plain is xreplace
        return _PRINTER.doprint(expr.applyfunc(_plain) if matrix else _plain(expr))
    return _PRINTER.doprint(expr.xreplace({s: sp.Symbol(s.name) for s in symbols if _assumed(s)}))


def _assumed(symbol) -> bool:
    """Whether ``symbol`` is a commutative :class:`~sympy.Symbol` that carries assumptions."""
    return type(symbol) is sp.Symbol and symbol.is_commutative and symbol.assumptions0 != {"commutative": True}


@functools.lru_cache(maxsize=1 << 16)
def _symbols(expr) -> frozenset:
    """Every symbol in ``expr``, bound ones too (remembered per subexpression)."""
    if isinstance(expr, sp.Symbol):
        return frozenset((expr,))
    return frozenset().union(*(_symbols(a) for a in expr.args if isinstance(a, sp.Basic)))


@functools.lru_cache(maxsize=1 << 16)
def _plain(expr):
    """``expr.xreplace`` of every symbol with assumptions by a plain one of its name, remembered per
    subexpression (the abbreviation asks of every node); a Max, Min or relation built unevaluated: its
    arguments were compared when it was built (a relation in the tree is one SymPy left undecided), and
    of plain symbols less is known, so they compare alike (the comparison, by ``factor_terms`` of their
    differences, was most of the rebuild)."""
    if isinstance(expr, sp.Symbol):
        return sp.Symbol(expr.name) if _assumed(expr) else expr
    args = tuple(_plain(a) if isinstance(a, sp.Basic) else a for a in expr.args)
    if all(new is old for new, old in zip(args, expr.args)):
        return expr
    if isinstance(expr, (sp.Max, sp.Min)) or expr.is_Relational:
        return expr.func(*args, evaluate=False)
    return expr.func(*args)


class _Latex(LatexPrinter):
    """SymPy's LaTeX printer (default settings) printing each compound subexpression once: its text
    depends on the subexpression alone where no keyword (``exp=`` of a power's base) is passed, and
    the abbreviation prints every node and then the whole again."""

    def _print(self, expr, **kwargs):
        if kwargs or not isinstance(expr, sp.Basic) or expr.is_Atom:
            return super()._print(expr, **kwargs)
        return _node_latex(expr)


@functools.lru_cache(maxsize=1 << 16)
def _node_latex(expr) -> str:
    return super(_Latex, _PRINTER)._print(expr)


_PRINTER = _Latex()


class _Namer:
    """Names the subexpressions that keep a node longer than :data:`LINE`, children first."""

    def __init__(self, line: int):
        self.line = line
        self.definitions: list[tuple[sp.Symbol, sp.Expr]] = []
        self._sizes: dict = {}

    def size(self, expr) -> int:
        if expr not in self._sizes:
            self._sizes[expr] = len(latex(expr))
        return self._sizes[expr]

    def name(self, expr) -> sp.Symbol:
        symbol = sp.Symbol(f"w_{{{len(self.definitions) + 1}}}")
        self.definitions.append((symbol, expr))
        return symbol

    def visit(self, expr, top: bool = False):
        if isinstance(expr, sp.MatrixBase):
            return expr.applyfunc(self.visit)
        if expr.is_Atom or self.size(expr) <= self.line:
            return expr
        shorter = expr.func(*[self.visit(a) for a in expr.args])
        if shorter.is_Add:  # a sum is broken at its terms where it stands alone, else named
            return shorter if top else self.name(shorter)
        while self.size(shorter) > self.line:
            named = [a for a in shorter.args if isinstance(a, sp.Expr) and not a.is_Atom]
            if not named:
                break
            largest = max(named, key=lambda a: (self.size(a), str(a)))
            shorter = shorter.xreplace({largest: self.name(largest)})
        return shorter


def _terms(expr, line: int) -> list[str]:
    """The LaTeX of ``expr`` in lines of about ``line`` characters (a sum broken at its terms)."""
    if not getattr(expr, "is_Add", False):
        return [latex(expr)]
    lines, current = [], ""
    for term in sorted(expr.args, key=sp.default_sort_key):
        text = latex(term)
        signed = text if text.startswith("-") else f"+ {text}"
        if not current:
            current = text if not lines else signed
        elif len(current) + len(signed) + 1 > line:
            lines.append(current)
            current = signed
        else:
            current += f" {signed}"
    return lines + [current]


def _rows(lhs: str, expr, line: int) -> list[str]:
    first, *rest = _terms(expr, line)
    return [f"{lhs} &= {first}"] + [rf"&\quad {r}" for r in rest]


def _block(rows: list[str]) -> str:
    return "\\begin{aligned}\n" + " \\\\\n".join(rows) + "\n\\end{aligned}"


def aligned(expr, result: str, line: int = LINE) -> tuple[str, str]:
    """``expr`` (an expression, a matrix, or a list/tuple of them) abbreviated and broken
    into lines, ``result`` being the LaTeX of the formula's name: LaTeX ``aligned``
    blocks of the structure (``result = …`` in the named parts) and of the whole (the
    definitions of the parts, then the structure)."""
    namer = _Namer(line)
    parts = list(expr) if isinstance(expr, (list, tuple)) else [expr]
    shortened = [namer.visit(p, top=True) for p in parts]
    if len(shortened) == 1:
        structure = _rows(result, shortened[0], line)
    else:
        structure = [row for i, p in enumerate(shortened) for row in _rows(f"{result}_{{{i + 1}}}", p, line)]
    definitions = [row for symbol, value in namer.definitions for row in _rows(latex(symbol), value, line)]
    return _block(structure), _block(definitions + structure)
