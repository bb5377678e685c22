"""The derivation as a chain of named steps, each in the module of its idea, run in the
paper's order (SymPy's output may depend on the order in which expressions are built)."""
from __future__ import annotations

from dataclasses import dataclass

from .deviation import Deviation, Equal, Stationary, deviation, equal, stationary
from .factors import ExactFactors, Factors, exact_factors, factors
from .inputs import Inputs, inputs
from .limit_gain import (
    CriticalGain,
    LimitGain,
    NoForceFeedback,
    SmallDelay,
    critical_gain,
    limit_gain,
    no_force_feedback,
    small_delay,
)
from .lyapunov import Lyapunov, lyapunov
from .physics import Physics, physics
from .scaling import Scaled, scaled
from .state_space import StateSpace, state_space


@dataclass(frozen=True)
class Steps:
    """What each step derived."""

    ph: Physics          # (2)-(7), (9)
    st: Stationary       # 2.2
    dev: Deviation       # (11)-(12)
    ly: Lyapunov         # 3.1, (13)
    eq: Equal            # (14)-(15)
    sc: Scaled           # (16)-(17)
    fa: Factors          # (18)-(19)
    lg: LimitGain        # (20)
    sd: SmallDelay       # (21)-(22)
    nf: NoForceFeedback  # (23)
    cg: CriticalGain     # 3.2
    ss: StateSpace       # (17), (11)-(12) in state space
    ex: ExactFactors     # (7), (18)
    io: Inputs           # the programmed force in (delayed) and the sensor force out, (7), (17)


def steps() -> Steps:
    """Run the derivation from the energies and control laws to the exact factors."""
    ph = physics()
    st = stationary(ph)
    dev = deviation(ph, st)
    ly = lyapunov(dev.lag, ph.signals)
    eq = equal(ph, st, dev)
    sc = scaled(eq)
    fa = factors(sc)
    lg = limit_gain(fa)
    sd = small_delay(sc, lg)
    nf = no_force_feedback(lg)
    cg = critical_gain(sc, lg, sd, nf)
    ss = state_space(dev, sc, fa)
    ex = exact_factors(sc, ss.quasi)
    io = inputs(ph, st, eq, sc)
    return Steps(ph, st, dev, ly, eq, sc, fa, lg, sd, nf, cg, ss, ex, io)
