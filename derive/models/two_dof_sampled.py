"""Force control with actuator dynamics under sampling with zero-order hold and a
one-step delay.

R. R. Tóth, G. Stépán, "Erőszabályozás aktuátor dinamikájának figyelembevételével",
section 3.3. The physics of section 2 is derived in :mod:`._two_dof`; this module adds
the measured states (21) ξ_m(t) = ξ(t_{j−1}) on [t_j, t_{j+1}), the held input (22),
the piecewise solution (23), the matrices H_j, H_{j+1}, H_0 of (24) and the
6-dimensional map A = H_{j+1} H_j⁻¹ + H_0 (25)–(26); then the characteristic
polynomial of A by its structure and the Schur–Cohn conditions on it. The printed
formulas of section 2 are compared in ``two_dof_delay`` only (one errata entry each).
"""
from __future__ import annotations

import sympy as sp

from ..domains import Range
from ..symbolic import criteria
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
    StabilityMethod,
    TestPoints,
)
from . import _two_dof as two_dof

MODEL = ModelSpec(
    name="two_dof_sampled",
    paper=two_dof.PAPER,
    title="Force control with actuator dynamics, sampling with zero-order hold (Tóth, Stépán)",
    parameters=(Parameter("tau", "sampling period 1/f_s", "s", typical=(1e-5, 0.1)), two_dof.GAIN, *two_dof.PHYSICAL),
)

TEST_POINTS = TestPoints(values=dict(tau=0.01, P=0.5), ranges=dict(P=(-1.0, 3.0)))
"""Valid points for the generic tests of the generated functions."""

# Where the double results are accurate (tests/test_differential.py checks it against 50 digits):
# every physical parameter over 1e-3 … 1e3 times its value in (15), the sampling period from
# 1e-6 s to 10 s, the gain within ±1e3.
RANGES = {"tau": Range(1e-6, 10.0), "P": Range(-1e3, 1e3), **two_dof.RANGES}
# The phases omega_ni tau carry an absolute error of about 1e-16 omega_n2 tau: bounded by
# omega_n2 tau <= 1000 (at most 160 periods of the faster mode per sampling period).
# Worst measured at 1e5 log-uniform points (pytest -m slow): 1.5e-12 (coefficients of the
# characteristic polynomial, which the Schur-Cohn bounds take as their data error),
# 1.9e-12 (entries of A).
RTOL = 2e-12
MAP_RTOL = 1e-11
PHASES = 1000


FLOAT_P = Range(-10.0, 10.0)
FLOAT_PHASES = 10
"""The verdict's float domain: the error bounds of the Schur-Cohn recursion grow by 1/(1 - k^2)
per step and overflow float at larger gains or phases (at 21 of 300 seeded points of the double
domain); none of 2000 seeded points and of 339 corners of |P| <= 10, omega_n2 tau <= 10 raises
an exception (measured by calling the float build over candidate domains)."""


def _accuracy(omega_n2, joint: bool = False, note: str = "", rtol: float = RTOL, single: bool = False) -> Accuracy:
    """The accurate domain; ``single``: with the float build's narrower one (:data:`FLOAT_P`)."""
    tau = MODEL.parameter("tau").symbol
    bound = Constraint(omega_n2 * tau <= PHASES, f"omega_n2 tau <= {PHASES} (omega_n2 of (13) in m, M, k, ks)")
    narrow = Constraint(omega_n2 * tau <= FLOAT_PHASES, f"omega_n2 tau <= {FLOAT_PHASES}")
    return Accuracy(rtol, RANGES, (bound,), note, joint, float_ranges={"P": FLOAT_P} if single else {},
                    float_bounds=(narrow,) if single else ())

_ROWS = (
    "[0, 0, (P - 1)*omega_n1**2/d1**2, (P - 1)*omega_n2**2/(d1*d2), 0, 0]",
    "[0, 0, (P - 1)*omega_n1**2/(d1*d2), (P - 1)*omega_n2**2/d2**2, 0, 0]",
    "[(1 - cos(omega_n1*tau))/omega_n1**2, 0, cos(omega_n1*tau), 0, sin(omega_n1*tau)/omega_n1, 0]",
    "[0, (1 - cos(omega_n2*tau))/omega_n2**2, 0, cos(omega_n2*tau), 0, sin(omega_n2*tau)/omega_n2]",
    "[sin(omega_n1*tau)/omega_n1, 0, -omega_n1*sin(omega_n1*tau), 0, 0, cos(omega_n1*tau), 0]",
    "[0, sin(omega_n2*tau)/omega_n2, 0, -omega_n2*sin(omega_n2*tau), 0, cos(omega_n2*tau)]",
)
_SIGN = ("with (22), a_{j+1} = (1 - P) R xi(t_j): the diagonal entries of R enter with (1 - P); the printed "
         "row writes (P - 1) times the moduli of the entries of R, which flips the sign of the diagonal entry")
_NOTES = {0: _SIGN, 1: _SIGN, 4: "the printed row has 7 entries: a spurious 0 before cos(omega_n1 tau); without it "
                                "the row matches"}
