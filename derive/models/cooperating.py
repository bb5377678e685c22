"""Two cooperating manipulators holding a load, hybrid position/force control with delay.

I. Zeidis, A. Schneider, "Stability of Cooperating Manipulators with Hybrid
Position/Force Control and Time Delay". Equation numbers below are the paper's.

The physics: kinetic energy (2)–(3), force function (4), Rayleigh function (5),
generalized forces X_i = d_1i U_i, the control law (7) with the delay, its
first-order model (8)–(9), the symmetric case of 3.2 and the scaling (16).
Everything else — equations of motion (6), control laws (10), deviation system
(11)–(12), the matrices of (13), the dimensionless groups of (17), the factors F3,
F5 of (18), the boundary (20) and its special cases and limits — is derived by the
generic machinery; the paper's printed formulas sit in ``PRINTED`` as data only.
"""
from __future__ import annotations

from dataclasses import replace

import sympy as sp

from ..domains import Range
from ..symbolic import charpoly, criteria, dsubdivision, extrema, mechanics, statespace, symmetry, units
from ..symbolic.declarations import (
    CROSSING_SYMBOLS,
    Accuracy,
    Certificate,
    Crossing,
    Derivation,
    Formula,
    Function,
    ModelSpec,
    Output,
    Parameter,
    Printed,
    Scaling,
    Search,
    StabilityMethod,
    TestPoints,
    linear_pairs,
    parameter_symbol,
)
from ..symbolic.delay import LAG

MODEL = ModelSpec(
    name="cooperating",
    paper="zeidis-schneider-cooperating-manipulators.txt",
    title="Cooperating manipulators with hybrid position/force control and time delay (Zeidis, Schneider)",
    parameters=(
        Parameter("alpha", "motor damping, d2/sqrt(M k) = C2/(rho sqrt(J k))"),
        Parameter("beta", "sensor damping, b/sqrt(M k) = b rho/sqrt(J k)", domain="nonnegative"),
        Parameter("mu", "load mass ratio, M0/M = M0 rho^2/J (M0 -> 0 is a singular limit)"),
        Parameter("f", "force feedback gain, kF d1 = kF C1/rho", domain="nonnegative"),
        Parameter("v", "velocity feedback gain, kV d1/sqrt(M k) = kV C1/sqrt(J k)", domain="nonnegative"),
        Parameter("tau", "delay, T rho sqrt(k/J)", domain="nonnegative"),
        Parameter("s", "position feedback gain, kp d1/k = kp C1/(rho k) (s = 0 leaves the common "
                       "translation free: a root at 0)"),
        Parameter("omega", "dimensionless frequency of a root i omega on the imaginary axis"),
        Parameter("C1", "motor torque per volt, Mn/Un", "N m/V", typical=(1e-4, 1.0)),
        Parameter("C2", "motor damping, (Mp - Mn)/phi_n", "N m s", typical=(1e-7, 0.1)),
        Parameter("rho", "pinion radius over gear reduction, r/j", "m", typical=(1e-5, 0.1)),
        Parameter("J", "reduced moment of inertia of arm and rotor, M rho^2", "kg m^2", typical=(1e-9, 1e-2)),
        Parameter("k", "stiffness of each force sensor", "N/m", typical=(1e2, 1e8)),
        Parameter("M0", "mass of the load", "kg", typical=(0.0, 1e3)),
        Parameter("b", "damping of each force sensor", "N s/m", domain="nonnegative", typical=(0.0, 1e4)),
        Parameter("kV", "velocity feedback gain", "V s/m", domain="nonnegative", typical=(0.0, 1e7)),
        Parameter("kF", "force feedback gain", "V/N", domain="nonnegative", typical=(0.0, 1e3)),
        Parameter("kp", "position feedback gain", "V/m", typical=(0.0, 1e9)),
        Parameter("T", "time delay in the control loop", "s", domain="nonnegative", typical=(0.0, 0.5)),
        Parameter("M1", "reduced mass of manipulator 1, m1 + JG1/rho1^2", "kg", typical=(0.1, 1e4)),
        Parameter("M2", "reduced mass of manipulator 2, m2 + JG2/rho2^2", "kg", typical=(0.1, 1e4)),
        Parameter("k1", "stiffness of force sensor 1", "N/m", typical=(1e2, 1e8)),
        Parameter("k2", "stiffness of force sensor 2", "N/m", typical=(1e2, 1e8)),
        Parameter("b1", "damping of force sensor 1", "N s/m", domain="nonnegative", typical=(0.0, 1e4)),
        Parameter("b2", "damping of force sensor 2", "N s/m", domain="nonnegative", typical=(0.0, 1e4)),
        Parameter("d11", "motor force per volt of manipulator 1, C11/rho1", "N/V", typical=(0.1, 1e4)),
        Parameter("d12", "motor force per volt of manipulator 2, C12/rho2", "N/V", typical=(0.1, 1e4)),
        Parameter("d21", "motor damping of manipulator 1, C21/rho1^2", "N s/m", typical=(1.0, 1e6)),
        Parameter("d22", "motor damping of manipulator 2, C22/rho2^2", "N s/m", typical=(1.0, 1e6)),
        Parameter("kp1", "position feedback gain of manipulator 1", "V/m", domain="nonnegative", typical=(0.0, 1e9)),
        Parameter("kp2", "position feedback gain of manipulator 2", "V/m", domain="nonnegative", typical=(0.0, 1e9)),
        Parameter("kV1", "velocity feedback gain of manipulator 1", "V s/m", domain="nonnegative", typical=(0.0, 1e7)),
        Parameter("kV2", "velocity feedback gain of manipulator 2", "V s/m", domain="nonnegative", typical=(0.0, 1e7)),
        Parameter("kF1", "force feedback gain of manipulator 1", "V/N", domain="nonnegative", typical=(0.0, 1e3)),
        Parameter("kF2", "force feedback gain of manipulator 2", "V/N", domain="nonnegative", typical=(0.0, 1e3)),
        Parameter("T1", "time delay in the loop of manipulator 1", "s", domain="nonnegative", typical=(0.0, 0.5)),
        Parameter("T2", "time delay in the loop of manipulator 2", "s", domain="nonnegative", typical=(0.0, 0.5)),
    ),
)

TEST_POINTS = TestPoints(
    # a stable dimensionless point (omega = 1 crosses on both branches of both factors), the data of 3.2
    # with J = 6.96e-6 kg m^2, and two different manipulators of that size
    values=dict(alpha=0.5, beta=0.1, mu=0.5, f=0.5, v=0.5, tau=0.2, s=1.0, omega=1.0,
                C1=2.64e-3, C2=6e-5, rho=2.94e-4, J=6.96e-6, k=1e5, M0=10.0, b=0.0, kV=5e4, kF=1.0,
                kp=1e5, T=0.01, M1=80.0, M2=60.0, k1=1e5, k2=8e4, b1=0.0, b2=20.0, d11=9.0, d12=8.0,
                d21=700.0, d22=600.0, kp1=1e3, kp2=2e3, kV1=5.0, kV2=4.0, kF1=1e-3, kF2=2e-3,
                T1=1e-3, T2=2e-3),
    ranges=dict(alpha=(0.05, 3.0), beta=(0.0, 1.0), mu=(0.05, 3.0), f=(0.0, 10.0), v=(0.0, 10.0),
                tau=(0.01, 3.0), s=(0.01, 50.0), omega=(0.01, 30.0), b=(0.0, 50.0), T=(1e-4, 0.1),
                b1=(0.0, 50.0), b2=(0.0, 50.0)),
)

