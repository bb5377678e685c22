"""A test harness for the generated C of one model, built for the host or for a Cortex-M
board under QEMU (tests/test_firmware.py, benchmarks/firmware.py).

:func:`harness_source` writes a C program that calls every generated function of a
model (and the prepare/evaluate split where there is one) at recorded input vectors
and prints, per call, the status, the floating-point exceptions raised and errno (host:
fenv; errno set adds 1 << 30), the peak stack (target: a painted stack) and the SysTick
ticks (target), and the bytes of every output, so that host and target results compare
to a tolerance. :func:`host_run`, :func:`target_elf` with :func:`qemu` build and run it;
:func:`parse` reads the lines.

The boards: mps2-an386 (Cortex-M4F, single-precision FPU) and mps2-an500 (Cortex-M7,
double-precision FPU), semihosting, newlib-nano; examples/cortex-m holds the start-up
code and the linker script. Under ``-icount shift=0`` QEMU advances its virtual clock
1 ns per instruction and the SysTick counts the 25 MHz board clock: one tick is
:data:`INSTRUCTIONS_PER_TICK` instructions.
"""
from __future__ import annotations

import os
import shutil
import struct
import subprocess
from dataclasses import dataclass
from pathlib import Path

import pytest
from conftest import CompiledC

from derive.codegen.backends.c import firmware as firmware_build

ROOT = Path(__file__).resolve().parent.parent
C_DIR = ROOT / "generated" / "c"
BOARD_DIR = ROOT / "examples" / "cortex-m"

STRICT = list(firmware_build.STRICT)
"""The warnings every generated .c (and the harness and the example) compiles under."""

TARGETS = {name: {"cpu": list(t["cpu"]), "machine": t["machine"]} for name, t in firmware_build.TARGETS.items()}
"""The Cortex-M targets: compiler flags and the QEMU machine (derive/codegen/backends/c/firmware.py)."""

INSTRUCTIONS_PER_TICK = 40
"""Instructions per SysTick tick under ``qemu -icount shift=0`` (1 ns each, 25 MHz clock)."""

STACK_PAINTED = 16384
"""Bytes below the harness's stack pointer painted before each call (the most a call may use)."""

