"""The declarations of the generated functions: the dimensionless groups, the zero-order
hold, both maps, the characteristic polynomial with its Schur–Cohn verdict, the closed
act-and-wait boundaries and the force error; and the bisection search on the verdict."""
from __future__ import annotations

import sympy as sp

from ...symbolic.declarations import Accuracy, Constraint, Function, Output, Search
from .accuracy import CHARPOLY_RTOL, CUBIC, EXPONENT, POWER_RTOL, TUNED_BOUND, TUNED_RANGES, TUNED_RTOL, accuracy
from .parameters import MODEL
from .steps import Steps


def functions(r: Steps) -> list[Function]:
    """The generated functions of (4)-(19), in the order of the manifest."""
    alpha, zeta, K, R = MODEL.symbols("alpha", "zeta", "K", "R")
    dimensionless, a_sym, b_sym, fe12, friction_c = r.dimensionless, r.zoh.a_sym, r.zoh.b_sym, r.fe12, r.friction_c
    psi_sym, m_sym, monodromy, charpoly, stable = r.mp.psi_sym, r.mp.m_sym, r.mp.monodromy, r.mp.charpoly, r.mp.stable
    defs_ab, defs_m, cubic_steps, quad_steps = r.mp.defs_ab, r.mp.defs_m, r.mp.cubic_steps, r.mp.quad_steps
    continuous, boundary_symbolic, closed_edge = r.mp.continuous, r.bd.gains, r.bd.closed_edge
    domain_k = {"K": "positive_integer", "R": "positive_integer"}
    structure = (Constraint(sp.Or(continuous, K >= R + 1),
                            "K = 1 with R = 1 (continuous controller) or K >= R + 1 (act-and-wait)"),)
    act_only = (Constraint(K >= R + 1, "K >= R + 1"),)
    inputs5 = ("alpha", "zeta", "P", "K", "R")
    return [
        Function("dimensionless", ("mb", "k", "b", "dt"),
                 (Output("alpha", dimensionless[alpha], "frequency ratio f_n dt"),
                  Output("zeta", dimensionless[zeta], "damping ratio")),
                 "(15)-(16)", "Dimensionless parameters of (17) from the physical ones.",
                 accuracy=accuracy(("mb", "k", "b", "dt"))),
        Function("zoh", ("alpha", "zeta"),
                 (Output("A", a_sym, "A = e^Ahat"), Output("B", b_sym, "B = integral of e^(Ahat s) ds Bhat")),
                 "(19)", "Exact zero-order-hold matrices of (18) over one sampling period, every damping case.",
                 definitions=defs_ab, accuracy=accuracy(("alpha", "zeta"))),
        Function("continuous_map", ("alpha", "zeta", "P"),
                 (Output("Psi", psi_sym, "Psi on z = (x, x', u(j-1))"),),
                 "(3)-(4), (19)", "Map of the continuous controller over one sampling period (R = 1).",
                 definitions=defs_ab, accuracy=accuracy(("alpha", "zeta", "P"))),
        Function("act_and_wait_map", inputs5,
                 (Output("M", m_sym, "M = A^K + A^(K-R-1) B D"),),
                 "(9), (19)", "Matrix M of the act-and-wait map over one period of K steps; its eigenvalues "
                 "are the nonzero multipliers of Phi (8).", domains=domain_k, constraints=act_only,
                 definitions=defs_m, accuracy=accuracy(inputs5, rtol=POWER_RTOL)),
        Function("monodromy", inputs5,
                 (Output("Phi", monodromy, "Psi for K = 1; diag(M, 0) for K >= R + 1"),),
                 "(4), (9)", "A 3x3 matrix with the critical multipliers of the controller: Psi (K = 1, R = 1, "
                 "one step) or M padded with a zero multiplier (K >= R + 1, one period of K steps).",
                 domains=domain_k, constraints=structure, definitions=defs_ab + defs_m, accuracy=accuracy(inputs5)),
        Function("charpoly", inputs5,
                 tuple(Output(f"a{i}", c, f"coefficient of mu^{3 - i}") for i, c in enumerate(charpoly)),
                 "(4), (9)", "Characteristic polynomial a0 mu^3 + ... + a3 of Psi (K = 1) or of M "
                 "(K >= R + 1, then a0 = 0 and a1 = 1).", domains=domain_k, constraints=structure,
                 definitions=defs_ab + defs_m, accuracy=accuracy(inputs5, joint=True, rtol=CHARPOLY_RTOL)),
        Function("stable", inputs5,
                 (Output("stable", stable, "1 if every multiplier lies inside the unit circle, 0 if not"),),
                 "(4), (9)", "Normalized Schur–Cohn (Jury) verdict on the characteristic polynomial, each margin "
                 "with its error bound; no eigenvalue solver.",
                 domains=domain_k, constraints=structure, definitions=defs_ab + defs_m + cubic_steps + quad_steps,
                 accuracy=accuracy(inputs5, "the verdict is decided correctly or undecided", rtol=CHARPOLY_RTOL,
                                    bounds=(CUBIC,)),
                 verdict="stable", gain="P"),
        Function("boundary_gains", ("alpha", "zeta", "K", "R"),
                 tuple(Output(f"P_{name}", g, f"P where the {name} condition of M holds with equality; "
                              "+inf where its coefficient of P is 0")
                       for name, g in boundary_symbolic.items())
                 + (Output("P_crit", closed_edge, "smallest positive of them: the upper edge of the stable "
                                                  "interval from P = 0; +inf if none"),),
                 "(9)", "Act-and-wait critical gains in closed form: the Schur–Cohn conditions of M are affine "
                 "in P (fold: multiplier +1, flip: -1, hopf: det M = 1).",
                 domains=domain_k, constraints=act_only, definitions=defs_m,
                 accuracy=accuracy(("alpha", "zeta", "K", "R"), rtol=1e-8, beyond=1e4)),
        Function("tuned_gain", ("alpha", "zeta", "K", "R"),
                 (Output("P_opt", r.tn.gain, "the gain P of the smallest spectral radius of M over all real P: "
                         "the two multipliers coincide"),
                  Output("rho_opt", r.tn.radius, "the spectral radius of M at P_opt (the double multiplier's "
                         "modulus); stable at P_opt iff rho_opt < 1")),
                 "(9)", "Model act_and_wait, method eig (the act-and-wait map M of one period, K >= R + 1): the "
                 "proportional gain that minimizes the spectral radius of M (the fastest decay per period), in "
                 "closed form from the double-root condition of its characteristic polynomial (tr M and det M are "
                 "affine in P). Not for the continuous controller (K = 1).",
                 domains=domain_k, constraints=act_only, definitions=defs_m + r.tn.definitions,
                 accuracy=Accuracy(TUNED_RTOL, {n: TUNED_RANGES[n] for n in ("alpha", "zeta", "K", "R")},
                                   (EXPONENT, TUNED_BOUND), "checked against a brute-force scan of the spectral "
                                   "radius (tests/test_tuned_gain.py)", scale=1.0)),
        forcing(r, inputs5, domain_k, structure),
        Function("force_unit", ("k",),
                 (Output("F_unit", MODEL.parameter("k").symbol, "force of one unit of the contact force of "
                         "forcing: the stiffness k times 1 m", "N"),),
                 "(13)", "The force unit of the contact force and the desired force of forcing (states in m).",
                 accuracy=Accuracy(1e-15)),
        Function("force_error_ratio", ("P",),
                 (Output("ratio", fe12 / friction_c, "F_e^max / C = 1/(1 + P)"),),
                 "(12)", "Maximum steady-state force error relative to the Coulomb friction.",
                 domains={"P": "nonnegative"}, accuracy=Accuracy(1e-15)),
        Function("pencil", ("alpha", "zeta", "K", "R"),
                 (Output("D0", r.mp.pencil[0], "Phi0 - I: the monodromy at P = 0 less the identity, without "
                         "forming Phi0 (its entries near 1 at short periods: A^h - I = Ahat integral of "
                         "e^(Ahat s) ds)"),
                  Output("col", r.mp.pencil[1], "column c of Phi = Phi0 + P c r^T"),
                  Output("row", r.mp.pencil[2], "row r of Phi = Phi0 + P c r^T")),
                 "(4), (9)", "The monodromy as the pencil Phi0 + P c r^T, rank one in P (the gain enters through "
                 "u = P x alone): Psi (K = 1) or M padded with a zero multiplier (K >= R + 1).",
                 domains=domain_k, constraints=structure, definitions=defs_ab + defs_m + r.mp.defs_shift,
                 accuracy=accuracy(("alpha", "zeta", "K", "R"))),
    ]


