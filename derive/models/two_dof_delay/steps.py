"""The derivation as a chain of named steps, each in the module of its idea, run in the
paper's order (SymPy's output may depend on the order in which expressions are built)."""
from __future__ import annotations

from dataclasses import dataclass

from .. import _two_dof as two_dof
from .boundary import Bands, Curves, bands, curves
from .exact import Exact, exact
from .physics import Characteristic, characteristic, state_matrices


@dataclass(frozen=True)
class Steps:
    """What each step derived."""

    ph: two_dof.Physics  # section 2, (1)-(16)
    ch: Characteristic   # (18)
    cv: Curves           # (18)-(20), static boundary
    bd: Bands            # (17), band rule
    dde: tuple           # A0, A1 of (14) with the delay
    ex: Exact            # the exact stable interval


def steps() -> Steps:
    """Run section 3.2 from the shared physics (14) with ξ_m(t) = ξ(t − τ)."""
    ph = two_dof.physics()
    ch = characteristic(ph)
    cv = curves(ph, ch)
    bd = bands(ph, ch)
    dde = state_matrices(ph)
    ex = exact(ph, ch, bd)
    return Steps(ph, ch, cv, bd, dde, ex)
