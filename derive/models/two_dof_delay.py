"""Force control with actuator dynamics under a continuous feedback delay τ.

R. R. Tóth, G. Stépán, "Erőszabályozás aktuátor dinamikájának figyelembevételével",
sections 2, 3.1 and 3.2. The physics of section 2 is derived in :mod:`._two_dof`; this
module adds the measured states ξ_m(t) = ξ(t − τ), η_m(t) = η(t − τ) and derives the
characteristic equation (18), its D-subdivision (19)–(20) from the real and imaginary
parts, the static boundary P = 0, the line P = 1, the no-delay result (17) and the
band rule of 3.2 (from the root sensitivities at P = 1).
"""
from __future__ import annotations

import sympy as sp

from ..domains import Range
from ..symbolic import charpoly, dsubdivision, mechanics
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
    StabilityMethod,
    TestPoints,
)
from . import _two_dof as two_dof

MODEL = ModelSpec(
    name="two_dof_delay",
    paper=two_dof.PAPER,
    title="Force control with actuator dynamics, continuous delay (Tóth, Stépán)",
    parameters=(Parameter("tau", "feedback delay", "s", domain="nonnegative", typical=(0.0, 0.5)), two_dof.GAIN,
                Parameter("n", "index of the D-subdivision curve (integer)", domain="nonnegative"),
                Parameter("omega", "angular frequency of the root iω on the boundary", "rad/s"),
                *two_dof.PHYSICAL),
)

# Valid points for the generic tests: omega = 100 rad/s stays below the asymptote sqrt(k/m) = 316 rad/s
# of (20); n is an integer.
TEST_POINTS = TestPoints(
    values=dict(tau=0.01, P=0.5, n=2.0, omega=100.0),
    ranges=dict(P=(-1.0, 3.0), n=[float(n) for n in range(20)]),
    violations={"omega != sqrt(k/m) (asymptote of (20))": [dict(omega=100.0, k=50000.0)],
                "n integer": [dict(n=1.5)]},
)

# Where the double results are accurate (tests/test_differential.py checks it against 50 digits):
# the physical parameters over 1e-3 … 1e3 times their values in (15), the gain within ±1e3,
# curve indices up to 1e3 and frequencies from 1e-3 to 1e6 rad/s.
RANGES = {"P": Range(-1e3, 1e3), "n": Range(0.0, 1e3), "omega": Range(1e-3, 1e6), **two_dof.RANGES}


def _accurate(rtol: float, inputs, scale: float = 0.0) -> Accuracy:
    return Accuracy(rtol, {n: RANGES[n] for n in inputs if n in RANGES}, scale=scale)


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


