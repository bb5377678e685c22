"""Where forcestab's files are: the generated evaluators and manifest (package data
in an installed wheel, the checkout's ``generated/`` in a source tree or an editable
install), the Jinja2 templates, and whether a folder may be written.

The checkout's top-level ``generated/`` and ``templates/`` are the source of truth; a
wheel carries copies of both inside the package (``derive/generated``,
``derive/templates``, see ``pyproject.toml``).
"""
from __future__ import annotations

import functools
import os
import sysconfig
import warnings
from importlib import resources
from pathlib import Path

GENERATED_ENV = "FORCESTAB_GENERATED"
"""Environment variable naming a generated folder to use instead of the packaged one."""
MODELS_ENV = "FORCESTAB_MODELS"
"""Environment variable naming folders of user models (``forcestab generate --model FILE
--out DIR``), separated by :data:`os.pathsep`, used beside the built-in models."""


def _package() -> Path:
    return Path(str(resources.files("derive")))


def checkout() -> Path | None:
    """The source checkout this package runs from (it holds ``pyproject.toml``,
    ``generated/`` and ``templates/`` beside ``derive/``), or None for an installed wheel."""
    root = _package().parent
    if (root / "pyproject.toml").is_file() and (root / "templates").is_dir():
        return root
    return None


def _data(name: str) -> Path:
    """A data folder of the package: inside it (wheel) or beside it (checkout)."""
    packaged = _package() / name
    if packaged.is_dir():
        return packaged
    root = checkout()
    if root is None:
        raise ValueError(f"{name}/ is neither packaged with derive nor in a checkout beside it")
    return root / name


def generated() -> Path:
    """The generated folder the run time reads: ``$FORCESTAB_GENERATED`` if set, else the
    packaged copy, else the checkout's ``generated/``."""
    override = os.environ.get(GENERATED_ENV)
    return Path(override) if override else _data("generated")


def model_folders() -> list[Path]:
    """The folders of ``$FORCESTAB_MODELS`` as absolute paths (a relative entry is taken
    from the current folder); an entry that holds no generated manifest (stale, or
    relative to another folder) is skipped with a warning (once per entry and process),
    so that the built-in models keep working."""
    found = []
    for entry in os.environ.get(MODELS_ENV, "").split(os.pathsep):
        if not entry.strip():
            continue
        folder = Path(entry).expanduser().resolve()
        if (folder / "manifest.json").is_file():
            found.append(folder)
        else:
            _stale(entry, folder)
    return found


@functools.cache
def _stale(entry: str, folder: Path) -> None:
    relative = "" if Path(entry).is_absolute() else " (a relative entry: use an absolute path)"
    warnings.warn(f"${MODELS_ENV} entry {entry} ({folder}) holds no manifest.json{relative}: skipped", stacklevel=3)


def templates() -> Path:
    """The Jinja2 templates (packaged copy, else the checkout's ``templates/``)."""
    return _data("templates")


def examples() -> Path:
    """The worked examples (own model files, the C controller): packaged copy, else the
    checkout's ``examples/``."""
    return _data("examples")


def default_output() -> Path:
    """Where ``generate`` and ``check`` work by default: the checkout's ``generated/``.
    ValueError for an installed package, which has no checkout to write into."""
    root = checkout()
    if root is None:
        raise ValueError("not running from a checkout: give the output folder with --out DIR")
    return root / "generated"


def installation_folders() -> list[Path]:
    """Folders that belong to the Python installation (site-packages and the like)."""
    paths = sysconfig.get_paths()
    return sorted({Path(paths[key]).resolve() for key in ("purelib", "platlib", "stdlib", "platstdlib")
                   if key in paths})


def writable_output(folder: Path) -> Path:
    """``folder`` resolved, or ValueError if it lies inside the Python installation or
    inside an installed copy of this package (which ``generate`` must not rewrite)."""
    target = Path(folder).resolve()
    protected = installation_folders() + ([] if checkout() else [_package().resolve()])
    for place in protected:
        if target == place or place in target.parents:
            raise ValueError(f"refusing to write into the Python installation: {target} is inside {place}")
    return target
