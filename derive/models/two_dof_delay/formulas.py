"""The derived formulas that REPORT.md shows and the printed formulas are compared with,
and the notation in which the printed formulas are read."""
from __future__ import annotations

import sympy as sp

from ...symbolic import charpoly
from ...symbolic.declarations import Formula
from .. import _two_dof as two_dof
from .parameters import MODEL
from .steps import Steps


def formulas(r: Steps) -> list[Formula]:
    """Section 2's formulas, then those of (17)-(20) and 3.2."""
    ph, cv, bd = r.ph, r.cv, r.bd
    tau = MODEL.parameter("tau").symbol
    E = sp.exp(-charpoly.LAMBDA * tau)
    charfun_modal, det_phys, re_p, im_p, tau_n = cv.charfun_modal, r.ch.det_phys, cv.re_p, cv.im_p, cv.tau_n
    p_n_modal, p_n_phys, d0_zeros_modal, asym_sq, static = cv.p_n_modal, cv.p_n_phys, cv.d0_zeros_modal, \
        cv.asym_sq, cv.static
    no_delay, band_rule, sensitivity = bd.no_delay, bd.band_rule, bd.sensitivity
    return list(ph.formulas) + [
        Formula("charfun_modal", "(18)", "Characteristic function det(-omega^2 I + Omega + (P-1) R e^{-i omega tau})",
                charfun_modal),
        Formula("charfun_phys", "(18)",
                "The same in the physical coordinates: det(lambda^2 M + K + (P-1) B e^{-lambda tau})",
                sp.collect(sp.expand(det_phys), E)),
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


def notation(r: Steps) -> dict:
    """The symbols of the paper by name, for parsing the printed formulas."""
    ph = r.ph
    tau, n, omega = MODEL.symbols("tau", "n", "omega")
    omega_mat = r.ch.omega_mat
    notation = two_dof.notation(ph)
    notation.update({"tau": tau, "n": n, "omega": omega, "a1": sp.Symbol("a1", positive=True),
                     "a2": sp.Symbol("a2", positive=True), "eye": sp.eye, "det": lambda a: a.det(),
                     "Omega": omega_mat, "R": ph.r_modal, "sign": sp.sign, "sin": sp.sin})
    return notation
