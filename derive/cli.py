"""The ``forcestab`` command: a thin shell over :mod:`derive.api`."""
from __future__ import annotations

import argparse
import importlib.util
import json
import math
import os
import signal
import sys
import warnings
from pathlib import Path

from . import __version__, api, cli_simulate, describe, files
from .decide import Undecided
from .plausible import PlausibilityWarning

DESCRIPTION = """Stability of force-controlled machines with delay and sampling: evaluate the
generated formulas, decide stability, find stable gain intervals, critical gains and
delay margins, and regenerate the evaluators (C, Python, CasADi) from the models.

Start with `forcestab models` (the models) and `forcestab models MODEL` (its parameters,
functions and methods); `forcestab COMMAND --help` shows examples."""
EXIT_CODES = f"""exit codes:
  0  done: the answer is decided
  1  check: generated/ is stale
  2  bad input (one line on stderr naming the parameter)
  3  undecided: a verdict could not be decided (within its error bound, the exact
     engine did not converge, or a point outside the accurate domain); what was
     decided is printed, the reason goes to stderr
  130  interrupted (Ctrl-C); nothing is left half-written
  141  the reader of the output went away (e.g. `| head`)

environment:
  FORCESTAB_MODELS     folders written by `forcestab generate --model FILE --out DIR`
                       (separated by '{os.pathsep}'), used beside the built-in models
  FORCESTAB_GENERATED  a generated folder used instead of the packaged one
  FORCESTAB_CACHE      the private folder of compiled C (default $XDG_CACHE_HOME/forcestab
                       or ~/.cache/forcestab; refused unless only you may write it)"""
OPTIONS = ("method", "backend", "samples", "range", "lo", "hi", "json", "sensitivities", "out", "models", "model",
           "offset", "duration", "steps", "state", "points")
"""Names that are options of the command line, never model parameters."""
DRILL = "m1=2 k=8e3 T=0.015 b=0 JG=1.14e-6 r=0.057 j=350 Mp=0.0147 Mn=0.0049 phi_n=628 Un=27 M2=0.5"
"""The drill robot of the README examples, in physical units."""
EXAMPLES = {
    "generate": ["forcestab generate                         # rewrite the checkout's generated/",
                 "forcestab generate --out /tmp/gen          # into another folder",
                 "forcestab generate --model examples/force_1dof.py --out build/force_1dof",
                 "                                           # your own model file, anywhere"],
    "check": ["forcestab check                            # exit 1 with a diff if generated/ is stale",
              "forcestab check --model examples/force_1dof.py --out build/force_1dof"],
    "models": ["forcestab models                           # every model, one line each",
               "forcestab models drill                     # parameters, functions, methods of one model",
               "forcestab models drill --json              # the same as JSON"],
    "eval": ["forcestab eval drill fstar alpha=0.5 beta=0 mu=0.3 tau=0.1",
             "forcestab eval drill fstar alpha=0.5 beta=0 mu=0.3 tau=0.1 --backend c",
             "forcestab eval drill fstar alpha=0.5 beta=0 mu=0.3 tau=0.1 --backend casadi --sensitivities",
             f"forcestab eval drill kF_star_exact {DRILL}"],
    "stability": ["forcestab stability drill alpha=0.5 beta=0 mu=0.3 f=4 tau=0.1",
                  "forcestab stability drill alpha=0.5 beta=0 mu=0.3 f=4 tau=0.1 --method lag --json",
                  f"forcestab stability drill kF=0.05 {DRILL}      # physical units"],
    "intervals": ["forcestab intervals drill f --range 0:20 alpha=0.5 beta=0 mu=0.3 tau=0.1",
                  "forcestab intervals two_dof_delay P --range -1:3 tau=0.01 --method pade22"],
    "critical": ["forcestab critical drill f alpha=0.5 beta=0 mu=0.3 tau=0.1",
                 f"forcestab critical drill kF {DRILL}      # -> kF = 0.0944 V/N"],
    "margin": ["forcestab margin drill tau alpha=0.5 beta=0 mu=0.3 f=2",
               "forcestab margin drill T kF=0.1 " + DRILL.replace("T=0.015 ", "")],
    "chart": ["forcestab chart drill alpha=0.5 beta=0 mu=0.3 --x tau:0.01:3:120 --y f:0:20:120 -o chart.png",
              "forcestab chart force_pi --models build/force_pi T=0.002 --x kp:0.01:0.3:60 --y ki:1:100:60 "
              "--let Ti=kp/ki --csv chart.csv"],
    "robustness": ["forcestab robustness drill alpha=0.5 beta=0 mu=0.3 f=2 tau=0.2 --tolerance mu=10% --samples 500"],
    "bench": ["forcestab bench drill --points 500 -o /tmp/bench.md"],
    **cli_simulate.EXAMPLES,
    "reproduce": ["forcestab reproduce drill -o /tmp/drill --mkdir      # the paper's figures (SVG + PNG) and tables"],
}
"""Examples shown by ``forcestab COMMAND --help``."""
MODELS_OPTION = ("folder written by `forcestab generate --model FILE --out DIR` whose models to use beside the "
                 "built-in ones (repeatable; also $FORCESTAB_MODELS)")


