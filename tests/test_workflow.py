"""A control engineer's first hour at the command line: describing a model, help with
examples, "did you mean", errors phrased in the user's call, plausibility warnings for
unit slips, quiet exits on a closed pipe and on Ctrl-C, progress bars only on a terminal."""
from __future__ import annotations

import io
import json
import math
import subprocess
import sys
import warnings

import pytest
from conftest import ROOT

from derive import api, cli, describe, plausible, progress, suggest
from derive.manifest import Parameter
from derive.plausible import PlausibilityWarning

DRILL = dict(m1=2, k=8e3, b=0, JG=1.14e-6, r=0.057, j=350, Mp=0.0147, Mn=0.0049, phi_n=628, Un=27, M2=0.5)


def run(*args):
    """``main(args)`` in this process: (exit code, stdout, stderr)."""
    out, err = io.StringIO(), io.StringIO()
    old = sys.stdout, sys.stderr
    sys.stdout, sys.stderr = out, err
    try:
        code = cli.main([str(a) for a in args])
    finally:
        sys.stdout, sys.stderr = old
    return code, out.getvalue(), err.getvalue()


def test_models_lists_every_model_in_a_few_lines():
    code, out, _ = run("models")
    assert code == 0
    for name in api.models():
        assert out.count(f"forcestab models {name}") == 1
    assert len(out.splitlines()) <= 3 * len(api.models())


@pytest.mark.parametrize("model", api.models())
def test_models_model_describes_parameters_methods_and_functions(model):
    code, out, _ = run("models", model)
    assert code == 0
    entry = api.describe(model)
    for name, p in entry.parameters.items():
        line = next(row for row in out.splitlines() if row.split()[:1] == [name])
        assert p.description in line
        if p.unit != "1":
            assert p.unit in line
        if p.default is not None:
            assert f"{p.default:g}" in line
    for name in entry.stability:
        assert f"  {name}: " in out
    for name in entry.functions:
        assert f"  {name}(" in out


def test_models_model_json_is_one_small_model():
    code, out, _ = run("models", "drill", "--json")
    assert code == 0
    data = json.loads(out)
    # one model's entry, not the whole manifest (about 300 kB)
    assert data["model"] == "drill" and len(out) < 0.15 * len((ROOT / "generated" / "manifest.json").read_text())
    t = next(p for p in data["parameters"] if p["name"] == "T")
    assert t["unit"] == "s" and t["domain"] == "T >= 0" and t["typical"] == [0.0, 0.5]
    exact = next(m for m in data["methods"] if m["name"] == "exact")
    assert exact["default"] and exact["exact"] and exact["needs"] == ["alpha", "beta", "mu", "f", "tau"]
    lag = next(m for m in data["methods"] if m["name"] == "lag")
    assert not lag["exact"] and lag["approximates"] == "exact"
    assert data["physical_units"]["makes"] == ["alpha", "beta", "mu", "f", "tau"]


def test_the_defaults_of_two_dof_are_shown_as_defaults():
    data = api.summary("two_dof_delay")
    assert {p["name"]: p.get("default") for p in data["parameters"]}["m"] == 5.0


def _help(*args) -> str:
    out = io.StringIO()
    old, sys.stdout = sys.stdout, out
    try:
        with pytest.raises(SystemExit) as done:
            cli.main([*args, "--help"])
    finally:
        sys.stdout = old
    assert done.value.code == 0
    return out.getvalue()


def test_help_has_no_sphinx_markup_and_every_subcommand_has_examples():
    text = _help()
    assert ":mod:" not in text and "``" not in text and "FORCESTAB_MODELS" in text
    for command in cli.EXAMPLES:
        text = _help(command)
        assert "examples:" in text and f"forcestab {command}" in text, command
        assert ":mod:" not in text and "``" not in text, command


@pytest.mark.parametrize("args, hint", [
    (("models", "dril"), "did you mean drill?"),
    (("eval", "drill", "fstr", "alpha=1"), "did you mean fstar?"),
    (("stability", "drill", "alpha=0.5", "beta=0", "mu=0.3", "f=4", "tua=0.1"), "did you mean tau?"),
    (("stability", "drill", "alpha=0.5", "beta=0", "mu=0.3", "f=4", "tau=0.1", "--method", "lga"),
     "did you mean lag?"),
    (("critical", "drill", "kf", *[f"{k}={v}" for k, v in DRILL.items()], "T=0.015"), "did you mean kF"),
    (("stability", "Drill", "alpha=1"), "did you mean drill?"),
])
def test_near_miss_names_get_a_suggestion(args, hint):
    code, out, err = run(*args)
    assert code == 2 and out == ""
    assert hint in err and len(err.strip().splitlines()) == 1


def test_suggestions_need_a_near_name():
    assert suggest.hint("xyzzy", ["alpha", "beta"]) == ""
    assert suggest.close("TAU", ["tau", "T"])[0] == "tau"


