"""The generated Python module of every model is standalone, validates its inputs
(the TEST_POINTS of each model file, through tests/valid_points.py), and every file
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
import valid_points as vp
from conftest import png_text
from valid_points import FUNCTIONS, MANIFEST, MODELS

ROOT = Path(__file__).resolve().parent.parent
GENERATED = ROOT / "generated"
FUNCTION_IDS = [f"{model}-{name}" for model, name in FUNCTIONS]
CONSTRAINED = [(model, name) for model, name in FUNCTIONS if vp.spec(model, name)["constraints"]]
HEAVY = ("numpy", "sympy", "casadi")


def _module_path(model: str) -> Path:
    return GENERATED / "python" / f"{model}.py"


def _generated_files() -> list[Path]:
    files = sorted(p for p in GENERATED.rglob("*")
                   if p.is_file() and "__pycache__" not in p.parts and p.suffix != ".pyc")
    assert files, "generated/ is empty"
    return files


GENERATED_FILES = _generated_files()


def _rel(path: Path) -> str:
    return path.relative_to(GENERATED).as_posix()


@pytest.fixture(scope="module")
def generated():
    """generated(model) -> generated/python/<model>.py loaded from its file (no bytecode left in generated/)."""
    loaded = {}

    def module(model: str):
        if model not in loaded:
            old, sys.dont_write_bytecode = sys.dont_write_bytecode, True
            try:
                spec = importlib.util.spec_from_file_location(f"forcestab_test_generated_{model}", _module_path(model))
                loaded[model] = importlib.util.module_from_spec(spec)
                spec.loader.exec_module(loaded[model])
            finally:
                sys.dont_write_bytecode = old
        return loaded[model]
    return module


# ---------------------------------------------------------------- standalone

@pytest.mark.parametrize("model", MODELS)
def test_only_import_is_math(model):
    path = _module_path(model)
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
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
@pytest.mark.parametrize("model", MODELS)
def test_loads_in_a_fresh_interpreter_without_heavy_modules(model, flags):
    """Loads and evaluates in a fresh interpreter; with ``-I -S`` there are no
    site-packages at all, so any import of numpy/sympy/casadi would fail."""
    name = next(n for m, n in FUNCTIONS if m == model)
    code = ("import importlib.util, sys\n"
            f"spec = importlib.util.spec_from_file_location('m', {str(_module_path(model))!r})\n"
            "m = importlib.util.module_from_spec(spec)\n"
            "spec.loader.exec_module(m)\n"
            f"print(list(m.{name}(*{vp.inputs(model, name)!r})))\n"
            f"print(sorted(k for k in sys.modules if k in {HEAVY!r}))\n")
    done = subprocess.run([sys.executable, *flags, "-c", code], capture_output=True, text=True,
                          cwd=GENERATED / "python")
    assert done.returncode == 0, done.stderr
    outputs, heavy = done.stdout.splitlines()
    assert outputs == repr([o["name"] for o in vp.spec(model, name)["outputs"]])
    assert heavy == "[]"


@pytest.mark.parametrize("model", MODELS)
def test_functions_match_the_manifest(generated, model):
    for name, spec in MANIFEST["models"][model]["functions"].items():
        assert spec["backends"]["python"] == f"{model}.{name}"
        fn = getattr(generated(model), name)
        assert list(inspect.signature(fn).parameters) == [i["name"] for i in spec["inputs"]], name
        out = fn(*vp.inputs(model, name))
        assert list(out) == [o["name"] for o in spec["outputs"]], name


# ---------------------------------------------------------------- validation

BAD_KINDS = ["nan", "inf", "outside", "string", "none"]


def _bad_values(kind: str, domain: str) -> list:
    outside = {"positive": [-1.0, 0.0], "nonnegative": [-1.0, -1e-300], "positive_integer": [-1.0, 0.0, 1.5],
               "real": []}[domain]
    return {"nan": [math.nan, float("-nan")],
            "inf": [math.inf, -math.inf],
            "outside": outside,
            "string": ["abc"],
            "none": [None]}[kind]


def _names_only(message: str, name: str, others: list[str]) -> bool:
    """``name`` appears as a word in the message and no other input does."""
    def word(n):
        return re.search(rf"(?<![A-Za-z0-9_]){re.escape(n)}(?![A-Za-z0-9_])", message) is not None
    return word(name) and not any(word(o) for o in others if o != name)


@pytest.mark.parametrize("kind", BAD_KINDS)
@pytest.mark.parametrize("model, name", FUNCTIONS, ids=FUNCTION_IDS)
def test_invalid_input_raises_value_error_naming_it(generated, model, name, kind):
    spec = vp.spec(model, name)
    names = [i["name"] for i in spec["inputs"]]
    fn = getattr(generated(model), name)
    for inp in spec["inputs"]:
        for bad in _bad_values(kind, inp["domain"]):
            args = {**vp.arguments(model, name), inp["name"]: bad}
            with pytest.raises(ValueError) as excinfo:
                fn(**args)
            message = str(excinfo.value)
            assert _names_only(message, inp["name"], names), (inp["name"], bad, message)


@pytest.mark.parametrize("model, name", CONSTRAINED, ids=[f"{m}-{n}" for m, n in CONSTRAINED])
def test_requirement_violation_raises_value_error(generated, model, name):
    fn = getattr(generated(model), name)
    for constraint, point in vp.violations(model, name):
        with pytest.raises(ValueError, match=re.escape(constraint["text"])):
            fn(*vp.inputs(model, name, point))


# ---------------------------------------------------------------- generated files

def _readable(path: Path) -> str:
    """What a reader of the file sees as text: the file, or a PNG's text chunks (its
    metadata; the pixels are compressed data, not text)."""
    if path.suffix == ".png":
        return "\n".join(f"{key}: {text}" for key, text in png_text(path.read_bytes()).items())
    return path.read_text(encoding="utf-8")


@pytest.mark.parametrize("path", [p for p in GENERATED_FILES if p.suffix not in (".json", ".png")], ids=_rel)
def test_first_line_marks_the_file_generated(path):
    first = path.read_text(encoding="utf-8").splitlines()[0]
    assert "generated by forcestab" in first and "do not edit" in first, first


@pytest.mark.parametrize("path", [p for p in GENERATED_FILES if p.suffix == ".png"], ids=_rel)
def test_png_comment_marks_the_file_generated(path):
    """A PNG says it is generated in its Comment text chunk, with the very text of the
    other files' first line (an iTXt chunk: the text is UTF-8)."""
    svg = path.with_suffix(".svg").read_text(encoding="utf-8").splitlines()[0]
    assert png_text(path.read_bytes()) == {"Comment": svg.removeprefix("<!-- ").removesuffix(" -->")}
    assert "generated by forcestab" in svg and "do not edit" in svg, svg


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
    """No path or date anywhere; tool versions only in the toolchain record, whose
    whole purpose is to hold them (tests/test_generated.py checks it equals the pins)."""
    text = _readable(path)
    forbidden = _forbidden_strings()
    if _rel(path) == "toolchain.json":
        forbidden = [s for s in forbidden if not s[0].isdigit()]
    present = [s for s in forbidden if s in text]
    assert present == [], f"{_rel(path)} contains {present}"
    dates = [m.group(0) for m in DATE.finditer(text)]
    assert dates == [], f"{_rel(path)} contains date-like text {dates}"


def test_generated_files_cover_the_manifest():
    listed = set()
    for model, name in FUNCTIONS:
        files = vp.spec(model, name)["files"]
        listed.update(files["c"])
        listed.update(f for backend, f in files.items() if backend != "c")
    assert listed <= {_rel(p) for p in GENERATED_FILES}
