"""Manipulator–drill system with force control and time delay.

A. Schneider, I. Zeidis, K. Zimmermann, "Stability of a 'Manipulator–Drill' System
with Force Control and Time Delay". Equation numbers below are the paper's.

The physics: energies (2)–(7), generalized forces (5), (8), the control law (11),
the stationary mode (10) and the scaling (14). Everything else is derived by the
generic machinery; the paper's printed formulas sit in ``PRINTED`` as data only.
"""
from __future__ import annotations

from dataclasses import replace

import sympy as sp

from ..domains import Range
from ..symbolic import charpoly, criteria, dsubdivision, mechanics, statespace
from ..symbolic.declarations import (
    CROSSING_SYMBOLS,
    Accuracy,
    Certificate,
    Constraint,
    Crossing,
    Derivation,
    Formula,
    Function,
    ModelSpec,
    Output,
    Parameter,
    Printed,
    Scaling,
    StabilityMethod,
    TestPoints,
    linear_pairs,
    parameter_symbol,
)
from ..symbolic.delay import LAG, pade

MODEL = ModelSpec(
    name="drill",
    paper="schneider-zeidis-zimmermann-manipulator-drill.txt",
    title="Manipulator–drill system with force control and time delay (Schneider, Zeidis, Zimmermann)",
    parameters=(
        Parameter("alpha", "motor damping, d2/sqrt(M1 k)"),
        Parameter("beta", "sensor damping, b rho/sqrt(J k)", domain="nonnegative"),
        Parameter("mu", "mass ratio, M2 rho^2/J"),
        Parameter("f", "force feedback gain, kF d1", domain="nonnegative"),
        Parameter("tau", "delay, T rho sqrt(k/J)", domain="nonnegative"),
        Parameter("omega", "dimensionless frequency of a root i omega on the imaginary axis"),
        Parameter("m1", "mass of the manipulator's bar", "kg", typical=(0.1, 100.0)),
        Parameter("M2", "mass of the tool", "kg", typical=(0.01, 50.0)),
        Parameter("JG", "moment of inertia of the motor rotor", "kg m^2", typical=(1e-8, 1e-2)),
        Parameter("r", "radius of the output gear wheel", "m", typical=(1e-3, 0.5)),
        Parameter("j", "gear reduction factor", typical=(1.0, 1e3)),
        Parameter("Mp", "starting moment of the motor", "N m", typical=(1e-4, 10.0)),
        Parameter("Mn", "nominal moment of the motor", "N m", typical=(1e-4, 10.0)),
        Parameter("phi_n", "nominal angular velocity of the rotor", "rad/s", typical=(10.0, 1e4)),
        Parameter("Un", "nominal voltage", "V", typical=(1.0, 1e3)),
        Parameter("k", "stiffness of the force sensor", "N/m", typical=(1e2, 1e8)),
        Parameter("b", "damping of the force sensor", "N s/m", domain="nonnegative", typical=(0.0, 1e4)),
        Parameter("T", "time delay in the control loop", "s", domain="nonnegative",
                  typical=(0.0, 0.5)),
        Parameter("kF", "force feedback factor", "V/N", domain="nonnegative", typical=(0.0, 10.0)),
    ),
)

# Valid points for the generic tests of the generated functions: dimensionless values (f = 2 is above the
# delay-independent bound min f(omega), so a delay margin exists) and the paper's table values (m1 .. kF).
TEST_POINTS = TestPoints(
    values=dict(alpha=0.5, beta=0.1, mu=0.3, f=2.0, tau=0.2, omega=1.3,
                m1=1.0, M2=0.5, Mp=0.0147, Mn=0.0049, phi_n=628.0, Un=27.0, JG=1.14e-6, r=0.057, j=350.0,
                k=5000.0, b=0.0, T=0.02, kF=0.8),
    ranges=dict(alpha=(0.05, 3.0), beta=(0.0, 1.0), mu=(0.05, 3.0), f=(0.0, 20.0), tau=(0.01, 3.0),
                omega=(0.01, 30.0), b=(0.0, 5.0), T=(0.001, 0.1)),
    violations={"Mp > Mn (d2 > 0)": [dict(Mp=0.0049, Mn=0.0147), dict(Mp=0.0049, Mn=0.0049)]},
)