_PRELUDE = r"""
#ifdef FORCESTAB_HARNESS_TIME
#define _POSIX_C_SOURCE 199309L
#include <time.h>
#endif
#include <stdio.h>
#include <string.h>
#ifdef FORCESTAB_HARNESS_FENV
#include <errno.h>
#include <fenv.h>
#define CHECKED_ (FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW)
#define ERRNO_ (1 << 30)
#endif
#ifdef FORCESTAB_HARNESS_TARGET
#include <stdint.h>
#define SYST_CSR (*(volatile uint32_t *)0xE000E010u)
#define SYST_RVR (*(volatile uint32_t *)0xE000E014u)
#define SYST_CVR (*(volatile uint32_t *)0xE000E018u)
#define PAINT_ 0xA5A5A5A5u

static uintptr_t stack_pointer_(void) __attribute__((always_inline));
static inline uintptr_t stack_pointer_(void)
{
    uintptr_t sp;
    __asm__ volatile("mov %0, sp" : "=r"(sp));
    return sp;
}

/* Paint [top - PAINTED, top - 64) so that the deepest word a call writes shows. */
static void __attribute__((noinline)) paint_(uintptr_t top)
{
    for (volatile uint32_t *p = (volatile uint32_t *)(top - PAINTED_); p < (volatile uint32_t *)(top - 64u); ++p) {
        *p = PAINT_;
    }
}

/* Bytes below top that a call wrote (the first word from the bottom that lost the paint). */
static unsigned long used_(uintptr_t top)
{
    const volatile uint32_t *p = (const volatile uint32_t *)(top - PAINTED_);
    while (p < (const volatile uint32_t *)(top - 64u) && *p == PAINT_) ++p;
    return (unsigned long)(top - (uintptr_t)p);
}
#endif

static unsigned long long ticks_;
static unsigned long stack_;
static int flags_;
#ifdef FORCESTAB_HARNESS_TARGET
/* The SysTick counts down from RELOAD_ to 0 and interrupts there: wraps_ counts the periods, so that a
   call of more than 2^24 ticks (671 M instructions) is counted right. */
static volatile uint32_t wraps_;
void forcestab_systick(void)
{
    wraps_ = wraps_ + 1u;
}

/* Ticks since the counter started: periods times (RELOAD_ + 1) plus the ticks into this one, read again
   if a wrap came between the reads (at 0 the interrupt of the period that ends there has been taken). */
static unsigned long long now_(void)
{
    uint32_t w, v;
    do {
        w = wraps_;
        v = SYST_CVR;
    } while (w != wraps_);
    return v == 0u ? (unsigned long long)w * (RELOAD_ + 1ull) - 1ull
                   : (unsigned long long)w * (RELOAD_ + 1ull) + (RELOAD_ - v);
}

static uintptr_t top_;
static unsigned long long start_;
#define BEGIN_() do { top_ = stack_pointer_(); paint_(top_); start_ = now_(); } while (0)
#define END_() do { ticks_ = now_() - start_; stack_ = used_(top_); } while (0)
#elif defined(FORCESTAB_HARNESS_TIME)
/* Host: the thread's CPU time of the call in ns (a ranking of the costly inputs, benchmarks/worst_case.py). */
static struct timespec start_;
static unsigned long long ns_(void)
{
    struct timespec t;
    (void)clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return (unsigned long long)t.tv_sec * 1000000000ull + (unsigned long long)t.tv_nsec;
}
#define BEGIN_() do { (void)clock_gettime(CLOCK_THREAD_CPUTIME_ID, &start_); } while (0)
#define END_() do { ticks_ = ns_() - ((unsigned long long)start_.tv_sec * 1000000000ull \
                                      + (unsigned long long)start_.tv_nsec); } while (0)
#elif defined(FORCESTAB_HARNESS_FENV)
#define BEGIN_() do { errno = 0; feclearexcept(FE_ALL_EXCEPT); } while (0)
#define END_() do { flags_ = fetestexcept(CHECKED_) | (errno ? ERRNO_ : 0); } while (0)
#else
#define BEGIN_() do { } while (0)
#define END_() do { } while (0)
#endif

/* A space and a count in decimal (newlib-nano's printf has no %llu). */
static void count_(unsigned long long n)
{
    const unsigned long high = (unsigned long)(n / 1000000000ull), low = (unsigned long)(n % 1000000000ull);
    if (high != 0ul) printf(" %lu%09lu", high, low);
    else printf(" %lu", low);
}

/* One line: name, vector, status, exceptions, stack, ticks, then the bytes of each output (big-endian hex). */
static void emit_(const char *name, int vector, int status, const forcestab_real *out, int count)
{
    printf("%s %d %d %d %lu", name, vector, status, flags_, stack_);
    count_(ticks_);
    for (int i = 0; i < count; ++i) {
        unsigned char bytes[sizeof(forcestab_real)];
        memcpy(bytes, &out[i], sizeof bytes);
        printf(" ");
        for (int b = (int)sizeof bytes - 1; b >= 0; --b) printf("%02x", (unsigned)bytes[b]);
    }
    printf("\n");
}
"""


def _literal(x: float) -> str:
    if x != x:
        return "FORCESTAB_NAN"
    if x in (float("inf"), float("-inf")):
        return ("-" if x < 0 else "") + "FORCESTAB_INF"
    return f"(forcestab_real){float(x).hex()}"


def _outputs(spec: dict) -> list[tuple[str, int]]:
    return [(o["name"], max(1, _size(o))) for o in spec["outputs"]]


def _size(output: dict) -> int:
    size = 1
    for s in output["shape"]:
        size *= s
    return size


def _call_block(label: str, call: str, spec: dict, vectors: list[list[float]], inputs: list[str],
                setup: str = "") -> str:
    """C that calls ``call`` (with ``in_[v][k]`` for input k and the output arrays) at every vector."""
    outs = _outputs(spec)
    total = sum(n for _, n in outs)
    rows = ",\n        ".join("{" + ", ".join(_literal(x) for x in v) + "}" for v in vectors)
    args = ", ".join([f"in_[v][{k}]" for k in range(len(inputs))] + [f"out_ + {sum(n for _, n in outs[:i])}"
                                                                      for i in range(len(outs))])
    return f"""    {{
        static const forcestab_real in_[{len(vectors)}][{len(inputs)}] = {{
        {rows}}};
        for (int v = 0; v < {len(vectors)}; ++v) {{
            forcestab_real out_[{total}];
            int status;
{setup}            BEGIN_();
            status = {call.format(args=args)};
            END_();
            emit_("{label}", v, status, out_, {total});
        }}
    }}
"""


