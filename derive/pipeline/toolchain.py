"""The pinned generator toolchain: the exact versions in ``toolchain.txt`` (beside
this module; pip constraints), what is installed, and the record
``generated/toolchain.json`` that says which versions wrote ``generated/``."""
from __future__ import annotations

import json
from importlib import metadata
from pathlib import Path

PINS = Path(__file__).with_name("toolchain.txt")
RECORD = "toolchain.json"


def pinned() -> dict[str, str]:
    """Package -> exact version, from ``toolchain.txt``."""
    pins = {}
    for line in PINS.read_text(encoding="utf-8").splitlines():
        line = line.split("#", 1)[0].strip()
        if line:
            name, sep, version = line.partition("==")
            if not sep:
                raise ValueError(f"{PINS.name}: {line!r} is not pinned with ==")
            pins[name.strip()] = version.strip()
    return pins


def installed() -> dict[str, str | None]:
    """Package -> installed version (None if missing), for every pinned package."""
    found = {}
    for name in pinned():
        try:
            found[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            found[name] = None
    return found


def record() -> dict:
    """What ``generated/toolchain.json`` holds: the installed versions of the pinned packages."""
    return {"pins": PINS.name, "packages": installed()}


def recorded(folder: Path) -> dict[str, str | None] | None:
    """The packages recorded in ``folder/toolchain.json``, or None if there is no record."""
    path = Path(folder) / RECORD
    if not path.is_file():
        return None
    return json.loads(path.read_text(encoding="utf-8")).get("packages")


def differences(expected: dict, actual: dict) -> list[str]:
    """``name installed X, expected Y`` for every package whose versions differ."""
    return [f"{name} {actual.get(name) or 'missing'} installed, {version or 'missing'} expected"
            for name, version in expected.items() if actual.get(name) != version]
