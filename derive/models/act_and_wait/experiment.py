"""The numbers of section IV compared with print: the natural frequency and damping of
the experiment, and alpha = f_n dt of the tests of Table I."""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .parameters import MODEL
from .printed import DT_MS, EXPERIMENT, TESTS


@dataclass(frozen=True)
class Experiment:
    """The experiment's omega_n, zeta and the alpha of each test."""

    omega_n: sp.Expr     # sqrt(k/m_b) in rad/s
    zeta_exp: sp.Expr    # b/(2 m_b omega_n)
    alpha_of: dict       # test -> alpha


def experiment(dimensionless: dict) -> Experiment:
    """IV, Table I: the experiment's data through the dimensionless groups (15)-(16)."""
    alpha, zeta = MODEL.symbols("alpha", "zeta")
    data = {MODEL.parameter(n).symbol: v for n, v in EXPERIMENT.items()}
    omega_n = sp.sqrt(data[MODEL.parameter("k").symbol] / data[MODEL.parameter("mb").symbol])
    zeta_exp = dimensionless[zeta].subs(data)
    dt = MODEL.parameter("dt").symbol
    alpha_of = {t: dimensionless[alpha].subs(data).subs(dt, sp.Rational(ms, 1000))
                for t, ms in zip(TESTS, DT_MS)}
    return Experiment(omega_n=omega_n, zeta_exp=zeta_exp, alpha_of=alpha_of)
