"""``forcestab generate`` and ``forcestab check``: derive every model, render its
files and write them atomically into an output folder, or compare them with what is
there. Knows no model."""
from __future__ import annotations

import difflib
import functools
import shutil
import tempfile
from dataclasses import dataclass
from pathlib import Path

from .. import locations, runtime
from . import outputs, toolchain


@functools.lru_cache(maxsize=None)
def _rendered(templates: str) -> tuple[tuple[str, str], ...]:
    return tuple(outputs.render_all(Path(templates)).items())


def render(templates: Path | None = None) -> dict[str, str]:
    """Every file of ``generated/`` as derived now: relative path -> text (rendered
    once per process and template folder)."""
    return dict(_rendered(str(Path(templates or locations.templates()).resolve())))


def current(folder: Path) -> dict[str, str]:
    """The files under ``folder`` (bytecode caches excepted): relative path -> text."""
    folder = Path(folder)
    if not folder.is_dir():
        return {}
    return {p.relative_to(folder).as_posix(): p.read_text(encoding="utf-8")
            for p in sorted(folder.rglob("*")) if p.is_file() and "__pycache__" not in p.parts}


def differing(files: dict[str, str], old: dict[str, str]) -> list[str]:
    """Relative paths that are added, changed or removed from ``old`` to ``files``."""
    return sorted(rel for rel in set(files) | set(old) if old.get(rel) != files.get(rel))


def stale(files: dict[str, str], folder: Path) -> str:
    """Unified diff from the files in ``folder`` to ``files``; empty if equal."""
    old = current(folder)
    chunks = []
    for rel in differing(files, old):
        a, b = old.get(rel), files.get(rel)
        chunks.extend(difflib.unified_diff((a or "").splitlines(keepends=True), (b or "").splitlines(keepends=True),
                                           f"generated/{rel}" if a is not None else "/dev/null",
                                           f"generated/{rel} (derived)" if b is not None else "/dev/null"))
    return "".join(chunks)


def output_folder(out: Path | None) -> Path:
    """The folder ``generate`` and ``check`` work on: ``out``, or the checkout's
    ``generated/``; never inside the Python installation."""
    return locations.writable_output(Path(out) if out is not None else locations.default_output())


def generate(out: Path | None = None) -> dict[str, list[str]]:
    """Re-derive every model and rewrite the output folder atomically: everything is
    rendered in memory first, written to a sibling folder, and swapped in by rename.
    Returns the relative paths ``added``, ``changed``, ``removed`` and ``unchanged``."""
    target = output_folder(out)
    files = render()
    old = current(target)
    target.parent.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=f".{target.name}-", dir=target.parent))
    try:
        _write(staging, files)
        backup = target.parent / f"{staging.name}-old"
        if target.exists():
            target.rename(backup)
        staging.rename(target)
        shutil.rmtree(backup, ignore_errors=True)
    finally:
        shutil.rmtree(staging, ignore_errors=True)
    runtime.clear()
    return {"added": sorted(set(files) - set(old)),
            "changed": sorted(p for p in files if p in old and old[p] != files[p]),
            "removed": sorted(set(old) - set(files)),
            "unchanged": sorted(p for p in files if old.get(p) == files[p])}


def _write(folder: Path, files: dict[str, str]) -> None:
    for rel, text in files.items():
        path = folder / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text, encoding="utf-8", newline="\n")


@dataclass(frozen=True)
class Check:
    """The result of ``check``: the unified ``diff`` (empty when current), the stale
    ``files`` and the differences of the installed toolchain from the recorded one."""

    diff: str
    files: list[str]
    toolchain: list[str]

    @property
    def current(self) -> bool:
        return not self.diff


def check(out: Path | None = None) -> Check:
    """Compare the output folder with a fresh derivation; writes nothing."""
    target = output_folder(out)
    recorded = toolchain.recorded(target)
    differs = toolchain.differences(recorded, toolchain.installed()) if recorded is not None else []
    files = render()
    return Check(stale(files, target), differing(files, current(target)), differs)
