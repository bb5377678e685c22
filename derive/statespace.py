"""First-order state-space realizations of characteristic matrices in which every
delayed signal passes through a first-order lag, and the removal of structural
zero eigenvalues (cyclic coordinates). Knows no model."""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .charpoly import LAMBDA, delays_in


@dataclass(frozen=True)
class Realization:
    """x' = A x with named states."""

    matrix: sp.Matrix
    states: tuple[str, ...]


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
    order = [max(sp.degree(undelayed[i, j], lam) for i in range(n) if undelayed[i, j] != 0) for j in range(n)]
    states = [(j, k) for j in range(n) for k in range(order[j])]
    lags = list(range(len(lagged)))
    tops = [(j, order[j]) for j in range(n)]
    names = [unknowns[j] + "'" * k for j, k in states] + [f"z{m + 1}" for m in lags]
    dim = len(states) + len(lags)

    def split(poly_row):
        """Coefficients of a row of polynomials on the tops and on the states."""
        top = [sp.Integer(0)] * (n + len(lags))
        state = [sp.Integer(0)] * dim
        for j, p in enumerate(poly_row):
            for (k,), c in sp.Poly(p, lam).terms():
                if k == order[j]:
                    top[j] += c
                elif k < order[j]:
                    state[states.index((j, k))] += c
                else:
                    raise ValueError(f"derivative of order {k} of {unknowns[j]} under a delay")
        return top, state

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
    """Quotient out the kernel of A that exists for every parameter value (a cyclic
    coordinate). With A v = 0 and v_p ≠ 0, the coordinates y = L x with
    L = E − (E v / v_p) e_pᵀ (E: the identity without row p) satisfy y' = A_red y,
    A_red = L A Eᵀ, and eig(A_red) = eig(A) without one zero. Returns the reduced
    realization and the number of zeros removed."""
    a, names = real.matrix, list(real.states)
    removed = 0
    while True:
        kernel = a.nullspace(simplify=True)
        if not kernel:
            return Realization(a, tuple(names)), removed
        v = kernel[0]
        p = next(i for i in range(v.shape[0]) if v[i] != 0)
        keep = [i for i in range(a.shape[0]) if i != p]
        e = sp.eye(a.shape[0])[keep, :]
        l_map = e - (e * v / v[p]) * sp.eye(a.shape[0])[p, :]
        a = (l_map * a * e.T).applyfunc(sp.cancel)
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
