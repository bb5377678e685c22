"""The stability methods: the spectral radius of the map and the Schur–Cohn test of its
characteristic polynomial."""
from __future__ import annotations

from ...symbolic.declarations import StabilityMethod


def methods() -> list[StabilityMethod]:
    """The map's spectral radius and Schur–Cohn on its characteristic polynomial."""
    return [
        StabilityMethod("map", "map", "map_matrix", "spectral radius of the 6x6 map A of (25)-(26)"),
        StabilityMethod("schur", "schur", "map_charpoly",
                        "Schur-Cohn test of the characteristic polynomial of A (the structural multiplier 0 "
                        "factored out)"),
    ]
