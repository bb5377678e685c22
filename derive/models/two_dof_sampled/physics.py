"""The physics of 3.3: the measured states (21) ξ_m(t) = ξ(t_{j−1}) on [t_j, t_{j+1}),
the held input (22), the piecewise solution (23) of (14), the matrices H_j, H_{j+1}, H_0
of (24) and the 6-dimensional map A = H_{j+1} H_j⁻¹ + H_0 of (25)–(26)."""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ...symbolic import zero
from .. import _two_dof as two_dof
from .parameters import MODEL


@dataclass(frozen=True)
class Map:
    """The map of one sampling period."""

    xi_prev: sp.Matrix   # ξ(t_{j−1}), η(t_{j−1})
    a_j: sp.Matrix       # the held input (22)
    modes: sp.Matrix     # the solution (23) on [t_j, t_{j+1}) with the constants C_1 … C_4
    residual: list       # (23) substituted into ξ_i'' + ω_i² ξ_i = a_i
    step: sp.Matrix      # the map z_j -> z_{j+1} from the initial value problem on one interval, for (25)
    h_j: sp.Matrix       # H_j of (24)
    h_next: sp.Matrix    # H_{j+1}
    h_0: sp.Matrix       # H_0
    det_h_j: sp.Expr     # det H_j with sin² + cos² = 1 (not 0: H_j is invertible)
    a_map: sp.Matrix     # A of (25)-(26)
    autonomous: bool     # A does not depend on t_j
    names: dict          # the symbols of (23) by the paper's names: a1, a2, C1 … C4, t


def sampled_map(ph: two_dof.Physics) -> Map:
    """(21)-(25): the held input, the solution on one sampling interval and the map A."""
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
    # (23): the general solution of ξ_i'' + ω_i² ξ_i = a_i (14) with the held input, its two constants
    # named C_{2i-1}, C_{2i} after the cosine and the sine they multiply.
    c = sp.symbols("C1:5", real=True)
    mode = sp.Function("mode")
    modes, generals = [], []
    for i in range(2):
        general = sp.dsolve(mode(t).diff(t, 2) + om[i]**2 * mode(t) - a[i], mode(t)).rhs
        constants = sorted(general.free_symbols - {t, a[i], om[i]}, key=str)
        names = {k: c[2 * i] if general.coeff(k).has(sp.cos) else c[2 * i + 1] for k in constants}
        modes.append(general.subs(names))
        generals.append((general, constants))
    # Expanded, q'' + ω² q − a is 0 term by term (the sines and cosines of q'' and ω² q cancel).
    residual = [sp.expand(q.diff(t, 2) + om[i]**2 * q - a[i]) for i, q in enumerate(modes)]
    unknowns = list(a) + list(c)

    def states_at(time):
        """(ξ, η, ξ', η') at ``time`` as rows over (a_1, a_2, C_1 … C_4)."""
        exprs = [q.subs(t, time) for q in modes] + [q.diff(t).subs(t, time) for q in modes]
        return sp.Matrix([[sp.expand(e).coeff(u) for u in unknowns] for e in exprs])

    # For (25): the map z_j -> z_{j+1} from the initial value problem on [t_j, t_{j+1}] with the states
    # at t_j, without H: xi_i(t_j + tau) and its rate, and a_{j+1} = (1 - P) R xi(t_j) by (22).
    z = sp.symbols("z1:7", real=True)
    ends = []
    for i, (general, constants) in enumerate(generals):
        ivp = _initial_value(general.subs(a[i], z[i]), constants, t, tj, (z[2 + i], z[4 + i]))
        ends.append((ivp.subs(t, tj + tau), ivp.diff(t).subs(t, tj + tau)))
    # The coefficients, with sin²(ω_i t_j) = 1 − cos²(ω_i t_j), cancelled (the forms simplify gives, 7x cheaper).
    z_next = [*((1 - P) * ph.r_modal * sp.Matrix(z[2:4])), ends[0][0], ends[1][0], ends[0][1], ends[1][1]]
    pythagoras = {sp.sin(w * tj)**2: 1 - sp.cos(w * tj)**2 for w in om}
    step = sp.Matrix([[sp.factor_terms(sp.cancel(e.coeff(u).subs(pythagoras))) for u in z]
                      for e in (sp.expand(sp.expand_trig(sp.expand(e))) for e in z_next)])

    # (24): H_j keeps a_j and gives the states at t_j; H_{j+1} gives the states at t_{j+1} (a row 0);
    # H_0 forms a_{j+1} = (1 − P) R ξ(t_j) from the state z_j.
    h_j = sp.Matrix.vstack(sp.eye(2).row_join(sp.zeros(2, 4)), states_at(tj))
    h_next = sp.Matrix.vstack(sp.zeros(2, 6), states_at(tj + tau))
    h_0 = sp.zeros(6, 6)
    h_0[0:2, 2:4] = (1 - P) * ph.r_modal
    # (25): z_{j+1} = A z_j with A = H_{j+1} H_j^{-1} + H_0. A is the step, without inverting H_j: every
    # entry of (step − H_0) H_j − H_{j+1} reduces to 0 by sin² + cos² = 1 and det H_j, reduced the same
    # way, is not 0 (a proof; ValueError otherwise); the step is free of t_j.
    det_raw = h_j.det()
    det_h = sp.factor_terms(sp.cancel(sp.expand(det_raw).subs(pythagoras)))
    if not (det_h.is_nonzero and zero.vanishes_by_pythagoras(det_raw - det_h)
            and all(zero.vanishes_by_pythagoras(e) for e in (step - h_0) * h_j - h_next)):
        raise ValueError("A = H_{j+1} H_j^{-1} + H_0 is not the map of the initial value problem")
    a_map = step
    autonomous = not a_map.has(tj)
    return Map(xi_prev=xi_prev, a_j=a_j, modes=sp.Matrix(modes), residual=residual, step=step, h_j=h_j,
               h_next=h_next, h_0=h_0, det_h_j=det_h, a_map=a_map, autonomous=autonomous,
               names={"a1": a[0], "a2": a[1], **{str(ci): ci for ci in c}, "t": t})


def _initial_value(general: sp.Expr, constants: list, t: sp.Symbol, start: sp.Symbol, values: tuple) -> sp.Expr:
    """The solution of the initial value problem x(start) = values[0], x'(start) = values[1] from the
    general solution of a second-order ODE: its ``constants`` solved from those two conditions, as
    ``dsolve(..., ics=...)`` solves them (the same equations, the same ``solve``; without classifying
    the ODE again)."""
    conditions = [sp.Eq(values[0], general.subs(t, start)), sp.Eq(values[1], general.diff(t).subs(t, start))]
    return general.subs(sp.solve(conditions, constants, dict=True)[0])
