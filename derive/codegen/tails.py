"""Sums that cancel at small arguments, rewritten for the printers without the
cancellation: exp, sin, cos, sinh and cosh of an argument u are split into their Taylor
polynomial of order m and the tail f(u) − T_m(u) (:class:`Tail`); where the Taylor
polynomials of a sum's terms cancel exactly up to order m (e^x − 1, 1 − cos x, sinh x − x,
e^x − 1 − x, ω e^{ζx} − ω cos ωx − ζ sin ωx, …), the sum is the sum of its terms' tails, each
computed without cancellation (a series on the small side, :func:`lower`). Meant for the
expressions the printers receive (:func:`derive.codegen.kernel`), never for a model's
formulas; applied to the pencil of a search's edge (kernel's ``without_cancellation``). The rewrite is exact
(:meth:`Tail.definition` gives back the sum). Then the phase of every sin and cos whose argument is 2π
times a π-free number of turns is reduced to one turn without rounding the large product
(:func:`reduce_phases`): an entry that nearly cancels over many periods (∫ e^{−σs} sin ωs ds over a step
of eight periods) is as sensitive to the phase as the phase is large. Knows no model."""
from __future__ import annotations

import functools

import sympy as sp

from ..symbolic.zero import is_zero

MAX_ORDER = 4
"""The highest Taylor order tried: a sum whose polynomials cancel beyond it is left as it is."""
SWITCH = {0: 2.0, 1: 2.0, 2: 2.0, 3: 3.0, 4: 3.0}
"""By the tail's order m: |u| below which a tail is its series, above which it is computed
directly (:meth:`Tail.direct`). Chosen with ``python benchmarks/tails.py --switches 1.5 2 3 4``,
which measures both sides against the tail at 120 digits: the direct side's error falls as |u|
grows (its terms cancel less; at 1.5 up to 33 ulps for m = 4), the series side's stays at 2-3 ulps
(it is summed to 2^-60 of its first term); at these switches both are within 3 ulps for m <= 2 and
within 4 for m = 3, 4 (2 and 3 would give up to 20 ulps on the direct side of m = 3, 4)."""
SERIES_EPS = 2.0 ** -60
"""The series stops where its next term is below this share of its first at the switch."""


class Tail(sp.Function):
    """f(u) − T_m(u) for ``f`` = :attr:`base` (exp, sin, cos, sinh, cosh): arguments (m, u)."""

    nargs = 2
    base = None

    def definition(self) -> sp.Expr:
        """The tail as f(u) minus its Taylor polynomial (exact)."""
        order, arg = self.args
        return self.base(arg) - taylor(self.base, int(order), arg)

    def direct(self) -> sp.Expr:
        """The tail for large |u|: cos u − 1 as −2 sin²(u/2), which keeps its relative accuracy near
        the zeros of cos u − 1; else :meth:`definition`."""
        order, arg = self.args
        if self.base in HALF_ANGLE and int(order) < 2:
            return HALF_ANGLE[self.base](arg)
        return self.definition()

    def lowered(self) -> sp.Expr:
        """The tail for the printers: its series where |u| < :data:`SWITCH`, else :meth:`direct`.
        The code evaluates both branches, so the series takes u only where it is chosen (0
        elsewhere): its high powers of a large u would overflow (float: u² = 5e6 at act_and_wait's
        α = 0.56, K = 625)."""
        order, arg = self.args
        small = sp.Abs(arg) < sp.Float(SWITCH[int(order)])
        return sp.Piecewise((series(self.base, int(order), sp.Piecewise((arg, small), (0, True))), small),
                            (self.direct(), True))

    def _eval_is_real(self):
        return self.args[1].is_real


HALF_ANGLE = {sp.cos: lambda u: -2 * sp.sin(u / 2) ** 2}
"""cos u − 1 without cancellation near its zeros u = 2πk (cosh u − 1 has none above the switch, and its
direct form keeps libm's cosh, whose rounding a sum of large terms amplifies least)."""
TAILS = {f: type(f"{f.__name__.capitalize()}Tail", (Tail,), {"base": f}) for f in (sp.exp, sp.sin, sp.cos,
                                                                                   sp.sinh, sp.cosh)}
