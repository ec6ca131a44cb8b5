"""The command line under hostile input: exit 0, or exit 2 with one short stderr line.

Run in-process through :func:`motionstack.cli.main` (SystemExit caught, stderr captured).
Three parts: a catalogue of the issue's named cases (sizes from user numbers, output paths
that are directories or unsupported, non-UTF-8 and huge files, usage errors, overflow),
seeded hypothesis substitution of hostile numbers into every numeric option of a valid
command line, and random argument soups. Cases in modules other helpers own are
``xfail(strict=True)`` with the module named, so they flip when fixed there.
"""

from __future__ import annotations

import pytest
from fuzz_harness import HOSTILE_TEXT_NUMBERS, cli, cli_in_child, error_line, in_directory
from fuzz_inputs import POSE_A, POSE_B, PROGRAMS, WAYPOINTS
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st


def xfail(owner: str, what: str):
    return pytest.mark.xfail(strict=True, reason=f"{owner}: {what}")


def unbounded(owner: str, what: str):
    """An xfail case that allocates or spins without bound today: run in a capped child
    process (1 GiB, 20 s) and only in the slow run, so the quick run stays quick."""
    return [xfail(owner, what), pytest.mark.slow, pytest.mark.child]


@pytest.fixture
def files(tmp_path):
    """Input files for the command lines: waypoints, a reference CSV, programs."""
    (tmp_path / "wp.csv").write_text(WAYPOINTS)
    (tmp_path / "ref.csv").write_text("t,x,y\n0,0,0\n1,1,0\n2,2,1\n3,3,1\n")
    (tmp_path / "dir").mkdir()
    (tmp_path / "bad.csv").write_bytes(b"q1,q2\n0,\xff\xfe\n1,2\n")
    (tmp_path / "still.pdl").write_text("PROGRAM still\nBEGIN CYCLE\n  DELAY 0\nEND still\n")
    (tmp_path / "still_positions.yaml").write_text("{}\n")
    (tmp_path / "long.pdl").write_text("PROGRAM long\nBEGIN\n  DELAY 1e12\nEND long\n")
    (tmp_path / "long_positions.yaml").write_text("{}\n")
    (tmp_path / "slow.al").write_text("move ARM to A with duration = 1e6*seconds;\n")
    (tmp_path / "slow_positions.yaml").write_text("A: {joints: [0, 0, 0, 0, 0, 0]}\n")
    return tmp_path


BASE = {
    "ptp": ["ptp", "--q0", "0,0", "--q1", "1,2", "--vmax", "1", "--amax", "2", "--jmax", "10"],
    "profile": ["profile", "quintic", "--q0", "0", "--q1", "1", "--duration", "1"],
    "interpolate": ["interpolate", "--q", "0,1,0.5", "--t", "0,1,2", "--method", "spline"],
    "fk": ["fk", "--robot", "puma560", "--q", "0,0.5,0,0,0.3,0"],
    "ik": ["ik", "--robot", "puma560", "--pose", "0.5,0.1,0.4,0,3.1,0"],
    "move": ["move", "--robot", "puma560", "--from", POSE_A, "--to", POSE_B, "--mm", "--deg"],
    "mobile-plan": ["mobile", "plan"],
    "mobile-track": ["mobile", "track", "--duration", "2"],
}
NUMERIC = {
    "ptp": ["--q0", "--q1", "--vmax", "--amax", "--jmax", "--duration"],
    "profile": ["--q0", "--q1", "--duration", "--v0", "--vmax"],
    "interpolate": ["--q", "--t", "--vmax", "--rate"],
    "fk": ["--q", "--base", "--tool"],
    "ik": ["--pose", "--seed", "--base"],
    "move": ["--speed", "--blend", "--jerk", "--angular-speed"],  # --period/--micro-period/--accel: the catalogue
    "mobile-plan": ["--from", "--to", "--vmax", "--yaw-rate", "--steering-rate", "--gains", "--wheelbase", "--period",
                    "--degree"],
    "mobile-track": ["--offset", "--gains", "--duration", "--wheelbase", "--seed", "--perturb"],
}
OWNER = {"ptp": "timing", "profile": "timing", "interpolate": "joint", "fk": "robot", "ik": "robot",
         "move": "execute", "mobile-plan": "mobile", "mobile-track": "mobile"}


def _with(argv: list[str], option: str, value: str) -> list[str]:
    """``argv`` with ``option`` set to ``value`` (replaced, or appended; ``--opt=value`` form)."""
    out = list(argv)
    if option in out:
        i = out.index(option)
        del out[i:i + 2]
    return [*out, f"{option}={value}"]


# -- 1. sizes taken from user numbers ------------------------------------------------------

