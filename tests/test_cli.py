"""The ``forcestab`` command line: eval (three backends, sensitivities), stability,
intervals, usage errors (exit 2, one line on stderr) and ``check``. The commands run in
this process (conftest.run_cli); the entry points and the bytecode check run in a fresh
interpreter."""
from __future__ import annotations

import functools
import json
import math
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import run_cli

from derive import api

ROOT = Path(__file__).resolve().parent.parent
MODEL = "drill"
POINT = dict(alpha=0.5, beta=0.0, mu=0.3, tau=0.1)  # the example of the command line
PAIRS = [f"{k}={v}" for k, v in POINT.items()]
FD_POINTS = [dict(alpha=0.5, beta=0.1, mu=0.3, tau=0.2),
             dict(alpha=0.3, beta=0.05, mu=2.0, tau=1.0),
             dict(alpha=2.0, beta=0.2, mu=1.5, tau=0.8)]
STABILITY_POINTS = [dict(alpha=0.5, beta=0.1, mu=0.3, f=1.0, tau=0.2),    # stable
                    dict(alpha=0.5, beta=0.0, mu=0.3, f=20.0, tau=0.1),   # unstable
                    dict(alpha=1.2, beta=0.4, mu=0.8, f=5.0, tau=0.5)]


def _env(**changes) -> dict[str, str]:
    env = dict(os.environ)
    env["PYTHONDONTWRITEBYTECODE"] = "1"  # keep __pycache__ out of generated/
    for key, value in changes.items():
        if value is None:
            env.pop(key, None)
        else:
            env[key] = value
    return env


@pytest.fixture(autouse=True, scope="module")
def _no_bytecode_in_generated():
    old, sys.dont_write_bytecode = sys.dont_write_bytecode, True
    yield
    sys.dont_write_bytecode = old


@functools.cache
def _command() -> tuple[str, ...]:
    """``python -m derive.cli`` if it works, else the ``forcestab`` console script."""
    probe = subprocess.run([sys.executable, "-m", "derive.cli", "--help"], capture_output=True, text=True,
                           cwd=ROOT, env=_env())
    if probe.returncode == 0 and "forcestab" in probe.stdout:
        return (sys.executable, "-m", "derive.cli")
    exe = shutil.which("forcestab")
    assert exe, "neither `python -m derive.cli` nor the forcestab console script works"
    return (exe,)


def forcestab(*args) -> subprocess.CompletedProcess:
    """``forcestab ARGS`` in this process."""
    return run_cli(*args, cwd=ROOT)


def fresh_forcestab(*args, env=None) -> subprocess.CompletedProcess:
    """``forcestab ARGS`` in a fresh interpreter."""
    return subprocess.run([*_command(), *map(str, args)], capture_output=True, text=True, cwd=ROOT,
                          env=env or _env())


def _json(done: subprocess.CompletedProcess):
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout)


def _rel_close(a: float, b: float, rel: float) -> bool:
    if math.isinf(a) or math.isinf(b):
        return a == b
    return math.isclose(a, b, rel_tol=rel, abs_tol=0.0)


# ---------------------------------------------------------------- entry points

def test_python_m_derive_cli_works():
    assert _command() == (sys.executable, "-m", "derive.cli")


def test_console_script_agrees_with_python_m():
    exe = shutil.which("forcestab")
    if exe is None:
        pytest.skip("forcestab console script not on PATH")
    script = subprocess.run([exe, "models", MODEL], capture_output=True, text=True, cwd=ROOT, env=_env())
    module = fresh_forcestab("models", MODEL)
    assert script.returncode == module.returncode == 0, script.stderr + module.stderr
    assert script.stdout == module.stdout
    assert "fstar(alpha, beta, mu, tau)" in module.stdout


def test_models_takes_json():
    out = _json(forcestab("models", "--json"))
    assert MODEL in json.dumps(out)


# ---------------------------------------------------------------- eval

@pytest.mark.parametrize("backend", ["python", "c", "casadi"])
def test_eval_json_equals_the_api(backend):
    out = _json(forcestab("eval", MODEL, "fstar", *PAIRS, "--backend", backend, "--json"))
    assert set(out) == {"fstar"}
    assert math.isfinite(out["fstar"])
    for b in ("python", "c", "casadi"):
        expected = api.evaluate(MODEL, "fstar", backend=b, **POINT)["fstar"]
        assert math.isclose(out["fstar"], expected, rel_tol=1e-12), (backend, b, out["fstar"], expected)


def test_eval_default_backend_is_python():
    out = _json(forcestab("eval", MODEL, "fstar", *PAIRS, "--json"))
    assert out == api.evaluate(MODEL, "fstar", backend="python", **POINT)


