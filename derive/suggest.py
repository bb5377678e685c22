"""Near-miss names: "did you mean" for a model, function, method, parameter or gain
that is not known (:mod:`difflib`, no model knowledge)."""
from __future__ import annotations

import difflib

CUTOFF = 0.6
"""Similarity ratio (difflib) from which a known name is offered."""


def close(name: str, known) -> list[str]:
    """The known names most like ``name`` (best first, at most three); a name that
    differs only in case comes first."""
    known = [str(k) for k in known]
    same = [k for k in known if k.lower() == str(name).lower() and k != name]
    return same + [k for k in difflib.get_close_matches(str(name), known, n=3, cutoff=CUTOFF) if k not in same]


def hint(name: str, known) -> str:
    """`` (did you mean X?)`` or empty."""
    found = close(name, known)
    if not found:
        return ""
    return f" (did you mean {' or '.join(found[:2])}?)"


def unknown(kind: str, name: str, known, where: str = "") -> str:
    """One line: ``unknown parameter 'tua' of model drill (did you mean tau?); known: ...``."""
    known = list(known)
    return f"unknown {kind} {name!r}{where}{hint(name, known)}; known: {', '.join(map(str, known))}"
