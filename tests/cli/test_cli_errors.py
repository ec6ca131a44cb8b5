"""Every CLI failure is one line on stderr with exit code 2 (130 for Ctrl-C), never a traceback."""

import signal
import subprocess
import sys

import pytest

from motionstack.cli import main


def _run(argv, capsys):
    try:
        main(argv)
        code = 0
    except SystemExit as exc:
        code = exc.code
    out, err = capsys.readouterr()
    return code, out, err


@pytest.mark.parametrize(
    ("argv", "fragment"),
    [
        (["ptp", "--zzzz"], "No such option: --zzzz (see motionstack ptp --help)"),
        (["ptp", "--q1", "1"], "Missing option '--q0'. (see motionstack ptp --help)"),
        (["run", "x.pdl", "--cycles", "abc"], "Invalid value for '--cycles'"),
        (["ptp", "--q0", "abc", "--q1", "1", "--vmax", "1", "--amax", "1"], "`--q0` item 0 is not a number: 'abc'"),
        (["nosuchcommand"], "No such command"),
    ],
)
def test_usage_errors_are_one_line(argv, fragment, capsys):
    code, out, err = _run(argv, capsys)
    assert code == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("motionstack: error: ")
    assert fragment in lines[0]


def test_no_arguments_print_the_help(capsys):
    code, out, err = _run([], capsys)
    assert code == 2 and "Usage: motionstack" in out and err == ""


def test_help_exits_zero(capsys):
    code, out, _ = _run(["ptp", "--help"], capsys)
    assert code == 0 and "--q0" in out


def test_success_exits_zero(capsys):
    code, out, err = _run(["ptp", "--q0", "0", "--q1", "1", "--vmax", "1", "--amax", "1", "--law", "trapezoidal"],
                          capsys)
    assert code == 0 and err == "" and "trapezoidal: 2 s" in out


def test_long_messages_are_cut_to_one_short_line(capsys):
    code, _, err = _run(["ptp", "--q0", "x" * 1000, "--q1", "1", "--vmax", "1", "--amax", "1"], capsys)
    assert code == 2 and len(err.strip()) <= 320 and err.count("\n") == 1


# The console script with a gate on the import of the command line: the child says
# "loading" and waits inside that import, so the parent's SIGINT lands in the window the
# test is about (no sleep that a loaded machine can outlast, or fall short of).
_GATED_CONSOLE = """
import importlib.abc, signal, sys

# Ctrl-C raises KeyboardInterrupt, as in a terminal, even when the test run was started in the
# background (a shell starts background jobs with SIGINT ignored, and children inherit that).
signal.signal(signal.SIGINT, signal.default_int_handler)

class _Gate(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path=None, target=None):
        if name == "motionstack.cli":
            sys.meta_path.remove(self)
            print("loading", flush=True)
            sys.stdin.readline()          # the SIGINT arrives here, inside `from .cli import main`
        return None

sys.meta_path.insert(0, _Gate())
sys.argv = ["motionstack", "robots"]
from motionstack._console import main
main()
"""


def test_ctrl_c_during_start_up_is_one_line_and_exit_130():
    """SIGINT while the command line loads: one line, exit code 130, no traceback.

    The child signals when it is inside the import of the command line; only then is the
    SIGINT sent (the interpreter's own start-up, before motionstack's first line runs, is
    outside our reach and no longer in the test's way).
    """
    proc = subprocess.Popen([sys.executable, "-c", _GATED_CONSOLE], stdin=subprocess.PIPE,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        line = proc.stdout.readline()          # blocks until the child is in the window (or died)
        assert line.strip() == "loading", proc.communicate(timeout=60)[1]
        proc.send_signal(signal.SIGINT)
        _, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == 130, err
    assert err.strip() == "motionstack: interrupted"
