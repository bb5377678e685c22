"""The characteristic polynomial of the map A by its structure (with c_i = cos ω_i τ,
s_i = sin ω_i τ), checked against the transfer structure of each mode, and the
normalized Schur–Cohn conditions on it."""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ...symbolic import criteria
from .. import _two_dof as two_dof
from .accuracy import RTOL
from .parameters import MODEL
from .physics import Map


@dataclass(frozen=True)
class Polynomial:
    """det(zI - A) = z^zero_roots q(z) and its Schur–Cohn recursion."""

    cs: tuple            # c_1, c_2, s_1, s_2
    zero_roots: int      # structural roots z = 0
    q: sp.Expr           # q(z)
    structure_ok: bool   # q is the transfer structure's polynomial
    at_one: sp.Expr      # q(1)
    coeffs_tau: list     # the coefficients of q in τ and m, M, k, k_s
    c_sym: tuple         # symbols of those coefficients
    stable: sp.Expr      # the Schur–Cohn verdict
    margins: list        # the Schur–Cohn margins
    recursion: tuple     # definitions of the recursion
    omega_n2: sp.Expr    # ω_n2 in m, M, k, k_s
    a_phys: sp.Matrix    # A in m, M, k, k_s


def polynomial(ph: two_dof.Physics, mp: Map) -> Polynomial:
    """(26): the characteristic polynomial of A by its structure; the same from the transfer
    structure ξ_i = (1 − c_i)(z + 1)/(ω_i²(z² − 2 c_i z + 1)) a_i; its value at z = 1; and
    the Schur–Cohn conditions on its coefficients."""
    s = ph.symbols
    P = s["P"]
    om = (s["omega_n1"], s["omega_n2"])
    tau = MODEL.parameter("tau").symbol
    a_map = mp.a_map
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

    # The symbols replaced at once (xreplace): the keys are symbols absent from the values, so
    # this is what subs gives, without a pass over the tree per key.
    untrig = {v: k for k, v in trig.items()}
    coeffs_tau = [ci.xreplace(untrig).xreplace(ph.modal) for ci in coeffs]
    c_sym = sp.symbols(f"c0:{len(coeffs_tau)}", real=True)
    stable, margins, recursion = criteria.schur_cohn_conditions(c_sym, RTOL, "sc")
    omega_n2 = ph.modal_values(s["omega_n2"])
    a_phys = a_map.xreplace(ph.modal)
    return Polynomial(cs=cs, zero_roots=zero_roots, q=q, structure_ok=structure_ok, at_one=at_one,
                      coeffs_tau=coeffs_tau, c_sym=c_sym, stable=stable, margins=margins, recursion=recursion,
                      omega_n2=omega_n2, a_phys=a_phys)
