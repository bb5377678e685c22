"""The paper's printed formulas and data, as data only: the values of section 3.2 and
every printed formula with the key of the derived formula it is compared with."""
from __future__ import annotations

from ...symbolic.declarations import Numbered, Printed

# Parameter values of section 3.2 (raw data as printed, exact decimals).
TABLE = {"m1": "1", "M2": "0.5", "Mp": "0.0147", "Mn": "0.0049", "phi_n": "628", "Un": "27",
         "JG": "1.14e-6", "r": "5.7e-2", "j": "350"}


PRINTED = (
    Printed("kinetic", "(4)", "kinetic energy in x1, x2 (with (3) substituted)",
            "(m1 + JG/rho**2)*Derivative(x1, t)**2/2 + M2*Derivative(x2, t)**2/2", "kinetic"),
    Printed("law", "(12)", "control voltage U(t); x1_T = x1(t - T), x1dot_T = x1'(t - T), likewise for x2",
            "-kF*(k*(x1_T - x2_T + l0) + b*(x1dot_T - x2dot_T) - Fp)", "law"),
    Printed("eom", "(9)", "equations of motion of arm and tool",
            "Matrix([M1*Derivative(x1, t, 2) + d2*Derivative(x1, t) + b*(Derivative(x1, t) - Derivative(x2, t))"
            " + k*(x1 - x2 + l0) - d1*U,"
            " M2*Derivative(x2, t, 2) + b*(Derivative(x2, t) - Derivative(x1, t)) + k*(x2 - x1 - l0) + F0])", "eom"),
    Printed("groups", "(15)", "dimensionless groups alpha, beta, mu, f, tau",
            "[d2/sqrt(M1*k), b*rho/sqrt(J*k), M2*rho**2/J, kF*d1, T*rho*sqrt(k/J)]", "group_values"),
    Printed("F0", "(10)", "resistance force F0 in the stationary mode (F = Fp = -F0)", "-Fp", "F0"),
    Printed("velocity", "(10)", "stationary velocity x1' = x2'", "Fp/d2", "velocity"),
    Printed("deviation", "(13)", "characteristic matrix of the deviation equations",
            "Matrix([[M1*lam**2 + (d2 + b)*lam + k, -b*lam - k, -d1],"
            " [-b*lam - k, M2*lam**2 + b*lam + k, 0],"
            " [kF*(b*lam + k)*exp(-lam*T), -kF*(b*lam + k)*exp(-lam*T), 1]])", "deviation"),
    Printed("K", "(16)", "characteristic matrix K(lambda)",
            "Matrix([[lam**2 + (alpha + beta)*lam + 1, -(beta*lam + 1), -1],"
            " [-(beta*lam + 1), mu*lam**2 + beta*lam + 1, 0],"
            " [f*(beta*lam + 1)*exp(-lam*tau), -f*(beta*lam + 1)*exp(-lam*tau), 1]])", "K"),
    Printed("P4", "(17)", "coefficients of P4, highest power first",
            "[mu*tau, alpha*mu*tau + beta*mu*tau + mu + beta*tau,"
            " alpha*beta*tau + f*beta*mu + beta + tau + alpha*mu + beta*mu + mu*tau,"
            " mu + 1 + alpha*beta + alpha*tau + f*mu, alpha]", "P4"),
    Printed("Delta3", "(18)", "Hurwitz minor Delta3 of P4",
            "Matrix([[alpha*mu*tau + beta*mu*tau + mu + beta*tau, mu + 1 + alpha*beta + alpha*tau + f*mu, 0],"
            " [mu*tau, alpha*beta*tau + f*beta*mu + beta + tau + alpha*mu + beta*mu + mu*tau, alpha],"
            " [0, alpha*mu*tau + beta*mu*tau + mu + beta*tau, mu + 1 + alpha*beta + alpha*tau + f*mu]]).det()",
            "Delta3"),
    Printed("A", "(20)", "A", "mu**3*tau - beta**2*mu**3*tau - beta**2*mu**2 - beta*mu**3 - alpha*mu**3*tau*beta", "A"),
    Printed("B", "(20)", "B",
            "alpha*mu**2*tau**2 + mu**2*tau + mu**3*tau - alpha**2*mu**3*tau - alpha*mu**3*tau**2"
            " - 4*beta**2*mu**2*tau - 2*beta**2*mu**3*tau - beta*mu**3*tau**2 - 2*beta*mu**2*tau**2"
            " - beta**2*mu**2*alpha - 2*beta**2*mu - beta*tau**2*mu - 2*beta*mu**2 - 2*beta*mu**3 - alpha*mu**3"
            " - alpha**2*mu**2*tau*beta**2 - 3*alpha*mu**2*tau*beta - 3*alpha*mu**3*tau*beta"
            " - 2*alpha**2*mu**2*tau**2*beta - beta**3*mu**2*tau*alpha - 2*beta**2*mu**2*tau**2*alpha"
            " - beta**3*mu*alpha - 2*beta**2*tau**2*alpha*mu", "B"),
    Printed("C", "(20)", "C",
            "-(beta*mu + 2*beta*mu**2 + alpha*mu**3 + beta*mu**3 + beta*tau**2 + beta**2*tau + alpha*beta*tau*mu"
            " + 3*alpha*mu**2*tau*beta + 2*alpha**2*mu*tau*beta**2 + 2*alpha*mu**3*tau*beta"
            " + 2*alpha**2*mu**2*tau**2*beta + alpha**2*mu*tau**2*beta + alpha**3*mu*tau**2*beta**2"
            " + alpha**3*mu*tau**3*beta + alpha**3*mu**2*tau*beta + 2*alpha**2*mu**2*tau*beta**2"
            " + 2*beta**3*mu*tau*alpha + 2*beta*mu*tau**3*alpha + 2*beta**2*mu**2*tau**2*alpha"
            " + 4*beta**2*mu*tau**2*alpha + beta**3*mu*tau**2*alpha**2 + beta**2*mu*tau**3*alpha**2"
            " + beta**3*mu**2*tau*alpha + beta*mu**2*tau**3*alpha + beta**2*mu*alpha + alpha*mu**2*tau**2"
            " + alpha**2*mu**3*tau + alpha*mu**3*tau**2 + 3*beta*mu*tau**2 + 3*beta**2*mu*tau"
            " + 3*beta*mu**2*tau**2 + 3*beta**2*mu**2*tau + beta**2*mu**3*tau + beta*mu**3*tau**2"
            " + alpha**2*mu**2*beta + beta**2*mu**2*alpha + beta**3*tau*alpha + beta*tau**3*alpha"
            " + 2*beta**2*tau**2*alpha + beta**3*tau**2*alpha**2 + beta**2*tau**3*alpha**2 + alpha**2*mu**2*tau**3)",
            "C"),
    Printed("P3", "(21)", "coefficients of P3 (tau = 0), highest power first",
            "[mu, f*beta*mu + beta + alpha*mu + beta*mu, mu + 1 + alpha*beta + f*mu, alpha]", "P3"),
    Printed("Delta2", "(22)", "Hurwitz minor Delta2 of P3",
            "(f*beta*mu + beta + alpha*mu + beta*mu)*(mu + alpha*beta + f*mu) + f*beta*mu + beta + beta*mu", "Delta2"),
    Printed("ABC0", "(23)", "A, B, C at beta = 0 (the coefficients of A f^2 + B f + C of (19))",
            "[mu*tau, alpha*tau**2 + tau + mu*tau - alpha**2*mu*tau - alpha*mu*tau**2 - alpha*mu,"
            " -(alpha*mu + alpha*tau**2 + alpha**2*mu*tau + alpha*mu*tau**2 + alpha**2*tau**3)]", "ABC0",
            up_to_factor=True),
    Printed("fstar", "(25)", "f* in terms of A, B, C", "(-B + sqrt(B**2 - 4*A*C))/(2*A)", "fstar_abc"),
    Printed("fstar_asym", "(26)", "f* for tau << 1 (beta = 0)", "alpha/tau + alpha**2 - 1/mu", "fstar_asym"),
    Printed("kF_star_asym", "(27)", "kF* for T << 1 (b = 0), dimensional",
            "d2/(k*rho)*sqrt(J/M1)/T + d2**2/(M1*k*d1) - J/(M2*rho**2*d1)", "kF_star_asym"),
    Printed("rho", "3.2", "rho in m", "1.6e-4", "table_rho", digits=2),
    Printed("d1", "3.2", "d1 in N/V", "3.38", "table_d1", digits=3, inputs=("rho",)),
    Printed("d2", "3.2", "d2 in N s/m", "6.1e2", "table_d2", digits=2, inputs=("rho",)),
    Printed("M1", "3.2", "M1 in kg", "45.5", "table_M1", digits=3, inputs=("rho",)),
)

NUMBERED = (
    Numbered("(1)", "definition", "Lagrange's equations of the second kind: the method"),
    Numbered("(2)", "definition", "kinetic energy of arm, tool and motor: model input"),
    Numbered("(3)", "definition", "gear kinematics x1 = rho phi1: model input"),
    Numbered("(5)", "definition", "generalised forces: the method"),
    Numbered("(6)", "definition", "potential energy of the sensor: model input"),
    Numbered("(7)", "definition", "Rayleigh function: model input"),
    Numbered("(8)", "definition", "motor constants d1, d2: model input (their values are compared in 3.2)"),
    Numbered("(11)", "definition", "delayed force feedback: model input"),
    Numbered("(14)", "definition", "the scaling of time, coordinates and voltage (groups shown as formula groups)"),
    Numbered("(19)", "definition", "names A, B, C of the quadratic Delta3 = -(A f^2 + B f + C)"),
    Numbered("(24)", "definition", "the stable interval 0 <= f < f*: defines f*"),
)
