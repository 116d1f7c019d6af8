"""Screenshots of the 3D replay page for docs/sim.md, taken in headless chromium.

    python3 bench/replay_shot.py [--scene dinner-for-two-panda] [--at 0.5]
        -> docs/img/replay-SCENE.png

Plans and executes the scene (recorded), writes its replay page (utamp.sim.replay), opens
it in Debian's chromium through playwright, shows the frame at fraction ``--at`` of the
execution and saves the page as it looks.
"""

from __future__ import annotations

import argparse
import shutil
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(ROOT))

from utamp.execution import solve_scene  # noqa: E402
from utamp.run import execute  # noqa: E402
from utamp.scene import open_scene  # noqa: E402
from utamp.sim.replay import write_html  # noqa: E402


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scene", default="dinner-for-two-panda")
    ap.add_argument("--at", type=float, default=0.5)
    ap.add_argument("--out", type=Path, default=None)
    args = ap.parse_args()
    from playwright.sync_api import sync_playwright
    chromium = shutil.which("chromium")
    if chromium is None:
        print("no chromium: apt-get install chromium", file=sys.stderr)
        return 2
    scene = open_scene(args.scene)
    sol = solve_scene(scene)
    report = execute(scene, sol, record=True)
    out = args.out or ROOT / "docs" / "img" / f"replay-{args.scene}.png"
    with tempfile.TemporaryDirectory() as d:
        page_path = Path(d) / "replay.html"
        write_html(scene, report, str(page_path))
        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path=chromium, args=[
                "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--no-sandbox"])
            page = browser.new_page(viewport={"width": 1280, "height": 760})
            page.goto(page_path.as_uri())
            page.wait_for_function("window.utampReplay && window.utampReplay.ready")
            n = page.evaluate("window.utampReplay.frames")
            page.evaluate(f"window.utampReplay.show({int(args.at * (n - 1))})")
            page.screenshot(path=str(out))
            browser.close()
    print(f"wrote {out} ({args.scene}, frame {int(args.at * (n - 1)) + 1} of {n})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
