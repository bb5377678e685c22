"""The stability methods: the exact delay and the paper's first-order model, for equal
and for unequal manipulators, each deciding from one generated function."""
from __future__ import annotations

from ...symbolic.declarations import StabilityMethod
from .steps import Steps


def methods(r: Steps) -> list[StabilityMethod]:
    """Exact delay (spectral), Liénard–Chipart on F8 and eigenvalues, for (17) and for (11)-(12)."""
    exact_u = r.ss.exact_u
    return [
        StabilityMethod("exact", "delay", "dde_matrices",
                        "exact delay U_i(t) = law_i(t - tau): rightmost roots by spectral collocation and Newton",
                        delays=("tau",), forcing="forcing", force_unit="force_unit"),
        StabilityMethod("lag", "hurwitz", "charpoly",
                        "the paper's first-order model (9); Liénard–Chipart conditions on F8 = F3 F5 (18)",
                        approximates="exact"),
        StabilityMethod("eig", "eigenvalues", "state_matrix",
                        "eigenvalues of a state-space form of (17) with the first-order model (tau > 0)",
                        approximates="exact"),
        StabilityMethod("exact_unequal", "delay", "dde_matrices_unequal",
                        "two different manipulators, exact delays T1, T2 (spectral collocation and Newton)",
                        delays=tuple(str(d_) for _, d_ in exact_u.delayed)),
        StabilityMethod("lag_unequal", "hurwitz", "charpoly_unequal",
                        "two different manipulators (11)-(12), first-order model; Liénard–Chipart on F8",
                        approximates="exact_unequal"),
        StabilityMethod("eig_unequal", "eigenvalues", "state_matrix_unequal",
                        "two different manipulators, eigenvalues of a state-space form of (11)-(12)",
                        approximates="exact_unequal"),
    ]