DIMENSIONLESS = ("alpha", "beta", "mu", "f", "v", "tau", "s")
SYMMETRIC = ("C1", "C2", "rho", "J", "k", "M0", "b", "kV", "kF", "kp", "T")
UNEQUAL = ("M0", "M1", "M2", "k1", "k2", "b1", "b2", "d11", "d12", "d21", "d22",
           "kp1", "kp2", "kV1", "kV2", "kF1", "kF2", "T1", "T2")
# The manipulator data of 3.2 as printed (Gorinevsky et al., 1997), SI units, exact decimals.
TABLE = {"C1": "2.64e-3", "C2": "6e-5", "rho": "2.94e-4", "J": "6.96e6", "k": "1e5", "M0": "10", "kV": "5e4",
         "kF": "1.0"}
# The reading used: J = 6.96e6 kg m^2 would make the reduced mass J/rho^2 = 8.1e13 kg; with
# 6.96e-6 kg m^2 it is 80.5 kg and the paper's k_p* levels (Figs. 2-3) are reproduced.
READING = {**TABLE, "J": "6.96e-6"}
# Delays of the printed range of Fig. 2 and the position at which 3.2 reports the minimum of Fig. 3.
T_RANGE = ("0.01", "0.1")

SCALING = Scaling("dimensionless", (("C2", "alpha"), ("b", "beta"), ("M0", "mu"), ("kF", "f"), ("kV", "v"),
                                    ("T", "tau"), ("kp", "s")), time=("T", "tau"))
"""The dimensional parameters of 3.2 reach the methods through (16): every group is linear in one of them."""

# Where the double results are accurate (tests/test_differential.py checks it against 50 digits):
# the groups of (17) over six decades (beta, f, v, tau from 0), the frequency over eight, the table's
# quantities of 3.2 over two decades either side of their values (J as read, 6.96e-6), the delay T
# from 0.1 ms to 100 s, and two different manipulators over the decades of tests/test_cooperating.py.
_TABLE_VALUES = {"C1": 2.64e-3, "C2": 6e-5, "rho": 2.94e-4, "J": 6.96e-6, "k": 1e5, "M0": 10.0, "kV": 5e4,
                 "kF": 1.0, "kp": 1e5}
RANGES = {"alpha": Range(1e-3, 1e3), "beta": Range(0.0, 1e3), "mu": Range(1e-3, 1e3), "f": Range(0.0, 1e3),
          "v": Range(0.0, 1e3), "tau": Range(0.0, 1e3), "s": Range(1e-12, 1e8), "omega": Range(1e-4, 1e4),
          **{n: Range(1e-2 * x, 1e2 * x) for n, x in _TABLE_VALUES.items()},
          "kV": Range(0.0, 5e6), "kF": Range(0.0, 1e2), "kp": Range(1e-2, 1e8), "b": Range(0.0, 1e4),
          "T": Range(1e-4, 1e2),
          "M0": Range(1e-2, 1e4), "M1": Range(1e-1, 1e4), "M2": Range(1e-1, 1e4), "k1": Range(1e2, 1e7),
          "k2": Range(1e2, 1e7), "b1": Range(0.0, 1e4), "b2": Range(0.0, 1e4), "d11": Range(1e-1, 1e3),
          "d12": Range(1e-1, 1e3), "d21": Range(1.0, 1e4), "d22": Range(1.0, 1e4), "kp1": Range(0.0, 1e9),
          "kp2": Range(0.0, 1e9), "kV1": Range(0.0, 1e4), "kV2": Range(0.0, 1e4), "kF1": Range(0.0, 10.0),
          "kF2": Range(0.0, 10.0), "T1": Range(1e-5, 1.0), "T2": Range(1e-5, 1.0)}
_LIGHT = Range(1e-9, 1e3)
WIDER = {"charpoly": {"mu": _LIGHT}, "factors": {"mu": _LIGHT}, "minors": {"tau": Range(1e-6, 1e3), "mu": _LIGHT},
         "stable": {"tau": Range(1e-6, 1e3), "mu": _LIGHT}, "state_matrix": {"tau": Range(1e-6, 1e3), "mu": _LIGHT},
         "dde_matrices": {"mu": _LIGHT}, "sstar": {"tau": Range(1e-6, 1e3)},
         "sstar_small_tau": {"tau": Range(1e-6, 1e3), "f": Range(1e-6, 1e3)}, "sstar_kF0": {"tau": Range(1e-6, 1e3)},
         "kp_star": {"M0": Range(1e-8, 1e10), "T": Range(1e-4, 1e6)},
         "dimensionless": {"M0": Range(1e-8, 1e10), "T": Range(1e-8, 1e6), "kp": Range(1e-6, 1e12)}}
"""Inputs whose accurate range differs from :data:`RANGES`: a delay that must stay positive; the
polynomial forms down to a load of 1e-9 of the manipulator's mass (the singular limit M0 -> 0 of
3.2); k_p* from a nearly massless to a very heavy load and up to T = 1e6 s (its limits)."""
RTOL = {"charpoly": 1e-14, "factors": 1e-14, "minors": 1e-12, "stable": 1e-14, "sstar": 1e-10,
        "sstar_small_tau": 1e-13, "sstar_kF0": 1e-12, "kp_star": 1e-11, "kp_star_small_T": 1e-12,
        "kp_star_limits": 1e-14, "dimensionless": 1e-14, "state_matrix": 1e-14, "dde_matrices": 1e-14,
        "dsubdivision_antisymmetric": 1e-9, "dsubdivision_symmetric": 1e-9, "charpoly_unequal": 1e-13,
        "state_matrix_unequal": 1e-14, "dde_matrices_unequal": 1e-14}
"""Declared with a margin of 3 to 1000 over the worst errors of ``python benchmarks/accuracy.py --points 300``
and of the 1e5-point slow run (``pytest -m slow``; sstar 1.04e-11, sstar_small_tau 2.2e-14 there;
REPORT.md shows the measured figures)."""
JOINT = ("charpoly", "factors", "minors", "charpoly_unequal")
"""Functions whose outputs are accurate together (coefficients of one polynomial, its minors)."""


FLOAT = {"kp_star": {**{n: Range(x / 3, 3 * x) for n, x in _TABLE_VALUES.items() if n in ("C1", "C2", "rho", "J", "k")},
                     "kV": Range(0.0, 1.5e5), "kF": Range(0.0, 3.0), "M0": Range(1.0, 1e2), "T": Range(1e-3, 0.1)},
         "dsubdivision_symmetric": {"omega": Range(1e-4, 1e2), "mu": Range(1e-3, 1e2), "f": Range(0.0, 1e2),
                                    "v": Range(0.0, 1e2)}}
"""The float build's narrower ranges (measured by calling the float build over candidate ranges
at 300 seeded points and every corner): k_p* of (20) expanded in the dimensional quantities
divides by J^6 and overflows float beyond a factor 3 about the table's data (at a factor 10 20 of
300 points raise; in float, take ``dimensionless`` and ``sstar``, whose groups stay in range, and
k_p* = S* rho k / C1); the symmetric D-curve has powers of omega up to 8 times mu^2 (none of 4096
corners raises within these, 16 do with f, v up to 1e3)."""


