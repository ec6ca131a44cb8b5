"""Every script in examples/ runs (they double as documentation).

Each runs in this process as ``python SCRIPT`` would run it (``__name__ == "__main__"``,
its own ``sys.argv``, the working directory a fresh folder): no interpreter start-up and
no second import of motionstack per script.
"""

import runpy
import sys
from pathlib import Path

import pytest

EXAMPLES = sorted((Path(__file__).parent.parent / "examples").glob("*.py"))


def _run_example(script: Path, args: list[str], monkeypatch, capsys) -> tuple[int, str, str]:
    """(exit code, stdout, stderr) of ``python script *args`` run in this process."""
    monkeypatch.setattr(sys, "argv", [str(script), *args])
    monkeypatch.syspath_prepend(str(script.parent))     # as `python script` puts its folder first
    code = 0
    try:
        runpy.run_path(str(script), run_name="__main__")
    except SystemExit as exc:
        code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
    finally:
        import matplotlib.pyplot as plt

        plt.close("all")                                 # no figure left for the next test
    out, err = capsys.readouterr()
    return code, out, err


@pytest.mark.parametrize("script", EXAMPLES, ids=[p.stem for p in EXAMPLES])
def test_example_runs(script, tmp_path, monkeypatch, capsys):
    args = []
    if script.stem == "kinematic_scaling":
        args += ["--out", str(tmp_path)]
    if script.stem == "report_demo":
        args += ["--cycles", "1"]   # the figure, GIF and report of one cycle: the same code, half the time
    monkeypatch.chdir(tmp_path)
    returncode, _, stderr = _run_example(script, args, monkeypatch, capsys)
    assert returncode == 0, stderr


def test_demo_reproduces_reference_table(tmp_path, monkeypatch, capsys):
    script = Path(__file__).parent.parent / "examples" / "kinematic_scaling.py"
    returncode, out, stderr = _run_example(script, ["--out", str(tmp_path)], monkeypatch, capsys)
    assert returncode == 0, stderr
    rows = {line.split()[0]: line.split() for line in out.splitlines() if line.split() and line.split()[0] in {"cubic", "quintic", "harmonic", "cycloidal"}}
    assert rows["cubic"][1:4] == ["2.000", "1.732", "2.000"]
    assert rows["quintic"][1:4] == ["2.500", "1.699", "2.500"]
    assert rows["harmonic"][1:4] == ["2.094", "1.571", "2.094"]
    assert rows["cycloidal"][1:4] == ["2.667", "1.772", "2.667"]
    assert (tmp_path / "kinematic_scaling.png").stat().st_size > 10_000
