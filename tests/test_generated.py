"""generated/ is a product: current, deterministic, and written atomically."""
import hashlib
import shutil
import subprocess
import sys

import pytest

from conftest import ROOT
from derive import api, errata

GENERATED = ROOT / "generated"


def digest(files):
    return hashlib.sha256("".join(f"{k}\0{v}\0" for k, v in sorted(files.items())).encode()).hexdigest()


def test_generated_is_current(rendered):
    assert api.stale(rendered, GENERATED) == ""


def test_one_character_edit_of_any_generated_file_is_detected(rendered, tmp_path):
    for rel in sorted(rendered):
        copy = tmp_path / rel.replace("/", "_")
        shutil.copytree(GENERATED, copy)
        path = copy / rel
        text = path.read_text(encoding="utf-8")
        middle = len(text) // 2
        path.write_text(text[:middle] + ("X" if text[middle] != "X" else "Y") + text[middle + 1:], encoding="utf-8")
        diff = api.stale(rendered, copy)
        assert f"generated/{rel}" in diff, rel


def test_missing_and_extra_files_are_detected(rendered, tmp_path):
    copy = tmp_path / "g"
    shutil.copytree(GENERATED, copy)
    (copy / "c" / "drill.h").unlink()
    (copy / "stray.txt").write_text("x\n")
    diff = api.stale(rendered, copy)
    assert "generated/c/drill.h (derived)" in diff and "generated/stray.txt" in diff


@pytest.mark.parametrize("seed", ["0", "4242"])
def test_byte_identical_under_any_hash_seed(rendered, seed):
    code = ("import hashlib; from derive import api; fs = api.render(); "
            "print(hashlib.sha256(''.join(f'{k}\\0{v}\\0' for k, v in sorted(fs.items())).encode()).hexdigest())")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                         env={"PYTHONHASHSEED": seed, "PATH": "/usr/bin:/bin"}, cwd=ROOT)
    assert out.stdout.strip() == digest(rendered)


def project_copy(tmp_path):
    root = tmp_path / "project"
    shutil.copytree(ROOT / "templates", root / "templates")
    shutil.copytree(GENERATED, root / "generated")
    return root


def snapshot(directory):
    return {p.relative_to(directory).as_posix(): p.read_bytes() for p in sorted(directory.rglob("*")) if p.is_file()}


def test_generate_twice_changes_nothing(tmp_path):
    root = project_copy(tmp_path)
    before = snapshot(root / "generated")
    changes = api.generate(root)
    assert changes["added"] == changes["changed"] == changes["removed"] == []
    assert snapshot(root / "generated") == before
    assert sorted(p.name for p in root.iterdir()) == ["generated", "templates"]


def test_generate_failing_half_way_leaves_generated_untouched(tmp_path, monkeypatch):
    root = project_copy(tmp_path)
    (root / "generated" / "REPORT.md").write_text("stale\n")
    before = snapshot(root / "generated")

    def boom(derivation):
        raise RuntimeError("failure half-way")

    monkeypatch.setattr(errata, "errata", boom)
    with pytest.raises(RuntimeError, match="half-way"):
        api.generate(root)
    assert snapshot(root / "generated") == before
    assert sorted(p.name for p in root.iterdir()) == ["generated", "templates"]


def test_generate_reports_and_repairs_a_stale_file(tmp_path):
    root = project_copy(tmp_path)
    (root / "generated" / "REPORT.md").write_text("stale\n")
    (root / "generated" / "stray.txt").write_text("x\n")
    changes = api.generate(root)
    assert changes["changed"] == ["REPORT.md"] and changes["removed"] == ["stray.txt"]
    assert snapshot(root / "generated") == snapshot(GENERATED)


def test_forcestab_check_exits_1_with_a_diff_after_an_edit(tmp_path):
    root = project_copy(tmp_path)
    header = root / "generated" / "c" / "drill.h"
    header.write_text(header.read_text(encoding="utf-8").replace("FORCESTAB_OK 0", "FORCESTAB_OK 1"), encoding="utf-8")
    env = {"PATH": "/usr/bin:/bin", "FORCESTAB_ROOT": str(root)}
    done = subprocess.run([sys.executable, "-m", "derive.cli", "check"], capture_output=True, text=True, env=env)
    assert done.returncode == 1
    assert "-#define FORCESTAB_OK 1" in done.stdout and "+#define FORCESTAB_OK 0" in done.stdout
    assert header.read_text(encoding="utf-8").count("FORCESTAB_OK 1") == 1