"""The tail class of each function a sum's terms may carry."""


COEFFICIENTS = 40
"""How many Taylor coefficients :func:`coefficients` derives (more than any series needs)."""


@functools.cache
def coefficients(f) -> tuple:
    """The first :data:`COEFFICIENTS` Taylor coefficients of ``f`` at 0, exact rationals (SymPy's
    k-th term of the series at 1, ``f.taylor_term(k, 1)``: the k-th derivative at 0 over k!, as
    differentiating k times gives it, 40 times cheaper)."""
    return tuple(sp.Rational(f.taylor_term(k, sp.S.One)) for k in range(COEFFICIENTS))


def taylor(f, order: int, arg) -> sp.Expr:
    """T_m(u): the Taylor polynomial of ``f`` of order ``order`` at ``arg``."""
    return sp.Add(*(c * arg ** k for k, c in enumerate(coefficients(f)[:order + 1])))


@functools.cache
def series_terms(f, order: int, switch: float) -> tuple:
    """(k, c_k) of the tail's series after order m up to where |c_k| s^k (s = ``switch``) is below
    :data:`SERIES_EPS` of the first term's, the zero coefficients left out."""
    k, found = order + 1, []
    while True:
        c = coefficients(f)[k]
        if c != 0:
            if found and abs(float(c)) * switch ** k < SERIES_EPS * abs(float(found[0][1])) * switch ** found[0][0]:
                return tuple(found)
            found.append((k, c))
        k += 1


def series(f, order: int, arg, switch: float | None = None) -> sp.Expr:
    """The tail's series in Horner form: u^k0 (c0 + v (c1 + v (…))), v = u or u² (the step
    of the nonzero coefficients' powers), long enough for |u| up to ``switch`` (default :data:`SWITCH`)."""
    terms = series_terms(f, order, SWITCH[order] if switch is None else switch)
    step = terms[1][0] - terms[0][0] if len(terms) > 1 else 1
    v = arg ** step
    nested = terms[-1][1]
    for _, c in reversed(terms[:-1]):
        nested = c + v * nested
    return arg ** terms[0][0] * nested


def _split(term) -> tuple:
    """A term as (coefficient, f, u) where it is a coefficient times f(u) of one function
    of :data:`TAILS`, or (term, None, None)."""
    factors = sp.Mul.make_args(term)
    calls = [a for a in factors if a.func in TAILS]
    if len(calls) != 1:
        return term, None, None
    call = calls[0]
    rest = sp.Mul(*(a for a in factors if a is not call))
    if rest.has(*TAILS):
        return term, None, None
    return rest, call.func, call.args[0]


def _without_cancellation(add: sp.Add) -> sp.Expr:
    """``add`` as the sum of its terms' tails of order m where its terms' Taylor polynomials
    of order m cancel exactly (the last of the first run of such orders up to
    :data:`MAX_ORDER`: e^x − 1 − x cancels at order 1, not 0), else ``add`` itself. The
    cancelling polynomials are gone exactly; at large arguments each tail is its function's
    value less a polynomial much smaller than it. What is left: a sum whose tails cancel
    partly at the next order (a different sum of their leading terms), and one whose
    polynomials never cancel exactly (e^x − 1 − x/2), are as accurate as before."""
    split = [_split(t) for t in add.args]
    if not any(f for _, f, _ in split):
        return add
    point = _point(add)
    values = [(_value(c, point), _value(u, point) if f else 0) for c, f, u in split]
    numeric = all(c is not None and u is not None for c, u in values)
    cancelled = None
    for order in range(MAX_ORDER + 1):
        if _vanishes(lambda order=order: [c * (taylor(f, order, u) if f else 1) for c, f, u in split],
                     [c * (taylor(f, order, u) if f else 1) for (c, u), (_, f, _) in zip(values, split)]
                     if numeric else None):
            cancelled = order
        elif cancelled is not None:
            break
    if cancelled is None:
        return add
    return sp.Add(*(c * _tail(f, cancelled, u) for c, f, u in split if f))


