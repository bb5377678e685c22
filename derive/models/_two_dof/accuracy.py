"""Where the functions of the physical parameters are accurate."""
from __future__ import annotations

from ...domains import Range
from .parameters import PHYSICAL

# Accurate domain of the physical parameters: 1e-3 … 1e3 times their values in (15).
RANGES = {p.name: Range(1e-3 * p.default, 1e3 * p.default) for p in PHYSICAL}
