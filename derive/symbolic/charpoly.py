"""Characteristic matrices and (quasi-)polynomials of linear equations with delays,
their non-dimensional form, and the removal of structural zero roots. Knows no model."""
from __future__ import annotations

import functools

import sympy as sp
from sympy.core.function import AppliedUndef
from sympy.polys.constructor import construct_domain
from sympy.polys.matrices import DomainMatrix

from .mechanics import TIME, apply_signals
from .zero import is_zero

LAMBDA = sp.Symbol("lambda")


def characteristic_matrix(equations, unknowns, lam=LAMBDA, t=TIME) -> sp.Matrix:
    """Matrix K(λ) of the linear homogeneous ``equations`` in the signals ``unknowns``
    under the exponential ansatz q_j(t) = Q_j e^{λt}; a delayed signal q(t − T)
    contributes e^{−λT}."""
    rows = []
    for eq in equations:
        # The row over the signals the equation holds (an absent signal's coefficient is 0).
        present = {f.func for f in eq.atoms(AppliedUndef)}
        held = tuple(q for q in unknowns if q.func in present)
        row = dict(zip(held, _characteristic_row(eq, held, lam, t)))
        rows.append([row.get(q, sp.Integer(0)) for q in unknowns])
    return sp.Matrix(rows)


@functools.lru_cache(maxsize=256)
def _characteristic_row(eq, unknowns: tuple, lam, t) -> tuple:
    """The row of :func:`characteristic_matrix` of one equation, remembered: a model's
    matrices with the first-order model and with the exact delay share the rows of the
    equations of motion. A pure function of the (structurally compared) equation."""
    amplitudes = [sp.Dummy(f"Q{j}") for j in range(len(unknowns))]
    ansatz = {q: a * sp.exp(lam * t) for q, a in zip(unknowns, amplitudes)}
    e = sp.expand(sp.powsimp(sp.expand(apply_signals(eq, ansatz, t) * sp.exp(-lam * t))))
    e = sp.expand(sp.powsimp(e))
    row = [e.coeff(a) for a in amplitudes]
    if not is_zero(e - sum(c * a for c, a in zip(row, amplitudes))) or any(r.has(t) for r in row):
        raise ValueError(f"equation is not linear homogeneous time-invariant: {eq}")
    return tuple(sp.expand(sp.powsimp(c)) for c in row)


def nondimensional_matrix(matrix, time_scale, unknown_scales, groups, eliminate, lam=LAMBDA, row_scales=None):
    """Non-dimensional form of a characteristic matrix.

    With the dimensionless time t̄ = time_scale · t and q_j = unknown_scales[j] · q̄_j,
    λ = time_scale · λ̄; each row is divided by the constant part of its diagonal entry
    so that the own signal of every equation enters with coefficient 1 (or by
    ``row_scales[i]``, the scale of the terms of equation i, where given). ``groups``
    maps each dimensionless symbol to its definition and ``eliminate`` names the
    dimensional symbol each group replaces; every dimensional symbol must
    disappear, or ValueError is raised. The matrix may have more columns than rows: the
    columns of input signals (forces, set-points) beside the unknowns, each with its
    scale in ``unknown_scales``.
    """
    n, columns = matrix.shape
    scaled = sp.Matrix(n, columns, lambda i, j: matrix[i, j].subs(lam, time_scale * lam) * unknown_scales[j])
    rows = []
    for i in range(n):
        pivot = scaled[i, i].subs(lam, 0) if row_scales is None else row_scales[i]
        pivot = pivot.subs({e: 1 for e in pivot.atoms(sp.exp)})
        if pivot == 0:
            raise ValueError(f"row {i}: diagonal entry has no constant part to normalize by")
        rows.append([scaled[i, j] / pivot for j in range(columns)])
    scaled = sp.Matrix(rows)
    elimination = solve_groups(groups, eliminate)
    dimensional = frozenset().union(*(d.free_symbols for d in groups.values()))
    # The eliminated symbols replaced all at once (their values are free of them: what subs gives).
    result = scaled.applyfunc(lambda e: _nondimensional_entry(e.xreplace(elimination), dimensional))
    left = result.free_symbols & dimensional
    if left:
        raise ValueError(f"dimensionless groups do not close: {sorted(map(str, left))} remain")
    return result


