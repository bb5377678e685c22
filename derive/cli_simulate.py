"""The ``simulate`` and ``tune`` subcommands of ``forcestab``, registered by
:mod:`derive.cli` (:func:`register`) and run by :func:`run`: a thin shell over
:func:`derive.api.simulate` and :func:`derive.api.tune`."""
from __future__ import annotations

import importlib.util
import math

from . import files

EXAMPLES = {
    "simulate": ["forcestab simulate drill alpha=0.5 beta=0 mu=0.3 f=2 tau=0.1 -o drill.png --csv drill.csv",
                 "forcestab simulate drill --method eig alpha=0.5 beta=0 mu=0.3 f=2 tau=0.1 --offset \"x1'=0.1\"",
                 "forcestab simulate two_dof_sampled P=0.5 tau=0.01 --duration 400 --json",
                 "forcestab simulate two_dof_delay P=0.5 tau=0.002 --input step --amplitude 10 -o step.png",
                 "forcestab simulate two_dof_sampled P=0.5 tau=0.01 --input step --disturbance 2 --inside 16 "
                 "--csv step.csv"],
    "tune": ["forcestab tune drill f --range 0:2.5 alpha=0.5 beta=0 mu=0.3 tau=0.1",
             "forcestab tune two_dof_sampled P --range 0:1.5 tau=0.01 --json",
             "forcestab tune act_and_wait P --range=-1:1 --second K=1:6 alpha=0.05 zeta=0.02 R=1",
             "forcestab tune drill f --range 0.05:3 --delay-margin 0.3 alpha=0.5 beta=0 mu=0.3",
             "forcestab tune two_dof_sampled P --range 0:1.4 --tolerance tau=0.008:0.012"],
}
COMMANDS = tuple(EXAMPLES)


def _offsets(pairs: list[str]) -> dict[str, float]:
    found = {}
    for pair in pairs:
        name, sep, value = pair.rpartition("=")
        if not sep or not name:
            raise ValueError(f"--offset must be STATE=VALUE, got {pair!r}")
        try:
            found[name] = float(value)
        except ValueError:
            raise ValueError(f"--offset {name}: {value!r} is not a number") from None
    return found


def _span(text: str, what: str) -> tuple[float, float]:
    lo, sep, hi = text.partition(":")
    if not sep:
        raise ValueError(f"{what} must be LO:HI, got {text!r}")
    try:
        return float(lo), float(hi)
    except ValueError:
        raise ValueError(f"{what} must be two numbers LO:HI, got {text!r}") from None


def _named_span(text: str, what: str) -> tuple[str, float, float]:
    name, sep, span = text.partition("=")
    if not sep or not name:
        raise ValueError(f"{what} must be NAME=LO:HI, got {text!r}")
    return (name, *_span(span, f"{what} {name}"))


def _finite(text: str) -> float:
    value = float(text)
    if not math.isfinite(value):
        raise ValueError
    return value


def _positive(text: str) -> float:
    value = float(text)
    if not (math.isfinite(value) and value > 0):
        raise ValueError
    return value