def _accurate(fn: Function) -> Function:
    """``fn`` with its accurate domain: :data:`RTOL` within :data:`RANGES` (:data:`WIDER`),
    in float within :data:`FLOAT`."""
    ranges = {n: WIDER.get(fn.name, {}).get(n, RANGES[n]) for n in fn.inputs}
    note = "the verdict is decided correctly or undecided" if fn.verdict else ""
    return replace(fn, accuracy=Accuracy(RTOL[fn.name], ranges, joint=fn.name in JOINT, note=note,
                                         float_ranges=FLOAT.get(fn.name, {})))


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
    Printed("small_tau", "(21)", "bound on S for tau << 1", "(alpha + v)/tau - f", "small_tau"),
    Printed("small_T", "(21)", "bound on kp for T << 1, dimensional", "1/T*(C2/(rho*C1) + kV) - k*kF", "small_T"),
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
    Printed("J", "3.2", "J in kg m^2", "6.96e6", "table_J", digits=3,
            note="derived: the J for which the printed asymptote equals the reported level 3.94e5 V/m; "
                 "the study reads J = 6.96e-6 kg m^2 (reduced mass J/rho^2 = 80.5 kg instead of 8.05e13 kg)"),
    Printed("kp_min", "3.2", "minimum of kp*(T) for kF -> 0 (Fig. 3), V/m", "3.94e5", "kp_min", digits=3,
            note="derived at the table's data with J = 6.96e-6: kp*(T) has no interior minimum; it decreases "
                 "monotonically to the asymptote, so the infimum is the asymptote"),
    Printed("T_min", "3.2", "delay T at the minimum of kp*(T), s", "0.6", "T_min",
            note="derived: no interior critical point of kp*(T) for T > 0 (the infimum is at T -> oo)"),
)


def _physics():
    """(2)-(7), (9): energies, generalized forces, sensor forces, control laws with the
    delay exact and as the first-order model; in the unequal parameters of (6)."""
    t = mechanics.TIME
    (M0, M1, M2, k1, k2, b1, b2, d11, d12, d21, d22, kp1, kp2, kV1, kV2, kF1, kF2, T1, T2) = MODEL.symbols(*UNEQUAL)
    m1, m2, JG1, JG2, rho1, rho2, a, l01, l02, l1, l2 = (parameter_symbol(n) for n in (
        "m1", "m2", "J_G1", "J_G2", "rho1", "rho2", "a", "l01", "l02", "l1", "l2"))
    Fp = parameter_symbol("F_p", "nonnegative")
    xp1, xp2 = (parameter_symbol(n, "real") for n in ("x_p1", "x_p2"))
    x, x1, x2, U1, U2, phi1, phi2 = mechanics.coordinates("x x1 x2 U1 U2 phi1 phi2")
    variations = list(sp.symbols("delta_x delta_x1 delta_x2"))
    # (2), then x_i = rho_i phi_i: (3).
    kinetic = sp.Rational(1, 2) * (m1 * x1.diff(t)**2 + m2 * x2.diff(t)**2 + M0 * x.diff(t)**2
                                   + JG1 * phi1.diff(t)**2 + JG2 * phi2.diff(t)**2)
    kinetic = kinetic.subs({phi1: x1 / rho1, phi2: x2 / rho2}).doit()
    # (4), (5): each sensor's elongation and relative velocity; U and R carry the paper's sign.
    sensors = ((k1, b1, (x - a) - (x1 + l01), x.diff(t) - x1.diff(t)),
               (k2, b2, (x2 - l02) - (x + a), x2.diff(t) - x.diff(t)))
    force_function = -sum(sp.Rational(1, 2) * k_ * e**2 for k_, _, e, _ in sensors)
    rayleigh = -sp.Rational(1, 2) * (d21 * x1.diff(t)**2 + d22 * x2.diff(t)**2
                                     + sum(b_ * r**2 for _, b_, _, r in sensors))
    # X_i = d_1i U_i along delta x_i.
    forces = mechanics.generalized_forces(d11 * U1 * variations[1] + d12 * U2 * variations[2], variations)
    reduced = {m1: M1 - JG1 / rho1**2, m2: M2 - JG2 / rho2**2, l01: l1 - a, l02: l2 - a}
    eom = mechanics.lagrange_equations(kinetic, [x, x1, x2], -force_function, -rayleigh, forces)
    eom = [sp.expand(e.subs(reduced)) for e in eom]
    # The force of each sensor on the load, from that sensor's potential and dissipation.
    sensor_forces = [sp.expand((-sp.diff(sp.Rational(1, 2) * k_ * e**2, x)
                                - sp.diff(sp.Rational(1, 2) * b_ * r**2, x.diff(t))).subs(reduced))
                     for k_, b_, e, r in sensors]
    # (7): U_i(t + T_i) = law_i(t) with F_p1 = -F_p2 = F_p.
    laws = [sp.expand(-kp * (q - xp) - kv * q.diff(t) - kf * (F - fp)) for kp, kv, kf, q, xp, F, fp in zip(
        (kp1, kp2), (kV1, kV2), (kF1, kF2), (x1, x2), (xp1, xp2), sensor_forces, (Fp, -Fp))]
    # (9): the first-order model U(t + T) = U + T U'; exact: U(t) = law(t - T).
    lagged = [sp.expand(mechanics.advanced(U, T, 1) - law) for U, T, law in zip((U1, U2), (T1, T2), laws)]
    exact = [sp.expand(U - mechanics.delayed(law, T)) for U, T, law in zip((U1, U2), (T1, T2), laws)]
    return dict(eom=eom, forces=sensor_forces, laws=laws, lagged=lagged, exact=exact,
                signals=(x, x1, x2, U1, U2), Fp=Fp, xp=(xp1, xp2), lengths=(l1, l2))


def _lyapunov(deviation, signals):
    """Section 3.1: k_F = 0, T = 0; the matrices of (13) and dV/dt along (13)."""
    t = mechanics.TIME
    x, x1, x2, U1, U2 = signals
    kF1, kF2, T1, T2 = MODEL.symbols("kF1", "kF2", "T1", "T2")
    position = {kF1: 0, kF2: 0, T1: 0, T2: 0}
    voltages = {U: sp.solve(e.subs(position).doit(), U)[0] for e, U in zip(deviation[3:], (U1, U2))}
    closed = [sp.expand(e.subs(voltages)) for e in deviation[:3]]
    coords = [x, x1, x2]
    y = sp.Matrix(coords)
    mass, damping, stiffness = (mechanics.coefficient_matrix(closed, [q.diff(t, n) for q in coords]) for n in (2, 1, 0))
    rest = (sp.Matrix(closed) - mass * y.diff(t, 2) - damping * y.diff(t) - stiffness * y).applyfunc(sp.expand)
    lyapunov = sp.Rational(1, 2) * ((y.diff(t).T * mass * y.diff(t))[0] + (y.T * stiffness * y)[0])
    accelerations = mass.LUsolve(-damping * y.diff(t) - stiffness * y)
    rate = lyapunov.diff(t).subs({q.diff(t, 2): acc for q, acc in zip(coords, accelerations)})
    rate_ok = sp.simplify(rate + (y.diff(t).T * damping * y.diff(t))[0]) == 0
    positive = {s_: sp.Symbol(s_.name, positive=True) for s_ in stiffness.free_symbols}
    checks = {
        "M": [criteria.all_terms_positive(m) for m in criteria.leading_principal_minors(mass)],
        "Kp": [criteria.all_terms_positive(m.subs(positive)) for m in criteria.leading_principal_minors(stiffness)],
        "KV": [criteria.all_terms_nonnegative(m) for m in criteria.principal_minors(damping)],
    }
    gains = MODEL.symbols("kp1", "kp2")
    singular = sp.expand(stiffness.det(method="berkowitz").subs({g: 0 for g in gains}))
    return dict(M=mass, KV=damping, Kp=stiffness, linear=rest == sp.zeros(3, 1), rate_ok=rate_ok, checks=checks,
                singular=singular)


