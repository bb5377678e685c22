"""What section 2 derives, composed once per process: the loop (1)–(12), the modal form
(13)–(14), the values (16), and the formulas and certificates both cases share."""
from __future__ import annotations

import functools
from dataclasses import dataclass

import sympy as sp

from ...symbolic import zero
from ...symbolic.declarations import Certificate, Formula
from .modes import Modes, modal_form
from .parameters import GAIN, PHYSICAL
from .physics import Loop, loop, loop_inputs


@dataclass(frozen=True)
class Physics:
    """What section 2 derives, in the symbols of :data:`PHYSICAL`."""

    symbols: dict            # name -> sympy symbol (parameters, modal symbols, F_d)
    mass: sp.Matrix          # M of (7)
    stiffness: sp.Matrix     # K of (7)
    feedback: sp.Matrix      # B of (11), (12)
    omega_sq: tuple          # ω_n1², ω_n2² in m, M, k, k_s
    d: tuple                 # d_1, d_2 in m, M, k, k_s
    modes: sp.Matrix         # Φ, mass-normalized, columns oriented with workpiece component > 0
    r_modal: sp.Matrix       # R of (13) in ω_n1, ω_n2, d_1, d_2
    r_physical: sp.Matrix    # R = Φᵀ B Φ in m, M, k, k_s
    formulas: list
    certificates: list
    modal: dict              # modal symbol -> expression in m, M, k, k_s
    inputs: sp.Matrix        # Φᵀ f: modal forces of a unit change of F_d (column 0), a unit disturbance (1)
    contact: sp.Matrix       # the sensor force k_s (q2 − q1) as a row on the modal positions (ξ, η)
    # (both in the modal symbols; modal_values gives them in m, M, k, k_s)

    def modal_values(self, expr):
        """``expr`` (in ω_n1, ω_n2, d_1, d_2 and the parameters) in m, M, k, k_s only. The modal
        symbols replaced all at once (xreplace: their values are free of them; the same
        expressions as subs, without its rebuild per symbol)."""
        return expr.xreplace(self.modal) if hasattr(expr, "xreplace") else expr


def formulas(lp: Loop, md: Modes) -> list[Formula]:
    """The formulas of (1)-(16)."""
    m, M, k, ks = (p.symbol for p in PHYSICAL)
    eom, mass, stiffness, fm, feedback = lp.eom, lp.mass, lp.stiffness, lp.fm, lp.feedback
    w_roots, d, r_modal, modal = md.w_roots, md.d, md.r_modal, md.modal
    om1, om2, _, _ = md.modal_symbols
    values = {s: p.default for s, p in zip((m, M, k, ks), PHYSICAL)}
    values = {s: sp.nsimplify(v) for s, v in values.items()}
    formulas = [
        Formula("eom", "(1)", "Equations of motion from Lagrange's equations", sp.Matrix(eom)),
        Formula("mass", "(1)", "Mass matrix", mass),
        Formula("stiffness", "(1)", "Stiffness matrix", stiffness),
        Formula("equilibrium", "(3)-(4)", "Equilibrium q10, q20 of the closed loop (F_m = F_d)",
                lp.equilibrium),
        Formula("at_rest", "(3)", "(1) at rest with the actuator force (2) at the equilibrium: K q0 - (0, Q0)",
                lp.at_rest),
        Formula("open_loop", "(6)", "(1) in the deviations x, y: M x'' + K x - (0, Q - F_d)", lp.open_loop),
        Formula("Fm_raw", "(8)", "Measured force at q10 + x_m, q20 + y_m, before (4) is substituted", lp.fm_raw),
        Formula("Fm", "(9)", "Measured force in the deviations x_m, y_m", sp.expand(fm)),
        Formula("Q_star", "(10)", "Right side Q* of (6) with Q = (2) and F_m = (9)", lp.q_star),
        Formula("B", "(10)-(12)", "Feedback matrix B: M x'' + K x + (P - 1) B x_m = 0", feedback),
        Formula("closed", "(12)", "Deviation equations of the closed loop, left side", lp.closed),
        Formula("omega_sq", "(13)", "Natural frequencies squared, roots of det(K - w M) = 0",
                list(w_roots)),  # the forms of modes.modal_form (the lower without cancellation)
        Formula("d", "(13)", "d_i = 1/(sqrt(M) |Phi_2i|) of the mass-normalized modes", d),
        Formula("R_modal", "(13)", "R = Phi^T B Phi in the modal parameters", r_modal),
    ]
    for key, expr in (("omega_n1", modal[om1]), ("omega_n2", modal[om2]), ("d1", d[0]), ("d2", d[1])):
        # The values all at once (xreplace: the same numbers as subs, without its rebuild per symbol).
        formulas.append(Formula(f"value_{key}", "(16)", f"{key} for (15)", expr.xreplace(values)))
    return formulas


