"""The checks behind the certificates of (6)–(9) and (19): the act-and-wait blocks
against K one-step maps with the switching g(j), and the closed forms against the
exponential of the augmented matrix and integer powers."""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ...symbolic import discrete
from .maps import Hold, Maps
from .parameters import MODEL
from .printed import ZETA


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
    """Closed forms against the exponential of the augmented matrix and integer powers,
    at exact points of every damping case (15 digits)."""
    worst = 0.0
    for z in (sp.Rational(1, 2), sp.Integer(1), ZETA):
        point = {alpha: sp.Rational(1, 10), zeta: z}
        a_ref, b_ref = discrete.zoh(a_hat.subs(point), b_hat.subs(point))
        for closed, ref in ((a_d, a_ref), (b_d, b_ref)):
            worst = max(worst, float(max(abs(sp.N(c - r, 30)) for c, r in zip(closed.subs(point), ref))))
    point = {alpha: sp.Rational(1, 10), zeta: ZETA, P: 2}
    a_n, b_n, d_n = sp.N(a_d.subs(point), 40), sp.N(b_d.subs(point), 40), sp.Matrix([[2, 0]])
    for kk, rr in ((2, 1), (3, 1), (4, 2), (5, 3)):
        ref = a_n**kk + a_n**(kk - rr - 1) * b_n * d_n
        for m_ in (m_closed, m_mat):
            value = sp.N(m_.subs(point).subs({K: kk, R: rr}), 40)
            worst = max(worst, float(max(abs(c - r) for c, r in zip(value, ref))))
    return worst < 1e-15, f"largest difference {worst:.1e} (zeta = 1/2, 1, 1.57; (K, R) = (2,1), (3,1), (4,2), (5,3))"
