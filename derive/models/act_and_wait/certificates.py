"""The certificates: what the derivation proves about (6)-(9), (19) and III.C, each with
the evidence SymPy found."""
from __future__ import annotations

import sympy as sp

from ...symbolic.declarations import Certificate, Function, linear_pairs
from .parameters import MODEL, SCALING
from .steps import Steps


def certificates(r: Steps, functions: list[Function]) -> list[Certificate]:
    """The scaling's certificate, then those of (6)-(9), (19) and the affine boundaries."""
    P = MODEL.parameter("P").symbol
    block_ok, pairs, continuous_ok, closed_ok = r.ck.block_ok, r.ck.pairs, r.ck.continuous_ok, r.ck.closed_ok
    boundary, m_entries = r.bd.boundary, r.mp.m_entries
    return [
        linear_pairs(SCALING, functions[0], MODEL),
        Certificate("(7)-(9)", "Phi from the variation-of-constants sum equals the product of K one-step maps "
                    "with the switching g(j) (6), blocks A, B, D of any size", block_ok,
                    f"{len(pairs)} pairs 1 <= R < K <= 7 compared block by block"),
        Certificate("(6), (4)", "K = 1 gives g(j) = 1: one step of the continuous controller is Psi",
                    continuous_ok, "one_step_product(1, 1) == Psi blocks"),
        Certificate("(19)", "the closed forms of A and B equal the exponential of the augmented matrix "
                    "[[Ahat, Bhat], [0, 0]] (mpmath), and M equals A^K + A^(K-R-1) B D from integer powers",
                    closed_ok[0], closed_ok[1]),
        Certificate("III.C", "the act-and-wait boundaries are affine in P: fold, flip, secondary Hopf gains in "
                    "closed form", all(sp.diff(e, P, 2) == 0 for e in boundary.values()) and
                    not any(P in v.free_symbols for v in m_entries.values()),
                    "entries of A^K and A^(K-R-1) B are free of P; each condition has zero second derivative in P"),
        Certificate("(4), (9)", "pencil: Psi and M are Phi0 + P c r^T, rank one in P, so a multiplier z off the "
                    "spectrum of Phi0 needs P = 1/(r^T (zI - Phi0)^-1 c)", r.mp.pencil_ok,
                    "expanded differences Phi - Phi0 - P c r^T are 0 for Psi and for M padded"),
        Certificate("(9)", "tuned_gain: tr M and det M are affine in P and both roots mu of the double-root "
                    "condition t1 mu^2 - 2 d1 mu + (t0 d1 - t1 d0) = 0 are (d1 +- sqrt(Delta))/t1", r.tn.affine,
                    "second derivatives in P zero; the solved roots substituted expand to 0"),
        Certificate("(9)", "tuned_gain: at P = (2 mu - t0)/t1 for either root mu the two multipliers of M "
                    "coincide (det M = (tr M / 2)^2)", r.tn.double, "expanded difference times t1^2 is 0"),
    ]
