"""The limit gain of the first-order model at beta = 0: S* of (20) from the binding minor
Delta4 of F5, its small-delay form (21)–(22), the case k_F -> 0 of (23), and k_p*(T) in
the table's quantities with its limits and its behaviour at the data of 3.2."""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ...symbolic import criteria, extrema
from .algebra import limit, positive, terms_below
from .factors import Factors
from .parameters import MODEL
from .printed import PRINTED, READING
from .scaling import Scaled


@dataclass(frozen=True)
class LimitGain:
    """S* of (20) and the other edge of the stable set (beta = 0)."""

    content: sp.Expr     # the positive content of Delta4
    q: tuple             # q2, q1, q0 of Delta4/content = q2 s^2 + q1 s + q0
    big_b: sp.Expr       # B = -q1/q2
    disc: sp.Expr        # D = B^2 - 4 q0/q2
    delta4_edge: sp.Expr  # the smaller positive root of Delta4, 0 where q0 <= 0
    delta2_edge: sp.Expr  # the root of Delta2 of F3
    sstar_edge: sp.Expr  # the smaller of the two: the edge of the stable interval from s = 0+
    sstar: sp.Expr       # the paper's (B - sqrt(D))/2
    delta2_same: bool    # Delta2(F5) = mu^2 Delta2(F3)


@dataclass(frozen=True)
class SmallDelay:
    """(21)-(22): S* for tau -> 0 and its dimensional forms."""

    small_tau: sp.Expr     # at fixed f > 0
    small_tau_f0: sp.Expr  # at f = 0
    kp_of: sp.Expr       # kp in terms of s and the table's quantities
    small_T: sp.Expr     # the small-tau bound in kp
    large_kV: sp.Expr    # the same without the motor damping C2


@dataclass(frozen=True)
class NoForceFeedback:
    """(23): S* for kF -> 0 and what its certificates check."""

    b0: sp.Expr          # B at f = 0
    d23: sp.Expr         # D of (23)
    sstar0: sp.Expr      # S* of (23)
    d23_discriminant: sp.Expr  # discriminant of D of (23) in tau
    c0_positive: tuple   # certificate that q0 > 0 at f = 0
    b0_positive: tuple   # certificate that B > 0 at f = 0


@dataclass(frozen=True)
class CriticalGain:
    """k_p*(T) in the table's quantities, its limits for kF -> 0, and the data of 3.2."""

    kp_star: sp.Expr     # the critical position gain
    asymptote: sp.Expr   # lim T -> oo
    limit_heavy: sp.Expr  # lim M0 -> oo
    limit_light: sp.Expr  # lim M0 -> 0
    data: dict           # the table's data as read (J = 6.96e-6)
    j_implied: sp.Expr   # the J for which the asymptote is the printed level
    extrema_tau: list    # interior critical points of S* of (23) in tau at the data
    kp_min: sp.Expr      # the infimum of kp*(T)
    t_min: sp.Expr       # its delay (oo: no interior critical point)


def sstar_roots(quadratic, s):
    """S* of (20) from the binding minor written as q2 s² + q1 s + q0 > 0 (q2 > 0): the
    paper's (B − √D)/2 with B = −q1/q2, D = B² − 4 q0/q2, and the same smaller root in
    a form without a quotient by q2 (so that it holds as q2 → 0): the edge of
    criteria.stable_edge_of_quadratic for −(q2 s² + q1 s + q0) < 0, its discriminant
    q1² − 4 q2 q0 expanded (the leading terms cancel symbolically, not in doubles)."""
    q2, q1, q0 = (sp.expand(c) for c in sp.Poly(quadratic, s).all_coeffs())
    big_b, big_c = sp.cancel(-q1 / q2), sp.cancel(q0 / q2)
    disc = sp.expand(big_b**2 - 4 * big_c)
    edge = criteria.stable_edge_of_quadratic(-q2, -q1, -q0, disc=sp.expand(q1**2 - 4 * q2 * q0))
    return (q2, q1, q0), big_b, disc, edge


def limit_gain(fa: Factors) -> LimitGain:
    """(19)-(20) at beta = 0 (3.2): the binding minor Delta4 of F5, quadratic in s, its
    positive content removed; its smaller root S* and the root of Delta2."""
    beta, mu, s = MODEL.symbols("beta", "mu", "s")
    undamped = {beta: 0}
    delta4 = sp.Poly(sp.expand(fa.minors5[3].subs(undamped)), s)
    content = sp.factor(sp.gcd_list(delta4.all_coeffs()))
    quadratic = sp.expand(delta4.as_expr() / content)
    (q2, q1, q0), big_b, disc, delta4_edge = sstar_roots(quadratic, s)
    # Delta2 of F3 (= Delta2(F5)/mu^2 at beta = 0) is affine in s: its root -c0/c1, the other edge of
    # the stable set.
    delta2 = sp.Poly(fa.minors3[1].subs(undamped), s)
    if delta2.degree() != 1:
        raise ValueError("Delta2 of F3 is not affine in s")
    c1, c0 = delta2.all_coeffs()
    delta2_edge = sp.expand(-c0 / c1)
    # Where Delta4 <= 0 at s = 0+ (q0 <= 0) no s near 0 is stable: the edge is 0 (the quadratic's edge
    # assumes q0 > 0).
    delta4_edge = sp.Piecewise((delta4_edge, q0 > 0), (0, True))
    # The two edges are not ordered (Delta2's root is negative for large f, where Delta4's edge is
    # not; at the data of 3.2 Delta4 binds): SymPy's Min could only fail to order them, so it is
    # built unevaluated (the same Min).
    sstar_edge = sp.Min(delta4_edge, delta2_edge, evaluate=False)
    sstar = (big_b - sp.sqrt(disc)) / 2
    delta2_same = sp.expand(fa.minors5[1].subs(undamped) - mu**2 * fa.minors3[1].subs(undamped)) == 0
    return LimitGain(content=content, q=(q2, q1, q0), big_b=big_b, disc=disc, delta4_edge=delta4_edge,
                     delta2_edge=delta2_edge, sstar_edge=sstar_edge, sstar=sstar, delta2_same=delta2_same)


