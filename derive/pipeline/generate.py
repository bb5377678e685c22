"""``forcestab generate`` and ``forcestab check``: derive every model, render its
files and write them atomically into an output folder, or compare them byte for byte
(content, line endings, no executable bit, no file or folder besides the rendered
ones) with what is there. A file's content is text (``str``, written as UTF-8) or
binary (``bytes``, e.g. a PNG, written as is); both are compared by their bytes.
Knows no model."""
from __future__ import annotations

import contextlib
import ctypes
import difflib
import errno
import functools
import gc
import glob
import importlib
import os
import shutil
import stat
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

from .. import locations, runtime
from . import derivation_cache, toolchain

Content = str | bytes
"""A generated file: text (written as UTF-8) or binary (written as is)."""


def encoded(content: Content) -> bytes:
    """The bytes a file of ``content`` holds."""
    return content.encode("utf-8") if isinstance(content, str) else content


SYMPY_CACHE_SIZE = 20000
"""Results SymPy keeps per cached function while generating (its default is 1000). A cold
generate asks the same assumption and construction questions far more often than 1000 apart;
with this cache it takes about a tenth less CPU time, for about 15 MB more memory. The output
is the same."""


def _import_sympy() -> None:
    """Import SymPy with :data:`SYMPY_CACHE_SIZE`, which SymPy reads from the environment when it is
    first imported (a SymPy imported earlier keeps its own size, or the caller's ``SYMPY_CACHE_SIZE``).
    The environment is left as it was."""
    if "sympy" in sys.modules or "SYMPY_CACHE_SIZE" in os.environ:
        return
    os.environ["SYMPY_CACHE_SIZE"] = str(SYMPY_CACHE_SIZE)
    try:
        import sympy  # noqa: F401
    except ImportError:
        pass
    finally:
        del os.environ["SYMPY_CACHE_SIZE"]


COLLECTOR_THRESHOLD = (10000, 50, 100)
"""Python's cyclic garbage collector thresholds while rendering (its default is (700, 10, 10)).
A derivation allocates SymPy objects by the million and frees almost all of them by reference
count; at the default the collector traverses the caches' live objects in about 1650 runs, 2.7 of
52 CPU s of a cold generate under load, at this threshold in about 100 runs, 1.1 s."""


def _in_given_order(facts: list) -> None:
    """SymPy's shuffle of the facts an assumption query checks next, as the identity."""


@contextlib.contextmanager
def _build_settings():
    """While rendering: :data:`COLLECTOR_THRESHOLD`, and SymPy's assumption queries check the
    facts in their given order instead of shuffling them (``sympy.core.assumptions.shuffle``, a
    generator unseeded per process: half a million shuffles, about 0.65 of 28 CPU s of a cold
    generate). The order is one SymPy could draw; every query's answer is the same for every order,
    which is why the output is byte-identical from run to run. The caller's settings again after."""
    assumptions = importlib.import_module("sympy.core.assumptions")  # the module; sympy.core.assumptions is a function
    before, shuffle = gc.get_threshold(), assumptions.shuffle
    gc.set_threshold(*COLLECTOR_THRESHOLD)
    assumptions.shuffle = _in_given_order
    try:
        yield
    finally:
        gc.set_threshold(*before)
        assumptions.shuffle = shuffle


@functools.cache
def _rendered(templates: str, model_file: str | None) -> tuple[tuple[str, Content], ...]:
    _import_sympy()
    try:
        from . import outputs  # SymPy, Jinja2, Matplotlib: not needed where the derivation cache answers
    except ImportError as error:
        raise ValueError(f"generate and check need the build dependencies ({error.name} is not installed): "
                         "pip install 'forcestab[generate]'") from None
    sources = outputs.file_sources(model_file) if model_file else None
    with _build_settings():
        return tuple(outputs.render_all(Path(templates), sources).items())


