"""Comparison of a paper's printed formulas and numbers with the derived ones, by one
rule for every paper (docs/errata-rule.md). The derivation is the truth; print is only
compared. Knows no model: what a printed item is (its provenance, a measurement's
resolution, a statement unchanged by a positive factor, a stated approximation) is data
of the :class:`~derive.symbolic.declarations.Printed` item, the verdict follows from the rule.

Kinds of verdict (each counted apart, :data:`VERDICTS`):

- ``matches``: the derived formula equals the printed one; a derived number rounds to the
  printed digits (lies within half a unit of the last printed digit).
- ``rounding``: a printed number that the paper computed from other printed, rounded values
  (``inputs``) and that the derived relation, evaluated at those printed values (anywhere in
  their rounding intervals), reproduces to the printed digits: consistent with rounding
  (double rounding, rounded intermediates), not an erratum.
- ``measured``: a measured value or a figure read by eye, compared with the prediction at
  the measurement's resolution; never an erratum.
- ``normalisation``: every entry differs by one positive factor and the printed statement is
  unchanged by it (``up_to_factor``).
- ``sign``: the difference is a factor -1 (of the whole, or of the entries that differ).
- ``truncation``: the printed formula is stated as an approximation and differs by the
  dropped terms; their size at the paper's values (``at``) is given.
- ``erratum``: any other difference (typo, missing factor or term, a wrong number).
"""
from __future__ import annotations

import itertools
import math
from collections.abc import Callable

import sympy as sp

from ..symbolic import zero
from ..symbolic.declarations import Derivation, Numbered, Printed

KINDS = ("erratum", "sign", "truncation", "normalisation", "rounding", "measured")
"""The kinds of difference, each counted apart; the first three are errata of the print."""
VERDICTS = ("matches", *KINDS)
ERRATA = ("erratum", "sign", "truncation")
"""Kinds that say the print is wrong or incomplete (an approximation's dropped terms included)."""


def parse(text: str, notation: dict):
    """A printed formula in SymPy syntax, with the paper's symbols from ``notation``."""
    names = {"Matrix": sp.Matrix, "exp": sp.exp, "sqrt": sp.sqrt, **notation}
    return sp.parse_expr(text, local_dict=names)


def _terms(expr) -> list[str]:
    return sorted(str(t) for t in sp.Add.make_args(sp.expand(expr)))


def _is_positive(factor) -> bool:
    """A factor is positive for all positive values of its symbols (the papers' parameters)."""
    positive = {s: sp.Dummy(s.name, positive=True) for s in factor.free_symbols}
    return bool(sp.sympify(factor).subs(positive).is_positive)


def _probe_point(symbols) -> dict | None:
    """Distinct positive non-integer rationals for ``symbols`` (sorted), or None where a
    symbol's assumptions (integer, not positive, not rational) would not hold there."""
    point = {}
    for i, s in enumerate(symbols):
        if not isinstance(s, sp.Symbol) or s.is_integer or s.is_nonpositive or s.is_rational is False:
            return None
        point[s] = sp.Rational(10 + 3 * i, 7 + 2 * i)  # increasing in i, between 10/7 and 3/2
    return point


def nonzero_somewhere(expr) -> bool:
    """Whether ``expr`` is certainly not identically zero: at a point of its symbols'
    domains (:func:`_probe_point`) its value, evaluated to 30 and to 60 digits, is the same
    clearly nonzero number. A cheap proof that :func:`sympy.simplify` cannot reduce it to 0
    (False says nothing)."""
    symbols = sorted(expr.free_symbols, key=sp.default_sort_key)
    point = _probe_point(symbols)
    if point is None:
        return False
    try:
        at = expr.subs(point)
        low, high = sp.N(at, 30), sp.N(at, 60)
    except (TypeError, ValueError, ZeroDivisionError, ArithmeticError):
        return False
    if not (low.is_number and high.is_number) or any(v.has(sp.nan, sp.zoo, sp.oo, -sp.oo) for v in (low, high)):
        return False
    size = abs(high)
    return bool(size > 1e-25 and abs(low - high) <= 1e-12 * size)