def small_delay(sc: Scaled, lg: LimitGain) -> SmallDelay:
    """(21): S* for tau -> 0 to O(1); (22): its dimensional form without the motor damping C2.
    The expansion at fixed f > 0 (at f = 0 the O(1) term is 0: the limits tau -> 0 and
    f -> 0 do not commute)."""
    f, tau, s = MODEL.symbols("f", "tau", "s")
    C2, kp = MODEL.symbols("C2", "kp")
    f_pos = sp.Symbol("f", positive=True)
    small_tau, small_tau_f0 = (terms_below(lg.sstar.subs(f, g), tau, 1).subs(f_pos, f) for g in (f_pos, 0))
    kp_of = sp.solve(sp.Eq(s, sc.groups[s]), kp)[0]
    dimensional = {g: e for g, e in sc.groups.items() if g != s}
    small_T = sp.expand(kp_of.subs(s, small_tau).subs(dimensional))
    large_kV = sp.expand(sp.limit(small_T, C2, 0))
    return SmallDelay(small_tau=small_tau, small_tau_f0=small_tau_f0, kp_of=kp_of, small_T=small_T,
                      large_kV=large_kV)


def no_force_feedback(lg: LimitGain) -> NoForceFeedback:
    """(23): kF -> 0; D(23) = D(20)/alpha^2."""
    alpha, f, tau = MODEL.symbols("alpha", "f", "tau")
    q0 = lg.q[2]
    b0, disc0 = sp.expand(lg.big_b.subs(f, 0)), sp.factor(lg.disc.subs(f, 0))
    d23 = sum(sp.factor(c) * tau**n for (n,), c in sp.Poly(sp.cancel(disc0 / alpha**2), tau).terms())
    sstar0 = (b0 - alpha * sp.sqrt(d23)) / 2
    d23_discriminant = sp.discriminant(d23, tau)
    c0_positive = positive(sp.numer(sp.together(q0.subs(f, 0))))
    b0_positive = positive(sp.numer(sp.together(b0)))
    return NoForceFeedback(b0=b0, d23=d23, sstar0=sstar0, d23_discriminant=d23_discriminant,
                           c0_positive=c0_positive, b0_positive=b0_positive)


def _in_groups(edge: sp.Min, dimensional: dict) -> sp.Min:
    """The Min ``edge`` over the dimensionless groups with each group replaced by its
    definition in ``dimensional``, argument by argument. The groups vary independently over
    the positive numbers as the table's quantities do, so two edges that Min could not order
    over the groups stay unordered: the Min is rebuilt unevaluated (SymPy's evaluation
    would only try again, at length, to order them). The groups are symbols and their
    definitions free of them: replaced all at once (what subs gives, without its evaluation
    after each group in turn)."""
    return sp.Min(*(e.xreplace(dimensional) for e in edge.args), evaluate=False)


def critical_gain(sc: Scaled, lg: LimitGain, sd: SmallDelay, nf: NoForceFeedback) -> CriticalGain:
    """3.2: k_p*(T) = S* rho k/C1 in the table's quantities (kF -> 0 for its limits), the
    limits in tau and mu (T and M0 times positive constants), and at the table's data the
    interior extrema of k_p*(T) and the J that the printed level implies."""
    alpha, mu, v, tau, s = MODEL.symbols("alpha", "mu", "v", "tau", "s")
    J, kF, T = MODEL.symbols("J", "kF", "T")
    groups, kp_of = sc.groups, sd.kp_of
    dimensional = {g: e for g, e in groups.items() if g != s}
    kp_star = kp_of.subs(s, _in_groups(lg.sstar_edge, dimensional))
    kp0 = kp_of.subs(s, nf.sstar0).subs(dimensional).subs(kF, 0)
    asymptote, limit_heavy, limit_light = (sp.factor(sp.expand(kp_of.subs(s, limit(nf.sstar0, var, point))
                                                               .subs(dimensional)))
                                           for var, point in ((tau, sp.oo), (mu, sp.oo), (mu, 0)))
    data = {MODEL.parameter(n).symbol: sp.Rational(val) for n, val in READING.items()}
    level = sp.Rational(next(p.text for p in PRINTED if p.key == "kp_min"))
    j_implied = [r for r in sp.solve(sp.Eq(asymptote.subs({q: data[q] for q in data if q != J}), level), J)
                 if r.is_positive][0]
    dimensionless_data = {g: sp.Rational(str(sp.N(e.subs(data), 20))) for g, e in groups.items() if g in (alpha, mu, v)}
    extrema_tau = extrema.critical_points(nf.sstar0.subs(dimensionless_data), tau)
    asymptote_value = asymptote.subs(data)
    t_extrema = [sp.Float(e_ / sc.time_scale.subs(data), 15) for e_ in extrema_tau]
    kp_min, t_min = (asymptote_value, sp.oo) if not t_extrema else (
        min(kp0.subs(data).subs(T, e_) for e_ in t_extrema), min(t_extrema, key=lambda e_: kp0.subs(data).subs(T, e_)))
    return CriticalGain(kp_star=kp_star, asymptote=asymptote, limit_heavy=limit_heavy, limit_light=limit_light,
                        data=data, j_implied=j_implied, extrema_tau=extrema_tau, kp_min=kp_min, t_min=t_min)
