"""The HTML report: self-contained content, then a real browser (Debian's chromium, headless,
networking disabled) that must draw the plots and the 3-D view without a console error."""

import os
import re
import shutil
import subprocess
from types import SimpleNamespace

import numpy as np
import pytest
from test_viz_animation import planar_origins
from viz_inputs import LIMITS, move_samples, run_result

from motionstack import InvalidInput
from motionstack.viz.report import write_report

pytest.importorskip("plotly")

PROGRAM = "\n".join(["PROGRAM demo", *(f"  -- line {i} <&>" for i in range(2, 8)), "  MOVE TO feeder",
                     *(f"  -- line {i}" for i in range(9, 12)), "  MOVE TO table", "  -- 13", "  -- 14", "END demo"])
#: s, a deadline for a hung chromium, not a wait: the page runs on virtual time
#: (--virtual-time-budget), so what it draws does not depend on the load; one run takes
#: 3-10 s on two shared cores, more under a parallel test run.
BROWSER_TIMEOUT = 300


def _report(path, **kwargs):
    args = {"program_text": PROGRAM, "program_name": "demo.pdl", "limits": LIMITS, "joint_types": ("revolute", "prismatic"),
            "joint_origins": planar_origins, "boxes": [[[1.2, -0.2, 0.0], [1.6, 0.2, 0.4]]],
            "spheres": [[0.0, 1.5, 0.2, 0.2]], "title": "demo <report>"}
    args.update(kwargs)
    write_report(path, run_result(), **args)
    return path.read_text(encoding="utf-8")


def test_report_is_self_contained_and_complete(tmp_path):
    page = _report(tmp_path / "r.html")
    # nothing loaded from elsewhere: no script/link/img/iframe with a src or href
    assert not re.search(r"<(script|link|img|iframe)\b[^>]*\b(src|href)\s*=", page, flags=re.I)
    assert "Plotly" in page and len(page) > 3_000_000            # plotly.js inline
    # summary: durations, peaks against the limits (joint 1 at its velocity limit, in red), warnings
    assert "cycle 2 time" in page and "slowed joint 2 by 1.2×" in page
    assert '<td class="at-limit">57.3 deg/s of 57.3 (100.0 %)</td>' in page
    assert "100 mm/s of 200 (50.0 %)" in page
    # program text escaped and numbered; the event rows point at its lines
    assert '<span class="line" id="line-8"><span class="ln">8</span>  MOVE TO feeder</span>' in page
    assert "-- line 2 &lt;&amp;&gt;" in page and "<title>demo &lt;report&gt;</title>" in page
    assert re.findall(r'<tr data-t="[0-9.]+" data-line="(\d+)">', page) == ["8", "8", "12", "12", "14"]
    # the plots: one limit trace per joint per panel (5 panels), the 3-D view with frames and a slider
    assert page.count('limit", "legendgroup"') == 2 * 5
    assert '"id": "ms-arm"' in page and '"sliders"' in page and '"frames"' in page


def test_report_for_a_result_with_samples_only(tmp_path):
    page = _report(tmp_path / "r.htm", joint_origins=None, limits=None, program_text=None, boxes=None, spheres=None,
                   joint_types=None)
    assert "no program text given" in page and "ms-arm\"" not in page.split("ms-data")[0]
    write_report(tmp_path / "s.html", SimpleNamespace(samples=move_samples()))
    assert (tmp_path / "s.html").stat().st_size > 3_000_000


@pytest.mark.parametrize(
    ("name", "result", "fragment"),
    [("r.pdf", None, "give a name ending in .html"),
     ("missing/r.html", None, "folder"),
     ("r.html", SimpleNamespace(samples=None), "needs `result.samples`")],
)
def test_bad_report_inputs(tmp_path, name, result, fragment):
    with pytest.raises(InvalidInput, match=fragment):
        write_report(tmp_path / name, result if result is not None else run_result())


def _chromium() -> str:
    found = shutil.which("chromium") or shutil.which("chromium-browser")
    if found:
        return found
    if os.geteuid() != 0 or shutil.which("apt-get") is None:
        pytest.skip("headless Chromium is not installed (Debian: apt-get install chromium) and this user cannot install it")
    env = {**os.environ, "DEBIAN_FRONTEND": "noninteractive"}
    for cmd in (["apt-get", "update"], ["apt-get", "install", "-y", "chromium"]):
        proc = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=900)
        if proc.returncode != 0:
            pytest.skip(f"could not install chromium ({' '.join(cmd)} failed: {proc.stderr.strip()[-200:]})")
    found = shutil.which("chromium")
    if not found:
        pytest.skip("apt-get installed chromium but no `chromium` is on the PATH")
    return found


def _browse(page, tmp_path):
    """(DOM after scripts ran, browser log, screenshot path) with every network request refused."""
    shot = tmp_path / "shot.png"
    cmd = [_chromium(), "--headless", "--no-sandbox", "--disable-gpu", "--enable-unsafe-swiftshader",
           "--use-angle=swiftshader", "--enable-logging=stderr", "--v=0", "--proxy-server=http://127.0.0.1:9",
           "--host-resolver-rules=MAP * ~NOTFOUND", "--virtual-time-budget=8000", "--window-size=1280,2600",
           f"--user-data-dir={tmp_path / 'profile'}", f"--screenshot={shot}", "--dump-dom", page.as_uri()]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=BROWSER_TIMEOUT)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return proc.stdout, proc.stderr, shot


def _console_errors(log: str, dom: str) -> list[str]:
    found = [ln for ln in log.splitlines() if "Uncaught" in ln or "ERROR:CONSOLE" in ln]
    found += re.findall(r'data-errors="([^"]*)"', dom)
    return found


@pytest.mark.slow   # a second browser run; the report itself stays in the default run
def test_console_error_detection_works(tmp_path):
    """The negative control: a page that throws is caught by the checks used below."""
    bad = tmp_path / "bad.html"
    bad.write_text("<html><body><p>x</p><script>throw new Error('boom-marker')</script></body></html>", encoding="utf-8")
    dom, log, _ = _browse(bad, tmp_path)
    assert any("boom-marker" in e for e in _console_errors(log, dom))


def test_report_in_headless_chromium_offline(tmp_path):
    path = tmp_path / "report.html"
    _report(path)
    dom, log, shot = _browse(path, tmp_path)
    assert _console_errors(log, dom) == []
    assert 'data-ready="1"' in dom                          # every Plotly.newPlot promise resolved
    assert dom.count('class="plot-container plotly"') == 2  # the joint plots and the 3-D view, rendered
    assert "main-svg" in dom
    arm = dom[dom.index('id="ms-arm"'):]
    assert 'class="gl-container"' in arm and "<canvas" in arm      # the WebGL 3-D scene
    assert 'class="slider-container"' in arm or "slider" in arm
    assert re.search(r'<span class="line hl" id="line-8">', dom)    # the first event's line highlighted
    import matplotlib.image

    img = matplotlib.image.imread(shot)[..., :3]
    assert img.shape[0] > 1000 and img.shape[1] == 1280
    assert float(img.std()) > 0.05                                  # not a uniform page
    distinct = np.unique((img[::4, ::4] * 255).astype(np.uint8).reshape(-1, 3), axis=0)
    assert len(distinct) > 50                                       # curves, text and fills drawn
