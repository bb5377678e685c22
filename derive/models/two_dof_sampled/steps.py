"""The derivation as a chain of named steps, each in the module of its idea, run in the
paper's order (SymPy's output may depend on the order in which expressions are built)."""
from __future__ import annotations

from dataclasses import dataclass

from .. import _two_dof as two_dof
from .physics import Map, sampled_map
from .polynomial import Polynomial, polynomial


@dataclass(frozen=True)
class Steps:
    """What each step derived."""

    ph: two_dof.Physics  # section 2, (1)-(16)
    mp: Map              # (21)-(25)
    pl: Polynomial       # (26)


def steps() -> Steps:
    """Run section 3.3 from the shared physics (14) with the sampled measured states (21)."""
    ph = two_dof.physics()
    mp = sampled_map(ph)
    return Steps(ph, mp, polynomial(ph, mp))
