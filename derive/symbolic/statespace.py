"""First-order state-space realizations of characteristic matrices: with every
delayed signal through a first-order lag (an ODE), or exact as a retarded delay
system x' = A0 x + Σ A_i x(t − τ_i); and the removal of structural zero
eigenvalues (cyclic coordinates). Knows no model."""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .charpoly import LAMBDA, delays_in


@dataclass(frozen=True)
class Realization:
    """x' = A x + Σ A_i x(t − τ_i) with named states; ``delayed`` holds the pairs
    (A_i, τ_i) and is empty for an ODE."""

    matrix: sp.Matrix
    states: tuple[str, ...]
    delayed: tuple[tuple[sp.Matrix, sp.Expr], ...] = ()


def _orders(undelayed: sp.Matrix, lam) -> list[int]:
    n = undelayed.shape[0]
    return [max(sp.degree(undelayed[i, j], lam) for i in range(n) if undelayed[i, j] != 0) for j in range(n)]


def _split_row(poly_row, order, states, lam, unknowns, delayed=False):
    """Coefficients of a row of polynomials on the top derivatives q_j^(order_j)
    and on the states (q_j^(k), k < order_j)."""
    top = [sp.Integer(0)] * len(order)
    state = [sp.Integer(0)] * len(states)
    for j, p in enumerate(poly_row):
        for (k,), c in sp.Poly(p, lam).terms():
            if c == 0:
                continue
            if k < order[j]:
                state[states.index((j, k))] += c
            elif delayed or k > order[j]:
                what = "a derivative of order" if order[j] else "the algebraic signal, order"
                raise ValueError(f"{what} {k} of {unknowns[j]} under a delay: not a retarded system")
            else:
                top[j] += c
    return top, state


def delay_realization(matrix: sp.Matrix, unknowns: list[str], lam=LAMBDA) -> Realization:
    """The retarded delay system x' = A0 x + Σ A_i x(t − τ_i) whose solutions are
    those of K(λ) q = 0, K holding factors e^{−λτ_i}.

    A signal whose highest undelayed derivative is of order d ≥ 1 contributes the
    states q, q', …, q^(d−1); a signal of order 0 is algebraic and is eliminated.
    Delayed terms may hold only states (lower derivatives), else ValueError (the
    system would be neutral). det(λI − A0 − Σ A_i e^{−λτ_i}) is det K(λ) over a
    constant factor."""
    n = matrix.shape[0]
    entries = matrix.applyfunc(sp.expand)
    delays = delays_in(entries, lam)
    factors = [sp.exp(-lam * tau) for tau in delays]
    parts = [entries.applyfunc(lambda e, x=x: e.coeff(x)) for x in factors]
    undelayed = entries - sum((p * x for p, x in zip(parts, factors)), sp.zeros(n, n))
    undelayed = undelayed.applyfunc(sp.expand)
    order = _orders(undelayed, lam)
    states = [(j, k) for j in range(n) for k in range(order[j])]
    tops, now = zip(*[_split_row(list(undelayed[i, :]), order, states, lam, unknowns) for i in range(n)])
    jac = sp.Matrix(tops)
    solved = [-jac.LUsolve(sp.Matrix(now))]
    for part in parts:
        rows = [_split_row(list(part[i, :]), order, states, lam, unknowns, delayed=True)[1] for i in range(n)]
        solved.append(-jac.LUsolve(sp.Matrix(rows)))
    dim = len(states)
    mats = [sp.zeros(dim, dim) for _ in solved]
    for s, (j, k) in enumerate(states):
        if k + 1 < order[j]:
            mats[0][s, states.index((j, k + 1))] = 1
        else:
            for m, sol in zip(mats, solved):
                m[s, :] = sol[j, :]
    mats = [m.applyfunc(sp.cancel) for m in mats]
    names = tuple(unknowns[j] + "'" * k for j, k in states)
    return Realization(mats[0], names, tuple(zip(mats[1:], delays)))