def _lets(pairs: list[str]) -> dict[str, str]:
    """``--let NAME=EXPR`` options as a dict; ValueError for a malformed or repeated one."""
    found = {}
    for pair in pairs:
        name, sep, text = pair.partition("=")
        if not sep or not name.strip() or not text.strip():
            raise ValueError(f"--let expects NAME=EXPR, got {pair!r}")
        if name.strip() in found:
            raise ValueError(f"--let {name.strip()} given twice")
        found[name.strip()] = text.strip()
    return found


def _params(pairs: list[str]) -> dict[str, str]:
    params = {}
    for pair in pairs:
        name, sep, value = pair.partition("=")
        if not sep or not name:
            raise ValueError(f"expected name=value, got {pair!r}")
        if name in OPTIONS:
            flag = "--range LO:HI" if name in ("lo", "hi", "range") else f"--{name}"
            raise ValueError(f"{name} is an option, not a model parameter: use {flag}")
        if name in params:
            raise ValueError(f"parameter {name} given twice")
        params[name] = value
    return params


def _range(text: str) -> tuple[str, str]:
    lo, sep, hi = text.partition(":")
    if not sep:
        raise ValueError(f"--range must be LO:HI, got {text!r}")
    return lo, hi


def _strict(data):
    """JSON-safe copy: non-finite floats become the strings "inf", "-inf", "nan"."""
    if isinstance(data, float) and not math.isfinite(data):
        return str(data)
    if isinstance(data, dict):
        return {k: _strict(v) for k, v in data.items()}
    if isinstance(data, (list, tuple)):
        return [_strict(v) for v in data]
    return data


def _show(data, as_json: bool) -> None:
    if as_json:
        print(json.dumps(_strict(data), indent=2, allow_nan=False))
    elif isinstance(data, dict):
        for key, value in data.items():
            print(f"{key} = {value}")
    else:
        for item in data:
            print(item)


class _Parser(argparse.ArgumentParser):
    """Usage errors as one line and exit code 2."""

    def error(self, message):
        self.exit(2, f"forcestab: {message}\n")


def _command(sub, name: str, text: str, details: str = ""):
    """A subcommand with its one-line ``text``, the ``details`` and its examples."""
    examples = EXAMPLES.get(name, [])
    epilog = "examples:\n" + "\n".join(f"  {e}" for e in examples) if examples else None
    return sub.add_parser(name, help=text, description=text[0].upper() + text[1:] + "." + (
        f"\n\n{details}" if details else ""), epilog=epilog, formatter_class=argparse.RawDescriptionHelpFormatter)


