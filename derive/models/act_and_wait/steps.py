"""The derivation as a chain of named steps, each in the module of its idea, run in the
paper's order (SymPy's output may depend on the order in which expressions are built)."""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ...symbolic import discrete
from .checks import Checks, checks
from .experiment import Experiment, experiment
from .inputs import Inputs, inputs
from .maps import Boundaries, Hold, Maps, boundaries, hold, maps
from .parameters import MODEL
from .physics import equation_of_motion, force_error, switched
from .tuned import Tuned, tuned


@dataclass(frozen=True)
class Steps:
    """What each step derived."""

    a_hat: sp.Matrix     # Ahat of (18)
    b_hat: sp.Matrix     # Bhat of (18)
    d_hat: sp.Matrix     # Dhat of (18)
    eq15: sp.Expr        # the variational system (15) in the time t
    eq17: sp.Expr        # the scaled variational system (17)
    dimensionless: dict  # alpha, zeta -> their expressions (15)-(16)
    zoh: Hold            # (19)
    mp: Maps             # (3)-(4), (7)-(9)
    bd: Boundaries       # III.C
    f26: sp.Expr         # the vibration frequency (26)
    frequency_symbols: tuple  # phi, T, h of (26)
    fe12: sp.Expr        # the maximum force error (12)
    friction_c: sp.Symbol  # the Coulomb friction bound C
    ck: Checks           # (6)-(9), (19)
    ex: Experiment
    g: sp.Symbol         # the switching function g(j) of (6), (20)
    eq22: sp.Expr        # the act-and-wait variational system (22)
    rhs23: sp.Matrix     # its state-space right side (23)       # IV, Table I
    io: Inputs           # the desired force in and the contact force out (13), (20)
    tn: Tuned            # the gain of the smallest spectral radius of M (9)


def steps() -> Steps:
    """Run the derivation from (14) to the boundaries, (12), (26) and the experiment."""
    alpha, zeta, P = MODEL.symbols("alpha", "zeta", "P")
    a_hat, b_hat, d_hat, eq17, dimensionless, eq15 = equation_of_motion(alpha, zeta, P)
    zoh = hold(a_hat, b_hat, zeta)
    mp = maps(zoh, d_hat)
    bd = boundaries(mp)
    # (26) derived from (24)-(25); (12) from (11).
    f26, frequency_symbols = discrete.frequency_formula()
    fe12, friction_c = force_error()
    ck = checks(a_hat, b_hat, zoh, mp)
    ex = experiment(dimensionless)
    g = sp.Symbol("g", real=True)
    eq22, rhs23 = switched(alpha, zeta, P, g)
    io = inputs(a_hat, b_hat, zeta, zoh, mp)
    return Steps(a_hat, b_hat, d_hat, eq15, eq17, dimensionless, zoh, mp, bd, f26, frequency_symbols, fe12, friction_c,
                 ck, ex, g, eq22, rhs23, io, tuned(mp.m_sym))
