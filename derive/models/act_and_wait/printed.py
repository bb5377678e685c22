"""The paper's printed formulas and data, as data only: the experiment of section IV,
Table I, the measured gains and frequencies, and every printed formula with the key of
the derived formula it is compared with."""
from __future__ import annotations

import sympy as sp

from ...symbolic.declarations import Numbered, Printed

# Section IV: experimental data, and Table I (sampling times of the tests a..j).
EXPERIMENT = {"mb": sp.Rational("29.57"), "k": sp.Integer(7144), "b": sp.Integer(1447)}
ZETA = sp.Rational("1.57")
TESTS = tuple("abcdefghij")
DT_MS = tuple(range(10, 101, 10))
ALPHA_PRINTED = ("0.02474", "0.04948", "0.07422", "0.09896", "0.1237", "0.1484", "0.1732", "0.1979",
                 "0.2227", "0.2474")
MEASURED = {"continuous": ("13", "13.5"), "act_and_wait": ("27", "27.5")}  # stable, unstable at test a
# The gain was raised in steps of 0.5 (13 stable, 13.5 unstable); the frequencies were read off panel (a) of
# Fig. 4 (continuous: to 0.1 Hz, as printed) and Fig. 5 (act-and-wait: every value on the 0.5 Hz grid).
GAIN_RESOLUTION = "0.5"
FREQ_RESOLUTION = {"continuous": "0.1", "act_and_wait": "0.5"}
FREQ_PRINTED = {"continuous": ("8.4", "91.6", "108.4", "191.6"),
                "act_and_wait": ("8.5", "41.5", "58.5", "91.5", "108.5", "141.5")}
DAMPING_CASES = (("under", sp.Rational(1, 2)), ("critical", sp.Integer(1)), ("over", ZETA))

CONTROLLERS = (("continuous", 1), ("act_and_wait", 2))
PSI_DELAYS = (1, 3)
"""(4) is printed for any R with ellipses: read at R = 1 (the force control model) and at R = 3, the
smallest R at which every drawn block row (A, D, the first and the last I) appears on its own."""
PSI_PRINTED = {1: "Matrix([[A, B], [D, 0]])",
               3: "Matrix([[A, 0, 0, B], [D, 0, 0, 0], [0, I, 0, 0], [0, 0, I, 0]])"}