def _model_options(cmd, positional: bool = True) -> None:
    if positional:
        cmd.add_argument("model", help="a model name (forcestab models lists them)")
    cmd.add_argument("--models", action="append", default=[], metavar="DIR", help=MODELS_OPTION)


MARGIN_FIELDS = """The largest delay from 0 for which the loop is stable at the given gain, and the stable delay
intervals after it. The fields:
  DELAY = the margin: stable for 0 <= DELAY < margin (0: unstable at small delays; inf: at every delay)
  model, method   the model and the stability method (default: the exact delay)
  unit            the unit of the delay of a dimensional call (e.g. s)
  intervals       the stable delay intervals (lo, hi), from the exact crossing delays: the first three and
                  their count (--all or --json: every one)
  verified        per interval: True where the exact engine confirmed it at its middle (the first eight
                  are checked), None where the engine did not converge there, False where not checked:
                  the later intervals follow from the crossing delays and directions alone
  checked_up_to   the delay up to which intervals were followed (inf: no stable interval can follow)
  frequency       the frequency of the root that crosses the axis at the margin (Hz, or omega/2pi)
  crossing_frequencies  every crossing frequency omega with its first delay and its direction
                  (destabilizing: roots move right as the delay grows; stabilizing: left; tangent)
  edges           how the edges were found
  enclosure       the margin's proven enclosure [lo, hi]
  confirmed_stable_at, unstable_at  the delays beside the enclosure decided stable and unstable by
                  certified verdicts (2.5e-13 relative beyond its ends, doubling up to 2e-12)
  confirmed_by    how each of the two was decided: double (the exact engine) or balls, N bits
  proof           how the margin was proven: the crossing det Delta(i omega; DELAY) = 0 unique in a Krawczyk
                  box in ball arithmetic, transversal, or "edge not proven" and why
  exact, error_vs_exact, warning  an approximate method's margin against the exact one"""


PARAMS_HELP = ("the model's parameters, dimensionless or in physical units (forcestab models MODEL lists "
               "them); a parameter with a default may be left out")


def _count(lo: int, hi: int):
    """An argparse type: an integer from ``lo`` to ``hi`` (a bounded amount of work)."""
    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not an integer") from None
        if not lo <= value <= hi:
            raise argparse.ArgumentTypeError(f"{value} is not from {lo} to {hi:,}")
        return value
    return parse


