"""Digital force control with the act-and-wait concept.

T. Insperger, L. L. Kovács, P. Galambos, G. Stépán, "Increasing the Accuracy of
Digital Force Control Process Using the Act-and-Wait Concept". Equation numbers
below are the paper's.

The physics: the sampled, one-step-delayed proportional force control (14) of a
damped oscillator, its act-and-wait version (20)–(22), and the steady state of (11)
with Coulomb friction. The general discrete-time machinery (zero-order hold, the
augmented map (3)–(4), the act-and-wait map (7)–(9), the frequencies (24)–(26)) is
:mod:`derive.discrete`; the paper's printed formulas and values sit in ``PRINTED``.

Structures generated: K = 1 is the continuous controller with R = 1 (Ψ, three
multipliers); K ≥ R + 1 is act-and-wait for any R ≥ 1 (M, two multipliers), written
in closed form for real K and R through A^h = e^{Â h}, so K and R are inputs checked
to be integers. The closed forms hold the exponentials e^{±2πα h ζ} and cosh/sinh of
2πα h √(ζ² − 1) separately: they overflow once 2παKζ exceeds about 700, and lose
about log10(1/α) digits for small α (cancellation in ∫ e^{Â s} ds).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import sympy as sp
from scipy.optimize import brentq

from .. import classify, polynomials, search
from ..domains import Range
from ..symbolic import criteria, discrete
from ..symbolic.declarations import (
    Accuracy,
    Certificate,
    Constraint,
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
from ..symbolic.scalar import real_constant, real_text

MODEL = ModelSpec(
    name="act_and_wait",
    paper="insperger-kovacs-galambos-stepan-act-and-wait.txt",
    title="Digital force control with the act-and-wait concept (Insperger, Kovács, Galambos, Stépán)",
    parameters=(
        Parameter("alpha", "frequency ratio f_n/f_s = f_n dt (16)"),
        Parameter("zeta", "damping ratio b/(2 m_b omega_n)"),
        Parameter("P", "proportional force feedback gain", domain="real"),
        Parameter("K", "period parameter of the switching g(j) (6); 1 = continuous controller",
                  domain="positive_integer"),
        Parameter("R", "feedback delay in sampling steps", domain="positive_integer", default=1),
        Parameter("mb", "modal mass of robot and environment", "kg", typical=(0.1, 1e3)),
        Parameter("k", "equivalent stiffness", "N/m", typical=(1e2, 1e8)),
        Parameter("b", "equivalent viscous damping", "N s/m", typical=(0.0, 1e5)),
        Parameter("dt", "sampling time", "s", typical=(1e-5, 0.1)),
    ),
)

# Valid points for the generic tests: test point A of the paper (alpha = 0.05, zeta = 1.57), act-and-wait
# K = 2 >= R + 1 (R defaults to 1); random points over the charts' alpha and P, damping up to the experiment's
# 1.57 and a little beyond.
TEST_POINTS = TestPoints(
    values=dict(alpha=0.05, zeta=1.57, P=3.0, K=2.0, mb=29.57, k=7144.0, b=1447.0, dt=0.01),
    ranges=dict(alpha=(0.005, 0.25), zeta=(0.05, 2.0), P=(-5.0, 45.0), K=[1.0, 2.0, 3.0, 4.0], R=[1.0, 2.0, 3.0]),
    violations={"K >= R + 1": [dict(K=2.0, R=2.0), dict(K=1.0, R=1.0)],
                "K = 1 with R = 1 (continuous controller) or K >= R + 1 (act-and-wait)":
                    [dict(K=2.0, R=2.0), dict(K=1.0, R=2.0), dict(K=3.0, R=3.0)]},
)

# Where the double results are accurate (tests/test_differential.py checks it against 50 digits):
# the closed forms hold e^(-2 pi alpha h zeta) and cosh/sinh of 2 pi alpha h sqrt(zeta^2 - 1) apart,
# which overflow once 2 pi alpha K zeta passes about 709, and lose about log10(1/alpha) digits
# in the integral of e^(Ahat s) for small alpha.
RTOL = 1e-10
RANGES = {"alpha": Range(1e-3, 10.0), "zeta": Range(1e-3, 100.0), "P": Range(-1e3, 1e3), "K": Range(1, 1000),
          "R": Range(1, 999), "mb": Range(1e-3, 1e6), "k": Range(1e-3, 1e9), "b": Range(1e-3, 1e9),
          "dt": Range(1e-6, 10.0)}
CHARPOLY_RTOL = 1e-11
POWER_RTOL = 1e-9
"""The matrix M = A^K + A^(K-R-1) B D: worst 1.1e-10 relative at 1e5 log-uniform points (pytest -m slow)."""
"""The characteristic polynomial is accurate to 1e-11 relative to its largest coefficient."""
_ALPHA, _ZETA, _K = (parameter_symbol(n, d) for n, d in (("alpha", "positive"), ("zeta", "positive"),
                                                          ("K", "positive_integer")))
_RANGE = real_constant("FORCESTAB_EXP_RANGE")
EXPONENT = Constraint(2 * sp.pi * _ALPHA * _K * _ZETA < _RANGE, f"2 pi alpha K zeta < {real_text(_RANGE.name)} (no "
                      "overflow or underflow in products of the entries of e^(Ahat K))")
EXPONENT_ONE = Constraint(2 * sp.pi * _ALPHA * _ZETA < _RANGE, f"2 pi alpha zeta < {real_text(_RANGE.name)} (no "
                          "overflow or underflow in products of the entries of e^Ahat)")
_CUBIC = real_constant("FORCESTAB_CUBIC_RANGE")
CUBIC = Constraint(sp.Or(_K > 1, 2 * sp.pi * _ALPHA * _ZETA < _CUBIC),
                   f"K >= 2 or 2 pi alpha zeta < {real_text(_CUBIC.name)} (no overflow in the error bounds of the "
                   "cubic Jury recursion of Psi, which multiply up to seven entries of e^Ahat)")
SCALING = Scaling("dimensionless", (("dt", "alpha"),))
"""The physical mb, k, b, dt reach every method through the generated (15)-(16)."""

# Section IV: experimental data, and Table I (sampling times of the tests a..j).
EXPERIMENT = {"mb": sp.Rational("29.57"), "k": sp.Integer(7144), "b": sp.Integer(1447)}
ZETA = sp.Rational("1.57")
TESTS = tuple("abcdefghij")
DT_MS = tuple(range(10, 101, 10))
ALPHA_PRINTED = ("0.02474", "0.04948", "0.07422", "0.09896", "0.1237", "0.1484", "0.1732", "0.1979",
                 "0.2227", "0.2474")
MEASURED = {"continuous": ("13", "13.5"), "act_and_wait": ("27", "27.5")}  # stable, unstable at test a
FREQ_PRINTED = {"continuous": ("8.4", "91.6", "108.4", "191.6"),
                "act_and_wait": ("8.5", "41.5", "58.5", "91.5", "108.5", "141.5")}
CONTROLLERS = (("continuous", 1), ("act_and_wait", 2))
DAMPING_CASES = (("under", sp.Rational(1, 2)), ("critical", sp.Integer(1)), ("over", ZETA))


PRINTED = (
    Printed("M9", "(9)", "M = A^K + A^(K-R-1) B D (blocks A, B, D; K, R symbolic)",
            "A**K + A**(K - R - 1)*B*D", "M9"),
    Printed("Phi8_last", "(8)", "last block of the first row of Phi (coefficient of u(-R))",
            "A**(R - 1)*B", "Phi8_last",
            note="the first row runs A^(K-R)B, A^(K-R+1)B, ..., so its R-th block is A^(K-1)B; "
                 "A^(R-1)B equals it only for K = R, which (7) excludes"),
    Printed("Fe12", "(12)", "maximum steady-state force error F_e^max", "C/(1 + P)", "Fe12"),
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
              note="derived alpha = f_n dt with f_n = sqrt(k/m_b)/(2 pi); the printed values are 2.474 Hz x dt")
      for t, ms, a in zip(TESTS, DT_MS, ALPHA_PRINTED)),
    Printed("transition", "III.C", "alpha above which the act-and-wait boundary is a flip (K = 2)", "0.14",
            "transition", digits=2),
    *(Printed(f"P_{c}_{kind}", "IV, Fig. 6",
              f"{c.replace('_', '-')} controller, test a: largest gain measured {kind}", v, f"P_{c}_a", digits=len(v.replace('.', '')),
              note="measured in the experiment; compared with the predicted critical gain")
      for c, (st, un) in MEASURED.items() for kind, v in (("stable", st), ("unstable", un))),
    *(Printed(f"f_{c}_{i}", "IV", f"{c.replace('_', '-')} controller, test a: vibration frequency {i + 1} in Hz",
              v, f"f_{c}_{i}", digits=len(v.replace('.', '')),
              note="derived at the predicted stability boundary by (26) as derived")
      for c, vs in FREQ_PRINTED.items() for i, v in enumerate(vs)),
)


def _equation_of_motion(alpha, zeta, P):
    """(14) -> (15) -> (17): the variational system of the sampled loop around q_d, scaled
    to the sampling time; returns (Ahat, Bhat, Dhat) of (18) and the scaled equation."""
    mb, k, b, dt = MODEL.symbols("mb", "k", "b", "dt")
    qd = sp.Symbol("q_d", real=True)
    y0, y1, y2, yd = sp.symbols("x x' x'' x_{j-1}", real=True)
    # (14) with q = q_d + x and time t = dt * t~: d/dt = (1/dt) d/dt~; friction neglected.
    q, dq, ddq, q_prev = qd + y0, y1 / dt, y2 / dt**2, qd + yd
    eq14 = mb * ddq + b * dq + k * q - (k * qd - P * (k * q_prev - k * qd))
    omega_n = sp.sqrt(k / mb)
    scaled = sp.expand(eq14 * dt**2 / mb)
    # (15)-(16): omega_n = 2 pi alpha / dt, zeta = b / (2 m_b omega_n).
    groups = {b: 2 * zeta * mb * omega_n, k: mb * (2 * sp.pi * alpha / dt)**2}
    eq17 = sp.expand(scaled.subs(groups))
    coeff = {v: eq17.coeff(v) for v in (y0, y1, y2, yd)}
    if sp.simplify(coeff[y2] - 1) != 0:
        raise ValueError("(17) is not monic in x''")
    a_hat = sp.Matrix([[0, 1], [-coeff[y0], -coeff[y1]]])
    b_hat = sp.Matrix([0, -sp.cancel(coeff[yd] / P)])
    d_hat = sp.Matrix([[P, 0]])
    dimensionless = {alpha: sp.simplify(omega_n * dt / (2 * sp.pi)), zeta: sp.simplify(b / (2 * mb * omega_n))}
    return a_hat, b_hat, d_hat, eq17, dimensionless


def _force_error():
    """(11) in the steady state (all derivatives zero, F_m = k q) with the dry friction at its
    bound C: the force error k q − F_d; maximal when the friction force is C."""
    k, P = parameter_symbol("k"), parameter_symbol("P", "real")
    q, fd, c = sp.symbols("q F_d C", real=True)
    friction = sp.Symbol("f_c", real=True)  # static friction force, |f_c| <= C
    static = sp.Eq(k * q, fd - P * (k * q - fd) + friction)
    error = sp.simplify((k * q - fd).subs(q, sp.solve(static, q)[0]))
    return error.subs(friction, c), c


def _margins(coeffs) -> list:
    """The Schur–Cohn margins 1 − k_i² of a monic polynomial in closed form (for the
    report): the recursion of :func:`derive.polynomials.schur_cohn_steps` without its
    guards and bounds."""
    p, margins = list(coeffs), []
    while len(p) > 1:
        n, k = len(p) - 1, p[-1]
        margins.append(sp.factor(1 - k**2))
        p = [1] + [sp.cancel((p[j] - k * p[n - j]) / (1 - k**2)) for j in range(1, n)]
    return margins


def _accuracy(inputs, note: str = "", joint: bool = False, rtol: float = RTOL, beyond: float = math.inf,
              bounds: tuple = ()) -> Accuracy:
    """The accurate domain of a function of ``inputs`` (:data:`RANGES`, the bound of
    :data:`EXPONENT` where K enters, and any further ``bounds``)."""
    return Accuracy(rtol, {n: RANGES[n] for n in inputs if n in RANGES},
                    ((EXPONENT,) if "K" in inputs else (EXPONENT_ONE,) if "zeta" in inputs else ()) + tuple(bounds),
                    note, joint, beyond=beyond)


def derive() -> Derivation:
    """Derive the continuous and the act-and-wait digital force control from (14) and (22)."""
    alpha, zeta, P, K, R = MODEL.symbols("alpha", "zeta", "P", "K", "R")
    mu = sp.Symbol("mu")
    a_hat, b_hat, d_hat, eq17, dimensionless = _equation_of_motion(alpha, zeta, P)

    # (19): exact zero-order hold of (18) by damping case; A^h = e^{Ahat h} for any real h.
    modes = discrete.modes_2x2(a_hat, zeta - 1)

    def power(h):
        f0, f1, _, _ = modes(h)
        return f0 * sp.eye(2) + f1 * a_hat

    _, _, g0, g1 = modes(1)
    a_d, b_d = power(1), (g0 * sp.eye(2) + g1 * a_hat) * b_hat

    # Entry symbols keep the algebra of the maps small; the closed forms go in last.
    a11, a12, a21, a22, b1, b2 = sp.symbols("a11 a12 a21 a22 b1 b2", real=True)
    a_sym, b_sym = sp.Matrix([[a11, a12], [a21, a22]]), sp.Matrix([b1, b2])
    entries = dict(zip((a11, a12, a21, a22, b1, b2), list(a_d) + list(b_d)))

    # (3)-(4) with R = 1: the continuous controller, three multipliers.
    psi_sym = discrete.augmented_map(a_sym, b_sym, d_hat, 1)
    cubic = [sp.expand(c) for c in psi_sym.charpoly(mu).all_coeffs()]

    # (7)-(9): act-and-wait, M = A^K + A^{K-R-1} B D for K > R, two multipliers.
    m_blocks = discrete.act_and_wait_M(K, R)
    p11, p12, p21, p22, q1, q2 = sp.symbols("p11 p12 p21 p22 q1 q2", real=True)
    aK_sym, g_sym = sp.Matrix([[p11, p12], [p21, p22]]), sp.Matrix([q1, q2])
    m_sym = aK_sym + g_sym * d_hat
    gain_vector = power(K - R - 1) * b_d
    m_entries = dict(zip((p11, p12, p21, p22, q1, q2), list(power(K)) + list(gain_vector)))
    m_closed = discrete.block_map(sp.Matrix([[m_blocks]]), a_d, b_d, d_hat, power=power)
    quadratic = [sp.expand(c) for c in m_sym.charpoly(mu).all_coeffs()]
    m_mat = m_sym.subs(m_entries)

    # Normalized Schur–Cohn (Jury) recursions of both characteristic polynomials with their
    # error bounds; the generated code computes the entries first (Function.definitions).
    cubic_verdict, _, cubic_steps = criteria.schur_cohn_conditions(cubic, CHARPOLY_RTOL, "scc")
    quad_verdict, _, quad_steps = criteria.schur_cohn_conditions(quadratic, CHARPOLY_RTOL, "scq")
    continuous = sp.And(sp.Eq(K, 1), sp.Eq(R, 1))
    stable = sp.Piecewise((cubic_verdict, continuous), (quad_verdict, True))
    charpoly = [sp.Piecewise((c, continuous), (q, True)) for c, q in zip(cubic, [0] + quadratic)]
    m_padded = sp.zeros(3, 3)
    m_padded[:2, :2] = m_sym
    monodromy = sp.Matrix(3, 3, lambda i, j: sp.Piecewise((psi_sym[i, j], continuous), (m_padded[i, j], True)))
    defs_ab = tuple(entries.items())
    defs_m = tuple(m_entries.items())

    # Act-and-wait boundaries in closed form: the coefficients are affine in P.
    c1, c2 = quadratic[1], quadratic[2]
    boundary = {"fold": 1 + c1 + c2, "flip": 1 - c1 + c2, "hopf": c2 - 1}
    boundary_symbolic = {name: sp.solve(expr, P)[0] for name, expr in boundary.items()}
    # Each Schur–Cohn condition of M is affine in P: the upper edge from P = 0 is the
    # smallest positive root among them (none: every P >= 0 is stable).
    positive_root = [sp.Piecewise((g, g > 0), (sp.oo, True)) for g in boundary_symbolic.values()]
    closed_edge = sp.Min(*positive_root)

    # (26) derived from (24)-(25); (12) from (11).
    f26, (phi, period, h) = discrete.frequency_formula()
    fe12, friction_c = _force_error()

    # Block-level checks of (7)-(9) against K one-step maps with the switching (6).
    pairs = [(kk, rr) for kk in range(2, 8) for rr in range(1, kk)]
    block_ok = all(discrete.one_step_product(kk, rr) == discrete.act_and_wait_blocks(kk, rr).applyfunc(sp.expand)
                   for kk, rr in pairs)
    continuous_ok = discrete.one_step_product(1, 1) == discrete.augmented_blocks(1)
    closed_ok = _check_closed_forms(a_hat, b_hat, a_d, b_d, m_closed, m_mat, alpha, zeta, P, K, R)

    # Numbers compared with print: the experiment, Table I at test a, the transition.
    experiment = {MODEL.parameter(n).symbol: v for n, v in EXPERIMENT.items()}
    omega_n = sp.sqrt(experiment[MODEL.parameter("k").symbol] / experiment[MODEL.parameter("mb").symbol])
    zeta_exp = dimensionless[zeta].subs(experiment)
    dt = MODEL.parameter("dt").symbol
    alpha_of = {t: dimensionless[alpha].subs(experiment).subs(dt, sp.Rational(ms, 1000))
                for t, ms in zip(TESTS, DT_MS)}

    formulas = [
        Formula("eq17", "(17)", "Variational system (14) scaled to the sampling time: x'' + ... = 0", eq17),
        Formula("dimensionless", "(15)-(16)", "Dimensionless groups", [sp.Eq(s_, v) for s_, v in dimensionless.items()]),
        Formula("Ahat", "(18)", "State matrix Ahat", a_hat),
        Formula("Bhat", "(18)", "Input matrix Bhat (Dhat = (P, 0))", b_hat),
        Formula("A19", "(19)", "A = e^Ahat (SymPy matrix exponential, by damping case)", a_d),
        Formula("B19", "(19)", "B = integral_0^1 e^(Ahat s) ds Bhat (SymPy integral, by damping case)", b_d),
        Formula("Phi8_last", "(8)", "Coefficient of u(-R) in x(K) (variation of constants)",
                discrete.input_coefficient(K, R, -R)),
        Formula("M9", "(9)", "M from the variation-of-constants sum over one act-and-wait period", m_blocks),
        Formula("cubic", "(4)", "Characteristic polynomial of Psi (K = 1, R = 1), a_ij, b_i the entries of A, B",
                cubic),
        Formula("quadratic", "(9)", "Characteristic polynomial of M, p_ij the entries of A^K, q_i of A^(K-R-1) B",
                quadratic),
        Formula("jury_cubic", "(4)", "Schur–Cohn margins 1 - k_i^2 (all > 0) of the cubic", _margins(cubic)),
        Formula("jury_quadratic", "(9)", "Schur–Cohn margins 1 - k_i^2 (all > 0) of the quadratic",
                _margins(quadratic)),
        Formula("hopf_gain", "(9)", "Act-and-wait: P where det M = 1 (complex pair on the unit circle)",
                sp.solve(boundary["hopf"], P)[0]),
        Formula("flip_gain", "(9)", "Act-and-wait: P where M has the multiplier -1", sp.solve(boundary["flip"], P)[0]),
        Formula("fold_gain", "(9)", "Act-and-wait: P where M has the multiplier +1", sp.solve(boundary["fold"], P)[0]),
        Formula("Fe12", "(12)", "Maximum steady-state force error from (11)", fe12),
        Formula("f26", "(26)", "Vibration frequencies f_vib/f_s from the phase angle phi of mu_1 (24)-(25)", f26),
        Formula("omega_n", "IV", "omega_n = sqrt(k/m_b) in rad/s", omega_n),
        Formula("zeta_exp", "IV", "zeta = b/(2 m_b omega_n)", zeta_exp),
        Formula("f_n", "IV", "f_n = omega_n/(2 pi) in Hz", omega_n / (2 * sp.pi)),
        *(Formula(f"alpha_{t}", "Table I", f"alpha = f_n dt, test {t}", a) for t, a in alpha_of.items()),
    ]

    domain_k = {"K": "positive_integer", "R": "positive_integer"}
    structure = (Constraint(sp.Or(continuous, K >= R + 1),
                            "K = 1 with R = 1 (continuous controller) or K >= R + 1 (act-and-wait)"),)
    act_only = (Constraint(K >= R + 1, "K >= R + 1"),)
    inputs5 = ("alpha", "zeta", "P", "K", "R")
    functions = [
        Function("dimensionless", ("mb", "k", "b", "dt"),
                 (Output("alpha", dimensionless[alpha], "frequency ratio f_n dt"),
                  Output("zeta", dimensionless[zeta], "damping ratio")),
                 "(15)-(16)", "Dimensionless parameters of (17) from the physical ones.",
                 accuracy=_accuracy(("mb", "k", "b", "dt"))),
        Function("zoh", ("alpha", "zeta"),
                 (Output("A", a_sym, "A = e^Ahat"), Output("B", b_sym, "B = integral of e^(Ahat s) ds Bhat")),
                 "(19)", "Exact zero-order-hold matrices of (18) over one sampling period, every damping case.",
                 definitions=defs_ab, accuracy=_accuracy(("alpha", "zeta"))),
        Function("continuous_map", ("alpha", "zeta", "P"),
                 (Output("Psi", psi_sym, "Psi on z = (x, x', u(j-1))"),),
                 "(3)-(4), (19)", "Map of the continuous controller over one sampling period (R = 1).",
                 definitions=defs_ab, accuracy=_accuracy(("alpha", "zeta", "P"))),
        Function("act_and_wait_map", inputs5,
                 (Output("M", m_sym, "M = A^K + A^(K-R-1) B D"),),
                 "(9), (19)", "Matrix M of the act-and-wait map over one period of K steps; its eigenvalues "
                 "are the nonzero multipliers of Phi (8).", domains=domain_k, constraints=act_only,
                 definitions=defs_m, accuracy=_accuracy(inputs5, rtol=POWER_RTOL)),
        Function("monodromy", inputs5,
                 (Output("Phi", monodromy, "Psi for K = 1; diag(M, 0) for K >= R + 1"),),
                 "(4), (9)", "A 3x3 matrix with the critical multipliers of the controller: Psi (K = 1, R = 1, "
                 "one step) or M padded with a zero multiplier (K >= R + 1, one period of K steps).",
                 domains=domain_k, constraints=structure, definitions=defs_ab + defs_m, accuracy=_accuracy(inputs5)),
        Function("charpoly", inputs5,
                 tuple(Output(f"a{i}", c, f"coefficient of mu^{3 - i}") for i, c in enumerate(charpoly)),
                 "(4), (9)", "Characteristic polynomial a0 mu^3 + ... + a3 of Psi (K = 1) or of M "
                 "(K >= R + 1, then a0 = 0 and a1 = 1).", domains=domain_k, constraints=structure,
                 definitions=defs_ab + defs_m, accuracy=_accuracy(inputs5, joint=True, rtol=CHARPOLY_RTOL)),
        Function("stable", inputs5,
                 (Output("stable", stable, "1 if every multiplier lies inside the unit circle, 0 if not"),),
                 "(4), (9)", "Normalized Schur–Cohn (Jury) verdict on the characteristic polynomial, each margin "
                 "with its error bound; no eigenvalue solver.",
                 domains=domain_k, constraints=structure, definitions=defs_ab + defs_m + cubic_steps + quad_steps,
                 accuracy=_accuracy(inputs5, "the verdict is decided correctly or undecided", rtol=CHARPOLY_RTOL,
                                    bounds=(CUBIC,)),
                 verdict="stable", gain="P"),
        Function("boundary_gains", ("alpha", "zeta", "K", "R"),
                 tuple(Output(f"P_{name}", g, f"P where the {name} condition of M holds with equality")
                       for name, g in boundary_symbolic.items())
                 + (Output("P_crit", closed_edge, "smallest positive of them: the upper edge of the stable "
                                                  "interval from P = 0; +inf if none"),),
                 "(9)", "Act-and-wait critical gains in closed form: the Schur–Cohn conditions of M are affine "
                 "in P (fold: multiplier +1, flip: -1, hopf: det M = 1).",
                 domains=domain_k, constraints=act_only, definitions=defs_m,
                 accuracy=_accuracy(("alpha", "zeta", "K", "R"), rtol=1e-8, beyond=1e4)),
        Function("force_error_ratio", ("P",),
                 (Output("ratio", fe12 / friction_c, "F_e^max / C = 1/(1 + P)"),),
                 "(12)", "Maximum steady-state force error relative to the Coulomb friction.",
                 domains={"P": "nonnegative"}, accuracy=Accuracy(1e-15)),
    ]
    formulas += _predictions(controllers({fn.name: fn for fn in functions}), float(alpha_of["a"]))
    searches = [Search("max_stable_P", "stable", "P", 0.0, 1.0, "(4), (9), (12)",
                       "Maximum stable proportional gain: upper edge of the stable interval of P from 0, by "
                       "bracketing and bisection on the Schur–Cohn verdict.")]
    certificates = [
        linear_pairs(SCALING, functions[0], MODEL),
        Certificate("(7)-(9)", "Phi from the variation-of-constants sum equals the product of K one-step maps "
                    "with the switching g(j) (6), blocks A, B, D of any size", block_ok,
                    f"{len(pairs)} pairs 1 <= R < K <= 7 compared block by block"),
        Certificate("(6), (4)", "K = 1 gives g(j) = 1: one step of the continuous controller is Psi",
                    continuous_ok, "one_step_product(1, 1) == Psi blocks"),
        Certificate("(19)", "the closed forms of A and B equal the exponential of the augmented matrix "
                    "[[Ahat, Bhat], [0, 0]] (SymPy), and M equals A^K + A^(K-R-1) B D from integer powers",
                    closed_ok[0], closed_ok[1]),
        Certificate("III.C", "the act-and-wait boundaries are affine in P: fold, flip, secondary Hopf gains in "
                    "closed form", all(sp.diff(e, P, 2) == 0 for e in boundary.values()) and
                    not any(P in v.free_symbols for v in m_entries.values()),
                    "entries of A^K and A^(K-R-1) B are free of P; each condition has zero second derivative in P"),
    ]
    stability = [
        StabilityMethod("jury", "schur", "charpoly",
                        "Schur–Cohn test of the characteristic polynomial of Psi (K = 1) or M (K >= R + 1)",
                        period="K"),
        StabilityMethod("eig", "map", "monodromy",
                        "eigenvalues of Psi (K = 1) or of M padded with a zero multiplier (K >= R + 1)",
                        period="K"),
    ]
    eye = sp.eye(2)
    notation = {"A": discrete.A, "B": discrete.B, "D": discrete.D, "K": K, "R": R, "P": P, "I2": eye,
                "Bhat": b_hat}
    notation["phi"], notation["T"], notation["h"] = phi, period, h
    notation["C"] = friction_c
    for case, value in DAMPING_CASES:
        notation[f"eA_{case}"] = a_d.subs(zeta, value)
        notation[f"Ahat_{case}"] = a_hat.subs(zeta, value)
        formulas.append(Formula(f"B19_{case}", "(19)", f"B = integral of e^(Ahat s) ds Bhat, {case}",
                                b_d.subs(zeta, value)))
    return Derivation(MODEL, formulas, functions, list(PRINTED), certificates, stability, notation, scaling=SCALING,
                      searches=searches)


def _check_closed_forms(a_hat, b_hat, a_d, b_d, m_closed, m_mat, alpha, zeta, P, K, R):
    """Closed forms against the exponential of the augmented matrix and integer powers,
    at exact points of every damping case (15 digits)."""
    worst = 0.0
    for z in (sp.Rational(1, 2), sp.Integer(1), ZETA):
        point = {alpha: sp.Rational(1, 10), zeta: z}
        a_ref, b_ref = discrete.zoh(a_hat.subs(point), b_hat.subs(point))
        for closed, ref in ((a_d, a_ref), (b_d, b_ref)):
            worst = max(worst, float(max(abs(sp.N(c - r, 30)) for c, r in zip(closed.subs(point), ref))))
    point = {alpha: sp.Rational(1, 10), zeta: ZETA, P: 2}
    a_n, b_n, d_n = sp.N(a_d.subs(point), 40), sp.N(b_d.subs(point), 40), sp.Matrix([[2, 0]])
    for kk, rr in ((2, 1), (3, 1), (4, 2), (5, 3)):
        ref = a_n**kk + a_n**(kk - rr - 1) * b_n * d_n
        for m_ in (m_closed, m_mat):
            value = sp.N(m_.subs(point).subs({K: kk, R: rr}), 40)
            worst = max(worst, float(max(abs(c - r) for c, r in zip(value, ref))))
    return worst < 1e-15, f"largest difference {worst:.1e} (zeta = 1/2, 1, 1.57; (K, R) = (2,1), (3,1), (4,2), (5,3))"




@dataclass(frozen=True)
class Controllers:
    """Numeric forms of the generated functions at zeta = 1.57, R = 1, for the numbers
    compared with print and for the study: per controller (:data:`CONTROLLERS`) the
    verdict ``(alpha, P) -> bool`` and the map ``(alpha, P) -> stack of matrices``
    (broadcast arrays), and the act-and-wait (K = 2) boundary gains ``alpha -> P``."""

    verdicts: dict
    maps: dict
    gains: dict

    def edge(self, name: str, alphas, step: float = 1.0):
        """Last stable and first unstable P from P = 0 in the direction of ``step``."""
        alphas = np.asarray(alphas, dtype=float)
        return search.first_edge_vectorized(lambda p: self.verdicts[name](alphas, p), 0.0, step, alphas.shape)

    def critical(self, name: str, alphas, gains):
        """The critical multiplier (largest modulus) at the gains, and its kind."""
        roots = np.linalg.eigvals(self.maps[name](alphas, gains))
        pick = np.abs(roots).argmax(axis=-1)
        mu = np.take_along_axis(roots, pick[..., None], axis=-1)[..., 0]
        return mu, classify.multiplier_kind(mu)


def controllers(functions: dict) -> Controllers:
    """:class:`Controllers` from the declared functions: the entries (the functions'
    definitions) as closed forms in alpha, then the characteristic polynomial of
    ``charpoly`` decided by the Schur–Cohn recursion of :mod:`derive.polynomials` on
    arrays (the algorithm of ``stable``; an undecided point counts as not stable), and
    the maps ``continuous_map`` / ``act_and_wait_map`` in terms of the entries."""
    alpha, zeta, P, K, R = MODEL.symbols("alpha", "zeta", "P", "K", "R")
    at = {zeta: ZETA}
    charpoly = functions["charpoly"]
    verdicts, maps = {}, {}
    for (name, kk), source in zip(CONTROLLERS, ("continuous_map", "act_and_wait_map")):
        fn = functions[source]
        defs = dict(fn.definitions)
        symbols = tuple(defs)
        values = sp.lambdify(alpha, [e.subs({**at, K: kk, R: 1}) for e in defs.values()], "numpy")
        coeffs = [c for c in (o.expr.subs({K: kk, R: 1}) for o in charpoly.outputs) if c != 0]
        polynomial = sp.lambdify(symbols + (P,), coeffs, "numpy")
        mat = sp.lambdify(symbols + (P,), fn.outputs[0].expr.tolist(), "numpy")

        def shaped(a, p, values=values, polynomial=polynomial):
            a, p = np.broadcast_arrays(np.asarray(a, dtype=float), np.asarray(p, dtype=float))
            cs = [np.broadcast_to(c, a.shape) for c in polynomial(*[np.broadcast_to(v, a.shape) for v in values(a)], p)]
            steps = polynomials.schur_cohn_steps(cs, CHARPOLY_RTOL, polynomials.ARRAYS)
            return polynomials.schur_cohn_verdict(steps, polynomials.ARRAYS) > 0.5

        def stacked(a, p, values=values, mat=mat):
            a, p = np.broadcast_arrays(np.asarray(a, dtype=float), np.asarray(p, dtype=float))
            return _stack(mat, *[np.broadcast_to(v, a.shape) for v in values(a)], p)
        verdicts[name], maps[name] = shaped, stacked
    boundary = functions["boundary_gains"]
    defs_m = dict(boundary.definitions)
    gains = {o.name[2:]: sp.lambdify(alpha, o.expr.subs(defs_m).subs({**at, K: 2, R: 1}), "numpy")
             for o in boundary.outputs if o.name != "P_crit"}
    return Controllers(verdicts, maps, gains)


def _stack(f, *args):
    """A lambdified matrix function evaluated on arrays, as a stack (..., n, n)."""
    rows = f(*args)
    shape = np.broadcast(*args).shape
    return np.moveaxis(np.array([[np.broadcast_to(np.asarray(e, dtype=float), shape) for e in row]
                                 for row in rows]), (0, 1), (-2, -1))


def transition(ctrl: Controllers) -> float:
    """alpha where the act-and-wait (K = 2) boundary turns from secondary Hopf to flip."""
    return brentq(lambda a: ctrl.gains["hopf"](a) - ctrl.gains["flip"](a), 0.1, 0.2, xtol=1e-15, rtol=1e-15)


def predictions(ctrl: Controllers, alphas) -> dict:
    """Per controller: the critical gain, the kind of the critical multiplier and the
    vibration frequencies (26) at each alpha."""
    table = {}
    for name, kk in CONTROLLERS:
        lo, hi = ctrl.edge(name, alphas)
        mu, kind = ctrl.critical(name, np.asarray(alphas, dtype=float), hi)
        table[name] = [{"P": float(p), "type": str(t), "frequencies": classify.vibration_frequencies(complex(m), kk)}
                       for p, t, m in zip(lo, np.atleast_1d(kind), mu)]
    return table


def _predictions(ctrl: Controllers, alpha_a: float) -> list[Formula]:
    """The formulas compared with the printed transition, critical gains and frequencies of test a."""
    at_a = predictions(ctrl, [alpha_a])
    return [
        Formula("transition", "III.C", "alpha where the act-and-wait (K = 2) boundary turns from secondary Hopf "
                "to flip (zeta = 1.57)", sp.Float(transition(ctrl), 15)),
        *(Formula(f"P_{c}_a", "Table I", f"predicted critical gain of the {c.replace('_', '-')} controller, test a",
                  sp.Float(at_a[c][0]["P"], 15)) for c, _ in CONTROLLERS),
        *(Formula(f"f_{c}_{i}", "(26)", f"{c.replace('_', '-')} controller, test a: frequency {i + 1} in Hz",
                  sp.Float(100 * f, 15))
          for c, _ in CONTROLLERS for i, f in enumerate(at_a[c][0]["frequencies"][:len(FREQ_PRINTED[c])])),
    ]