def lag_realization(matrix: sp.Matrix, unknowns: list[str], lam=LAMBDA) -> Realization:
    """State matrix of the equations K(λ) q = 0 with each delayed signal
    w(t − τ) = e^{−λτ} w replaced by a lag state z, τ z' + z = w.

    Signals whose highest derivative is of order d ≥ 1 contribute d states
    (q, q', …); signals of order 0 are algebraic and are eliminated.
    """
    n = matrix.shape[0]
    undelayed = sp.zeros(n, n)
    lagged = []  # (row, tau, [q_ij(λ)])
    for i in range(n):
        row = [sp.expand(matrix[i, j]) for j in range(n)]
        for tau in delays_in(sp.Tuple(*row), lam):
            e = sp.exp(-lam * tau)
            lagged.append((i, tau, [r.coeff(e) for r in row]))
            row = [sp.expand(r - r.coeff(e) * e) for r in row]
        for j in range(n):
            undelayed[i, j] = row[j]
    order = _orders(undelayed, lam)
    states = [(j, k) for j in range(n) for k in range(order[j])]
    lags = list(range(len(lagged)))
    tops = [(j, order[j]) for j in range(n)]
    names = [unknowns[j] + "'" * k for j, k in states] + [f"z{m + 1}" for m in lags]
    dim = len(states) + len(lags)

    def split(poly_row):
        """Coefficients on the tops and the states, with zeros for the lag states."""
        top, state = _split_row(poly_row, order, states, lam, unknowns)
        pad = [sp.Integer(0)] * len(lags)
        return top + pad, state + pad

    top_rows, state_rows = [], []
    for i in range(n):
        top, state = split([undelayed[i, j] for j in range(n)])
        for m, (row, _, _) in enumerate(lagged):
            if row == i:
                state[len(states) + m] += 1
        top_rows.append(top)
        state_rows.append(state)
    for m, (_, tau, q) in enumerate(lagged):
        top, state = split(q)
        top = [-c for c in top]
        state = [-c for c in state]
        top[n + m] += tau
        state[len(states) + m] += 1
        top_rows.append(top)
        state_rows.append(state)
    jac = sp.Matrix(top_rows)
    solved = -jac.LUsolve(sp.Matrix(state_rows))
    a = sp.zeros(dim, dim)
    for s, (j, k) in enumerate(states):
        if k + 1 < order[j]:
            a[s, states.index((j, k + 1))] = 1
        else:
            a[s, :] = solved[tops.index((j, order[j])), :]
    for m in lags:
        a[len(states) + m, :] = solved[n + m, :]
    return Realization(a.applyfunc(sp.cancel), tuple(names))


def remove_structural_zeros(real: Realization) -> tuple[Realization, int]:
    """Quotient out the common kernel of A and every A_i that exists for every
    parameter value (a cyclic coordinate: a constant x = v solves the system for all
    delays). With A v = 0, A_i v = 0 and v_p ≠ 0, the coordinates y = L x with
    L = E − (E v / v_p) e_pᵀ (E: the identity without row p) satisfy
    y' = L A Eᵀ y + Σ L A_i Eᵀ y(t − τ_i), and the characteristic roots are those of
    the full system without one zero. Returns the reduced realization and the
    number of zeros removed."""
    mats, names = [real.matrix] + [a for a, _ in real.delayed], list(real.states)
    delays = [tau for _, tau in real.delayed]
    removed = 0
    while True:
        kernel = sp.Matrix.vstack(*mats).nullspace(simplify=True)
        if not kernel:
            return Realization(mats[0], tuple(names), tuple(zip(mats[1:], delays))), removed
        v = kernel[0]
        size = v.shape[0]
        p = next(i for i in range(size) if v[i] != 0)
        keep = [i for i in range(size) if i != p]
        e = sp.eye(size)[keep, :]
        l_map = e - (e * v / v[p]) * sp.eye(size)[p, :]
        mats = [(l_map * a * e.T).applyfunc(sp.cancel) for a in mats]
        names = [_combination(l_map[r, :], names) for r in range(len(keep))]
        removed += 1


def _combination(row, names) -> str:
    terms = []
    for c, name in zip(row, names):
        if c == 1:
            terms.append(f"+ {name}")
        elif c == -1:
            terms.append(f"- {name}")
        elif c != 0:
            terms.append(f"+ ({c})*{name}")
    text = " ".join(terms)
    return text[2:] if text.startswith("+ ") else text
