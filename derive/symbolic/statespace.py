"""First-order state-space realizations of characteristic matrices: with every
delayed signal through a first-order lag (an ODE), or exact as a retarded delay
system x' = A0 x + Σ A_i x(t − τ_i); and the removal of structural zero
eigenvalues (cyclic coordinates). Knows no model."""
from __future__ import annotations

import functools
from dataclasses import dataclass

import sympy as sp

from .charpoly import LAMBDA, delays_in
from .zero import is_zero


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


def _delay_structure(matrix: sp.Matrix, unknowns: list[str], lam):
    """The parts of :func:`delay_realization`: the delays, the coefficient matrices of
    their factors, the derivative orders, the states (j, k), the matrix of the top
    derivatives and the rows of the undelayed terms on the states."""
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
    return delays, parts, order, states, sp.Matrix(tops), now


def delay_realization(matrix: sp.Matrix, unknowns: list[str], lam=LAMBDA) -> Realization:
    """The retarded delay system x' = A0 x + Σ A_i x(t − τ_i) whose solutions are
    those of K(λ) q = 0, K holding factors e^{−λτ_i}.

    A signal whose highest undelayed derivative is of order d ≥ 1 contributes the
    states q, q', …, q^(d−1); a signal of order 0 is algebraic and is eliminated.
    Delayed terms may hold only states (lower derivatives), else ValueError (the
    system would be neutral). det(λI − A0 − Σ A_i e^{−λτ_i}) is det K(λ) over a
    constant factor."""
    n = matrix.shape[0]
    delays, parts, order, states, jac, now = _delay_structure(matrix, unknowns, lam)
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


def input_matrix(matrix: sp.Matrix, unknowns: list[str], lam=LAMBDA) -> sp.Matrix:
    """B of x' = A0 x + Σ A_i x(t − τ_i) + B w, the realization :func:`delay_realization`
    gives for the first n columns of ``matrix`` (n × (n + m)), whose last m columns are
    the constant coefficients G of input signals w in K(λ) q + G w = 0: each top
    derivative (and each eliminated algebraic signal) solved with −G w, the input rows
    placed where the state matrix takes them. An input under a delay or a derivative is
    refused (ValueError): it would need its own state."""
    n = matrix.shape[0]
    square, inputs = matrix[:, :n], matrix[:, n:]
    if any(sp.expand(g).has(lam) or sp.expand(g).has(sp.exp) for g in inputs):
        raise ValueError("an input enters under a derivative or a delay; only a direct force is realized")
    _, _, order, states, jac, _ = _delay_structure(square, unknowns, lam)
    solved = -jac.LUsolve(inputs)
    b = sp.zeros(len(states), inputs.shape[1])
    for s, (j, k) in enumerate(states):
        if k + 1 == order[j]:
            b[s, :] = solved[j, :]
    return b.applyfunc(sp.cancel)


def output_matrix(rows: sp.Matrix, matrix: sp.Matrix, unknowns: list[str], lam=LAMBDA) -> sp.Matrix:
    """C with y = C x on the states of :func:`delay_realization` of ``matrix`` for the
    outputs y_r = Σ_j rows[r, j](λ) q_j (polynomials in λ = d/dt): each term q_j^(k)
    must be a state (k below the order of q_j), else ValueError."""
    n = matrix.shape[0]
    _, _, order, states, _, _ = _delay_structure(matrix[:, :n], unknowns, lam)
    c = sp.zeros(rows.shape[0], len(states))
    for r in range(rows.shape[0]):
        for j in range(n):
            for (k,), coeff in sp.Poly(sp.expand(rows[r, j]), lam).terms():
                if coeff == 0:
                    continue
                if k >= order[j]:
                    raise ValueError(f"output {r}: derivative {k} of {unknowns[j]} is not a state")
                c[r, states.index((j, k))] += coeff
    return c


def _lag_structure(matrix: sp.Matrix, unknowns: list[str], lam):
    """The parts of :func:`lag_realization`: the derivative orders, the states (j, k), the
    delayed parts (row, τ, coefficients), the top derivatives, the state names, and the
    matrix of the top derivatives and lag rates with the rows on the states."""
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
    return order, states, lags, tops, names, sp.Matrix(top_rows), state_rows


def lag_realization(matrix: sp.Matrix, unknowns: list[str], lam=LAMBDA) -> Realization:
    """State matrix of the equations K(λ) q = 0 with each delayed signal
    w(t − τ) = e^{−λτ} w replaced by a lag state z, τ z' + z = w.

    Signals whose highest derivative is of order d ≥ 1 contribute d states
    (q, q', …); signals of order 0 are algebraic and are eliminated.
    """
    n = matrix.shape[0]
    order, states, lags, tops, names, jac, state_rows = _lag_structure(matrix, unknowns, lam)
    dim = len(states) + len(lags)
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


