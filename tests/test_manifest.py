"""The typed manifest (:mod:`derive.manifest`): it reads and writes the checked-in
``generated/manifest.json`` byte for byte, and no module of the package (nor a test)
reads a manifest object by its old JSON keys (``spec["inputs"]``, ``m.get("approximates")``,
``"search" in spec``): an AST scan follows manifest objects from where they come from
(a parameter or variable annotated with a manifest class, a call of a function
annotated to return one) through assignments, loops, attributes and subscripts."""
from __future__ import annotations

import ast
import dataclasses
import json
import operator
import re

import pytest
from conftest import ROOT

from derive import manifest, runtime
from derive.manifest import Manifest

PACKAGE = ROOT / "derive"
TEXT = (ROOT / "generated" / "manifest.json").read_text(encoding="utf-8")
CLASSES = sorted(name for name, value in vars(manifest).items()
                 if isinstance(value, type) and dataclasses.is_dataclass(value)
                 and value.__module__ == manifest.__name__ and name != "StabilityKind")
"""The classes of manifest objects."""
MAPPINGS = {f.name for name in CLASSES for f in dataclasses.fields(getattr(manifest, name))
            if f.type.startswith("dict[")}
"""Fields that map names to entries (models, functions, parameters, backends, …): their keys are data."""


PASSING = {"next", "iter", "list", "tuple", "sorted", "reversed", "min", "max", "dict"}
"""Built-ins whose result holds what their argument holds (``next(c for c in spec.constraints ...)``)."""


def _keys(data, mapping: bool = False) -> set[str]:
    """The keys of the JSON objects of ``data``, the keys of a mapping excepted."""
    if isinstance(data, dict):
        own = set() if mapping else set(data)
        return own.union(*(_keys(v, k in MAPPINGS and not mapping) for k, v in data.items()))
    if isinstance(data, list):
        return set().union(*map(_keys, data))
    return set()


OLD_KEYS = _keys(json.loads(TEXT)) - set(manifest.BACKENDS)
"""Every key of the manifest's JSON objects: reading a manifest object by one of these is reading it as a dict.
(``python`` is also a backend, a key of ``backends``, and is left out with the other backends.)"""


def test_the_checked_in_manifest_reads_and_writes_byte_for_byte():
    data = json.loads(TEXT)
    again = Manifest.from_json(data).to_json()
    assert again == data
    assert json.dumps(again, indent=2, ensure_ascii=False) + "\n" == TEXT


def test_the_run_time_manifest_is_typed():
    found = runtime.manifest()
    assert isinstance(found, Manifest) and found.models
    for entry in found.models.values():
        assert isinstance(entry, manifest.Model)
        for fn in entry.functions.values():
            assert isinstance(fn, manifest.Function) and all(isinstance(i, manifest.Input) for i in fn.inputs)
        with pytest.raises(TypeError):
            operator.getitem(entry, "functions")  # a manifest object is no dict


def _names(node) -> set[str]:
    return {n.id for n in ast.walk(node) if isinstance(n, ast.Name)} | \
        {n.attr for n in ast.walk(node) if isinstance(n, ast.Attribute)}


def _typed(annotation, classes: set[str]) -> bool:
    """Whether an annotation names a manifest class (imported from derive.manifest, or ``manifest.X``)."""
    if annotation is None:
        return False
    text = ast.unparse(annotation)
    return any(re.search(rf"(?<![\w.]){c}\b", text) for c in classes) or \
        any(re.search(rf"\bmanifest\.{c}\b", text) for c in CLASSES)


def _manifest_classes(tree) -> set[str]:
    """The manifest classes a module imports by name."""
    return {alias.asname or alias.name for node in ast.walk(tree) if isinstance(node, ast.ImportFrom)
            and (node.module or "").split(".")[-1] == "manifest" for alias in node.names if alias.name in CLASSES}


def _modules() -> dict[str, ast.Module]:
    """Every module of the package and of the tests, by path."""
    return {str(path.relative_to(ROOT)): ast.parse(path.read_text(encoding="utf-8"))
            for path in [*sorted(PACKAGE.rglob("*.py")), *sorted((ROOT / "tests").glob("*.py"))]}


def _sources(modules: dict[str, ast.Module]) -> set[str]:
    """Names of the functions annotated to return a manifest object (or a container of them)."""
    found = {"from_json", "replace"}
    for tree in modules.values():
        classes = _manifest_classes(tree)
        found |= {node.name for node in ast.walk(tree) if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef))
                  and _typed(node.returns, classes)}
    return found


