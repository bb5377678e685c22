"""Zero tests of derived expressions that give ``sp.simplify(expr) == 0``'s answer without
its cost where an exact cheaper form decides. Knows no model."""
from __future__ import annotations

import sympy as sp


def is_zero(expr) -> bool:
    """Whether ``expr`` simplifies to 0, as ``sp.simplify(expr) == 0`` answers. The expanded
    and cancelled form first (exact: a sum of exponentials over a common denominator is 0
    where that form is); where it is not 0 and ``expr`` is a rational function of its symbols
    with exact coefficients, it is not 0 in the field of rational functions, so ``simplify``
    cannot make it 0; only other expressions go to ``simplify``."""
    expr = sp.sympify(expr)
    if sp.cancel(sp.expand(expr)) == 0:
        return True
    if expr.is_rational_function() and not expr.has(sp.Float):
        return False
    return sp.simplify(expr) == 0


def vanishes_by_pythagoras(expr) -> bool:
    """A cheap exact proof that ``expr`` is identically 0 where it is defined: with the
    angle sums expanded (``expand_trig``), the numerator of the rational function of the
    sines and cosines of its remaining angles reduces to 0 modulo sin² + cos² = 1 of each
    angle (those relations, in distinct variables, are a Gröbner basis, so the remainder
    is the normal form). True proves 0; False says nothing (angles related otherwise, or
    other functions left): ask :func:`sympy.simplify` then."""
    expr = sp.expand(sp.expand_trig(sp.sympify(expr)))
    angles = sorted({a.args[0] for a in expr.atoms(sp.sin, sp.cos)}, key=sp.default_sort_key)
    sines, cosines = [sp.Dummy(f"s{i}") for i in range(len(angles))], [sp.Dummy(f"c{i}") for i in range(len(angles))]
    marks = {**{sp.sin(a): x for a, x in zip(angles, sines)}, **{sp.cos(a): x for a, x in zip(angles, cosines)}}
    numerator = sp.expand(sp.numer(sp.together(expr.xreplace(marks))))
    if numerator == 0:
        return True
    if not angles or not numerator.is_polynomial(*sines, *cosines) or numerator.has(sp.Function):
        return False
    _, remainder = sp.reduced(numerator, [s**2 + c**2 - 1 for s, c in zip(sines, cosines)], *sines, *cosines)
    return remainder == 0


def vanishes_modulo_square_roots(expr) -> bool:
    """A cheap exact proof that ``expr`` is identically 0 where it is defined when its only
    irrational parts are square roots √b of radicands b free of roots: each √b becomes a
    variable r (an odd power √b^p becomes r^p), the numerator of the rational function
    (over ℤ, every other atom an indeterminate of its own) is reduced modulo r² − b of
    each radicand (those relations, their leading terms r² coprime, are a Gröbner basis
    with the r's first, so the remainder is the normal form); the numerator goes to the ring
    by the ring's own arithmetic (:func:`_fraction`), never expanded as an expression. A zero
    remainder makes the numerator a multiple of the relations, so it vanishes at r = √b:
    True proves 0; False says nothing (roots of other kinds, nested roots, inexact coefficients): ask
    :func:`sympy.simplify` then."""
    expr = sp.sympify(expr)
    if expr == 0:
        return True
    halves = {a for a in expr.atoms(sp.Pow) if a.exp.is_Rational and a.exp.q == 2}
    radicands = sorted({a.base for a in halves}, key=sp.default_sort_key)
    if not radicands or expr.has(sp.Float) or any(b.has(*halves) for b in radicands):
        return False
    roots = [sp.Dummy(f"r{i}") for i in range(len(radicands))]
    numerator = sp.numer(sp.together(expr.xreplace({a: roots[radicands.index(a.base)]**a.exp.p for a in halves})))
    others = sorted((numerator.free_symbols - set(roots)) | numerator.atoms(sp.Function), key=sp.default_sort_key)
    ring, *gens = sp.polys.rings.ring([*roots, *others], sp.ZZ, sp.polys.orderings.lex)
    atoms = dict(zip([*roots, *others], gens))
    try:
        numerator, _ = _fraction(numerator, atoms, ring)
        radicands = [_fraction(b, atoms, ring) for b in radicands]
    except ValueError:
        return False
    if any(d != 1 for _, d in radicands):
        return False
    return numerator.rem([r**2 - b for r, (b, _) in zip(gens, radicands)]) == 0


