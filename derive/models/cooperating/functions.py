"""The declarations of the generated functions: every evaluator with its inputs and
outputs, the exact-delay crossing kernels (the nearest crossing gain of either factor of
(18)) and the bisection search on the Liénard–Chipart verdict."""
from __future__ import annotations

import sympy as sp

from ...symbolic import dsubdivision
from ...symbolic.declarations import CROSSING_SYMBOLS, Crossing, Function, Output, Search
from .parameters import DIMENSIONLESS, MODEL, SYMMETRIC, UNEQUAL
from .steps import Steps

TABLE_INPUTS = ("C1", "C2", "rho", "J", "k", "M0", "kV", "kF", "T")
"""The table's quantities of 3.2 that k_p* depends on (b = 0, kp the output)."""
POSITIVE_TAU = {"tau": "positive"}


def vector(prefix, coeffs, what):
    """One output per coefficient of a polynomial in lambda, highest power first."""
    return tuple(Output(f"{prefix}{i}", c, f"coefficient of lambda^{len(coeffs) - 1 - i} of {what}")
                 for i, c in enumerate(coeffs))


def branch_outputs(curve):
    """The gain, phase and smallest delay of both branches of a crossing curve, +inf where not real."""
    real = curve.radicand >= 0
    return tuple(Output(f"{name}_{side}", sp.Piecewise((expr, real), (sp.oo, True)), text)
                 for side, c in (("plus", curve.plus), ("minus", curve.minus))
                 for name, expr, text in (("s", c.gain, f"gain s of the {side} branch at which lambda = i omega "
                                                       "is a root; +inf where the branch is not real"),
                                          ("theta", c.theta, "omega tau modulo 2 pi, in (0, 2 pi]; +inf likewise"),
                                          ("tau0", c.tau0, "smallest delay of the crossing; tau_k = tau0 + "
                                                           "2 pi k / omega; +inf likewise")))


def inputs_of(*exprs):
    """The parameters that ``exprs`` depend on, in the order of :data:`MODEL`."""
    free = set().union(*(sp.sympify(e).free_symbols for e in exprs))
    return tuple(p.name for p in MODEL.parameters if p.symbol in free)


