"""The stability methods: the paper's lag, eigenvalues of its realization, Padé
approximants and the exact delay, each deciding from one generated function."""
from __future__ import annotations

from ...symbolic.declarations import StabilityMethod
from .steps import Steps


def methods(r_: Steps) -> list[StabilityMethod]:
    """Lag (Liénard–Chipart on P4), eigenvalues, Padé [1/1], [2/2] and the exact delay (spectral)."""
    zero_roots, removed, removed_exact, pade_polys = r_.lg.zero_roots, r_.re.removed, r_.re.removed_exact, \
        r_.re.pade_polys
    return [
        StabilityMethod("lag", "hurwitz", "charpoly",
                        "e^{-lambda tau} -> 1/(1 + lambda tau); Liénard–Chipart conditions on P4 (17)-(18)",
                        excluded_roots=zero_roots, approximates="exact"),
        StabilityMethod("eig", "eigenvalues", "state_matrix",
                        "eigenvalues of a state-space realization of (15) with a first-order lag state",
                        excluded_roots=removed, approximates="exact", forcing="forcing_lag", force_unit="force_unit"),
        *[StabilityMethod(f"pade{m_}{n_}", "hurwitz", f"charpoly_pade{m_}{n_}",
                          f"e^(-lambda tau) -> Padé [{m_}/{n_}]; Liénard–Chipart conditions",
                          excluded_roots=z_, approximates="exact") for (m_, n_), (_, z_) in pade_polys.items()],
        StabilityMethod("exact", "delay", "dde_matrices",
                        "exact delay: rightmost roots of (15) by spectral collocation and Newton refinement",
                        excluded_roots=removed_exact, delays=("tau",), forcing="forcing", force_unit="force_unit"),
    ]