def _sstar(quadratic, s):
    """S* of (20) from the binding minor written as q2 s² + q1 s + q0 > 0 (q2 > 0): the
    paper's (B − √D)/2 with B = −q1/q2, D = B² − 4 q0/q2, and the same smaller root in
    a form without a quotient by q2 (so that it holds as q2 → 0): the edge of
    criteria.stable_edge_of_quadratic for −(q2 s² + q1 s + q0) < 0, its discriminant
    q1² − 4 q2 q0 expanded (the leading terms cancel symbolically, not in doubles)."""
    q2, q1, q0 = (sp.expand(c) for c in sp.Poly(quadratic, s).all_coeffs())
    big_b, big_c = sp.cancel(-q1 / q2), sp.cancel(q0 / q2)
    disc = sp.expand(big_b**2 - 4 * big_c)
    edge = criteria.stable_edge_of_quadratic(-q2, -q1, -q0, disc=sp.expand(q1**2 - 4 * q2 * q0))
    return (q2, q1, q0), big_b, disc, edge


def _positive(expr) -> tuple[bool, str]:
    """Certificate that a polynomial in the parameters is positive on their domains:
    every term nonnegative, and positive with the nonnegative parameters at 0."""
    expr = sp.expand(expr)
    nonnegative = sorted((p for p in expr.free_symbols if not p.is_positive), key=sp.default_sort_key)
    holds, evidence = criteria.all_terms_nonnegative(expr)
    if not holds:
        return criteria.positive_by_am_gm(expr)
    rest, rest_evidence = criteria.all_terms_positive(expr.subs({p: 0 for p in nonnegative}))
    at = ", ".join(p.name for p in nonnegative)
    return holds and rest, evidence + (f"; with {at} = 0: {rest_evidence}" if at else "")


def _proportional(p, q, variables) -> tuple[sp.Expr, bool]:
    """The constant c with p = c q for two polynomials in ``variables`` (an exponential
    e^{-lambda tau} after lambda: later variables are replaced first), and whether
    p = c q holds."""
    marks = sp.symbols(f"z0:{len(variables)}")

    def marked(e):
        e = sp.expand(e)
        for var, mark in reversed(list(zip(variables, marks))):
            e = e.subs(var, mark)
        return sp.Poly(e, *marks)

    p_, q_ = marked(p), marked(q)
    c = sp.cancel(p_.LC() / q_.LC())
    return c, sp.expand(p_.as_expr() - c * q_.as_expr()) == 0


def _square_roots(expr):
    """``expr`` with the square root of every perfect square taken (bases factored)."""
    return expr.replace(lambda e: e.is_Pow and e.exp == sp.Rational(1, 2), lambda e: sp.sqrt(sp.factor(e.base)))


def _limit(expr, var, point):
    """A limit by SymPy, square roots of perfect squares taken."""
    return sp.factor(_square_roots(sp.limit(expr, var, point)))


