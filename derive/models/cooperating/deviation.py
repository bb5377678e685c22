"""From the equations of motion to characteristic matrices: the stationary regime of
2.2, the deviation system (11)–(12) with the first-order model and with the exact
delay, and the equal manipulators of 3.2, (14)–(15)."""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ...symbolic import charpoly, mechanics
from ...symbolic.delay import LAG
from .parameters import MODEL, SYMMETRIC, UNEQUAL
from .physics import Physics


@dataclass(frozen=True)
class Stationary:
    """The stationary regime with F1 = F_p, solved for the programmed position x_p2."""

    voltages: tuple      # the stationary U1, U2
    at_rest: dict        # signal -> its stationary value
    relation: sp.Expr    # x_p2 - x_p1
    f2: sp.Expr          # the force F2 there
    programmed: dict     # x_p2 -> its value


@dataclass(frozen=True)
class Deviation:
    """The deviation system (11)-(12) and its characteristic matrices on (x, x1, x2, U1, U2)."""

    lag: list            # deviation equations, first-order model
    k_lag: sp.Matrix     # its characteristic matrix
    k_exact: sp.Matrix   # the same with the exact delay
    lag_is_model: bool   # the first-order rows are the exact rows with e^(-lambda T_i) -> 1/(1 + lambda T_i)
    f8: sp.Poly          # det k_lag in lambda


@dataclass(frozen=True)
class Equal:
    """Equal manipulators in the table's quantities (d_1 = C1/rho, d_2 = C2/rho^2, M = J/rho^2)."""

    k14: sp.Matrix       # characteristic matrix (14)-(15), first-order model
    k14_exact: sp.Matrix  # the same with the exact delay
    xp_relation: sp.Expr  # x_p2 - x_p1 with l = l1 = l2
    same: dict           # the unequal parameters -> the table's quantities


def stationary(ph: Physics) -> Stationary:
    """2.2: rest with F1 = F_p (then F2 = -F_p), solved for the programmed x_p2."""
    t = mechanics.TIME
    x, x1, x2, U1, U2 = ph.signals
    xp1, xp2 = ph.xp
    X, X1, X2, u1, u2 = sp.symbols("X X1 X2 u1 u2")
    ansatz = {x: X + 0 * t, x1: X1 + 0 * t, x2: X2 + 0 * t, U1: u1 + 0 * t, U2: u2 + 0 * t}
    F1, F2 = ph.forces
    motion = mechanics.stationary_motion(ph.eom + ph.lagged + [F1 - ph.Fp], ansatz, [X, X1, X2, u1, u2, xp2])
    at_rest = {q: value.subs(motion) for q, value in ansatz.items()}
    relation = sp.expand(motion[xp2] - xp1)
    f2 = _simplified(mechanics.apply_signals(F2, at_rest))
    return Stationary(voltages=(motion[u1], motion[u2]), at_rest=at_rest, relation=relation, f2=f2,
                      programmed={xp2: motion[xp2]})


def _simplified(expr):
    """``sp.simplify(expr)`` of a rational function: its cancelled form where that is one
    rational number times integer powers of symbols (SymPy's canonical product, the only
    form ``simplify`` can return for that value), ``simplify`` otherwise."""
    cancelled = sp.cancel(expr)
    factors = sp.Mul.make_args(cancelled.as_coeff_Mul()[1])
    if cancelled.as_coeff_Mul()[0].is_Rational and all(
            f == 1 or f.as_base_exp()[0].is_Symbol and f.as_base_exp()[1].is_Integer for f in factors):
        return cancelled
    return sp.simplify(expr)


def deviation(ph: Physics, st: Stationary) -> Deviation:
    """(11)-(12): deviations from the stationary regime, with the first-order model (9) and
    with the exact delay (7); their characteristic matrices and det of the first."""
    lam = charpoly.LAMBDA
    T1, T2 = MODEL.symbols("T1", "T2")
    dev_lag = mechanics.deviation_equations([e.subs(st.programmed) for e in ph.eom + ph.lagged], st.at_rest)
    dev_exact = mechanics.deviation_equations([e.subs(st.programmed) for e in ph.eom + ph.exact], st.at_rest)
    unknowns = list(ph.signals)
    k_lag = charpoly.characteristic_matrix(dev_lag, unknowns)
    k_exact = charpoly.characteristic_matrix(dev_exact, unknowns)
    lag_rows = [sp.cancel(charpoly.replace_delays(k_exact[i, :], LAG) * (1 + lam * T_) - k_lag[i, :])
                for i, T_ in ((3, T1), (4, T2))]
    lag_is_model = all(r == sp.zeros(1, 5) for r in lag_rows) and k_exact[:3, :] == k_lag[:3, :]
    f8 = charpoly.determinant_polynomial(k_lag, lam)
    return Deviation(lag=dev_lag, k_lag=k_lag, k_exact=k_exact, lag_is_model=lag_is_model, f8=f8)


def equal(ph: Physics, st: Stationary, dev: Deviation) -> Equal:
    """3.2, (14)-(15): equal manipulators in the table's quantities."""
    (_, M1, M2, k1, k2, b1, b2, d11, d12, d21, d22, kp1, kp2, kV1, kV2, kF1, kF2, T1, T2) = MODEL.symbols(*UNEQUAL)
    C1, C2, rho, J, k, _, b, kV, kF, kp, T = MODEL.symbols(*SYMMETRIC)
    l1, l2 = ph.lengths
    same = {M1: J / rho**2, M2: J / rho**2, k1: k, k2: k, b1: b, b2: b, d11: C1 / rho, d12: C1 / rho,
            d21: C2 / rho**2, d22: C2 / rho**2, kp1: kp, kp2: kp, kV1: kV, kV2: kV, kF1: kF, kF2: kF, T1: T, T2: T}
    return Equal(k14=dev.k_lag.subs(same), k14_exact=dev.k_exact.subs(same),
                 xp_relation=sp.expand(st.relation.subs(same).subs(l2, l1)), same=same)