def derive() -> Derivation:
    """Section 3.2 from the shared physics (14) with ξ_m(t) = ξ(t − τ)."""
    ph = two_dof.physics()
    s = ph.symbols
    m, M, k, ks, P = (s[n] for n in ("m", "M", "k", "ks", "P"))
    om1, om2, d1, d2 = (s[n] for n in ("omega_n1", "omega_n2", "d1", "d2"))
    tau, n, omega = MODEL.symbols("tau", "n", "omega")
    lam, t = charpoly.LAMBDA, mechanics.TIME
    integer_n = sp.Symbol("n", integer=True, nonnegative=True)

    # (14) with the delayed measured states; (12) likewise in the physical coordinates.
    xi, eta, x, y = mechanics.coordinates("xi eta x y")
    omega_mat = sp.diag(om1**2, om2**2)
    modal_eq = (sp.Matrix([xi.diff(t, 2), eta.diff(t, 2)]) + omega_mat * sp.Matrix([xi, eta])
                + (P - 1) * ph.r_modal * sp.Matrix([mechanics.delayed(xi, tau), mechanics.delayed(eta, tau)]))
    phys_eq = (ph.mass * sp.Matrix([x.diff(t, 2), y.diff(t, 2)]) + ph.stiffness * sp.Matrix([x, y])
               + (P - 1) * ph.feedback * sp.Matrix([mechanics.delayed(x, tau), mechanics.delayed(y, tau)]))
    k_modal = charpoly.characteristic_matrix(list(modal_eq), [xi, eta])
    k_phys = charpoly.characteristic_matrix(list(phys_eq), [x, y])
    E = sp.exp(-lam * tau)

    def split(det):
        """det = D0(λ) + (P − 1) N(λ) e^{−λτ} + (P − 1)² Q(λ) e^{−2λτ}: D0, N, Q."""
        det = sp.expand(det)
        quad = sp.expand(det.coeff(sp.exp(-2 * lam * tau)))
        lin = sp.expand(det.coeff(E))
        return sp.expand(det - lin * E - quad * sp.exp(-2 * lam * tau)), sp.factor(lin / (P - 1)), quad

    d0_m, n_m, q_m = split(k_modal.det())
    d0_p, n_p, q_p = split(k_phys.det())

    # (18) on the imaginary axis, real and imaginary parts (ω > 0, τ ≥ 0, P real).
    on_axis = {lam: sp.I * omega}
    charfun_modal = sp.expand(k_modal.det().subs(on_axis))

    def parts(d0, nn):
        value = sp.expand(d0.subs(on_axis) + (P - 1) * nn.subs(on_axis) * sp.exp(-sp.I * omega * tau))
        re, im = (sp.expand(sp.expand_complex(e)) for e in value.as_real_imag())
        return re, im

    re_m, _ = parts(d0_m, n_m)
    re_p, im_p = parts(d0_p, n_p)
    # Im = −(P − 1) N(ω) sin ωτ: the factors give P = 1, N = 0 and sin ωτ = 0, i.e. (19).
    im_factors = [f for f, _ in sp.factor_list(im_p)[1]]
    tau_n = sp.solve(omega * tau - n * sp.pi, tau)[0]
    on_sin_zero = sp.sin(omega * tau_n.subs(n, integer_n))

    def gain(re):
        on_curve = sp.expand(re.subs(tau, integer_n * sp.pi / omega))
        (p_sol,) = sp.solve(on_curve, P)
        return sp.factor(sp.simplify(p_sol - 1)).subs(integer_n, n)

    p_n_modal = gain(re_m)
    p_n_phys = gain(re_p)
    p_n_value = 1 + p_n_phys

    # Zeros and asymptote of P(ω) − 1; static boundary D(0) = 0; P = 1 leaves D0 only.
    zeros = sp.solve(sp.expand(d0_p.subs(lam, sp.I * omega)), omega)
    (asym_sq,) = sp.solve(n_p.subs(lam, sp.I * omega), omega**2)
    den_modal = sp.fraction(sp.together(p_n_modal))[1]
    modal_asym = sp.solve(sp.expand(den_modal), omega**2)
    modal_asym_check = sp.simplify(ph.modal_values(modal_asym[0]) - k / m) == 0 if modal_asym else False
    static = sp.solve(sp.factor(k_phys.det().subs(lam, 0)), P)
    d0_zeros_modal = sp.factor(d0_m.subs(lam, sp.I * omega))

    # (17), τ = 0: D is quadratic in μ = λ²; both μ real and negative (roots on the imaginary
    # axis, marginal stability) iff the product D(0)/(m M) > 0, given sum < 0 and discriminant > 0.
    mu = sp.Symbol("mu")
    quadratic = sp.Poly(sp.expand(k_phys.det().subs(tau, 0)).subs(lam, sp.sqrt(mu)), mu)
    c2, c1, c0 = quadratic.all_coeffs()
    no_delay = sp.factor(c0 / (k * ks))
    mu_disc = sp.expand(c1**2 - 4 * c2 * c0)
    mu_squares = sp.expand((M * (k + ks) - P * ks * m)**2 + 4 * P * m * M * ks**2)

    # Band rule: Re dλ/dP at λ = iω_ni, P = 1 (dλ/dP = −∂D/∂P / ∂D/∂λ).
    D = d0_m + (P - 1) * n_m * E
    sensitivity = []
    for wi in (om1, om2):
        dl = (-sp.diff(D, P) / sp.diff(D, lam)).subs(P, 1).subs(lam, sp.I * wi)
        re_dl = sp.simplify(sp.expand_complex(sp.re(sp.expand(dl))))
        sensitivity.append(re_dl)
    band_rule = [sp.sign(e) for e in sensitivity]

    a0, a1 = two_dof.modal_state_matrices(ph)
    a0_phys, a1_phys = (ph.modal_values(a) for a in (a0, a1))
    physical = ("m", "M", "k", "ks")

    # The exact stable interval at a delay: (18) as D0(λ) + g e^{−λτ} N(λ), g = P − 1. At P = 1 the
    # roots are ±iω_n1, ±iω_n2 (certificate below) and every other root comes from Re λ = −∞, so the
    # stable interval next to P = 1 is on the side where both pairs move left (the band rule's
    # sensitivities) and ends at the nearest crossing gain on that side (P = 0 is the static one).
    g = sp.Symbol("g", real=True)
    exact_form, form_certificates = dsubdivision.gain_delay(
        dsubdivision.gain_delay_form(sp.expand(k_phys.det()).subs(P, g + 1), g), "P", 1, "tau", physical, "(18)")
    g_minus, _, g_plus, _ = CROSSING_SYMBOLS["gain"]
    s1, s2 = (ph.modal_values(e) for e in sensitivity)
    below, above = sp.And(s1 > 0, s2 > 0), sp.And(s1 < 0, s2 < 0)
    crossings = [
        Crossing("stable_P_exact", ("tau",) + physical, "gain", (m, M, k, ks, tau),
                 (Output("P_lo", sp.Piecewise((1 + g_minus, below), (sp.Float(1), True)),
                         "lower edge of the stable interval (P_lo, P_hi) next to P = 1 (P_lo = P_hi = 1: none)"),
                  Output("P_hi", sp.Piecewise((1 + g_plus, above), (sp.Float(1), True)),
                         "upper edge of the stable interval next to P = 1")),
                 "(18)-(20), 3.2", "Exact stable interval of the gain P at the delay tau: on the side of P = 1 "
                 "where Re d lambda/dP < 0 at both i omega_n1 and i omega_n2 (band rule), up to the nearest "
                 "crossing of (19)-(20) or the static boundary P = 0.",
                 {"parameter": "P", "lower": "P_lo", "upper": "P_hi"}, domains={"tau": "positive"}),
    ]
    off_asymptote = (Constraint(sp.Ne(k - m * omega**2, 0), "omega != sqrt(k/m) (asymptote of (20))"),
                     Constraint(sp.Eq(sp.Mod(n, 1), 0), "n integer"))
    functions = [
        two_dof.modal_function(ph),
        dsubdivision.form_function(exact_form, MODEL, "(18)", _accurate(1e-12, exact_form.parameters)),
        Function("d_subdivision", ("n", "omega") + physical,
                 (Output("tau", tau_n, "delay of the n-th D-subdivision curve (19)", "s"),
                  Output("P", p_n_value, "gain of the n-th D-subdivision curve (20)")),
                 "(19)-(20)", "Point of the n-th D-subdivision curve at frequency omega: a root i omega of (18) "
                 "at delay tau and gain P.", constraints=off_asymptote,
                 accuracy=_accurate(1e-9, ("n", "omega") + physical, scale=1.0)),
        Function("dde_matrices", ("P",) + physical,
                 (Output("A0", a0_phys, "undelayed state matrix on (xi, eta, xi', eta')", "1/s"),
                  Output("A1", a1_phys, "delayed state matrix: x' = A0 x + A1 x(t - tau)", "1/s")),
                 "(14)", "First-order form of (14) with xi_m(t) = xi(t - tau): x' = A0 x + A1 x(t - tau).",
                 accuracy=_accurate(1e-12, ("P",) + physical)),
    ]
    formulas = list(ph.formulas) + [
        Formula("charfun_modal", "(18)", "Characteristic function det(-omega^2 I + Omega + (P-1) R e^{-i omega tau})",
                charfun_modal),
        Formula("charfun_phys", "(18)", "The same in the physical coordinates: det(lambda^2 M + K + (P-1) B e^{-lambda tau})",
                sp.collect(sp.expand(k_phys.det()), E)),
        Formula("re_im", "(18)", "Real and imaginary parts on lambda = i omega (physical coordinates)", [re_p, im_p]),
        Formula("tau_n", "(19)", "sin(omega tau) = 0", tau_n),
        Formula("P_n_modal", "(20)", "P(omega) - 1 on the n-th curve, modal parameters", p_n_modal),
        Formula("P_n_phys", "(20)", "P(omega) - 1 on the n-th curve, physical parameters", p_n_phys),
        Formula("zeros", "(20)", "Zeros of P(omega) - 1 (omega > 0), modal form of the numerator", d0_zeros_modal),
        Formula("asymptote", "(20)", "Asymptote of P(omega): omega^2 where N(omega) = 0", asym_sq),
        Formula("static", "3.2", "Static boundary: D(0) = 0", static[0]),
        Formula("no_delay", "(17)", "tau = 0: lambda^2 both real and negative iff this is positive "
                "(D(0)/(k ks))", no_delay),
        Formula("band_rule", "3.2", "Signs of Re d lambda/dP at lambda = i omega_ni, P = 1", band_rule),
        Formula("sensitivity", "3.2", "Re d lambda/dP at lambda = i omega_ni, P = 1", sensitivity),
    ]
    certificates = list(ph.certificates) + form_certificates + [
        Certificate("(18)", "no e^{-2 lambda tau} term (R has rank one)", q_m == 0 and q_p == 0,
                    "coefficient of e^{-2 lambda tau} expands to 0"),
        Certificate("(18)", "the physical and modal characteristic functions agree up to det(Phi)^2 = 1/(m M)",
                    sp.simplify(ph.modal_values(sp.expand(k_modal.det())) - sp.expand(k_phys.det()) / (m * M)) == 0,
                    "simplified difference"),
        Certificate("(19)", "Im D(i omega) = -(P - 1) N(omega) sin(omega tau)",
                    sp.simplify(im_p + (P - 1) * n_p.subs(lam, sp.I * omega) * sp.sin(omega * tau)) == 0,
                    f"factors of Im: {', '.join(map(str, im_factors))}"),
        Certificate("(20)", "P(omega) - 1 vanishes at omega_n1, omega_n2",
                    sp.simplify(d0_zeros_modal - (om1**2 - omega**2) * (om2**2 - omega**2)) == 0,
                    f"numerator {d0_zeros_modal}; physical zeros {len(zeros)} roots of D0(i omega)"),
        Certificate("(20)", "the asymptote of the modal form is omega^2 = k/m", bool(modal_asym_check),
                    "denominator root in omega_n1, omega_n2, d1, d2 simplified with (13)"),
        Certificate("3.2", "P = 0 is the only gain with a root lambda = 0", static == [0], f"D(0) = {sp.factor(k_phys.det().subs(lam, 0))}"),
        Certificate("(17)", "tau = 0: the quadratic in lambda^2 has discriminant (M(k+ks) - P ks m)^2 "
                    "+ 4 P m M ks^2 and sum of roots -(M(k+ks) + P ks m)/(m M)",
                    sp.expand(mu_disc - mu_squares) == 0 and sp.simplify(c1 / c2 - (M * (k + ks) + P * ks * m) / (m * M)) == 0,
                    "so for P > 0 both lambda^2 are real and negative: marginal stability, no decay"),
        Certificate("(17)", "at P = 1 the roots are +-i omega_n1, +-i omega_n2 for every tau",
                    sp.simplify(D.subs(P, 1) - (lam**2 + om1**2) * (lam**2 + om2**2)) == 0,
                    "D(lambda) at P = 1 is (lambda^2 + omega_n1^2)(lambda^2 + omega_n2^2)"),
        Certificate("(19)", "sin(omega tau_n) = 0 for integer n", sp.simplify(on_sin_zero) == 0, str(on_sin_zero)),
    ]
    stability = [
        StabilityMethod("exact", "delay", "dde_matrices",
                        "characteristic roots of the DDE (14) with xi_m(t) = xi(t - tau) (derive.spectral)",
                        delays=("tau",)),
    ]
    notation = two_dof.notation(ph)
    notation.update({"tau": tau, "n": n, "omega": omega, "a1": sp.Symbol("a1", positive=True),
                     "a2": sp.Symbol("a2", positive=True), "eye": sp.eye, "det": lambda a: a.det(),
                     "Omega": omega_mat, "R": ph.r_modal, "sign": sp.sign, "sin": sp.sin})
    return Derivation(MODEL, formulas, functions, list(PRINTED), certificates, stability, notation,
                      gain_delay=exact_form, crossings=crossings)
