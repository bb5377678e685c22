"""The certificates: section 2's, the gain–delay form's, then what the derivation proves
about (17)-(20) and 3.2, each with the evidence SymPy found."""
from __future__ import annotations

import sympy as sp

from ...symbolic import charpoly, zero
from ...symbolic.declarations import Certificate
from .parameters import MODEL
from .steps import Steps


def certificates(r: Steps) -> list[Certificate]:
    """The certificates of section 2, the gain-delay form, (17)-(20) and 3.2."""
    ph, cv, bd = r.ph, r.cv, r.bd
    s = ph.symbols
    m, M, k, ks, P, om1, om2 = (s[n] for n in ("m", "M", "k", "ks", "P", "omega_n1", "omega_n2"))
    tau, omega = MODEL.symbols("tau", "omega")
    lam = charpoly.LAMBDA
    form_certificates, det_modal, det_phys = r.ex.form_certificates, r.ch.det_modal, r.ch.det_phys
    (_, _, q_m), (_, n_p, q_p) = r.ch.modal, r.ch.phys
    im_p, im_factors, d0_zeros_modal, zeros = cv.im_p, cv.im_factors, cv.d0_zeros_modal, cv.zeros
    modal_asym_check, static, on_sin_zero = cv.modal_asym_check, cv.static, cv.on_sin_zero
    mu_disc, mu_squares, (c2, c1, _), D = bd.mu_disc, bd.mu_squares, bd.quadratic, bd.D
    return list(ph.certificates) + form_certificates + [
        Certificate("(18)", "no e^{-2 lambda tau} term (R has rank one)", q_m == 0 and q_p == 0,
                    "coefficient of e^{-2 lambda tau} expands to 0"),
        Certificate("(18)", "the physical and modal characteristic functions agree up to det(Phi)^2 = 1/(m M)",
                    zero.vanishes_with_square_roots(ph.modal_values(sp.expand(det_modal))
                                                    - sp.expand(det_phys) / (m * M)),
                    "simplified difference"),
        Certificate("(19)", "Im D(i omega) = -(P - 1) N(omega) sin(omega tau)",
                    zero.is_zero(im_p + (P - 1) * n_p.subs(lam, sp.I * omega) * sp.sin(omega * tau)),
                    f"factors of Im: {', '.join(map(str, im_factors))}"),
        Certificate("(20)", "P(omega) - 1 vanishes at omega_n1, omega_n2",
                    zero.is_zero(d0_zeros_modal - (om1**2 - omega**2) * (om2**2 - omega**2)),
                    f"numerator {d0_zeros_modal}; physical zeros {len(zeros)} roots of D0(i omega)"),
        Certificate("(20)", "the asymptote of the modal form is omega^2 = k/m", bool(modal_asym_check),
                    "denominator root in omega_n1, omega_n2, d1, d2 simplified with (13)"),
        Certificate("3.2", "P = 0 is the only gain with a root lambda = 0", static == [0],
                    f"D(0) = {sp.factor(det_phys.subs(lam, 0))}"),
        Certificate("(17)", "tau = 0: the quadratic in lambda^2 has discriminant (M(k+ks) - P ks m)^2 "
                    "+ 4 P m M ks^2 and sum of roots -(M(k+ks) + P ks m)/(m M)",
                    sp.expand(mu_disc - mu_squares) == 0
                    and zero.is_zero(c1 / c2 - (M * (k + ks) + P * ks * m) / (m * M)),
                    "so for P > 0 both lambda^2 are real and negative: marginal stability, no decay"),
        Certificate("(17)", "at P = 1 the roots are +-i omega_n1, +-i omega_n2 for every tau",
                    zero.is_zero(D.subs(P, 1) - (lam**2 + om1**2) * (lam**2 + om2**2)),
                    "D(lambda) at P = 1 is (lambda^2 + omega_n1^2)(lambda^2 + omega_n2^2)"),
        Certificate("(19)", "sin(omega tau_n) = 0 for integer n", zero.is_zero(on_sin_zero), str(on_sin_zero)),
    ]