def certificates(lp: Loop, md: Modes) -> list[Certificate]:
    """The certificates of (10)-(14)."""
    ks, P = PHYSICAL[3].symbol, GAIN.symbol
    rest, feedback_pm1 = lp.rest, lp.feedback_pm1
    disc, sum_of_squares, between, unit_modes = md.disc, md.sum_of_squares, md.between, md.unit_modes
    r_exact, r_modal, d_sum_ok = md.r_exact, md.r_modal, md.d_sum_ok
    return [
        Certificate("(10)-(12)", "the measured states enter (12) only through (P - 1) B",
                    rest == sp.zeros(2, 1) and all(sp.cancel(e / (P - 1)).free_symbols.isdisjoint({P})
                                                    for e in feedback_pm1 if e != 0),
                    "deviation equations minus M x'' + K x + (P - 1) B x_m expand to zero"),
        Certificate("(13)", "two distinct natural frequencies: the discriminant is a sum of squares",
                    sp.expand(disc - sum_of_squares) == 0, f"discriminant = {sum_of_squares}"),
        Certificate("(13)", "w1 < (k + ks)/m < w2, so the actuator components of the modes oriented "
                    "with workpiece component > 0 have signs +, -", zero.is_zero(between + ks**2),
                    f"det(K - w M) at w = (k + ks)/m is {between}"),
        Certificate("(13)-(14)", "Phi^T M Phi = I and Phi^T K Phi = diag(w1, w2)", unit_modes,
                    "entries reduced with Vieta's formulas (symmetric) or modulo det(K - w M) (one root)"),
        Certificate("(13)", "Phi^T B Phi equals R of (13) in terms of omega_n1, omega_n2, d1, d2", r_exact,
                    "k_s (1 - a_j) = M omega_nj^2 by the choice a_j = 1 - M omega_nj^2/k_s; cancelled entry by entry"),
        Certificate("(13)", "R has rank one: det R = 0", zero.is_zero(r_modal.det()),
                    "det of R in the modal parameters"),
        Certificate("(13)", "1/d1^2 + 1/d2^2 = 1 (M Phi Phi^T = M M^-1, actuator entry)", d_sum_ok,
                    "reduced with Vieta's formulas"),
    ]


@functools.cache
def physics() -> Physics:
    """Derive (1)–(16) from the energies and the control law (2)."""
    m, M, k, ks = (p.symbol for p in PHYSICAL)
    P = GAIN.symbol
    lp = loop()
    md = modal_form(lp)
    shown = formulas(lp, md)
    proven = certificates(lp, md)
    (x_m, y_m), (om1, om2, d1, d2) = lp.measured, md.modal_symbols
    symbols = {"m": m, "M": M, "k": k, "ks": ks, "P": P, "Fd": lp.Fd, "omega_n1": om1, "omega_n2": om2,
               "d1": d1, "d2": d2, "x_m": x_m, "y_m": y_m, **lp.names}
    forces, contact = loop_inputs(lp)
    return Physics(symbols, lp.mass, lp.stiffness, lp.feedback, md.w_roots, tuple(md.d), md.modes, md.r_modal,
                   md.r_physical, shown, proven, md.modal, (md.modes_modal.T * forces).applyfunc(sp.cancel),
                   (contact * md.modes_modal).applyfunc(sp.cancel))
