"""generated/ is a product: current, deterministic under any hash seed, written
atomically, proven current by ``check``. Exactly one subprocess runs ``generate`` (it
re-derives every model under hash seed 0 into an empty derivation cache:
conftest.fresh_generate) and one runs ``check`` (from that cache); the other tests reuse
that derivation (``rendered``). Every test that derives is in the ``build`` tier
(``pytest -m build``)."""
import shutil
import subprocess
import sys

import pytest
from conftest import GENERATED_MARK, ROOT, fresh_environment

from derive import cli
from derive.pipeline import generate, outputs, toolchain
from derive.studies.tables import Study

GENERATED = ROOT / "generated"

def snapshot(directory):
    return {p.relative_to(directory).as_posix(): p.read_bytes() for p in sorted(directory.rglob("*")) if p.is_file()}


def copy_of_generated(tmp_path):
    copy = tmp_path / "generated"
    shutil.copytree(GENERATED, copy, ignore=shutil.ignore_patterns("__pycache__"))
    return copy


@pytest.mark.build
def test_generated_is_current(rendered):
    assert generate.stale(rendered, GENERATED) == ""


@pytest.mark.build
def test_one_character_edit_of_any_generated_file_is_detected(rendered, tmp_path):
    """One character of a text file, one byte of a binary one (a PNG: named, not diffed)."""
    for rel in sorted(rendered):
        copy = tmp_path / rel.replace("/", "_")
        shutil.copytree(GENERATED, copy)
        path = copy / rel
        if isinstance(rendered[rel], bytes):
            data = bytearray(path.read_bytes())
            data[len(data) // 2] ^= 1
            path.write_bytes(bytes(data))
            assert generate.stale(rendered, copy).startswith(f"generated/{rel}: binary file differs ("), rel
            continue
        text = path.read_text(encoding="utf-8")
        middle = len(text) // 2
        path.write_text(text[:middle] + ("X" if text[middle] != "X" else "Y") + text[middle + 1:], encoding="utf-8")
        diff = generate.stale(rendered, copy)
        assert f"generated/{rel}" in diff, rel


@pytest.mark.build
def test_missing_and_extra_files_are_detected(rendered, tmp_path):
    copy = copy_of_generated(tmp_path)
    (copy / "c" / "drill.h").unlink()
    (copy / "stray.txt").write_text("x\n")
    png = sorted(rel for rel, content in rendered.items() if isinstance(content, bytes))[0]
    (copy / png).unlink()
    (copy / "stray.png").write_bytes(b"\x89PNG\r\n\x1a\n")
    diff = generate.stale(rendered, copy)
    assert "generated/c/drill.h (derived)" in diff and "generated/stray.txt" in diff
    assert f"generated/{png}: binary file missing (derived: {len(rendered[png])} bytes)" in diff
    assert "generated/stray.png: binary file not derived (8 bytes)" in diff
    assert generate.differing(rendered, generate.current(copy)) == sorted(["c/drill.h", "stray.txt", png, "stray.png"])


@pytest.mark.build
def test_generate_in_a_fresh_process_repairs_a_copy_and_is_byte_identical(fresh_generate):
    """`forcestab generate --out` under PYTHONHASHSEED=0 (conftest.fresh_generate: the session's
    one cold derivation, in a fresh process) rewrites a damaged copy into exactly the checked-in
    generated/ and says what it changed. The checked-in files were derived under another hash
    seed; the other build tests read this derivation (``rendered``) or derive in process."""
    done, copy = fresh_generate.done, fresh_generate.copy
    assert done.returncode == 0, done.stderr
    assert "changed: generated/REPORT.md" in done.stdout and "removed: generated/stray.txt" in done.stdout
    assert snapshot(copy) == snapshot(GENERATED)
    assert sorted(p.name for p in copy.parent.iterdir()) == ["generated"]


@pytest.mark.build
def test_check_in_a_fresh_process_reports_current(tmp_path, fresh_generate):
    """`forcestab check` in a fresh process under PYTHONHASHSEED=4242 finds the checked-in
    generated/ current and writes nothing (from the derivation cache the fresh generate filled:
    that the derivation does not depend on the hash seed is shown by that generate under seed 0
    against the checked-in files, derived under another)."""
    before = snapshot(GENERATED)
    done = subprocess.run([sys.executable, "-m", "derive.cli", "check"], capture_output=True, text=True,
                          env=fresh_environment("4242", fresh_generate.cache), cwd=tmp_path)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr
    assert "current" in done.stdout
    assert snapshot(GENERATED) == before


@pytest.mark.build
def test_an_in_process_check_reads_the_fresh_derivation(rendered, tmp_path):
    """``rendered`` is the fresh generate's derivation, kept in this process's derivation cache
    too: a check in process after it renders nothing again (no second cold derivation)."""
    from derive.pipeline import derivation_cache
    if not derivation_cache.enabled():
        pytest.skip("the derivation cache is off (FORCESTAB_DERIVATION_CACHE=0): a check derives")
    copy = copy_of_generated(tmp_path)
    before = generate._rendered.cache_info()
    assert generate.check(copy).current
    assert generate._rendered.cache_info() == before


@pytest.mark.build
def test_generate_twice_changes_nothing(tmp_path, rendered):
    copy = copy_of_generated(tmp_path)
    before = snapshot(copy)
    for _ in range(2):
        changes = generate.generate(copy)
        assert changes["added"] == changes["changed"] == changes["removed"] == []
    assert snapshot(copy) == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["generated"]


@pytest.mark.build
def test_generate_failing_half_way_leaves_generated_untouched(tmp_path, monkeypatch):
    copy = copy_of_generated(tmp_path)
    (copy / "REPORT.md").write_text(f"<!-- {GENERATED_MARK} -->\nstale\n")
    before = snapshot(copy)

    def boom(folder, files):
        raise RuntimeError("failure half-way")

    monkeypatch.setattr(generate, "_write", boom)
    with pytest.raises(RuntimeError, match="half-way"):
        generate.generate(copy)
    assert snapshot(copy) == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["generated"]


@pytest.mark.build
def test_check_exits_1_with_a_diff_after_an_edit(tmp_path, capsys):
    copy = copy_of_generated(tmp_path)
    header = copy / "c" / "drill.h"
    header.write_text(header.read_text(encoding="utf-8").replace("FORCESTAB_OK = 0,", "FORCESTAB_OK = 1,"), encoding="utf-8")
    assert cli.main(["check", "--out", str(copy)]) == 1
    out = capsys.readouterr().out
    assert "-    FORCESTAB_OK = 1," in out and "+    FORCESTAB_OK = 0," in out
    assert header.read_text(encoding="utf-8").count("FORCESTAB_OK = 1,") == 1


def test_check_names_a_different_toolchain_instead_of_a_wall_of_diffs(tmp_path, capsys, monkeypatch):
    copy = copy_of_generated(tmp_path)
    recorded = toolchain.recorded(copy)
    monkeypatch.setattr(toolchain, "installed", lambda: {**recorded, "sympy": "0.0.1"})
    monkeypatch.setattr(generate, "render", lambda **_: {**generate.current(copy), "REPORT.md": "changed\n"})
    assert cli.main(["check", "--out", str(copy)]) == 1
    captured = capsys.readouterr()
    assert "sympy 0.0.1 installed, 1.14.0 expected" in captured.err.replace(recorded["sympy"], "1.14.0")
    assert captured.out.strip() == "stale: generated/REPORT.md"


def test_toolchain_record_equals_the_pins():
    """generated/ was written by exactly the pinned generator toolchain."""
    assert toolchain.recorded(GENERATED) == toolchain.pinned()


@pytest.mark.build
def test_a_failing_certificate_stops_generate_unless_it_is_expected(monkeypatch, tmp_path):
    from dataclasses import replace

    from derive import models
    drill = models.derivation("drill")
    broken = replace(drill.certificates[0], holds=False)
    monkeypatch.setattr(drill, "certificates", [broken, *drill.certificates[1:]])
    assert outputs.unproven(drill) == [f"drill {broken.equation}: {broken.claim} ({broken.evidence})"]
    # drill alone, without its study (a minute of scans): the certificates are what the test reads
    only_drill = [("drill", lambda: drill, lambda _derivation: Study())]
    with pytest.raises(ValueError, match="certificate does not hold"):
        outputs.render_all(ROOT / "templates", only_drill)
    expected = replace(broken, expected_failure="known to fail for the test")
    monkeypatch.setattr(drill, "certificates", [expected, *drill.certificates[1:]])
    assert outputs.unproven(drill) == []
    report = outputs.render_all(ROOT / "templates", only_drill)["report/drill.md"]
    assert "no (expected: known to fail for the test)" in report


def test_generate_refuses_the_python_installation():
    import sysconfig
    with pytest.raises(ValueError, match="refusing to write into the Python installation"):
        generate.output_folder(sysconfig.get_paths()["purelib"] + "/derive/generated")


# ---------------------------------------------------------------- byte-exact check, atomic generate

@pytest.mark.build
def test_check_is_byte_exact(rendered, tmp_path):
    """CRLF line endings, an executable bit and a stray cache folder are all stale."""
    copy = copy_of_generated(tmp_path)
    header = copy / "c" / "drill.h"
    header.write_bytes(header.read_bytes().replace(b"\n", b"\r\n"))
    source = copy / "c" / "drill.c"
    source.chmod(0o755)
    (copy / "python" / "__pycache__").mkdir()
    (copy / "python" / "__pycache__" / "drill.cpython-311.pyc").write_bytes(b"\0\1")
    (copy / "empty").mkdir()
    diff = generate.stale(rendered, copy)
    assert "generated/c/drill.h: line endings differ" in diff
    assert "generated/c/drill.c: mode 755" in diff
    assert "generated/python/__pycache__/drill.cpython-311.pyc" in diff
    assert "generated/empty: unexpected folder" in diff
    assert not generate.check(copy).current


@pytest.mark.build
def test_generate_swaps_the_folder_in_one_step_and_leaves_nothing_behind(tmp_path, monkeypatch):
    copy = copy_of_generated(tmp_path)
    swaps = []
    exchange = generate._exchange
    monkeypatch.setattr(generate, "_exchange", lambda a, b: swaps.append(exchange(a, b)) or swaps[-1])
    generate.generate(copy)
    assert swaps == [True], "Linux renameat2(RENAME_EXCHANGE) swaps staging and output folder atomically"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["generated"]
    assert generate.check(copy).current


@pytest.mark.build
def test_an_interrupted_generate_is_recovered_by_the_next(tmp_path, monkeypatch):
    """The two-rename fallback killed between its renames leaves no output folder, only the
    backup and the staging folder: the next generate restores and cleans up first."""
    copy = copy_of_generated(tmp_path)
    before = snapshot(copy)
    backup = tmp_path / ".generated-interrupted-old"
    copy.rename(backup)
    (tmp_path / ".generated-interrupted").mkdir()
    generate.recover(copy)
    assert snapshot(copy) == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["generated"]
    monkeypatch.setattr(generate, "_exchange", lambda a, b: False)
    generate.generate(copy)
    assert snapshot(copy) == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["generated"]
