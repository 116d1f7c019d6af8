"""How scene loading and perception grow with the number of objects.

    python3 bench/scene_scale.py [N ...]        (default: 100 300 1000)

Writes a grid of N 5 cm blocks on one table (20 cm apart) to a temporary TOML file, then
times ``load_scene`` and ``perceive`` on it (best of 3). Issue 11 asks a 1,000-object scene
to load in at most 2 s.
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

from utamp.geometry import perceive
from utamp.scene import load_scene


def grid_scene(n: int) -> str:
    side = int(n ** 0.5) + 1
    extent = side * 0.2 + 0.4
    lines = ["[scene]", 'name = "grid"', "robot_base = [0.0, -6.0, 0.0]", "[task]",
             'mode = "support"', 'goal = ["b0 on b1"]', "[[table]]", 'name = "table"',
             f"size = [{extent}, {extent}, 0.05]", "position = [0.0, 0.0, -0.025]"]
    for i in range(n):
        x, y = (i % side) * 0.2 - side * 0.1, (i // side) * 0.2 - side * 0.1
        lines += ["[[object]]", f'name = "b{i}"', "size = [0.05, 0.05, 0.05]",
                  f"position = [{x:.3f}, {y:.3f}, 0.025]"]
    return "\n".join(lines) + "\n"


def main(sizes: list[int]) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        for n in sizes:
            path = Path(tmp) / f"grid{n}.toml"
            path.write_text(grid_scene(n))
            load, see = [], []
            for _ in range(3):
                t0 = time.perf_counter()
                scene = load_scene(path)
                t1 = time.perf_counter()
                perceive(scene)
                load.append(t1 - t0)
                see.append(time.perf_counter() - t1)
            print(f"{n:5d} objects: load {min(load):.3f} s, perceive {min(see):.3f} s")


if __name__ == "__main__":
    main([int(a) for a in sys.argv[1:]] or [100, 300, 1000])
