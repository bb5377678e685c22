"""The paper's printed formulas and data, as data only: the manipulator data of 3.2,
the reading of J used, and every printed formula with the key of the derived formula it
is compared with (REPORT.md's errata)."""
from __future__ import annotations

from ...symbolic.declarations import Numbered, Printed

# The manipulator data of 3.2 as printed (Gorinevsky et al., 1997), SI units, exact decimals.
TABLE = {"C1": "2.64e-3", "C2": "6e-5", "rho": "2.94e-4", "J": "6.96e6", "k": "1e5", "M0": "10", "kV": "5e4",
         "kF": "1.0"}
# The reading used: J = 6.96e6 kg m^2 would make the reduced mass J/rho^2 = 8.1e13 kg; with
# 6.96e-6 kg m^2 it is 80.5 kg and the paper's k_p* levels (Figs. 2-3) are reproduced.
READING = {**TABLE, "J": "6.96e-6"}
# Delays of the printed range of Fig. 2 and the position at which 3.2 reports the minimum of Fig. 3.
T_RANGE = ("0.01", "0.1")
# The paper's values at which the truncations of (21) are measured: the table's data as read, T = 1 ms
# (tau = 0.035), and the dimensionless groups (16) there.
_AT_T = (("C1", "2.64e-3"), ("C2", "6e-5"), ("rho", "2.94e-4"), ("J", "6.96e-6"), ("k", "1e5"), ("kV", "5e4"),
         ("kF", "1.0"), ("T", "0.001"))
_AT_TAU = (("alpha", "0.244624"), ("v", "158.223"), ("f", "8.97959"), ("tau", "0.0352406"))


