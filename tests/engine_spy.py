"""The delay system the exact engine receives from a stability call, for tests that
check the engine's answer on the matrices themselves (not on its own residuals)."""
from __future__ import annotations

import warnings

import numpy as np

from derive import api, spectral

last: dict = {}
"""The system and the :class:`derive.spectral.Spectrum` of the last :func:`received` call."""


def received(model: str, **point):
    """(the Stability result, (A0, [(A_i, τ_i), ...])) of ``api.stability(model, **point)``,
    with the last system passed to :func:`derive.spectral.rightmost`; plausibility
    warnings (a delay far outside its typical range) silenced."""
    seen = {}
    rightmost = spectral.rightmost

    def spy(a0, delayed, **kw):
        seen["system"] = (np.array(a0), [(np.array(a), t) for a, t in delayed])
        seen["spectrum"] = rightmost(a0, delayed, **kw)
        return seen["spectrum"]

    spectral.rightmost = spy
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            found = api.stability(model, **point)
    finally:
        spectral.rightmost = rightmost
    last.update(seen)
    return found, seen["system"]
