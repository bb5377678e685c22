"""The physics of 3.2: the shared equations (12) and (14) of section 2 with the measured
states delayed, ξ_m(t) = ξ(t − τ), and their characteristic function (18) split by
powers of e^{−λτ}."""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ...symbolic import charpoly, mechanics
from .. import _two_dof as two_dof
from .parameters import MODEL


@dataclass(frozen=True)
class Characteristic:
    """(18) in the modal and in the physical coordinates."""

    omega_mat: sp.Matrix  # Ω = diag(ω_n1², ω_n2²)
    k_modal: sp.Matrix   # characteristic matrix of (14) with the delay
    k_phys: sp.Matrix    # the same of (12)
    det_modal: sp.Expr   # det k_modal, computed once (every later step takes this one)
    det_phys: sp.Expr    # det k_phys
    modal: tuple         # D0, N, Q of det k_modal
    phys: tuple          # D0, N, Q of det k_phys


def characteristic(ph: two_dof.Physics) -> Characteristic:
    """(14) with the delayed measured states; (12) likewise in the physical coordinates;
    each determinant as D0(λ) + (P − 1) N(λ) e^{−λτ} + (P − 1)² Q(λ) e^{−2λτ}."""
    s = ph.symbols
    P, om1, om2 = s["P"], s["omega_n1"], s["omega_n2"]
    tau = MODEL.parameter("tau").symbol
    lam, t = charpoly.LAMBDA, mechanics.TIME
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

    det_modal, det_phys = k_modal.det(), k_phys.det()
    return Characteristic(omega_mat=omega_mat, k_modal=k_modal, k_phys=k_phys, det_modal=det_modal,
                          det_phys=det_phys, modal=split(det_modal), phys=split(det_phys))


def state_matrices(ph: two_dof.Physics) -> tuple[sp.Matrix, sp.Matrix]:
    """(14) with ξ_m(t) = ξ(t − τ) as x' = A0 x + A1 x(t − τ), in the physical parameters."""
    a0, a1 = two_dof.modal_state_matrices(ph)
    return tuple(ph.modal_values(a) for a in (a0, a1))
