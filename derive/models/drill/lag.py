"""The paper's first-order model of the delay, e^(-lambda tau) -> 1/(1 + lambda tau):
P4 of (17), its Hurwitz minors (18), the stability condition A f^2 + B f + C < 0 of
(19)–(20) and its edge f* (25) with the small-delay form (26); the case tau = 0 of
(21)–(22); the dimensional forms of f* and (27), and the drive quantities of 3.2."""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ...symbolic import charpoly, criteria, expansion
from ...symbolic.delay import LAG
from .parameters import MODEL
from .physics import Physics
from .printed import TABLE
from .scaling import Scaled

ABC = sp.symbols("A B C", real=True)
"""A, B, C of (19) as symbols, for the edge of the quadratic and the printed (25)."""


@dataclass(frozen=True)
class Lag:
    """(17)-(26) with the first-order model."""

    coeffs: list         # P4, highest power first
    zero_roots: int      # structural roots of P5 at lambda = 0
    multiplier: sp.Expr  # P5 over lambda^zero_roots P4
    minors: list         # Hurwitz minors of P4
    abc: tuple           # A, B, C of (20)
    abc0: tuple          # the same at beta = 0 (23)
    fstar: sp.Expr       # the edge f* of (25), +inf where every f >= 0 is stable
    root_branch: sp.Expr  # the smallest positive root of A f^2 + B f + C in A, B, C
    fstar_asym: sp.Expr  # (26)
    p3: list             # P3 of (21)
    delta2: sp.Expr      # Delta2 of (22)
    delta2_positive: tuple  # (holds, evidence) that Delta2 > 0


@dataclass(frozen=True)
class Dimensional:
    """The groups, f* and (27) in the design data; the drive quantities of 3.2."""

    raw: dict            # rho, d1, d2, M1 in the design data
    table: dict          # the same at the values of 3.2
    expand_defs: dict    # M1, d2, d1 -> their definitions
    dimensional: dict    # group -> its expression in the design data
    kf_star: sp.Expr     # k_F* = f*/d1
    kf_star_asym: sp.Expr  # (27)


def lag(sc: Scaled) -> Lag:
    """(17)-(26): e^{-lambda tau} -> 1/(1 + lambda tau); P5 = lambda P4, Delta3 = -(A f^2 + B f + C),
    its edge f* and the small-tau expansion at beta = 0; (21)-(22): tau = 0, P3 and Delta2."""
    beta, f, tau = MODEL.symbols("beta", "f", "tau")
    p4, zero_roots, multiplier = charpoly.characteristic_polynomial(charpoly.replace_delays(sc.quasi, LAG))
    coeffs = [sp.expand(c) for c in p4.all_coeffs()]
    minors = criteria.hurwitz_minors(coeffs)
    delta3 = minors[2]
    a_, b_, c_ = (sp.expand(-c) for c in sp.Poly(delta3, f).all_coeffs())
    at0 = {beta: 0}
    a0_, b0_, c0_ = (sp.expand(e.subs(at0)) for e in (a_, b_, c_))
    A_, B_, C_ = ABC
    edge = criteria.stable_edge_of_quadratic(A_, B_, C_)
    # A, B, C are symbols and a_, b_, c_ free of them: replaced all at once (the same Piecewise as subs).
    fstar = edge.xreplace({A_: a_, B_: b_, C_: c_})
    root_branch = edge.args[0][0]
    # The root moved to the numerator on the symbols, (-B + sqrt(B^2 - 4AC))/(2A) (radsimp: the
    # same function where A C != 0, so the same expansion), a + b sqrt(B^2 - 4AC); at beta = 0
    # a and b are Laurent polynomials in tau (A0 is a monomial) and the radicand a polynomial:
    # the exact Laurent series of the root (expansion.root_terms_below). The series is a Laurent
    # polynomial, whose expanded form is unique.
    discriminant = sp.sqrt(B_**2 - 4 * A_ * C_)
    rationalized = sp.expand(sp.radsimp(root_branch))
    b_root = rationalized.coeff(discriminant)
    at_zero = {A_: a0_, B_: b0_, C_: c0_}
    a_part, b_part = (sp.expand(e.xreplace(at_zero)) for e in (rationalized - b_root * discriminant, b_root))
    fstar_asym = sp.expand(expansion.root_terms_below(a_part + b_part * sp.sqrt(sp.expand(b0_**2 - 4 * a0_ * c0_)),
                                                      tau, 1))

    # tau = 0: P3 and its Hurwitz minor Delta2 (21)-(22).
    p3 = [sp.expand(c.subs(tau, 0)) for c in coeffs[1:]]
    delta2 = criteria.hurwitz_minors(p3)[1]
    positive = {s_: sp.Symbol(s_.name, positive=True) for s_ in delta2.free_symbols}
    return Lag(coeffs=coeffs, zero_roots=zero_roots, multiplier=multiplier, minors=minors, abc=(a_, b_, c_),
               abc0=(a0_, b0_, c0_), fstar=fstar, root_branch=root_branch, fstar_asym=fstar_asym, p3=p3,
               delta2=delta2, delta2_positive=criteria.all_terms_positive(delta2.subs(positive)))


def dimensional(ph: Physics, sc: Scaled, lg: Lag) -> Dimensional:
    """(14), (27), 3.2: the groups in terms of the design data, (27) from (26); the table."""
    alpha, mu, tau = MODEL.symbols("alpha", "mu", "tau")
    rho, d1, d2, M1 = ph.derived[:4]
    definitions, groups = ph.definitions, sc.groups
    raw = {q: definitions[q].subs(rho, definitions[rho]) for q in (rho, d1, d2, M1)}
    values = {MODEL.parameter(n).symbol: sp.Rational(v_) for n, v_ in TABLE.items()}
    table = {q: e.subs(values) for q, e in raw.items()}
    expand_defs = {M1: definitions[M1], d2: definitions[d2], d1: definitions[d1]}
    dimensional = {g: d.subs(expand_defs).subs(rho, definitions[rho]) for g, d in groups.items()}
    # The groups are symbols and their definitions free of them: replaced all at once
    # (the Piecewise that subs gives, without its evaluation after each group in turn).
    kf_star = lg.fstar.xreplace(dimensional) / raw[d1]
    kf_star_asym = sp.expand(lg.fstar_asym.subs({alpha: groups[alpha], mu: groups[mu], tau: groups[tau]}) / d1)
    return Dimensional(raw=raw, table=table, expand_defs=expand_defs, dimensional=dimensional, kf_star=kf_star,
                       kf_star_asym=kf_star_asym)