def _point(expr) -> dict:
    """The fixed point of :func:`_vanishes`: the k-th symbol of ``expr`` by name at 1/2 + sqrt(k + 2)/7."""
    symbols = sorted(expr.free_symbols, key=lambda s: s.name)
    return {s: sp.Rational(1, 2) + sp.sqrt(k + 2) / 7 for k, s in enumerate(symbols)}


def _value(expr, point: dict):
    """``expr`` at ``point`` to 30 digits, or None where that is not a finite number."""
    value = sp.N(expr, 30, subs=point)
    return value if value.is_number and value.is_finite else None


def _vanishes(terms, values: list | None) -> bool:
    """Whether the sum of the terms (``terms()`` builds them) is 0: decided by ``values``, the terms
    at the fixed point of :func:`_point` (each term's coefficient and argument evaluated to 30 digits
    once, the Taylor polynomial summed from them: its error is some 1e-29 of the terms'), where their
    sum is not 0 relative to the terms, else by the expanded sum of the terms (exact; also where
    ``values`` is None). A sum that vanishes is below the bound at any point, so the answer is the
    exact one either way."""
    if values is not None:
        if abs(sp.Add(*values)) > sp.Float(1e-20, 30) * sp.Add(*(abs(v) for v in values)):
            return False
    return sp.expand(sp.Add(*terms())) == 0


def _tail(f, order: int, arg) -> sp.Expr:
    """f(u) − T_m(u) as a :class:`Tail`, or f(u) itself where T_m is 0 (sin and sinh at m = 0)."""
    return f(arg) if taylor(f, order, arg) == 0 else TAILS[f](order, arg)


@functools.lru_cache(maxsize=4096)
def rewrite(expr):
    """``expr`` with every sum that cancels at small arguments rewritten
    (:func:`_without_cancellation`), inside out; deterministic, exact."""
    if not isinstance(expr, sp.Basic) or expr.is_Atom:
        return expr
    args = tuple(rewrite(a) for a in expr.args)
    if args != expr.args:
        expr = expr.func(*args)
    return _without_cancellation(expr) if expr.is_Add else expr


def exact(expr):
    """``expr`` with every :class:`Tail` replaced by its definition (the sum before :func:`rewrite`)."""
    return expr.xreplace({t: t.definition() for t in expr.atoms(Tail)})


def lower(expr):
    """``expr`` with every :class:`Tail` as the Piecewise the printers print (:meth:`Tail.lowered`)."""
    return _replaced(expr, {t: _lowered(t) for t in _calls(expr, (Tail,))})


@functools.lru_cache(maxsize=4096)
def _lowered(tail: Tail) -> sp.Expr:
    """:meth:`Tail.lowered`, built once per tail (the entries of a pencil share their tails)."""
    return tail.lowered()


SPLIT = 2**26
"""The scale of the split x = x_hi + x_lo of a phase's factors (:func:`reduced_phase`): x_hi =
floor(2^26 x)/2^26 keeps 26 bits after the binary point (an integer below 2^26 is its own x_hi), so
that the product of two high parts is an exact double where they have 53 bits together (act_and_wait:
α < 16 times an integer K < 2^23)."""


def _phase_factors(turns) -> tuple | None:
    """A phase in turns as (c, (x[, y]), n): its rational coefficient c, one or two π-free
    polynomial factors and the radicand n of its square-root factors of the form √(1 + a
    polynomial without constant term) (1 if none); None for any other form (its turns are
    rounded anyway)."""
    c, factors = turns.as_coeff_mul()
    plain, radicands = [], []
    for f in factors:
        if f.is_Pow and f.exp == sp.S.Half and sp.expand(f.base).as_coeff_Add()[0] == 1:
            radicands.append(f.base)
        else:
            plain.append(f)
    if not 1 <= len(plain) <= 2 or any(f.has(sp.pi) or not f.is_polynomial() for f in plain):
        return None
    return c, tuple(plain), sp.Mul(*radicands)