def _parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="forcestab", description=DESCRIPTION, epilog=EXIT_CODES,
                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--version", action="version", version=f"forcestab {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser, metavar="COMMAND")
    for name, text, details in (
            ("generate", "derive every model and rewrite the generated folder atomically",
             "Writes C, Python and CasADi evaluators, the manifest, errata, report and figures. With --model FILE "
             "it derives your own model file (built-in declarations, or a plant and controller as transfer "
             "functions) into --out DIR."),
            ("check", "exit 1 with a diff if the generated folder is not current; writes nothing", "")):
        cmd = _command(sub, name, text, details)
        cmd.add_argument("--out", metavar="DIR", default=None,
                         help="the generated folder (default: the checkout's generated/; never site-packages)")
        cmd.add_argument("--model", metavar="FILE", default=None,
                         help="a model file of your own (with --out DIR): derive only it")
        cmd.add_argument("--no-cache", dest="cached", action="store_false",
                         help="derive afresh instead of reusing the derivation cache of unchanged sources "
                              "(also FORCESTAB_DERIVATION_CACHE=0)")
    md = _command(sub, "models", "list the models, or describe one",
                  "Without MODEL: one line per model. With MODEL: every parameter (meaning, unit, domain, default, "
                  "typical range), every stability method (what it needs, exact or approximation) and every "
                  "generated function (inputs, outputs, units, source equation).")
    md.add_argument("model", nargs="?", default=None, help="the model to describe")
    md.add_argument("--json", action="store_true", help="the description (or every model's) as JSON")
    _model_options(md, positional=False)
    ev = _command(sub, "eval", "evaluate a generated function",
                  "Matrix outputs print as name[i,j]. --backend c compiles the generated C once (needs cc).")
    _model_options(ev)
    ev.add_argument("function", help="a function of the model (forcestab models MODEL lists them)")
    ev.add_argument("params", nargs="*", metavar="NAME=VALUE", help=PARAMS_HELP)
    ev.add_argument("--backend", default="python", help="python (default), c or casadi")
    ev.add_argument("--sensitivities", action="store_true", help="add the derivatives by AD (casadi backend)")
    ev.add_argument("--json", action="store_true", help="strict JSON (inf as the string \"inf\")")
    st = _command(sub, "stability", "stability verdict at one parameter point",
                  "stable = True, False or None (undecided, exit 3, with the reason on stderr); the roots by "
                  "decreasing real part (multipliers by decreasing modulus for a sampled model).")
    _model_options(st)
    st.add_argument("params", nargs="*", metavar="NAME=VALUE", help=PARAMS_HELP)
    _method_option(st)
    st.add_argument("--json", action="store_true", help="strict JSON")
    it = _command(sub, "intervals", "stable intervals of one gain",
                  "Every maximal stable sub-interval of --range; with the exact method the edges are the exact "
                  "crossing gains.")
    _model_options(it)
    it.add_argument("gain", help="the swept parameter (dimensionless or physical)")
    it.add_argument("params", nargs="*", metavar="NAME=VALUE", help=PARAMS_HELP)
    it.add_argument("--range", required=True, metavar="LO:HI", help="the range of the gain")
    it.add_argument("--samples", type=_count(2, 10**6), default=2001, metavar="N",
                    help="verdicts sampled on N equidistant points before bisection (2 to 1e6, default 2001)")
    _method_option(it)
    it.add_argument("--json", action="store_true", help="strict JSON")
    cr = _command(sub, "critical", "upper edge of the stable interval of a gain from small positive gains",
                  "The edge comes with its accuracy (the smallest decided-unstable gain above it), the type of "
                  "the loss of stability and the frequency of the critical root.")
    _model_options(cr)
    cr.add_argument("gain", help="the swept parameter (dimensionless or physical, e.g. kF in V/N)")
    cr.add_argument("params", nargs="*", metavar="NAME=VALUE", help=PARAMS_HELP)
    _method_option(cr)
    cr.add_argument("--prove-interval", action="store_true",
                    help="also prove every gain from the start to the edge stable (first_change; ball "
                         "arithmetic with the gain as an interval)")
    cr.add_argument("--json", action="store_true", help="strict JSON")
    ch = _command(sub, "chart", "stability chart over two parameters (PNG and/or CSV)")
    _model_options(ch)
    ch.add_argument("params", nargs="*", metavar="NAME=VALUE", help=PARAMS_HELP)
    ch.add_argument("--x", required=True, metavar="NAME:LO:HI:N", help="the horizontal axis")
    ch.add_argument("--y", required=True, metavar="NAME:LO:HI:N", help="the vertical axis")
    _method_option(ch)
    ch.add_argument("-o", "--output", default=None, metavar="chart.png", help="write the chart as PNG")
    ch.add_argument("--csv", default=None, metavar="chart.csv", help="write every point as CSV")
    ch.add_argument("--mkdir", action="store_true", help="create missing folders of -o and --csv (else an error)")
    ch.add_argument("--boundary", action="append", default=[], metavar="FUNCTION",
                    help="draw the outputs of a generated closed form named after the y parameter")
    ch.add_argument("--let", action="append", default=[], metavar="NAME=EXPR",
                    help="a parameter as an arithmetic expression of the axes at each point, e.g. Ti=kp/ki "
                         "for a chart over kp and ki (an axis then need not be a parameter; repeatable)")
    _sweep_options(ch)
    rb = _command(sub, "robustness", "stable share of Monte Carlo samples under parameter tolerances")
    _model_options(rb)
    rb.add_argument("params", nargs="*", metavar="NAME=VALUE", help=PARAMS_HELP)
    rb.add_argument("--tolerance", action="append", default=[], metavar="NAME=PCT%", required=True,
                    help="relative tolerance of a parameter (uniform), repeatable")
    rb.add_argument("--gain", default=None, metavar="NAME:LO:HI:N", help="a share for each value of a gain")
    rb.add_argument("--samples", type=_count(1, 10**7), default=1000,
                    help="Monte Carlo samples (1 to 1e7, default 1000)")
    rb.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    _method_option(rb)
    _sweep_options(rb)
    ex = _command(sub, "examples", "where the worked examples are, or copy them into a folder",
                  "The own-model files (examples/force_1dof.py from energies, examples/force_1dof_tf.py from a "
                  "plant and a controller) and the C force-control loop (examples/controller/), shipped with "
                  "the package. Without --copy: their folder and files.")
    ex.add_argument("--copy", default=None, metavar="DIR",
                    help="copy them into DIR (created if missing; an existing file is never overwritten)")
    bn = _command(sub, "bench", "points per second of every evaluation path, as ratios, into a Markdown file")
    bn.add_argument("models", nargs="*", metavar="MODEL", help="default: every model")
    bn.add_argument("--points", type=_count(1, 10**7), default=2000, help="random valid points per model (1 to 1e7)")
    bn.add_argument("-o", "--output", default=None, metavar="results.md",
                    help="default: the checkout's benchmarks/results.md")
    bn.add_argument("--quick", action="store_true",
                    help="a smaller run (under a minute): 200 points, 2 delay points, 40 x 40 charts")
    mg = _command(sub, "margin", "delay margin and stable delay intervals at a given gain", MARGIN_FIELDS)
    _model_options(mg)
    mg.add_argument("delay", help="the delay parameter (dimensionless, e.g. tau, or dimensional, e.g. T)")
    mg.add_argument("params", nargs="*", metavar="NAME=VALUE", help=PARAMS_HELP)
    _method_option(mg, "a stability method with a delay (default: the exact one)")
    mg.add_argument("--all", action="store_true", help="list every stable interval (default: the first ones and "
                                                        "their count)")
    mg.add_argument("--json", action="store_true", help="strict JSON, every interval")
    cli_simulate.register(sub, _command, _model_options, _method_option, _count, PARAMS_HELP)
    rp = _command(sub, "reproduce", "write a paper's figures (SVG and PNG) and tables into a folder, without Jupyter",
                  "Needs the build dependencies (pip install 'forcestab[generate]').")
    rp.add_argument("paper", help="a built-in model (drill, two_dof_delay, two_dof_sampled, act_and_wait, ...)")
    rp.add_argument("-o", "--output", required=True, metavar="DIR",
                    help="the folder to write (it must exist unless --mkdir; never the file system root, the home "
                         "folder or the checkout)")
    rp.add_argument("--mkdir", action="store_true", help="create the folder and missing parents (else an error)")
    return parser


