"""The parameter domains, in one table: each domain's text, its test in Python, the
condition the generated C (in the scalar type's macros, no exact float equality) and
Python write for it, and the SymPy assumptions of its
symbols. The run-time checks, the model declarations and the templates all read it.
Knows no model."""
from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass


@dataclass(frozen=True)
class Domain:
    """A set of admissible values of a parameter (always finite).

    ``relation`` is the text after the name (``> 0``; ``finite`` for every real value),
    ``test`` the predicate on a finite float, ``c`` and ``python`` the generated
    condition on a finite value ``{x}`` (empty: none needed), ``assumptions`` those of
    the parameter's SymPy symbol besides ``real``."""

    name: str
    relation: str
    test: Callable[[float], bool]
    c: str
    python: str
    assumptions: tuple[tuple[str, bool], ...] = ()

    def text(self, parameter: str) -> str:
        """E.g. ``alpha > 0``, ``beta >= 0`` or ``P finite``."""
        return f"{parameter} {self.relation}"

    def holds(self, x: float) -> bool:
        return math.isfinite(x) and self.test(x)


DOMAINS = {d.name: d for d in (
    Domain("positive", "> 0", lambda x: x > 0, "{x} > 0", "x > 0", (("positive", True),)),
    Domain("nonnegative", ">= 0", lambda x: x >= 0, "{x} >= 0", "x >= 0", (("nonnegative", True),)),
    Domain("real", "finite", lambda x: True, "", "True"),
    Domain("positive_integer", "integer >= 1", lambda x: x >= 1 and x == math.floor(x),
           "{x} >= 1 && FORCESTAB_FLOOR({x}) >= {x}", "x >= 1 and x == math.floor(x)", (("positive", True),)),
)}


def number(x: float) -> str:
    """A bound as written in texts and tables: 1000, 0.005, 1e-06, 700."""
    if x == int(x) and abs(x) < 1e6:
        return str(int(x))
    mantissa, _, exponent = f"{x:g}".partition("e")
    return f"{mantissa}e{int(exponent)}" if exponent else mantissa


@dataclass(frozen=True)
class Range:
    """The accurate range lo <= x <= hi of one input of a generated function (an end
    may be infinite: no bound on that side); see :class:`derive.symbolic.declarations.Accuracy`."""

    lo: float = -math.inf
    hi: float = math.inf

    def __post_init__(self):
        if not self.lo < self.hi or (math.isinf(self.lo) and math.isinf(self.hi)):
            raise ValueError(f"a range needs lo < hi and a finite end, got {self.lo}, {self.hi}")

    def text(self, name: str) -> str:
        """E.g. ``0.001 <= alpha <= 1000`` or ``zeta <= 100``."""
        low = f"{number(self.lo)} <= " if math.isfinite(self.lo) else ""
        high = f" <= {number(self.hi)}" if math.isfinite(self.hi) else ""
        return f"{low}{name}{high}"

    def holds(self, x: float) -> bool:
        return self.lo <= x <= self.hi


def domain(name: str) -> Domain:
    """The domain ``name``; ValueError naming the known ones otherwise."""
    if name not in DOMAINS:
        raise ValueError(f"unknown domain {name!r}; known: {', '.join(sorted(DOMAINS))}")
    return DOMAINS[name]


def domain_text(name: str, domain_name: str) -> str:
    """Human-readable domain of the parameter ``name``, e.g. ``alpha > 0``."""
    return domain(domain_name).text(name)


def check_value(name: str, value, domain_name: str) -> float:
    """Return ``value`` as a float or raise ValueError naming the parameter."""
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"parameter {name}: {value!r} is not a number") from None
    if not domain(domain_name).holds(x):
        shown = value if isinstance(value, str) else repr(x)
        raise ValueError(f"parameter {name} = {shown} is outside its domain: {domain_text(name, domain_name)}")
    return x
