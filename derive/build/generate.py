"""``forcestab generate`` and ``forcestab check``: derive every model, render its
files and write them atomically into an output folder, or compare them byte for byte
(content, line endings, no executable bit, no file or folder besides the rendered
ones) with what is there. Knows no model."""
from __future__ import annotations

import ctypes
import difflib
import errno
import functools
import os
import shutil
import stat
import tempfile
from dataclasses import dataclass
from pathlib import Path

from .. import locations, runtime
from . import outputs, toolchain


@functools.lru_cache(maxsize=None)
def _rendered(templates: str, model_file: str | None) -> tuple[tuple[str, str], ...]:
    sources = outputs.file_sources(model_file) if model_file else None
    return tuple(outputs.render_all(Path(templates), sources).items())


def render(templates: Path | None = None, model_file: Path | None = None) -> dict[str, str]:
    """Every file of ``generated/`` as derived now (or, with ``model_file``, of the folder
    of that one model file): relative path -> text (rendered once per process, template
    folder and model file)."""
    return dict(_rendered(str(Path(templates or locations.templates()).resolve()),
                          str(Path(model_file).resolve()) if model_file else None))


def current(folder: Path) -> dict[str, str]:
    """Every file under ``folder``, caches included: relative path -> its bytes as text
    (UTF-8, line endings kept, undecodable bytes escaped)."""
    folder = Path(folder)
    if not folder.is_dir():
        return {}
    return {p.relative_to(folder).as_posix(): p.read_bytes().decode("utf-8", errors="surrogateescape")
            for p in sorted(folder.rglob("*")) if p.is_file()}


def _irregular(files: dict[str, str], folder: Path) -> dict[str, str]:
    """What a byte comparison of contents does not show: rendered files with an
    executable bit, and folders (e.g. empty caches) that hold no rendered file."""
    folder = Path(folder)
    if not folder.is_dir():
        return {}
    found = {}
    parents = {Path(rel).parent.as_posix() for rel in files} | {"."}
    parents |= {p.as_posix() for rel in files for p in Path(rel).parents}
    for path in sorted(folder.rglob("*")):
        rel = path.relative_to(folder).as_posix()
        if path.is_dir() and not path.is_symlink() and rel not in parents:
            found[rel] = "unexpected folder"
        elif path.is_file() and rel in files and path.stat().st_mode & (stat.S_IXUSR | stat.S_IXGRP | stat.S_IXOTH):
            found[rel] = f"mode {stat.S_IMODE(path.stat().st_mode):o}: a generated file is not executable"
    return found


def differing(files: dict[str, str], old: dict[str, str], folder: Path | None = None) -> list[str]:
    """Relative paths that are added, changed or removed from ``old`` to ``files``
    (and, with ``folder``, those of :func:`_irregular`)."""
    changed = {rel for rel in set(files) | set(old) if old.get(rel) != files.get(rel)}
    return sorted(changed | (set(_irregular(files, folder)) if folder is not None else set()))


def stale(files: dict[str, str], folder: Path) -> str:
    """What differs between the files in ``folder`` and ``files``, byte for byte: a
    unified diff per file (a note where only line endings differ), and a line per
    wrong mode or unexpected folder; empty if equal."""
    old = current(folder)
    chunks = []
    for rel in differing(files, old):
        a, b = old.get(rel), files.get(rel)
        if a is not None and b is not None and a.replace("\r\n", "\n") == b:
            chunks.append(f"generated/{rel}: line endings differ (CRLF where the derivation writes LF)\n")
            continue
        chunks.extend(difflib.unified_diff((a or "").splitlines(keepends=True), (b or "").splitlines(keepends=True),
                                           f"generated/{rel}" if a is not None else "/dev/null",
                                           f"generated/{rel} (derived)" if b is not None else "/dev/null"))
    chunks.extend(f"generated/{rel}: {what}\n" for rel, what in _irregular(files, folder).items())
    return "".join(chunks)


def output_folder(out: Path | None) -> Path:
    """The folder ``generate`` and ``check`` work on: ``out``, or the checkout's
    ``generated/``; never inside the Python installation."""
    return locations.writable_output(Path(out) if out is not None else locations.default_output())


RENAME_EXCHANGE = 2
AT_FDCWD = -100


def _exchange(a: Path, b: Path) -> bool:
    """Swap two folders in one atomic step (Linux ``renameat2`` with RENAME_EXCHANGE);
    False where the system or file system cannot, so that the caller falls back."""
    try:
        renameat2 = ctypes.CDLL(None, use_errno=True).renameat2
    except (OSError, AttributeError):
        return False
    renameat2.argtypes = [ctypes.c_int, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_uint]
    renameat2.restype = ctypes.c_int
    if renameat2(AT_FDCWD, os.fsencode(a), AT_FDCWD, os.fsencode(b), RENAME_EXCHANGE) == 0:
        return True
    code = ctypes.get_errno()
    if code in (errno.ENOSYS, errno.EINVAL, errno.ENOTSUP, errno.EOPNOTSUPP, errno.EXDEV):
        return False
    raise OSError(code, os.strerror(code), str(a))


def _leftovers(target: Path) -> list[Path]:
    """Folders an interrupted ``generate`` may have left beside ``target``."""
    return sorted(p for p in target.parent.glob(f".{target.name}-*") if p.is_dir())


def recover(target: Path) -> None:
    """Undo what an interrupted ``generate`` left: if ``target`` is missing but the
    backup of the two-rename fallback exists, move the backup back; then remove every
    leftover staging or backup folder."""
    left = _leftovers(target)
    backups = [p for p in left if p.name.endswith("-old")]
    if not target.exists() and backups:
        backups[-1].rename(target)
    for path in _leftovers(target):
        shutil.rmtree(path, ignore_errors=True)


def generate(out: Path | None = None, model_file: Path | None = None) -> dict[str, list[str]]:
    """Re-derive every model and rewrite the output folder atomically: everything is
    rendered in memory first, written to a sibling folder, and swapped with the old one
    in one atomic exchange, so that there is no moment without the folder (where the
    system cannot exchange, by two renames; an interruption between them is undone by
    :func:`recover` on the next run, which also removes leftovers of any interrupted run).
    With ``model_file``, the folder holds that one model (its code, manifest, errata,
    report) and ``out`` is required. Returns the relative paths ``added``, ``changed``,
    ``removed`` and ``unchanged``."""
    if model_file is not None and out is None:
        raise ValueError("a model file needs an output folder (--out DIR)")
    target = output_folder(out)
    files = render(model_file=model_file)
    target.parent.mkdir(parents=True, exist_ok=True)
    recover(target)
    old = current(target)
    staging = Path(tempfile.mkdtemp(prefix=f".{target.name}-", dir=target.parent))
    try:
        _write(staging, files)
        if not (target.exists() and _exchange(staging, target)):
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
    os.chmod(folder, 0o755)
    for rel, text in files.items():
        path = folder / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(text.encode("utf-8"))
        os.chmod(path, 0o644)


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


def check(out: Path | None = None, model_file: Path | None = None) -> Check:
    """Compare the output folder with a fresh derivation (of ``model_file`` if given); writes nothing."""
    if model_file is not None and out is None:
        raise ValueError("a model file needs an output folder (--out DIR)")
    target = output_folder(out)
    recorded = toolchain.recorded(target)
    differs = toolchain.differences(recorded, toolchain.installed()) if recorded is not None else []
    files = render(model_file=model_file)
    return Check(stale(files, target), differing(files, current(target), target), differs)