def _method_option(cmd, text: str = "a stability method of the model (default: its first exact one; "
                                    "forcestab models MODEL lists them)") -> None:
    cmd.add_argument("--method", default=None, help=text)


def _sweep_options(cmd) -> None:
    cmd.add_argument("--executor", default="local", help="local (processes, default) or dask")
    cmd.add_argument("--scheduler", default=None, metavar="ADDRESS",
                     help="the Dask scheduler (default: a local cluster)")
    cmd.add_argument("--workers", type=int, default=None, help="local processes (default: every core)")
    cmd.add_argument("--backend", default="auto",
                     help="the generated function in c, python, or auto (default: C where it compiles, "
                          "else Python with a warning)")
    cmd.add_argument("--json", action="store_true")


def _chart(args) -> None:
    """``chart``: compute, write the PNG and/or CSV, print the summary."""
    from . import chart
    if not (args.output or args.csv):
        raise ValueError("nothing to write: give -o chart.png and/or --csv chart.csv")
    if args.workers is not None and args.workers < 1:
        raise ValueError("--workers must be at least 1")
    for path in (args.output, args.csv):
        if path:
            files.check_folder(path, args.mkdir)
    if args.output and importlib.util.find_spec("matplotlib") is None:
        raise ValueError("-o chart.png needs Matplotlib: pip install matplotlib, or the [generate] extra "
                         "(or write --csv alone)")
    found = chart.chart(args.model, chart.Axis.parse(args.x), chart.Axis.parse(args.y), method=args.method,
                        executor=args.executor, scheduler=args.scheduler, workers=args.workers,
                        boundaries=tuple(args.boundary), backend=args.backend, let=_lets(args.let),
                        **_params(args.params))
    if args.output:
        chart.write_png(found, args.output, create_folders=args.mkdir)
    if args.csv:
        chart.write_csv(found, args.csv, create_folders=args.mkdir)
    _show({**found.summary(), **{k: v for k, v in (("png", args.output), ("csv", args.csv)) if v}}, args.json)