PRINTED = (
    Printed("eom", "(6)", "equations of motion of load and manipulators",
            "Matrix([M0*Derivative(x, t, 2) + (b1 + b2)*Derivative(x, t) + (k1 + k2)*x - b1*Derivative(x1, t)"
            " - k1*x1 - b2*Derivative(x2, t) - k2*x2 - k1*l1 + k2*l2,"
            " M1*Derivative(x1, t, 2) + (d21 + b1)*Derivative(x1, t) + k1*x1 - b1*Derivative(x, t) - k1*x"
            " + k1*l1 - d11*U1,"
            " M2*Derivative(x2, t, 2) + (d22 + b2)*Derivative(x2, t) + k2*x2 - b2*Derivative(x, t) - k2*x"
            " - k2*l2 - d12*U2])", "eom"),
    Printed("forces", "2.2", "sensor forces F1, F2 on the load",
            "[-k1*(x - x1 - l1) - b1*(Derivative(x, t) - Derivative(x1, t)),"
            " -k2*(x - x2 + l2) - b2*(Derivative(x, t) - Derivative(x2, t))]", "forces"),
    Printed("laws", "(10)", "right-hand sides of the control laws U_i + T_i U_i'",
            "[-(kF1*k1 + kp1)*x1 - (kV1 + kF1*b1)*Derivative(x1, t) + kF1*k1*x + kF1*b1*Derivative(x, t)"
            " + kF1*(Fp - k1*l1) + kp1*xp1,"
            " -(kF2*k2 + kp2)*x2 - (kV2 + kF2*b2)*Derivative(x2, t) + kF2*k2*x + kF2*b2*Derivative(x, t)"
            " + kF2*(Fp - k2*l2) + kp2*xp2]", "laws",
            note="the second law's constant: with F_p2 = -F_p, -k_F2 (F_2 - F_p2) gives k_F2 (k2 l2 - F_p)"),
    Printed("xp_relation", "2.2", "programmed positions x_p2 - x_p1 for which F_1 = -F_2 = F_p is stationary",
            "l1 + l2 - (Fp/k1 + Fp/k2)", "xp_relation",
            note="Δx_i read as the deformation F_p/k_i of sensor i; the derived relation adds the position "
                 "errors F_p/(d_1i k_pi) that make the motors hold the force"),
    Printed("deviation", "(11)-(12)", "characteristic matrix of the deviation system on (x, x1, x2, U1, U2)",
            "Matrix([[M0*lam**2 + (b1 + b2)*lam + k1 + k2, -b1*lam - k1, -b2*lam - k2, 0, 0],"
            " [-b1*lam - k1, M1*lam**2 + (d21 + b1)*lam + k1, 0, -d11, 0],"
            " [-b2*lam - k2, 0, M2*lam**2 + (d22 + b2)*lam + k2, 0, -d12],"
            " [-kF1*k1 - kF1*b1*lam, kF1*k1 + kp1 + (kV1 + kF1*b1)*lam, 0, 1 + T1*lam, 0],"
            " [-kF2*k2 - kF2*b2*lam, 0, kF2*k2 + kp2 + (kV2 + kF2*b2)*lam, 0, 1 + T2*lam]])", "deviation"),
    Printed("M13", "(13)", "mass matrix M", "Matrix([[M0, 0, 0], [0, M1, 0], [0, 0, M2]])", "M13"),
    Printed("KV13", "(13)", "damping matrix K_V",
            "Matrix([[b1 + b2, -b1, -b2], [-b1, d21 + b1 + d11*kV1, 0], [-b2, 0, d22 + b2 + d12*kV2]])", "KV13"),
    Printed("Kp13", "(13)", "stiffness matrix K_p",
            "Matrix([[k1 + k2, -k1, -k2], [-k1, k1 + d11*kp1, 0], [-k2, 0, k2 + d12*kp2]])", "Kp13"),
    Printed("symmetric", "(14)-(15)", "characteristic matrix of the symmetric case",
            "Matrix([[M0*lam**2 + 2*b*lam + 2*k, -b*lam - k, -b*lam - k, 0, 0],"
            " [-b*lam - k, M*lam**2 + (d2 + b)*lam + k, 0, -d1, 0],"
            " [-b*lam - k, 0, M*lam**2 + (d2 + b)*lam + k, 0, -d1],"
            " [-kF*k - kF*b*lam, kF*k + kp + (kV + kF*b)*lam, 0, 1 + T*lam, 0],"
            " [-kF*k - kF*b*lam, 0, kF*k + kp + (kV + kF*b)*lam, 0, 1 + T*lam]])", "symmetric"),
    *(Printed(f"group_{g}", "(17)", f"dimensionless {g}, both printed forms", text, f"group_{g}")
      for g, text in (("alpha", "[d2/sqrt(M*k), C2/(rho*sqrt(J*k))]"), ("beta", "[b*rho/sqrt(J*k)]"),
                      ("mu", "[M0*rho**2/J]"), ("f", "[kF*d1, kF*C1/rho]"),
                      ("v", "[kV*d1*rho/sqrt(J*k), kV*C1/sqrt(J*k)]"), ("tau", "[T*rho*sqrt(k/J)]"),
                      ("s", "[kp*d1/k, kp*C1/(rho*k)]"))),
    Printed("K17", "(17)", "characteristic matrix of the dimensionless system (17)",
            "Matrix([[mu*lam**2 + 2*beta*lam + 2, -beta*lam - 1, -beta*lam - 1, 0, 0],"
            " [-beta*lam - 1, lam**2 + (alpha + beta)*lam + 1, 0, -1, 0],"
            " [-beta*lam - 1, 0, lam**2 + (alpha + beta)*lam + 1, 0, -1],"
            " [-f - beta*f*lam, f + s + (v + beta*f)*lam, 0, tau*lam + 1, 0],"
            " [-f - beta*f*lam, 0, f + s + (v + beta*f)*lam, 0, tau*lam + 1]])", "K17"),
    Printed("F3", "(18)", "coefficients of F3, highest power first",
            "[tau, tau*(alpha + beta) + 1, alpha + beta + tau + v + beta*f, f + s + 1]", "F3"),
    Printed("F5", "(18)", "coefficients of F5, highest power first",
            "[tau*mu, 2*beta*tau + tau*(alpha + beta)*mu + mu,"
            " 2*tau + 2*alpha*beta*tau + tau*mu + 2*beta + (alpha + beta)*mu + (v + beta*f)*mu,"
            " 2*alpha*tau + 2 + 2*alpha*beta + mu + 2*beta*v + mu*(f + s), 2*(alpha + v + beta*s), 2*s]", "F5"),
    Printed("Sstar", "(20)", "limit gain S* (beta = 0)",
            "(1/tau*(alpha + v)*(f + 2) + alpha*(alpha + v) - (2/mu + 1)*(f - alpha*tau) - sqrt(D))/2", "Sstar"),
    Printed("D", "(20)", "D of S* (beta = 0)",
            "(f - alpha*tau)**2*(1/tau**2*(alpha + v)**2 + (2/mu + 1)**2)"
            " + 2*(alpha + v)*(2/mu - 1)*(alpha*(2*f - alpha*tau) - f**2/tau)", "D"),
    Printed("small_tau", "(21)", "bound on S for tau << 1", "(alpha + v)/tau - f", "small_tau",
            approximation="tau << 1", at=_AT_TAU),
    Printed("small_T", "(21)", "bound on kp for T << 1, dimensional", "1/T*(C2/(rho*C1) + kV) - k*kF", "small_T",
            approximation="T << 1", at=_AT_T),
    Printed("large_kV", "(22)", "bound on kp for kV >> C2/(rho C1)", "kV/T - k*kF", "large_kV"),
    Printed("xp_relation_kF0", "3.2", "x_p2 - x_p1 for equal manipulators (kF -> 0)", "2*(l - Fp/k)",
            "xp_relation_equal", note="F read as the programmed force F_p; l = l1 = l2"),
    Printed("Sstar_kF0", "(23)", "S* for kF -> 0",
            "((alpha + v)*(alpha + 2/tau) + alpha*(2/mu + 1) - alpha*sqrt(D0))/2", "Sstar_kF0"),
    Printed("D_kF0", "(23)", "D of (23)", "(2/mu + 1)**2*tau**2 - 2*(alpha + v)*(2/mu - 1)*tau + (alpha + v)**2",
            "D_kF0"),
    Printed("asymptote", "3.2", "horizontal asymptote of kp*(T), kF -> 0: the limit T -> oo",
            "1/(C1*tau)*(C2 + rho*C1*kV)*2*C2/(M0*rho**2 + 2*J)", "asymptote"),
    Printed("limit_M0_oo", "3.2", "limit of kp*(T) for M0 -> oo, kF -> 0", "1/(C1*rho)*(C2 + rho*C1*kV)/T",
            "limit_M0_oo"),
    Printed("limit_M0_0", "3.2", "limit of kp*(T) for M0 -> 0, kF -> 0",
            "1/(C1*rho)*(C2 + rho*C1*kV)*(C2/J + 1/T)", "limit_M0_0"),
    Printed("J", "3.2", "J in kg m^2", "6.96e6", "table_J", digits=3, evidence=("table_M",),
            note="the conclusion (J is 6.96e-6 kg m^2, the exponent's sign lost) stands on the reduced mass "
                 "J/rho^2: 8.05e13 kg as printed against 80.5 kg with 6.96e-6, with which the k_p* levels of "
                 "Figs. 2-3 are reproduced (the study's reading); the derived value compared here is the J at "
                 "which the derived asymptote equals the printed level 3.94e5 V/m, 7.19e-6, within 3.4 % of "
                 "the reading"),
    Printed("kp_min", "3.2", "minimum of kp*(T) for kF -> 0 (Fig. 3), V/m", "3.94e5", "kp_min", digits=3,
            note="derived at the table's data (M0 = 10 kg, J = 6.96e-6): kp*(T) has no interior minimum; it "
                 "decreases monotonically to the asymptote, so the infimum is the asymptote. Heavier loads "
                 "have interior minima (REPORT table 'minima'), none at (0.6 s, 3.94e5 V/m)"),
    Printed("T_min", "3.2", "delay T at the minimum of kp*(T), s", "0.6", "T_min", digits=1,
            note="derived at M0 = 10 kg: no interior critical point of kp*(T) for T > 0 (the infimum is at "
                 "T -> oo)"),
)

NUMBERED = (
    Numbered("(1)", "definition", "Lagrange's equations of the second kind: the method"),
    Numbered("(2)-(3)", "definition", "kinetic energy of load, manipulators and motors, with x_i = rho phi_i: "
                                      "model input"),
    Numbered("(4)-(5)", "definition", "potential energy of the sensors and the Rayleigh function: model input"),
    Numbered("(7)", "definition", "the control laws with the delays T_i: model input"),
    Numbered("(8)-(9)", "definition", "the Taylor series of U(t + T) and its first-order truncation: the "
                                      "approximation the model states (its effect: the exact-delay tables)"),
    Numbered("(16)", "definition", "the scaling of time, coordinates and voltages (groups compared in (17))"),
    Numbered("(19)", "definition", "the stable interval 0 <= S <= S*: defines S*"),
)
