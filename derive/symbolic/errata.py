"""Comparison of a paper's printed formulas with the derived ones. The derivation
is the truth; print is only compared. Knows no model."""
from __future__ import annotations

import math

import sympy as sp

from ..symbolic.declarations import Derivation, Printed

VERDICTS = ("matches", "differs_by_factor", "differs")


def parse(text: str, notation: dict):
    """A printed formula in SymPy syntax, with the paper's symbols from ``notation``."""
    names = {"Matrix": sp.Matrix, "exp": sp.exp, "sqrt": sp.sqrt, **notation}
    return sp.parse_expr(text, local_dict=names)


def _terms(expr) -> list[str]:
    return sorted(str(t) for t in sp.Add.make_args(sp.expand(expr)))


def compare_scalar(printed, derived) -> dict:
    """Verdict on one printed expression against the derived one."""
    difference = sp.expand(printed - derived)
    if difference == 0 or sp.simplify(difference) == 0:
        return {"verdict": "matches"}
    if derived != 0 and derived.is_commutative and printed.is_commutative:
        ratio = sp.factor(sp.cancel(sp.together(printed / derived)))
        if ratio != 0 and (ratio.is_number or ratio.is_Symbol or ratio.is_Pow or
                           (ratio.is_Mul and all(a.is_number or a.is_Symbol or a.is_Pow for a in ratio.args))):
            return {"verdict": "differs_by_factor", "factor": str(ratio)}
    p, d = set(_terms(printed)), set(_terms(derived))
    return {"verdict": "differs", "printed_only": sorted(p - d), "derived_only": sorted(d - p)}


def _entries(expr) -> list:
    if isinstance(expr, sp.MatrixBase):
        return list(expr)
    if isinstance(expr, (list, tuple)):
        return list(expr)
    return [expr]


def compare_value(printed: float, derived: float, digits: int) -> dict:
    """A printed number with ``digits`` significant digits: it matches when the derived
    value rounds to it, i.e. lies within half a unit of the last printed digit."""
    tolerance = 0.5 * 10 ** (math.floor(math.log10(abs(printed))) - digits + 1)
    verdict = "matches" if abs(derived - printed) <= tolerance * (1 + 1e-12) else "differs"
    return {"verdict": verdict, "relative_difference": float(f"{(printed - derived) / derived:.3e}")}


def compare(item: Printed, derivation: Derivation) -> dict:
    """One errata entry: the printed item against the derived formula it names."""
    derived = derivation.formula(item.derived).expr
    printed = parse(item.text, derivation.notation)
    entry = {"paper": derivation.spec.paper, "model": derivation.spec.name, "equation": item.equation,
             "quantity": item.quantity, "printed": item.text}
    if item.digits is not None:
        value = float(sp.N(derived, 17))
        entry.update({"derived": float(f"{value:.6g}"), **compare_value(float(printed), value, item.digits)})
    else:
        pairs = list(zip(_entries(printed), _entries(derived)))
        if len(_entries(printed)) != len(_entries(derived)):
            entry.update({"derived": str(derived), "verdict": "differs", "printed_size": len(_entries(printed)),
                          "derived_size": len(_entries(derived))})
            if item.note:
                entry["note"] = item.note
            return entry
        results = [compare_scalar(p, d) for p, d in pairs]
        factors = {r.get("factor") for r in results if r["verdict"] == "differs_by_factor"}
        factors |= {"1" for r, (_, d) in zip(results, pairs) if r["verdict"] == "matches" and d != 0}
        if all(r["verdict"] == "matches" for r in results):
            verdict = {"verdict": "matches"}
        elif all(r["verdict"] != "differs" for r in results) and len(factors) == 1:
            verdict = {"verdict": "differs_by_factor", "factor": factors.pop()}
        elif len(results) == 1:
            verdict = results[0]
        else:
            verdict = {"verdict": "differs",
                       "entries": [{"index": i, **r} for i, r in enumerate(results) if r["verdict"] != "matches"]}
        entry.update({"derived": str(derived if len(pairs) > 1 or not isinstance(derived, (list, tuple))
                                     else derived[0]), **verdict})
    if item.note:
        entry["note"] = item.note
    return entry


def errata(derivation: Derivation) -> list[dict]:
    """Every printed item of a model compared with its derivation, in print order."""
    return [compare(item, derivation) for item in derivation.printed]