def _robustness(args) -> None:
    from . import chart, robustness
    if args.workers is not None and args.workers < 1:
        raise ValueError("--workers must be at least 1")
    tolerances = dict(robustness.parse_tolerance(t) for t in args.tolerance)
    found = robustness.stable_share(args.model, tolerances, args.samples,
                                    chart.Axis.parse(args.gain) if args.gain else None, args.method, args.seed,
                                    args.executor, args.scheduler, args.workers, backend=args.backend,
                                    **_params(args.params))
    if args.json:
        _show(found, True)
        return
    print(f"model = {found['model']}, method = {found['method']}, {found['samples']} samples, seed {found['seed']}, "
          + ", ".join(f"{k} ±{100 * v:g}%" for k, v in found["tolerances"].items()))
    for row in found["rows"]:
        head = next((f"{k} = {v:.12g}: " for k, v in row.items() if k not in robustness.ROW_KEYS), "")
        low, high = row["interval"]
        print(f"{head}stable share {row['share']:.4f} [{low:.4f}, {high:.4f}] ({row['stable']} stable, "
              f"{row['unstable']} unstable, {row['undecided']} undecided, {row['outside']} outside)")


def _bench(args) -> None:
    from . import bench
    if args.points < 10:
        raise ValueError("--points must be at least 10")
    path = bench.run(args.models or None, args.points, args.output, quick=args.quick)
    print(f"wrote {path}")


def _build(args) -> int:
    """``generate`` and ``check`` (and ``reproduce``): the only commands that load the build layer."""
    try:
        from .pipeline import generate
    except ImportError as error:
        raise ValueError(f"{args.command} needs the build dependencies ({error.name} is not installed): "
                         "pip install 'forcestab[generate]'") from None
    if args.model is not None and args.out is None:
        raise ValueError(f"--model {args.model} needs --out DIR: the folder to write its generated files into")
    out = generate.output_folder(args.out)
    if args.model is not None:
        return _user_model(args, generate, out)
    return _builtin(args, generate, out)


def _user_model(args, generate, out) -> int:
    """``generate``/``check`` of a user's model file: an exception raised by the file's
    own code (or by the front door it calls, e.g. a misspelt delay name) is a bad input
    (exit 2), told as one line with its place in the file; a ValueError from elsewhere
    (the output folder, a certificate) as it is."""
    import traceback
    try:
        return _builtin(args, generate, out)
    except KeyboardInterrupt:
        raise
    except Exception as error:  # noqa: BLE001 - the user's code may raise anything
        path = Path(args.model).resolve()
        frames = [f for f in traceback.extract_tb(error.__traceback__) if Path(f.filename).resolve() == path]
        where = f" (line {frames[-1].lineno}: {frames[-1].line})" if frames else ""
        if isinstance(error, ValueError) and not frames:
            raise
        raise ValueError(f"model file {args.model}: {type(error).__name__}: {error}{where}") from None


