"""The printed formulas of section 2 and the values (16), as data only (compared once,
in ``two_dof_delay``)."""
from __future__ import annotations

from ...symbolic.declarations import Printed

PRINTED = (
    Printed("mass", "(1)", "mass matrix", "Matrix([[m, 0], [0, M]])", "mass"),
    Printed("stiffness", "(1)", "stiffness matrix", "Matrix([[k + ks, -ks], [-ks, ks]])", "stiffness"),
    Printed("equilibrium", "(4)", "equilibrium q10, q20", "[Fd/k, Fd*(1/k + 1/ks)]", "equilibrium"),
    Printed("at_rest", "(3)", "equilibrium equations, left side minus right side",
            "Matrix([[k + ks, -ks], [-ks, ks]])*Matrix([q10, q20]) - Matrix([0, Fd])", "at_rest"),
    Printed("open_loop", "(6)", "(1) in the deviations, left side minus right side",
            "Matrix([[m, 0], [0, M]])*Matrix([Derivative(x, t, 2), Derivative(y, t, 2)])"
            " + Matrix([[k + ks, -ks], [-ks, ks]])*Matrix([x, y]) - Matrix([0, Q - Fd])", "open_loop"),
    Printed("Fm_raw", "(8)", "measured force before (4) is substituted", "ks*(y_m + q20 - x_m - q10)", "Fm_raw"),
    Printed("Fm", "(9)", "measured force", "ks*(y_m - x_m) + Fd", "Fm"),
    Printed("B", "(11)", "feedback matrix B of (10)-(12)", "Matrix([[0, 0], [-ks, ks]])", "B"),
    Printed("Q_star", "(10)", "generalized force vector Q* with B of (11)",
            "(1 - P)*Matrix([[0, 0], [-ks, ks]])*Matrix([x_m, y_m])", "Q_star"),
    Printed("closed", "(12)", "closed-loop equation of motion, left side",
            "Matrix([[m, 0], [0, M]])*Matrix([Derivative(x, t, 2), Derivative(y, t, 2)])"
            " + Matrix([[k + ks, -ks], [-ks, ks]])*Matrix([x, y])"
            " + (P - 1)*Matrix([[0, 0], [-ks, ks]])*Matrix([x_m, y_m])",
            "closed"),
    Printed("R", "(13)", "modal feedback matrix R",
            "Matrix([[omega_n1**2/d1**2, -omega_n2**2/(d1*d2)], [-omega_n1**2/(d1*d2), omega_n2**2/d2**2]])",
            "R_modal"),
    Printed("omega_n1", "(16)", "omega_n1 in rad/s for (15)", "57.097", "value_omega_n1", digits=5),
    Printed("omega_n2", "(16)", "omega_n2 in rad/s for (15)", "553.841", "value_omega_n2", digits=6),
    Printed("d1", "(16)", "d1 for (15)", "1.0113", "value_d1", digits=5),
    Printed("d2", "(16)", "d2 for (15)", "6.7102", "value_d2", digits=5),
)
