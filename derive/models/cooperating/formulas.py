"""The derived formulas that REPORT.md shows and the printed formulas are compared with,
and the notation in which the printed formulas are read."""
from __future__ import annotations

import sympy as sp

from ...symbolic import charpoly, mechanics
from ...symbolic.declarations import Formula
from .parameters import MODEL
from .printed import TABLE
from .steps import Steps

D_SYMBOLS = sp.symbols("D D0", real=True)
"""D of (20) and D0 of (23) as symbols, for the printed forms of S*."""


def formulas(r: Steps) -> list[Formula]:
    """Every derived formula of the paper, (6) to (23) and 3.2, in the paper's order."""
    d_sym, d0_sym = D_SYMBOLS
    alpha, rho, J = MODEL.symbols("alpha", "rho", "J")
    return [
        Formula("eom", "(6)", "Equations of motion from Lagrange's equations (1) with (3)-(5)", sp.Matrix(r.ph.eom)),
        Formula("forces", "2.2", "Forces of the sensors on the load", r.ph.forces),
        Formula("laws", "(10)", "Right-hand sides of the control laws U_i + T_i U_i' = law_i (first-order model (9))",
                r.ph.laws),
        Formula("stationary", "2.2", "Stationary voltages U_1, U_2 for F_1 = -F_2 = F_p", list(r.st.voltages)),
        Formula("xp_relation", "2.2", "Programmed positions for which F_1 = -F_2 = F_p is stationary: x_p2 - x_p1",
                r.st.relation),
        Formula("xp_relation_equal", "3.2", "The same for equal manipulators (l = l1 = l2)", r.eq.xp_relation),
        Formula("deviation", "(11)-(12)", "Characteristic matrix of the deviation system (first-order model)",
                r.dev.k_lag),
        Formula("deviation_exact", "(7), (11)", "Characteristic matrix with the exact delay U_i(t) = law_i(t - T_i)",
                r.dev.k_exact),
        Formula("M13", "(13)", "Mass matrix M", r.ly.M),
        Formula("KV13", "(13)", "Damping matrix K_V", r.ly.KV),
        Formula("Kp13", "(13)", "Stiffness matrix K_p", r.ly.Kp),
        Formula("symmetric", "(14)-(15)", "Characteristic matrix of equal manipulators", r.eq.k14),
        Formula("groups", "(16)-(17)", "Dimensionless groups read off the scaled equations (16)",
                [sp.Eq(g, e) for g, e in r.sc.groups.items()]),
        *(Formula(f"group_{g.name}", "(17)", f"{g.name} (once per printed form)",
                  [r.sc.groups[g]] * (2 if g.name in ("alpha", "f", "v", "s") else 1)) for g in r.sc.groups),
        Formula("K17", "(17)", "Characteristic matrix of the dimensionless system (17)", r.sc.k17),
        Formula("K17_exact", "(7), (17)", "The same with the exact delay", r.sc.k17_exact),
        Formula("blocks", "(18)", "Blocks in the coordinates (" + ", ".join(r.fa.blocks.symmetric) + ") and ("
                + ", ".join(r.fa.blocks.antisymmetric) + ")", [r.fa.blocks.plus, r.fa.blocks.minus]),
        Formula("F3", "(18)", "F3 (antisymmetric block), highest power first", r.fa.f3c),
        Formula("F5", "(18)", "F5 (symmetric block), highest power first", r.fa.f5c),
        Formula("minors_F3", "(19)", "Hurwitz minors of F3", r.fa.minors3),
        Formula("quadratic", "(19)-(20)", "Delta4 of F5 at beta = 0 over its content " + sp.sstr(r.lg.content)
                + ": q2 s^2 + q1 s + q0 > 0", list(r.lg.q)),
        Formula("Sstar", "(20)", "S* = (B - sqrt(D))/2, B = -q1/q2: the smaller root",
                (r.lg.big_b - sp.sqrt(d_sym)) / 2),
        Formula("D", "(20)", "D = B^2 - 4 q0/q2", r.lg.disc),
        Formula("small_tau", "(21)", "S* for tau -> 0 at fixed f > 0 (SymPy series to O(1))", r.sd.small_tau),
        Formula("small_tau_f0", "(21)", "S* for tau -> 0 at f = 0 (SymPy series to O(1))", r.sd.small_tau_f0),
        Formula("small_T", "(21)", "Dimensional form of the small-tau bound", r.sd.small_T),
        Formula("large_kV", "(22)", "(21) without the motor damping (limit C2 -> 0)", r.sd.large_kV),
        Formula("Sstar_kF0", "(23)", "S* at f = 0 with D0 = D(f = 0)/alpha^2", (r.nf.b0 - alpha * sp.sqrt(d0_sym)) / 2),
        Formula("D_kF0", "(23)", "D0 = D(f = 0)/alpha^2", r.nf.d23),
        Formula("kp_star", "(20), (16)", "Critical position gain k_p* = S* rho k/C1 (beta = 0)", r.cg.kp_star),
        Formula("asymptote", "3.2", "lim_{T -> oo} k_p* (kF -> 0), by SymPy", r.cg.asymptote),
        Formula("limit_M0_oo", "3.2", "lim_{M0 -> oo} k_p* (kF -> 0), by SymPy", r.cg.limit_heavy),
        Formula("limit_M0_0", "3.2", "lim_{M0 -> 0} k_p* (kF -> 0), by SymPy", r.cg.limit_light),
        Formula("table_J", "3.2", "J for which the derived asymptote equals the reported level 3.94e5 V/m",
                r.cg.j_implied),
        Formula("table_M", "3.2", "Reduced mass J/rho^2 with J as printed and as read [kg]",
                [(J / rho**2).subs(r.cg.data | {J: sp.Rational(TABLE["J"])}), (J / rho**2).subs(r.cg.data)]),
        Formula("kp_min", "3.2", "Infimum of k_p*(T) (kF -> 0) at the table's data (J read as 6.96e-6) [V/m]",
                r.cg.kp_min),
        Formula("T_min", "3.2", "Delay of that infimum [s] (oo: no interior critical point)", r.cg.t_min),
        Formula("dde", "(7), (17)", "Exact delay system x' = A0 x + A1 x(t - tau) on (" + ", ".join(r.ss.exact.states)
                + ")", [r.ss.a0, r.ss.a1]),
        *(Formula(f"dsub_form_{key}", "(7), (18)", f"Exact {key} factor D(lambda) + e^(-lambda tau) (R(lambda) "
                  "+ s N(lambda)): D, R, N", [form.D, form.R, form.N]) for key, form in r.ex.forms.items()),
    ]


def notation(r: Steps) -> dict:
    """The symbols of the paper by name, for parsing the printed formulas."""
    x, x1, x2, U1, U2 = r.ph.signals
    (l1, l2), (xp1, xp2) = r.ph.lengths, r.ph.xp
    C1, C2, rho, J = MODEL.symbols("C1", "C2", "rho", "J")
    d_sym, d0_sym = D_SYMBOLS
    notation = {p.name: p.symbol for p in MODEL.parameters}
    notation.update({"lam": charpoly.LAMBDA, "t": mechanics.TIME, "Derivative": sp.Derivative, "x": x, "x1": x1,
                     "x2": x2, "U1": U1, "U2": U2, "l1": l1, "l2": l2, "l": l1, "Fp": r.ph.Fp, "xp1": xp1,
                     "xp2": xp2, "M": J / rho**2, "d1": C1 / rho, "d2": C2 / rho**2, "D": d_sym, "D0": d0_sym})
    return notation
