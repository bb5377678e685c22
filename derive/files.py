"""Writing a user's output file: atomically (a temporary file beside it, renamed into
place, so an interruption leaves the old file or none, never half of one), with the
mode the user's umask gives a new file (0644 under the usual 022), and only into a
folder that exists unless the caller asks to create it."""
from __future__ import annotations

import os
import tempfile
from pathlib import Path


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def check_folder(path, create_folders: bool = False) -> None:
    """ValueError (one line) unless the folder of ``path`` exists, or is missing and
    ``create_folders`` allows creating it; a path in the way is never a folder. Callers
    check before long work, :func:`write_atomic` again before it writes."""
    path = Path(path)
    folder = path.parent
    if not folder.exists() and not create_folders:
        raise ValueError(f"the folder {folder} of {path.name} does not exist: create it first")
    if folder.exists() and not folder.is_dir():
        raise ValueError(f"{folder} is not a folder: cannot write {path.name} there")


def write_atomic(path, data: bytes, create_folders: bool = False) -> Path:
    """Write ``data`` to ``path`` atomically; ValueError (one line) where
    :func:`check_folder` refuses its folder."""
    path = Path(path)
    check_folder(path, create_folders)
    folder = path.parent
    folder.mkdir(parents=True, exist_ok=True)
    handle, partial = tempfile.mkstemp(dir=folder, prefix=f".{path.name}.")
    try:
        with os.fdopen(handle, "wb") as stream:
            stream.write(data)
        os.chmod(partial, 0o666 & ~_umask())
        os.replace(partial, path)
    except BaseException:
        Path(partial).unlink(missing_ok=True)
        raise
    return path
