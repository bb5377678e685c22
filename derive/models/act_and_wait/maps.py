"""The discrete-time maps: the exact zero-order hold (19) of (18), the map Psi of the
continuous controller (3)–(4), the act-and-wait matrix M of (7)–(9), the Schur–Cohn
verdicts on their characteristic polynomials, and the act-and-wait boundaries, affine
in P. The general machinery is :mod:`derive.symbolic.discrete`."""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import sympy as sp
from sympy.core.mul import _keep_coeff

from ...symbolic import criteria, discrete
from .accuracy import CHARPOLY_RTOL
from .parameters import MODEL

MU = sp.Symbol("mu")
"""The multiplier, the variable of the characteristic polynomials."""


@dataclass(frozen=True)
class Hold:
    """(19): A = e^Ahat and B = integral of e^(Ahat s) ds Bhat, and A^h for any real h."""

    power: Callable      # h -> A^h = e^(Ahat h)
    less_identity: Callable  # h -> A^h - I = Ahat (integral of e^(Ahat s) ds), without forming A^h
    a_d: sp.Matrix       # A in closed form
    b_d: sp.Matrix       # B in closed form
    a_sym: sp.Matrix     # A in entry symbols a_ij
    b_sym: sp.Matrix     # B in entry symbols b_i
    entries: dict        # entry symbol -> closed form


@dataclass(frozen=True)
class Maps:
    """Psi (K = 1, R = 1) and M (K >= R + 1), their characteristic polynomials and verdicts."""

    psi_sym: sp.Matrix   # Psi in the entries of A, B
    cubic: list          # characteristic polynomial of Psi
    m_blocks: sp.Expr    # M from the variation-of-constants sum (blocks A, B, D)
    m_sym: sp.Matrix     # M in the entries p_ij of A^K, q_i of A^(K-R-1) B
    m_entries: dict      # entry symbol -> closed form
    m_closed: sp.Matrix  # M of the blocks in closed form
    quadratic: list      # characteristic polynomial of M
    m_mat: sp.Matrix     # m_sym with its entries in closed form
    cubic_steps: tuple   # definitions of the Schur–Cohn recursion of the cubic
    quad_steps: tuple    # the same of the quadratic
    continuous: sp.Basic  # K = 1 and R = 1
    stable: sp.Expr      # the verdict, by structure
    charpoly: list       # the characteristic polynomial, by structure
    monodromy: sp.Matrix  # Psi, or M padded with a zero multiplier
    defs_ab: tuple       # the entries of A, B as definitions
    defs_m: tuple        # the entries of A^K, A^(K-R-1) B as definitions
    pencil: tuple        # Phi0 - I, c, r of the monodromy Phi0 + P c r^T (rank one in P), by structure
    defs_shift: tuple    # the diagonal entries of A - I, A^K - I as definitions (Phi0 - I without forming Phi0)
    pencil_ok: bool      # both maps are that pencil (expanded differences 0)


@dataclass(frozen=True)
class Boundaries:
    """The act-and-wait stability boundaries: each Schur–Cohn condition of M is affine in P."""

    boundary: dict       # "fold", "flip", "hopf" -> the condition's expression
    roots: dict          # the same keys -> the root in P of the condition (solved once)
    gains: dict          # the same keys -> that root, +inf where its denominator is 0
    closed_edge: sp.Expr  # the smallest positive of them, +inf if none


def hold(a_hat, b_hat, zeta) -> Hold:
    """(19): exact zero-order hold of (18) by damping case; A^h = e^{Ahat h} for any real h.
    Entry symbols keep the algebra of the maps small; the closed forms go in last."""
    modes = discrete.modes_2x2(a_hat, zeta - 1)

    def power(h):
        f0, f1, _, _ = modes(h)
        return f0 * sp.eye(2) + f1 * a_hat

    def less_identity(h):
        _, _, g0_h, g1_h = modes(h)
        return a_hat * (g0_h * sp.eye(2) + g1_h * a_hat)

    _, _, g0, g1 = modes(1)
    a_d, b_d = power(1), (g0 * sp.eye(2) + g1 * a_hat) * b_hat
    a11, a12, a21, a22, b1, b2 = sp.symbols("a11 a12 a21 a22 b1 b2", real=True)
    a_sym, b_sym = sp.Matrix([[a11, a12], [a21, a22]]), sp.Matrix([b1, b2])
    entries = dict(zip((a11, a12, a21, a22, b1, b2), list(a_d) + list(b_d)))
    return Hold(power=power, less_identity=less_identity, a_d=a_d, b_d=b_d, a_sym=a_sym, b_sym=b_sym, entries=entries)


