"""Physics shared by the two signal-processing cases of the 2-DOF force control model.

R. R. Tóth, G. Stépán, "Erőszabályozás aktuátor dinamikájának figyelembevételével"
(Effects of actuator dynamics in force control). Equation numbers are the paper's.

Section 2: the energies of the workpiece (m, k), the force sensor (k_s) and the
actuator (M) give the equations of motion (1) by Lagrange's equations; the P control
(2) closes the loop; the equilibrium (3)–(4) and the deviation equations (5)–(12) keep
the measured states x_m, y_m apart, so that every signal-processing case shares (12);
the modal transformation (13)–(14) turns (12) into unit-mass modes with ω_n1, ω_n2,
d_1, d_2 and the rank-one feedback matrix R.

The leading underscore keeps this module out of the model registry
(:func:`derive.models.names` skips private modules): it is the one file of physics
that ``two_dof_delay`` (continuous delay, 3.2) and ``two_dof_sampled`` (sampling, 3.3)
import; each of those adds only how the measured states are formed.
"""
from __future__ import annotations

import functools
from dataclasses import dataclass

import sympy as sp

from ..domains import Range
from ..symbolic import mechanics
from ..symbolic.declarations import (
    Accuracy,
    Certificate,
    Formula,
    Function,
    Output,
    Parameter,
    Printed,
    parameter_symbol,
)

PAPER = "toth-stepan-actuator-dynamics-force-control.txt"

# (15): m = 5 kg, M = 100 kg, k = 500 kN/m, k_s = 1000 kN/m.
PHYSICAL = (
    Parameter("m", "modal mass of the workpiece", "kg", default=5.0, typical=(0.1, 1e3)),
    Parameter("M", "inertia of the actuator", "kg", default=100.0, typical=(0.1, 1e4)),
    Parameter("k", "modal stiffness of the workpiece", "N/m", default=5.0e5, typical=(1e2, 1e9)),
    Parameter("ks", "stiffness of the force sensor", "N/m", default=1.0e6, typical=(1e2, 1e9)),
)
GAIN = Parameter("P", "proportional control gain of (2)", domain="real")
# Accurate domain of the physical parameters: 1e-3 … 1e3 times their values in (15).
RANGES = {p.name: Range(1e-3 * p.default, 1e3 * p.default) for p in PHYSICAL}

PRINTED = (
    Printed("mass", "(1)", "mass matrix", "Matrix([[m, 0], [0, M]])", "mass"),
    Printed("stiffness", "(1)", "stiffness matrix", "Matrix([[k + ks, -ks], [-ks, ks]])", "stiffness"),
    Printed("equilibrium", "(4)", "equilibrium q10, q20", "[Fd/k, Fd*(1/k + 1/ks)]", "equilibrium"),
    Printed("Fm", "(9)", "measured force", "ks*(y_m - x_m) + Fd", "Fm"),
    Printed("B", "(11)", "feedback matrix B of (10)-(12)", "Matrix([[0, 0], [-ks, ks]])", "B"),
    Printed("R", "(13)", "modal feedback matrix R",
            "Matrix([[omega_n1**2/d1**2, -omega_n2**2/(d1*d2)], [-omega_n1**2/(d1*d2), omega_n2**2/d2**2]])",
            "R_modal"),
    Printed("omega_n1", "(16)", "omega_n1 in rad/s for (15)", "57.097", "value_omega_n1", digits=5),
    Printed("omega_n2", "(16)", "omega_n2 in rad/s for (15)", "553.841", "value_omega_n2", digits=6),
    Printed("d1", "(16)", "d1 for (15)", "1.0113", "value_d1", digits=5),
    Printed("d2", "(16)", "d2 for (15)", "6.7102", "value_d2", digits=5),
)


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

    def modal_values(self, expr):
        """``expr`` (in ω_n1, ω_n2, d_1, d_2 and the parameters) in m, M, k, k_s only."""
        return expr.subs(self.modal) if hasattr(expr, "subs") else expr


