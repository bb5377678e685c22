"""The declarations of the generated functions: the lag model's polynomials, minors and
edges, the dimensional forms, the state-space and Padé forms, the exact delay system and
its D-subdivision; and the exact crossing kernels (critical gain, delay margin)."""
from __future__ import annotations

import sympy as sp

from ...symbolic import dsubdivision
from ...symbolic.declarations import CROSSING_SYMBOLS, Constraint, Crossing, Function, Output
from .parameters import DESIGN, DIMENSIONLESS, MODEL
from .steps import Steps

LAG_TRUST = ("lag e^(-lambda tau) -> 1/(1 + lambda tau) of the paper; within 5 % of the exact edge only at small "
             "delays (at the paper's alpha, mu for tau < 0.017, T < 1.6 ms; REPORT tables fstar_*, robots)")
"""How far the lag model of the paper can be trusted, for the functions built on it."""


def d2_positive() -> tuple[Constraint, ...]:
    """Mp > Mn: the motor damping d2 of (8) is positive."""
    Mp, Mn = MODEL.symbols("Mp", "Mn")
    return (Constraint(Mp > Mn, "Mp > Mn (d2 > 0)"),)


def functions(r_: Steps) -> list[Function]:
    """The generated functions of (14)-(27), in the order of the manifest."""
    definitions, groups = r_.ph.definitions, r_.sc.groups
    coeffs, minors, (a_, b_, c_), fstar, fstar_asym = r_.lg.coeffs, r_.lg.minors, r_.lg.abc, r_.lg.fstar, \
        r_.lg.fstar_asym
    raw, expand_defs, dimensional = r_.dim.raw, r_.dim.expand_defs, r_.dim.dimensional
    kf_star, kf_star_asym = r_.dim.kf_star, r_.dim.kf_star_asym
    realization, exact, a_0, a_1, pade_polys = r_.re.realization, r_.re.exact, r_.re.a_0, r_.re.a_1, \
        r_.re.pade_polys
    curves, exact_form = r_.ex.curves, r_.ex.exact_form
    rho, d1, d2, M1 = r_.ph.derived[:4]
    design = DESIGN
    needs_d2 = d2_positive()
    dimensionless_in = ("alpha", "beta", "mu", "f", "tau")
    functions = [
        Function("charpoly", dimensionless_in,
                 tuple(Output(f"a{i}", c, f"coefficient of lambda^{4 - i} in P4") for i, c in enumerate(coeffs)),
                 "(17)", "Coefficients of P4(lambda) = a0 lambda^4 + ... + a4 (lag approximation of the delay).",
                 approximation=LAG_TRUST),
        Function("hurwitz_minors", dimensionless_in,
                 tuple(Output(f"Delta{i + 1}", m_, f"Hurwitz minor Delta{i + 1} of P4") for i, m_ in enumerate(minors)),
                 "(18)", "Leading principal minors of the Hurwitz matrix of P4; Delta3 > 0 is the "
                 "Liénard–Chipart condition.", approximation=LAG_TRUST),
        Function("abc", ("alpha", "beta", "mu", "tau"),
                 (Output("A", a_, "coefficient of f^2"), Output("B", b_, "coefficient of f"),
                  Output("C", c_, "constant term")),
                 "(19)-(20)", "Coefficients of the stability condition A f^2 + B f + C < 0.",
                 approximation=LAG_TRUST),
        Function("fstar", ("alpha", "beta", "mu", "tau"),
                 (Output("fstar", fstar, "critical dimensionless gain; +inf if every f >= 0 is stable"),),
                 "(25)", "Upper edge of the stable gain interval [0, f*) under the lag approximation.",
                 approximation=LAG_TRUST + "; the exact edge is fstar_exact"),
        Function("fstar_asymptotic", ("alpha", "mu", "tau"),
                 (Output("fstar_asym", fstar_asym, "small-tau expansion of f* at beta = 0"),),
                 "(26)", "Small-delay expansion of f* for an undamped sensor (beta = 0).",
                 domains={"tau": "positive"}, approximation="the small-tau expansion of the lag edge (25); "
                 "the exact edge is fstar_exact"),
        Function("kF_star", design + ("M2", "k", "b", "T"),
                 (Output("kF_star", kf_star, "critical force feedback factor; +inf if every kF >= 0 is stable",
                         "V/N"),),
                 "(25), (14)", "Critical force feedback factor k_F* = f*/d1 in dimensional variables.",
                 constraints=needs_d2, approximation=LAG_TRUST + "; the exact edge is kF_star_exact"),
        Function("kF_star_asymptotic", design + ("M2", "k", "T"),
                 (Output("kF_star_asym", kf_star_asym.subs(expand_defs).subs(rho, definitions[rho]),
                         "small-T expansion of kF* at b = 0", "V/N"),),
                 "(27)", "Small-delay expansion of k_F* for an undamped sensor, derived from (26).",
                 domains={"T": "positive"}, constraints=needs_d2,
                 approximation="the small-T expansion of the lag edge (25); the exact edge is kF_star_exact"),
        Function("derived_parameters", design,
                 (Output("rho", raw[rho], "r/j", "m"),
                  Output("d1", raw[d1], "motor force per volt", "N/V"),
                  Output("d2", raw[d2], "motor damping", "N s/m"),
                  Output("M1", raw[M1], "reduced mass of arm and rotor", "kg")),
                 "(3), (8), (9)", "Derived drive quantities of section 3.2.", constraints=needs_d2),
        Function("dimensionless", design + ("M2", "k", "b", "T", "kF"),
                 tuple(Output(g.name, dimensional[g], f"dimensionless {g.name}") for g in groups),
                 "(14)-(15)", "Dimensionless parameters of (15) from the dimensional ones.",
                 constraints=needs_d2),
        Function("state_matrix", dimensionless_in,
                 (Output("A", realization.matrix,
                         "state matrix on the states (" + ", ".join(realization.states) + ")"),),
                 "(15)", "State matrix of (15) with the delayed feedback through a first-order lag state, "
                 "the cyclic coordinate removed.", domains={"tau": "positive"}, approximation=LAG_TRUST),
    ]
    for (m_, n_), (pc, _) in pade_polys.items():
        functions.append(Function(
            f"charpoly_pade{m_}{n_}", dimensionless_in,
            tuple(Output(f"a{i}", c, f"coefficient of lambda^{len(pc) - 1 - i}") for i, c in enumerate(pc)),
            "(17)", f"Characteristic polynomial of (15) with e^(-lambda tau) replaced by its Padé [{m_}/{n_}] "
            "approximant, the structural root removed.",
            approximation=f"Padé [{m_}/{n_}] of e^(-lambda tau); within 5 % of the exact edge only up to a delay "
            "that grows with the order (at the paper's alpha, mu: tau < 0.08 for [1/1], 0.25 for [2/2]; REPORT)"))
    functions += [
        Function("dde_matrices", ("alpha", "beta", "mu", "f"),
                 (Output("A0", a_0, "undelayed matrix on the states (" + ", ".join(exact.states) + ")"),
                  Output("A1", a_1, "matrix of the states delayed by tau")),
                 "(15)", "Exact delay system x' = A0 x + A1 x(t - tau) of (15), cyclic coordinate removed; "
                 "its rightmost roots come from derive.spectral."),
        Function("dsubdivision", ("alpha", "beta", "mu", "omega"),
                 (Output("f", curves.gain, "gain at which lambda = i omega is a root"),
                  Output("theta", curves.theta, "omega tau modulo 2 pi, in (0, 2 pi]"),
                  Output("tau0", curves.tau0, "smallest delay of the crossing; tau_k = tau0 + 2 pi k / omega")),
                 "(16)", "Exact stability boundary in the (tau, f) plane: the D-subdivision curves "
                 "(tau_k(omega), f(omega)) of det K(i omega) = 0."),
    ]
    functions.append(dsubdivision.form_function(exact_form, MODEL, "(16)"))
    io, states = r_.io, ", ".join(exact.states)
    functions += [
        Function("forcing", ("alpha", "beta", "mu", "f"),
                 (Output("bF", io.b_f, f"input of a change of the desired force F_p (in d1 Un) on ({states})"),
                  Output("bd", io.b_d, "input of a change of the resisting force F_0 on the tool (in d1 Un)"),
                  Output("cF", io.c, "contact force (sensor force on the tool, in d1 Un) on the states")),
                 "(9), (11), (15)", "Inputs and output of the exact delay system (15): x' = A0 x + A1 x(t - tau) "
                 "+ bF w_F + bd w_d, F = cF x, from (9) and (11) with F_p + w_F and F_0 + w_d."),
        Function("forcing_lag", dimensionless_in,
                 (Output("bF", io.lag[0], "input of a change of the desired force F_p (in d1 Un) on ("
                         + ", ".join(realization.states) + ")"),
                  Output("bd", io.lag[1], "input of a change of the resisting force F_0 on the tool (in d1 Un)"),
                  Output("cF", io.lag[2], "contact force (sensor force on the tool, in d1 Un) on the states")),
                 "(9), (11), (15)", "Inputs and output of the state-space realization of (15) with the lag: "
                 "x' = A x + bF w_F + bd w_d, F = cF x.", domains={"tau": "positive"}, approximation=LAG_TRUST),
        Function("force_unit", ("r", "j", "Mn"),
                 (Output("F_unit", io.force_unit, "force of one dimensionless unit of (14), d1 Un = Mn j / r", "N"),),
                 "(8), (14)", "The force unit d1 Un of the scaling (14): forces of (15) times it are in N."),
    ]

    return functions


