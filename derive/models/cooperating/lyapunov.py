"""Section 3.1: position control without delay (k_F = 0, T = 0), the matrices of (13)
and the Lyapunov function V whose rate along (13) is -y'^T K_V y'."""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ...symbolic import charpoly, criteria, mechanics, zero
from .parameters import MODEL


@dataclass(frozen=True)
class Lyapunov:
    """The matrices of (13) and what the certificates of 3.1 check."""

    M: sp.Matrix         # mass matrix
    KV: sp.Matrix        # damping matrix
    Kp: sp.Matrix        # stiffness matrix
    linear: bool         # (13) holds with no remainder
    rate_ok: bool        # dV/dt = -y'^T K_V y'
    checks: dict         # "M", "Kp", "KV" -> [(holds, evidence)] of their principal minors
    singular: sp.Expr    # det K_p at k_p1 = k_p2 = 0


def lyapunov(deviation, signals) -> Lyapunov:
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
    rate_ok = zero.is_zero(rate + (y.diff(t).T * damping * y.diff(t))[0])
    positive = {s_: sp.Symbol(s_.name, positive=True) for s_ in stiffness.free_symbols}
    checks = {
        "M": [criteria.all_terms_positive(m) for m in criteria.leading_principal_minors(mass)],
        "Kp": [criteria.all_terms_positive(m.subs(positive)) for m in criteria.leading_principal_minors(stiffness)],
        "KV": [criteria.all_terms_nonnegative(m) for m in criteria.principal_minors(damping)],
    }
    gains = MODEL.symbols("kp1", "kp2")
    singular = sp.expand(charpoly.expanded_determinant(stiffness).subs({g: 0 for g in gains}))
    return Lyapunov(M=mass, KV=damping, Kp=stiffness, linear=rest == sp.zeros(3, 1), rate_ok=rate_ok, checks=checks,
                    singular=singular)