TARGET_SETUP = ("#ifdef FORCESTAB_HARNESS_TARGET\n    SYST_RVR = RELOAD_;\n    SYST_CVR = 0u;\n"
                "    SYST_CSR = 7u; /* processor clock, interrupt at 0 (wraps_), enabled */\n#endif\n")
"""The harness's SysTick set-up on a board."""

RELOAD = 0xFFFFFF
"""The SysTick reload value of a harness: the full 24 bits (a wrap every 2^24 ticks)."""


def harness_source(model: str, vectors: dict[str, list[list[float]]], manifest: dict, reload: int = RELOAD) -> str:
    """The harness program of ``model``: for each function name in ``vectors`` (in that
    order) a call at each of its vectors (inputs in the manifest's order); a function
    with a prepare/evaluate split also as ``<name>/evaluate`` (prepare, then evaluate at
    the same gain: the cost of evaluate alone, the same outputs). ``reload``: the SysTick
    reload value (a smaller one makes the wrap counter work often, tests/test_firmware_wraps.py)."""
    functions = manifest["models"][model]["functions"]
    blocks = []
    for name, rows in vectors.items():
        spec = functions[name]
        inputs = [i["name"] for i in spec["inputs"]]
        blocks.append(_call_block(name, spec["backends"]["c"] + "({args})", spec, rows, inputs))
        prepared = spec.get("prepared")
        if prepared:
            gain = inputs.index(prepared["gain"])
            fixed = [f"in_[v][{k}]" for k in range(len(inputs)) if k != gain]
            setup = (f"            {prepared['prepared']} prepared_;\n"
                     f"            (void){prepared['prepare']}({', '.join(fixed)}, &prepared_);\n")
            outs = _outputs(spec)
            call = (f"{prepared['evaluate']}(&prepared_, in_[v][{gain}], "
                    + ", ".join(f"out_ + {sum(n for _, n in outs[:i])}" for i in range(len(outs))) + ")")
            blocks.append(_call_block(f"{name}/evaluate", call, spec, rows, inputs, setup))
    return (f'/* harness of {model} (tests/firmware.py) */\n#include "{model}.h"\n'
            f"#define PAINTED_ {STACK_PAINTED}u\n#define RELOAD_ {reload:#x}u\n" + _PRELUDE
            + "\nint main(void)\n{\n" + TARGET_SETUP + "".join(blocks) + '    printf("done\\n");\n    return 0;\n}\n')


LOOP_INSTRUCTIONS = 2
"""Instructions per iteration of the calibration loop (``subs``, ``bne``)."""


def calibration_source(iterations: list[int], reload: int = RELOAD) -> str:
    """A board program that times, with the harness's counter (its wraps included), a loop of
    ``subs``/``bne`` (:data:`LOOP_INSTRUCTIONS` per iteration) run each number of ``iterations``
    times, and prints ``loop <iterations> <ticks>`` per loop, then ``done``."""
    loops = "".join(f"    loop_({n}u);\n" for n in iterations)
    return ("/* calibration of the harness counter (tests/firmware.py) */\ntypedef double forcestab_real;\n"
            f"#define FORCESTAB_HARNESS_TARGET 1\n#define PAINTED_ {STACK_PAINTED}u\n#define RELOAD_ {reload:#x}u\n"
            + _PRELUDE + r"""
static void __attribute__((noinline)) loop_(uint32_t n)
{
    uint32_t k = n;
    BEGIN_();
    if (k != 0u) __asm__ volatile("1: subs %0, %0, #1\n\tbne 1b" : "+r"(k) : : "cc");
    END_();
    printf("loop %lu", (unsigned long)n);
    count_(ticks_);
    printf("\n");
}

int main(void)
{
""" + TARGET_SETUP + loops + '    (void)emit_;\n    printf("done\\n");\n    return 0;\n}\n')


def calibration(text: str) -> dict[int, int]:
    """Ticks per iteration count from the output of :func:`calibration_source`."""
    lines = text.strip().splitlines()
    if not lines or lines[-1] != "done":
        raise AssertionError(f"the calibration did not finish:\n{text[-2000:]}")
    return {int(n): int(t) for _, n, t in (line.split() for line in lines[:-1])}