def register(sub, command, model_options, method_option, count, params_help) -> None:
    """Add the subcommands to the subparsers ``sub`` with the CLI's helpers."""
    sm = command(sub, "simulate", "time response of the closed loop: offset, desired-force step or ramp, "
                 "disturbance; the contact force (PNG and/or CSV)",
                 "The deviation from the equilibrium before t = 0 after an offset of the named states, a step or "
                 "ramp of the desired force (--input) and a constant disturbance force, where the method declares "
                 "them (with the contact force as output): the exact delay by the method of steps (error "
                 "estimated), a state matrix by its exponential, a sampled model by its exact map at the samples "
                 "and the exact flow between them (--inside). Prints the decay rate fitted from the response "
                 "beside the rightmost root's real part (log of the spectral radius per sample for a map).")
    model_options(sm)
    sm.add_argument("params", nargs="*", metavar="NAME=VALUE", help=params_help)
    method_option(sm, "a method with a state: delay, eigenvalues or map (default: the first exact one)")
    sm.add_argument("--offset", action="append", default=[], metavar="STATE=VALUE",
                    help="initial offset of a state (repeatable; default: 1 in the first state)")
    sm.add_argument("--input", choices=("step", "ramp"), default=None,
                    help="a step (or ramp) of the desired force from t = 0 (default: none)")
    sm.add_argument("--amplitude", type=_finite, default=1.0, metavar="A",
                    help="the step, or the ramp's slope per time unit: N (N/s) for a dimensional call or a physical "
                         "model, else in the model's force unit (default 1)")
    sm.add_argument("--disturbance", type=_finite, default=0.0, metavar="D",
                    help="a constant disturbance force from t = 0, where the model puts it (same unit; default 0)")
    sm.add_argument("--inside", type=count(1, 1000), default=16, metavar="N",
                    help="points per sample of a sampled model's motion between the samples (default 16; 1: the "
                         "samples only)")
    sm.add_argument("--duration", type=_positive, default=None, metavar="T",
                    help="simulated time (s for a dimensional call, samples for a map; default: long enough "
                         "for the rightmost mode to change by e^8)")
    sm.add_argument("--steps", type=count(4, 1000), default=8, help="method-of-steps steps per delay (default 8)")
    sm.add_argument("--state", action="append", default=[], metavar="NAME",
                    help="a state to plot instead of the contact force (repeatable)")
    sm.add_argument("-o", "--output", default=None, metavar="response.png", help="write the response as PNG")
    sm.add_argument("--csv", default=None, metavar="response.csv", help="write the response as CSV")
    sm.add_argument("--mkdir", action="store_true", help="create missing folders of -o and --csv (else an error)")
    sm.add_argument("--json", action="store_true", help="strict JSON")
    tn = command(sub, "tune", "the gain with the fastest decay (smallest abscissa or spectral radius) in a range",
                 "The exact engine's measure on a grid of --points gains (undecided ones skipped and counted), the "
                 "best grid gain's bracket narrowed by golden-section search to 1e-7 of the range (no derivative: "
                 "the optimum is where the rightmost roots change); a polynomial method affine in the gain is "
                 "solved as a value (ends, multiple roots, level and stationary points); with the critical "
                 "gain, the gain margin critical/best and the delay margin at the best gain.")
    model_options(tn)
    tn.add_argument("gain", help="the tuned parameter (dimensionless or physical)")
    tn.add_argument("params", nargs="*", metavar="NAME=VALUE", help=params_help)
    tn.add_argument("--range", required=True, metavar="LO:HI", help="the range of the gain")
    tn.add_argument("--points", type=count(3, 100_000), default=None,
                    help="grid gains per gain (default 201; 21 with --second, 41 with --delay-margin, 101 with "
                         "--tolerance)")
    goal = tn.add_mutually_exclusive_group()
    goal.add_argument("--second", default=None, metavar="NAME=LO:HI",
                      help="tune a second gain too (grid and compass search; an integer parameter by every integer)")
    goal.add_argument("--delay-margin", type=_positive, default=None, metavar="D",
                      help="instead: the largest gain whose exact delay margin is at least D")
    goal.add_argument("--tolerance", action="append", default=[], metavar="NAME=LO:HI",
                      help="instead: the gain with the best worst case over this box (repeatable; corners, centre "
                           "and --box-samples Halton points)")
    tn.add_argument("--delay", default=None, metavar="NAME", help="the delay of --delay-margin (default the method's)")
    tn.add_argument("--box-samples", type=count(0, 10_000), default=0, metavar="N",
                    help="interior Halton points of the --tolerance box (default 0)")
    method_option(tn)
    tn.add_argument("--json", action="store_true", help="strict JSON")


def run(args, params, show) -> int:
    """Run ``simulate`` or ``tune``; the exit code."""
    from . import api
    if args.command == "simulate":
        for path in (args.output, args.csv):
            if path:
                files.check_folder(path, args.mkdir)
        if args.output and importlib.util.find_spec("matplotlib") is None:
            raise ValueError("-o response.png needs Matplotlib: pip install matplotlib (or write --csv alone)")
        found = api.simulate(args.model, method=args.method, offset=_offsets(args.offset) or None,
                             duration=args.duration, steps=args.steps, input=args.input, amplitude=args.amplitude,
                             disturbance=args.disturbance, inside=args.inside, **params)
        unknown = [s for s in args.state if s not in found.states]
        if unknown:
            raise ValueError(f"--state {unknown[0]!r} is not a state of {args.model}; "
                             f"states: {', '.join(found.states)}")
        if args.output:
            found.write_png(args.output, tuple(args.state), create_folders=args.mkdir)
        if args.csv:
            found.write_csv(args.csv, create_folders=args.mkdir)
        show({**found.to_dict(), **{k: v for k, v in (("png", args.output), ("csv", args.csv)) if v}}, args.json)
    else:
        lo, hi = _span(args.range, "--range")
        points = {"points": args.points} if args.points else {}
        if args.second:
            found = api.tune_pair(args.model, (args.gain, lo, hi), _named_span(args.second, "--second"),
                                  method=args.method, **points, **params)
        elif args.delay_margin:
            found = api.largest_gain(args.model, args.gain, lo, hi, margin=args.delay_margin, delay=args.delay,
                                     method=args.method, **points, **params)
        elif args.tolerance:
            box = {name: (a, b) for name, a, b in (_named_span(t, "--tolerance") for t in args.tolerance)}
            found = api.tune_robust(args.model, args.gain, lo, hi, tolerances=box, method=args.method,
                                    samples=args.box_samples, **points, **params)
        else:
            found = api.tune(args.model, args.gain, lo, hi, method=args.method, **points, **params)
        show(found.to_dict(), args.json)
    return 0
