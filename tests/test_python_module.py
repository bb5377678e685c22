"""The generated Python module is standalone, validates its inputs, and every file
under ``generated/`` is marked as generated and reproducible (no paths, dates or
tool versions baked in)."""
from __future__ import annotations

import ast
import importlib.util
import inspect
import json
import math
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
GENERATED = ROOT / "generated"
MODULE = GENERATED / "python" / "drill.py"

MANIFEST = json.loads((GENERATED / "manifest.json").read_text(encoding="utf-8"))
FUNCTIONS = MANIFEST["models"]["drill"]["functions"]
FUNCTION_NAMES = list(FUNCTIONS)
CONSTRAINED = [name for name, spec in FUNCTIONS.items()
               if any("Mp > Mn" in c["text"] for c in spec["constraints"])]

VALID = dict(alpha=0.5, beta=0.1, mu=0.3, f=1.0, tau=0.2, omega=1.3,
             m1=1.0, M2=0.5, Mp=0.0147, Mn=0.0049, phi_n=628.0, Un=27.0, JG=1.14e-6, r=0.057, j=350.0,
             k=5000.0, b=0.0, T=0.02, kF=0.8)
HEAVY = ("numpy", "sympy", "casadi")


def _generated_files() -> list[Path]:
    files = sorted(p for p in GENERATED.rglob("*")
                   if p.is_file() and "__pycache__" not in p.parts and p.suffix != ".pyc")
    assert files, "generated/ is empty"
    return files


GENERATED_FILES = _generated_files()


def _rel(path: Path) -> str:
    return path.relative_to(GENERATED).as_posix()


@pytest.fixture(scope="module")
def drill():
    """generated/python/drill.py loaded from its file (no bytecode left in generated/)."""
    old, sys.dont_write_bytecode = sys.dont_write_bytecode, True
    try:
        spec = importlib.util.spec_from_file_location("forcestab_test_generated_drill", MODULE)
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
    finally:
        sys.dont_write_bytecode = old
    return module


# ---------------------------------------------------------------- standalone