def compare_scalar(printed, derived) -> dict:
    """One printed expression against the derived one: ``matches``, a common ``factor``
    (printed = factor × derived), or the terms each side has alone. The difference is 0
    if it expands to 0, reduces to 0 by sin² + cos² = 1 (:func:`~derive.symbolic.zero.vanishes_by_pythagoras`)
    or simplifies to 0; one that is nonzero at a point (:func:`nonzero_somewhere`) is neither
    reduced nor simplified."""
    difference = sp.expand(printed - derived)
    if difference == 0 or (not nonzero_somewhere(difference) and
                           (zero.vanishes_by_pythagoras(difference) or sp.simplify(difference) == 0)):
        return {"verdict": "matches"}
    if derived != 0 and derived.is_commutative and printed.is_commutative:
        ratio = sp.cancel(sp.together(printed / derived))
        ratio = sp.factor(ratio) if _may_factor_simply(ratio) else ratio
        if ratio != 0 and _simple(ratio):
            return {"verdict": "factor", "factor": str(ratio)}
    p, d = set(_terms(printed)), set(_terms(derived))
    return {"verdict": "differs", "printed_only": sorted(p - d), "derived_only": sorted(d - p)}


def _simple(ratio) -> bool:
    """A number, a symbol, a power, or a product of those: what a common factor may be."""
    return ratio.is_number or ratio.is_Symbol or ratio.is_Pow or (
        ratio.is_Mul and all(a.is_number or a.is_Symbol or a.is_Pow for a in ratio.args))


def _may_factor_simply(ratio) -> bool:
    """Whether the factored form of the cancelled ``ratio`` can be :func:`_simple`: False
    where the numerator or denominator has a factor of multiplicity one that is not a
    monomial (the product of those factors is the first part of the square-free
    decomposition, cheaper than the factorization), so that :func:`sympy.factor` shows an
    irreducible sum to the power one. True where that cannot be read off."""
    for part in sp.fraction(ratio):
        if part.is_number:
            continue
        try:
            poly = sp.Poly(part)
        except (sp.PolynomialError, sp.GeneratorsNeeded):
            return True
        if not all(p.is_monomial for p, k in poly.sqf_list()[1] if k == 1):
            return False
    return True


def _entries(expr) -> list:
    if isinstance(expr, sp.MatrixBase):
        return list(expr)
    if isinstance(expr, (list, tuple)):
        return list(expr)
    return [expr]


# ---------------------------------------------------------------- numbers

def half_unit(printed: float, digits: int) -> float:
    """Half a unit of the last of ``digits`` significant digits of ``printed``."""
    return 0.5 * 10 ** (math.floor(math.log10(abs(printed))) - digits + 1)


def rounds_to(value: float, printed: float, digits: int) -> bool:
    """``value`` rounds to ``printed`` at ``digits`` significant digits (within half a unit)."""
    return abs(value - printed) <= half_unit(printed, digits) * (1 + 1e-12)


def recompute_range(relation: Callable[[dict], float], inputs: dict[str, tuple[float, int]]) -> tuple:
    """The value ``relation`` gives at the printed inputs {name: (printed, digits)}, and
    its smallest and largest value over their rounding intervals (the corners of the box:
    the relation is taken monotone in each input over an interval of half a unit)."""
    centre = relation({n: v for n, (v, _) in inputs.items()})
    corners = [relation({n: v + s * half_unit(v, d) for (n, (v, d)), s in zip(inputs.items(), signs)})
               for signs in itertools.product((-1.0, 1.0), repeat=len(inputs))]
    return centre, min(corners + [centre]), max(corners + [centre])


def compare_number(printed: float, digits: int, derived: float, recomputed: tuple | None = None) -> dict:
    """A printed number with ``digits`` significant digits against the derived value:
    ``matches`` if the derived value rounds to it; ``rounding`` if not, but the number was
    computed from printed inputs and ``recomputed`` = (value, low, high) of the derived
    relation over those inputs' rounding intervals reaches it (within half a unit);
    else ``erratum``."""
    h = half_unit(printed, digits)
    entry = {"derived": float(f"{derived:.6g}") if math.isfinite(derived) else str(derived)}
    if math.isfinite(derived) and derived != 0:
        entry["relative_difference"] = float(f"{(printed - derived) / derived:.3e}")
    if recomputed is not None:
        entry["recomputed"] = float(f"{recomputed[0]:.6g}")
    if math.isfinite(derived) and rounds_to(derived, printed, digits):
        return {"verdict": "matches", **entry}
    if recomputed is not None and recomputed[1] - h * (1 + 1e-12) <= printed <= recomputed[2] + h * (1 + 1e-12):
        return {"verdict": "rounding", **entry}
    return {"verdict": "erratum", **entry}