def maps(zoh: Hold, d_hat) -> Maps:
    """(3)-(4) with R = 1: the continuous controller, three multipliers; (7)-(9): act-and-wait,
    M = A^K + A^{K-R-1} B D for K > R, two multipliers; the normalized Schur–Cohn (Jury)
    recursions of both characteristic polynomials with their error bounds (the generated
    code computes the entries first, Function.definitions)."""
    K, R = MODEL.symbols("K", "R")
    mu, power = MU, zoh.power
    psi_sym = discrete.augmented_map(zoh.a_sym, zoh.b_sym, d_hat, 1)
    cubic = [sp.expand(c) for c in psi_sym.charpoly(mu).all_coeffs()]

    m_blocks = discrete.act_and_wait_M(K, R)
    p11, p12, p21, p22, q1, q2 = sp.symbols("p11 p12 p21 p22 q1 q2", real=True)
    aK_sym, g_sym = sp.Matrix([[p11, p12], [p21, p22]]), sp.Matrix([q1, q2])
    m_sym = aK_sym + g_sym * d_hat
    gain_vector = power(K - R - 1) * zoh.b_d
    m_entries = dict(zip((p11, p12, p21, p22, q1, q2), list(power(K)) + list(gain_vector)))
    m_closed = discrete.block_map(sp.Matrix([[m_blocks]]), zoh.a_d, zoh.b_d, d_hat, power=power)
    quadratic = [sp.expand(c) for c in m_sym.charpoly(mu).all_coeffs()]
    m_mat = m_sym.xreplace(m_entries)  # the entry symbols at once: they are absent from the closed forms

    cubic_verdict, _, cubic_steps = criteria.schur_cohn_conditions(cubic, CHARPOLY_RTOL, "scc")
    quad_verdict, _, quad_steps = criteria.schur_cohn_conditions(quadratic, CHARPOLY_RTOL, "scq")
    continuous = sp.And(sp.Eq(K, 1), sp.Eq(R, 1))
    stable = sp.Piecewise((cubic_verdict, continuous), (quad_verdict, True))
    charpoly = [sp.Piecewise((c, continuous), (q, True)) for c, q in zip(cubic, [0] + quadratic)]
    m_padded = sp.zeros(3, 3)
    m_padded[:2, :2] = m_sym
    monodromy = sp.Matrix(3, 3, lambda i, j: sp.Piecewise((psi_sym[i, j], continuous), (m_padded[i, j], True)))
    psi_pencil = discrete.gain_pencil(psi_sym, MODEL.parameter("P").symbol)
    m_pencil = discrete.gain_pencil(m_padded, MODEL.parameter("P").symbol)
    shift = sp.symbols("da11 da22 dp11 dp22", real=True)
    near_one = (zoh.a_sym[0, 0], zoh.a_sym[1, 1], p11, p22)
    less = (zoh.less_identity(1), zoh.less_identity(K))
    integral = (less[0][0, 0], less[0][1, 1], less[1][0, 0], less[1][1, 1])
    defs_shift = tuple((t, discrete.entry_less_one(s, form)) for t, s, form in zip(shift, near_one, integral))
    shifted = [discrete.shifted_pencil(p[0], dict(zip(near_one, shift))) for p in (psi_pencil, m_pencil)]
    pencil = tuple(_by_structure(a, b, continuous) for a, b in zip([shifted[0], *psi_pencil[1:3]],
                                                                    [shifted[1], *m_pencil[1:3]]))
    return Maps(psi_sym=psi_sym, cubic=cubic, m_blocks=m_blocks, m_sym=m_sym, m_entries=m_entries, m_closed=m_closed,
                quadratic=quadratic, m_mat=m_mat, cubic_steps=cubic_steps, quad_steps=quad_steps,
                continuous=continuous, stable=stable, charpoly=charpoly, monodromy=monodromy,
                defs_ab=tuple(zoh.entries.items()), defs_m=tuple(m_entries.items()), pencil=pencil,
                defs_shift=defs_shift,
                pencil_ok=psi_pencil[3] and m_pencil[3])