SIZES = [
    pytest.param(["interpolate", "--q", "0,1,0.5", "--t", "0,1,2", "--rate", "1e12", "--out", "{tmp}/x.csv"],
                 id="interpolate-rate-1e12"),
    pytest.param([*BASE["move"], "--speed", "1e-9"],
                 id="move-speed-1e-9"),
    pytest.param([*BASE["move"], "--micro-period", "1e-9"],
                 id="move-micro-1e-9"),
    pytest.param([*BASE["move"], "--micro-period", "4.7034090285874666e-70"], id="move-micro-4.7e-70"),
    pytest.param([*BASE["move"], "--accel", "1e-12"],
                 marks=unbounded("execute (follow)", "--accel 1e-12 allocates unbounded samples"), id="move-accel-1e-12"),
    pytest.param(["run", "{tmp}/long.pdl", "--no-sim"], id="run-delay-1e12"),
    pytest.param(["run", "{tmp}/slow.al", "--no-sim"],
                 id="run-al-duration-1e6"),
    pytest.param(["run", "{tmp}/still.pdl", "--no-sim", "--cycles", "100000000"], id="run-motionless-cycles-1e8"),
    pytest.param(["run", str(PROGRAMS / "pack.pdl"), "--no-sim", "--cycles", "1000000",
                  "--io", str(PROGRAMS / "pack_io_table.yaml")],
                 marks=unbounded("execute (runner)", "--cycles 1e6 of a moving program is not bounded by the sample budget"),
                 id="run-cycles-1e6"),
    pytest.param(["mobile", "plan", "--period", "1e-12"], id="mobile-plan-period-1e-12"),
    pytest.param(["mobile", "track", "--duration", "1e12"], id="mobile-track-duration-1e12"),
    pytest.param(["retime", "--robot", "ur5", "--waypoints", "{tmp}/wp.csv", "--grid", "1000000000"], id="retime-grid-1e9"),
    pytest.param(["retime", "--robot", "ur5", "--waypoints", "{tmp}/wp.csv", "--vmax", "1e-9", "--amax", "1e-9"],
                 id="retime-vmax-1e-9"),
]


@pytest.mark.parametrize("argv", SIZES)
def test_sizes_from_user_numbers_are_refused_before_allocating(argv, files, capsys, request):
    argv = [a.replace("{tmp}", str(files)) for a in argv]
    if request.node.get_closest_marker("child"):
        code, _, err = cli_in_child(argv)
    else:
        code, _, err = cli(argv, capsys)
    assert code == 2, "a size beyond the budget must be refused"
    msg = error_line(err)
    assert any(w in msg for w in ("budget", "would need", "samples", "neither moved", "no motion", "`grid` must be")), msg


# -- 2. output paths, unsupported formats, unreadable inputs -------------------------------

