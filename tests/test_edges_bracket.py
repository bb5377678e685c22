"""An edge value inside the search's bracket whose neighbourhood the verdicts leave
undecided (a root within 1e-12 of the axis: the boundary itself) keeps its value, enclosed
by the bracket's decided ends (derive.edges.refine); a value the verdicts contradict does not."""
from __future__ import annotations

from derive import edges

EDGE = 2.0**0.5


def _verdict(below: float, above: float):
    """Stable below EDGE(1 − below), unstable above EDGE(1 + above), undecided between."""
    def verdict(g: float):
        if g < EDGE * (1 - below):
            return True
        if g > EDGE * (1 + above):
            return False
        return None
    return verdict


def test_an_undecided_band_around_the_value_is_enclosed_by_the_bracket():
    """The value lies next to the bracket's unstable end (as the generated crossing gain does
    where the search bisected the verdicts): walking down from it by doubling steps leaves
    the bracket before a verdict is decided, so its decided end bounds the enclosure."""
    stable, unstable = EDGE * (1 - 1e-10), EDGE * (1 + 1e-13)
    found = edges.refine(_verdict(0.99e-10, 0.5e-13), None, stable, unstable, value=EDGE)
    assert found.value == EDGE and found.lo == stable and EDGE < found.hi <= unstable


def test_a_value_the_verdicts_contradict_is_not_kept():
    def verdict(g: float):
        return g < EDGE
    found = edges.refine(verdict, None, 1.0, 1.5, value=1.3)
    assert found is None


def test_the_undecided_band_still_asks_the_near_verdicts_first():
    found = edges.refine(_verdict(1e-13, 1e-13), None, 1.0, 2.0, value=EDGE)
    assert found.value == EDGE and found.hi - found.lo <= 1e-12 * EDGE


def test_a_wide_bracket_does_not_enclose_an_unconfirmed_value():
    """Undecided all the way from a decided end far away (an engine that could not converge)
    proves nothing about the value: no edge, the caller keeps its bracket."""
    found = edges.refine(lambda g: True if g == 0.0 else None, None, 0.0, 2 * EDGE, value=EDGE)
    assert found is None