DIMENSIONLESS = ("alpha", "beta", "mu", "f", "tau")
PADE_ORDERS = ((1, 1), (2, 2))
SCALING = Scaling("dimensionless", (("kF", "f"), ("T", "tau")), time=("T", "tau"))
"""Dimensional parameters reach every method through the generated (14)-(15)."""
LAG_TRUST = ("lag e^(-lambda tau) -> 1/(1 + lambda tau) of the paper; within 5 % of the exact edge only at small "
             "delays (at the paper's alpha, mu for tau < 0.017, T < 1.6 ms; REPORT tables fstar_*, robots)")
DESIGN = ("m1", "JG", "r", "j", "Mp", "Mn", "phi_n", "Un")

# Parameter values of section 3.2 (raw data as printed, exact decimals).
TABLE = {"m1": "1", "M2": "0.5", "Mp": "0.0147", "Mn": "0.0049", "phi_n": "628", "Un": "27",
         "JG": "1.14e-6", "r": "5.7e-2", "j": "350"}

# Where the double results are accurate (tests/test_differential.py checks it against 50 digits):
# the dimensionless groups over 1e-3 … 1e3 (beta, tau from 0; the gain f from 0 to 1e6), the design data over 1e-3 … 1e3
# times the values of section 3.2.
_WIDE = Range(1e-3, 1e3)
_FROM_ZERO = Range(0.0, 1e3)
_DESIGN = {"m1": 1.0, "M2": 0.5, "JG": 1.14e-6, "r": 0.057, "j": 350.0, "Mp": 0.0147, "Mn": 0.0049,
           "phi_n": 628.0, "Un": 27.0, "k": 5e3, "b": 1.0, "T": 0.02, "kF": 0.8}
RANGES = {"alpha": _WIDE, "beta": _FROM_ZERO, "mu": _WIDE, "f": Range(0.0, 1e6), "tau": _FROM_ZERO, "omega": Range(1e-4, 1e5),
          **{n: Range(1e-3 * v, 1e3 * v) for n, v in _DESIGN.items()}, "b": Range(0.0, 1e3), "T": Range(0.0, 20.0),
          "kF": Range(0.0, 1e3)}
RTOL = {"charpoly": 1e-13, "hurwitz_minors": 1e-9, "abc": 1e-10, "fstar": 1e-9, "fstar_asymptotic": 1e-13,
        "kF_star": 1e-9, "kF_star_asymptotic": 1e-12, "derived_parameters": 1e-14, "dimensionless": 1e-14,
        "state_matrix": 1e-14, "charpoly_pade11": 1e-13, "charpoly_pade22": 1e-13, "dde_matrices": 1e-14,
        "dsubdivision": 1e-8, "gain_delay_form": 1e-12}


JOINT = ("charpoly", "hurwitz_minors", "abc", "charpoly_pade11", "charpoly_pade22", "gain_delay_form")
"""Functions whose outputs are accurate together (coefficients of one polynomial, its minors)."""


WIDER = {"fstar": {"alpha": Range(1e-3, 1e9)}, "abc": {"alpha": Range(1e-3, 1e9)},
         "state_matrix": {"tau": Range(1e-6, 1e3)}, "fstar_asymptotic": {"tau": Range(1e-6, 1e3)},
         "kF_star_asymptotic": {"T": Range(1e-6, 20.0)},
         "gain_delay_form": {"alpha": Range(1e-6, 1e6), "mu": Range(1e-6, 1e6)}}
"""Inputs whose accurate range differs from :data:`RANGES`: f* is the cancellation-free root of
(25), e.g. still exact to 1e-15 at alpha = 1e9; the lag state and the small-delay expansions
divide by tau (T), which must not underflow (found by benchmarks/fuzz.py); the coefficients
of the gain–delay form are products of the groups, accurate normwise over six decades, as far
as the exact crossing searches are tested."""


_GROUPS_FLOAT = {"alpha": Range(1e-3, 1e4), "beta": Range(0.0, 100.0), "mu": Range(1e-3, 100.0),
                 "tau": Range(0.0, 100.0)}
FLOAT = {"fstar": _GROUPS_FLOAT, "abc": _GROUPS_FLOAT,
         "kF_star": {n: Range(0.1 * v, 10.0 * v) for n, v in _DESIGN.items()
                     if n in DESIGN + ("M2", "k")}}
