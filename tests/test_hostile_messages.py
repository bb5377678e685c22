"""More hostile calls (issue 21): a delay too large for the exact engine, the delay-free
system at τ = 0, plain numbers in every message, a sweep's backend without a working
compiler, the examples of an installed package. Each failed on the main of that issue."""
from __future__ import annotations

import numpy as np
import physics
import pytest
from conftest import run_cli

DRILL = ("alpha=0.5", "beta=0", "mu=0.3")


def _one_line(err: str) -> str:
    lines = [line for line in err.splitlines() if not line.startswith("forcestab: warning:")]
    assert len(lines) == 1 and "Traceback" not in err, err
    return lines[0]


@pytest.mark.parametrize("model, params", [
    ("drill", (*DRILL, "f=4", "tau=1e308")),
    ("two_dof_delay", ("P=1.4", "tau=1e308")),
    ("cooperating", ("alpha=0.5", "beta=0", "mu=0.5", "f=0.5", "v=0.5", "s=1", "tau=1e308")),
])
def test_a_delay_beyond_the_engine_is_bad_input_naming_it(model, params):
    done = run_cli("stability", model, *params, "--method", "exact")
    line = _one_line(done.stderr)
    assert done.returncode == 2 and "tau = 1e+308" in line and "too large" in line, done.stderr


@pytest.mark.parametrize("f", [0.5, 4.0, 40.0])
def test_the_exact_method_at_zero_delay_decides_the_delay_free_system(f):
    """At τ = 0 the loop is x' = A x with the state matrix of Newton's laws without the
    lag state (tests/physics.py); the paper's 3.1: stable for every f."""
    done = run_cli("stability", "drill", *DRILL, f"f={f}", "tau=0", "--method", "exact", "--json")
    assert done.returncode == 0, done.stderr
    import json
    found = json.loads(done.stdout)
    expected = physics.abscissa(physics.dimensionless(0.5, 0.0, 0.3, f, 0.0))
    assert found["stable"] is True and expected < 0
    assert found["abscissa"] == pytest.approx(expected, rel=1e-9, abs=1e-12)


def test_a_chart_from_zero_delay_decides_its_first_column(tmp_path):
    csv = tmp_path / "c.csv"
    done = run_cli("chart", "drill", *DRILL, "--x", "tau:0:0.5:3", "--y", "f:1:3:2", "--method", "exact",
                   "--csv", csv, "--backend", "python")
    assert done.returncode == 0, done.stderr
    rows = [line.split(",") for line in csv.read_text().splitlines()[1:]]
    at_zero = [r for r in rows if float(r[0]) == 0.0]
    assert len(at_zero) == 2
    for _tau, f, verdict, abscissa, _ in at_zero:
        expected = physics.abscissa(physics.dimensionless(0.5, 0.0, 0.3, float(f), 0.0))
        assert verdict == "stable" and float(abscissa) == pytest.approx(expected, rel=1e-9)


@pytest.mark.parametrize("axes", [("--x", "tau:-1:1:3", "--y", "f:0.1:5:3"), ("--x", "f:-1:1:3", "--y", "tau:0.1:1:3")])
def test_messages_show_plain_numbers(axes, tmp_path):
    done = run_cli("chart", "drill", *DRILL, *axes, "--csv", tmp_path / "c.csv")
    line = _one_line(done.stderr)
    assert done.returncode == 2 and "= -1.0 is outside its domain" in line and "np." not in line, line


def test_the_same_parameter_on_both_axes_is_an_error(tmp_path):
    done = run_cli("chart", "drill", *DRILL, "--x", "tau:0.1:1:3", "--y", "tau:0.1:1:3", "--csv", tmp_path / "c.csv")
    line = _one_line(done.stderr)
    assert done.returncode == 2 and "two different parameters" in line and "np." not in line, line


@pytest.fixture
def no_compiler(tmp_path, monkeypatch):
    def use(cc: str):
        monkeypatch.setenv("FORCESTAB_CACHE", str(tmp_path / "cache"))
        from derive import cache, runtime
        cache.root.cache_clear()
        runtime.clear()
        return {"CC": cc}
    yield use
    from derive import cache, runtime
    cache.root.cache_clear()
    runtime.clear()


SWEEPS = [
    ("chart", "drill", *DRILL, "--x", "tau:0.1:1:3", "--y", "f:0.1:5:3", "--method", "lag", "--csv", "c.csv"),
    ("robustness", "two_dof_delay", "tau=0.087", "P=1.4", "--tolerance", "k=10%", "--samples", "5"),
]


@pytest.mark.parametrize("cc", ["/nonexistent/cc", "/bin/false"])
@pytest.mark.parametrize("args", SWEEPS, ids=lambda a: a[0])
def test_a_sweep_asked_for_c_without_a_compiler_is_one_line_with_exit_2(args, cc, no_compiler, tmp_path):
    done = run_cli(*args, "--backend", "c", env=no_compiler(cc), cwd=tmp_path)
    line = _one_line(done.stderr)
    assert done.returncode == 2 and cc in line, done.stderr


@pytest.mark.parametrize("cc", ["/nonexistent/cc", "/bin/false"])
def test_a_sweep_falls_back_to_python_only_with_a_warning(cc, no_compiler, tmp_path):
    done = run_cli(*SWEEPS[0], env=no_compiler(cc), cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert "backend = python" in done.stdout
    assert "forcestab: warning:" in done.stderr and cc in done.stderr and "evaluating in Python" in done.stderr


def test_an_unknown_sweep_backend_is_named(tmp_path):
    done = run_cli(*SWEEPS[0], "--backend", "fortran", cwd=tmp_path)
    assert done.returncode == 2 and "fortran" in _one_line(done.stderr)


def test_the_examples_are_listed_and_copied_without_overwriting(tmp_path):
    from conftest import ROOT
    listed = run_cli("examples")
    assert listed.returncode == 0 and "force_1dof_tf.py" in listed.stdout
    done = run_cli("examples", "--copy", "mine", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    for name in ("force_1dof.py", "force_1dof_tf.py", "controller/controller.c"):
        assert (tmp_path / "mine" / name).read_bytes() == (ROOT / "examples" / name).read_bytes()
    (tmp_path / "mine" / "force_1dof.py").write_text("mine")
    again = run_cli("examples", "--copy", "mine", cwd=tmp_path)
    assert again.returncode == 2 and "never overwrites" in _one_line(again.stderr)
    assert (tmp_path / "mine" / "force_1dof.py").read_text() == "mine"
    missing = run_cli("examples", "--copy", "gone/mine", cwd=tmp_path)
    assert missing.returncode == 2 and "does not exist" in _one_line(missing.stderr)
    assert not (tmp_path / "gone").exists()


def test_zero_delay_is_in_the_exact_methods_domain_where_the_model_declares_it():
    from derive import api
    found = api.stability("drill", method="exact", alpha=0.5, beta=0.0, mu=0.3, f=4.0, tau=0.0)
    assert found.stable is True and np.isfinite(found.abscissa)
    with pytest.raises(ValueError, match="tau"):
        api.stability("drill", method="exact", alpha=0.5, beta=0.0, mu=0.3, f=4.0, tau=-1e-3)
