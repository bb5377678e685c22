"""A derivation cache for ``generate`` and ``check``: the rendered files of one source
set (every built-in model, or one model file) kept in the user's private cache folder
(:func:`derive.cache.root`, the same checks as the compiled-code cache: a real folder
of the user with no group or other permissions, never a predictable shared path) under
a key that digests everything the rendering reads:

* the source of the package (every ``.py``, ``.json`` and ``.txt`` file under
  ``derive/``: the build layer, the models and studies and the run-time modules the
  studies call) and every file of the template folder;
* for a model file, its content and that of the Python files beside it (it may import them);
* the toolchain: the installed versions of the pinned packages
  (:func:`derive.pipeline.toolchain.installed`), the Python version and platform.

An unchanged key gives back the very bytes the derivation wrote, so the output stays
byte-identical; any edit of a source, a template or the toolchain makes a new key and
a fresh derivation. An entry is a JSON file with the SHA-256 of its content recorded
beside it, read only when they match. ``FORCESTAB_DERIVATION_CACHE=0`` (or
``generate --no-cache``) turns the cache off; at most :data:`KEEP` entries are kept.
"""
from __future__ import annotations

import base64
import hashlib
import json
import os
import platform
import sys
import tempfile
from pathlib import Path

from .. import cache
from . import toolchain

ENV = "FORCESTAB_DERIVATION_CACHE"
"""Set to ``0`` to derive without the cache (nothing read, nothing written)."""

KEEP = 8
"""Entries kept in the cache folder; older ones (by modification time) are removed."""

FOLDER = "derivations"
SOURCE_SUFFIXES = (".py", ".json", ".txt")
PACKAGE = Path(__file__).resolve().parents[1]


def enabled() -> bool:
    """Whether the cache is on (``$FORCESTAB_DERIVATION_CACHE`` is not ``0``)."""
    return os.environ.get(ENV, "1").strip() not in ("0", "off", "no", "false")


def _files(folder: Path, suffixes: tuple[str, ...] | None = None) -> list[Path]:
    return sorted(p for p in folder.rglob("*") if p.is_file() and "__pycache__" not in p.parts
                  and (suffixes is None or p.suffix in suffixes))


def key(templates: Path, model_file: Path | None = None) -> str:
    """The digest of everything the rendering of ``templates`` (and ``model_file``) reads."""
    digest = hashlib.sha256()

    def add(label: str, data: bytes) -> None:
        digest.update(f"{label}\0{len(data)}\0".encode())
        digest.update(data)

    for path in _files(PACKAGE, SOURCE_SUFFIXES):
        add("derive/" + path.relative_to(PACKAGE).as_posix(), path.read_bytes())
    for path in _files(Path(templates)):
        add("templates/" + path.relative_to(templates).as_posix(), path.read_bytes())
    if model_file is not None:
        model_file = Path(model_file)
        add("model", model_file.name.encode() + b"\0" + model_file.read_bytes())
        for path in sorted(model_file.parent.glob("*.py")):
            if path.is_file() and path != model_file:
                add("beside/" + path.name, path.read_bytes())
    add("toolchain", json.dumps(toolchain.installed(), sort_keys=True).encode())
    add("python", f"{sys.version}|{platform.machine()}|{sys.platform}".encode())
    return digest.hexdigest()


def _folder() -> Path:
    folder = cache.root() / FOLDER
    folder.mkdir(mode=0o700, exist_ok=True)
    cache._check_private(folder)
    return folder


def _encode(files: dict[str, str | bytes]) -> bytes:
    return json.dumps({rel: ({"text": c} if isinstance(c, str) else {"base64": base64.b64encode(c).decode("ascii")})
                       for rel, c in files.items()}, ensure_ascii=False, sort_keys=True).encode("utf-8")


def _decode(data: bytes) -> dict[str, str | bytes]:
    return {rel: (c["text"] if "text" in c else base64.b64decode(c["base64"]))
            for rel, c in json.loads(data.decode("utf-8")).items()}


def load(digest: str) -> dict[str, str | bytes] | None:
    """The files cached under ``digest``, or None (no entry, or one whose content does
    not match the hash recorded beside it)."""
    folder = _folder()
    entry, record = folder / f"{digest}.json", folder / f"{digest}.sha256"
    if not (entry.is_file() and record.is_file()):
        return None
    cache._check_private(entry)
    cache._check_private(record)
    data = entry.read_bytes()
    if hashlib.sha256(data).hexdigest() != record.read_text(encoding="ascii").strip():
        return None
    os.utime(entry)
    return _decode(data)


def store(digest: str, files: dict[str, str | bytes]) -> None:
    """Keep ``files`` under ``digest`` (written atomically), then prune to :data:`KEEP` entries."""
    folder = _folder()
    data = _encode(files)
    for name, content in ((f"{digest}.json", data), (f"{digest}.sha256", hashlib.sha256(data).hexdigest().encode())):
        handle, partial = tempfile.mkstemp(prefix=".entry-", dir=folder)
        try:
            with os.fdopen(handle, "wb") as stream:
                stream.write(content)
            os.chmod(partial, 0o600)
            os.replace(partial, folder / name)
        except BaseException:
            Path(partial).unlink(missing_ok=True)
            raise
    entries = sorted(folder.glob("*.json"), key=lambda p: p.stat().st_mtime, reverse=True)
    for old in entries[KEEP:]:
        old.unlink(missing_ok=True)
        old.with_suffix(".sha256").unlink(missing_ok=True)