"""The float build's narrower ranges: A, B, C of (19)-(20) are polynomials of degree up to 8 in
the groups, and (25) squares B, which overflows float beyond these (kF_star, (25) in the
dimensional inputs, also divides by M1^(9/2)); none of 1000 seeded points and of every
corner of these ranges raises an exception in float, each output within 6e-6 relative of the
50-digit value (measured by calling the float build over candidate ranges; a factor 30 on
the design data instead of 10 overflows at 384 of 3072 corners)."""


def _accurate(fn: Function) -> Function:
    """``fn`` with its accurate domain: :data:`RTOL` within :data:`RANGES` (:data:`WIDER`),
    in float within :data:`FLOAT`."""
    ranges = {n: WIDER.get(fn.name, {}).get(n, RANGES[n]) for n in fn.inputs}
    return replace(fn, accuracy=Accuracy(RTOL[fn.name], ranges, joint=fn.name in JOINT,
                                         float_ranges=FLOAT.get(fn.name, {})))


PRINTED = (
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
    Printed("A0", "(23)", "A at beta = 0", "mu*tau", "A0"),
    Printed("B0", "(23)", "B at beta = 0",
            "alpha*tau**2 + tau + mu*tau - alpha**2*mu*tau - alpha*mu*tau**2 - alpha*mu", "B0"),
    Printed("C0", "(23)", "C at beta = 0",
            "-(alpha*mu + alpha*tau**2 + alpha**2*mu*tau + alpha*mu*tau**2 + alpha**2*tau**3)", "C0"),
    Printed("fstar", "(25)", "f* in terms of A, B, C", "(-B + sqrt(B**2 - 4*A*C))/(2*A)", "fstar_abc"),
    Printed("fstar_asym", "(26)", "f* for tau << 1 (beta = 0)", "alpha/tau + alpha**2 - 1/mu", "fstar_asym"),
    Printed("kF_star_asym", "(27)", "kF* for T << 1 (b = 0), dimensional",
            "d2/(k*rho)*sqrt(J/M1)/T + d2**2/(M1*k*d1) - J/(M2*rho**2*d1)", "kF_star_asym"),
    Printed("rho", "3.2", "rho in m", "1.6e-4", "table_rho", digits=2),
    Printed("d1", "3.2", "d1 in N/V", "3.38", "table_d1", digits=3),
    Printed("d2", "3.2", "d2 in N s/m", "6.1e2", "table_d2", digits=2),
    Printed("M1", "3.2", "M1 in kg", "45.5", "table_M1", digits=3),
)