def derive() -> Derivation:
    """Derive the cooperating manipulators from their energies, control laws and scaling."""
    t, lam = mechanics.TIME, charpoly.LAMBDA
    ph = _physics()
    x, x1, x2, U1, U2 = ph["signals"]
    unknowns, names = [x, x1, x2, U1, U2], ["x", "x1", "x2", "U1", "U2"]
    unequal = MODEL.symbols(*UNEQUAL)
    (M0, M1, M2, k1, k2, b1, b2, d11, d12, d21, d22, kp1, kp2, kV1, kV2, kF1, kF2, T1, T2) = unequal
    Fp, (xp1, xp2), (l1, l2) = ph["Fp"], ph["xp"], ph["lengths"]

    # Stationary regime: rest with F1 = F_p (then F2 = -F_p), solved for the programmed x_p2.
    X, X1, X2, u1, u2 = sp.symbols("X X1 X2 u1 u2")
    ansatz = {x: X + 0 * t, x1: X1 + 0 * t, x2: X2 + 0 * t, U1: u1 + 0 * t, U2: u2 + 0 * t}
    F1, F2 = ph["forces"]
    motion = mechanics.stationary_motion(ph["eom"] + ph["lagged"] + [F1 - Fp], ansatz, [X, X1, X2, u1, u2, xp2])
    stationary = {q: value.subs(motion) for q, value in ansatz.items()}
    xp_relation = sp.expand(motion[xp2] - xp1)
    f2_stationary = sp.simplify(mechanics.apply_signals(F2, stationary))
    programmed = {xp2: motion[xp2]}
    # (11)-(12): deviations; with the first-order model and with the exact delay.
    dev_lag = mechanics.deviation_equations([e.subs(programmed) for e in ph["eom"] + ph["lagged"]], stationary)
    dev_exact = mechanics.deviation_equations([e.subs(programmed) for e in ph["eom"] + ph["exact"]], stationary)
    k_lag = charpoly.characteristic_matrix(dev_lag, unknowns)
    k_exact = charpoly.characteristic_matrix(dev_exact, unknowns)
    lag_rows = [sp.cancel(charpoly.replace_delays(k_exact[i, :], LAG) * (1 + lam * T_) - k_lag[i, :])
                for i, T_ in ((3, T1), (4, T2))]
    lag_is_model = all(r == sp.zeros(1, 5) for r in lag_rows) and k_exact[:3, :] == k_lag[:3, :]
    f8_unequal = sp.Poly(sp.expand(k_lag.det(method="berkowitz")), lam)

    # 3.1: position control without delay, (13) and the Lyapunov function.
    ly = _lyapunov(dev_lag, ph["signals"])

    # 3.2: equal manipulators in the table's quantities (d_1 = C1/rho, d_2 = C2/rho^2, M = J/rho^2).
    C1, C2, rho, J, k, _, b, kV, kF, kp, T = MODEL.symbols(*SYMMETRIC)
    equal = {M1: J / rho**2, M2: J / rho**2, k1: k, k2: k, b1: b, b2: b, d11: C1 / rho, d12: C1 / rho,
             d21: C2 / rho**2, d22: C2 / rho**2, kp1: kp, kp2: kp, kV1: kV, kV2: kV, kF1: kF, kF2: kF, T1: T, T2: T}
    k14, k14_exact = k_lag.subs(equal), k_exact.subs(equal)
    xp_equal = sp.expand(xp_relation.subs(equal).subs(l2, l1))

    # (16): t' = rho sqrt(k/J) t, x' = k rho/(C1 U0) x, U' = U/U0; every equation over its own scale
    # (forces k x0 = C1 U0/rho, voltages U0). The groups of (17) are read off the scaled matrix.
    U0 = parameter_symbol("U0")
    time_scale = rho * sp.sqrt(k / J)
    scales = [C1 * U0 / (k * rho)] * 3 + [U0] * 2
    row_scales = [C1 * U0 / rho] * 3 + [U0] * 2
    scaled = sp.Matrix(5, 5, lambda i, j: sp.expand(k14[i, j].subs(lam, time_scale * lam) * scales[j] / row_scales[i]))
    alpha, beta, mu, f, v, tau, s = MODEL.symbols(*DIMENSIONLESS)

    def coeff(entry, power):
        return sp.expand(entry).coeff(lam, power)

    beta_of, f_of = -coeff(scaled[0, 1], 1), -coeff(scaled[3, 0], 0)
    groups = {alpha: coeff(scaled[1, 1], 1) - beta_of, beta: beta_of, mu: coeff(scaled[0, 0], 2), f: f_of,
              v: coeff(scaled[3, 1], 1) - beta_of * f_of, tau: coeff(scaled[3, 3], 1),
              s: coeff(scaled[3, 1], 0) - f_of}
    groups = {g: sp.simplify(e) for g, e in groups.items()}
    eliminate = {alpha: C2, beta: b, mu: M0, f: kF, v: kV, tau: T, s: kp}
    k17 = charpoly.nondimensional_matrix(k14, time_scale, scales, groups, eliminate, row_scales=row_scales)
    k17_exact = charpoly.nondimensional_matrix(k14_exact, time_scale, scales, groups, eliminate,
                                               row_scales=row_scales)
    unit_of = {p.symbol: p.unit for p in MODEL.parameters}
    dimension_checks = {g.name: units.dimensionless(e, unit_of) for g, e in groups.items()}

    # (18): symmetric (x, x1 + x2, U1 + U2) and antisymmetric (x1 - x2, U1 - U2) coordinates.
    pairs = [(1, 2), (3, 4)]
    blocks = symmetry.blocks(k17, pairs, names)
    c5, f5 = symmetry.primitive(blocks.plus.det(method="berkowitz"), lam)
    c3, f3 = symmetry.primitive(blocks.minus.det(method="berkowitz"), lam)
    f8 = sp.Poly(sp.expand(k17.det(method="berkowitz")), lam)
    f8_constant = sp.cancel(f8.LC() / (f3.LC() * f5.LC()))
    f8_is_product = sp.expand(f8.as_expr() - f8_constant * f3.as_expr() * f5.as_expr()) == 0
    f3c, f5c, f8c = ([sp.expand(c) for c in p.all_coeffs()] for p in (f3, f5, f8))
    minors3, minors5 = criteria.hurwitz_minors(f3c), criteria.hurwitz_minors(f5c)
    conditions = f3c + f5c + [minors3[i - 1] for i in (2,)] + [minors5[i - 1] for i in (4, 2)]
    stable = criteria.positive_conditions_verdict(conditions)
    # Without delay (tau = 0) F3 and F5 drop to degrees 2 and 4: their Liénard–Chipart conditions.
    f3_0, f5_0 = ([sp.expand(c.subs(tau, 0)) for c in p][1:] for p in (f3c, f5c))
    no_delay = f3_0 + f5_0 + [criteria.hurwitz_minors(f5_0)[2]]
    no_delay_ok = [_positive(c) for c in no_delay]

    # beta = 0 (3.2): the binding minor Delta4 of F5, quadratic in s, its positive content removed.
    undamped = {beta: 0}
    delta4 = sp.Poly(sp.expand(minors5[3].subs(undamped)), s)
    content = sp.factor(sp.gcd_list(delta4.all_coeffs()))
    quadratic = sp.expand(delta4.as_expr() / content)
    (q2, q1, q0), big_b, disc, delta4_edge = _sstar(quadratic, s)
    # Delta2 of F3 (= Delta2(F5)/mu^2 at beta = 0) is affine in s: its root, the other edge of the stable set.
    delta2_edge = sp.expand(sp.solve(minors3[1].subs(undamped), s)[0])
    # Where Delta4 <= 0 at s = 0+ (q0 <= 0) no s near 0 is stable: the edge is 0 (the quadratic's edge
    # assumes q0 > 0).
    delta4_edge = sp.Piecewise((delta4_edge, q0 > 0), (0, True))
    sstar_edge = sp.Min(delta4_edge, delta2_edge)
    sstar = (big_b - sp.sqrt(disc)) / 2
    delta2_same = sp.expand(minors5[1].subs(undamped) - mu**2 * minors3[1].subs(undamped)) == 0

    # (21): S* for tau -> 0 to O(1); (22): its dimensional form without the motor damping C2.
    # The expansion at fixed f > 0 (at f = 0 the O(1) term is 0: the limits tau -> 0 and f -> 0 do not commute).
    f_pos = sp.Symbol("f", positive=True)
    small_tau, small_tau_f0 = (sp.expand(sp.cancel(_square_roots(sp.series(sstar.subs(f, g), tau, 0, 1).removeO())))
                               .subs(f_pos, f) for g in (f_pos, 0))
    kp_of = sp.solve(sp.Eq(s, groups[s]), kp)[0]
    dimensional = {g: e for g, e in groups.items() if g != s}
    small_T = sp.expand(kp_of.subs(s, small_tau).subs(dimensional))
    large_kV = sp.expand(sp.limit(small_T, C2, 0))

    # (23): kF -> 0; D(23) = D(20)/alpha^2.
    b0, disc0 = sp.expand(big_b.subs(f, 0)), sp.factor(disc.subs(f, 0))
    d23 = sum(sp.factor(c) * tau**n for (n,), c in sp.Poly(sp.cancel(disc0 / alpha**2), tau).terms())
    sstar0 = (b0 - alpha * sp.sqrt(d23)) / 2
    d23_positive = sp.discriminant(d23, tau)
    c0_positive = _positive(sp.numer(sp.together(q0.subs(f, 0))))
    b0_positive = _positive(sp.numer(sp.together(b0)))

    # k_p*(T) dimensional (kF -> 0) and its limits.
    kp_star = kp_of.subs(s, sstar_edge).subs(dimensional)
    kp0 = kp_of.subs(s, sstar0).subs(dimensional).subs(kF, 0)
    # The limits in tau and mu, which are T and M0 times positive constants.
    asymptote, limit_heavy, limit_light = (sp.factor(sp.expand(kp_of.subs(s, _limit(sstar0, var, point))
                                                               .subs(dimensional)))
                                           for var, point in ((tau, sp.oo), (mu, sp.oo), (mu, 0)))
    # At the table's data: the interior extrema of kp*(T) and the J that the printed level implies.
    data = {MODEL.parameter(n).symbol: sp.Rational(val) for n, val in READING.items()}
    level = sp.Rational(next(p.text for p in PRINTED if p.key == "kp_min"))
    j_implied = [r for r in sp.solve(sp.Eq(asymptote.subs({q: data[q] for q in data if q != J}), level), J)
                 if r.is_positive][0]
    dimensionless_data = {g: sp.Rational(str(sp.N(e.subs(data), 20))) for g, e in groups.items() if g in (alpha, mu, v)}
    extrema_tau = extrema.critical_points(sstar0.subs(dimensionless_data), tau)
    asymptote_value = asymptote.subs(data)
    t_extrema = [sp.Float(e_ / time_scale.subs(data), 15) for e_ in extrema_tau]
    kp_min, t_min = (asymptote_value, sp.oo) if not t_extrema else (
        min(kp0.subs(data).subs(T, e_) for e_ in t_extrema), min(t_extrema, key=lambda e_: kp0.subs(data).subs(T, e_)))

    # State-space forms: (17) with the first-order model (U as states) and with the exact delay;
    # (11)-(12) likewise for unequal manipulators.
    realization = statespace.delay_realization(k17, names)
    exact = statespace.delay_realization(k17_exact, names)
    realization_u = statespace.delay_realization(k_lag, names)
    exact_u = statespace.delay_realization(k_exact, names)
    a0, (a1, _) = exact.matrix, exact.delayed[0]
    size = realization.matrix.shape[0]
    eig_det = sp.expand((lam * sp.eye(size) - realization.matrix).det(method="berkowitz"))
    eig_ok = sp.expand(eig_det * f8c[0] - f8.as_expr()) == 0
    quasi = sp.expand(k17_exact.det(method="berkowitz"))
    dde_det = sp.expand((lam * sp.eye(a0.shape[0]) - a0 - a1 * sp.exp(-lam * tau)).det(method="berkowitz"))
    dde_factor, dde_ok = _proportional(quasi, dde_det, [lam, sp.exp(-lam * tau)])

    # The exact factors: D(lambda) + e^{-lambda tau} (R(lambda) + s N(lambda)) each, and their crossing curves.
    blocks_exact = symmetry.blocks(k17_exact, pairs, names)
    omega = MODEL.parameter("omega").symbol
    forms = {"antisymmetric": dsubdivision.affine_gain_delay_form(sp.expand(blocks_exact.minus.det(method="berkowitz")), s),
             "symmetric": dsubdivision.affine_gain_delay_form(sp.expand(blocks_exact.plus.det(method="berkowitz")), s)}
    curves = {key: dsubdivision.affine_crossing_curves(form, omega=omega) for key, form in forms.items()}
    exact_factors_ok = sp.expand(quasi - sp.expand(blocks_exact.minus.det(method="berkowitz")) * sp.expand(blocks_exact.plus.det(method="berkowitz"))) == 0
    d_sym, d0_sym = sp.symbols("D D0", real=True)
    formulas = [
        Formula("eom", "(6)", "Equations of motion from Lagrange's equations (1) with (3)-(5)", sp.Matrix(ph["eom"])),
        Formula("forces", "2.2", "Forces of the sensors on the load", ph["forces"]),
        Formula("laws", "(10)", "Right-hand sides of the control laws U_i + T_i U_i' = law_i (first-order model (9))",
                ph["laws"]),
        Formula("stationary", "2.2", "Stationary voltages U_1, U_2 for F_1 = -F_2 = F_p", [motion[u1], motion[u2]]),
        Formula("xp_relation", "2.2", "Programmed positions for which F_1 = -F_2 = F_p is stationary: x_p2 - x_p1",
                xp_relation),
        Formula("xp_relation_equal", "3.2", "The same for equal manipulators (l = l1 = l2)", xp_equal),
        Formula("deviation", "(11)-(12)", "Characteristic matrix of the deviation system (first-order model)", k_lag),
        Formula("deviation_exact", "(7), (11)", "Characteristic matrix with the exact delay U_i(t) = law_i(t - T_i)",
                k_exact),
        Formula("M13", "(13)", "Mass matrix M", ly["M"]),
        Formula("KV13", "(13)", "Damping matrix K_V", ly["KV"]),
        Formula("Kp13", "(13)", "Stiffness matrix K_p", ly["Kp"]),
        Formula("symmetric", "(14)-(15)", "Characteristic matrix of equal manipulators", k14),
        Formula("groups", "(16)-(17)", "Dimensionless groups read off the scaled equations (16)",
                [sp.Eq(g, e) for g, e in groups.items()]),
        *(Formula(f"group_{g.name}", "(17)", f"{g.name} (once per printed form)",
                  [groups[g]] * (2 if g.name in ("alpha", "f", "v", "s") else 1)) for g in groups),
        Formula("K17", "(17)", "Characteristic matrix of the dimensionless system (17)", k17),
        Formula("K17_exact", "(7), (17)", "The same with the exact delay", k17_exact),
        Formula("blocks", "(18)", "Blocks in the coordinates (" + ", ".join(blocks.symmetric) + ") and ("
                + ", ".join(blocks.antisymmetric) + ")", [blocks.plus, blocks.minus]),
        Formula("F3", "(18)", "F3 (antisymmetric block), highest power first", f3c),
        Formula("F5", "(18)", "F5 (symmetric block), highest power first", f5c),
        Formula("minors_F3", "(19)", "Hurwitz minors of F3", minors3),
        Formula("quadratic", "(19)-(20)", "Delta4 of F5 at beta = 0 over its content " + sp.sstr(content)
                + ": q2 s^2 + q1 s + q0 > 0", [q2, q1, q0]),
        Formula("Sstar", "(20)", "S* = (B - sqrt(D))/2, B = -q1/q2: the smaller root", (big_b - sp.sqrt(d_sym)) / 2),
        Formula("D", "(20)", "D = B^2 - 4 q0/q2", disc),
        Formula("small_tau", "(21)", "S* for tau -> 0 at fixed f > 0 (SymPy series to O(1))", small_tau),
        Formula("small_tau_f0", "(21)", "S* for tau -> 0 at f = 0 (SymPy series to O(1))", small_tau_f0),
        Formula("small_T", "(21)", "Dimensional form of the small-tau bound", small_T),
        Formula("large_kV", "(22)", "(21) without the motor damping (limit C2 -> 0)", large_kV),
        Formula("Sstar_kF0", "(23)", "S* at f = 0 with D0 = D(f = 0)/alpha^2", (b0 - alpha * sp.sqrt(d0_sym)) / 2),
        Formula("D_kF0", "(23)", "D0 = D(f = 0)/alpha^2", d23),
        Formula("kp_star", "(20), (16)", "Critical position gain k_p* = S* rho k/C1 (beta = 0)", kp_star),
        Formula("asymptote", "3.2", "lim_{T -> oo} k_p* (kF -> 0), by SymPy", asymptote),
        Formula("limit_M0_oo", "3.2", "lim_{M0 -> oo} k_p* (kF -> 0), by SymPy", limit_heavy),
        Formula("limit_M0_0", "3.2", "lim_{M0 -> 0} k_p* (kF -> 0), by SymPy", limit_light),
        Formula("table_J", "3.2", "J for which the derived asymptote equals the reported level 3.94e5 V/m",
                j_implied),
        Formula("table_M", "3.2", "Reduced mass J/rho^2 with J as printed and as read [kg]",
                [(J / rho**2).subs(data | {J: sp.Rational(TABLE["J"])}), (J / rho**2).subs(data)]),
        Formula("kp_min", "3.2", "Infimum of k_p*(T) (kF -> 0) at the table's data (J read as 6.96e-6) [V/m]",
                kp_min),
        Formula("T_min", "3.2", "Delay of that infimum [s] (oo: no interior critical point)", t_min),
        Formula("dde", "(7), (17)", "Exact delay system x' = A0 x + A1 x(t - tau) on (" + ", ".join(exact.states)
                + ")", [a0, a1]),
        *(Formula(f"dsub_form_{key}", "(7), (18)", f"Exact {key} factor D(lambda) + e^(-lambda tau) (R(lambda) "
                  "+ s N(lambda)): D, R, N", [form.D, form.R, form.N]) for key, form in forms.items()),
    ]
    dimless = DIMENSIONLESS
    table_in = ("C1", "C2", "rho", "J", "k", "M0", "kV", "kF", "T")
    positive_tau = {"tau": "positive"}

    def vector(prefix, coeffs, what):
        return tuple(Output(f"{prefix}{i}", c, f"coefficient of lambda^{len(coeffs) - 1 - i} of {what}")
                     for i, c in enumerate(coeffs))

    def branch_outputs(curve):
        real = curve.radicand >= 0
        return tuple(Output(f"{name}_{side}", sp.Piecewise((expr, real), (sp.oo, True)), text)
                     for side, c in (("plus", curve.plus), ("minus", curve.minus))
                     for name, expr, text in (("s", c.gain, f"gain s of the {side} branch at which lambda = i omega "
                                                           "is a root; +inf where the branch is not real"),
                                              ("theta", c.theta, "omega tau modulo 2 pi, in (0, 2 pi]; +inf likewise"),
                                              ("tau0", c.tau0, "smallest delay of the crossing; tau_k = tau0 + "
                                                               "2 pi k / omega; +inf likewise")))

    def inputs_of(*exprs):
        free = set().union(*(sp.sympify(e).free_symbols for e in exprs))
        return tuple(p.name for p in MODEL.parameters if p.symbol in free)

    stable_text = ("1 if every coefficient and Liénard–Chipart minor of F3 and F5 exceeds its rounding bound, 0 if "
                   "one is below minus its bound, NaN (undecided) otherwise")
    functions = [
        Function("charpoly", dimless, vector("a", f8c, "F8 = F3 F5"), "(18)",
                 "Characteristic polynomial F8 = F3 F5 of (17) with the first-order delay model (9)."),
        Function("factors", dimless, vector("F3_", f3c, "F3") + vector("F5_", f5c, "F5"), "(18)",
                 "Coefficients of the antisymmetric factor F3 and the symmetric factor F5."),
        Function("minors", dimless,
                 tuple(Output(f"Delta3_{i + 1}", m_, f"Hurwitz minor Delta{i + 1} of F3") for i, m_ in enumerate(minors3))
                 + tuple(Output(f"Delta5_{i + 1}", m_, f"Hurwitz minor Delta{i + 1} of F5")
                         for i, m_ in enumerate(minors5)),
                 "(19)", "Every Hurwitz minor of F3 and F5; Liénard–Chipart needs Delta3_2, Delta5_2, Delta5_4 > 0 "
                 "besides positive coefficients.", domains=positive_tau),
        Function("stable", dimless, (Output("stable", stable, stable_text),), "(19)",
                 "Liénard–Chipart verdict on F3 and F5 (first-order delay model, any beta), no root finder.",
                 domains=positive_tau, verdict="stable", gain="s"),
        Function("sstar", ("alpha", "mu", "f", "v", "tau"),
                 (Output("sstar", sstar_edge, "upper edge of the stable interval from s = 0+ (beta = 0): the root "
                                             "of the minor that binds, the smaller of the two below; stable for "
                                             "0 < s < sstar; <= 0: no stable s"),
                  Output("sstar_delta4", delta4_edge, "S* of (20): the smaller positive root of Delta4 of F5; "
                                                      "<= 0: Delta4 <= 0 at s = 0+; +inf: Delta4 > 0 for every s > 0"),
                  Output("s_delta2", delta2_edge, "the root of Delta2 of F3 (Delta2 of F5 over mu^2): "
                                                  "(alpha + v)/tau + alpha (alpha + v + tau) - f"),
                  Output("D", disc, "D of (20)")),
                 "(19)-(20)", "Limit gain of the first-order model (elastic sensors, beta = 0): S* of (20), the root "
                 "of Delta2 and the smaller of the two, the edge of the stable set by construction (the tests find "
                 "Delta2 never binding first, as the paper assumes); S* without a quotient by q2.",
                 domains=positive_tau),
        Function("sstar_small_tau", ("alpha", "f", "v", "tau"),
                 (Output("sstar_small_tau", small_tau, "S* to O(1) for tau -> 0 at fixed f > 0"),),
                 "(21)", "Small-delay expansion of S* (beta = 0); at f = 0 the O(1) term is 0 instead.",
                 domains={"tau": "positive", "f": "positive"}),
        Function("sstar_kF0", ("alpha", "mu", "v", "tau"),
                 (Output("sstar", sstar_edge.subs(f, 0), "upper edge of the stable interval from s = 0+: the "
                                                         "smaller of S* of (23) and the root of Delta2"),
                  Output("sstar_delta4", delta4_edge.subs(f, 0), "S* of (23)"), Output("D", d23, "D of (23)")),
                 "(23)", "Limit gain S* and D for kF -> 0 (beta = 0).", domains=positive_tau),
        Function("kp_star", table_in,
                 (Output("kp_star", kp_star, "critical position gain; stable for 0 < kp < kp_star; <= 0: no "
                                             "stable kp (the edge of the binding minor, Delta4 or Delta2)", "V/m"),),
                 "(20), (16)", "Critical position gain k_p*(T) in the table's quantities (first-order delay model, "
                 "b = 0)."),
        Function("kp_star_small_T", ("C1", "C2", "rho", "J", "k", "kV", "kF", "T"),
                 (Output("kp_small_T", small_T, "kp* to O(1) for T -> 0 at fixed kF > 0", "V/m"),
                  Output("kp_large_kV", large_kV, "the same without the motor damping C2 (22)", "V/m")),
                 "(21)-(22)", "Small-delay bounds on k_p in dimensional form.",
                 domains={"T": "positive", "kF": "positive"}),
        Function("kp_star_limits", inputs_of(asymptote, limit_heavy, limit_light),
                 (Output("asymptote", asymptote, "lim T -> oo of kp* (kF -> 0)", "V/m"),
                  Output("M0_infinite", limit_heavy, "lim M0 -> oo of kp* (kF -> 0)", "V/m"),
                  Output("M0_zero", limit_light, "lim M0 -> 0 of kp* (kF -> 0)", "V/m")),
                 "3.2", "Limits of k_p*(T) for kF -> 0.", domains={"T": "positive"}),
        Function("dimensionless", SYMMETRIC,
                 tuple(Output(g.name, e, f"dimensionless {g.name}") for g, e in groups.items()),
                 "(16)-(17)", "Dimensionless parameters of (17) from the table's quantities."),
        Function("state_matrix", dimless,
                 (Output("A", realization.matrix, "state matrix on (" + ", ".join(realization.states) + ")"),),
                 "(17)", "State matrix of (17) with the first-order delay model: U1, U2 are states.",
                 domains=positive_tau),
        Function("dde_matrices", inputs_of(a0, a1),
                 (Output("A0", a0, "undelayed matrix on (" + ", ".join(exact.states) + ")"),
                  Output("A1", a1, "matrix of the states delayed by tau")),
                 "(7), (17)", "Exact delay system x' = A0 x + A1 x(t - tau) of (17): U_i(t) = law_i(t - tau)."),
        *(Function(f"dsubdivision_{key}", inputs_of(c.plus.gain, c.plus.theta), branch_outputs(c),
                   "(7), (18)", f"Crossing curves (tau_k(omega), s(omega)) of the exact {key} factor "
                   "D + e^(-lambda tau) (R + s N): two branches.") for key, c in curves.items()),
        Function("charpoly_unequal", UNEQUAL, vector("a", [sp.expand(c) for c in f8_unequal.all_coeffs()], "F8"),
                 "(11)-(12)", "Characteristic polynomial of (11)-(12) for two different manipulators (first-order "
                 "delay model)."),
        Function("state_matrix_unequal", UNEQUAL,
                 (Output("A", realization_u.matrix, "state matrix on (" + ", ".join(realization_u.states) + ")"),),
                 "(11)-(12)", "State matrix of (11)-(12) for two different manipulators; U1, U2 are states.",
                 domains={"T1": "positive", "T2": "positive"}),
        Function("dde_matrices_unequal", inputs_of(exact_u.matrix, *[m_ for m_, _ in exact_u.delayed]),
                 (Output("A0", exact_u.matrix, "undelayed matrix on (" + ", ".join(exact_u.states) + ")"),
                  *(Output(f"A{i + 1}", m_, f"matrix of the states delayed by {d_}")
                    for i, (m_, d_) in enumerate(exact_u.delayed))),
                 "(7), (11)", "Exact delay system of two different manipulators, delays T1 and T2."),
    ]
    # The exact edge as generated functions (no eigenvalue solver): the nearest crossing gain s > 0 of
    # either factor of (18) with the exact delay, after the stability next to s = 0+ is checked.
    exact_forms = [dsubdivision.affine_gain_delay(forms[key], "s", 0, "tau", ("alpha", "beta", "mu", "f", "v"),
                                                  "(7), (18)")
                   for key in ("antisymmetric", "symmetric")]
    _, _, g_plus, omega_plus = CROSSING_SYMBOLS["gain"]
    exact_text = ("the exact delay U_i(t) = law_i(t - tau) of (7), by D-subdivision of both factors of (18): no "
                  "eigenvalue solver, every branch tau_k(omega), lobes included")
    dimensional = {g: e for g, e in groups.items()}
    scale_kp = sp.simplify(kp_of / s)
    rate = sp.simplify(groups[tau] / T)
    crossings = [
        Crossing("sstar_exact", ("alpha", "beta", "mu", "f", "v", "tau"), "gain", (alpha, beta, mu, f, v, tau),
                 (Output("sstar_exact", g_plus, "upper edge of the stable interval from s = 0+ (exact delay): the "
                                               "smallest s > 0 at which a root reaches the imaginary axis; 0: no "
                                               "stable s next to 0"),
                  Output("omega_exact", omega_plus, "dimensionless frequency omega of the critical root i omega "
                                                    "(0 if none)")),
                 "(7), (18)", "Upper edge of the stable interval of s from s = 0+ under " + exact_text + ".",
                 {"parameter": "s", "upper": "sstar_exact"}, domains={"tau": "positive"}),
        Crossing("kp_star_exact", ("C1", "C2", "rho", "J", "k", "M0", "b", "kV", "kF", "T"), "gain",
                 tuple(dimensional[g] for g in (alpha, beta, mu, f, v, tau)),
                 (Output("kp_star_exact", g_plus * scale_kp, "critical position gain: stable for 0 < kp < "
                                                             "kp_star_exact (exact delay); 0: no stable kp next to 0",
                         "V/m"),
                  Output("omega_star", omega_plus * rate, "angular frequency of the critical vibration (0 if none)",
                         "rad/s")),
                 "(7), (18), (16)", "Critical position gain k_p* in the table's quantities under " + exact_text + ".",
                 {"parameter": "kp", "upper": "kp_star_exact"}, domains={"T": "positive"}),
    ]
    searches = [Search("max_stable_s", "stable", "s", 1e-9, 1e-3, "(19)",
                       "Largest stable position gain s: upper edge of the stable interval from s = 0+, by bracketing "
                       "and bisection on the Liénard–Chipart verdict of F3 and F5 (any beta).")]
    holds_all = lambda checks: all(h for h, _ in checks)  # noqa: E731
    evidence_all = lambda checks: "; ".join(e for _, e in checks)  # noqa: E731
    certificates = [
        *(c_ for _, cs in exact_forms for c_ in cs),
        Certificate("2.2", "the stationary regime with F1 = F_p has F2 = -F_p", f2_stationary == -Fp,
                    f"F2 = {f2_stationary}; U = ({motion[u1]}, {motion[u2]})"),
        Certificate("(9)", "the first-order model (9) is the lag 1/(1 + lambda T_i) of the exact delay e^(-lambda T_i)",
                    lag_is_model, "rows of U_i: (1 + lambda T_i) x (exact row with e^(-lambda T_i) -> 1/(1 + lambda "
                    "T_i)) = first-order row; mechanical rows equal"),
        Certificate("(13)", "k_F = 0, T = 0 gives M y'' + K_V y' + K_p y = 0", ly["linear"], "no remainder"),
        Certificate("(13)", "M is positive definite (leading principal minors)", holds_all(ly["checks"]["M"]),
                    evidence_all(ly["checks"]["M"])),
        Certificate("(13)", "K_p is positive definite for k_p1, k_p2 > 0 (leading principal minors)",
                    holds_all(ly["checks"]["Kp"]), evidence_all(ly["checks"]["Kp"])),
        Certificate("(13)", "K_V is positive semidefinite (all seven principal minors >= 0)",
                    holds_all(ly["checks"]["KV"]), evidence_all(ly["checks"]["KV"])),
        Certificate("(13)", "dV/dt = -y'^T K_V y' along (13)", ly["rate_ok"], "SymPy: dV/dt + y'^T K_V y' = 0"),
        Certificate("3.1", "with k_p1 = k_p2 = 0 K_p is singular (a free common translation, root lambda = 0): "
                    "'any gains' of 3.1 needs one k_p > 0", ly["singular"] == 0, f"det K_p = {ly['singular']}"),
        Certificate("(16)", "every group of (17) is dimensionless in the units of the parameters",
                    all(ok for ok, _ in dimension_checks.values()),
                    ", ".join(f"{g}: {unit}" for g, (_, unit) in dimension_checks.items())),
        Certificate("(18)", "det K(lambda) of (17) = F3 F5 (symmetric/antisymmetric coordinates)",
                    f8_is_product and f8_constant == 1, f"det K / (F3 F5) = {f8_constant}; blocks "
                    f"{blocks.plus.shape[0]} + {blocks.minus.shape[0]}, contents {c5}, {c3}"),
        Certificate("(18)", "the exact quasi-polynomial factors the same way", exact_factors_ok,
                    "det K_exact = det(symmetric block) det(antisymmetric block)"),
        Certificate("4, 2.", "without delay (tau = 0) the symmetric loop is stable for all parameters: F3, F5 of "
                    "degrees 2, 4 have positive coefficients and Delta3(F5) > 0", holds_all(no_delay_ok),
                    evidence_all(no_delay_ok)),
        Certificate("(19)", "the content of Delta4 (beta = 0) is positive", content.is_positive, f"content {content}"),
        Certificate("(19)", "at beta = 0, Delta2(F5) = mu^2 Delta2(F3): F3 adds no condition beyond F5's",
                    delta2_same, "SymPy: the difference expands to 0"),
        Certificate("(23)", "D of (23) is positive: its discriminant in tau is negative", _positive(-d23_positive * mu)[0],
                    f"discriminant {sp.factor(d23_positive)}"),
        Certificate("(23)", "S* of (23) is positive: q0 > 0 and B > 0 at f = 0 (both roots positive)",
                    c0_positive[0] and b0_positive[0], f"q0: {c0_positive[1]}; B: {b0_positive[1]}"),
        Certificate("3.2", "k_p*(T) for kF -> 0 has no interior critical point at the table's data (J = 6.96e-6)",
                    not extrema_tau, f"critical points in tau: {extrema_tau or 'none'}"),
        Certificate("(17)", "det(lambda I - A) of the state matrix is F8/a0", eig_ok, "SymPy, 8 x 8"),
        Certificate("(7), (17)", "det(lambda I - A0 - A1 e^(-lambda tau)) is det K_exact over a constant", dde_ok,
                    f"det K_exact / det(...) = {dde_factor}"),
    ]
    stability = [
        StabilityMethod("exact", "delay", "dde_matrices",
                        "exact delay U_i(t) = law_i(t - tau): rightmost roots by spectral collocation and Newton",
                        delays=("tau",)),
        StabilityMethod("lag", "hurwitz", "charpoly",
                        "the paper's first-order model (9); Liénard–Chipart conditions on F8 = F3 F5 (18)",
                        approximates="exact"),
        StabilityMethod("eig", "eigenvalues", "state_matrix",
                        "eigenvalues of a state-space form of (17) with the first-order model (tau > 0)",
                        approximates="exact"),
        StabilityMethod("exact_unequal", "delay", "dde_matrices_unequal",
                        "two different manipulators, exact delays T1, T2 (spectral collocation and Newton)",
                        delays=tuple(str(d_) for _, d_ in exact_u.delayed)),
        StabilityMethod("lag_unequal", "hurwitz", "charpoly_unequal",
                        "two different manipulators (11)-(12), first-order model; Liénard–Chipart on F8",
                        approximates="exact_unequal"),
        StabilityMethod("eig_unequal", "eigenvalues", "state_matrix_unequal",
                        "two different manipulators, eigenvalues of a state-space form of (11)-(12)",
                        approximates="exact_unequal"),
    ]
    functions = [_accurate(fn) for fn in functions]
    certificates.append(linear_pairs(SCALING, next(fn for fn in functions if fn.name == SCALING.function), MODEL))
    notation = {p.name: p.symbol for p in MODEL.parameters}
    notation.update({"lam": lam, "t": t, "Derivative": sp.Derivative, "x": x, "x1": x1, "x2": x2, "U1": U1, "U2": U2,
                     "l1": l1, "l2": l2, "l": l1, "Fp": Fp, "xp1": xp1, "xp2": xp2, "M": J / rho**2, "d1": C1 / rho,
                     "d2": C2 / rho**2, "D": d_sym, "D0": d0_sym})
    return Derivation(MODEL, formulas, functions, list(PRINTED), certificates, stability, notation, searches,
                      scaling=SCALING, gain_delay=tuple(f_ for f_, _ in exact_forms), crossings=crossings)