@pytest.mark.parametrize("args, wanted", [
    (("stability", "drill", "alpha=0.5"),
     "stability drill (method exact): missing parameter beta, mu, f, tau; it needs alpha, beta, mu, f, tau, "
     "or in physical units"),
    (("critical", "drill", "kF", "m1=2", "k=8e3"), "critical drill kF (method exact): missing parameter"),
    (("intervals", "drill", "f", "--range", "0:20", "alpha=0.5", "mu=0.3", "tau=0.1"),
     "intervals drill f (method exact): missing parameter beta; it needs alpha, beta, mu, tau"),
    (("eval", "drill", "fstar", "alpha=0.5", "mu=0.3", "tau=0.1"),
     "eval drill fstar: missing parameter beta; it needs alpha, beta, mu, tau"),
    (("eval", "drill", "fstar", "alpha=0.5", "beta=0", "mu=0.3", "tau=0.1", "f=1"),
     "eval drill fstar: f is not a parameter of this call; it needs alpha, beta, mu, tau"),
])
def test_errors_are_phrased_in_the_users_call(args, wanted):
    code, _, err = run(*args)
    assert code == 2 and wanted in err, err
    for internal in ("dde_matrices", "charpoly needs", "dimensionless needs"):
        assert internal not in err


def test_a_delay_of_seconds_draws_a_plausibility_warning_not_an_error():
    with pytest.warns(PlausibilityWarning, match=r"T = 15 s is far outside its typical range"):
        api.evaluate("drill", "kF_star_exact", **DRILL, T=15)
    with pytest.warns(PlausibilityWarning, match=r"r = 6 m is far outside"):
        api.stability("drill", method="lag", **{**DRILL, "r": 6}, T=0.015, kF=0.01)
    with warnings.catch_warnings():
        warnings.simplefilter("error", PlausibilityWarning)
        api.evaluate("drill", "kF_star_exact", **DRILL, T=0.015)


def test_the_command_line_prints_the_warning_on_stderr_and_goes_on():
    code, out, err = run("eval", "drill", "kF_star_exact", *[f"{k}={v}" for k, v in DRILL.items()], "T=15")
    assert code == 0 and "kF_star_exact = " in out
    assert err.startswith("forcestab: warning: T = 15 s is far outside")


@pytest.mark.parametrize("value, warned", [(0.015, False), (0.0, False), (5.0, False), (5.1, True), (-1.0, False)])
def test_implausible_is_a_factor_beyond_the_typical_range(value, warned):
    entry = Parameter("T", "delay", "s", "positive", typical=(0.0, 0.5))
    assert bool(plausible.implausible("T", value, entry)) == warned
    stiffness = Parameter("k", "stiffness", "N/m", "positive", typical=(1e2, 1e8))
    assert bool(plausible.implausible("k", 1.0, stiffness)) is True


def test_a_closed_pipe_exits_quietly():
    script = ("import subprocess, sys; p = subprocess.Popen([sys.executable, '-m', 'derive.cli', 'models', 'drill'], "
              "stdout=subprocess.PIPE, stderr=subprocess.PIPE); p.stdout.readline(); p.stdout.close(); "
              "err = p.stderr.read(); print(p.wait()); print(repr(err))")
    # models drill prints ~60 lines: make the pipe buffer small by reading one line and closing
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, cwd=ROOT)
    code, err = done.stdout.splitlines()
    assert "Traceback" not in err and "BrokenPipe" not in err
    assert int(code) in (0, 141)  # 0 if everything fitted into the pipe before it closed


def test_broken_pipe_and_interrupt_exit_codes(monkeypatch):
    def broken(_args):
        raise BrokenPipeError

    def interrupted(_args):
        raise KeyboardInterrupt

    monkeypatch.setattr(cli, "_quiet_stdout", lambda: None)
    monkeypatch.setattr(cli, "_run", broken)
    assert run("models")[0] == 141
    monkeypatch.setattr(cli, "_run", interrupted)
    code, _, err = run("models")
    assert code == 130 and err == "forcestab: interrupted\n"


def test_an_interrupted_generate_leaves_the_folder_as_it_was(tmp_path, monkeypatch):
    from derive.pipeline import generate
    out = tmp_path / "generated"
    out.mkdir()
    (out / "keep.txt").write_text("generated by forcestab — do not edit\nold\n")  # written by an earlier run
    monkeypatch.setattr(generate, "render", lambda **_: {"a.txt": "new\n", "b/c.txt": "new\n"})

    def interrupt(folder, files):
        (folder / "a.txt").write_text("half")
        raise KeyboardInterrupt

    monkeypatch.setattr(generate, "_write", interrupt)
    with pytest.raises(KeyboardInterrupt):
        generate.generate(out)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["generated"]
    assert sorted(p.name for p in out.iterdir()) == ["keep.txt"]


def test_progress_bars_only_on_a_terminal(capsys):
    assert not progress.shown()  # pytest captures stderr: not a terminal
    advance = progress.bar(3, "work")
    for step in (1, "stage", 1, None):
        advance(step)
    assert capsys.readouterr().err == ""
    shown = progress.bar(2, "work", show=True)
    shown(1)
    shown(1)
    shown(None)
    assert "work" in capsys.readouterr().err


def test_describe_lines_of_a_model_without_scaling():
    text = "\n".join(describe.lines(api.summary("act_and_wait")))
    assert "jury: exact, the default" in text and "dt" in text and math.isfinite(1.0)
