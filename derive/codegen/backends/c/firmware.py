"""The firmware build of the generated C, in one place: the warnings it compiles under
and the Cortex-M targets (compiler flags, QEMU board). The generated CMakeLists.txt,
Makefile and toolchain file, the tests' harness (tests/firmware.py) and the README
read them."""
from __future__ import annotations

import math

from ... import records

STRICT = ("-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Wdouble-promotion", "-Wconversion", "-Wfloat-equal",
          "-Wshadow", "-Werror")
"""The warnings every generated .c (and the test harness and the example) compiles under."""

TARGETS = {
    "m4f": {"cpu": ("-mcpu=cortex-m4", "-mfpu=fpv4-sp-d16", "-mfloat-abi=hard"), "machine": "mps2-an386"},
    "m7": {"cpu": ("-mcpu=cortex-m7", "-mfpu=fpv5-d16", "-mfloat-abi=hard"), "machine": "mps2-an500"},
}
"""The Cortex-M targets: compiler flags and the QEMU machine that emulates them."""

BUILD_FILES = {"c/CMakeLists.txt": "c/CMakeLists.txt.j2", "c/Makefile": "c/Makefile.j2",
               "c/arm-none-eabi.cmake": "c/arm-none-eabi.cmake.j2"}
"""Build files under generated/ and their templates."""


def build_files(env, models: list[str]) -> dict[str, str]:
    """The build files of generated/c for the ``models``."""
    targets = {name: list(t["cpu"]) for name, t in TARGETS.items()}
    return {path: env.get_template(template).render(models=models, strict=list(STRICT), targets=targets)
            for path, template in BUILD_FILES.items()}


MEASURED = records.FIRMWARE
"""Sizes, stack, instruction counts and float-against-double deviations on the targets
(written by benchmarks/firmware.py)."""


def read_measured() -> dict:
    """The record of benchmarks/firmware.py (empty if there is none yet)."""
    return records.read(MEASURED)


def _short(x: float) -> str:
    return f"{x:.2g}"


def _rate(count: int, points: int) -> str:
    return f"{100.0 * count / points:.0f} %" if count else "none"


def float_text(model: str, name: str, kind: str, accuracy: dict, firmware: dict) -> str:
    """What the header says of the float build of one function: its worst relative error
    against the 50-digit references over its float accurate domain (``accuracy``, the record of
    benchmarks/accuracy.py --float; ``kind`` value, verdict (the share undecided and the
    wrong verdicts) or search (the widest bracket and the wrong sides)), and its
    deviation from the double build at the test vectors (``firmware``)."""
    parts = []
    row = next((r for r in accuracy.get("models", {}).get(model, [])
                if r["function"] == name and r["backend"] == "c_float"), None)
    if row and row["points"]:
        worst = row["worst"]
        if kind == "search":
            parts.append(f"at {row['points']} points of its float accurate domain the bracket is at most "
                         f"{_short(worst)} wide relative to its upper end, {row['wrong']} wrong sides against "
                         f"50-digit references, "
                         f"{_rate(row['undecided'], row['points'])} undecided")
        elif kind == "verdict":
            parts.append(f"against 50-digit references at {row['points']} points of its float accurate domain: "
                         f"{_rate(row['undecided'], row['points'])} undecided, {row['wrong']} wrong verdicts")
        else:
            text = _short(worst) if math.isfinite(worst) else "unbounded"
            parts.append(f"worst relative error {text} against 50-digit references at {row['points']} points of "
                         "its float accurate domain" + (" (not accurate in float over all of it: use double there)"
                                                        if not worst < 1e-2 else ""))
    dev = firmware.get("float_vs_double", {}).get(model, {}).get(name)
    if dev:
        parts.append(f"{_short(dev['worst'])} from the double build at {dev['points']} test points"
                     + (f", a different status at {dev['status_differs']}" if dev["status_differs"] else ""))
    raised = firmware.get("exceptions", {}).get(model, {}).get("float", {})
    if raised.get("raised", {}).get(name):
        parts.append(f"overflow or invalid at {raised['raised'][name]} of {raised['points']} points of its float "
                     "accurate domain (its far ends exceed float's range)")
    return ("Float build (-DFORCESTAB_REAL=float): " + "; ".join(parts) + ".") if parts else ""


TARGET_NAMES = {"m4f": "Cortex-M4F", "m7": "Cortex-M7"}


def _count(n: int) -> str:
    return f"{n / 1e6:.2g} M" if n >= 1e6 else (f"{n / 1e3:.3g} k" if n >= 1e3 else str(n))


def table(record: dict) -> str:
    """The size, stack and time table of the README (markdown) from a record of
    benchmarks/firmware.py: per model, target and scalar type the text bytes of the
    object, the peak stack of any function, and the instructions of the three costliest
    functions at the test vectors (of a prepare/evaluate split: evaluate alone)."""
    lines = ["| model | target | type | text | peak stack | instructions (worst at the test vectors) |",
             "|---|---|---|---:|---:|---|"]
    for model, rows in sorted(record.get("models", {}).items()):
        for row in rows:
            costly = sorted(row["instructions"].items(), key=lambda kv: (-kv[1], kv[0]))[:3]
            lines.append(f"| {model} | {TARGET_NAMES[row['target']]} | {row['real']} | {row['text']} B "
                         f"| {max(row['stack'].values())} B | "
                         + ", ".join(f"{name} {_count(n)}" for name, n in costly) + " |")
    return "\n".join(lines) + "\n"
