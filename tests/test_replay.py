"""The 3D replay page (utamp.sim.replay, ``utamp simulate --html``): self-contained, and in a
real headless browser it loads without an error, draws, lists the plan and ends in the
state the simulator ended in."""

from __future__ import annotations

import json
import re
import shutil

import numpy as np
import pytest

from utamp.cli import main
from utamp.execution import solve_scene
from utamp.run import execute
from utamp.scene import load_scene, open_scene, scene_path
from utamp.sim.replay import MAX_FRAMES, replay_data, write_html

from .scene_gen import FAR_PANDA


def _run(scene, **kw):
    sol = solve_scene(scene)
    assert sol.solved, sol.status
    return sol, execute(scene, sol, record=True, **kw)


@pytest.fixture(scope="module")
def dinner(tmp_path_factory):
    """The paper's Task 2 laid out for the Panda (the issue's case), replayed."""
    scene = open_scene("dinner-for-two-panda")
    sol, report = _run(scene)
    path = tmp_path_factory.mktemp("replay") / "dinner.html"
    write_html(scene, report, str(path))
    return scene, sol, report, path


def test_the_page_is_at_most_5_mb(dinner):
    assert dinner[3].stat().st_size <= 5_000_000


def _data(path) -> dict:
    text = path.read_text()
    m = re.search(r"window\.UTAMP_REPLAY = (.*?);</script>", text, re.S)
    return json.loads(m.group(1).replace("<\\/", "</"))


def test_the_page_needs_no_network(dinner):
    text = dinner[3].read_text()
    assert "<script src" not in text and "<link" not in text
    assert not re.search(r"""(src|href)\s*=\s*["']?https?:""", text)
    assert "Copyright 2010-2022 Three.js Authors" in text      # three.js inlined, licensed
    assert "window.utampReplay" in text


def test_the_data_holds_the_plan_and_the_end(dinner):
    scene, sol, report, path = dinner
    d = _data(path)
    assert [s["text"] for s in d["steps"]] == sol.paper_plan()
    assert 0 < len(d["frames"]) <= MAX_FRAMES and d["ok"] is True
    last = {}
    for f in d["frames"]:
        last.update(f["o"])
    for i in report.final_scene.items:
        if i.kind == "object":
            assert np.allclose(last[i.name][:3], i.pose.position, atol=1e-3), i.name


def test_a_long_execution_is_thinned_keeping_every_action():
    scene = open_scene("green-blocks")
    sol, report = _run(scene)
    d = replay_data(scene, report, max_frames=400)
    assert len(report.frames) > 400 >= len(d["frames"]) - 2 * len(sol.actions)
    seen = {(f["p"], f["a"]) for f in d["frames"]}
    assert seen == {(f.plan, f.action) for f in report.frames}


def test_a_description_cannot_break_the_page(tmp_path):
    text = scene_path("stack").read_text().replace(
        'description = "Stack b1 on b2 (object-support, Pick/Place)."',
        'description = "a </script> and /*REPLAY*/ and %TITLE% in it"')
    scene = load_scene(text)
    _, report = _run(scene)
    path = tmp_path / "p.html"
    write_html(scene, report, str(path))
    assert _data(path)["description"] == "a </script> and /*REPLAY*/ and %TITLE% in it"


def test_the_cli_writes_the_page(tmp_path, capsys):
    out = tmp_path / "r.html"
    assert main(["simulate", "stack", "--quiet", "--html", str(out)]) == 0
    assert "wrote " + str(out) in capsys.readouterr().out
    assert _data(out)["scene"] == "stack"
    # a folder that is not there: said before any work, nothing written
    assert main(["simulate", "stack", "--quiet", "--html", str(tmp_path / "no" / "r.html")]) \
        == 2
    assert not (tmp_path / "no").exists()


# ------------------------------------------------------------------ in a real browser

def _browser():
    sync = pytest.importorskip(
        "playwright.sync_api",
        reason="UNTESTED: the replay in a browser (pip install -e '.[dev]' brings playwright)")
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if chromium is None:
        pytest.skip("UNTESTED: the replay in a browser (no chromium: apt-get install "
                    "chromium, as .ci/run does)")
    return sync, chromium


def _open(path):
    """A headless chromium on ``path``: the page, and the errors it logged."""
    sync, chromium = _browser()
    p = sync.sync_playwright().start()
    browser = p.chromium.launch(executable_path=chromium, args=[
        "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--no-sandbox"])
    page = browser.new_page(viewport={"width": 1000, "height": 640})
    errors: list[str] = []
    page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.goto(path.as_uri())
    page.wait_for_function("window.utampReplay && window.utampReplay.ready", timeout=30000)
    return p, browser, page, errors


def _not_blank(png: bytes) -> int:
    """How many distinct colours the canvas shows."""
    import io

    from PIL import Image
    img = np.asarray(Image.open(io.BytesIO(png)).convert("RGB")).reshape(-1, 3)
    return len(np.unique(img, axis=0))


def test_the_page_plays_in_a_browser(dinner):
    scene, sol, report, path = dinner
    p, browser, page, errors = _open(path)
    try:
        assert page.locator("#steps li.step").count() == len(sol.plan)
        n = page.evaluate("window.utampReplay.frames")
        page.evaluate(f"window.utampReplay.show({n // 2})")
        assert _not_blank(page.locator("canvas").screenshot()) > 200
        assert page.locator("#steps li.now").count() == 1
        page.evaluate(f"window.utampReplay.show({n - 1})")
        state = page.evaluate("window.utampReplay.state()")
        assert state["frame"] == n - 1 and state["banner"] == ""
        for i in report.final_scene.items:
            if i.kind == "object":
                assert np.allclose(state["objects"][i.name], i.pose.position, atol=1e-3)
        page.click("#play")                      # plays, and pauses again
        page.wait_for_timeout(300)
        page.click("#play")
        assert page.locator("#play").inner_text() == "play"
        assert errors == []
    finally:
        browser.close()
        p.stop()


def test_a_failure_is_shown_where_and_when(tmp_path):
    scene = load_scene(FAR_PANDA)
    sol = solve_scene(scene)
    report = execute(scene, sol, record=True)
    assert not report.ok
    path = tmp_path / "far.html"
    write_html(scene, report, str(path))
    p, browser, page, errors = _open(path)
    try:
        n = page.evaluate("window.utampReplay.frames")
        page.evaluate(f"window.utampReplay.show({n - 1})")
        state = page.evaluate("window.utampReplay.state()")
        assert state["banner"] == "FAILED: " + str(report.failure)
        assert page.locator("#steps li.failed").inner_text() == report.failure.step
        assert page.locator("#marks .failure").count() == 1
        assert page.locator("#marks .replan").count() == len(report.arm_replans) >= 1
        assert errors == []
    finally:
        browser.close()
        p.stop()