def _builtin(args, generate, out) -> int:
    if args.command == "generate":
        changes = generate.generate(out, model_file=args.model, cached=args.cached)
        for kind in ("added", "changed", "removed"):
            for path in changes[kind]:
                print(f"{kind}: {out.name}/{path}")
        print(f"{len(changes['unchanged'])} file(s) unchanged")
        if args.model is not None:
            print(f"use it with: forcestab models --models {out}   (or export FORCESTAB_MODELS={out})")
        return 0
    result = generate.check(out, model_file=args.model, cached=args.cached)
    if result.toolchain:
        print(f"forcestab: the installed generator toolchain differs from the one that wrote {out}: "
              + "; ".join(result.toolchain) + " (install it with pip -c derive/pipeline/toolchain.txt)",
              file=sys.stderr)
    if not result.current:
        if result.toolchain:
            print("\n".join(f"stale: {out.name}/{rel}" for rel in result.files))
        else:
            sys.stdout.write(result.diff)
        print(f"{out} is stale: run `forcestab generate`" + (f" --model {args.model} --out {args.out}"
                                                           if args.model else ""), file=sys.stderr)
        return 1
    print(f"{out.name}/ is current")
    return 0


def _reproduce(args) -> int:
    try:
        from .pipeline import reproduce
    except ImportError as error:
        raise ValueError(f"reproduce needs the build dependencies ({error.name} is not installed): "
                         "pip install 'forcestab[generate]'") from None
    reproduce.check_target(args.paper, args.output, args.mkdir)  # before the derivation, which takes a while
    for path in reproduce.reproduce(args.paper, args.output, create=args.mkdir):
        print(f"wrote {path}")
    return 0


def _models(args) -> None:
    """``models``: one line per model, or the description of one."""
    if args.model is not None:
        described = api.summary(args.model)
        if args.json:
            _show(described, True)
        else:
            print("\n".join(describe.lines(described)))
        return
    if args.json:
        _show({name: api.summary(name) for name in api.models()}, True)
        return
    from . import locations, runtime
    for name in api.models():
        entry = api.describe(name)
        methods = describe.summary(name, entry)["methods"]
        default = next(m["name"] for m in methods if m["default"])
        others = [m["name"] for m in methods if not m["default"]]
        where = runtime.folder(name)
        print(f"{name}: {entry.title}" + ("" if where == locations.generated() else f"  [{where}]"))
        print(f"  methods: {default} (default)" + (f", {', '.join(others)}" if others else ""))
        print(f"  {len(entry.parameters)} parameters, {len(entry.functions)} functions: "
              f"forcestab models {name}")


def _undecided(error: Undecided, as_json: bool) -> int:
    """What was decided on stdout, the reason on stderr, exit code 3."""
    if error.partial:
        _show(error.partial, as_json)
    print(f"forcestab: undecided: {error}", file=sys.stderr)
    return 3


def _warning(message, category, filename, lineno, file=None, line=None) -> None:
    """Warnings as one line on stderr: ``forcestab: warning: ...``."""
    print(f"forcestab: warning: {message}", file=sys.stderr)


SHOWN_INTERVALS = 3
"""Stable delay intervals ``margin`` prints without --all (the count says how many follow)."""


def _margin_summary(found: dict) -> dict:
    """``margin``'s answer with its intervals summarised: the first :data:`SHOWN_INTERVALS`
    and how many there are, and how many an exact verdict confirmed."""
    intervals, verified = found.get("intervals"), found.get("verified")
    if not intervals or len(intervals) <= SHOWN_INTERVALS:
        return found
    shown = ", ".join(f"({a:.6g}, {b:.6g})" for a, b in intervals[:SHOWN_INTERVALS])
    summary = {**found, "intervals": f"{shown}, ... {len(intervals)} in all, the last up to {intervals[-1][1]:.6g} "
                                     "(--all or --json lists every one)"}
    if verified is not None:
        confirmed = sum(v is True for v in verified)
        summary["verified"] = (f"{confirmed} of {len(verified)} confirmed by the exact engine at their middle"
                               + ("; the others follow from the crossing directions" if confirmed < len(verified)
                                  else ""))
    return summary