def _high(x):
    """x_hi of :data:`SPLIT`: x rounded down to 26 bits after the binary point (exact in double)."""
    return sp.floor(SPLIT * x) / SPLIT


@functools.cache
def reduced_phase(turns):
    """(F, l) with turns = F + l + an integer, F in [0, 1) exact and l small where the phase is
    large: with x = x_hi + x_lo (:func:`_high`, x_lo = x − x_hi exact) and √n = 1 + δ, δ = (n − 1)/(√n +
    1) (n − 1 expanded, its 1 cancelled symbolically), c x y √n = p + c (x_hi y_lo + x_lo y_hi + x_lo y_lo
    + x y δ) with p = c x_hi y_hi an exact product, F = p − floor(p) (one factor x alone: p = c x, l = c x δ).
    None where :func:`_phase_factors` finds no such form. Checked: F + l − turns = −floor(p)
    (ValueError otherwise)."""
    split = _phase_factors(turns)
    if split is None:
        return None
    c, plain, n = split
    x, y = (*plain, sp.Integer(1))[:2]
    x_hi, y_hi = (_high(x), _high(y)) if len(plain) == 2 else (x, y)
    x_lo, y_lo = x - x_hi, y - y_hi
    delta = sp.expand(n - 1) / (sp.sqrt(n) + 1)
    product = c * x_hi * y_hi
    low = c * (x_hi * y_lo + x_lo * y_hi + x_lo * y_lo + x * y * delta)
    fraction = product - sp.floor(product)
    if not is_zero(fraction + low - turns + sp.floor(product)):
        raise ValueError(f"the reduced phase of {turns} is not the phase less an integer")
    return fraction, low


def reduce_phases(expr):
    """``expr`` with sin u and cos u of a phase u = 2π(F + l + k) (:func:`reduced_phase` of
    u/(2π), k an integer) by the angle sum of 2πF and 2πl: no argument above 2π, no rounding of the
    large product; exact."""
    def reduced(call):
        phase = reduced_phase(call.args[0] / (2 * sp.pi))
        if phase is None:
            return call
        big, small = (2 * sp.pi * part for part in phase)
        if call.func is sp.sin:
            return sp.sin(big) * sp.cos(small) + sp.cos(big) * sp.sin(small)
        return sp.cos(big) * sp.cos(small) - sp.sin(big) * sp.sin(small)
    calls = _calls(expr, (sp.sin, sp.cos)) if isinstance(expr, sp.Basic) else ()
    return _replaced(expr, {call: reduced(call) for call in calls}) if calls else expr


def _replaced(expr, mapping: dict):
    """``expr.xreplace(mapping)`` with each shared subtree rebuilt once (the same expression:
    a node whose arguments changed is ``func(*args)`` of the new ones, as ``xreplace`` builds it)."""
    done = dict(mapping)

    def walk(node):
        if node in done:
            return done[node]
        args = tuple(walk(a) for a in node.args)
        new = node.func(*args) if args != node.args else node
        done[node] = new
        return new
    return walk(expr) if mapping else expr


def _calls(expr, kinds: tuple) -> set:
    """The subexpressions of ``expr`` of the ``kinds`` (``expr.atoms(*kinds)``), each shared
    subtree visited once: a pencil's entries repeat their subtrees many times over."""
    found, seen, stack = set(), set(), [expr]
    while stack:
        node = stack.pop()
        if isinstance(node, kinds):
            found.add(node)
        for arg in node.args:
            if arg not in seen:
                seen.add(arg)
                stack.append(arg)
    return found


def accurate(expr):
    """What the printers would print: :func:`rewrite`, then :func:`lower`, then :func:`reduce_phases`."""
    return reduce_phases(lower(rewrite(expr)))

