"""The two layers and their one direction: run-time modules (the modules directly in
derive/, except the model author's front door derive/modeling.py) import neither the
build layer (derive/symbolic, codegen, pipeline, models, studies) nor SymPy, Jinja2,
Matplotlib or CasADi; inside the build layer, arrows go down only (pipeline → studies
→ models → codegen → symbolic); the build layer's facts that the run time also needs
(backends, domains, stability kinds) agree."""
from __future__ import annotations

import ast
import json
import os
import subprocess
import sys

import pytest
from conftest import ROOT

PACKAGE = ROOT / "derive"
BUILD_ORDER = ("modeling", "pipeline", "studies", "models", "codegen", "symbolic")
"""The build layer from top to bottom: a package may import those after it, never those before."""
BUILD = BUILD_ORDER
HEAVY = ("sympy", "jinja2", "matplotlib", "casadi")
RUN_TIME = sorted(p.stem for p in PACKAGE.glob("*.py") if p.stem not in ("__init__", "modeling"))


def _imports(path) -> set[str]:
    """Absolute names of the derive modules and top-level packages a module imports
    (relative imports resolved against the module's package)."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    package = list(path.relative_to(ROOT).with_suffix("").parts[:-1])
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found |= {alias.name for alias in node.names}
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package[:len(package) - node.level + 1]
                module = ".".join(base + ([node.module] if node.module else []))
            else:
                module = node.module or ""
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
        wrong = [name for name in wrong if name not in ("derive.pipeline", "derive.pipeline.generate", "derive.pipeline.reproduce")]
    if module in ("chart", "simulate"):  # a PNG needs Matplotlib, imported inside write_png only
        wrong = [name for name in wrong if name.split(".")[0] != "matplotlib"]
    assert wrong == [], f"derive/{module}.py imports {wrong}"


@pytest.mark.parametrize("package", [p for p in BUILD_ORDER if (PACKAGE / p).is_dir()])
def test_build_layer_imports_go_down_only(package):
    above = BUILD_ORDER[:BUILD_ORDER.index(package)]
    wrong = []
    for path in sorted((PACKAGE / package).rglob("*.py")):
        for name in _imports(path):
            if any(name == f"derive.{b}" or name.startswith(f"derive.{b}.") for b in above):
                wrong.append(f"{path.relative_to(ROOT)} imports {name}")
    assert wrong == []


def test_no_folder_of_the_package_is_called_build():
    assert not [p for p in PACKAGE.rglob("build") if p.is_dir()]


def test_run_time_layer_in_a_fresh_interpreter_loads_no_heavy_package():
    code = ("import sys\n"
            + "".join(f"import derive.{m}\n" for m in RUN_TIME)
            + "from derive import api\n"
            "api.evaluate('drill', 'fstar', alpha=0.5, beta=0.0, mu=0.3, tau=0.1)\n"
            "api.stability('drill', method='exact', alpha=0.5, beta=0.0, mu=0.3, f=1.0, tau=0.1)\n"
            "api.critical_gain('act_and_wait', 'P', alpha=0.05, zeta=1.57, K=2)\n"
            f"print(sorted(k for k in sys.modules if k.split('.')[0] in {HEAVY!r} or k.split('.')[:2] in {[['derive', b] for b in BUILD]!r}))\n")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT,
                          env={**os.environ, "PYTHONDONTWRITEBYTECODE": "1"})
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "[]"


def test_forcestab_eval_imports_no_sympy():
    """Nor the ball library: python-flint is imported only when a verdict escalates (derive.certify)."""
    code = ("import sys\nfrom derive import cli\n"
            "assert cli.main(['eval', 'drill', 'fstar', 'alpha=0.5', 'beta=0', 'mu=0.3', 'tau=0.1']) == 0\n"
            f"print(sorted(k for k in sys.modules if k.split('.')[0] in {HEAVY + ('flint',)!r}))\n")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT,
                          env={**os.environ, "PYTHONDONTWRITEBYTECODE": "1"})
    assert done.returncode == 0, done.stderr
    assert done.stdout.splitlines()[-1] == "[]"


def test_backends_of_the_build_layer_are_those_the_run_time_loads():
    """Every backend the manifest names is a folder of the build layer that declares
    that name, and the run time has a caller for each, and for no other."""
    from derive import manifest, runtime
    from derive.codegen.backends import BACKENDS
    assert tuple(BACKENDS) == manifest.BACKENDS
    assert all(backend.name == name for name, backend in BACKENDS.items())
    assert set(runtime.CALLERS) == set(manifest.BACKENDS)


def test_stability_kinds_are_those_the_registry_decides():
    """Every kind of :data:`derive.manifest.KINDS` has its decider and no other; the
    declarations accept the declared ones; a derived kind approximates a declared one."""
    from derive import decide, manifest
    from derive.symbolic import declarations
    assert set(decide.DECIDERS) == set(manifest.KINDS)
    assert declarations.STABILITY_KINDS == manifest.DECLARED_KINDS
    assert all(manifest.KINDS[k.approximates].declared for k in manifest.KINDS.values() if not k.declared)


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