def _central_difference(function: str, output: str, point: dict, name: str) -> float:
    h = 1e-6 * abs(point[name])
    up = api.evaluate(MODEL, function, backend="python", **{**point, name: point[name] + h})[output]
    down = api.evaluate(MODEL, function, backend="python", **{**point, name: point[name] - h})[output]
    return (up - down) / (2 * h)


@pytest.mark.parametrize("point", FD_POINTS, ids=lambda p: ",".join(f"{k}={v}" for k, v in p.items()))
@pytest.mark.parametrize("function", ["fstar", "abc"])
def test_sensitivities_match_finite_differences(function, point):
    pairs = [f"{k}={v!r}" for k, v in point.items()]
    out = _json(forcestab("eval", MODEL, function, *pairs, "--backend", "casadi", "--sensitivities", "--json"))
    spec = api.describe(MODEL).functions[function]
    outputs = [o.name for o in spec.outputs]
    inputs = [i.name for i in spec.inputs]
    assert set(out) == set(outputs) | {f"d{o}_d{i}" for o in outputs for i in inputs}
    values = api.evaluate(MODEL, function, backend="python", **point)
    for o in outputs:
        assert math.isfinite(values[o]), "pick points where the outputs are finite"
        assert math.isclose(out[o], values[o], rel_tol=1e-12), o
        for i in inputs:
            fd = _central_difference(function, o, point, i)
            ad = out[f"d{o}_d{i}"]
            assert math.isclose(ad, fd, rel_tol=1e-5, abs_tol=1e-9), (f"d{o}_d{i}", ad, fd)


def test_sensitivities_of_fstar_at_the_example_point():
    """fstar and its four derivatives are all present for the documented example."""
    out = _json(forcestab("eval", MODEL, "fstar", *PAIRS, "--backend", "casadi", "--sensitivities", "--json"))
    assert set(out) == {"fstar", "dfstar_dalpha", "dfstar_dbeta", "dfstar_dmu", "dfstar_dtau"}
    assert all(math.isfinite(v) for v in out.values())


def test_eval_json_is_strict_json_when_fstar_is_infinite():
    point = dict(alpha=0.5, beta=0.3, mu=0.3, tau=0.1)
    assert api.evaluate(MODEL, "fstar", **point)["fstar"] == math.inf
    done = forcestab("eval", MODEL, "fstar", *[f"{k}={v}" for k, v in point.items()], "--json")
    assert done.returncode == 0, done.stderr

    def reject(token):
        raise ValueError(f"not JSON: {token}")
    json.loads(done.stdout, parse_constant=reject)


# ---------------------------------------------------------------- stability

@pytest.mark.parametrize("point", STABILITY_POINTS, ids=lambda p: f"f={p['f']},alpha={p['alpha']}")
def test_stability_json_for_both_methods(point):
    pairs = [f"{k}={v!r}" for k, v in point.items()]
    results = {}
    for method in ("lag", "eig"):
        out = _json(forcestab("stability", MODEL, *pairs, "--method", method, "--json"))
        assert isinstance(out["stable"], bool)
        assert isinstance(out["abscissa"], float)
        roots = out["roots"]
        assert len(roots) == 4 and all(len(r) == 2 for r in roots)
        assert out["abscissa"] == max(r[0] for r in roots) == roots[0][0]
        assert out["stable"] == (out["abscissa"] < 0)
        assert out == json.loads(json.dumps(api.stability(MODEL, method=method, **point).to_dict()))
        results[method] = out
    assert results["lag"]["stable"] == results["eig"]["stable"]
    assert math.isclose(results["lag"]["abscissa"], results["eig"]["abscissa"], rel_tol=1e-8, abs_tol=1e-9)


def test_stability_verdicts_of_the_sample_points():
    verdicts = [api.stability(MODEL, **p).stable for p in STABILITY_POINTS]
    assert verdicts[0] is True and verdicts[1] is False


# ---------------------------------------------------------------- intervals

def test_intervals_end_at_fstar():
    done = forcestab("intervals", MODEL, "f", "--range", "0:20", *PAIRS, "--method", "lag", "--json")
    intervals = _json(done)
    fstar = api.evaluate(MODEL, "fstar", **POINT)["fstar"]
    assert 0 < fstar < 20
    assert len(intervals) == 1
    lo, hi = intervals[0]
    assert lo == 0.0
    assert math.isclose(hi, fstar, rel_tol=1e-9), (hi, fstar)


# ---------------------------------------------------------------- usage errors