@dataclass
class Call:
    """One line of the harness output."""
    name: str
    vector: int
    status: int
    flags: int
    stack: int
    ticks: int
    outputs: list[float]

    @property
    def instructions(self) -> int:
        return self.ticks * INSTRUCTIONS_PER_TICK


def parse(text: str, real: str) -> list[Call]:
    """The calls printed by a harness (``real``: double or float); the last line must be ``done``."""
    lines = text.strip().splitlines()
    if not lines or lines[-1] != "done":
        raise AssertionError(f"the harness did not finish:\n{text[-2000:]}")
    code, width = ("<d", 16) if real == "double" else ("<f", 8)
    calls = []
    for line in lines[:-1]:
        name, vector, status, flags, stack, ticks, *outs = line.split()
        values = [struct.unpack(code, bytes.fromhex(h)[::-1])[0] for h in outs]
        assert all(len(h) == width for h in outs), line
        calls.append(Call(name, int(vector), int(status), int(flags), int(stack), int(ticks), values))
    return calls


def run(command: list, **kwargs) -> subprocess.CompletedProcess:
    return subprocess.run([str(c) for c in command], capture_output=True, text=True, **kwargs)


def _built(command: list) -> None:
    done = run(command)
    if done.returncode != 0 or done.stderr.strip():
        raise AssertionError(f"{' '.join(map(str, command))}\n{done.stderr}")


def host_flags(real: str) -> list[str]:
    """Compiler flags of a generated .c for the host in the scalar type ``real`` (the strict
    warnings, as tests/test_c_embedded.py compiles it too)."""
    return [*STRICT, "-O2", "-ffp-contract=off", "-fPIC", f"-DFORCESTAB_REAL={real}"]


def _objects(compiled: CompiledC, cc: str, flags: list, sources: list, extra: list = ()) -> list[Path]:
    """The objects of ``sources``: a generated .c under exactly ``flags`` (it includes only its
    own header, so that its object is shared with every other build under those flags), a
    harness or example source with ``extra`` and the generated folder on the include path."""
    return [compiled.object(cc, flags if Path(s).parent == C_DIR else [*flags, *extra, f"-I{C_DIR}"], s)
            for s in sources]


def host_run(model: str, source: str, real: str, folder: Path, cc: str = "gcc",
             compiled: CompiledC | None = None, timed: bool = False) -> list[Call]:
    """Build the harness for the host (strict flags, fenv checks; ``timed``: instead the
    thread CPU time of each call in ns as its ticks) and run it; the objects come from
    ``compiled`` (the session's, in the tests) or are built into ``folder``."""
    harness = folder / f"harness_{model}_{real}{'_timed' if timed else ''}.c"
    harness.write_text(source, encoding="utf-8")
    exe = harness.with_suffix("")
    exe = exe.with_name(f"{exe.name}_{Path(cc).name}")
    objects = _objects(compiled or CompiledC(folder), cc, host_flags(real), [harness, C_DIR / f"{model}.c"],
                       ["-DFORCESTAB_HARNESS_TIME" if timed else "-DFORCESTAB_HARNESS_FENV"])
    _built([cc, *objects, "-o", exe, "-lm"])
    done = run([exe])
    assert done.returncode == 0, done.stderr
    return parse(done.stdout, real)


def target_flags(target: str, real: str) -> list[str]:
    """Compiler flags of a generated .c for a Cortex-M target in the scalar type ``real``."""
    return ["-mthumb", *TARGETS[target]["cpu"], *STRICT, "-Os", "-ffp-contract=off", "-fno-math-errno",
            f"-DFORCESTAB_REAL={real}"]


def target_elf(model: str, source: str, target: str, real: str, folder: Path, cc: str,
               compiled: CompiledC | None = None) -> Path:
    """The harness linked for a board (newlib-nano, semihosting)."""
    harness = folder / f"harness_{model}_{real}_{target}.c"
    harness.write_text(source, encoding="utf-8")
    return link(folder / f"harness_{model}_{real}_{target}.elf", [harness, C_DIR / f"{model}.c"], target, real, cc,
                ["-DFORCESTAB_HARNESS_TARGET"], compiled)