@functools.lru_cache(maxsize=1024)
def _nondimensional_entry(entry: sp.Expr, dimensional: frozenset) -> sp.Expr:
    """An entry of a non-dimensional matrix in its simplified, expanded form
    ``expand(powsimp(simplify(entry), force=True))``, remembered: the matrices of one model
    with the first-order model and with the exact delay (and its input columns) share most
    entries. Where ``expand(powsimp(entry, force=True))`` is already free of the
    ``dimensional`` symbols and a sum of rational multiples of products of integer powers of
    symbols and exponentials, it is that form: the expanded form of a (Laurent) polynomial in
    its atoms is unique, and ``simplify`` keeps the value, so ``simplify`` is skipped. A pure
    function of the (structurally compared) entry, so the same expressions come out."""
    expanded = sp.expand(sp.powsimp(entry, force=True))
    if not expanded.free_symbols & dimensional and _expanded_laurent(expanded):
        return expanded
    return sp.expand(sp.powsimp(sp.simplify(entry), force=True))


def _expanded_laurent(expr) -> bool:
    """Whether ``expr`` is a sum of rational numbers times products of integer powers of
    symbols and exponentials."""
    def power(factor):
        if isinstance(factor, sp.exp):
            return not factor.args[0].has(sp.exp)
        base, exponent = factor.as_base_exp()
        return base.is_Symbol and exponent.is_Integer
    return all(c.is_Rational and (m == 1 or all(power(f) for f in sp.Mul.make_args(m)))
               for c, m in (t.as_coeff_Mul() for t in sp.Add.make_args(expr)))


def solve_groups(groups: dict, eliminate: dict) -> dict:
    """Invert the definitions of dimensionless groups: solve each definition for the
    dimensional symbol ``eliminate[group]``; return dimensional symbol -> expression
    in the groups and the remaining symbols."""
    return dict(_solved_groups(tuple(groups.items()), tuple(eliminate.items())))


@functools.lru_cache(maxsize=64)
def _solved_groups(groups: tuple, eliminate: tuple) -> tuple:
    """:func:`solve_groups` on the items of its dicts, remembered: a model's matrices (with the
    first-order model, with the exact delay, with the input columns) share their groups, and
    each solved them again. A pure function of the (structurally compared) definitions."""
    eliminate = dict(eliminate)
    elimination = {}
    for g, definition in groups:
        s = eliminate[g]
        sol = sp.solve(sp.Eq(g, definition.subs(elimination)), s, dict=True)
        if len(sol) != 1:
            raise ValueError(f"the definition of {g} does not determine {s} uniquely")
        value = sol[0][s]
        elimination = {k: v.subs(s, value) for k, v in elimination.items()}
        elimination[s] = value
    return tuple(elimination.items())


def delays_in(expr, lam=LAMBDA) -> list:
    """Delays τ with a factor e^{−λτ} in ``expr``, sorted."""
    found = set()
    for e in sp.sympify(expr).atoms(sp.exp):
        tau = sp.cancel(-e.args[0] / lam)
        if not tau.has(lam):
            found.add(tau)
    return sorted(found, key=sp.default_sort_key)


def replace_delays(expr, approximant, lam=LAMBDA):
    """Replace every e^{−λτ} by ``approximant(λτ)`` (a rational function)."""
    expr = sp.sympify(expr)
    return expr.subs({sp.exp(-lam * tau): approximant(lam * tau) for tau in delays_in(expr, lam)})


def characteristic_polynomial(expr, lam=LAMBDA):
    """Numerator of a rational function of λ as a polynomial, and the number of
    structural roots at λ = 0 (roots for every parameter value) factored out.

    Returns ``(polynomial, zero_roots, multiplier)`` with expr · multiplier = λ^zero_roots · polynomial.
    """
    num, den = sp.fraction(sp.cancel(sp.together(expr)))
    poly = sp.Poly(sp.expand(num), lam)
    coeffs = poly.all_coeffs()
    zeros = 0
    while coeffs and sp.expand(coeffs[-1]) == 0:
        coeffs.pop()
        zeros += 1
    return sp.Poly(coeffs, lam), zeros, den