# Section 2 and (16) are compared once, in two_dof_delay; here the print of 3.3.
PRINTED = (
    Printed("a_j", "(22)", "held input a_j in terms of xi(t_{j-1})", "(1 - P)*R*Matrix([xi_prev, eta_prev])", "a_j"),
) + tuple(Printed(f"A_row{i + 1}", "(26)", f"row {i + 1} of the map A", text, f"A_row{i + 1}", note=_NOTES.get(i, ""))
          for i, text in enumerate(_ROWS))


def derive() -> Derivation:
    """Section 3.3 from the shared physics (14) with the sampled measured states (21)."""
    ph = two_dof.physics()
    s = ph.symbols
    P = s["P"]
    om = (s["omega_n1"], s["omega_n2"])
    tau = MODEL.parameter("tau").symbol
    tj = sp.Symbol("t_j", real=True)
    t = sp.Symbol("t", real=True)

    # (22): a_j = (1 − P) R ξ(t_{j−1}), held on [t_j, t_{j+1}).
    xi_prev = sp.Matrix(sp.symbols("xi_prev eta_prev", real=True))
    a = sp.Matrix(sp.symbols("a1 a2", real=True))
    a_j = (1 - P) * ph.r_modal * xi_prev
    # (23): ξ_i(t) = a_i/ω_i² + C cos ω_i t + S sin ω_i t solves ξ_i'' + ω_i² ξ_i = a_i.
    c = sp.symbols("C1:5", real=True)
    modes = [a[i] / om[i]**2 + c[2 * i] * sp.cos(om[i] * t) + c[2 * i + 1] * sp.sin(om[i] * t) for i in range(2)]
    residual = [sp.simplify(q.diff(t, 2) + om[i]**2 * q - a[i]) for i, q in enumerate(modes)]
    unknowns = list(a) + list(c)

    def states_at(time):
        """(ξ, η, ξ', η') at ``time`` as rows over (a_1, a_2, C_1 … C_4)."""
        exprs = [q.subs(t, time) for q in modes] + [q.diff(t).subs(t, time) for q in modes]
        return sp.Matrix([[sp.expand(e).coeff(u) for u in unknowns] for e in exprs])

    # (24): H_j keeps a_j and gives the states at t_j; H_{j+1} gives the states at t_{j+1} (a row 0);
    # H_0 forms a_{j+1} = (1 − P) R ξ(t_j) from the state z_j.
    h_j = sp.Matrix.vstack(sp.eye(2).row_join(sp.zeros(2, 4)), states_at(tj))
    h_next = sp.Matrix.vstack(sp.zeros(2, 6), states_at(tj + tau))
    h_0 = sp.zeros(6, 6)
    h_0[0:2, 2:4] = (1 - P) * ph.r_modal
    # (25): z_{j+1} = A z_j with A = H_{j+1} H_j^{-1} + H_0 (independent of t_j).
    a_map = (h_next * h_j.inv() + h_0).applyfunc(lambda e: sp.simplify(sp.expand_trig(sp.expand(e))))
    autonomous = not a_map.has(tj)

    # Characteristic polynomial of A by its structure, with c_i = cos ω_i τ, s_i = sin ω_i τ.
    z = sp.Symbol("z")
    cs = sp.symbols("c_1 c_2 s_1 s_2", real=True)
    trig = {sp.cos(om[0] * tau): cs[0], sp.cos(om[1] * tau): cs[1],
            sp.sin(om[0] * tau): cs[2], sp.sin(om[1] * tau): cs[3]}
    pyth = {cs[2]**2: 1 - cs[0]**2, cs[3]**2: 1 - cs[1]**2}
    a_sym = a_map.subs(trig)
    charpoly = sp.expand(a_sym.charpoly(z).as_expr())
    charpoly = sp.expand(charpoly.subs(pyth))
    zero_roots = 0
    poly = sp.Poly(charpoly, z)
    coeffs = poly.all_coeffs()
    while coeffs[-1] == 0:
        coeffs.pop()
        zero_roots += 1
    coeffs = [sp.factor(ci) for ci in coeffs]
    q = sum(ci * z**(len(coeffs) - 1 - i) for i, ci in enumerate(coeffs))
    # The same polynomial from the transfer structure: ξ_i = (1 − c_i)(z + 1)/(ω_i²(z² − 2 c_i z + 1)) a_i.
    per_mode = [z**2 - 2 * cs[i] * z + 1 for i in range(2)]
    d1, d2 = s["d1"], s["d2"]
    structured = z * per_mode[0] * per_mode[1] - (1 - P) * (z + 1) * (
        (1 - cs[0]) / d1**2 * per_mode[1] + (1 - cs[1]) / d2**2 * per_mode[0])
    structure_ok = sp.expand(q - structured) == 0
    # At z = 1: q(1) = 4 (1 − c1)(1 − c2) [1 − (1 − P)(1/d1² + 1/d2²)] = 4 (1 − c1)(1 − c2) P.
    at_one = sp.factor(q.subs(z, 1))

    untrig = {v: k for k, v in trig.items()}
    coeffs_tau = [ph.modal_values(ci.subs(untrig)) for ci in coeffs]
    c_sym = sp.symbols(f"c0:{len(coeffs_tau)}", real=True)
    stable, margins, recursion = criteria.schur_cohn_conditions(c_sym, RTOL, "sc")
    omega_n2 = ph.modal_values(s["omega_n2"])
    a_phys = ph.modal_values(a_map)

    physical = ("m", "M", "k", "ks")
    functions = [
        two_dof.modal_function(ph),
        Function("map_matrix", ("tau", "P") + physical,
                 (Output("A", a_phys, "map z_{j+1} = A z_j on (a_1, a_2, xi, eta, xi', eta') at the samples"),),
                 "(25)-(26)", "The 6x6 map of one sampling period with zero-order hold and one-step delay.",
                 accuracy=_accuracy(omega_n2, rtol=MAP_RTOL)),
        Function("map_charpoly", ("tau", "P") + physical,
                 tuple(Output(f"c{i}", ci, f"coefficient of z^{len(coeffs_tau) - 1 - i}")
                       for i, ci in enumerate(coeffs_tau)),
                 "(26)", f"Characteristic polynomial of A divided by z^{zero_roots} (monic, degree "
                 f"{len(coeffs_tau) - 1}), leading coefficient first.", accuracy=_accuracy(omega_n2, joint=True)),
        Function("map_stable", ("tau", "P") + physical,
                 (Output("stable", stable, "1 if every eigenvalue of A is inside the unit circle, 0 if not"),
                  *[Output(f"margin{i + 1}", m_, f"Schur-Cohn margin 1 - k{i + 1}^2 (must be > 0; NaN where an "
                                                 "earlier margin is not decided positive)")
                    for i, m_ in enumerate(margins)]),
                 "(26)", "Stable/unstable test of the map without an eigenvalue solver: the normalized "
                 "Schur-Cohn (Jury) recursion on the characteristic polynomial of A, each margin with its "
                 "error bound.", definitions=tuple(zip(c_sym, coeffs_tau)) + recursion, accuracy=_accuracy(omega_n2, note="the verdict is decided correctly or undecided", single=True),
                 verdict="stable", gain="P"),
    ]
    formulas = list(ph.formulas) + [
        Formula("a_j", "(22)", "Held input", a_j),
        Formula("H_j", "(24)", "H_j (states at t_j from a_j and C_1..C_4)", h_j),
        Formula("H_next", "(24)", "H_{j+1} (states at t_{j+1})", h_next),
        Formula("H_0", "(24)", "H_0 (a_{j+1} from the states at t_j)", h_0),
        Formula("A", "(26)", "The map A = H_{j+1} H_j^{-1} + H_0", a_map),
        Formula("charpoly", "(26)", f"det(z I - A) / z^{zero_roots} with c_i = cos(omega_ni tau)", q),
        Formula("q_at_one", "(26)", "The characteristic polynomial at z = 1", at_one),
    ] + [Formula(f"A_row{i + 1}", "(26)", f"Row {i + 1} of A", list(a_map.row(i))) for i in range(6)]
    certificates = list(ph.certificates) + [
        Certificate("(23)", "(23) solves xi'' + Omega xi = a_j on [t_j, t_{j+1})", all(r == 0 for r in residual),
                    "substituted into (14) with the held input"),
        Certificate("(25)", "A = H_{j+1} H_j^{-1} + H_0 does not depend on t_j", autonomous,
                    "simplified with trigonometric expansion"),
        Certificate("(26)", f"det(zI - A) = z^{zero_roots} q(z) with q(z) = z p1 p2 - (1 - P)(z + 1)"
                    "((1 - c1) p2/d1^2 + (1 - c2) p1/d2^2), p_i = z^2 - 2 c_i z + 1",
                    structure_ok and zero_roots == 1, "expanded difference is zero"),
        Certificate("(26)", "q(1) = 4 (1 - c1)(1 - c2) P with 1/d1^2 + 1/d2^2 = 1: multiplier 1 only at P = 0 "
                    "(or c_i = 1)", sp.simplify(at_one.subs(d2, 1 / sp.sqrt(1 - 1 / d1**2))
                                                - 4 * (1 - cs[0]) * (1 - cs[1]) * P) == 0, str(at_one)),
    ]
    stability = [
        StabilityMethod("map", "map", "map_matrix", "spectral radius of the 6x6 map A of (25)-(26)"),
        StabilityMethod("schur", "schur", "map_charpoly",
                        "Schur-Cohn test of the characteristic polynomial of A (the structural multiplier 0 "
                        "factored out)"),
    ]
    notation = two_dof.notation(ph)
    notation.update({"tau": tau, "R": ph.r_modal, "xi_prev": xi_prev[0], "eta_prev": xi_prev[1],
                     "cos": sp.cos, "sin": sp.sin})
    return Derivation(MODEL, formulas, functions, list(PRINTED), certificates, stability, notation)