def compare_measured(printed: float, resolution: float, predicted: float) -> dict:
    """A measured value (or one read off a figure) at ``resolution`` against the prediction:
    kind ``measured``, with the difference and whether it lies within the resolution."""
    difference = predicted - printed
    return {"verdict": "measured", "derived": float(f"{predicted:.6g}"), "resolution": resolution,
            "difference": float(f"{difference:.3g}"), "relative_difference": float(f"{-difference / predicted:.3e}"),
            "within_resolution": abs(difference) <= resolution * (1 + 1e-12)}


def _numeric(expr) -> float:
    value = sp.N(expr, 17)
    return math.inf if value in (sp.oo, sp.zoo) else -math.inf if value == -sp.oo else float(value)


def _relation(item: Printed, derivation: Derivation) -> tuple[sp.Expr, Callable[[dict], float] | None]:
    """The derived value of a printed number (its inputs at their derived values) and, for a
    number computed from printed ``inputs``, the derived relation as a callable of them."""
    expr = sp.sympify(derivation.formula(item.derived).expr)
    if not item.inputs:
        return expr, None
    printed = {p.key: p for p in derivation.printed}
    sources = {k: sp.sympify(derivation.formula(printed[k].derived).expr) for k in item.inputs}
    symbols = {k: derivation.notation.get(k) for k in item.inputs}
    if all(s is not None and s in expr.free_symbols for s in symbols.values()):
        def relation(values):
            return _numeric(expr.subs({symbols[k]: sp.Float(v, 17) for k, v in values.items()}))
        return expr.subs({symbols[k]: sources[k] for k in item.inputs}), relation
    if len(item.inputs) == 1:
        (key, source), = sources.items()
        ratio = sp.nsimplify(sp.simplify(expr / source))
        if ratio.is_Rational:
            return expr, lambda values: float(ratio) * values[key]
    raise ValueError(f"printed {item.key}: its derived formula {item.derived} holds no symbol of its inputs "
                     f"{', '.join(item.inputs)} and is no rational multiple of a single input")


def _compare_value(item: Printed, derivation: Derivation, printed: float) -> dict:
    expr, relation = _relation(item, derivation)
    derived = _numeric(expr)
    if item.resolution:
        return compare_measured(printed, float(item.resolution), derived)
    recomputed = None
    if relation is not None:
        by_key = {p.key: p for p in derivation.printed}
        recomputed = recompute_range(relation, {k: (float(by_key[k].text), by_key[k].digits) for k in item.inputs})
    return compare_number(printed, item.digits, derived, recomputed)


# ---------------------------------------------------------------- formulas

def _dropped(item: Printed, printed, derived, notation: dict) -> dict:
    """Size of what a truncation dropped at the paper's values ``item.at``."""
    values = {notation[n]: sp.Rational(v) for n, v in item.at}
    dropped = sp.N(sp.sympify(derived - printed).subs(values), 17)
    whole = sp.N(sp.sympify(derived).subs(values), 17)
    if not (dropped.is_number and whole.is_number):
        raise ValueError(f"printed {item.key}: the values 'at' leave symbols "
                         f"{sorted(str(s) for s in (dropped + whole).free_symbols)}")
    return {"at": ", ".join(f"{n} = {v}" for n, v in item.at), "dropped": float(f"{float(dropped):.3g}"),
            "dropped_relative": float(f"{float(dropped / whole):.3g}")}


def classify(item: Printed, printed, derived, notation: dict) -> dict:
    """The verdict on a printed formula (scalar, list or matrix) by the rule of the module."""
    p_entries, d_entries = _entries(printed), _entries(derived)
    if len(p_entries) != len(d_entries):
        return {"verdict": "erratum", "printed_size": len(p_entries), "derived_size": len(d_entries)}
    results = [compare_scalar(p, d) for p, d in zip(p_entries, d_entries)]
    if all(r["verdict"] == "matches" for r in results):
        return {"verdict": "matches"}
    differing = [(i, r) for i, r in enumerate(results) if r["verdict"] != "matches"]
    listed = {"entries": [{"index": i, **r} for i, r in differing]} if len(results) > 1 else {}
    if all(r.get("factor") == "-1" for _, r in differing):
        return {"verdict": "sign", **({"factor": "-1"} if not listed or len(differing) == len(results) else listed)}
    if item.approximation:
        out = {**(results[0] if len(results) == 1 else listed), "verdict": "truncation",
               "approximation": item.approximation}
        if item.at and len(results) == 1:
            out.update(_dropped(item, printed, derived, notation))
        return out
    factors = {r.get("factor") for _, r in differing}
    common = len(differing) == len(results) and len(factors) == 1 and None not in factors
    if common:
        factor = factors.pop()
        kind = "normalisation" if item.up_to_factor and _is_positive(sp.sympify(factor)) else "erratum"
        return {"verdict": kind, "factor": factor}
    if len(results) == 1:
        return {**results[0], "verdict": "erratum"}
    return {"verdict": "erratum", **listed}


