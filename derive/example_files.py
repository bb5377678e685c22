"""The worked examples shipped with forcestab (``forcestab examples``): the own-model
files of a 1-DOF force controller with delay (from energies and from transfer functions)
and the C force-control loop with its Cortex-M startup, listed where they are installed
or copied into a folder of the user's without overwriting anything."""
from __future__ import annotations

from pathlib import Path

from . import files, locations


def listing() -> list[Path]:
    """Every example file, relative to the examples folder, sorted."""
    root = locations.examples()
    return sorted(p.relative_to(root) for p in root.rglob("*")
                  if p.is_file() and "__pycache__" not in p.parts and p.name != "__init__.py")


def copy(folder) -> list[Path]:
    """Copy every example into ``folder`` (created if missing, its parent must exist);
    ValueError (one line) before anything is written if a file of that name is already
    there. The files written, in order."""
    folder = Path(folder)
    if folder.exists() and not folder.is_dir():
        raise ValueError(f"{folder} is not a folder: cannot copy the examples there")
    if not folder.exists() and not folder.parent.is_dir():
        raise ValueError(f"the folder {folder.parent} of {folder.name} does not exist: create it first")
    names = listing()
    present = [name for name in names if (folder / name).exists()]
    if present:
        raise ValueError(f"{folder / present[0]} exists: forcestab never overwrites a file it did not write "
                         f"(copy into an empty or new folder)")
    root = locations.examples()
    return [files.write_atomic(folder / name, (root / name).read_bytes(), create_folders=True) for name in names]