def test_only_import_is_math():
    tree = ast.parse(MODULE.read_text(encoding="utf-8"), filename=str(MODULE))
    imported = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            imported += [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            imported.append("." * node.level + (node.module or ""))
    assert imported == ["math"]
    dynamic = [node.func.id for node in ast.walk(tree)
               if isinstance(node, ast.Call) and isinstance(node.func, ast.Name)
               and node.func.id in ("__import__", "exec", "eval", "compile")]
    assert dynamic == [], f"dynamic imports/evaluation: {dynamic}"


@pytest.mark.parametrize("flags", [["-B"], ["-I", "-S", "-B"]], ids=["plain", "isolated-no-site"])
def test_loads_in_a_fresh_interpreter_without_heavy_modules(flags):
    """Loads and evaluates in a fresh interpreter; with ``-I -S`` there are no
    site-packages at all, so any import of numpy/sympy/casadi would fail."""
    code = ("import importlib.util, sys\n"
            f"spec = importlib.util.spec_from_file_location('m', {str(MODULE)!r})\n"
            "m = importlib.util.module_from_spec(spec)\n"
            "spec.loader.exec_module(m)\n"
            "print(repr(m.fstar(0.5, 0.0, 0.3, 0.1)['fstar']))\n"
            f"print(sorted(k for k in sys.modules if k in {HEAVY!r}))\n")
    done = subprocess.run([sys.executable, *flags, "-c", code], capture_output=True, text=True, timeout=60,
                          cwd=GENERATED / "python")
    assert done.returncode == 0, done.stderr
    value, heavy = done.stdout.splitlines()
    assert math.isfinite(float(value)) and float(value) > 0
    assert heavy == "[]"


def test_functions_match_the_manifest(drill):
    for name, spec in FUNCTIONS.items():
        assert spec["backends"]["python"] == f"drill.{name}"
        fn = getattr(drill, name)
        assert list(inspect.signature(fn).parameters) == [i["name"] for i in spec["inputs"]], name
        out = fn(*[VALID[i["name"]] for i in spec["inputs"]])
        assert list(out) == [o["name"] for o in spec["outputs"]], name


# ---------------------------------------------------------------- validation

BAD_KINDS = ["nan", "inf", "negative", "string", "none"]


def _bad_values(kind: str, domain: str) -> list:
    return {"nan": [math.nan, float("-nan")],
            "inf": [math.inf, -math.inf],
            "negative": [-1.0, 0.0] if domain == "positive" else [-1.0, -1e-300],
            "string": ["abc"],
            "none": [None]}[kind]


def _names_only(message: str, name: str, others: list[str]) -> bool:
    """``name`` appears as a word in the message and no other input does."""
    def word(n):
        return re.search(rf"(?<![A-Za-z0-9_]){re.escape(n)}(?![A-Za-z0-9_])", message) is not None
    return word(name) and not any(word(o) for o in others if o != name)


@pytest.mark.parametrize("kind", BAD_KINDS)
@pytest.mark.parametrize("name", FUNCTION_NAMES)
def test_invalid_input_raises_value_error_naming_it(drill, name, kind):
    spec = FUNCTIONS[name]
    names = [i["name"] for i in spec["inputs"]]
    fn = getattr(drill, name)
    for inp in spec["inputs"]:
        for bad in _bad_values(kind, inp["domain"]):
            args = dict((n, VALID[n]) for n in names)
            args[inp["name"]] = bad
            with pytest.raises(ValueError) as excinfo:
                fn(**args)
            message = str(excinfo.value)
            assert _names_only(message, inp["name"], names), (inp["name"], bad, message)


@pytest.mark.parametrize("name", CONSTRAINED)
def test_requirement_violation_raises_value_error(drill, name):
    spec = FUNCTIONS[name]
    fn = getattr(drill, name)
    base = {i["name"]: VALID[i["name"]] for i in spec["inputs"]}
    for mp, mn in ((VALID["Mn"], VALID["Mp"]), (VALID["Mn"], VALID["Mn"])):
        with pytest.raises(ValueError, match=re.escape("Mp > Mn")):
            fn(**{**base, "Mp": mp, "Mn": mn})


# ---------------------------------------------------------------- generated files

@pytest.mark.parametrize("path", [p for p in GENERATED_FILES if p.suffix != ".json"], ids=_rel)
def test_first_line_marks_the_file_generated(path):
    first = path.read_text(encoding="utf-8").splitlines()[0]
    assert "generated by forcestab" in first and "do not edit" in first, first


@pytest.mark.parametrize("path", [p for p in GENERATED_FILES if p.suffix == ".json"], ids=_rel)
def test_json_files_carry_generated_by(path):
    data = json.loads(path.read_text(encoding="utf-8"))
    assert isinstance(data, dict)
    assert "generated_by" in data and "do not edit" in data["generated_by"]
    assert "forcestab" in data["generated_by"]


def _forbidden_strings() -> list[str]:
    import sympy
    found = ["/work", "/root", "/tmp", "/home", str(ROOT), sympy.__version__]
    try:
        found.append(str(Path.home()))
    except RuntimeError:  # pragma: no cover - no home directory
        pass
    return [s for s in found if s not in ("", "/")]


DATE = re.compile(r"(?<![\d.])(19|20)\d\d-(\d\d)?")


@pytest.mark.parametrize("path", GENERATED_FILES, ids=_rel)
def test_no_absolute_paths_dates_or_tool_versions(path):
    text = path.read_text(encoding="utf-8")
    present = [s for s in _forbidden_strings() if s in text]
    assert present == [], f"{_rel(path)} contains {present}"
    dates = [m.group(0) for m in DATE.finditer(text)]
    assert dates == [], f"{_rel(path)} contains date-like text {dates}"


def test_generated_files_cover_the_manifest():
    listed = set()
    for spec in FUNCTIONS.values():
        files = spec["files"]
        listed.update(files["c"])
        listed.update([files["python"], files["casadi"]])
    assert listed <= {_rel(p) for p in GENERATED_FILES}
