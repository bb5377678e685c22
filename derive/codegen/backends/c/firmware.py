"""The firmware build of the generated C, in one place: the warnings it compiles under
and the Cortex-M targets (compiler flags, QEMU board). The generated CMakeLists.txt,
Makefile and toolchain file, the tests' harness (tests/firmware.py) and the README
read them."""
from __future__ import annotations

import math

from ... import records, shares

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
    if not parts:
        return ""
    note = shares.float_too_little(model, name, accuracy) if kind in ("verdict", "search") else ""
    return "Float build (-DFORCESTAB_REAL=float): " + "; ".join(parts) + "." + (f" {note}" if note else "")


TARGET_NAMES = {"m4f": "Cortex-M4F", "m7": "Cortex-M7"}


def _count(n: int) -> str:
    return f"{n / 1e6:.2g} M" if n >= 1e6 else (f"{n / 1e3:.3g} k" if n >= 1e3 else str(n))


def _instructions(n: int) -> str:
    """An instruction count to three digits: 5.92 G, 198 M, 70.3 k."""
    for scale, unit in ((1e9, " G"), (1e6, " M"), (1e3, " k")):
        if n >= scale:
            return f"{n / scale:.3g}{unit}"
    return str(n)


def _time(n: int) -> str:
    """The time of ``n`` instructions at :data:`CLOCK`, one a cycle."""
    t = n / CLOCK
    return f"{t:.3g} s" if t >= 1.0 else f"{t * 1e3:.3g} ms"


CLOCK = 168e6
"""The clock of the Cortex-M4F the stated costs are put in time for (Hz, e.g. an STM32F4)."""
PERIOD = 1e-3
"""The control period the real-time form is sized for (s): a 1 kHz loop."""


def _share(count: int, points: int) -> str:
    return f"{100.0 * count / points:.2g} %" if count else "none"


def _budget_box(row: dict) -> str:
    """Where the budget ran out inside the box the benchmark narrowed: ``none of 1000 with tau in [...]``."""
    narrowed = {k: v for k, v in row["budget_box"].items() if v != row["box"][k]}
    box = ", ".join(f"{k} in [{lo:.3g}, {hi:.3g}]" for k, (lo, hi) in sorted(narrowed.items()))
    return f"{_share(row['budget_box_refused'], row['budget_box_points'])} of {row['budget_box_points']} with {box}"


def worst_text(model: str, name: str, record: dict, cells: int) -> str:
    """What the header says of the worst case of one exact crossing function, from the record of
    benchmarks/worst_case.py: the most instructions per target and type at the costliest inputs
    found, and the share of the sampled domain where the budget of ``cells`` evaluations ran out
    (and, where the benchmark narrows the domain, that it ran out nowhere there)."""
    row = record.get("worst_case", {}).get("models", {}).get(model, {}).get(name)
    if not row:
        return ""
    n = row["instructions"]
    refused = any(s != 0 for by in row["statuses"].values() for v in by.values() for s in v)
    c = _instructions
    text = (f"Worst case (QEMU -icount, arm-none-eabi-gcc -Os, benchmarks/worst_case.py): {c(n['m4f']['double'])} "
            f"instructions on Cortex-M4F in double, {c(n['m4f']['float'])} in float "
            f"({_time(n['m4f']['float'])} at {CLOCK / 1e6:.0f} MHz), {c(n['m7']['double'])} and "
            f"{c(n['m7']['float'])} on Cortex-M7, at the costliest inputs a search found (log-uniform points "
            "of the inputs' typical ranges, 1e-3 to 1e3 where none is declared, then local refinement"
            + (f"; a call that ends at its budget of {cells} evaluations" if refused else "") + "). "
            )
    if not row["budget_refused"]:
        return text + f"The budget never ran out at {row['points']} such points."
    text += f"The budget ran out at {_share(row['budget_refused'], row['points'])} of {row['points']} such points"
    if "budget_box" in row:
        text += f" ({_budget_box(row)})"
    return text + ": there it refuses (FORCESTAB_EUNDECIDED), never a wrong result."


TRACKED = {"gain": "drill_fstar_exact", "delay": "drill_tau_margin_exact", "real": "two_dof_delay_stable_P_exact"}
"""The crossing whose real-time form benchmarks/worst_case.py measures for each kind of track."""


def track_text(kinds: tuple[str, ...], record: dict) -> str:
    """The cost of the real-time form (``<name>_track``) from the record of benchmarks/worst_case.py:
    per kind of track (gain, delay, real) the most instructions of a track over its measured path on
    each target and type, and the share of a 1 kHz period of a 168 MHz Cortex-M4F in float."""
    found = record.get("track", {})
    rows = [(k, found[TRACKED[k]]) for k in kinds if TRACKED[k] in found]
    if not rows:
        return "not measured yet"
    c = _instructions
    parts = [f"a {k} track {c(r['m4f']['float']['most'])} instructions on Cortex-M4F in float "
             f"({c(r['m4f']['double']['most'])} in double), on Cortex-M7 "
             f"{c(r['m7']['float']['most'])} in float ({c(r['m7']['double']['most'])} in double)" for k, r in rows]
    most = max(r["m4f"]["float"]["most"] for _, r in rows)
    return ("; ".join(parts) + f": at most {100.0 * most / (CLOCK * PERIOD):.2g} % of a 1 kHz period of a "
            f"{CLOCK / 1e6:.0f} MHz M4F in float")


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


def worst_table(record: dict) -> str:
    """The worst-case table of the embedding page (markdown) from the record of
    benchmarks/worst_case.py: per exact crossing function the most instructions on each target and
    type at the costliest inputs found, and the share of its sampled domain where the budget ran out."""
    lines = ["| model | function | M4F double | M4F float | M7 double | M7 float | M4F float at 168 MHz "
             "| budget ran out |", "|---|---|---:|---:|---:|---:|---:|---|"]
    for model, functions in sorted(record.get("worst_case", {}).get("models", {}).items()):
        for name, row in sorted(functions.items()):
            n = row["instructions"]
            budget = f"{_share(row['budget_refused'], row['points'])} of {row['points']}"
            if "budget_box" in row:
                budget += f"; {_budget_box(row)}"
            c = _instructions
            lines.append(f"| {model} | {name} | {c(n['m4f']['double'])} | {c(n['m4f']['float'])} "
                         f"| {c(n['m7']['double'])} | {c(n['m7']['float'])} "
                         f"| {_time(n['m4f']['float'])} | {budget} |")
    return "\n".join(lines) + "\n"


def track_table(record: dict) -> str:
    """The cost table of the real-time form (markdown) from the record of benchmarks/worst_case.py:
    per target and type the most instructions of a track over its path and those of its prepare."""
    found = record.get("track", {})
    names = [TRACKED[k] for k in ("gain", "delay", "real") if TRACKED[k] in found]
    lines = ["| target | scalar | gain track (fstar) | delay track (tau_margin) | real-case track (stable_P) "
             "| prepare (fstar / tau_margin / stable_P) |", "|---|---|---:|---:|---:|---:|"]
    for target in ("m4f", "m7"):
        for real in ("float", "double"):
            rows = [found[n][target][real] for n in names]
            lines.append(f"| {TARGET_NAMES[target]} | {real} | " + " | ".join(_instructions(r["most"]) for r in rows)
                         + " | " + " / ".join(_instructions(r["prepare"]) for r in rows) + " |")
    return "\n".join(lines) + "\n"
