"""The stability method: the characteristic roots of the delay system (14)."""
from __future__ import annotations

from ...symbolic.declarations import StabilityMethod


def methods() -> list[StabilityMethod]:
    """The exact delay, by spectral collocation and Newton (derive.spectral)."""
    return [
        StabilityMethod("exact", "delay", "dde_matrices",
                        "characteristic roots of the DDE (14) with xi_m(t) = xi(t - tau) (derive.spectral)",
                        delays=("tau",), forcing="forcing"),
    ]
