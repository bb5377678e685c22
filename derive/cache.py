"""A private, verified cache for compiled code: shared libraries built from the
generated C are kept in a folder only the user can write, and loaded only after their
content matches the hash recorded when they were built.

The folder is ``$FORCESTAB_CACHE``, else ``$XDG_CACHE_HOME/forcestab``, else
``~/.cache/forcestab``; it is created with mode 0700 and used only while it is a real
folder (not a symbolic link) owned by the user with no group or other permissions. Where
no such folder can be had (a read-only home), a fresh private temporary folder serves
this process. Never a predictable path in the shared temporary folder: another user
could plant a library there.
"""
from __future__ import annotations

import functools
import hashlib
import os
import stat
import subprocess
import tempfile
from pathlib import Path

CACHE_ENV = "FORCESTAB_CACHE"
"""Environment variable naming the cache folder (it must be private, as above)."""


class UnsafeCache(ValueError):
    """A cache folder or a cached file that another user could have written."""


def _check_private(path: Path) -> None:
    """UnsafeCache unless ``path`` is a real folder or file of this user that neither the
    group nor others may write (folders: no group or other permissions at all)."""
    info = path.lstat()
    if stat.S_ISLNK(info.st_mode):
        raise UnsafeCache(f"{path} is a symbolic link: the compiled-code cache must be a real folder")
    if hasattr(os, "getuid") and info.st_uid != os.getuid():
        raise UnsafeCache(f"{path} belongs to another user: the compiled-code cache must be the user's own")
    mask = 0o077 if stat.S_ISDIR(info.st_mode) else 0o022
    if info.st_mode & mask:
        raise UnsafeCache(f"{path} has mode {stat.S_IMODE(info.st_mode):o}: the compiled-code cache must not be "
                          "writable by others (chmod 700 the folder, or set FORCESTAB_CACHE to a private one)")


def _configured() -> Path:
    override = os.environ.get(CACHE_ENV)
    if override:
        return Path(override).expanduser().absolute()
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base).absolute() / "forcestab"


@functools.cache
def root() -> Path:
    """The private cache folder (created 0700 if missing, checked every process)."""
    folder = _configured()
    try:
        folder.mkdir(mode=0o700, parents=True, exist_ok=True)
    except OSError:
        if os.environ.get(CACHE_ENV):
            raise UnsafeCache(f"{folder} cannot be created: set {CACHE_ENV} to a private folder "
                              "you can write") from None
        return Path(tempfile.mkdtemp(prefix="forcestab-"))
    _check_private(folder)
    return folder


def _digest(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def library(key: str, name: str, build) -> Path:
    """The shared library ``name`` cached under ``key`` (a digest of what it is built
    from), built by ``build(path)`` into a private staging file if missing. Returned only
    after its content matches the hash recorded beside it when it was built; a library
    whose content differs is rebuilt."""
    folder = root() / key
    folder.mkdir(mode=0o700, exist_ok=True)
    _check_private(folder)
    target, record = folder / name, folder / f"{name}.sha256"
    if target.is_file() and record.is_file():
        _check_private(target)
        _check_private(record)
        if record.read_text(encoding="ascii").strip() == _digest(target.read_bytes()):
            return target
    staging = Path(tempfile.mkdtemp(prefix=".build-", dir=folder))
    try:
        partial = staging / name
        build(partial)
        partial.chmod(0o644)
        digest = _digest(partial.read_bytes())
        (staging / "sha256").write_text(digest + "\n", encoding="ascii")
        os.replace(staging / "sha256", record)
        os.replace(partial, target)
    finally:
        for leftover in staging.iterdir():
            leftover.unlink()
        staging.rmdir()
    if _digest(target.read_bytes()) != record.read_text(encoding="ascii").strip():
        raise UnsafeCache(f"{target} changed while it was being cached")
    return target


def compile_shared(command: list[str], what: str) -> None:
    """Run a compiler command; ValueError with its first error line if it fails or the
    compiler cannot be run (a missing tool is the user's to fix, not an internal error)."""
    try:
        done = subprocess.run(command, capture_output=True, text=True)
    except OSError as error:
        raise ValueError(f"cannot run the C compiler {command[0]!r} ({error.strerror}): set CC to a working "
                         "compiler or use --backend python") from None
    if done.returncode != 0:
        first = next((line for line in done.stderr.splitlines() if line.strip()), f"exit status {done.returncode}")
        raise ValueError(f"compiling {what} with {command[0]!r} failed: {first}")