def functions(r: Steps) -> list[Function]:
    """The generated functions of (17)-(23) and of (11)-(12), in the order of the manifest."""
    f = MODEL.parameter("f").symbol
    dimless, table_in, positive_tau = DIMENSIONLESS, TABLE_INPUTS, POSITIVE_TAU
    f8c, f3c, f5c, minors3, minors5, stable = r.fa.f8c, r.fa.f3c, r.fa.f5c, r.fa.minors3, r.fa.minors5, r.fa.stable
    sstar_edge, delta4_edge, delta2_edge, disc = r.lg.sstar_edge, r.lg.delta4_edge, r.lg.delta2_edge, r.lg.disc
    small_tau, small_T, large_kV, d23 = r.sd.small_tau, r.sd.small_T, r.sd.large_kV, r.nf.d23
    kp_star, asymptote, limit_heavy, limit_light = r.cg.kp_star, r.cg.asymptote, r.cg.limit_heavy, r.cg.limit_light
    groups, curves, f8_unequal = r.sc.groups, r.ex.curves, r.dev.f8
    realization, exact, realization_u, exact_u = r.ss.realization, r.ss.exact, r.ss.realization_u, r.ss.exact_u
    a0, a1 = r.ss.a0, r.ss.a1
    no_kF = {f: sp.Integer(0)}  # f = 0 at once (what subs gives for a symbol, without its pattern search)
    stable_text = ("1 if every coefficient and Liénard–Chipart minor of F3 and F5 exceeds its rounding bound, 0 if "
                   "one is below minus its bound, NaN (undecided) otherwise")
    return [
        Function("charpoly", dimless, vector("a", f8c, "F8 = F3 F5"), "(18)",
                 "Characteristic polynomial F8 = F3 F5 of (17) with the first-order delay model (9)."),
        Function("factors", dimless, vector("F3_", f3c, "F3") + vector("F5_", f5c, "F5"), "(18)",
                 "Coefficients of the antisymmetric factor F3 and the symmetric factor F5."),
        Function("minors", dimless,
                 tuple(Output(f"Delta3_{i + 1}", m_, f"Hurwitz minor Delta{i + 1} of F3")
                       for i, m_ in enumerate(minors3))
                 + tuple(Output(f"Delta5_{i + 1}", m_, f"Hurwitz minor Delta{i + 1} of F5")
                         for i, m_ in enumerate(minors5)),
                 "(19)", "Every Hurwitz minor of F3 and F5; Liénard–Chipart needs Delta3_2, Delta5_2, Delta5_4 > 0 "
                 "besides positive coefficients.", domains=positive_tau),
        Function("stable", dimless, (Output("stable", stable, stable_text),), "(19)",
                 "Liénard–Chipart verdict on F3 and F5 (first-order delay model, any beta), no root finder.",
                 domains=positive_tau, verdict="stable", gain="s"),
        Function("sstar", ("alpha", "mu", "f", "v", "tau"),
                 (Output("sstar", sstar_edge, "upper edge of the stable interval from s = 0+ (beta = 0): the root "
                                             "of the minor that binds, the smaller of the two below; stable for "
                                             "0 < s < sstar; <= 0: no stable s"),
                  Output("sstar_delta4", delta4_edge, "S* of (20): the smaller positive root of Delta4 of F5; "
                                                      "<= 0: Delta4 <= 0 at s = 0+; +inf: Delta4 > 0 for every s > 0"),
                  Output("s_delta2", delta2_edge, "the root of Delta2 of F3 (Delta2 of F5 over mu^2): "
                                                  "(alpha + v)/tau + alpha (alpha + v + tau) - f"),
                  Output("D", disc, "D of (20)")),
                 "(19)-(20)", "Limit gain of the first-order model (elastic sensors, beta = 0): S* of (20), the root "
                 "of Delta2 and the smaller of the two, the edge of the stable set by construction (the tests find "
                 "Delta2 never binding first, as the paper assumes); S* without a quotient by q2.",
                 domains=positive_tau),
        Function("sstar_small_tau", ("alpha", "f", "v", "tau"),
                 (Output("sstar_small_tau", small_tau, "S* to O(1) for tau -> 0 at fixed f > 0"),),
                 "(21)", "Small-delay expansion of S* (beta = 0); at f = 0 the O(1) term is 0 instead.",
                 domains={"tau": "positive", "f": "positive"}),
        Function("sstar_kF0", ("alpha", "mu", "v", "tau"),
                 (Output("sstar", sstar_edge.xreplace(no_kF), "upper edge of the stable interval from s = 0+: the "
                                                         "smaller of S* of (23) and the root of Delta2"),
                  Output("sstar_delta4", delta4_edge.xreplace(no_kF), "S* of (23)"), Output("D", d23, "D of (23)")),
                 "(23)", "Limit gain S* and D for kF -> 0 (beta = 0).", domains=positive_tau),
        Function("kp_star", table_in,
                 (Output("kp_star", kp_star, "critical position gain; stable for 0 < kp < kp_star; <= 0: no "
                                             "stable kp (the edge of the binding minor, Delta4 or Delta2)", "V/m"),),
                 "(20), (16)", "Critical position gain k_p*(T) in the table's quantities (first-order delay model, "
                 "b = 0)."),
        Function("kp_star_small_T", ("C1", "C2", "rho", "J", "k", "kV", "kF", "T"),
                 (Output("kp_small_T", small_T, "kp* to O(1) for T -> 0 at fixed kF > 0", "V/m"),
                  Output("kp_large_kV", large_kV, "the same without the motor damping C2 (22)", "V/m")),
                 "(21)-(22)", "Small-delay bounds on k_p in dimensional form.",
                 domains={"T": "positive", "kF": "positive"}),
        Function("kp_star_limits", inputs_of(asymptote, limit_heavy, limit_light),
                 (Output("asymptote", asymptote, "lim T -> oo of kp* (kF -> 0)", "V/m"),
                  Output("M0_infinite", limit_heavy, "lim M0 -> oo of kp* (kF -> 0)", "V/m"),
                  Output("M0_zero", limit_light, "lim M0 -> 0 of kp* (kF -> 0)", "V/m")),
                 "3.2", "Limits of k_p*(T) for kF -> 0.", domains={"T": "positive"}),
        Function("dimensionless", SYMMETRIC,
                 tuple(Output(g.name, e, f"dimensionless {g.name}") for g, e in groups.items()),
                 "(16)-(17)", "Dimensionless parameters of (17) from the table's quantities."),
        Function("state_matrix", dimless,
                 (Output("A", realization.matrix, "state matrix on (" + ", ".join(realization.states) + ")"),),
                 "(17)", "State matrix of (17) with the first-order delay model: U1, U2 are states.",
                 domains=positive_tau),
        Function("dde_matrices", inputs_of(a0, a1),
                 (Output("A0", a0, "undelayed matrix on (" + ", ".join(exact.states) + ")"),
                  Output("A1", a1, "matrix of the states delayed by tau")),
                 "(7), (17)", "Exact delay system x' = A0 x + A1 x(t - tau) of (17): U_i(t) = law_i(t - tau)."),
        *(Function(f"dsubdivision_{key}", inputs_of(c.plus.gain, c.plus.theta), branch_outputs(c),
                   "(7), (18)", f"Crossing curves (tau_k(omega), s(omega)) of the exact {key} factor "
                   "D + e^(-lambda tau) (R + s N): two branches.") for key, c in curves.items()),
        Function("forcing", inputs_of(a0, a1, r.io.b_delayed, r.io.c),
                 (Output("bFT", r.io.b_delayed, "input of the programmed force delayed by tau, w_F(t - tau), on the "
                         "states of dde_matrices (forces in C1 U0/rho)"),
                  Output("cF", r.io.c, "force F1 of sensor 1 on the load on the states (in C1 U0/rho)")),
                 "(7), (17)", "Inputs and contact force of the exact delay system (17): x' = A0 x + A1 x(t - tau) "
                 "+ bFT w_F(t - tau), F1 = cF x; law (7) delays the programmed force with the whole control output."),
        Function("force_unit", ("C1", "rho"),
                 (Output("F_unit", r.io.force_unit, "force of one dimensionless unit of (16), C1 U0/rho at U0 = 1 V",
                         "N"),),
                 "(16)", "The force unit of the dimensionless forces of forcing (U0 = 1 V)."),
        Function("charpoly_unequal", UNEQUAL, vector("a", [sp.expand(c) for c in f8_unequal.all_coeffs()], "F8"),
                 "(11)-(12)", "Characteristic polynomial of (11)-(12) for two different manipulators (first-order "
                 "delay model)."),
        Function("state_matrix_unequal", UNEQUAL,
                 (Output("A", realization_u.matrix, "state matrix on (" + ", ".join(realization_u.states) + ")"),),
                 "(11)-(12)", "State matrix of (11)-(12) for two different manipulators; U1, U2 are states.",
                 domains={"T1": "positive", "T2": "positive"}),
        Function("dde_matrices_unequal", inputs_of(exact_u.matrix, *[m_ for m_, _ in exact_u.delayed]),
                 (Output("A0", exact_u.matrix, "undelayed matrix on (" + ", ".join(exact_u.states) + ")"),
                  *(Output(f"A{i + 1}", m_, f"matrix of the states delayed by {d_}")
                    for i, (m_, d_) in enumerate(exact_u.delayed))),
                 "(7), (11)", "Exact delay system of two different manipulators, delays T1 and T2."),
    ]


