"""What a user needs to know about one model, from its manifest entry: every parameter
with meaning, unit, domain, default and typical range; every function with inputs,
outputs, units, source equation and whether it is exact; every stability method with
what it needs and whether it is exact or an approximation. ``forcestab models MODEL``
prints :func:`lines`; ``--json`` writes :func:`summary`. Knows no model."""
from __future__ import annotations

from . import decide
from .domains import domain_text
from .manifest import KINDS, Model


def _unit(unit: str) -> str:
    return "" if unit == "1" else unit


def _parameters(entry: Model) -> list[dict]:
    return [{"name": name, "meaning": p.description, "unit": p.unit,
             "domain": domain_text(name, p.domain),
             **({"default": p.default} if p.default is not None else {}),
             **({"typical": list(p.typical)} if p.typical is not None else {})}
            for name, p in entry.parameters.items()]


def _functions(entry: Model) -> list[dict]:
    found = []
    for fn in entry.functions.values():
        trust = ("approximation" if fn.approximation else "exact")
        found.append({"name": fn.name, "kind": fn.kind, "equation": fn.equation,
                      "description": fn.description, "trust": trust,
                      **({"approximation": fn.approximation} if fn.approximation else {}),
                      "inputs": [{"name": i.name, "unit": i.unit} for i in fn.inputs],
                      "outputs": [{"name": o.name, "unit": o.unit, **({"shape": list(o.shape)} if o.shape else {})}
                                  for o in fn.outputs],
                      "backends": sorted(fn.backends)})
    return found


def _methods(entry: Model) -> list[dict]:
    methods = entry.stability
    default = next((n for n, m in methods.items() if not m.approximates), next(iter(methods), None))
    found = []
    defaults = {n: p.default for n, p in entry.parameters.items() if p.default is not None}
    for name, m in methods.items():
        inputs = entry.functions[m.function].input_names
        needs = inputs + [d for d in m.delays if d not in inputs]
        found.append({"name": name, "default": name == default, "kind": m.kind,
                      "exact": not m.approximates,
                      **({"approximates": m.approximates} if m.approximates else {}),
                      "needs": needs, "optional": {n: defaults[n] for n in needs if n in defaults},
                      "description": m.description, "decides_by": KINDS[m.kind].decides_by})
    for family in decide.derived_methods(methods):
        exact = next(n for n, m in methods.items() if m.exact_delay)
        derived = next(k for k in KINDS.values() if k.approximates == methods[exact].kind)
        found.append({"name": family, "default": False, "kind": derived.name, "exact": False, "approximates": exact,
                      "needs": found[[f["name"] for f in found].index(exact)]["needs"],
                      "optional": found[[f["name"] for f in found].index(exact)]["optional"],
                      "description": f"Padé [m/n] of every delay of the {exact} delay system, realized numerically",
                      "decides_by": derived.decides_by})
    return sorted(found, key=lambda m: not m["default"])


def summary(name: str, entry: Model) -> dict:
    """The description of the model ``name`` (its manifest ``entry``) as plain data."""
    result = {"model": name, "title": entry.title, "paper": entry.paper,
              "parameters": _parameters(entry), "functions": _functions(entry), "methods": _methods(entry)}
    scaling = entry.scaling
    if scaling:
        fn = entry.functions[scaling.function]
        result["physical_units"] = {"through": f"{fn.name} {fn.equation}",
                                    "parameters": fn.input_names,
                                    "makes": [o.name for o in fn.outputs]}
    return result


def _table(rows: list[list[str]], indent: str = "  ") -> list[str]:
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
    return [(indent + "  ".join(c.ljust(w) for c, w in zip(r, widths))).rstrip() for r in rows]


def _number(x) -> str:
    return f"{x:g}"


def lines(described: dict) -> list[str]:
    """The description as text lines for a terminal."""
    d = described
    out = [f"{d['model']}: {d['title']}", f"paper: {d['paper']}", "", "parameters:"]
    rows = [["name", "unit", "domain", "default", "typical", "meaning"]]
    for p in d["parameters"]:
        typical = f"{_number(p['typical'][0])} … {_number(p['typical'][1])}" if "typical" in p else ""
        rows.append([p["name"], _unit(p["unit"]) or "-", p["domain"],
                     _number(p["default"]) if "default" in p else "", typical, p["meaning"]])
    out += _table(rows)
    name = d["model"]
    out += ["", f"stability methods (forcestab stability {name} NAME=VALUE ... --method METHOD):"]
    for m in d["methods"]:
        trust = "exact" if m["exact"] else f"approximation of {m['approximates']}"
        required = [n for n in m["needs"] if n not in m["optional"]]
        optional = ", ".join(f"{n} = {_number(v)}" for n, v in m["optional"].items())
        out.append(f"  {m['name']}: {trust}{', the default' if m['default'] else ''}; needs {', '.join(required)}"
                   + (f" (optional, by default {optional})" if optional else ""))
        out.append(f"      {m['description']}")
    if "physical_units" in d:
        u = d["physical_units"]
        out += ["", f"physical units: every method also takes {', '.join(u['parameters'])} instead of "
                    f"{', '.join(u['makes'])} (through {u['through']})"]
    out += ["", f"functions (forcestab eval {name} FUNCTION NAME=VALUE ...):"]
    for fn in d["functions"]:
        ins = ", ".join(i["name"] + (f" [{_unit(i['unit'])}]" if _unit(i["unit"]) else "") for i in fn["inputs"])
        outs = ", ".join(o["name"] + (f" [{_unit(o['unit'])}]" if _unit(o["unit"]) else "")
                         + ("[" + "x".join(map(str, o["shape"])) + "]" if "shape" in o else "") for o in fn["outputs"])
        out.append(f"  {fn['name']}({ins}) -> {outs}   eq. {fn['equation']}, {fn['trust']}")
        out.append(f"      {fn['description']}")
    return out
