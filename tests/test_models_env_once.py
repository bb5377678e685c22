"""A stale ``$FORCESTAB_MODELS`` entry is warned about once per command, however often the
command reads the models (issue 21: "a stale entry warned about once and skipped"), and
the built-in models answer beside it."""
from __future__ import annotations

from conftest import run_cli


def test_a_stale_entry_is_warned_about_once_in_a_command_that_evaluates_many_points(tmp_path):
    from derive import runtime
    runtime.clear()  # the manifest is read once per process: an earlier test may have read it
    try:
        done = run_cli("critical", "drill", "f", "alpha=0.5", "beta=0", "mu=0.3", "tau=0.1", "--method", "lag",
                       env={"FORCESTAB_MODELS": str(tmp_path / "gone")})
    finally:
        runtime.clear()
    assert done.returncode == 0 and done.stdout.startswith("f = 2.77381549"), done.stderr
    assert done.stderr.count("warning:") == 1 and "gone" in done.stderr and "skipped" in done.stderr, done.stderr