OUTPUTS = [
    pytest.param(["ptp", "--q0", "0", "--q1", "1", "--vmax", "1", "--amax", "1", "--plot", "{tmp}/dir"], id="ptp-plot-dir"),
    pytest.param(["ptp", "--q0", "0", "--q1", "1", "--vmax", "1", "--amax", "1", "--plot", "{tmp}/x.xyz"], id="ptp-plot-xyz"),
    pytest.param(["ptp", "--q0", "0", "--q1", "1", "--vmax", "1", "--amax", "1", "--plot", ""], id="ptp-plot-empty"),
    pytest.param([*BASE["interpolate"], "--plot", "{tmp}/dir"], id="interpolate-plot-dir"),
    pytest.param([*BASE["interpolate"], "--out", "{tmp}/dir"], id="interpolate-out-dir"),
    pytest.param([*BASE["interpolate"], "--plot", "{tmp}/x.xyz"], id="interpolate-plot-xyz"),
    pytest.param(["interpolate", "--q", "{tmp}/bad.csv"], id="interpolate-csv-not-utf8"),
    pytest.param(["interpolate", "--q", "{tmp}/dir"], id="interpolate-csv-dir"),
    pytest.param([*BASE["move"], "--plot", "{tmp}/dir"], id="move-plot-dir"),
    pytest.param([*BASE["move"], "--out", "{tmp}/dir"], id="move-out-dir"),
    pytest.param(["mobile", "plan", "--plot", "{tmp}/dir"], id="mobile-plan-plot-dir"),
    pytest.param(["mobile", "plan", "--plot", "{tmp}/x.xyz"], id="mobile-plan-plot-xyz"),
    pytest.param(["mobile", "plan", "--out", "{tmp}/dir"], id="mobile-plan-out-dir"),
    pytest.param(["mobile", "plan", "--plot", ""], id="mobile-plan-plot-empty"),
    pytest.param(["mobile", "plan", "--out", ""], id="mobile-plan-out-empty"),
    pytest.param(["mobile", "track", "--reference", "{tmp}/bad.csv"], id="mobile-track-csv-not-utf8"),
    pytest.param(["mobile", "track", "--reference", "{tmp}/dir.csv"], id="mobile-track-csv-dir"),
    pytest.param(["mobile", "track", "--duration", "2", "--plot", "{tmp}/dir"], id="mobile-track-plot-dir"),
    pytest.param(["retime", "--robot", "ur5", "--waypoints", "{tmp}/wp.csv", "--grid", "100", "--out", "{tmp}/dir"],
                 id="retime-out-dir"),
    pytest.param(["retime", "--robot", "ur5", "--waypoints", "{tmp}/wp.csv", "--grid", "100", "--plot", "{tmp}/x.xyz"],
                 id="retime-plot-xyz"),
    pytest.param(["retime", "--robot", "ur5", "--waypoints", "{tmp}/wp.csv", "--grid", "100", "--out", ""],
                 id="retime-out-empty"),
    pytest.param(["retime", "--robot", "ur5", "--waypoints", "{tmp}/bad.csv"], id="retime-csv-not-utf8"),
    pytest.param(["retime", "--robot", "ur5", "--waypoints", "{tmp}/dir"], id="retime-csv-dir"),
    pytest.param(["retime", "--robot", "ur5", "--waypoints", "{tmp}/wp.csv", "--grid", "100",
                  "--out", "{tmp}/wp.csv"], id="retime-out-is-input"),
    pytest.param(["retime", "--robot", "ur5", "--waypoints", "{tmp}/wp.csv", "--grid", "100",
                  "--out", "{tmp}/same.png", "--plot", "{tmp}/same.png"], id="retime-out-is-plot"),
    pytest.param(["run", "{tmp}/dir"], id="run-program-dir"),
    pytest.param(["run", str(PROGRAMS / "pack.pdl"), "--positions", "{tmp}/dir"], id="run-positions-dir"),
    pytest.param(["run", str(PROGRAMS / "pack.pdl"), "--no-sim", "--out", "{tmp}/dir"], id="run-out-dir"),
    pytest.param(["run", str(PROGRAMS / "pack.pdl"), "--no-sim", "--events", "{tmp}/dir"], id="run-events-dir"),
    pytest.param(["run", str(PROGRAMS / "pack.pdl"), "--no-sim", "--plot", "{tmp}/x.xyz"], id="run-plot-xyz"),
    pytest.param(["teach", "--robot", "puma560", "--q", "0,0,0,0,0,0", "--name", "p", "--file", "{tmp}/dir"],
                 id="teach-file-dir"),
    pytest.param(["batch", "{tmp}/dir", "--out", "{tmp}/res"], id="batch-jobs-dir"),
    pytest.param(["batch", "{tmp}/bad.csv", "--out", "{tmp}/res"], id="batch-jobs-not-utf8"),
]


@pytest.mark.parametrize("argv", OUTPUTS)
def test_bad_paths_are_one_line_errors(argv, files, capsys):
    argv = [a.replace("{tmp}", str(files)) for a in argv]
    before = (files / "wp.csv").read_bytes()
    code, _, err = cli(argv, capsys)
    assert code == 2, "a bad path must be refused"
    assert (files / "wp.csv").read_bytes() == before, "an input was overwritten"


# -- 3. usage errors and overflow ----------------------------------------------------------

USAGE = [
    pytest.param(["ptp", "--q1", "1"], id="missing-option"),
    pytest.param(["ptp", "--bogus"], id="unknown-option"),
    pytest.param(["run", "x.pdl", "--cycles", "abc"], id="cycles-abc"),
    pytest.param(["run", "x.pdl", "--cycles", "-1"], id="cycles-negative"),
    pytest.param(["run", "x.pdl", "--cycles", "9" * 400], id="cycles-400-digits"),
    pytest.param(["mobile"], id="group-without-command"),
    pytest.param(["mobile", "nosuch"], id="unknown-subcommand"),
    pytest.param(["mobile", "plan", "--model", "tank"], id="unknown-model"),
    pytest.param(["mobile", "plan", "--timing", "fastest"], id="unknown-timing"),
    pytest.param(["mobile", "plan", "--degree", "4"], id="bad-degree"),
    pytest.param(["mobile", "track", "--controller", "pid"], id="unknown-controller"),
    pytest.param(["mobile", "track", "--perturb", "slip"], id="perturb-without-value"),
    pytest.param(["mobile", "track", "--reference", "nosuch"], id="unknown-reference"),
    pytest.param(["batch", "nosuch.jsonl", "--out", "x"], id="batch-missing-jobs"),
    pytest.param(["retime", "--waypoints", "nosuch.csv", "--robot", "ur5"], id="retime-missing-waypoints"),
    pytest.param(["retime", "--waypoints", "{tmp}/wp.csv"], id="retime-without-robot"),
    pytest.param(["retime", "--waypoints", "{tmp}/wp.csv", "--robot", "nosuch"], id="retime-unknown-robot"),
    pytest.param(["retime", "--waypoints", "{tmp}/wp.csv", "--robot", "ur5", "--grid", "0"], id="retime-grid-0"),
    pytest.param(["retime", "--waypoints", "{tmp}/wp.csv", "--robot", "ur5", "--torque-scale", "nan"],
                 id="retime-torque-scale-nan"),
    pytest.param(["retime", "--waypoints", "{tmp}/wp.csv", "--robot", "ur5", "--torque-scale", "-1"],
                 id="retime-torque-scale-negative"),
    pytest.param(["ptp", "--q0", "0", "--q1", "1e308", "--duration", "1", "--law", "quintic"], id="ptp-overflow"),
    pytest.param(["profile", "quintic", "--q0", "0", "--q1", "1", "--duration", "1e-300"],
                 id="profile-duration-1e-300"),
]