def _examples(args) -> None:
    from . import example_files, locations
    if args.copy is None:
        print(locations.examples())
        for name in example_files.listing():
            print(f"  {name.as_posix()}")
    else:
        for path in example_files.copy(args.copy):
            print(f"copied: {path}")


def main(argv: list[str] | None = None) -> int:
    """Run the command line; the exit code. Ctrl-C exits 130 (atomic writes leave
    nothing half-written), a closed pipe (``| head``) exits 141 quietly."""
    try:
        return _main(argv)
    except KeyboardInterrupt:
        print("forcestab: interrupted", file=sys.stderr)
        return 128 + signal.SIGINT
    except BrokenPipeError:
        _quiet_stdout()
        return 128 + signal.SIGPIPE


def _quiet_stdout() -> None:
    """Point stdout at /dev/null, so that flushing it at exit raises nothing more."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):
        pass


def _main(argv: list[str] | None) -> int:
    parser = _parser()
    args, rest = parser.parse_known_args(argv)
    if rest and (not hasattr(args, "params") or any("=" not in r or r.startswith("-") for r in rest)):
        parser.error(f"unrecognized arguments: {' '.join(rest)}")
    if rest:
        args.params += rest
    with warnings.catch_warnings():
        warnings.simplefilter("always", PlausibilityWarning)
        warnings.showwarning = _warning
        try:
            if getattr(args, "models", None) and args.command != "bench":
                from . import runtime
                runtime.use(*args.models)
            return _run(args)
        except Undecided as error:
            return _undecided(error, getattr(args, "json", False))
        except ValueError as error:
            print(f"forcestab: {error}", file=sys.stderr)
            return 2
        except (ArithmeticError, FloatingPointError) as error:
            print(f"forcestab: numeric failure: {error}", file=sys.stderr)
            return 2


def _run(args) -> int:
    """Run one parsed command; the exit code (errors are raised)."""
    if args.command in ("generate", "check"):
        return _build(args)
    if args.command == "reproduce":
        return _reproduce(args)
    if args.command in cli_simulate.COMMANDS:
        return cli_simulate.run(args, _params(args.params), _show)
    if args.command == "examples":
        _examples(args)
    elif args.command == "models":
        _models(args)
    elif args.command == "eval":
        _show(api.evaluate(args.model, args.function, backend=args.backend, sensitivities=args.sensitivities,
                           **_params(args.params)), args.json)
    elif args.command == "stability":
        result = api.stability(args.model, method=args.method, **_params(args.params))
        _show(result.to_dict(), args.json)
        if result.stable is None:
            print(f"forcestab: undecided: {result.reason}", file=sys.stderr)
            return 3
    elif args.command == "critical":
        _show(api.critical_gain(args.model, args.gain, method=args.method, certify_interval=args.prove_interval,
                                **_params(args.params)).to_dict(), args.json)
    elif args.command == "chart":
        _chart(args)
    elif args.command == "robustness":
        _robustness(args)
    elif args.command == "bench":
        _bench(args)
    elif args.command == "margin":
        found = api.delay_margin(args.model, args.delay, method=args.method, **_params(args.params)).to_dict()
        _show(found if args.json or args.all else _margin_summary(found), args.json)
    elif args.command == "intervals":
        lo, hi = _range(args.range)
        found = api.stable_intervals(args.model, args.gain, lo, hi, method=args.method, samples=args.samples,
                                     **_params(args.params))
        details = found.to_dict()
        intervals = details.pop("intervals")
        if args.json:
            print(json.dumps(_strict(intervals), allow_nan=False))
        else:
            _show([f"[{a!r}, {b!r}]" for a, b in intervals] or ["no stable interval"], False)
            for key, value in details.items():
                print(f"# {key} = {value}")
    return 0




if __name__ == "__main__":
    sys.exit(main())