def searches() -> list[Search]:
    """(4), (9), (12): the largest stable P by bisection on the Schur–Cohn verdict, then the
    edge solved on the unit circle inside the bracket from the pencil of the monodromy."""
    return [Search("max_stable_P", "stable", "P", 0.0, 1.0, "(4), (9), (12)",
                   "Maximum stable proportional gain: upper edge of the stable interval of P from 0, by "
                   "bracketing and bisection on the Schur–Cohn verdict, then solved on the unit circle inside the "
                   "bracket.", edge="pencil")]


def forcing(r: Steps, inputs5: tuple, domain_k: dict, structure: tuple) -> Function:
    """The desired force into the monodromy and the contact force out (13), (20), with the
    flows inside a sample (:mod:`.inputs`)."""
    io = r.io
    return Function(
        "forcing", inputs5,
        (Output("bF", io.b_f, "input of the monodromy over its period per unit of the desired position change "
                "w_F/k, the desired force held at every sample"),
         Output("bd", io.b_d, "input of the monodromy over its period per unit of a constant disturbance force "
                "on the mass d/k"),
         Output("cF", io.c_f, "contact force k x on the states, in units of k times the length unit"),
         Output("flow", io.flow, "flow of a waiting step on (x, x', u), time in samples (u held: D x of the "
                "period's start)"),
         Output("flow_act", io.flow_act, "flow of the acting step on (x, x', u)"),
         Output("g", io.g, "input of w_F/k in the flow of a waiting step"),
         Output("g_act", io.g_act, "input of w_F/k in the flow of the acting step"),
         Output("gd", io.g_d, "input of d/k in the flow of every step"),
         Output("entry", io.entry, "(x, x', u) at the start of a period from the state of the monodromy"),
         Output("exit", io.exit, "the state of the monodromy at the end of a period of K >= R + 1 samples from "
                "(x, x', u) there (K = 1: one sample, the held u(j-1) is not the flow's)"),
         Output("act", io.act, "the acting step of the period (0 for K = 1)")),
        "(13), (19), (20)", "Inputs, contact force and the flows inside the samples of the monodromy: "
        "z(K) = Phi z(0) + bF w_F/k + bd d/k, F = k cF z; inside step i of a period y' = flow y + g w_F/k "
        "+ gd d/k from y = entry z(0) (flow_act, g_act in step act).",
        domains=domain_k, constraints=structure, definitions=r.mp.defs_ab + r.mp.defs_m + io.defs,
        accuracy=accuracy(inputs5, rtol=POWER_RTOL))