PRINTED = (
    *(Printed(f"Psi4_R{delay}", "(4)", f"Psi of the augmented state z = (x(j), u(j-1), ..., u(j-R)), R = {delay}",
              PSI_PRINTED[delay], f"Psi4_R{delay}",
              note="the printed ellipses read at this R; I is the identity block (1 in the ring of A, B, D)")
      for delay in PSI_DELAYS),
    Printed("M9", "(9)", "M = A^K + A^(K-R-1) B D (blocks A, B, D; K, R symbolic)",
            "A**K + A**(K - R - 1)*B*D", "M9"),
    Printed("Phi8_last", "(8)", "last block of the first row of Phi (coefficient of u(-R))",
            "A**(R - 1)*B", "Phi8_last",
            note="the first row runs A^(K-R)B, A^(K-R+1)B, ..., so its R-th block is A^(K-1)B; "
                 "A^(R-1)B equals it only for K = R, which (7) excludes"),
    Printed("Fe12", "(12)", "maximum steady-state force error F_e^max", "C/(1 + P)", "Fe12"),
    Printed("eq15", "(15)", "variational system in the time t: left side minus right side",
            "xddot + 2*zeta*omega_n*xdot + omega_n**2*x - (-omega_n**2*P*x_prev)", "eq15", up_to_factor=True),
    Printed("eq17", "(17)", "variational system in the scaled time t~ = t/dt: left side minus right side",
            "ddx + 4*pi*zeta*alpha*dx + 4*pi**2*alpha**2*x - (-4*pi**2*alpha**2*P*x_prev)", "eq17", up_to_factor=True),
    Printed("eq22", "(22)", "act-and-wait variational system in the scaled time: left side minus right side",
            "ddx + 4*pi*zeta*alpha*dx + 4*pi**2*alpha**2*x - (-g*4*pi**2*alpha**2*P*x_prev)", "eq22",
            up_to_factor=True),
    Printed("rhs23", "(23)", "state-space right side on (x, x'), with Ahat, Bhat, Dhat of (18) as derived",
            "Ahat*Matrix([x, dx]) + g*Bhat*Dhat*Matrix([x_prev, dx_prev])", "rhs23"),
    Printed("Ahat", "(18)", "state matrix Ahat of (18)", "Matrix([[0, 1], [-4*pi**2*alpha**2, -4*pi*zeta*alpha]])",
            "Ahat"),
    Printed("Bhat", "(18)", "input matrix Bhat of (18)", "Matrix([0, -4*pi**2*alpha**2])", "Bhat"),
    Printed("B19_under", "(19)", "B = (e^Ahat - I) Ahat^-1 Bhat, underdamped (zeta = 1/2)",
            "(eA_under - I2)*Ahat_under**-1*Bhat", "B19_under"),
    Printed("B19_critical", "(19)", "B = (e^Ahat - I) Ahat^-1 Bhat, critically damped (zeta = 1)",
            "(eA_critical - I2)*Ahat_critical**-1*Bhat", "B19_critical"),
    Printed("B19_over", "(19)", "B = (e^Ahat - I) Ahat^-1 Bhat, overdamped (zeta = 1.57, the experiment)",
            "(eA_over - I2)*Ahat_over**-1*Bhat", "B19_over"),
    Printed("f26", "(26)", "vibration frequency f_vib/f_s with omega_1 the phase angle phi of mu_1",
            "phi/(2*pi) + h/T", "f26",
            note="with mu_1 = exp(lambda_1 T) and lambda_1 = i omega_1 (24), the phase angle of mu_1 is "
                 "omega_1 T, not omega_1; the printed form holds for T = 1 only. The paper's own "
                 "act-and-wait frequencies (8.5, 41.5, ... Hz) follow the derived form"),
    Printed("omega_n", "IV", "omega_n = sqrt(k/m_b) in rad/s", "15.54", "omega_n", digits=4),
    Printed("zeta_exp", "IV", "damping ratio zeta = b/(2 m_b omega_n)", "1.57", "zeta_exp", digits=3),
    Printed("f_n", "IV", "natural frequency f_n in Hz", "2.474", "f_n", digits=4),
    *(Printed(f"alpha_{t}", "Table I", f"alpha of test {t} (dt = {ms} ms)", a, f"alpha_{t}", digits=4,
              inputs=("f_n",),
              note="derived alpha = f_n dt with f_n = sqrt(k/m_b)/(2 pi); the paper computed it from its printed "
                   "f_n = 2.474 Hz")
      for t, ms, a in zip(TESTS, DT_MS, ALPHA_PRINTED)),
    Printed("transition", "III.C", "alpha above which the act-and-wait boundary is a flip (K = 2)", "0.14",
            "transition", digits=2),
    *(Printed(f"P_{c}_{kind}", "IV, Fig. 6",
              f"{c.replace('_', '-')} controller, test a: gain measured {kind}", v, f"P_{c}_a",
              digits=len(v.replace('.', '')), resolution=GAIN_RESOLUTION,
              note="measured in the experiment (gain raised in steps of 0.5); compared with the predicted "
                   "critical gain")
      for c, (st, un) in MEASURED.items() for kind, v in (("stable", st), ("unstable", un))),
    *(Printed(f"f_{c}_{i}", "IV", f"{c.replace('_', '-')} controller, test a: vibration frequency {i + 1} in Hz",
              v, f"f_{c}_{i}", digits=len(v.replace('.', '')), resolution=FREQ_RESOLUTION[c],
              note="read off a figure; derived at the predicted stability boundary by (26) as derived")
      for c, vs in FREQ_PRINTED.items() for i, v in enumerate(vs)),
)

NUMBERED = (
    Numbered("(1)-(3)", "definition", "the general discrete system with feedback delay R and its augmented form"),
    Numbered("(5)-(7)", "definition", "act-and-wait switching g(j) and the K-step map z(K) = Phi z(0)"),
    Numbered("(10)-(11)", "definition", "the continuous-time force control law and the 1-DOF model: model input"),
    Numbered("(13)-(14)", "definition", "the digital control force with zero-order hold and the sampled model"),
    Numbered("(16)", "definition", "alpha = f_n/f_s"),
    Numbered("(20)-(21)", "definition", "the act-and-wait control force: the switching (6) applied to (13), model "
                                        "input ((22)-(23) derived from it are compared)"),
    Numbered("(24)-(25)", "definition", "Floquet form of the solution: the ansatz behind (26)"),
)
