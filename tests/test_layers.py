"""The two layers and their one direction: run-time modules (everything in derive/
outside derive/build, derive/models and derive/studies) import neither the build
layer nor SymPy, Jinja2, Matplotlib or CasADi; the build layer's facts that the run
time also needs (backends, domains, stability kinds) agree."""
from __future__ import annotations

import ast
import json
import os
import subprocess
import sys

import pytest

from conftest import ROOT

PACKAGE = ROOT / "derive"
BUILD = ("build", "models", "studies")
HEAVY = ("sympy", "jinja2", "matplotlib", "casadi")
RUN_TIME = sorted(p.stem for p in PACKAGE.glob("*.py") if p.stem != "__init__")


def _imports(path) -> set[str]:
    """Absolute names of the derive modules and top-level packages a module imports."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found |= {alias.name for alias in node.names}
        elif isinstance(node, ast.ImportFrom):
            base = "derive" if node.level else (node.module or "")
            module = f"{base}.{node.module}" if node.level and node.module else base
            found.add(module)
            found |= {f"{module}.{alias.name}" for alias in node.names}
    return found


@pytest.mark.parametrize("module", RUN_TIME)
def test_run_time_module_does_not_import_the_build_layer(module):
    imported = _imports(PACKAGE / f"{module}.py")
    wrong = sorted(name for name in imported
                   if any(name == f"derive.{b}" or name.startswith(f"derive.{b}.") for b in BUILD)
                   or name.split(".")[0] in HEAVY)
    if module == "cli":  # generate/check load the build layer lazily, inside _build only
        wrong = [name for name in wrong if name not in ("derive.build", "derive.build.generate", "derive.build.reproduce")]
    if module == "chart":  # a PNG needs Matplotlib, imported inside write_png only
        wrong = [name for name in wrong if name.split(".")[0] != "matplotlib"]
    assert wrong == [], f"derive/{module}.py imports {wrong}"


def test_run_time_layer_in_a_fresh_interpreter_loads_no_heavy_package():
    code = ("import sys\n"
            + "".join(f"import derive.{m}\n" for m in RUN_TIME)
            + "from derive import api\n"
            "api.evaluate('drill', 'fstar', alpha=0.5, beta=0.0, mu=0.3, tau=0.1)\n"
            "api.stability('drill', method='exact', alpha=0.5, beta=0.0, mu=0.3, f=1.0, tau=0.1)\n"
            "api.critical_gain('act_and_wait', 'P', alpha=0.05, zeta=1.57, K=2)\n"
            f"print(sorted(k for k in sys.modules if k.split('.')[0] in {HEAVY!r} or k.startswith('derive.build')))\n")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT,
                          env={**os.environ, "PYTHONDONTWRITEBYTECODE": "1"})
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "[]"


def test_forcestab_eval_imports_no_sympy():
    code = ("import sys\nfrom derive import cli\n"
            "assert cli.main(['eval', 'drill', 'fstar', 'alpha=0.5', 'beta=0', 'mu=0.3', 'tau=0.1']) == 0\n"
            f"print(sorted(k for k in sys.modules if k.split('.')[0] in {HEAVY!r}))\n")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT,
                          env={**os.environ, "PYTHONDONTWRITEBYTECODE": "1"})
    assert done.returncode == 0, done.stderr
    assert done.stdout.splitlines()[-1] == "[]"


def test_backends_of_the_build_layer_are_those_the_run_time_loads():
    from derive import runtime
    from derive.build.codegen.backends import BACKENDS
    assert set(BACKENDS) == set(runtime.BACKENDS)


def test_declared_stability_kinds_are_those_the_registry_decides():
    from derive import decide
    from derive.build import model
    assert set(decide.DECLARED_KINDS) <= set(decide.DECIDERS)
    assert model.STABILITY_KINDS == decide.DECLARED_KINDS


def test_generated_python_domains_are_the_domain_table():
    """The _DOMAINS of every generated module is the table of derive/domains.py."""
    from derive.domains import DOMAINS
    manifest = json.loads((ROOT / "generated" / "manifest.json").read_text(encoding="utf-8"))
    for model in manifest["models"]:
        namespace: dict = {}
        exec(compile((ROOT / "generated" / "python" / f"{model}.py").read_text(encoding="utf-8"), model, "exec"),
             namespace)
        table = namespace["_DOMAINS"]
        assert {name: text for name, (_, text) in table.items()} == {d.name: d.relation for d in DOMAINS.values()}
        for d in DOMAINS.values():
            for x in (-2.0, -0.5, 0.0, 0.5, 1.0, 2.0, 2.5, 1e9):
                assert table[d.name][0](x) == d.test(x), (d.name, x)