def _evidence(item: Printed, derivation: Derivation) -> list[dict]:
    shown = []
    for key in item.evidence:
        f = derivation.formula(key)
        value = [float(f"{_numeric(v):.3g}") for v in f.expr] if isinstance(f.expr, (list, tuple)) else \
            float(f"{_numeric(f.expr):.3g}")
        shown.append({"key": key, "title": f.title, "value": value})
    return shown


def compare(item: Printed, derivation: Derivation) -> dict:
    """One errata entry: the printed item against the derived formula it names."""
    derived = derivation.formula(item.derived).expr
    printed = parse(item.text, derivation.notation)
    entry = {"paper": derivation.spec.paper, "model": derivation.spec.name, "equation": item.equation,
             "quantity": item.quantity, "printed": item.text}
    if item.digits is not None:
        entry.update(_compare_value(item, derivation, float(printed)))
    else:
        verdict = classify(item, printed, derived, derivation.notation)
        pairs = _entries(derived)
        entry.update({"derived": str(derived if len(pairs) > 1 or not isinstance(derived, (list, tuple))
                                     else derived[0]), **verdict})
    if item.evidence:
        entry["evidence"] = _evidence(item, derivation)
    if item.note:
        entry["note"] = item.note
    return entry


def errata(derivation: Derivation) -> list[dict]:
    """Every printed item of a model compared with its derivation, in print order."""
    return [compare(item, derivation) for item in derivation.printed]


def tally(entries: list[dict]) -> dict:
    """How many entries of each verdict (every kind, zeros included)."""
    return {v: sum(e["verdict"] == v for e in entries) for v in VERDICTS}


# ---------------------------------------------------------------- numbered equations

def equation_numbers(label: str) -> list[int]:
    """The numbered equations a label names: "(9)", "(11)-(12)", "(7), (17)"; [] for a
    section ("3.2", "IV", "Table I")."""
    numbers = []
    for part in label.replace("–", "-").split(","):
        part = part.strip()
        if not (part.startswith("(") and part.endswith(")")):
            continue
        ends = [int(x.strip().strip("()")) for x in part.split("-")]
        numbers.extend(range(ends[0], ends[-1] + 1))
    return numbers


def numbered(derivation: Derivation, entries: list[dict]) -> list[dict]:
    """Every numbered equation of the paper, 1 to the highest one named, with what it is:
    the verdicts of the printed items comparing it, or its declaration
    (:class:`~derive.symbolic.declarations.Numbered`); ``status`` "unclassified" if neither
    (the tests require none)."""
    by_number: dict[int, list[str]] = {}
    for e in entries:
        for n in equation_numbers(e["equation"]):
            by_number.setdefault(n, []).append(e["verdict"])
    declared: dict[int, Numbered] = {}
    for d in derivation.numbered:
        for n in equation_numbers(d.equation):
            declared[n] = d
    last = max([*by_number, *declared], default=0)
    rows = []
    for n in range(1, last + 1):
        if n in by_number:
            verdicts = by_number[n]
            counts = ", ".join(f"{v} × {verdicts.count(v)}" if verdicts.count(v) > 1 else v
                               for v in VERDICTS if v in verdicts)
            rows.append({"equation": f"({n})", "status": "compared", "verdicts": counts,
                         "why": declared[n].why if n in declared else ""})
        elif n in declared:
            rows.append({"equation": f"({n})", "status": declared[n].status, "verdicts": "", "why": declared[n].why})
        else:
            rows.append({"equation": f"({n})", "status": "unclassified", "verdicts": "", "why": ""})
    return rows
