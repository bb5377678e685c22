"""The firmware harness's instruction counter counts the SysTick's wraps (tests/firmware.py): on
mps2-an386 under ``qemu -icount shift=0`` a loop of n iterations of ``subs``/``bne`` (2 n
instructions, by the instruction set) is counted as 2 n, also across many wraps of a
counter reloaded every 4096 ticks (the measurement reloads every 2^24; one missed or doubled wrap
would be off by 163840 instructions here). Build tier: it cross-compiles and runs QEMU (0.5 s)."""
from __future__ import annotations

import firmware as fw
import pytest

pytestmark = pytest.mark.build

ITERATIONS = [0, 1000, 300_000, 2_000_000]
RELOAD = 0xFFF


def test_the_counter_counts_a_loop_of_known_length_across_wraps(tmp_path):
    cc, qemu = fw.need("arm-none-eabi-gcc"), fw.need("qemu-system-arm")
    source = tmp_path / "calibration.c"
    source.write_text(fw.calibration_source(ITERATIONS, RELOAD), encoding="utf-8")
    ticks = fw.calibration(fw.qemu(fw.link(tmp_path / "calibration.elf", [source], "m4f", "double", cc), "m4f", qemu))
    for n in ITERATIONS[1:]:
        expected = fw.LOOP_INSTRUCTIONS * n
        counted = (ticks[n] - ticks[0]) * fw.INSTRUCTIONS_PER_TICK
        wraps = expected / ((RELOAD + 1) * fw.INSTRUCTIONS_PER_TICK)
        # a tick each end, and the handler's few instructions per wrap
        assert abs(counted - expected) <= 2 * fw.INSTRUCTIONS_PER_TICK + 10 * wraps, (n, counted, expected)
