"""The checks behind the certificates of (6)–(9) and (19): the act-and-wait blocks
against K one-step maps with the switching g(j), and the closed forms against the
exponential of the augmented matrix and integer powers."""
from __future__ import annotations

from dataclasses import dataclass

import mpmath
import sympy as sp

from ...symbolic import discrete
from .maps import Hold, Maps
from .parameters import MODEL
from .printed import ZETA

DIGITS = 50
"""The working precision of the closed-form checks."""


@dataclass(frozen=True)
class Checks:
    """What the certificates of (6)-(9), (19) report."""

    pairs: list          # the (K, R) compared block by block
    block_ok: bool       # Phi from the variation-of-constants sum is the product of K one-step maps
    continuous_ok: bool  # K = 1 gives one step of the continuous controller
    closed_ok: tuple     # (holds, evidence) of the closed forms


def checks(a_hat, b_hat, zoh: Hold, mp: Maps) -> Checks:
    """Block-level checks of (7)-(9) against K one-step maps with the switching (6); the closed forms of (19)."""
    alpha, zeta, P, K, R = MODEL.symbols("alpha", "zeta", "P", "K", "R")
    pairs = [(kk, rr) for kk in range(2, 8) for rr in range(1, kk)]
    block_ok = all(discrete.one_step_product(kk, rr) == discrete.act_and_wait_blocks(kk, rr).applyfunc(sp.expand)
                   for kk, rr in pairs)
    continuous_ok = discrete.one_step_product(1, 1) == discrete.augmented_blocks(1)
    closed_ok = closed_forms(a_hat, b_hat, zoh.a_d, zoh.b_d, mp.m_closed, mp.m_mat, alpha, zeta, P, K, R)
    return Checks(pairs=pairs, block_ok=block_ok, continuous_ok=continuous_ok, closed_ok=closed_ok)


def closed_forms(a_hat, b_hat, a_d, b_d, m_closed, m_mat, alpha, zeta, P, K, R):
    """Closed forms against the exponential of the augmented matrix and integer powers, at
    exact points of every damping case (15 digits): each closed form is compiled to mpmath
    once and evaluated at :data:`DIGITS` digits, the reference is mpmath's exponential of
    [[Ahat, Bhat], [0, 0]] at the same point and precision."""
    closed = sp.lambdify((alpha, zeta), [list(a_d), list(b_d)], "mpmath")
    augmented = sp.lambdify((alpha, zeta), a_hat.row_join(b_hat).col_join(sp.zeros(1, 3)), "mpmath")
    maps = sp.lambdify((alpha, zeta, P, K, R), [list(m_closed), list(m_mat)], "mpmath")
    worst = mpmath.mpf(0)
    with mpmath.workdps(DIGITS):
        for z in (sp.Rational(1, 2), sp.Integer(1), ZETA):
            point = (mpmath.mpf(1) / 10, _mpf(z))
            e = mpmath.expm(mpmath.matrix(augmented(*point)))
            a_ref, b_ref = [e[i, j] for i in range(2) for j in range(2)], [e[0, 2], e[1, 2]]
            for values, ref in zip(closed(*point), (a_ref, b_ref)):
                worst = max(worst, *(abs(c - r) for c, r in zip(values, ref)))
        point = (mpmath.mpf(1) / 10, _mpf(ZETA), mpmath.mpf(2))
        a_vals, b_vals = closed(*point[:2])
        a_n, b_n, d_n = mpmath.matrix(2, 2), mpmath.matrix(b_vals), mpmath.matrix([[2, 0]])
        for k, v in enumerate(a_vals):
            a_n[k // 2, k % 2] = v
        for kk, rr in ((2, 1), (3, 1), (4, 2), (5, 3)):
            ref = a_n**kk + a_n**(kk - rr - 1) * b_n * d_n
            ref = [ref[i, j] for i in range(2) for j in range(2)]
            for values in maps(*point, kk, rr):
                worst = max(worst, *(abs(c - r) for c, r in zip(values, ref)))
    return worst < 1e-15, (f"largest difference {float(worst):.1e} (zeta = 1/2, 1, 1.57; (K, R) = (2,1), (3,1), "
                           f"(4,2), (5,3); {DIGITS} digits)")


def _mpf(q: sp.Rational):
    """The rational ``q`` as an mpmath number at the working precision."""
    return mpmath.mpf(int(q.p)) / int(q.q)
