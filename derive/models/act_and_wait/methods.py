"""The stability methods: the Schur–Cohn test of the characteristic polynomial and the
eigenvalues of the monodromy matrix, both over the period K."""
from __future__ import annotations

from ...symbolic.declarations import StabilityMethod


def methods() -> list[StabilityMethod]:
    """Jury (Schur–Cohn) on ``charpoly`` and eigenvalues of ``monodromy``."""
    return [
        StabilityMethod("jury", "schur", "charpoly",
                        "Schur–Cohn test of the characteristic polynomial of Psi (K = 1) or M (K >= R + 1)",
                        period="K"),
        StabilityMethod("eig", "map", "monodromy",
                        "eigenvalues of Psi (K = 1) or of M padded with a zero multiplier (K >= R + 1)",
                        period="K", forcing="forcing", force_unit="force_unit"),
    ]