def _by_structure(psi: sp.Matrix, m: sp.Matrix, continuous: sp.Basic) -> sp.Matrix:
    """The entries of ``psi`` (K = 1) or ``m`` (K >= R + 1), one Piecewise where they differ."""
    return sp.Matrix(*psi.shape, lambda i, j: psi[i, j] if psi[i, j] == m[i, j]
                     else sp.Piecewise((psi[i, j], continuous), (m[i, j], True)))


def boundaries(mp: Maps) -> Boundaries:
    """III.C, (9): the act-and-wait boundaries in closed form (the coefficients are affine in
    P); the upper edge from P = 0 is the smallest positive root among them (none: every
    P >= 0 is stable)."""
    P = MODEL.parameter("P").symbol
    c1, c2 = mp.quadratic[1], mp.quadratic[2]
    boundary = {"fold": 1 + c1 + c2, "flip": 1 - c1 + c2, "hopf": c2 - 1}
    roots = {name: sp.solve(expr, P)[0] for name, expr in boundary.items()}
    boundary_symbolic = {name: _affine_root(root) for name, root in roots.items()}
    positive_root = [sp.Piecewise((g, g > 0), (sp.oo, True)) for g in boundary_symbolic.values()]
    # Unevaluated: SymPy's pairwise comparisons of the three Piecewise edges cannot order them (they
    # cross in alpha, zeta, K, R) and took most of this step; the arguments in the same canonical order.
    return Boundaries(boundary=boundary, roots=roots, gains=boundary_symbolic,
                      closed_edge=sp.Min(*positive_root, evaluate=False))


def _affine_root(root: sp.Expr) -> sp.Expr:
    """The root in the gain of a condition affine in it, as numerator/denominator; +inf where the
    denominator (the coefficient of the gain) is 0, where no finite gain meets the condition:
    the code then never divides by 0 (a heavily overdamped plant's Hopf coefficient rounds to
    0 in double, its root beyond 1e50)."""
    return sp.Piecewise((root, sp.Ne(sp.fraction(root)[1], 0)), (sp.oo, True))


def margins(coeffs) -> list:
    """The Schur–Cohn margins 1 − k_i² of a monic polynomial in closed form (for the
    report): the recursion of :func:`derive.polynomials.schur_cohn_steps` without its
    guards and bounds. With k = n/d in lowest terms, 1 − k² = (d − n)(d + n)/d² (coprime), so
    its factorization (what ``factor`` gives) is that of the three smaller polynomials; the next
    coefficients (p_j − k p_{n−j})/(1 − k²) = d (d p_j − n p_{n−j})/((d − n)(d + n)), the middle
    one (j = n − j) p_j d/(d + n)."""
    p, found = list(coeffs), []
    while len(p) > 1:
        n, (num, den) = len(p) - 1, sp.fraction(p[-1])
        coeff, factors = sp.S.One, []
        for part, power in ((den - num, 1), (den + num, 1), (den, -2)):
            c, found_factors = sp.factor_list(part)
            coeff *= c**power
            factors += [f**(m * power) for f, m in found_factors]
        found.append(_keep_coeff(coeff, sp.Mul(*factors)))
        p = [1] + [sp.cancel(den * p[j] / (den + num) if 2 * j == n
                             else den * (den * p[j] - num * p[n - j]) / ((den - num) * (den + num)))
                   for j in range(1, n)]
    return found