def derive() -> Derivation:
    """Derive the drill model from its energies, control law and scaling."""
    alpha, beta, mu, f, tau = MODEL.symbols(*DIMENSIONLESS)
    m1, M2, JG, r, j, Mp, Mn, phi_n, Un, k, b, T, kF = MODEL.symbols(
        "m1", "M2", "JG", "r", "j", "Mp", "Mn", "phi_n", "Un", "k", "b", "T", "kF")
    rho, d1, d2, M1, J, l0, Fp = (parameter_symbol(n) for n in ("rho", "d1", "d2", "M1", "J", "l0", "Fp"))
    F0 = parameter_symbol("F0", "real")
    t, lam = mechanics.TIME, charpoly.LAMBDA
    x1, x2, phi1, U = mechanics.coordinates("x1 x2 phi1 U")
    dx1, dx2 = sp.symbols("delta_x1 delta_x2")

    # (3), (8), (9): gear radius over reduction, motor constants, reduced mass.
    definitions = {rho: r / j, d1: Mn / Un / rho, d2: (Mp - Mn) / phi_n / rho**2, M1: m1 + JG / rho**2}
    # (2) with (3): kinetic energy; (6) potential; (7) Rayleigh; (5), (8) virtual work of X1 = d1 U, X2 = -F0.
    kinetic = sp.Rational(1, 2) * (m1 * x1.diff(t)**2 + M2 * x2.diff(t)**2 + JG * phi1.diff(t)**2)
    kinetic = kinetic.subs(phi1, x1 / rho).doit()
    potential = sp.Rational(1, 2) * k * (x2 - x1 - l0)**2
    rayleigh = sp.Rational(1, 2) * (d2 * x1.diff(t)**2 + b * (x2.diff(t) - x1.diff(t))**2)
    forces = mechanics.generalized_forces(d1 * U * dx1 - F0 * dx2, [dx1, dx2])
    eom = mechanics.lagrange_equations(kinetic, [x1, x2], potential, rayleigh, forces)
    eom = [sp.expand(e.subs(m1, sp.solve(M1 - definitions[M1], m1)[0])) for e in eom]
    # Force measured by the sensor: the force of the viscoelastic element on the tool.
    force = -(sp.diff(potential, x2) + sp.diff(rayleigh, x2.diff(t)))
    # (11): U(t) = -kF (F(t - T) - Fp).
    control = U + kF * (mechanics.delayed(force, T) - Fp)
    equations = eom + [sp.expand(control)]

    # (10): motion with constant speed and F = Fp.
    v, s, u0 = sp.symbols("v s u0")
    ansatz = {x1: v * t, x2: v * t + s, U: u0 + 0 * t}
    motion = mechanics.stationary_motion(equations + [force - Fp], ansatz, [v, s, u0, F0])
    stationary = {q: value.subs(motion) for q, value in ansatz.items()}
    deviation = mechanics.deviation_equations([e.subs(F0, motion[F0]) for e in equations], stationary)
    k_dim = charpoly.characteristic_matrix(deviation, [x1, x2, U])

    # (14) -> (15), (16): scaling and dimensionless groups (with J = M1 rho^2).
    time_scale = (rho * sp.sqrt(k / J)).subs(J, M1 * rho**2)
    groups = {alpha: d2 / sp.sqrt(M1 * k), beta: b * rho / sp.sqrt(J * k), mu: M2 * rho**2 / J,
              f: kF * d1, tau: T * rho * sp.sqrt(k / J)}
    groups = {g: sp.simplify(d.subs(J, M1 * rho**2)) for g, d in groups.items()}
    eliminate = {alpha: d2, beta: b, mu: M2, f: kF, tau: T}
    k_mat = charpoly.nondimensional_matrix(k_dim, time_scale, [d1 * Un / k, d1 * Un / k, Un], groups, eliminate)
    quasi = sp.expand(k_mat.det())

    # e^{-lambda tau} -> 1/(1 + lambda tau); P5 = lambda P4.
    p4, zero_roots, multiplier = charpoly.characteristic_polynomial(charpoly.replace_delays(quasi, LAG))
    coeffs = [sp.expand(c) for c in p4.all_coeffs()]
    minors = criteria.hurwitz_minors(coeffs)
    delta3 = minors[2]
    a_, b_, c_ = (sp.expand(-c) for c in sp.Poly(delta3, f).all_coeffs())
    at0 = {beta: 0}
    a0_, b0_, c0_ = (sp.expand(e.subs(at0)) for e in (a_, b_, c_))
    A_, B_, C_ = sp.symbols("A B C", real=True)
    edge = criteria.stable_edge_of_quadratic(A_, B_, C_)
    fstar = edge.subs({A_: a_, B_: b_, C_: c_}, simultaneous=True)
    root_branch = edge.args[0][0]
    series = sp.series(root_branch.subs({A_: a0_, B_: b0_, C_: c0_}), tau, 0, 1).removeO()
    fstar_asym = sp.expand(sp.simplify(series))

    # tau = 0: P3 and its Hurwitz minor Delta2 (21)-(22).
    p3 = [sp.expand(c.subs(tau, 0)) for c in coeffs[1:]]
    delta2 = criteria.hurwitz_minors(p3)[1]
    positive = {s_: sp.Symbol(s_.name, positive=True) for s_ in delta2.free_symbols}
    holds, evidence = criteria.all_terms_positive(delta2.subs(positive))

    # Dimensional forms: groups in terms of the design data, (27) from (26); table 3.2.
    raw = {q: definitions[q].subs(rho, definitions[rho]) for q in (rho, d1, d2, M1)}
    values = {MODEL.parameter(n).symbol: sp.Rational(v_) for n, v_ in TABLE.items()}
    table = {q: e.subs(values) for q, e in raw.items()}
    expand_defs = {M1: definitions[M1], d2: definitions[d2], d1: definitions[d1]}
    dimensional = {g: d.subs(expand_defs).subs(rho, definitions[rho]) for g, d in groups.items()}
    kf_star = fstar.subs(dimensional) / raw[d1]
    kf_star_asym = sp.expand(fstar_asym.subs({alpha: groups[alpha], mu: groups[mu], tau: groups[tau]}) / d1)

    # State-space realization of (15) with the lag as a first-order state.
    realization, removed = statespace.remove_structural_zeros(statespace.lag_realization(k_mat, ["x1", "x2", "U"]))

    # The exact delay: (15) as x' = A0 x + A1 x(t - tau), the cyclic coordinate quotiented out.
    exact, removed_exact = statespace.remove_structural_zeros(statespace.delay_realization(k_mat, ["x1", "x2", "U"]))
    a_0, (a_1, _) = exact.matrix, exact.delayed[0]
    size = a_0.shape[0]
    dde_det = (lam * sp.eye(size) - a_0 - a_1 * sp.exp(-lam * tau)).det()
    dde_factor = sp.simplify(quasi / (lam**removed_exact * dde_det))

    # Padé [m/n] in place of the lag: P_mn(lambda) and their Liénard–Chipart methods.
    pade_polys = {}
    for m_, n_ in PADE_ORDERS:
        poly, zeros_, _ = charpoly.characteristic_polynomial(charpoly.replace_delays(quasi, pade(m_, n_)))
        pade_polys[(m_, n_)] = ([sp.expand(c) for c in poly.all_coeffs()], zeros_)

    # D-subdivision of the exact quasi-polynomial in the (tau, f) plane.
    omega = MODEL.parameter("omega").symbol
    form = dsubdivision.gain_delay_form(quasi, f)
    curves = dsubdivision.crossing_curves(form, omega=omega)
    exact_form, form_certificates = dsubdivision.gain_delay(form, "f", 0, "tau", ("alpha", "beta", "mu"), "(16)")

    formulas = [
        Formula("eom", "(9)", "Equations of motion from Lagrange's equations (1)", sp.Matrix(eom)),
        Formula("F0", "(10)", "Resistance force for which F = Fp is stationary", motion[F0]),
        Formula("velocity", "(10)", "Stationary velocity", motion[v]),
        Formula("stationary", "(10)", "Stationary voltage and sensor offset x2 - x1",
                sp.Matrix([motion[u0], motion[s]])),
        Formula("deviation", "(13)", "Characteristic matrix of the deviation equations (13)", k_dim),
        Formula("groups", "(15)", "Dimensionless groups from the scaling (14)",
                [sp.Eq(g, d) for g, d in groups.items()]),
        Formula("K", "(16)", "Characteristic matrix K(lambda) of (15)", k_mat),
        Formula("P4", "(17)", "P4 coefficients, highest power first (P5 = lambda P4)", coeffs),
        Formula("Delta3", "(18)", "Liénard–Chipart minor Delta3 of P4", delta3),
        Formula("A", "(20)", "A of (19): Delta3 = -(A f^2 + B f + C)", a_),
        Formula("B", "(20)", "B of (19)", b_),
        Formula("C", "(20)", "C of (19)", c_),
        Formula("P3", "(21)", "P3 coefficients (tau = 0)", p3),
        Formula("Delta2", "(22)", "Hurwitz minor Delta2 of P3", delta2),
        Formula("A0", "(23)", "A at beta = 0", a0_),
        Formula("B0", "(23)", "B at beta = 0", b0_),
        Formula("C0", "(23)", "C at beta = 0", c0_),
        Formula("fstar_abc", "(25)", "Critical gain: smallest positive root of A f^2 + B f + C", root_branch),
        Formula("fstar_asym", "(26)", "Small-tau expansion of f* at beta = 0 (SymPy series)", fstar_asym),
        Formula("kF_star_asym", "(27)", "Dimensional form of (26)", kf_star_asym),
        Formula("dde", "(15)", "Exact delay system x' = A0 x + A1 x(t - tau) on (" + ", ".join(exact.states) + ")",
                [a_0, a_1]),
        Formula("dsub_form", "(16)", "det K(lambda) = lambda mu (D(lambda) + f e^(-lambda tau) N(lambda)): D, N",
                [form.D, form.N]),
        Formula("dsub_gain", "(16)", "D-subdivision: gain f(omega) on the curve of a root i omega", curves.gain),
        Formula("dsub_phase", "(16)", "D-subdivision: cos(omega tau), sin(omega tau) on the curve",
                [sp.simplify(curves.cos), sp.simplify(curves.sin)]),
        Formula("table_rho", "3.2", "rho = r/j from the table", table[rho]),
        Formula("table_d1", "3.2", "d1 from (8)", table[d1]),
        Formula("table_d2", "3.2", "d2 from (8)", table[d2]),
        Formula("table_M1", "3.2", "M1 from (9)", table[M1]),
    ]
    design = DESIGN
    needs_d2 = (Constraint(Mp > Mn, "Mp > Mn (d2 > 0)"),)
    dimensionless_in = ("alpha", "beta", "mu", "f", "tau")
    functions = [
        Function("charpoly", dimensionless_in,
                 tuple(Output(f"a{i}", c, f"coefficient of lambda^{4 - i} in P4") for i, c in enumerate(coeffs)),
                 "(17)", "Coefficients of P4(lambda) = a0 lambda^4 + ... + a4 (lag approximation of the delay).",
                 approximation=LAG_TRUST),
        Function("hurwitz_minors", dimensionless_in,
                 tuple(Output(f"Delta{i + 1}", m_, f"Hurwitz minor Delta{i + 1} of P4") for i, m_ in enumerate(minors)),
                 "(18)", "Leading principal minors of the Hurwitz matrix of P4; Delta3 > 0 is the "
                 "Liénard–Chipart condition.", approximation=LAG_TRUST),
        Function("abc", ("alpha", "beta", "mu", "tau"),
                 (Output("A", a_, "coefficient of f^2"), Output("B", b_, "coefficient of f"),
                  Output("C", c_, "constant term")),
                 "(19)-(20)", "Coefficients of the stability condition A f^2 + B f + C < 0.",
                 approximation=LAG_TRUST),
        Function("fstar", ("alpha", "beta", "mu", "tau"),
                 (Output("fstar", fstar, "critical dimensionless gain; +inf if every f >= 0 is stable"),),
                 "(25)", "Upper edge of the stable gain interval [0, f*) under the lag approximation.",
                 approximation=LAG_TRUST + "; the exact edge is fstar_exact"),
        Function("fstar_asymptotic", ("alpha", "mu", "tau"),
                 (Output("fstar_asym", fstar_asym, "small-tau expansion of f* at beta = 0"),),
                 "(26)", "Small-delay expansion of f* for an undamped sensor (beta = 0).",
                 domains={"tau": "positive"}, approximation="the small-tau expansion of the lag edge (25); "
                 "the exact edge is fstar_exact"),
        Function("kF_star", design + ("M2", "k", "b", "T"),
                 (Output("kF_star", kf_star, "critical force feedback factor; +inf if every kF >= 0 is stable",
                         "V/N"),),
                 "(25), (14)", "Critical force feedback factor k_F* = f*/d1 in dimensional variables.",
                 constraints=needs_d2, approximation=LAG_TRUST + "; the exact edge is kF_star_exact"),
        Function("kF_star_asymptotic", design + ("M2", "k", "T"),
                 (Output("kF_star_asym", kf_star_asym.subs(expand_defs).subs(rho, definitions[rho]),
                         "small-T expansion of kF* at b = 0", "V/N"),),
                 "(27)", "Small-delay expansion of k_F* for an undamped sensor, derived from (26).",
                 domains={"T": "positive"}, constraints=needs_d2,
                 approximation="the small-T expansion of the lag edge (25); the exact edge is kF_star_exact"),
        Function("derived_parameters", design,
                 (Output("rho", raw[rho], "r/j", "m"),
                  Output("d1", raw[d1], "motor force per volt", "N/V"),
                  Output("d2", raw[d2], "motor damping", "N s/m"),
                  Output("M1", raw[M1], "reduced mass of arm and rotor", "kg")),
                 "(3), (8), (9)", "Derived drive quantities of section 3.2.", constraints=needs_d2),
        Function("dimensionless", design + ("M2", "k", "b", "T", "kF"),
                 tuple(Output(g.name, dimensional[g], f"dimensionless {g.name}") for g in groups),
                 "(14)-(15)", "Dimensionless parameters of (15) from the dimensional ones.",
                 constraints=needs_d2),
        Function("state_matrix", dimensionless_in,
                 (Output("A", realization.matrix,
                         "state matrix on the states (" + ", ".join(realization.states) + ")"),),
                 "(15)", "State matrix of (15) with the delayed feedback through a first-order lag state, "
                 "the cyclic coordinate removed.", domains={"tau": "positive"}, approximation=LAG_TRUST),
    ]
    for (m_, n_), (pc, _) in pade_polys.items():
        functions.append(Function(
            f"charpoly_pade{m_}{n_}", dimensionless_in,
            tuple(Output(f"a{i}", c, f"coefficient of lambda^{len(pc) - 1 - i}") for i, c in enumerate(pc)),
            "(17)", f"Characteristic polynomial of (15) with e^(-lambda tau) replaced by its Padé [{m_}/{n_}] "
            "approximant, the structural root removed.",
            approximation=f"Padé [{m_}/{n_}] of e^(-lambda tau); within 5 % of the exact edge only up to a delay "
            "that grows with the order (at the paper's alpha, mu: tau < 0.08 for [1/1], 0.25 for [2/2]; REPORT)"))
    functions += [
        Function("dde_matrices", ("alpha", "beta", "mu", "f"),
                 (Output("A0", a_0, "undelayed matrix on the states (" + ", ".join(exact.states) + ")"),
                  Output("A1", a_1, "matrix of the states delayed by tau")),
                 "(15)", "Exact delay system x' = A0 x + A1 x(t - tau) of (15), cyclic coordinate removed; "
                 "its rightmost roots come from derive.spectral."),
        Function("dsubdivision", ("alpha", "beta", "mu", "omega"),
                 (Output("f", curves.gain, "gain at which lambda = i omega is a root"),
                  Output("theta", curves.theta, "omega tau modulo 2 pi, in (0, 2 pi]"),
                  Output("tau0", curves.tau0, "smallest delay of the crossing; tau_k = tau0 + 2 pi k / omega")),
                 "(16)", "Exact stability boundary in the (tau, f) plane: the D-subdivision curves "
                 "(tau_k(omega), f(omega)) of det K(i omega) = 0."),
    ]
    functions.append(dsubdivision.form_function(exact_form, MODEL, "(16)"))

    # The exact boundary as generated functions (no eigenvalue solver): the nearest crossing
    # gain at a delay and the delay margin at a gain, dimensionless and dimensional.
    _, _, g_plus, omega_plus = CROSSING_SYMBOLS["gain"]
    tau_margin, omega_margin = CROSSING_SYMBOLS["delay"]
    rate = sp.simplify(dimensional[tau] / T)
    d1_value = raw[d1]
    groups_of = tuple(dimensional[g] for g in (alpha, beta, mu))
    exact_text = ("the exact delay e^(-lambda tau) of (16), by D-subdivision: no eigenvalue solver, every branch "
                  "tau_k(omega) = (theta + 2 pi k)/omega, lobes included")
    crossings = [
        Crossing("fstar_exact", ("alpha", "beta", "mu", "tau"), "gain", (alpha, beta, mu, tau),
                 (Output("fstar_exact", g_plus, "critical dimensionless gain: the smallest f > 0 at which a root "
                         "reaches the imaginary axis; +inf if none (tau = 0)"),
                  Output("omega_exact", omega_plus, "dimensionless frequency omega of the critical root i omega "
                         "(0 if none)")),
                 "(16)", "Upper edge of the stable gain interval [0, f*) under " + exact_text + ".",
                 {"parameter": "f", "upper": "fstar_exact"}, casadi_guess="omega_exact"),
        Crossing("kF_star_exact", design + ("M2", "k", "b", "T"), "gain", groups_of + (dimensional[tau],),
                 (Output("kF_star_exact", g_plus / d1_value, "critical force feedback factor: the smallest kF > 0 "
                         "at which a root reaches the imaginary axis; +inf if none (T = 0)", "V/N"),
                  Output("omega_star", omega_plus * rate, "angular frequency of the critical vibration (0 if none)",
                         "rad/s")),
                 "(16), (14)", "Critical force feedback factor k_F* = f*/d1 in dimensional variables under "
                 + exact_text + ".", {"parameter": "kF", "upper": "kF_star_exact"}, constraints=needs_d2,
                 casadi_guess="omega_star"),
        Crossing("tau_margin_exact", ("alpha", "beta", "mu", "f"), "delay", (alpha, beta, mu, f),
                 (Output("tau_margin", tau_margin, "delay margin: stable for 0 <= tau < tau_margin; +inf if stable "
                         "for every delay"),
                  Output("omega_margin", omega_margin, "dimensionless frequency of the root that crosses at "
                         "tau_margin (0 if none)")),
                 "(16)", "Delay margin at the gain f under " + exact_text + ".",
                 {"parameter": "tau", "upper": "tau_margin"}, casadi_guess="omega_margin"),
        Crossing("T_margin_exact", design + ("M2", "k", "b", "kF"), "delay", groups_of + (dimensional[f],),
                 (Output("T_margin", tau_margin / rate, "delay margin: stable for 0 <= T < T_margin; +inf if stable "
                         "for every delay", "s"),
                  Output("omega_margin", omega_margin * rate, "angular frequency of the root that crosses at "
                         "T_margin (0 if none)", "rad/s")),
                 "(16), (14)", "Delay margin at the force feedback factor kF in dimensional variables under "
                 + exact_text + ".", {"parameter": "T", "upper": "T_margin"}, constraints=needs_d2,
                 casadi_guess="omega_margin"),
    ]
    certificates = [
        *form_certificates,
        linear_pairs(SCALING, next(fn for fn in functions if fn.name == SCALING.function), MODEL),
        Certificate("(22)", "Delta2 > 0 for all positive alpha, beta, mu, f (tau = 0 is always stable)",
                    holds, evidence),
        Certificate("(17)", f"P5 = lambda^{zero_roots} P4 with P5 = (1 + lambda tau) K(lambda); "
                    "the structural root comes from the cyclic coordinate", zero_roots == 1,
                    f"{zero_roots} structural root(s) at lambda = 0; multiplier {multiplier}"),
        Certificate("(15)", "the state-space realization has exactly one structural zero eigenvalue",
                    removed == 1, f"{removed} kernel vector(s) of the state matrix removed"),
        Certificate("(15)", "det(lambda I - A0 - A1 e^(-lambda tau)) of the exact delay system is det K(lambda) "
                    "over lambda times a constant", removed_exact == 1 and not dde_factor.has(lam),
                    f"det K / (lambda det(...)) = {dde_factor}; {removed_exact} common kernel vector removed"),
        Certificate("(16)", "the D-subdivision form has no real crossing at lambda = 0 besides the structural root",
                    curves.static_gain == sp.oo, f"D(0) = {form.D.subs(lam, 0)}, N(0) = {form.N.subs(lam, 0)}"),
    ]
    stability = [
        StabilityMethod("lag", "hurwitz", "charpoly",
                        "e^{-lambda tau} -> 1/(1 + lambda tau); Liénard–Chipart conditions on P4 (17)-(18)",
                        excluded_roots=zero_roots, approximates="exact"),
        StabilityMethod("eig", "eigenvalues", "state_matrix",
                        "eigenvalues of a state-space realization of (15) with a first-order lag state",
                        excluded_roots=removed, approximates="exact"),
        *[StabilityMethod(f"pade{m_}{n_}", "hurwitz", f"charpoly_pade{m_}{n_}",
                          f"e^(-lambda tau) -> Padé [{m_}/{n_}]; Liénard–Chipart conditions",
                          excluded_roots=z_, approximates="exact") for (m_, n_), (_, z_) in pade_polys.items()],
        StabilityMethod("exact", "delay", "dde_matrices",
                        "exact delay: rightmost roots of (15) by spectral collocation and Newton refinement",
                        excluded_roots=removed_exact, delays=("tau",)),
    ]
    notation = {s_.name: s_ for s_ in (alpha, beta, mu, f, tau, m1, M2, JG, r, j, Mp, Mn, phi_n, Un, k, b, T, kF,
                                       rho, d1, d2, M1, l0, Fp, A_, B_, C_)}
    notation.update({"lam": lam, "J": M1 * rho**2})
    return Derivation(MODEL, formulas, [_accurate(fn) for fn in functions], list(PRINTED), certificates, stability,
                      notation, gain_delay=exact_form, crossings=crossings, scaling=SCALING)