@functools.cache
def physics() -> Physics:
    """Derive (1)–(16) from the energies and the control law (2)."""
    m, M, k, ks = (p.symbol for p in PHYSICAL)
    P = GAIN.symbol
    Fd = parameter_symbol("Fd")
    t = mechanics.TIME
    q1, q2, x, y, x_m, y_m = mechanics.coordinates("q1 q2 x y x_m y_m")
    Q = sp.Symbol("Q", real=True)

    # (1): workpiece mass m on spring k, sensor spring k_s between workpiece and actuator M;
    # the actuator force Q acts on q2.
    kinetic = sp.Rational(1, 2) * (m * q1.diff(t)**2 + M * q2.diff(t)**2)
    potential = sp.Rational(1, 2) * (k * q1**2 + ks * (q2 - q1)**2)
    dq1, dq2 = sp.symbols("delta_q1 delta_q2")
    forces = mechanics.generalized_forces(Q * dq2, [dq1, dq2])
    eom = mechanics.lagrange_equations(kinetic, [q1, q2], potential, forces=forces)
    accelerations = [q1.diff(t, 2), q2.diff(t, 2)]
    mass = mechanics.coefficient_matrix(eom, accelerations)
    stiffness = mechanics.coefficient_matrix(eom, [q1, q2])

    # (2), (8): the sensor force k_s (q2 − q1) as measured, Q = −P (F_m − F_d) + F_m.
    def sensor(a, b):
        return ks * (b - a)

    control = lambda fm: -P * (fm - Fd) + fm  # noqa: E731
    closed = [e.subs(Q, control(sensor(q1, q2))) for e in eom]

    # (3)–(4): the equilibrium with measured = actual states.
    q10, q20 = sp.symbols("q10 q20")
    equilibrium = mechanics.stationary_motion(closed, {q1: q10 + 0 * t, q2: q20 + 0 * t}, [q10, q20])
    q0 = {q1: equilibrium[q10], q2: equilibrium[q20]}

    # (5)–(12): deviations x, y and the measured deviations x_m, y_m kept apart.
    fm = sensor(q0[q1] + x_m, q0[q2] + y_m)
    deviation = [sp.expand(e.subs(Q, control(fm)).subs({q1: q0[q1] + x, q2: q0[q2] + y}).doit()) for e in eom]
    feedback_pm1 = mechanics.coefficient_matrix(deviation, [x_m, y_m])
    feedback = (feedback_pm1 / (P - 1)).applyfunc(sp.cancel)
    rest = sp.Matrix(deviation) - mass * sp.Matrix([x.diff(t, 2), y.diff(t, 2)]) \
        - stiffness.subs(q0) * sp.Matrix([x, y]) - feedback_pm1 * sp.Matrix([x_m, y_m])
    rest = rest.applyfunc(sp.expand)

    # (13)–(14): modes of det(K − ω² M) = 0, mass-normalized, workpiece component > 0.
    w = sp.Symbol("w", positive=True)
    char = sp.Poly(sp.expand((stiffness - w * mass).det()), w)
    a2, a1, a0 = char.all_coeffs()
    disc = sp.expand(a1**2 - 4 * a2 * a0)
    sum_of_squares = (M * (k + ks) - m * ks)**2 + 4 * m * M * ks**2
    # The lower root in the form without cancellation: w1 = 2 a0 / (−a1 + √disc).
    w_roots = (2 * a0 / (-a1 + sp.sqrt(disc)), (-a1 + sp.sqrt(disc)) / (2 * a2))
    between = sp.expand(char.as_expr().subs(w, (k + ks) / m))
    # Row 2 of (K − ω² M) φ = 0 with φ = (a, 1): a = 1 − M ω²/k_s; orientation σ = sign(a).
    # The identities are proven on symbols W1, W2 that are roots of det(K − w M):
    # symmetric expressions by Vieta's formulas, one-root expressions modulo the polynomial.
    roots = sp.symbols("W1 W2", positive=True)
    orientation = (1, -1)
    shape_a = [1 - M * wi / ks for wi in roots]
    d_sym = [sp.sqrt(1 + m * a**2 / M) for a in shape_a]
    modes_sym = sp.Matrix.hstack(*[sigma * sp.Matrix([a, 1]) / (sp.sqrt(M) * di)
                                   for a, di, sigma in zip(shape_a, d_sym, orientation)])

    def vanishes(expr) -> bool:
        """``expr`` = 0 for W1, W2 the two roots of det(K − w M)."""
        num = sp.expand(sp.fraction(sp.cancel(sp.together(expr)))[0])
        present = [r for r in roots if num.has(r)]
        if len(present) == 1:
            r = present[0]
            return sp.rem(sp.Poly(num, r), sp.Poly(char.as_expr().subs(w, r), r)).is_zero
        sym, rest, (e1, e2) = sp.polys.polyfuncs.symmetrize(num, *roots, formal=True)
        return rest == 0 and sp.expand(sym.subs({e1[0]: -a1 / a2, e2[0]: a0 / a2}) * a2**4) == 0

    gram = modes_sym.T * mass * modes_sym - sp.eye(2)
    spectral = modes_sym.T * stiffness * modes_sym - sp.diag(*roots)
    unit_modes = all(vanishes(e) for e in list(gram) + list(spectral))
    r_sym = modes_sym.T * feedback * modes_sym

    om1, om2, d1, d2 = (parameter_symbol(n) for n in ("omega_n1", "omega_n2", "d1", "d2"))
    # R_ij = σ_i σ_j k_s (1 − a_j) / (M d_i d_j) and k_s (1 − a_j) = M ω_j²:
    r_modal = sp.Matrix(2, 2, lambda i, j: orientation[i] * orientation[j] * (om1, om2)[j]**2
                        / ((d1, d2)[i] * (d1, d2)[j]))
    to_roots = {om1: sp.sqrt(roots[0]), om2: sp.sqrt(roots[1]), d1: d_sym[0], d2: d_sym[1]}
    r_exact = all(sp.cancel(e) == 0 for e in r_sym - r_modal.subs(to_roots))
    d_sum_ok = vanishes(1 / d_sym[0]**2 + 1 / d_sym[1]**2 - 1)
    explicit = dict(zip(roots, w_roots))
    d = [di.subs(explicit) for di in d_sym]
    modes = modes_sym.subs(explicit)
    r_physical = r_sym.subs(explicit)
    modal = {om1: sp.sqrt(w_roots[0]), om2: sp.sqrt(w_roots[1]), d1: d[0], d2: d[1]}

    values = {s: p.default for s, p in zip((m, M, k, ks), PHYSICAL)}
    values = {s: sp.nsimplify(v) for s, v in values.items()}
    formulas = [
        Formula("eom", "(1)", "Equations of motion from Lagrange's equations", sp.Matrix(eom)),
        Formula("mass", "(1)", "Mass matrix", mass),
        Formula("stiffness", "(1)", "Stiffness matrix", stiffness),
        Formula("equilibrium", "(3)-(4)", "Equilibrium q10, q20 of the closed loop (F_m = F_d)",
                [equilibrium[q10], equilibrium[q20]]),
        Formula("Fm", "(9)", "Measured force in the deviations x_m, y_m", sp.expand(fm)),
        Formula("B", "(10)-(12)", "Feedback matrix B: M x'' + K x + (P - 1) B x_m = 0", feedback),
        Formula("omega_sq", "(13)", "Natural frequencies squared, roots of det(K - w M) = 0",
                [sp.simplify(wr) for wr in w_roots]),
        Formula("d", "(13)", "d_i = 1/(sqrt(M) |Phi_2i|) of the mass-normalized modes", d),
        Formula("R_modal", "(13)", "R = Phi^T B Phi in the modal parameters", r_modal),
    ]
    for key, expr in (("omega_n1", modal[om1]), ("omega_n2", modal[om2]), ("d1", d[0]), ("d2", d[1])):
        formulas.append(Formula(f"value_{key}", "(16)", f"{key} for (15)", expr.subs(values)))
    certificates = [
        Certificate("(10)-(12)", "the measured states enter (12) only through (P - 1) B",
                    rest == sp.zeros(2, 1) and all(sp.cancel(e / (P - 1)).free_symbols.isdisjoint({P})
                                                    for e in feedback_pm1 if e != 0),
                    "deviation equations minus M x'' + K x + (P - 1) B x_m expand to zero"),
        Certificate("(13)", "two distinct natural frequencies: the discriminant is a sum of squares",
                    sp.expand(disc - sum_of_squares) == 0, f"discriminant = {sum_of_squares}"),
        Certificate("(13)", "w1 < (k + ks)/m < w2, so the actuator components of the modes oriented "
                    "with workpiece component > 0 have signs +, -", sp.simplify(between + ks**2) == 0,
                    f"det(K - w M) at w = (k + ks)/m is {between}"),
        Certificate("(13)-(14)", "Phi^T M Phi = I and Phi^T K Phi = diag(w1, w2)", unit_modes,
                    "entries reduced with Vieta's formulas (symmetric) or modulo det(K - w M) (one root)"),
        Certificate("(13)", "Phi^T B Phi equals R of (13) in terms of omega_n1, omega_n2, d1, d2", r_exact,
                    "k_s (1 - a_j) = M omega_nj^2 by the choice a_j = 1 - M omega_nj^2/k_s; cancelled entry by entry"),
        Certificate("(13)", "R has rank one: det R = 0", sp.simplify(r_modal.det()) == 0,
                    "det of R in the modal parameters"),
        Certificate("(13)", "1/d1^2 + 1/d2^2 = 1 (M Phi Phi^T = M M^-1, actuator entry)", d_sum_ok,
                    "reduced with Vieta's formulas"),
    ]
    symbols = {"m": m, "M": M, "k": k, "ks": ks, "P": P, "Fd": Fd, "omega_n1": om1, "omega_n2": om2,
               "d1": d1, "d2": d2, "x_m": x_m, "y_m": y_m}
    return Physics(symbols, mass, stiffness, feedback, w_roots, tuple(d), modes, r_modal, r_physical,
                   formulas, certificates, modal)