def expanded_determinant(matrix: sp.Matrix) -> sp.Expr:
    """``sp.expand(matrix.det(method="berkowitz"))`` of a square matrix whose entries are
    polynomials in their symbols and exponentials, computed exactly in the polynomial ring
    they span (each exponential a generator of its own, put back afterwards): the expanded
    form of a polynomial is unique, so the value and its form are the same, without the
    expansion of the cofactor products. Entries with monomial denominators (Laurent
    polynomials) go the same way in the field of fractions, the result expanded; other
    entries take Berkowitz's route on expressions."""
    ring = _ring_determinant(matrix)
    if ring is None:
        return sp.expand(matrix.det(method="berkowitz"))
    domain, det, marks, laurent = ring
    det = domain.to_sympy(det).xreplace(marks)
    # Entries with monomial denominators (Laurent polynomials) have a Laurent polynomial as
    # determinant, whose expanded form is as unique as a polynomial's.
    return sp.expand(det) if laurent else det


def determinant_polynomial(matrix: sp.Matrix, gen) -> sp.Poly:
    """``sp.Poly(expanded_determinant(matrix), gen)``, its coefficients read off the ring's
    determinant (entries polynomials in their symbols, no exponential): the same
    coefficient expressions and so the same Poly, without parsing the expanded sum back."""
    ring = _ring_determinant(matrix)
    gens = ring[0].symbols if ring is not None and ring[0].is_PolynomialRing and not ring[2] else ()
    if gen not in gens:
        return sp.Poly(expanded_determinant(matrix), gen)
    domain, det = ring[:2]
    at = gens.index(gen)
    by_power = {}
    for monomial, coefficient in det.terms():
        rest = monomial[:at] + (0,) + monomial[at + 1:]
        by_power.setdefault(monomial[at], {})[rest] = coefficient
    coefficients = {(k,): domain.to_sympy(domain.ring.from_dict(terms)) for k, terms in by_power.items()}
    return sp.Poly.from_dict(coefficients or {(0,): sp.Integer(0)}, gen)


def _ring_determinant(matrix: sp.Matrix):
    """det of ``matrix`` in the ring (or Laurent field) its entries span, exponentials marked:
    (domain, det, marks back to the exponentials, whether Laurent), or None where the entries
    are not polynomials (or Laurent polynomials) in their atoms."""
    size = matrix.shape[0]
    entries = [sp.sympify(e) for e in matrix]
    exponentials = sorted(set().union(*(e.atoms(sp.exp) for e in entries)), key=sp.default_sort_key)
    marks = {e: sp.Dummy(f"E{i}") for i, e in enumerate(exponentials)}
    if size == 0:
        return sp.ZZ, sp.ZZ.one, {}, False
    domain, values = construct_domain([e.xreplace(marks) for e in entries])
    laurent = domain.is_FractionField and all(v.denom.is_monomial for v in values)
    if not (domain.is_ZZ or domain.is_QQ or domain.is_PolynomialRing or laurent):
        return None
    # det(-A) = (-1)^n det A is the constant coefficient of det(lambda I - A): Berkowitz's
    # division-free recursion in the ring (faster there than fraction-free elimination).
    constant = DomainMatrix([values[i * size:(i + 1) * size] for i in range(size)], (size, size), domain).charpoly()[-1]
    return domain, constant if size % 2 == 0 else -constant, {m: e for e, m in marks.items()}, laurent


def is_characteristic_polynomial(matrix: sp.Matrix, coefficients) -> bool:
    """Whether the polynomial with ``coefficients`` (highest power first) is c0 det(λI − A) for the
    square ``matrix`` A, c0 its leading coefficient: exactly, in the field of rational functions of
    the symbols of both (DomainMatrix's Berkowitz characteristic polynomial, no expression expanded)."""
    size = matrix.shape[0]
    domain, values = construct_domain(list(matrix) + list(coefficients), field=True)
    monic = DomainMatrix([values[i * size:(i + 1) * size] for i in range(size)], (size, size), domain).charpoly()
    given = values[size * size:]
    return len(monic) == len(given) and all(given[0] * a == b for a, b in zip(monic, given))