def crossings(r_: Steps) -> list[Crossing]:
    """(16), (14): the exact critical gain and delay margin, dimensionless and dimensional."""
    alpha, beta, mu, f, tau = MODEL.symbols(*DIMENSIONLESS)
    T = MODEL.parameter("T").symbol
    design, d1 = DESIGN, r_.ph.derived[1]
    dimensional, raw = r_.dim.dimensional, r_.dim.raw
    needs_d2 = d2_positive()
    # The exact boundary as generated functions (no eigenvalue solver): the nearest crossing
    # gain at a delay and the delay margin at a gain, dimensionless and dimensional.
    _, _, g_plus, omega_plus = CROSSING_SYMBOLS["gain"]
    tau_margin, omega_margin = CROSSING_SYMBOLS["delay"]
    rate = sp.simplify(dimensional[tau] / T)
    d1_value = raw[d1]
    groups_of = tuple(dimensional[g] for g in (alpha, beta, mu))
    exact_text = ("the exact delay e^(-lambda tau) of (16), by D-subdivision: no eigenvalue solver, every branch "
                  "tau_k(omega) = (theta + 2 pi k)/omega, lobes included")
    return [
        Crossing("fstar_exact", ("alpha", "beta", "mu", "tau"), "gain", (alpha, beta, mu, tau),
                 (Output("fstar_exact", g_plus, "critical dimensionless gain: the smallest f > 0 at which a root "
                         "reaches the imaginary axis; +inf if none (tau = 0)"),
                  Output("omega_exact", omega_plus, "dimensionless frequency omega of the critical root i omega "
                         "(0 if none)")),
                 "(16)", "Upper edge of the stable gain interval [0, f*) under " + exact_text + ".",
                 {"parameter": "f", "upper": "fstar_exact"}, casadi_guess="omega_exact"),
        Crossing("kF_star_exact", design + ("M2", "k", "b", "T"), "gain", groups_of + (dimensional[tau],),
                 (Output("kF_star_exact", g_plus / d1_value, "critical force feedback factor: the smallest kF > 0 "
                         "at which a root reaches the imaginary axis; +inf if none (T = 0)", "V/N"),
                  Output("omega_star", omega_plus * rate, "angular frequency of the critical vibration (0 if none)",
                         "rad/s")),
                 "(16), (14)", "Critical force feedback factor k_F* = f*/d1 in dimensional variables under "
                 + exact_text + ".", {"parameter": "kF", "upper": "kF_star_exact"}, constraints=needs_d2,
                 casadi_guess="omega_star"),
        Crossing("tau_margin_exact", ("alpha", "beta", "mu", "f"), "delay", (alpha, beta, mu, f),
                 (Output("tau_margin", tau_margin, "delay margin: stable for 0 <= tau < tau_margin; +inf if stable "
                         "for every delay"),
                  Output("omega_margin", omega_margin, "dimensionless frequency of the root that crosses at "
                         "tau_margin (0 if none)")),
                 "(16)", "Delay margin at the gain f under " + exact_text + ".",
                 {"parameter": "tau", "upper": "tau_margin"}, casadi_guess="omega_margin"),
        Crossing("T_margin_exact", design + ("M2", "k", "b", "kF"), "delay", groups_of + (dimensional[f],),
                 (Output("T_margin", tau_margin / rate, "delay margin: stable for 0 <= T < T_margin; +inf if stable "
                         "for every delay", "s"),
                  Output("omega_margin", omega_margin * rate, "angular frequency of the root that crosses at "
                         "T_margin (0 if none)", "rad/s")),
                 "(16), (14)", "Delay margin at the force feedback factor kF in dimensional variables under "
                 + exact_text + ".", {"parameter": "T", "upper": "T_margin"}, constraints=needs_d2,
                 casadi_guess="omega_margin"),
    ]
