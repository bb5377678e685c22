"""The stability methods: the Schur–Cohn test of the map's characteristic polynomial (the
default: it decides where the map's multipliers cluster near 1, at small ωτ and P ≈ 0)
and the spectral radius of the map (its matrix is accurate to 1e-11 of its largest entry
only, which leaves clustered multipliers undecided)."""
from __future__ import annotations

from ...symbolic.declarations import StabilityMethod


def methods() -> list[StabilityMethod]:
    """Schur–Cohn on the map's characteristic polynomial (the default) and the map's spectral radius."""
    return [
        StabilityMethod("schur", "schur", "map_charpoly",
                        "Schur-Cohn test of the characteristic polynomial of A (the structural multiplier 0 "
                        "factored out)"),
        StabilityMethod("map", "map", "map_matrix", "spectral radius of the 6x6 map A of (25)-(26)",
                        forcing="forcing"),
    ]