ERRORS = {
    "unknown-model": (["eval", "nosuch", "fstar"], ["nosuch"]),
    "unknown-function": (["eval", MODEL, "nosuch", *PAIRS], ["nosuch"]),
    "unknown-parameter": (["eval", MODEL, "fstar", *PAIRS, "q=3"], ["q"]),
    "missing-parameter": (["eval", MODEL, "fstar", "alpha=0.5", "beta=0", "mu=0.3"], ["tau"]),
    "negative-alpha": (["eval", MODEL, "fstar", "alpha=-1", "beta=0", "mu=0.3", "tau=0.1"], ["alpha"]),
    "nan-tau": (["eval", MODEL, "fstar", "alpha=0.5", "beta=0", "mu=0.3", "tau=nan"], ["tau"]),
    "string-alpha": (["eval", MODEL, "fstar", "alpha=abc", "beta=0", "mu=0.3", "tau=0.1"], ["alpha", "abc"]),
    "unknown-method": (["stability", MODEL, *PAIRS, "f=1", "--method", "nosuch"], ["nosuch"]),
    "unknown-backend": (["eval", MODEL, "fstar", *PAIRS, "--backend", "nosuch"], ["nosuch"]),
    "malformed-pair": (["eval", MODEL, "fstar", "alpha", "beta=0", "mu=0.3", "tau=0.1"], ["alpha"]),
    "reversed-range": (["intervals", MODEL, "f", "--range", "5:1", *PAIRS], ["range", "5"]),
    "malformed-range": (["intervals", MODEL, "f", "--range", "x", *PAIRS], ["range", "x"]),
}


@pytest.mark.parametrize("case", list(ERRORS))
def test_usage_errors_exit_2_with_one_line(case):
    args, named = ERRORS[case]
    done = forcestab(*args)
    assert done.returncode == 2, (done.stdout, done.stderr)
    lines = done.stderr.splitlines()
    assert len(lines) == 1, done.stderr
    assert all(n in lines[0] for n in named), lines[0]
    assert "Traceback" not in done.stderr
    assert done.stdout == ""


API_ERRORS = {
    "unknown-model": (lambda: api.evaluate("nosuch", "fstar"), ["nosuch"]),
    "unknown-function": (lambda: api.evaluate(MODEL, "nosuch", **POINT), ["nosuch"]),
    "unknown-parameter": (lambda: api.evaluate(MODEL, "fstar", **POINT, q=3), ["q"]),
    "missing-parameter": (lambda: api.evaluate(MODEL, "fstar", alpha=0.5, beta=0, mu=0.3), ["tau"]),
    "negative-alpha": (lambda: api.evaluate(MODEL, "fstar", **{**POINT, "alpha": -1}), ["alpha"]),
    "nan-tau": (lambda: api.evaluate(MODEL, "fstar", **{**POINT, "tau": math.nan}), ["tau"]),
    "string-alpha": (lambda: api.evaluate(MODEL, "fstar", **{**POINT, "alpha": "abc"}), ["alpha", "abc"]),
    "unknown-method": (lambda: api.stability(MODEL, method="nosuch", f=1, **POINT), ["nosuch"]),
    "unknown-backend": (lambda: api.evaluate(MODEL, "fstar", backend="nosuch", **POINT), ["nosuch"]),
    "reversed-range": (lambda: api.stable_intervals(MODEL, "f", 5, 1, **POINT), ["f", "5"]),
    "malformed-range": (lambda: api.stable_intervals(MODEL, "f", "x", 20, **POINT), ["f", "x"]),
    "stability-missing-parameter": (lambda: api.stability(MODEL, alpha=0.5, beta=0, mu=0.3, f=1), ["tau"]),
    "intervals-unknown-gain": (lambda: api.stable_intervals(MODEL, "q", 0, 1, **POINT), ["q"]),
}


@pytest.mark.parametrize("case", list(API_ERRORS))
def test_api_errors_raise_value_error(case):
    call, named = API_ERRORS[case]
    with pytest.raises(ValueError) as excinfo:
        call()
    assert all(n in str(excinfo.value) for n in named), str(excinfo.value)


# ---------------------------------------------------------------- check

@pytest.mark.build
def test_check_reports_current(rendered, capsys):
    from derive import cli
    assert cli.main(["check"]) == 0
    assert "current" in capsys.readouterr().out


@pytest.mark.build
def test_check_stays_current_after_an_evaluation_that_may_write_bytecode(tmp_path, rendered):
    from derive.pipeline import generate
    copy = tmp_path / "generated"
    shutil.copytree(ROOT / "generated", copy, ignore=shutil.ignore_patterns("__pycache__"))
    env = _env(FORCESTAB_GENERATED=str(copy), PYTHONDONTWRITEBYTECODE=None)
    assert fresh_forcestab("eval", MODEL, "fstar", *PAIRS, env=env).returncode == 0
    assert not list(copy.rglob("__pycache__"))
    assert generate.check(copy).current
