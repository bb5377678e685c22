"""What a generated header or docstring says of the measured undecided share of a verdict
function and of the bracket a search ends on, in double (the C double build and the
generated Python), from the differential run of ``python benchmarks/accuracy.py`` (seeded
log-uniform points over the function's accurate domain, 50-digit references independent of
the decider; :mod:`.records`). The generated C and Python keep their double error bounds (no
ball library on a controller): the share is what those bounds leave undecided."""
from __future__ import annotations

TOO_LITTLE = 0.5
"""A float build that leaves at least this share undecided decides too little: its header says
so and names the form that decides."""


def _rows(accuracy: dict, model: str, name: str, backends: tuple[str, ...]) -> list[dict]:
    return [r for r in accuracy.get("models", {}).get(model, [])
            if r["function"] == name and r["backend"] in backends and r["points"]]


def _percent(count: int, points: int) -> str:
    return f"{100.0 * count / points:.2g} %" if count else "none"


def _worst(rows: list[dict]) -> dict:
    """The row with the largest undecided share (then the widest bracket) of the backends measured."""
    return max(rows, key=lambda r: (r["undecided"] / r["points"], r["worst"], r["wrong"]))


def double_text(model: str, name: str, kind: str, accuracy: dict, gain: str = "", outputs: tuple = ()) -> str:
    """The measured sentence of the double build for a ``verdict`` (undecided share, wrong verdicts)
    or a ``search`` (the widest bracket relative to max(1, upper end), wrong sides, undecided share, and
    where it solves the edge the edge's worst error against the 50-digit edge; ``gain`` and the
    search's ``outputs`` name them); empty where nothing was measured."""
    rows = _rows(accuracy, model, name, ("python", "c"))
    if not rows or kind not in ("verdict", "search"):
        return ""
    row = _worst(rows)
    where = f"at {row['points']} seeded points of its accurate domain against 50-digit references"
    if kind == "verdict":
        return (f"Measured in double (C and Python, {accuracy.get('command', 'benchmarks/accuracy.py')}) {where}: "
                f"{_percent(row['undecided'], row['points'])} undecided, {row['wrong']} wrong verdicts.")
    lo, hi = (outputs + ("the lower end", "the upper end"))[:2]
    counts = (f"{row['wrong']} wrong sides, {_percent(row['undecided'], row['points'])} undecided (status "
              "undecided).")
    if "edge" in row and len(outputs) > 2:
        worst_edge = max(r.get("edge", 0.0) for r in rows)
        return (f"The edge {outputs[2]} is solved inside the bracket [{lo}, {hi}] of decided verdicts: measured in "
                f"double (C and Python, {accuracy.get('searches_command', accuracy.get('command'))}) {where}, "
                f"{outputs[2]} is at most {worst_edge:.2g} relative from the 50-digit edge, the bracket at most "
                f"{row['worst']:.2g} wide relative to max(1, {hi}), " + counts)
    return (f"The edge is known only to its bracket [{lo}, {hi}], which ends where the verdict's double error "
            f"bounds leave {gain} undecided (the accuracy above is the verdict's, not the edge's): measured in "
            f"double (C and Python) {where}, the bracket is at most {row['worst']:.2g} wide relative to max(1, "
            f"{hi}), " + counts)


def float_too_little(model: str, name: str, accuracy: dict) -> str:
    """Where the float build leaves at least :data:`TOO_LITTLE` undecided: a sentence saying so and
    naming what decides (the double build, with its measured share, and the host's certified
    verdicts); empty otherwise."""
    single = _rows(accuracy, model, name, ("c_float",))
    if not single or single[0]["undecided"] < TOO_LITTLE * single[0]["points"]:
        return ""
    double = _rows(accuracy, model, name, ("python", "c"))
    share = f" ({_percent(_worst(double)['undecided'], _worst(double)['points'])} undecided there)" if double else ""
    return (f"Float decides too little here: use the double build{share}, or decide on the host, where forcestab "
            "redoes what double leaves undecided in ball arithmetic (forcestab stability).")