def vanishes_at_roots(expr, unknowns, relations, parameters) -> bool:
    """A cheap exact proof that ``expr`` is 0 where the ``unknowns`` satisfy the polynomial
    ``relations`` (coefficients rational in the ``parameters``) and each square root √b in it
    is a root of r² = b (b free of roots, its denominator free of the unknowns): in the ring
    over the field ℚ(parameters), the roots r first, then the unknowns, in lex order, the
    numerator of ``expr`` (built by the ring's arithmetic, :func:`_fraction`) is reduced
    modulo r² · den(b) − num(b) and the relations. Where the leading monomials of these
    are pairwise coprime they are a Gröbner basis (Buchberger's first criterion), so the
    remainder is the normal form; 0 puts the numerator in their ideal, so it vanishes at
    every common root: True proves 0. False says nothing (not rational in those atoms,
    leading monomials not coprime, or not in the ideal)."""
    expr = sp.sympify(expr)
    if expr.has(sp.Float):
        return False
    halves = {a for a in expr.atoms(sp.Pow) if a.exp.is_Rational and a.exp.q == 2}
    radicands = sorted({a.base for a in halves}, key=sp.default_sort_key)
    if any(b.has(*halves) for b in radicands):
        return False
    roots = [sp.Dummy(f"r{i}") for i in range(len(radicands))]
    field = sp.QQ.frac_field(*parameters)
    ring, *gens = sp.polys.rings.ring([*roots, *unknowns], field, sp.polys.orderings.lex)
    atoms = {**dict(zip([*roots, *unknowns], gens)), **{p: ring(field.from_sympy(p)) for p in parameters}}
    try:
        numerator, _ = _fraction(expr.xreplace({a: roots[radicands.index(a.base)]**a.exp.p for a in halves}),
                                 atoms, ring)
        squares = [_fraction(b, atoms, ring) for b in radicands]
        basis = [_fraction(sp.sympify(r), atoms, ring)[0] for r in relations]
    except ValueError:
        return False
    if any(not d.is_ground for _, d in squares):
        return False
    basis = [r**2 * d - n for r, (n, d) in zip(gens, squares)] + basis
    leading = [f.LM for f in basis]
    if any(any(a and b for a, b in zip(x, y)) for i, x in enumerate(leading) for y in leading[i + 1:]):
        return False
    return numerator.rem(basis) == 0


def _fraction(expr, gens: dict, ring) -> tuple:
    """``expr`` as a numerator and a denominator in ``ring`` (polynomials over ℤ in the
    atoms ``gens``), built by the ring's arithmetic node by node (the expression tree is
    never expanded as expressions; no common factors are cancelled, and a multiple of a
    numerator vanishes where it does). ValueError where a node is not rational in the
    atoms over ℚ."""
    if expr in gens:
        return gens[expr], ring.one
    if expr.is_Rational:
        return ring(expr.p), ring(expr.q)
    if expr.is_Add or expr.is_Mul:
        parts = [_fraction(a, gens, ring) for a in expr.args]
        if expr.is_Mul:
            numerator, denominator = ring.one, ring.one
            for n, d in parts:
                numerator, denominator = numerator * n, denominator * d
            return numerator, denominator
        numerator, denominator = parts[0]
        for n, d in parts[1:]:
            if d == denominator:
                numerator += n
            else:
                numerator, denominator = numerator * d + n * denominator, denominator * d
        return numerator, denominator
    if expr.is_Pow and expr.exp.is_Integer:
        n, d = _fraction(expr.base, gens, ring)
        e = int(expr.exp)
        return (n**e, d**e) if e >= 0 else (d**-e, n**-e)
    raise ValueError(f"not rational in the atoms: {expr}")


def vanishes_with_square_roots(expr) -> bool:
    """``sp.simplify(expr) == 0``'s answer for an expression with square roots (e.g. a
    difference after values with a root of a discriminant are substituted): the proof
    modulo r² = b (:func:`vanishes_modulo_square_roots`) first, ``simplify`` only where
    that proof does not apply."""
    return vanishes_modulo_square_roots(expr) or sp.simplify(expr) == 0