class _Reads(ast.NodeVisitor):
    """The places in one function body (or module level) that read a manifest object by
    an old key: ``x["key"]``, ``x.get("key")``, ``"key" in x`` with x a manifest object."""

    def __init__(self, classes: set[str], sources: set[str], tainted: set[str] = frozenset()):
        self.classes, self.sources, self.tainted, self.found = classes, sources, set(tainted), []

    def manifest_object(self, node) -> bool:
        if isinstance(node, ast.Name):
            return node.id in self.tainted
        if isinstance(node, (ast.Attribute, ast.Subscript, ast.Starred)):
            return self.manifest_object(node.value)
        if isinstance(node, ast.Call):
            func = node.func
            name = func.id if isinstance(func, ast.Name) else func.attr if isinstance(func, ast.Attribute) else ""
            return name in self.sources or (isinstance(func, ast.Attribute) and self.manifest_object(func.value)) \
                or (isinstance(func, ast.Name) and func.id in PASSING and any(map(self.manifest_object, node.args)))
        if isinstance(node, (ast.BoolOp, ast.Tuple, ast.List)):
            return any(self.manifest_object(v) for v in getattr(node, "values", None) or node.elts)
        if isinstance(node, (ast.GeneratorExp, ast.ListComp, ast.SetComp)):  # (c for c in spec.constraints if …)
            return isinstance(node.elt, ast.Name) and any(
                isinstance(g.target, ast.Name) and g.target.id == node.elt.id and self.manifest_object(g.iter)
                for g in node.generators)
        if isinstance(node, ast.IfExp):
            return self.manifest_object(node.body) or self.manifest_object(node.orelse)
        return False

    def bind(self, target, value) -> None:
        """The names a value is bound to (an element of a tuple unpacked counts as the
        whole: ``outputs, function = _evaluate(...)``); not a subscript or attribute target."""
        if isinstance(target, (ast.Tuple, ast.List)):
            for element in target.elts:
                self.bind(element, value)
        elif isinstance(target, ast.Starred):
            self.bind(target.value, value)
        elif isinstance(target, ast.Name):
            (self.tainted.add if self.manifest_object(value) else self.tainted.discard)(target.id)

    def visit_FunctionDef(self, node):
        arguments = node.args.posonlyargs + node.args.args + node.args.kwonlyargs + \
            [a for a in (node.args.vararg, node.args.kwarg) if a is not None]
        own = {a.arg for a in arguments}
        typed = {a.arg for a in arguments if getattr(a, "annotation", None) is not None
                 and _typed(a.annotation, self.classes)}
        inner = _Reads(self.classes, self.sources, (self.tainted - own) | typed)
        for statement in node.body if isinstance(node.body, list) else [node.body]:
            inner.visit(statement)
        self.found += inner.found

    visit_AsyncFunctionDef = visit_Lambda = visit_FunctionDef

    def visit_Assign(self, node):
        self.visit(node.value)
        for target in node.targets:
            self.bind(target, node.value)
            self.visit(target)

    def visit_AnnAssign(self, node):
        if isinstance(node.target, ast.Name) and (_typed(node.annotation, self.classes) or (
                node.value is not None and self.manifest_object(node.value))):
            self.tainted.add(node.target.id)
        self.generic_visit(node)

    def visit_NamedExpr(self, node):
        self.bind(node.target, node.value)
        self.generic_visit(node)

    def visit_For(self, node):
        self.bind(node.target, node.iter)
        self.generic_visit(node)

    def visit_comprehension(self, node):
        self.bind(node.target, node.iter)
        self.generic_visit(node)

    def _comprehension(self, node):
        for generator in node.generators:  # bind the loop variables before reading the element
            self.visit(generator)
        for part in ("elt", "key", "value"):
            if getattr(node, part, None) is not None:
                self.visit(getattr(node, part))

    visit_ListComp = visit_SetComp = visit_GeneratorExp = visit_DictComp = _comprehension

    def _key(self, node) -> str | None:
        return node.value if isinstance(node, ast.Constant) and node.value in OLD_KEYS else None

    def visit_Subscript(self, node):
        if self._key(node.slice) and self.manifest_object(node.value):
            self.found.append((node.lineno, ast.unparse(node)))
        self.generic_visit(node)

    def visit_Call(self, node):
        func = node.func
        if isinstance(func, ast.Attribute) and func.attr == "get" and node.args and self._key(node.args[0]) \
                and self.manifest_object(func.value):
            self.found.append((node.lineno, ast.unparse(node)))
        self.generic_visit(node)

    def visit_Compare(self, node):
        if self._key(node.left) and any(isinstance(op, (ast.In, ast.NotIn)) for op in node.ops) \
                and any(self.manifest_object(c) for c in node.comparators):
            self.found.append((node.lineno, ast.unparse(node)))
        self.generic_visit(node)


def _reads(tree, sources: set[str]) -> list[tuple[int, str]]:
    visitor = _Reads(_manifest_classes(tree), sources)
    visitor.visit(tree)
    return visitor.found


@pytest.mark.slow
def test_no_module_or_test_reads_a_manifest_object_by_its_old_json_keys():
    """A scan of every module and test (a few seconds of AST walking: slow tier)."""
    modules = _modules()
    sources = _sources(modules)
    wrong = [f"{path}:{line}: {text}" for path, tree in modules.items() for line, text in _reads(tree, sources)]
    assert wrong == []


def test_the_scan_finds_reads_by_old_keys():
    """The scan itself: each way of reading a manifest object as a dict is found."""
    code = '''
from .manifest import Function, Model

def _model(name) -> Model: ...

def reads(spec: Function, other: dict):
    names = [i["name"] for i in spec.inputs]
    if "search" in spec or spec.get("accuracy"):
        pass
    entry = _model("drill")
    for fn in entry.functions.values():
        fn["kind"]
    first = next(c for c in spec.constraints)
    first["text"], other["kind"], spec.backends["c"]
'''
    tree = ast.parse(code)
    found = [text for _, text in _reads(tree, _sources({"snippet": tree}))]
    assert found == ["i['name']", "'search' in spec", "spec.get('accuracy')", "fn['kind']", "first['text']"]