def lag_input_output(matrix: sp.Matrix, rows: sp.Matrix, unknowns: list[str],
                     lam=LAMBDA) -> tuple[sp.Matrix, sp.Matrix]:
    """B and C of :func:`lag_realization` of the first n columns of ``matrix`` for the
    undelayed input columns G beside them (K q + G w = 0, as :func:`input_matrix`) and
    the outputs ``rows`` (as :func:`output_matrix`; the lag states do not enter)."""
    n = matrix.shape[0]
    square, inputs = matrix[:, :n], matrix[:, n:]
    if any(sp.expand(g).has(lam) or sp.expand(g).has(sp.exp) for g in inputs):
        raise ValueError("an input enters under a derivative or a delay; only a direct force is realized")
    order, states, lags, tops, _, jac, _ = _lag_structure(square, unknowns, lam)
    solved = -jac.LUsolve(inputs.col_join(sp.zeros(len(lags), inputs.shape[1])))
    b = sp.zeros(len(states) + len(lags), inputs.shape[1])
    for s, (j, k) in enumerate(states):
        if k + 1 == order[j]:
            b[s, :] = solved[tops.index((j, order[j])), :]
    for m in lags:
        b[len(states) + m, :] = solved[n + m, :]
    c = output_matrix(rows, square, unknowns, lam).row_join(sp.zeros(rows.shape[0], len(lags)))
    return b.applyfunc(sp.cancel), c


def _quotients(mats: list[sp.Matrix]) -> tuple[list[sp.Matrix], list[tuple]]:
    """The matrices with every common kernel quotiented out, and the steps (L, E, v) taken
    (see :func:`remove_structural_zeros`), as new mutable matrices."""
    quotients, steps = _quotients_of(tuple(sp.ImmutableMatrix(a) for a in mats))
    return [sp.Matrix(a) for a in quotients], [tuple(sp.Matrix(m) for m in step) for step in steps]


@functools.lru_cache(maxsize=64)
def _quotients_of(mats: tuple) -> tuple:
    """:func:`_quotients` of immutable matrices, remembered: a realization's structural zeros
    are removed once for the realization and again for its inputs and outputs
    (:func:`reduce_inputs_outputs`), each with the same nullspaces. A pure function of the
    (structurally compared) entries, so the same matrices come out."""
    mats = [sp.Matrix(a) for a in mats]
    steps = []
    while True:
        kernel = sp.Matrix.vstack(*mats).nullspace(simplify=True)
        if not kernel:
            return tuple(sp.ImmutableMatrix(a) for a in mats), tuple(tuple(sp.ImmutableMatrix(m) for m in step)
                                                                     for step in steps)
        v = kernel[0]
        size = v.shape[0]
        p = next(i for i in range(size) if v[i] != 0)
        keep = [i for i in range(size) if i != p]
        e = sp.eye(size)[keep, :]
        l_map = e - (e * v / v[p]) * sp.eye(size)[p, :]
        mats = [(l_map * a * e.T).applyfunc(sp.cancel) for a in mats]
        steps.append((l_map, e, v))


def remove_structural_zeros(real: Realization) -> tuple[Realization, int]:
    """Quotient out the common kernel of A and every A_i that exists for every
    parameter value (a cyclic coordinate: a constant x = v solves the system for all
    delays). With A v = 0, A_i v = 0 and v_p ≠ 0, the coordinates y = L x with
    L = E − (E v / v_p) e_pᵀ (E: the identity without row p) satisfy
    y' = L A Eᵀ y + Σ L A_i Eᵀ y(t − τ_i), and the characteristic roots are those of
    the full system without one zero. Returns the reduced realization and the
    number of zeros removed."""
    mats, steps = _quotients([real.matrix] + [a for a, _ in real.delayed])
    names = list(real.states)
    for l_map, _, _ in steps:
        names = [_combination(l_map[r, :], names) for r in range(l_map.shape[0])]
    delays = [tau for _, tau in real.delayed]
    return Realization(mats[0], tuple(names), tuple(zip(mats[1:], delays))), len(steps)


def reduce_inputs_outputs(real: Realization, b: sp.Matrix, c: sp.Matrix) -> tuple[sp.Matrix, sp.Matrix]:
    """B and C of ``real`` in the coordinates y = L x of :func:`remove_structural_zeros`:
    y' = … + L B w and, with x = Eᵀ y + s v, C x = C Eᵀ y, which needs C v = 0 (an
    output that sees the cyclic coordinate has no value in the quotient: ValueError)."""
    _, steps = _quotients([real.matrix] + [a for a, _ in real.delayed])
    for l_map, e, v in steps:
        if not all(is_zero(x) for x in c * v):
            raise ValueError("an output depends on the cyclic coordinate that the realization removes")
        b, c = (l_map * b).applyfunc(sp.cancel), (c * e.T).applyfunc(sp.cancel)
    return b, c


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
