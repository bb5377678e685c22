"""The paper's printed formulas of sections 2 and 3.2, as data only, each with the key of
the derived formula it is compared with."""
from __future__ import annotations

from ...symbolic.declarations import Numbered, Printed
from .. import _two_dof as two_dof

PRINTED = two_dof.PRINTED + (
    Printed("charfun", "(18)", "characteristic function on the imaginary axis",
            "det(-eye(2)*omega**2 + Omega + (P - 1)*R*exp(-I*omega*tau))", "charfun_modal"),
    Printed("tau_n", "(19)", "D-subdivision delays", "n*pi/omega", "tau_n"),
    Printed("P_n", "(20)", "D-subdivision gains P(omega) - 1, as printed (with a1, a2)",
            "(-1)**n*(-omega**4 + (omega_n1**2 + omega_n2**2)*omega**2 - omega_n1**2*omega_n2**2)"
            "/(omega_n1**2*omega_n2**2/a1**2 + omega_n1**2*omega_n2**2/a2**2 - omega**2*omega_n1**2/a1**2"
            " - omega**2*omega_n2**2/a2**2)", "P_n_modal",
            note="a1, a2 are not defined in the paper; read as d1, d2 of (13) the formula matches (next entry)"),
    Printed("P_n_d", "(20)", "D-subdivision gains P(omega) - 1, with a1, a2 read as d1, d2",
            "(-1)**n*(-omega**4 + (omega_n1**2 + omega_n2**2)*omega**2 - omega_n1**2*omega_n2**2)"
            "/(omega_n1**2*omega_n2**2/d1**2 + omega_n1**2*omega_n2**2/d2**2 - omega**2*omega_n1**2/d1**2"
            " - omega**2*omega_n2**2/d2**2)", "P_n_modal"),
    Printed("asymptote", "(20)", "asymptote of P(omega): omega^2", "k/m", "asymptote"),
    Printed("static", "3.2", "static boundary P = 0 (root lambda = 0)", "0", "static"),
    Printed("no_delay", "(17)", "tau = 0: the condition P > 0 (quantity that must be positive)", "P", "no_delay",
            note="derived: for P > 0 the roots are on the imaginary axis (marginal stability, no decay), "
                 "for P < 0 one lambda^2 is positive"),
    Printed("band_rule", "3.2", "band rule: sign of Re d lambda/dP at lambda = i omega_ni, P = 1 "
            "(bands bounded by n pi/omega_n1, n pi/omega_n2; stable side P < 1 after an even number of "
            "n pi/omega_n1, P > 1 after an odd number)",
            "[sign(sin(omega_n1*tau)), sign(sin(omega_n2*tau))]", "band_rule",
            note="the prose rule of 3.2 written as the signs that decide it; REPORT table 'bands' checks it "
                 "band by band against the exact stability test"),
)

NUMBERED = (
    Numbered("(2)", "definition", "the control force Q = -P (F_m - F_d) + F_m: model input"),
    Numbered("(5)", "definition", "the deviations x, y from the equilibrium"),
    Numbered("(7)", "definition", "(6) in matrix notation: the names M, K, Q* (M and K compared in (1))"),
    Numbered("(14)", "definition", "(13) in matrix notation"),
    Numbered("(15)", "definition", "the parameter values: data (the values (16) derived from them are compared)"),
    Numbered("(21)-(26)", "elsewhere", "sampling with zero-order hold: compared in the report of two_dof_sampled"),
)
