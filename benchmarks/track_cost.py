"""Instructions per call of the real-time form (``<name>_track``, templates/c/track.j2) of the
exact crossings of the drill and two_dof_delay on Cortex-M4F and M7 under QEMU (``-icount shift=0``, SysTick ticks
of :data:`tests/firmware.INSTRUCTIONS_PER_TICK` instructions), in float and double: the most
and the fewest over a slow path of 200 cycles (after one prepare), and the prepare's.

    python benchmarks/track_cost.py [--targets m4f m7]

benchmarks/worst_case.py runs the same harness and writes the numbers into derive/codegen/measured/firmware.json
(``track``), which the header comment of the track functions and docs/worst-case.md quote.
"""
from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))

import firmware as fw  # noqa: E402

_X = "FORCESTAB_REAL_X"
CALLS = {
    "drill_fstar_exact": (f"{_X}(0.5), {_X}(0.3), {_X}(1.0), x", 0.5, 1.0),
    "drill_tau_margin_exact": (f"{_X}(0.5), {_X}(0.3), {_X}(1.0), x", 2.0, 4.0),
    "two_dof_delay_stable_P_exact": (f"x, {_X}(5.0), {_X}(100.0), {_X}(500000.0), {_X}(1000000.0)", 0.01, 0.015),
}
"""Per crossing (model_name): its inputs with the moving one as x, and the path of x (geometric, 200 cycles)."""

HARNESS = r"""
#include <stdint.h>
#include <stdio.h>
#include "drill.h"
#include "two_dof_delay.h"
#define SYST_CSR (*(volatile uint32_t *)0xE000E010u)
#define SYST_RVR (*(volatile uint32_t *)0xE000E014u)
#define SYST_CVR (*(volatile uint32_t *)0xE000E018u)
#define CYCLES 200

static unsigned long ticks_(uint32_t start) { return (unsigned long)((start - SYST_CVR) & 0xFFFFFFu); }

int main(void)
{
    SYST_RVR = 0xFFFFFFu;
    SYST_CVR = 0u;
    SYST_CSR = 5u;
%(blocks)s
    return 0;
}
"""

BLOCK = r"""
    {
        forcestab_%(name)s_state state;
        forcestab_real edge, omega, x = FORCESTAB_REAL_X(%(start)r);
        const forcestab_real ratio = FORCESTAB_REAL_X(%(ratio)r);
        unsigned long most = 0, fewest = 0xFFFFFFFFul, prepare;
        int lost = 0;
        SYST_CVR = 0u;
        uint32_t start = SYST_CVR;
        int status = forcestab_%(name)s_prepare(%(inputs)s, &state, &edge, &omega);
        prepare = ticks_(start);
        for (int i = 0; i < CYCLES && status == 0; ++i) {
            x *= ratio;
            SYST_CVR = 0u;
            start = SYST_CVR;
            status = forcestab_%(name)s_track(%(inputs)s, &state, &edge, &omega);
            const unsigned long t = ticks_(start);
            if (status != 0) {
                lost = 1;
                status = forcestab_%(name)s_prepare(%(inputs)s, &state, &edge, &omega);
                continue;
            }
            if (t > most) most = t;
            if (t < fewest) fewest = t;
        }
        printf("%(name)s %%d %%d %%lu %%lu %%lu\n", status, lost, prepare, fewest, most);
    }
"""


def harness() -> str:
    blocks = []
    for name, (inputs, start, end) in CALLS.items():
        blocks.append(BLOCK % {"name": name, "inputs": inputs, "start": start, "ratio": (end / start) ** (1 / 200)})
    return ("#define FORCESTAB_REAL_X(v) ((forcestab_real)(v))\n" + HARNESS) % {"blocks": "".join(blocks)}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--targets", nargs="+", default=["m4f", "m7"], choices=sorted(fw.TARGETS))
    args = parser.parse_args(argv)
    qemu = fw.tool("qemu-system-arm")
    cc = fw.tool("arm-none-eabi-gcc")
    if qemu is None or cc is None:
        print("needs qemu-system-arm and arm-none-eabi-gcc", file=sys.stderr)
        return 2
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        source = folder / "track_cost.c"
        source.write_text(harness(), encoding="utf-8")
        print("target real function status lost prepare_instructions track_fewest track_most")
        for target in args.targets:
            for real in ("float", "double"):
                sources = [source, fw.C_DIR / "drill.c", fw.C_DIR / "two_dof_delay.c"]
                elf = fw.link(folder / f"track_{target}_{real}.elf", sources, target, real, cc, ["-Wno-error"])
                for line in fw.qemu(elf, target, qemu).splitlines():
                    name, status, lost, *ticks = line.split()
                    counts = [int(t) * fw.INSTRUCTIONS_PER_TICK for t in ticks]
                    print(target, real, name, status, lost, *counts)
    return 0


if __name__ == "__main__":
    sys.exit(main())
