"""The status codes of the generated C, defined once: the ``forcestab_status`` enum every
generated header declares (rendered from :class:`Status`), the run time's reading of a
C status (:mod:`derive.runtime`) and the manifest's words for it. Besides these, a C
function returns k > 0 when its k-th input (then its k-th condition, numbered on after
the inputs) is NaN, infinite or outside its domain."""
from __future__ import annotations

import enum


class Status(enum.IntEnum):
    """A status code of the generated C, with its C name (:attr:`c_name`) and what it
    means (:attr:`meaning`, the comment beside it in the header)."""

    meaning: str

    def __new__(cls, value: int, meaning: str) -> Status:
        member = int.__new__(cls, value)
        member._value_ = value
        member.meaning = meaning
        return member

    OK = 0, "done: the outputs hold the result"
    ENULL = -1, "an output pointer (or the prepared struct) is NULL"
    EUNSTABLE = -2, "a search: the lower end of its gain is already unstable"
    EUNDECIDED = -3, "a verdict or search: a deciding quantity lies within its error bound"
    ETRACK = -4, "a track function: it lost the crossing it follows (run its prepare function again)"

    @property
    def c_name(self) -> str:
        """The enumerator in C (``FORCESTAB_OK``, ...)."""
        return f"FORCESTAB_{self.name}"

    def in_c(self) -> str:
        """The C name with the value, as the manifest states it: ``FORCESTAB_EUNDECIDED (-3)``."""
        return f"{self.c_name} ({self.value})"
