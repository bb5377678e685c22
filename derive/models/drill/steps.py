"""The derivation as a chain of named steps, each in the module of its idea, run in the
paper's order (SymPy's output may depend on the order in which expressions are built)."""
from __future__ import annotations

from dataclasses import dataclass

from .exact import Exact, exact
from .inputs import Inputs, inputs
from .lag import Dimensional, Lag, dimensional, lag
from .physics import Physics, physics
from .realizations import Realizations, realizations
from .scaling import Scaled, scaled


@dataclass(frozen=True)
class Steps:
    """What each step derived."""

    ph: Physics          # (2)-(13)
    sc: Scaled           # (14)-(16)
    lg: Lag              # (17)-(26)
    dim: Dimensional     # (27), 3.2
    re: Realizations     # (15) in state space, exact, Padé
    ex: Exact            # (16), D-subdivision
    io: Inputs           # (9), (11): desired force, disturbance and contact force on the states of (15)


def steps() -> Steps:
    """Run the derivation from the energies and control law to the exact boundary."""
    ph = physics()
    sc = scaled(ph)
    lg = lag(sc)
    dim = dimensional(ph, sc, lg)
    re = realizations(sc)
    ex = exact(sc)
    return Steps(ph, sc, lg, dim, re, ex, inputs(ph, sc, re))