def render(templates: Path | None = None, model_file: Path | None = None, cached: bool = True) -> dict[str, Content]:
    """Every file of ``generated/`` as derived now (or, with ``model_file``, of the folder
    of that one model file): relative path -> text or bytes (rendered once per process,
    template folder and model file). With ``cached`` (and the cache on), the files of an
    unchanged source, template folder and toolchain come from the derivation cache
    (:mod:`.derivation_cache`: the same bytes), and a fresh derivation is stored there."""
    folder = Path(templates or locations.templates()).resolve()
    model = Path(model_file).resolve() if model_file else None
    if not (cached and derivation_cache.enabled() and (model is None or model.is_file())):
        return dict(_rendered(str(folder), str(model) if model else None))
    digest = derivation_cache.key(folder, model)
    found = derivation_cache.load(digest)
    if found is None:
        found = dict(_rendered(str(folder), str(model) if model else None))
        derivation_cache.store(digest, found)
    return found


def current(folder: Path) -> dict[str, bytes]:
    """Every file under ``folder``, caches included: relative path -> its bytes."""
    folder = Path(folder)
    if not folder.is_dir():
        return {}
    return {p.relative_to(folder).as_posix(): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def _irregular(files: dict[str, Content], folder: Path) -> dict[str, str]:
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


def _same(a: Content | None, b: Content | None) -> bool:
    """Whether two files (None: absent) hold the same bytes."""
    return a is b is None or (a is not None and b is not None and encoded(a) == encoded(b))


def differing(files: dict[str, Content], old: dict[str, Content], folder: Path | None = None) -> list[str]:
    """Relative paths that are added, changed or removed from ``old`` to ``files``,
    compared by bytes (and, with ``folder``, those of :func:`_irregular`)."""
    changed = {rel for rel in set(files) | set(old) if not _same(old.get(rel), files.get(rel))}
    return sorted(changed | (set(_irregular(files, folder)) if folder is not None else set()))


def _is_text(content: Content) -> bool:
    """Whether a diff shows ``content`` as text: a str, or bytes that are UTF-8."""
    if isinstance(content, str):
        return True
    try:
        content.decode("utf-8")
    except UnicodeDecodeError:
        return False
    return True


def _text(content: Content | None) -> str | None:
    """``content`` as text for a diff (undecodable bytes escaped)."""
    return content.decode("utf-8", errors="surrogateescape") if isinstance(content, bytes) else content


def _binary_note(rel: str, a: Content | None, b: Content | None) -> str:
    if a is None:
        return f"generated/{rel}: binary file missing (derived: {len(encoded(b))} bytes)\n"
    if b is None:
        return f"generated/{rel}: binary file not derived ({len(encoded(a))} bytes)\n"
    return f"generated/{rel}: binary file differs ({len(encoded(a))} bytes, derived: {len(encoded(b))} bytes)\n"


def stale(files: dict[str, Content], folder: Path) -> str:
    """What differs between the files in ``folder`` and ``files``, byte for byte: a
    unified diff per text file (a note where only line endings differ), a line per
    binary file (the derived one decides, else the one in the folder: not UTF-8), and a
    line per wrong mode or unexpected folder; empty if equal."""
    old = current(folder)
    chunks = []
    for rel in differing(files, old):
        a, b = old.get(rel), files.get(rel)
        if not _is_text(b if b is not None else a):
            chunks.append(_binary_note(rel, a, b))
            continue
        a, b = _text(a), _text(b)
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


MARK = (b"generated by forcestab", b"do not edit")
"""What every file forcestab writes carries (a comment, a JSON field, a PNG text chunk)."""


def written_by_forcestab(path: Path) -> bool:
    """Whether the file ``path`` carries forcestab's mark (:data:`MARK`)."""
    try:
        data = path.read_bytes()
    except OSError:
        return False
    return all(part in data for part in MARK)


def foreign(folder: Path) -> list[str]:
    """The files under ``folder`` that forcestab did not write (relative paths, sorted):
    ``generate`` never removes or overwrites them."""
    folder = Path(folder)
    if not folder.is_dir():
        return []
    return sorted(p.relative_to(folder).as_posix() for p in folder.rglob("*")
                  if (p.is_file() or p.is_symlink()) and (p.is_symlink() or not written_by_forcestab(p)))


def _protected(target: Path) -> str | None:
    """Why ``target`` may never be an output folder (the file system root, the home
    folder or a folder above it, the checkout itself), or None."""
    home = Path.home().resolve()
    if target == Path(target.anchor):
        return "it is the root of the file system"
    if target == home or target in home.parents:
        return "it is the home folder or above it"
    root = locations.checkout()
    if root is not None and (target == root or target in root.parents):
        return "it holds the checkout"
    return None


def writable_target(out: Path | None) -> Path:
    """The output folder of ``generate``, checked before anything is derived: not a
    protected place (:func:`_protected`), not a file, and either missing, empty or
    holding only files forcestab wrote (ValueError naming the first foreign ones)."""
    target = output_folder(out)
    why = _protected(target)
    if why:
        raise ValueError(f"refusing to generate into {target}: {why}")
    if target.exists() and not target.is_dir():
        raise ValueError(f"--out {target} is not a folder")
    strangers = foreign(target)
    if strangers:
        shown = ", ".join(strangers[:3]) + (f" and {len(strangers) - 3} more" if len(strangers) > 3 else "")
        raise ValueError(f"refusing to generate into {target}: it holds {len(strangers)} file(s) forcestab did not "
                         f"write ({shown}); generate writes only into a new or empty folder or one it wrote")
    return target


def checkable_target(out: Path | None) -> Path:
    """The folder ``check`` compares, checked before anything is derived: an existing
    folder that forcestab wrote (it holds a manifest with forcestab's mark)."""
    target = output_folder(out)
    if not target.is_dir():
        raise ValueError(f"--out {target} is not a folder: nothing to check")
    if not written_by_forcestab(target / "manifest.json"):
        raise ValueError(f"{target} is not a folder forcestab generated (no manifest.json of forcestab in it)")
    return target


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
    """Folders an interrupted ``generate`` may have left beside ``target``: named like
    its staging folders (``.<name>-…``) and holding only files forcestab wrote."""
    return sorted(p for p in target.parent.glob(f"{glob.escape('.' + target.name)}-*")
                  if p.is_dir() and not p.is_symlink() and not foreign(p))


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


def generate(out: Path | None = None, model_file: Path | None = None, cached: bool = True) -> dict[str, list[str]]:
    """Re-derive every model and rewrite the output folder atomically: everything is
    rendered in memory first, written to a sibling folder, and swapped with the old one
    in one atomic exchange, so that there is no moment without the folder (where the
    system cannot exchange, by two renames; an interruption between them is undone by
    :func:`recover` on the next run, which also removes leftovers of any interrupted run).
    With ``model_file``, the folder holds that one model (its code, manifest, errata,
    report) and ``out`` is required. Returns the relative paths ``added``, ``changed``,
    ``removed`` and ``unchanged``. The folder is checked before anything is derived
    (:func:`writable_target`): a file forcestab did not write is never removed or
    overwritten. ``cached``: use the derivation cache (:func:`render`)."""
    if model_file is not None and out is None:
        raise ValueError("a model file needs an output folder (--out DIR)")
    target = writable_target(out)
    files = render(model_file=model_file, cached=cached)
    target.parent.mkdir(parents=True, exist_ok=True)
    recover(target)
    old = current(target)
    staging = Path(tempfile.mkdtemp(prefix=f".{target.name}-", dir=target.parent))
    try:
        _write(staging, files)
        writable_target(out)  # nothing foreign arrived while deriving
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
            "changed": sorted(p for p in files if p in old and not _same(old[p], files[p])),
            "removed": sorted(set(old) - set(files)),
            "unchanged": sorted(p for p in files if _same(old.get(p), files[p]))}


def _write(folder: Path, files: dict[str, Content]) -> None:
    os.chmod(folder, 0o755)
    for rel, content in files.items():
        path = folder / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(encoded(content))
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


def check(out: Path | None = None, model_file: Path | None = None, cached: bool = True) -> Check:
    """Compare the output folder with a fresh derivation (of ``model_file`` if given;
    with ``cached``, one from the derivation cache of the same sources); writes nothing
    there."""
    if model_file is not None and out is None:
        raise ValueError("a model file needs an output folder (--out DIR)")
    target = checkable_target(out)
    recorded = toolchain.recorded(target)
    differs = toolchain.differences(recorded, toolchain.installed()) if recorded is not None else []
    files = render(model_file=model_file, cached=cached)
    return Check(stale(files, target), differing(files, current(target), target), differs)