BOARD_SPECS = ["--specs=nano.specs", "--specs=rdimon.specs"]
"""newlib-nano with semihosting: at compile time (its headers) and at link time."""


def link(elf: Path, sources: list, target: str, real: str, cc: str, extra: list = (),
         compiled: CompiledC | None = None) -> Path:
    """``sources`` compiled under the strict flags and linked for a board with the start-up
    code of examples/cortex-m (newlib-nano with float printf, semihosting); the objects come
    from ``compiled`` (the session's, in the tests) or are built beside ``elf``."""
    flags = [*target_flags(target, real), *BOARD_SPECS]
    objects = _objects(compiled or CompiledC(elf.parent), cc, flags, [*sources, BOARD_DIR / "startup.c"], extra)
    _built([cc, *flags, *objects, "-T", BOARD_DIR / "mps2.ld", "-u", "_printf_float", "-Wl,--gc-sections",
            "-o", elf, "-lm"])
    return elf


CONTROLLER = ROOT / "examples" / "controller"
CONTROLLER_MODELS = ("act_and_wait", "drill")
"""The example controller and the generated models it uses."""


def controller_sources() -> list[Path]:
    return [CONTROLLER / "controller.c", *[C_DIR / f"{m}.c" for m in CONTROLLER_MODELS]]


def controller_host(real: str, folder: Path, cc: str = "gcc",
                    compiled: CompiledC | None = None) -> subprocess.CompletedProcess:
    """Build the example controller for the host (strict flags) and run it."""
    exe = folder / f"controller_{real}"
    _built([cc, *_objects(compiled or CompiledC(folder), cc, host_flags(real), controller_sources()), "-o", exe, "-lm"])
    return run([exe])


def qemu(elf: Path, target: str, qemu_binary: str) -> str:
    """Run an ELF on the target's board with semihosting; its standard output."""
    done = run([qemu_binary, "-M", TARGETS[target]["machine"], "-nographic", "-monitor", "none",
                "-semihosting-config", "enable=on,target=native", "-icount", "shift=0", "-kernel", elf])
    assert done.returncode == 0, f"qemu exit {done.returncode}:\n{done.stdout[-2000:]}\n{done.stderr[-2000:]}"
    return done.stdout


def object_size(model: str, target: str, real: str, folder: Path, cc: str,
                compiled: CompiledC | None = None) -> dict[str, int]:
    """Text bytes of the generated object for a target: total and per function symbol."""
    obj = (compiled or CompiledC(folder)).object(cc, [*target_flags(target, real), "-ffunction-sections"],
                                                 C_DIR / f"{model}.c")
    nm = shutil.which(Path(cc).name.replace("gcc", "nm")) or "arm-none-eabi-nm"
    done = run([nm, "--size-sort", "-S", obj])
    sizes = {}
    for line in done.stdout.splitlines():
        parts = line.split()
        if len(parts) == 4 and parts[2] in "Tt":
            sizes[parts[3]] = int(parts[1], 16)
    sizes["total"] = sum(sizes.values())
    return sizes


def domain_vectors(model: str, real: str, points: int, seed: int) -> dict[str, list[list[float]]]:
    """Per generated function with an accurate domain: ``points`` seeded points of that
    domain in the scalar type ``real`` (in float the float build's narrower one where
    declared; derive.pipeline.reference.sample; rounded to float), inputs in order."""
    import numpy as np

    from derive import models
    from derive.pipeline import reference
    derivation = models.derivation(model)
    found = {}
    for i, fn in enumerate(derivation.functions):
        if fn.accuracy is None:
            continue
        chosen = reference.sample(derivation, fn, points, seed + i, real)
        if real == "float":
            chosen = [{k: float(np.float32(v)) for k, v in p.items()} for p in chosen]
        found[fn.name] = [[p[n] for n in fn.inputs] for p in chosen]
    return found


def tool(name: str) -> str | None:
    return shutil.which(name)


def in_ci() -> bool:
    return os.environ.get("CI", "").strip().lower() not in ("", "0", "false", "no")


def need(name: str) -> str:
    """The path of the tool ``name``: a test without it is skipped, or fails in CI."""
    path = tool(name)
    if path is None:
        if in_ci():
            pytest.fail(f"{name} is required in CI but not found on PATH")
        pytest.skip(f"{name} not found on PATH (set CI=true to make this a failure)")
    return path