def gain_delay_forms(r: Steps) -> list:
    """The exact edge as generated functions (no eigenvalue solver): the nearest crossing
    gain s > 0 of either factor of (18) with the exact delay, after the stability next to
    s = 0+ is checked; each with its certificates."""
    forms = r.ex.forms
    return [dsubdivision.affine_gain_delay(forms[key], "s", 0, "tau", ("alpha", "beta", "mu", "f", "v"),
                                                  "(7), (18)")
                   for key in ("antisymmetric", "symmetric")]


def crossings(r: Steps) -> list[Crossing]:
    """(7), (18): the upper edge of the stable interval of s from s = 0+ under the exact
    delay, dimensionless and as k_p* in the table's quantities (16)."""
    alpha, beta, mu, f, v, tau, s = MODEL.symbols(*DIMENSIONLESS)
    T = MODEL.parameter("T").symbol
    groups, kp_of = r.sc.groups, r.sd.kp_of
    _, _, g_plus, omega_plus = CROSSING_SYMBOLS["gain"]
    exact_text = ("the exact delay U_i(t) = law_i(t - tau) of (7), by D-subdivision of both factors of (18): no "
                  "eigenvalue solver, every branch tau_k(omega), lobes included")
    dimensional = {g: e for g, e in groups.items()}
    scale_kp = sp.simplify(kp_of / s)
    rate = sp.simplify(groups[tau] / T)
    return [
        Crossing("sstar_exact", ("alpha", "beta", "mu", "f", "v", "tau"), "gain", (alpha, beta, mu, f, v, tau),
                 (Output("sstar_exact", g_plus, "upper edge of the stable interval from s = 0+ (exact delay): the "
                                               "smallest s > 0 at which a root reaches the imaginary axis; 0: no "
                                               "stable s next to 0"),
                  Output("omega_exact", omega_plus, "dimensionless frequency omega of the critical root i omega "
                                                    "(0 if none)")),
                 "(7), (18)", "Upper edge of the stable interval of s from s = 0+ under " + exact_text + ".",
                 {"parameter": "s", "upper": "sstar_exact"}, domains={"tau": "positive"}),
        Crossing("kp_star_exact", ("C1", "C2", "rho", "J", "k", "M0", "b", "kV", "kF", "T"), "gain",
                 tuple(dimensional[g] for g in (alpha, beta, mu, f, v, tau)),
                 (Output("kp_star_exact", g_plus * scale_kp, "critical position gain: stable for 0 < kp < "
                                                             "kp_star_exact (exact delay); 0: no stable kp next to 0",
                         "V/m"),
                  Output("omega_star", omega_plus * rate, "angular frequency of the critical vibration (0 if none)",
                         "rad/s")),
                 "(7), (18), (16)", "Critical position gain k_p* in the table's quantities under " + exact_text + ".",
                 {"parameter": "kp", "upper": "kp_star_exact"}, domains={"T": "positive"}),
    ]


def searches() -> list[Search]:
    """(19): the largest stable s by bisection on the Liénard–Chipart verdict."""
    return [Search("max_stable_s", "stable", "s", 1e-9, 1e-3, "(19)",
                       "Largest stable position gain s: upper edge of the stable interval from s = 0+, by bracketing "
                       "and bisection on the Liénard–Chipart verdict of F3 and F5 (any beta).")]