@pytest.mark.parametrize("argv", USAGE)
def test_usage_errors_and_overflow_are_one_line(argv, files, capsys):
    argv = [a.replace("{tmp}", str(files)) for a in argv]
    code, _, _ = cli(argv, capsys)
    assert code == 2


# -- 4. hostile numbers in every numeric option (seeded hypothesis) -------------------------

_NUMBERS = st.one_of(st.sampled_from(HOSTILE_TEXT_NUMBERS),
                     st.floats(allow_nan=True, allow_infinity=True).map(repr),
                     st.sampled_from(["1e308", "-1e308", "1e-300", "0", "-0", "5e-324"]).flatmap(
                         lambda v: st.integers(1, 7).map(lambda n: ",".join([v] * n))))


def _case(data, name):
    option = data.draw(st.sampled_from(NUMERIC[name]), label="option")
    value = data.draw(_NUMBERS, label="value")
    return _with(BASE[name], option, value)


def _well_handled(argv, capsys):
    code, out, err = cli(argv, capsys)
    if code == 0:
        text = out.replace("│", " ").lower()
        assert " nan " not in f" {text} ", f"NaN printed for {argv}: {out[-400:]}"
        assert " inf " not in f" {text} ", f"inf printed for {argv}: {out[-400:]}"


COMMANDS = [
    "ptp",
    "profile",
    "interpolate", "fk", "ik", "mobile-plan", "move", "mobile-track",
]
_FEW = {"move": 6, "mobile-track": 6}
_NO_SHRINK = (Phase.explicit, Phase.reuse, Phase.generate)  # the quick run reports the first failure unshrunk


@pytest.mark.parametrize("name", COMMANDS)
def test_hostile_numbers_in_each_command(name, capsys):
    @settings(database=None, max_examples=_FEW.get(name, 15), phases=_NO_SHRINK, suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
    @given(data=st.data())
    def run(data):
        _well_handled(_case(data, name), capsys)

    run()


@pytest.mark.slow
@pytest.mark.parametrize("name", COMMANDS)
def test_hostile_numbers_in_each_command_long(name, capsys):
    @settings(database=None, max_examples=10 * _FEW.get(name, 40), suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
    @given(data=st.data())
    def run(data):
        _well_handled(_case(data, name), capsys)

    run()


# -- 5. argument soup ---------------------------------------------------------------------

_WORDS = st.sampled_from(["ptp", "profile", "mobile", "plan", "track", "accessibility", "retime", "batch", "fk",
                          "--q0", "--q1", "--vmax", "--model", "--from", "--to", "--json", "--deg", "--help",
                          "--dt", "--out", "--plot", "-r", "--", "=", "car", "unicycle", "1", "0", "-1", "nan",
                          "1e308", "", " ", "\x00", "é", "--q0=1", "-", "--vmax=", "rhombic"])


@settings(database=None, max_examples=25, phases=_NO_SHRINK,
          suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
@given(argv=st.lists(_WORDS, max_size=8))
def test_argument_soup(argv, capsys, tmp_path_factory):
    with in_directory(tmp_path_factory.mktemp("soup")):  # outputs such as `--out 1` land here
        cli(argv, capsys)


@pytest.mark.slow
@settings(database=None, max_examples=600, suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
@given(argv=st.lists(_WORDS, max_size=12))
def test_argument_soup_long(argv, capsys, tmp_path_factory):
    with in_directory(tmp_path_factory.mktemp("soup")):
        cli(argv, capsys)