def modal_function(ph: Physics) -> Function:
    """Generated evaluator of the modal parameters (13) from the physical ones (15)."""
    s = ph.symbols
    return Function("modal_parameters", ("m", "M", "k", "ks"),
                    (Output("omega_n1", ph.modal[s["omega_n1"]], "lower natural angular frequency", "rad/s"),
                     Output("omega_n2", ph.modal[s["omega_n2"]], "higher natural angular frequency", "rad/s"),
                     Output("d1", ph.d[0], "modal parameter d1 of (13)"),
                     Output("d2", ph.d[1], "modal parameter d2 of (13)"),
                     Output("R", ph.modal_values(ph.r_modal), "modal feedback matrix R of (13)-(14)", "1/s^2")),
                    "(13)-(16)", "Natural angular frequencies, d1, d2 and R of the modal form (13)-(14).",
                    accuracy=Accuracy(1e-12, RANGES))


def notation(ph: Physics) -> dict:
    """Symbols of the paper for the printed formulas."""
    return dict(ph.symbols)


def modal_state_matrices(ph: Physics):
    """(14) as x' = A0 x + A1 x_m on the states (ξ, η, ξ', η'): A0 and A1 in the modal symbols."""
    s = ph.symbols
    omega = sp.diag(s["omega_n1"]**2, s["omega_n2"]**2)
    a0 = sp.BlockMatrix([[sp.zeros(2), sp.eye(2)], [-omega, sp.zeros(2)]]).as_explicit()
    a1 = sp.BlockMatrix([[sp.zeros(2), sp.zeros(2)], [-(s["P"] - 1) * ph.r_modal, sp.zeros(2)]]).as_explicit()
    return sp.Matrix(a0), sp.Matrix(a1)
